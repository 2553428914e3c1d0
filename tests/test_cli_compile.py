"""``mmps compile`` and ``mmps solve``: sizes, clean JSON, exports, clear errors (exit 2)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from mmps.cli import main

ROOT = Path(__file__).resolve().parents[1]
SCALAR = ROOT / "examples" / "scalar.yaml"

TINY = """\
mmps: 1
name: tiny
states:
  x: {bounds: [-5, 5]}
inputs:
  u: {bounds: [-1, 1]}
hybrid:
  models:
    M:
      outputs:
        x:
          plus: {A: [[0.5, 1.0], [1.5, 1.0], [0.2, 1.0]], b: [0.0, -1.0, 0.3]}
          minus: {A: [[0.0, 0.0], [0.5, 0.0]], b: [0.0, -1.5]}
  constraints:
    box: {mmps: "max(0.1*x, -0.1*x, u, -u)", lo: 0, hi: 1}
    ell:
      variables: [x, u]
      ellipsoids:
        - {center: [2.0, 0.0], Q: [[0.111, 0.0], [0.0, 1.0]]}
        - {center: [-2.0, 0.0], Q: [[0.111, 0.0], [0.0, 1.0]]}
        - {center: [0.0, 0.0], Q: [[0.05, 0.0], [0.0, 1.0]]}
mpc:
  horizon: 4
  weights: {states: {x: 1.0}, inputs: {u: 0.1}}
  reference: {x: 0.0}
  initial_state: {x: 2.5}
  steps: 5
"""


@pytest.fixture
def tiny(tmp_path):
    path = tmp_path / "tiny.yaml"
    path.write_text(TINY)
    return path


def _json(capsys, argv):
    assert main(argv) == 0
    out = capsys.readouterr().out
    return json.loads(out)


@pytest.mark.parametrize("target,horizon", [("milp", 4), ("milp", 7), ("miqcp", 3)])
def test_compile_json_reports_sizes_and_the_paper_count(tiny, capsys, target, horizon):
    d = _json(capsys, ["compile", str(tiny), "--target", target, "--horizon", str(horizon), "--json"])
    assert d["target"] == target and d["horizon"] == horizon
    assert d["modes"] == {"x": [3, 2]}
    if target == "milp":
        # box = max(0.1x, -0.1x, u, -u) - max(0): R+ = 4, R- = 1
        assert d["constraint_modes"] == {"box": [4, 1]}
        assert d["binaries"] == d["binaries_expected"] == horizon * (4 + 1 + 3 + 2)
    else:
        assert d["ellipsoids"] == {"ell": 3}
        assert d["binaries"] == d["binaries_expected"] == horizon * (3 + 3 + 2)
    assert d["variables"] > d["binaries"] and d["constraints"] > 0
    assert 0 <= d["big_m"]["min"] < d["big_m"]["max"]  # M = 0 for a constant single mode
    assert d["file"] is None


def test_compile_log_encoding_reports_its_own_count_and_solves_to_the_same_optimum(tiny, capsys):
    d = _json(capsys, ["compile", str(tiny), "--target", "milp", "--encoding", "log", "--json"])
    # ceil(log2 P) per max: box 4 + 1 -> 2 + 0, x 3 + 2 -> 2 + 1
    assert d["encoding"] == "log" and d["binaries"] == d["binaries_expected"] == 4 * (2 + 0 + 2 + 1)
    obj = {}
    for enc in ("onehot", "log"):
        out = _json(capsys, ["solve", str(tiny), "--target", "milp", "--encoding", enc, "--json"])
        assert out["status"] == "optimal"
        obj[enc] = out["objective"]
    assert obj["log"] == pytest.approx(obj["onehot"], rel=1e-6, abs=1e-7)


def test_compile_writes_mps_and_lp(tiny, capsys, tmp_path):
    for suffix in (".mps", ".lp"):
        out = tmp_path / f"m{suffix}"
        d = _json(capsys, ["compile", str(tiny), "-o", str(out), "--json"])
        assert d["file"] == str(out) and out.stat().st_size > 0


def test_compile_human_output_and_m_sources(tiny, capsys):
    assert main(["compile", str(tiny), "--show-m"]) == 0
    out = capsys.readouterr().out
    assert "binaries 40 (paper's formula: 40)" in out
    assert "t0.f[x].max+[0]: M = " in out


def test_solve_json_is_clean_on_stdout_for_every_target(tiny):
    """In a fresh process (HiGHS prints its banner once per process), stdout is one JSON object."""
    for target in ("milp", "miqcp", "nlp"):
        res = subprocess.run([sys.executable, "-m", "mmps", "solve", str(tiny), "--target", target, "--json"],
                             capture_output=True, text=True, cwd=ROOT, timeout=120)
        assert res.returncode == 0, res.stderr
        d = json.loads(res.stdout)
        assert d["status"] in ("optimal", "locally_optimal")
        assert len(d["inputs"]) == 4 and len(d["states"]) == 5
        assert d["states"][0] == [2.5]


def test_compile_json_is_clean_on_stdout_when_writing_a_file(tiny, tmp_path):
    out = tmp_path / "fresh.mps"
    res = subprocess.run([sys.executable, "-m", "mmps", "compile", str(tiny), "-o", str(out), "--json"],
                         capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert res.returncode == 0, res.stderr
    assert json.loads(res.stdout)["file"] == str(out)


def test_solve_milp_and_scip_agree_and_report_modes(tiny, capsys):
    a = _json(capsys, ["solve", str(tiny), "--json"])
    b = _json(capsys, ["solve", str(tiny), "--solver", "scip", "--json"])
    assert a["objective"] == pytest.approx(b["objective"], abs=1e-6)
    assert len(a["active_modes"]) == 4 and set(a["active_modes"][0]) == {"f[x]", "g[box]"}
    c = _json(capsys, ["solve", str(tiny), "--x0", "x=-1.5", "--json"])
    assert c["states"][0] == [-1.5]


def test_solve_human_output(tiny, capsys):
    assert main(["solve", str(tiny), "--time-limit", "10", "--mip-gap", "0.0", "--threads", "1"]) == 0
    out = capsys.readouterr().out
    assert "milp with modebb, horizon 4: optimal" in out and "objective" in out


@pytest.mark.parametrize("argv,message", [
    (["solve", "{tiny}", "--target", "miqcp", "--solver", "highs"], "use --solver scip"),
    (["solve", "{tiny}", "--target", "nlp", "--solver", "highs"], "use --solver ipopt"),
    (["solve", "{tiny}", "--solver", "ipopt"], "use --solver highs or --solver scip"),
    (["solve", "{tiny}", "--x0", "1", "2"], "expected 1 numbers"),
    (["solve", "{tiny}", "--x0", "y=1"], "unknown state 'y'"),
    (["compile", "{tiny}", "--controller", "T-BMP"], "unknown controller 'T-BMP'"),
    (["compile", "{tiny}", "--horizon", "0"], "--horizon: expected a whole number >= 1"),
    (["compile", "{tiny}", "-o", "m.txt"], "must end in .mps or .lp"),
    (["compile", "{tiny}", "--target", "nlp", "-o", "m.lp"], "an NLP cannot be written"),
    (["compile", "/no/such/spec.yaml"], "file not found"),
])
def test_bad_input_exits_2_with_a_clear_message(tiny, capsys, argv, message):
    argv = [a.replace("{tiny}", str(tiny)) for a in argv]
    try:
        rc = main(argv)
    except SystemExit as exc:  # refused by the option parser
        rc = exc.code
    assert rc == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err


def test_unbounded_variable_is_refused_naming_it(tmp_path, capsys):
    path = tmp_path / "unbounded.yaml"
    path.write_text(TINY.replace("u: {bounds: [-1, 1]}", "u: {bounds: [-.inf, 1]}"))
    code = main(["compile", str(path)])
    err = capsys.readouterr().err
    assert code == 2
    assert "['u']" in err or "bounds" in err


@pytest.mark.skipif(not SCALAR.exists(), reason="example not present")
def test_the_scalar_example_compiles_and_solves(capsys):
    d = _json(capsys, ["compile", str(SCALAR), "--json"])
    assert d["binaries"] == d["binaries_expected"]
    s = _json(capsys, ["solve", str(SCALAR), "--json"])
    assert s["status"] == "optimal"


@pytest.mark.skipif(not SCALAR.exists(), reason="example not present")
def test_a_nonlinear_controller_compiles_to_nlp_and_matches_the_exact_milp(capsys):
    """The scalar example's nonlinear model is MMPS and its constraint set is empty for NL-1; the exact
    hybrid MILP with the (inactive here) diamond constraint reaches the same optimum."""
    d = _json(capsys, ["compile", str(SCALAR), "--controller", "NL-1", "--json"])
    assert d["target"] == "nlp" and d["model"] == "nonlinear" and d["binaries"] == 0
    nl = _json(capsys, ["solve", str(SCALAR), "--controller", "NL-1", "--json"])
    milp = _json(capsys, ["solve", str(SCALAR), "--controller", "exact-diamond", "--json"])
    assert nl["status"] == "locally_optimal" and milp["status"] == "optimal"
    assert nl["objective"] == pytest.approx(milp["objective"], abs=1e-5)
    assert main(["compile", str(SCALAR), "--controller", "NL-1", "--target", "milp"]) == 2
    assert "compiles only to --target nlp" in capsys.readouterr().err
