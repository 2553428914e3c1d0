"""Run a list of closed-loop runs in parallel and store each as it finishes.

One code path for every engine: a :class:`concurrent.futures.Executor`, either a local
``ProcessPoolExecutor`` (default) or a Dask distributed client's executor when a scheduler address
is given (``"local"`` starts a ``LocalCluster`` on this machine). Each run is one task
``execute(config, run_fn)``; the driving process writes the returned row to the store and commits,
so a killed sweep loses at most the runs in flight and a rerun skips every stored key.
"""

from __future__ import annotations

import concurrent.futures as cf
import multiprocessing
import os
import socket
import traceback
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from datetime import datetime, timezone
from time import perf_counter
from typing import Any

from mmps.bench.scenarios import RunConfig
from mmps.bench.store import Store, run_key
from mmps.errors import MmpsError

RunFn = Callable[[dict[str, Any]], dict[str, Any]]


def execute(config: dict[str, Any], run_fn: RunFn, expect: tuple[str, str] | None = None) -> dict[str, Any]:
    """The task a worker runs: ``run_fn(config)`` -> ``{metrics, series}``; an exception becomes a
    ``failed`` result carrying its message and traceback (a failing run never stops a sweep).
    ``expect``: the driver's ``(code version, spec hash)``; a worker that runs other code or sees
    another spec (e.g. refitted models since the sweep started) refuses the run, so no row is stored
    under versions it was not computed with."""
    t0 = perf_counter()
    refusal = _refusal(config, expect) if expect is not None else None
    if refusal is not None:
        return {"status": "refused", "error": refusal, "metrics": {}, "series": {}, "wall_time": 0.0,
                "worker": f"{socket.gethostname()}:{os.getpid()}", "finished_at": _now()}
    try:
        out = run_fn(config)
        result: dict[str, Any] = {"status": "ok", "error": None, "metrics": out.get("metrics", {}),
                                  "series": out.get("series", {})}
    except Exception as exc:  # noqa: BLE001 - stored as the run's outcome
        tb = traceback.format_exc(limit=8)
        result = {"status": "failed", "error": f"{type(exc).__name__}: {exc}\n{tb}", "metrics": {}, "series": {}}
    result["wall_time"] = perf_counter() - t0
    result["worker"] = f"{socket.gethostname()}:{os.getpid()}"
    result["finished_at"] = _now()
    return result


def _now() -> str:
    return datetime.now(timezone.utc).isoformat(timespec="seconds")


def _refusal(config: dict[str, Any], expect: tuple[str, str]) -> str | None:
    from mmps.bench.versions import code_version, spec_hash

    if code_version() != expect[0]:
        return (f"this worker runs mmps {code_version()}, the sweep expects {expect[0]}: install the same code on "
                "every worker and restart them")
    if spec_hash(config["spec"]) != expect[1]:
        return f"the spec {config['spec']} (or a file it references) changed since the sweep started; rerun it"
    return None


def _worker_init() -> None:
    # one thread per run: the parallelism is across runs
    for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ.setdefault(var, "1")


@contextmanager
def open_executor(workers: int = 1, scheduler: str | None = None) -> Iterator[cf.Executor]:
    """A local process pool of ``workers`` processes, or the executor of a Dask client connected to
    ``scheduler`` (an address such as ``tcp://host:8786``; ``local``: a new ``LocalCluster`` of
    ``workers`` single-threaded processes)."""
    if scheduler is None:
        ex = cf.ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("spawn"),
                                    initializer=_worker_init)
        try:
            yield ex
        except BaseException:
            for proc in list(getattr(ex, "_processes", {}).values()):  # stop runs in flight at once
                proc.terminate()
            ex.shutdown(wait=False, cancel_futures=True)
            raise
        ex.shutdown(wait=True)
        return
    try:
        from distributed import Client, LocalCluster
    except ImportError:  # pragma: no cover - a declared dependency
        raise MmpsError("--scheduler needs dask distributed: pip install 'dask[distributed]'") from None
    cluster = None
    try:
        if scheduler == "local":
            cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                   dashboard_address=None)
            client = Client(cluster)
        else:
            client = Client(scheduler, timeout=10)
    except OSError as exc:
        raise MmpsError(f"cannot reach the Dask scheduler '{scheduler}': {exc}; start one with "
                        "'dask scheduler' (and 'dask worker ADDRESS'), or omit --scheduler") from None
    try:
        yield client.get_executor(pure=False)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


@dataclass
class SweepSummary:
    """What a sweep did: totals, and the failed runs' labels and first error lines."""

    total: int
    skipped: int = 0
    ok: int = 0
    failed: int = 0
    lost: int = 0
    wall_time: float = 0.0
    failures: list[str] = field(default_factory=list)


def run_sweep(configs: list[RunConfig], store: Store, run_fn: RunFn, *, code_version: str,
              spec_hashes: dict[str, str], executor: cf.Executor, force: bool = False,
              progress: bool = True, check_versions: bool = False) -> SweepSummary:
    """Run every config not yet in ``store`` (all of them with ``force``) on ``executor``.

    ``spec_hashes`` maps each config's ``spec`` to its hash (:func:`mmps.bench.versions.spec_hash`).
    Rows are written in the order runs finish; a task that dies without a result (a crashed worker)
    or is refused by its worker (other versions) is counted as ``lost`` and not stored, so the next
    sweep retries it. ``check_versions``: workers
    refuse runs when their code version or the spec's current hash differ from the sweep's.
    """
    t0 = perf_counter()
    keyed = [(run_key(c, code_version, spec_hashes[c.spec]), c) for c in configs]
    unique = list(dict(keyed).items())  # the same run listed twice runs once
    stored = set() if force else store.keys()
    todo = [(k, c) for k, c in unique if k not in stored]
    summary = SweepSummary(total=len(unique), skipped=len(unique) - len(todo))
    bar = _bar(len(unique), summary.skipped, progress)
    futures = {executor.submit(execute, c.to_dict(), run_fn,
                               (code_version, spec_hashes[c.spec]) if check_versions else None): (k, c)
               for k, c in todo}
    try:
        for fut in cf.as_completed(futures):
            key, config = futures[fut]
            result = None
            try:
                result = fut.result()
            except Exception as exc:  # noqa: BLE001 - the worker died or the task was cancelled
                summary.lost += 1
                summary.failures.append(f"{config.label()}: lost ({type(exc).__name__}: {exc})")
            if result is not None and result["status"] == "refused":  # other versions: no row, a rerun retries
                summary.lost += 1
                summary.failures.append(f"{config.label()}: refused ({result['error']})")
                result = None
            if result is not None:
                store.put(key, config, code_version, spec_hashes[config.spec], result)
                if result["status"] == "ok":
                    summary.ok += 1
                else:
                    summary.failed += 1
                    summary.failures.append(f"{config.label()}: {result['error'].splitlines()[0]}")
            if bar is not None:
                bar.update(1)
                bar.set_postfix(failed=summary.failed + summary.lost, refresh=False)
    except BaseException:
        for fut in futures:
            fut.cancel()
        raise
    finally:
        if bar is not None:
            bar.close()
    summary.wall_time = perf_counter() - t0
    return summary


def _bar(total: int, done: int, enabled: bool):
    if not enabled:
        return None
    from tqdm import tqdm

    return tqdm(total=total, initial=done, unit="run", desc="mmps bench", dynamic_ncols=True, smoothing=0.1)
