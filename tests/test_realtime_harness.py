"""The real-time benchmark script runs end to end on a small synthetic case (no timing checked)."""

import importlib.util
from pathlib import Path

import pytest

SCRIPT = Path(__file__).resolve().parents[1] / "benchmarks" / "realtime.py"
HULL = SCRIPT.with_name("hull_formulation.py")


def _load(script: Path = SCRIPT):
    spec = importlib.util.spec_from_file_location(script.stem + "_benchmark", script)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_harness_prints_one_row_per_path_and_the_budget_check(capsys, tmp_path):
    mod = _load()
    out_json = tmp_path / "rows.json"
    assert mod.main(["--synthetic", "--modes", "2,1", "--constraint-modes", "2,1", "--horizons", "2",
                     "--steps", "3", "--paths", "paper,fast,rt,pyomo,cvxpy", "--check-rt", "--json",
                     str(out_json)]) == 0
    out = capsys.readouterr().out
    rows = [line for line in out.splitlines() if line.startswith("| SYN |")]
    assert [r.split("|")[3].strip() for r in rows[:5]] == ["paper", "fast", "rt", "pyomo", "cvxpy"]
    assert len(rows) == 6  # and the suboptimality row of path rt
    import json

    data = json.loads(out_json.read_text())
    for r in data:  # every exact path proves its optimum; the budgeted one is never below the optimum
        # by more than the solvers' relative MIP gap (1e-4: "optimal" means within it)
        assert r["fallbacks"] == 0
        if r["path"] != "rt":
            assert set(r["statuses"]) == {"optimal"}, r["path"]
        else:
            assert r["rt_checked"] == 3 and r["rt_subopt_mean"] >= -1e-4


def test_harness_refuses_missing_controllers_with_the_fix(tmp_path):
    mod = _load()
    with pytest.raises(SystemExit, match="--synthetic"):
        mod.main(["--controllers", "NOPE", "--horizons", "2", "--steps", "1"])


def test_hull_benchmark_gives_the_big_m_optimum_with_a_tighter_relaxation(capsys):
    """The convex-hull rows are an exact second formulation: same MILP optimum at every step, and an
    LP relaxation never weaker than big-M's (an independent check of the encoding)."""
    assert _load(HULL).main(["--horizon", "3", "--steps", "3"]) == 0
    out = capsys.readouterr().out
    rows = [[c.strip() for c in line.split("|")[1:-1]] for line in out.splitlines()
            if line[:3] in ("| 0", "| 1", "| 2")]
    assert len(rows) == 3
    for r in rows:
        lp_b, lp_h, j_b, j_h = float(r[1]), float(r[2]), float(r[7]), float(r[8])
        assert lp_h >= lp_b - 1e-7 and j_h == pytest.approx(j_b, rel=1e-5, abs=1e-6)
        assert lp_h <= j_h + 1e-6


def test_harness_writes_rows_as_it_goes_and_resumes(capsys, tmp_path):
    mod = _load()
    out_json = tmp_path / "rows.json"
    common = ["--synthetic", "--modes", "2,1", "--constraint-modes", "2,1", "--horizons", "2", "--steps", "2",
              "--json", str(out_json)]
    assert mod.main(common + ["--paths", "fast"]) == 0
    import json

    first = json.loads(out_json.read_text())
    assert [r["path"] for r in first] == ["fast"]
    assert mod.main(common + ["--paths", "fast,rt", "--resume"]) == 0
    rows = json.loads(out_json.read_text())
    assert [r["path"] for r in rows] == ["fast", "rt"]
    assert rows[0]["step_ms"] == first[0]["step_ms"]  # kept, not re-run
    capsys.readouterr()
