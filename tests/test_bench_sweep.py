"""Sweeps: the local pool and a Dask cluster store the same rows; a killed sweep resumes exactly."""

from __future__ import annotations

import concurrent.futures as cf
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest
from test_bench_toy import toy_run

from mmps.bench.scenarios import RunConfig
from mmps.bench.store import Store, run_key
from mmps.bench.sweep import open_executor, run_sweep

HERE = Path(__file__).resolve().parent
SPEC = str(HERE / "test_bench_toy.py")  # any file: the toy run reads no spec
HASHES = {SPEC: "spec0"}


def configs(n: int, **kw) -> list[RunConfig]:
    return [RunConfig("ideal", SPEC, "NL-1" if i % 2 else "T-BMP", 1 + i % 5, 5 + 5 * (i // 5), steps=40, **kw)
            for i in range(n)]


def comparable(store: Store) -> list[tuple]:
    """Rows without wall-clock fields (measured times differ between any two runs)."""
    out = []
    for r in store.rows():
        metrics = {k: v for k, v in r.metrics.items() if not k.startswith("time")}
        series = {k: v for k, v in r.series.items() if k != "step_time"}
        out.append((r.key, r.config, r.code_version, r.spec_hash, r.status, r.error, metrics, series))
    return out


def test_local_pool_and_dask_cluster_store_identical_rows(tmp_path):
    distributed = pytest.importorskip("distributed")
    runs = configs(2)
    with Store(tmp_path / "local") as a, open_executor(workers=2) as ex:
        s = run_sweep(runs, a, toy_run, code_version="v", spec_hashes=HASHES, executor=ex, progress=False)
        assert (s.ok, s.failed, s.lost) == (2, 0, 0)
        rows_local = comparable(a)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cl, \
            Store(tmp_path / "dask") as b, open_executor(scheduler=cl.scheduler_address) as ex:
        s = run_sweep(runs, b, toy_run, code_version="v", spec_hashes=HASHES, executor=ex, progress=False)
        assert (s.ok, s.failed, s.lost) == (2, 0, 0)
        rows_dask = comparable(b)
        workers = {r.worker for r in b.rows()}
    assert len(rows_local) == 2 and rows_local == rows_dask
    assert rows_local[0][6]["error_mean"] > 0 and len(rows_local[0][7]["error"]) == 40
    assert all(str(os.getpid()) not in w for w in workers)  # ran in worker processes


def test_failing_run_is_stored_and_sweep_continues_then_resume_and_force(tmp_path):
    runs = configs(3) + [RunConfig("ideal", SPEC, "BROKEN", 1, 10, steps=5)]
    with Store(tmp_path) as st, open_executor(workers=2) as ex:
        s = run_sweep(runs, st, toy_run, code_version="v", spec_hashes=HASHES, executor=ex, progress=False)
        assert (s.total, s.ok, s.failed) == (4, 3, 1)
        bad = [r for r in st.rows() if r.status == "failed"]
        assert len(bad) == 1 and bad[0].config.controller == "BROKEN"
        assert "ValueError: this controller always fails" in bad[0].error and bad[0].metrics == {}
        before = {r.key: r.finished_at for r in st.rows()}
        s = run_sweep(runs, st, toy_run, code_version="v", spec_hashes=HASHES, executor=ex, progress=False)
        assert (s.skipped, s.ok, s.failed) == (4, 0, 0) and st.count() == 4
        s = run_sweep(runs[:1], st, toy_run, code_version="v", spec_hashes=HASHES, executor=ex, progress=False,
                      force=True)
        assert s.ok == 1 and st.count() == 4
        # a new code version is a new key: the same configuration runs again, beside the old row
        s = run_sweep(runs[:1], st, toy_run, code_version="v2", spec_hashes=HASHES, executor=ex, progress=False)
        assert s.ok == 1 and st.count() == 5
        assert set(before) <= st.keys()


SCRIPT = """
import sys
sys.path.insert(0, {here!r})
from test_bench_sweep import slow_configs, HASHES
from test_bench_toy import toy_run
from mmps.bench.store import Store
from mmps.bench.sweep import open_executor, run_sweep
with Store({out!r}) as st, open_executor(workers=1) as ex:
    run_sweep(slow_configs({n}), st, toy_run, code_version="v", spec_hashes=HASHES, executor=ex,
              progress=False)
"""


def slow_configs(n: int) -> list[RunConfig]:
    # 4000 steps of the toy loop: long enough (~0.05 s or more each) that the kill lands mid-sweep
    return [RunConfig("ideal", SPEC, "NL-1", 1 + i % 5, 5 + i, steps=4000) for i in range(n)]


def test_killed_sweep_resumes_without_duplicates_or_losses(tmp_path):
    n = 12
    out = tmp_path / "store"
    script = SCRIPT.format(here=str(HERE), out=str(out), n=n)
    proc = subprocess.Popen([sys.executable, "-c", textwrap.dedent(script)], start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    try:
        deadline = time.monotonic() + 60
        done = 0
        while time.monotonic() < deadline and proc.poll() is None:
            if (out / "results.sqlite").exists():
                with Store(out) as st:
                    done = st.count()
                if done >= 1:
                    break
            time.sleep(0.02)
        assert proc.poll() is None, f"sweep ended before it could be killed: {proc.stderr.read().decode()}"
        os.killpg(proc.pid, signal.SIGKILL)  # the sweep and its worker processes
        proc.wait(timeout=10)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    with Store(out) as st:
        first = {r.key: (r.finished_at, r.metrics) for r in st.rows()}
        assert 1 <= len(first) < n
        with open_executor(workers=2) as ex:
            s = run_sweep(slow_configs(n), st, toy_run, code_version="v", spec_hashes=HASHES, executor=ex,
                          progress=False)
        assert s.skipped == len(first) and s.ok == n - len(first)
        rows = st.rows()
    keys = [r.key for r in rows]
    assert len(keys) == n == len(set(keys))
    assert set(keys) == {run_key(c, "v", "spec0") for c in slow_configs(n)}
    assert all({r.key: (r.finished_at, r.metrics) for r in rows}[k] == v for k, v in first.items())


def test_worker_with_other_code_or_spec_refuses_the_run(tmp_path):
    from mmps.bench.sweep import execute
    from mmps.bench.versions import code_version, spec_hash

    cfg = configs(1)[0].to_dict()
    here = (code_version(), spec_hash(SPEC))
    out = execute(cfg, toy_run, expect=("0.0.0+000000000000", here[1]))
    assert out["status"] == "refused" and "install the same code on every worker" in out["error"]
    out = execute(cfg, toy_run, expect=(here[0], "0000000000000000"))
    assert out["status"] == "refused" and "changed since the sweep started" in out["error"]
    assert execute(cfg, toy_run, expect=here)["status"] == "ok"
    # a refused run is not stored (it was not computed): the sweep counts it lost and a rerun retries it
    with Store(tmp_path) as st, cf.ThreadPoolExecutor(1) as ex:
        s = run_sweep(configs(2), st, toy_run, code_version=here[0], spec_hashes={SPEC: "stale"}, executor=ex,
                      progress=False, check_versions=True)
        assert (s.ok, s.lost, st.count()) == (0, 2, 0) and "refused" in s.failures[0]
        s = run_sweep(configs(2), st, toy_run, code_version=here[0], spec_hashes={SPEC: here[1]}, executor=ex,
                      progress=False, check_versions=True)
        assert (s.ok, s.lost, st.count()) == (2, 0, 2)
