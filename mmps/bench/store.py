"""The results store: one SQLite file, one row per run, committed as each run finishes.

A row's ``key`` is a hash of the run's canonical configuration, the code version and the spec hash
(:mod:`mmps.bench.versions`), so a rerun of the same sweep finds its finished runs and a changed
controller or spec starts fresh rows. Metrics and per-step series are JSON text. Only the process
that drives a sweep writes (workers return results), so there is never a concurrent writer.
"""

from __future__ import annotations

import hashlib
import json
import math
import sqlite3
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from mmps.bench.scenarios import RunConfig
from mmps.errors import MmpsError

SCHEMA_VERSION = 1
DB_NAME = "results.sqlite"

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


class Store:
    """``Store(folder)`` opens (creating if needed) ``folder/results.sqlite``."""

    def __init__(self, folder: str | Path):
        self.folder = Path(folder)
        self.path = self.folder / DB_NAME
        try:
            self.folder.mkdir(parents=True, exist_ok=True)
            self._db = sqlite3.connect(self.path, timeout=30)
            self._db.execute("PRAGMA journal_mode=WAL")
            self._db.executescript(_SCHEMA)
            got = self._db.execute("SELECT value FROM meta WHERE name = 'schema'").fetchone()
            if got is None:
                self._db.execute("INSERT INTO meta VALUES ('schema', ?)", (str(SCHEMA_VERSION),))
                self._db.commit()
            elif got[0] != str(SCHEMA_VERSION):
                raise MmpsError(f"{self.path}: results store has schema {got[0]}, this mmps writes "
                                f"{SCHEMA_VERSION}; use another --out folder")
        except (OSError, sqlite3.DatabaseError) as exc:
            raise MmpsError(f"cannot open the results store {self.path}: {exc}") from None

    def close(self) -> None:
        self._db.close()

    def __enter__(self) -> Store:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def keys(self) -> set[str]:
        return {k for (k,) in self._db.execute("SELECT key FROM runs")}

    def put(self, key: str, config: RunConfig, code_version: str, spec_hash: str, result: dict[str, Any]) -> None:
        """Insert or replace one run and commit. ``result``: ``status`` (``ok``/``failed``), ``error``,
        ``metrics``, ``series``, ``wall_time``, ``worker``, ``finished_at`` (ISO time)."""
        self._db.execute(
            "INSERT OR REPLACE INTO runs VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)",
            (key, config.scenario, config.controller, config.maneuver, config.horizon, config.mu,
             config.peak_acceleration, config.canonical(), code_version, spec_hash, result["status"],
             result.get("error"), json.dumps(_clean(result.get("metrics") or {}), sort_keys=True),
             json.dumps(_clean(result.get("series") or {}), sort_keys=True), result.get("wall_time"),
             result.get("worker"), result["finished_at"]),
        )
        self._db.commit()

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
        for key, cfg, cv, sh, status, error, metrics, series, wall, worker, at in self._db.execute(sql, args):
            out.append(Row(key, RunConfig.from_dict(json.loads(cfg)), cv, sh, status, error,
                           json.loads(metrics or "{}"), json.loads(series or "{}"), wall, worker, at))
        return out

    def set_meta(self, name: str, value: Any) -> None:
        """Store a JSON value under ``name`` (e.g. the last sweep's engine and wall time)."""
        self._db.execute("INSERT OR REPLACE INTO meta VALUES (?, ?)", (name, json.dumps(_clean(value))))
        self._db.commit()

    def get_meta(self, name: str, default: Any = None) -> Any:
        got = self._db.execute("SELECT value FROM meta WHERE name = ?", (name,)).fetchone()
        return default if got is None else json.loads(got[0])

    def count(self) -> int:
        return int(self._db.execute("SELECT COUNT(*) FROM runs").fetchone()[0])
