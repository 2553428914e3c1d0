"""Guard rails: the size warning names the fixes, `mmps solve` has a default time limit and shows the
solver log with --verbose, a controller's solver name is checked by `mmps validate`."""

from __future__ import annotations

import subprocess
import sys

from conftest import ROOT

from mmps.cli import build_parser, main

SCALAR = str(ROOT / "examples" / "scalar.yaml")


def test_solve_has_a_default_time_limit():
    args = build_parser().parse_args(["solve", SCALAR])
    assert args.time_limit == 60.0


def test_a_big_milp_gets_a_warning_naming_the_fixes(capsys):
    assert main(["solve", SCALAR, "--controller", "exact-diamond", "--horizon", "25", "--time-limit", "5"]) in (0, 1)
    err = capsys.readouterr().err
    assert "225 binaries" in err and "mmps fit" in err and "budget" in err
    assert main(["solve", SCALAR, "--controller", "exact-diamond"]) == 0
    assert "binaries" not in capsys.readouterr().err


def test_verbose_shows_the_solver_log():
    run = subprocess.run([sys.executable, "-m", "mmps", "solve", SCALAR, "--controller", "exact-diamond", "--preset",
                          "paper", "--verbose"], capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert run.returncode == 0, run.stderr
    assert "HiGHS" in run.stdout and "objective" in run.stdout


def test_validate_refuses_an_unknown_solver(tmp_path, capsys):
    text = (ROOT / "examples" / "scalar.yaml").read_text().replace("solver: highs", "solver: hihgs")
    spec = tmp_path / "scalar.yaml"
    spec.write_text(text)
    (tmp_path / "scalar-reference.csv").write_text((ROOT / "examples" / "scalar-reference.csv").read_text())
    assert main(["validate", str(spec)]) == 2
    assert "did you mean 'highs'" in capsys.readouterr().err
