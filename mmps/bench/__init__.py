"""The paper's benchmark: scenarios, sweeps on local processes or Dask, the SQLite results store,
tables, figures and the report."""

from mmps.bench.scenarios import RunConfig, Scenario, ScenarioFile, expand, load_scenarios, quick_variant, select
from mmps.bench.store import Row, Store, run_key
from mmps.bench.sweep import SweepSummary, execute, open_executor, run_sweep
from mmps.bench.versions import code_version, spec_hash

__all__ = [
    "RunConfig", "Scenario", "ScenarioFile", "expand", "load_scenarios", "quick_variant", "select", "Row", "Store",
    "run_key", "SweepSummary", "execute", "open_executor", "run_sweep", "code_version", "spec_hash",
]
