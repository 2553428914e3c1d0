"""Fault injection on sweeps: a killed worker, SIGTERM, a damaged, read-only or full store, a second sweep
on one store, damaged rows in the report. Nothing computed is lost, nothing runs twice, no process stays."""

from __future__ import annotations

import contextlib
import os
import signal
import sqlite3
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest
from sweep_faults import KILL_FLAG, killer_run
from test_bench_sweep import HASHES, SPEC, configs, slow_configs
from test_bench_toy import toy_run

import mmps.bench.store as store_module
from mmps.bench.report import build_report
from mmps.bench.scenarios import RunConfig
from mmps.bench.store import Store, StoreError, run_key
from mmps.bench.sweep import open_executor, run_sweep
from mmps.cli import main

HERE = Path(__file__).resolve().parent


def sweep(store: Store, runs: list[RunConfig], fn=toy_run, workers: int = 2):
    with open_executor(workers=workers) as ex:
        return run_sweep(runs, store, fn, code_version="v", spec_hashes=HASHES, executor=ex, progress=False)


def children() -> list[int]:
    import psutil

    return [p.pid for p in psutil.Process().children(recursive=True)
            if p.status() != psutil.STATUS_ZOMBIE and "resource_tracker" not in " ".join(p.cmdline())]


def test_killed_worker_costs_no_run(tmp_path, monkeypatch):
    monkeypatch.setenv(KILL_FLAG, str(tmp_path / "killed"))
    runs = configs(9) + [RunConfig("ideal", SPEC, "KILL", 1, 10, steps=40)]
    with Store(tmp_path / "s") as st:
        s = sweep(st, runs, killer_run)
        assert (tmp_path / "killed").exists()  # the worker did die
        assert (s.ok, s.failed, s.lost) == (10, 0, 0), s.failures
        keys = [r.key for r in st.rows()]
    assert len(keys) == len(set(keys)) == 10
    assert set(keys) == {run_key(c, "v", "spec0") for c in runs}
    assert children() == []


DRIVER = """
import sys
sys.path.insert(0, {here!r})
from test_bench_sweep import slow_configs, HASHES
from test_bench_toy import toy_run
from mmps.bench.store import Store
from mmps.bench.sweep import open_executor, run_sweep
try:
    with Store({out!r}) as st, open_executor(workers=2) as ex:
        run_sweep(slow_configs(40), st, toy_run, code_version="v", spec_hashes=HASHES, executor=ex, progress=False)
except KeyboardInterrupt:
    sys.exit(143)
"""


def test_sigterm_stops_the_workers_and_keeps_the_store(tmp_path):
    out = tmp_path / "store"
    proc = subprocess.Popen([sys.executable, "-c", textwrap.dedent(DRIVER.format(here=str(HERE), out=str(out)))],
                            start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    try:
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and proc.poll() is None:
            if (out / "results.sqlite").exists():
                try:
                    with Store(out, readonly=True) as st:
                        if st.count() >= 1:
                            break
                except StoreError:  # the driver is still creating it
                    pass
            time.sleep(0.02)
        assert proc.poll() is None, proc.stderr.read().decode()
        proc.send_signal(signal.SIGTERM)  # the driver only: it must stop its workers itself
        assert proc.wait(timeout=90) == 143  # generous: a loaded 2-core machine took over 30 s once
        deadline = time.monotonic() + 10
        while time.monotonic() < deadline:
            try:
                os.killpg(proc.pid, 0)
            except ProcessLookupError:
                break
            time.sleep(0.05)
        else:
            pytest.fail("worker processes outlived the driver")
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(proc.pid, signal.SIGKILL)
    with Store(out) as st:
        done = st.count()
        s = sweep(st, slow_configs(40)[:done + 2])
        assert s.skipped == done and s.ok == 2


def test_damaged_store_is_refused_at_open(tmp_path, capsys):
    with Store(tmp_path) as st:
        sweep(st, configs(6), workers=1)
    db = tmp_path / "results.sqlite"
    data = bytearray(db.read_bytes())
    page = 4096
    for i in range(page + 100, min(len(data), 3 * page), 7):  # scribble over the second and third pages
        data[i] = (data[i] * 31 + 7) % 256
    db.write_bytes(bytes(data))
    for name in ("results.sqlite-wal", "results.sqlite-shm"):
        (tmp_path / name).unlink(missing_ok=True)
    with pytest.raises(StoreError, match="damaged|malformed|not a database"):
        Store(tmp_path)
    assert main(["report", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err and "fresh --out" in err


def test_read_only_store_is_refused_before_any_run(tmp_path, monkeypatch):
    with Store(tmp_path) as st:
        sweep(st, configs(2), workers=1)
    real = sqlite3.connect

    def read_only(path, **kw):  # root ignores file modes: open the file read-only through SQLite instead
        return real(f"file:{path}?mode=ro", uri=True, **kw)

    monkeypatch.setattr(store_module.sqlite3, "connect", read_only)
    with pytest.raises(StoreError, match="read-only"):
        Store(tmp_path)
    assert Store(tmp_path, readonly=True).count() == 2  # reading still works


def test_full_disk_loses_no_computed_run(tmp_path):
    runs = configs(8)
    with Store(tmp_path) as st:
        sweep(st, runs[:2], workers=1)
        pages = st._db.execute("PRAGMA page_count").fetchone()[0]
        st._db.execute(f"PRAGMA max_page_count = {pages}")  # SQLite's own 'database or disk is full'
        with pytest.raises(StoreError, match="disk is full.*saved to") as info:
            sweep(st, runs)
        assert "\n" not in str(info.value)
    salvaged = list(tmp_path.glob("unstored-*.jsonl"))
    assert len(salvaged) == 1
    n_saved = len(salvaged[0].read_text().splitlines())
    assert n_saved >= 1
    with Store(tmp_path) as st:  # the next open imports them
        assert st.count() == 2 + n_saved and not list(tmp_path.glob("unstored-*.jsonl"))
        s = sweep(st, runs)
        assert s.skipped == 2 + n_saved and s.ok == 8 - 2 - n_saved
        keys = [r.key for r in st.rows()]
    assert len(keys) == len(set(keys)) == 8


def test_second_sweep_on_one_store_is_refused(tmp_path):
    with Store(tmp_path) as a, Store(tmp_path) as b, a.lock():
        with pytest.raises(StoreError, match="another sweep .*pid"):
            sweep(b, configs(2), workers=1)
        assert b.count() == 0
    with Store(tmp_path) as b:
        assert sweep(b, configs(2), workers=1).ok == 2


def test_report_skips_damaged_rows_and_counts_them(tmp_path, capsys):
    with Store(tmp_path) as st:
        sweep(st, configs(5), workers=1)
        keys = sorted(st.keys())
        st._db.execute("UPDATE runs SET metrics = '{not json' WHERE key = ?", (keys[0],))
        st._db.execute("UPDATE runs SET metrics = '{\"error_mean\": \"text\"}' WHERE key = ?", (keys[1],))
        st._db.execute("UPDATE runs SET config = '[]' WHERE key = ?", (keys[2],))
        st._db.commit()
    assert main(["report", str(tmp_path)]) == 0
    err = capsys.readouterr().err
    assert "skipped 3 stored row(s)" in err
    assert "3 stored row(s) could not be read" in (tmp_path / "report.md").read_text()
    counts: dict = {}
    build_report(tmp_path, counts)
    assert counts == {"rows": 2, "skipped": 3}
