"""The results store: one SQLite file, one row per run, committed as each run finishes.

A row's ``key`` is a hash of the run's canonical configuration, the code version and the spec hash
(:mod:`mmps.bench.versions`), so a rerun of the same sweep finds its finished runs and a changed
controller or spec starts fresh rows. Metrics and per-step series are JSON text. Only the process
that drives a sweep writes (workers return results), and a lock file keeps a second sweep off the same
store. Every SQLite failure is a one-line :class:`StoreError` with the fix; runs computed when the
store cannot take them are saved as JSON lines and imported at the next open.
"""

from __future__ import annotations

import fcntl
import hashlib
import json
import math
import os
import socket
import sqlite3
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

from mmps.bench.scenarios import RunConfig
from mmps.errors import MmpsError

SCHEMA_VERSION = 1
DB_NAME = "results.sqlite"
LOCK_NAME = "sweep.lock"
#: rows a failed write saved beside the store (imported at the next writable open)
SALVAGE_PREFIX = "unstored-"

_SCHEMA = """
CREATE TABLE IF NOT EXISTS meta (name TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS runs (
    key TEXT PRIMARY KEY,
    scenario TEXT NOT NULL, controller TEXT NOT NULL, maneuver INTEGER NOT NULL, horizon INTEGER NOT NULL,
    mu REAL, peak_acceleration REAL,
    config TEXT NOT NULL,
    code_version TEXT NOT NULL, spec_hash TEXT NOT NULL,
    status TEXT NOT NULL CHECK (status IN ('ok', 'failed')),
    error TEXT,
    metrics TEXT, series TEXT,
    wall_time REAL, worker TEXT, finished_at TEXT NOT NULL
);
CREATE INDEX IF NOT EXISTS runs_scenario ON runs (scenario, controller, maneuver);
"""


def run_key(config: RunConfig, code_version: str, spec_hash: str) -> str:
    """24 hex digits of ``sha256(canonical config | code version | spec hash)``; the spec enters by its
    hash, not its path, so a moved checkout still finds its stored runs."""
    d = config.to_dict()
    d.pop("spec")
    text = f"{json.dumps(d, sort_keys=True, separators=(',', ':'))}|{code_version}|{spec_hash}"
    return hashlib.sha256(text.encode()).hexdigest()[:24]


def _clean(value: Any) -> Any:
    """JSON-safe copy: numpy scalars/arrays to Python, NaN/inf to None (JSON has neither)."""
    if hasattr(value, "tolist"):
        value = value.tolist()
    if isinstance(value, dict):
        return {str(k): _clean(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_clean(v) for v in value]
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


@dataclass
class Row:
    """A stored run."""

    key: str
    config: RunConfig
    code_version: str
    spec_hash: str
    status: str
    error: str | None
    metrics: dict[str, Any]
    series: dict[str, Any]
    wall_time: float | None
    worker: str | None
    finished_at: str


class StoreError(MmpsError):
    """The store cannot be read or written (damaged, read-only, disk full, locked by another sweep)."""


#: what to do about each kind of SQLite failure, by the words of its message
_FIXES = (("readonly", "the store is read-only: make the file and its folder writable, or use another --out"),
          ("disk is full", "the disk is full: free space and rerun (stored runs are kept)"),
          ("malformed", "the store is damaged: move it aside and rerun the sweep into a fresh --out"),
          ("not a database", "the file is not a results store: use another --out"),
          ("locked", "another process holds the store: wait for it, or use another --out"))


def store_error(path: Path, exc: Exception) -> StoreError:
    """A one-line :class:`StoreError` for a SQLite / OS failure on ``path``, with the fix."""
    text = str(exc)
    fix = next((f for words, f in _FIXES if words in text.lower()), "check the file and its folder")
    return StoreError(f"results store {path}: {text}; {fix}")


class Store:
    """``Store(folder)`` opens (creating if needed) ``folder/results.sqlite``, checks it (``PRAGMA quick_check``)
    and, unless ``readonly``, that it can be written and imports the runs a failed write saved beside it."""

    def __init__(self, folder: str | Path, readonly: bool = False):
        self.folder = Path(folder)
        self.path = self.folder / DB_NAME
        #: rows :meth:`rows` could not read (damaged JSON or configuration), counted by the report
        self.skipped = 0
        try:
            if readonly and not self.path.is_file():
                raise StoreError(f"{self.folder}: no results store ({DB_NAME}); run mmps bench --out {self.folder}")
            self.folder.mkdir(parents=True, exist_ok=True)
            self._db = sqlite3.connect(self.path, timeout=30)
            check = [r[0] for r in self._db.execute("PRAGMA quick_check").fetchall()]
            if check != ["ok"]:
                raise StoreError(f"results store {self.path} is damaged ({check[0]}); move it aside and rerun the "
                                 "sweep into a fresh --out")
            if not readonly:
                self._db.execute("PRAGMA journal_mode=WAL")
                self._db.executescript(_SCHEMA)
                # can we write? refused now, not after a run was computed
                self._db.execute("INSERT OR REPLACE INTO meta VALUES ('write_probe', '1')")
                self._db.rollback()
            got = self._db.execute("SELECT value FROM meta WHERE name = 'schema'").fetchone()
            if got is None and not readonly:  # OR IGNORE: another process may open a new store at once
                self._db.execute("INSERT OR IGNORE INTO meta VALUES ('schema', ?)", (str(SCHEMA_VERSION),))
                self._db.commit()
                got = self._db.execute("SELECT value FROM meta WHERE name = 'schema'").fetchone()
            if got is not None and got[0] != str(SCHEMA_VERSION):
                raise StoreError(f"{self.path}: results store has schema {got[0]}, this mmps writes "
                                 f"{SCHEMA_VERSION}; use another --out folder")
        except StoreError:
            raise
        except (OSError, sqlite3.Error) as exc:
            raise store_error(self.path, exc) from None
        if not readonly:
            self._import_salvage()

    @contextmanager
    def lock(self) -> Iterator[None]:
        """Hold ``folder/sweep.lock`` for one sweep: a second sweep on the same store is refused."""
        path = self.folder / LOCK_NAME
        fh = path.open("a+")
        try:
            fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            fh.seek(0)
            holder = fh.read().strip() or "another process"
            fh.close()
            raise StoreError(f"{self.folder}: another sweep ({holder}) is writing this store; wait for it to end, "
                             "or use another --out") from None
        fh.seek(0)
        fh.truncate()
        fh.write(f"pid {os.getpid()} on {socket.gethostname()}")
        fh.flush()
        try:
            yield
        finally:
            fh.close()  # releases the lock

    def salvage(self, rows: list[dict[str, Any]]) -> Path:
        """Save rows that could not be stored as JSON lines (beside the store, else in the temp folder);
        the next writable open imports them."""
        text = "".join(json.dumps(_clean(r), sort_keys=True) + "\n" for r in rows)
        name = f"{SALVAGE_PREFIX}{datetime.now(timezone.utc):%Y%m%dT%H%M%S}-{os.getpid()}.jsonl"
        for folder in (self.folder, Path(tempfile.gettempdir())):
            try:
                (folder / name).write_text(text)
                return folder / name
            except OSError:
                continue
        raise StoreError(f"cannot save {len(rows)} computed runs anywhere (the store's folder and the temp folder "
                         "are not writable or full)")

    def _import_salvage(self) -> None:
        for file in sorted(self.folder.glob(f"{SALVAGE_PREFIX}*.jsonl")):
            try:
                rows = [json.loads(line) for line in file.read_text().splitlines() if line.strip()]
                for r in rows:
                    self.put(r["key"], RunConfig.from_dict(r["config"]), r["code_version"], r["spec_hash"],
                             r["result"])
            except (ValueError, KeyError, TypeError):
                continue  # not ours or damaged: left in place for a person to look at
            file.unlink()

    def close(self) -> None:
        self._db.close()

    def __enter__(self) -> Store:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def _run(self, sql: str, args: tuple = (), commit: bool = False) -> list[tuple]:
        """Execute one statement; every SQLite failure becomes a :class:`StoreError` naming the fix."""
        try:
            out = self._db.execute(sql, args).fetchall()
            if commit:
                self._db.commit()
            return out
        except sqlite3.Error as exc:
            raise store_error(self.path, exc) from None

    def keys(self) -> set[str]:
        return {k for (k,) in self._run("SELECT key FROM runs")}

    def put(self, key: str, config: RunConfig, code_version: str, spec_hash: str, result: dict[str, Any]) -> None:
        """Insert or replace one run and commit. ``result``: ``status`` (``ok``/``failed``), ``error``,
        ``metrics``, ``series``, ``wall_time``, ``worker``, ``finished_at`` (ISO time)."""
        self._run(
            "INSERT OR REPLACE INTO runs VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)",
            (key, config.scenario, config.controller, config.maneuver, config.horizon, config.mu,
             config.peak_acceleration, config.canonical(), code_version, spec_hash, result["status"],
             result.get("error"), json.dumps(_clean(result.get("metrics") or {}), sort_keys=True),
             json.dumps(_clean(result.get("series") or {}), sort_keys=True), result.get("wall_time"),
             result.get("worker"), result["finished_at"]),
            commit=True,
        )

    def rows(self, scenario: str | None = None) -> list[Row]:
        """All rows (of one scenario), in a stable order."""
        sql = ("SELECT key, config, code_version, spec_hash, status, error, metrics, series, wall_time, worker, "
               "finished_at FROM runs")
        args: tuple = ()
        if scenario is not None:
            sql += " WHERE scenario = ?"
            args = (scenario,)
        sql += " ORDER BY scenario, controller, maneuver, horizon, mu, peak_acceleration, key"
        out = []
        self.skipped = 0
        for key, cfg, cv, sh, status, error, metrics, series, wall, worker, at in self._run(sql, args):
            try:
                row = Row(key, RunConfig.from_dict(json.loads(cfg)), cv, sh, status, error,
                          json.loads(metrics or "{}"), json.loads(series or "{}"), wall, worker, at)
                if not isinstance(row.metrics, dict) or not isinstance(row.series, dict):
                    raise TypeError("metrics and series must be mappings")
            except (ValueError, KeyError, TypeError, AttributeError):
                self.skipped += 1  # a damaged row: the report counts it and goes on
                continue
            out.append(row)
        return out

    def set_meta(self, name: str, value: Any) -> None:
        """Store a JSON value under ``name`` (e.g. the last sweep's engine and wall time)."""
        self._run("INSERT OR REPLACE INTO meta VALUES (?, ?)", (name, json.dumps(_clean(value))), commit=True)

    def get_meta(self, name: str, default: Any = None) -> Any:
        got = self._run("SELECT value FROM meta WHERE name = ?", (name,))
        try:
            return default if not got else json.loads(got[0][0])
        except ValueError:
            return default

    def count(self) -> int:
        return int(self._run("SELECT COUNT(*) FROM runs")[0][0])
