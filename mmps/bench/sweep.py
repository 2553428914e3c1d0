"""Run a list of closed-loop runs in parallel and store each as it finishes.

One code path for every engine: a :class:`concurrent.futures.Executor`, either a local
``ProcessPoolExecutor`` (default) or a Dask distributed client's executor when a scheduler address
is given (``"local"`` starts a ``LocalCluster`` on this machine). Each run is one task
``execute(config, run_fn)``; the driving process writes the returned row to the store and commits,
so a killed sweep loses at most the runs in flight and a rerun skips every stored key. A worker that
dies takes only the runs in flight with it (they are submitted again on a fresh pool); SIGTERM stops
the workers like Ctrl-C.
"""

from __future__ import annotations

import concurrent.futures as cf
import contextlib
import multiprocessing
import os
import socket
import threading
import traceback
from collections import deque
from collections.abc import Callable, Iterator
from concurrent.futures.process import BrokenProcessPool
from contextlib import contextmanager
from dataclasses import dataclass, field
from datetime import datetime, timezone
from time import perf_counter
from typing import Any

from mmps.bench.scenarios import RunConfig
from mmps.bench.store import Store, StoreError, run_key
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
    # Ctrl-C reaches the whole process group: the driver stops the workers; a worker must not end a run
    # early and return it as complete
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    _exit_with_parent()


def _exit_with_parent() -> None:
    """A worker ends when its driver is gone, even after SIGKILL (which the driver cannot catch)."""
    import threading
    import time

    parent = os.getppid()

    def watch() -> None:  # an orphan is re-parented: then stop within a second
        while os.getppid() == parent:
            time.sleep(1.0)
        os._exit(1)

    threading.Thread(target=watch, daemon=True, name="mmps-parent-watch").start()


class Terminated(KeyboardInterrupt):
    """SIGTERM reached the driver: stop like Ctrl-C (workers stopped, stored runs kept)."""


#: set by the SIGTERM handler of :func:`open_executor`; :func:`run_sweep` raises :class:`Terminated`
_TERMINATE = threading.Event()
#: how often (s) a waiting sweep looks at that flag
POLL = 0.2


class LocalPool(cf.Executor):
    """A process pool that can be replaced when one of its workers dies (``renew``), so a killed worker
    does not take the rest of the sweep with it. ``workers``: how many runs are in flight at most."""

    def __init__(self, workers: int):
        self.workers = workers
        self._pool = self._new()

    def _new(self) -> cf.ProcessPoolExecutor:
        return cf.ProcessPoolExecutor(max_workers=self.workers, mp_context=multiprocessing.get_context("spawn"),
                                      initializer=_worker_init)

    def submit(self, fn, /, *args, **kwargs) -> cf.Future:
        return self._pool.submit(fn, *args, **kwargs)

    def renew(self) -> None:
        """Replace a broken pool by a fresh one (its dead and surviving workers are stopped)."""
        self.stop()
        self._pool = self._new()

    def stop(self) -> None:
        """Stop every worker now (runs in flight are abandoned)."""
        procs = list((getattr(self._pool, "_processes", None) or {}).values())
        for proc in procs:
            proc.terminate()
        for proc in procs:
            proc.join(timeout=5)
            if proc.is_alive():
                proc.kill()
        # a worker killed while writing its result leaves half a message in the result pipe, and the
        # pool's manager thread (joined at exit) would wait for the rest forever: closing the parent's
        # write end gives it end-of-file, so it sees a broken pool and ends
        pool = self._pool
        with contextlib.suppress(AttributeError, OSError):
            pool._result_queue._writer.close()
        with contextlib.suppress(AttributeError):
            pool._call_queue.cancel_join_thread()
        pool.shutdown(wait=False, cancel_futures=True)

    def shutdown(self, wait: bool = True, *, cancel_futures: bool = False) -> None:
        self._pool.shutdown(wait=wait, cancel_futures=cancel_futures)


@contextmanager
def _sigterm_stops() -> Iterator[None]:
    """While inside: SIGTERM makes :func:`run_sweep` raise :class:`Terminated` within :data:`POLL` seconds
    (so the workers get stopped)."""
    import signal

    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def handler(signum, frame):  # a flag, raised at a safe point of run_sweep: an exception raised here
        _TERMINATE.set()           # could land inside the executor's own locks and hang its shutdown

    _TERMINATE.clear()
    previous = signal.signal(signal.SIGTERM, handler)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


@contextmanager
def open_executor(workers: int = 1, scheduler: str | None = None) -> Iterator[cf.Executor]:
    """A local process pool of ``workers`` processes (:class:`LocalPool`), or the executor of a Dask client
    connected to ``scheduler`` (an address such as ``tcp://host:8786``; ``local``: a new ``LocalCluster`` of
    ``workers`` single-threaded processes). SIGTERM stops the workers and the sweep like Ctrl-C."""
    if scheduler is None:
        with _sigterm_stops():
            ex = LocalPool(workers)
            try:
                yield ex
            except BaseException:
                ex.stop()  # stop runs in flight at once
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
    except (OSError, ValueError, TypeError) as exc:  # unreachable, or an address distributed cannot parse
        raise MmpsError(f"cannot reach the Dask scheduler '{scheduler}': {exc}; start one with "
                        "'dask scheduler' (and 'dask worker ADDRESS'), or omit --scheduler") from None
    try:
        with _sigterm_stops():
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


#: times a run whose worker died is submitted again before it counts as lost
MAX_RETRIES = 1


def run_sweep(configs: list[RunConfig], store: Store, run_fn: RunFn, *, code_version: str,
              spec_hashes: dict[str, str], executor: cf.Executor, force: bool = False,
              progress: bool = True, check_versions: bool = False) -> SweepSummary:
    """Run every config not yet in ``store`` (all of them with ``force``) on ``executor``.

    ``spec_hashes`` maps each config's ``spec`` to its hash (:func:`mmps.bench.versions.spec_hash`).
    Rows are written in the order runs finish, under the store's lock (a second sweep on the store is
    refused). On an executor with ``workers`` (the local pool) at most that many runs are in flight; when
    a worker dies the pool is replaced, the runs in flight are submitted again (up to
    :data:`MAX_RETRIES` times, then counted ``lost``) and the others were never submitted, so nothing else
    is touched. A run refused by its worker (other versions) is ``lost`` and not stored, so the next sweep
    retries it. When the store cannot take a row (disk full, read-only) the sweep stops submitting, waits
    for the runs in flight, saves every computed row beside the store (imported at the next open) and
    raises one :class:`StoreError`. ``check_versions``: workers refuse runs when their code version or
    the spec's current hash differ from the sweep's.
    """
    with store.lock():
        return _sweep(configs, store, run_fn, code_version, spec_hashes, executor, force, progress, check_versions)


def _sweep(configs, store, run_fn, code_version, spec_hashes, executor, force, progress, check_versions):
    t0 = perf_counter()
    keyed = [(run_key(c, code_version, spec_hashes[c.spec]), c) for c in configs]
    unique = list(dict(keyed).items())  # the same run listed twice runs once
    stored = set() if force else store.keys()
    pending = deque((k, c) for k, c in unique if k not in stored)
    summary = SweepSummary(total=len(unique), skipped=len(unique) - len(pending))
    bar = _bar(len(unique), summary.skipped, progress)
    window = getattr(executor, "workers", None) or max(len(pending), 1)
    renew = getattr(executor, "renew", None)
    inflight: dict[cf.Future, tuple[str, RunConfig]] = {}
    tries: dict[str, int] = {}
    unsaved: list[dict[str, Any]] = []
    failure: StoreError | None = None

    def fill() -> bool:
        """Submit up to the window; False when the pool turned out broken (the run goes back in line)."""
        while pending and len(inflight) < window and failure is None:
            k, c = pending.popleft()
            expect = (code_version, spec_hashes[c.spec]) if check_versions else None
            try:
                inflight[executor.submit(execute, c.to_dict(), run_fn, expect)] = (k, c)
            except BrokenProcessPool:
                pending.appendleft((k, c))
                return False
        return True

    def replace_pool() -> None:
        """The rest of a broken pool: results that made it are recorded, the others go back in line."""
        for fut in list(inflight):
            key, config = inflight.pop(fut)
            if fut.done() and not fut.cancelled() and fut.exception() is None:
                record(key, config, fut.result())
            else:
                retry(key, config, tries, pending, lose)
        renew()

    def lose(config: RunConfig, why: str) -> None:
        summary.lost += 1
        summary.failures.append(f"{config.label()}: {why}")
        if bar is not None:
            bar.update(1)

    def record(key: str, config: RunConfig, result: dict[str, Any]) -> None:
        nonlocal failure
        if result["status"] == "refused":  # other versions: no row, a rerun retries
            lose(config, f"refused ({result['error']})")
            return
        if failure is None:
            try:
                store.put(key, config, code_version, spec_hashes[config.spec], result)
            except StoreError as exc:
                failure = exc
                pending.clear()  # not started: a rerun does them
        if failure is not None:
            unsaved.append({"key": key, "config": config.to_dict(), "code_version": code_version,
                            "spec_hash": spec_hashes[config.spec], "result": result})
        if result["status"] == "ok":
            summary.ok += 1
        else:
            summary.failed += 1
            summary.failures.append(f"{config.label()}: {result['error'].splitlines()[0]}")
        if bar is not None:
            bar.update(1)
            bar.set_postfix(failed=summary.failed + summary.lost, refresh=False)

    try:
        while not fill() and renew is not None:
            replace_pool()
        while inflight:
            done, _ = cf.wait(inflight, timeout=POLL, return_when=cf.FIRST_COMPLETED)
            if _TERMINATE.is_set():
                raise Terminated()
            broken = False
            for fut in done:
                key, config = inflight.pop(fut)
                try:
                    result = fut.result()
                except BrokenProcessPool:
                    broken = True
                    retry(key, config, tries, pending, lose)
                    continue
                except Exception as exc:  # noqa: BLE001 - the worker died or the task was cancelled
                    lose(config, f"lost ({type(exc).__name__}: {exc})")
                    continue
                record(key, config, result)
            if broken and renew is not None:
                replace_pool()
            while not fill() and renew is not None:
                replace_pool()
    except BaseException:
        for fut in inflight:
            fut.cancel()
        raise
    finally:
        if bar is not None:
            bar.close()
    summary.wall_time = perf_counter() - t0
    if failure is not None:
        saved = store.salvage(unsaved)
        raise StoreError(f"{failure}. {len(unsaved)} computed run(s) saved to {saved} (imported into the store at "
                         "the next mmps bench on this --out); runs not started were not run")
    return summary


def retry(key: str, config: RunConfig, tries: dict[str, int], pending: deque, lose: Callable) -> None:
    """Queue a run whose worker died again (first in line), or count it lost after :data:`MAX_RETRIES`."""
    tries[key] = tries.get(key, 0) + 1
    if tries[key] > MAX_RETRIES:
        lose(config, f"lost (its worker died {tries[key]} times)")
    else:
        pending.appendleft((key, config))


def _bar(total: int, done: int, enabled: bool):
    if not enabled:
        return None
    from tqdm import tqdm

    return tqdm(total=total, initial=done, unit="run", desc="mmps bench", dynamic_ncols=True, smoothing=0.1)
