"""Fault injection on the command line: outputs stay in --out, bad options are refused before any work,
one line and exit 2 each."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from mmps.cli import main
from mmps.cli.common import MAX_NAME, safe_name

ROOT = Path(__file__).resolve().parent.parent
SCALAR = ROOT / "examples" / "scalar.yaml"


def run(argv: list[str]) -> int:
    try:
        return main([str(a) for a in argv])
    except SystemExit as exc:  # refused by the option parser
        return int(exc.code)


def one_error_line(capsys) -> str:
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err, err
    return err


@pytest.mark.parametrize("name", ["../../escape", "/etc/passwd", "..", ".hidden", "a/../../b", "x" * 300,
                                  "nul\x00byte", "sp ace", "tab\there", "ünï", "-dash"])
def test_safe_name_stays_one_safe_component(name):
    out = safe_name(name)
    assert "/" not in out and "\0" not in out and out not in ("", ".", "..") and not out.startswith((".", "-"))
    assert len(out) <= MAX_NAME and out.isascii()
    assert safe_name(out) == out  # a safe name is kept as is
    assert safe_name(name + "!") != out  # different names do not clash


@pytest.mark.parametrize("spec_name,label", [("../../escaped", "exact-diamond"), ("x" * 300, "exact-diamond"),
                                             ('"nul\\0here"', "exact-diamond"), ("ok", "../../../label")])
def test_simulate_writes_only_inside_out(tmp_path, capsys, spec_name, label):
    text = SCALAR.read_text().replace("name: scalar", f"name: {spec_name}").replace("exact-diamond:", f"'{label}':")
    spec = tmp_path / "spec" / "s.yaml"
    spec.parent.mkdir()
    spec.write_text(text)
    (spec.parent / "scalar-reference.csv").write_text((ROOT / "examples" / "scalar-reference.csv").read_text())
    out = tmp_path / "deep" / "out"
    assert run(["simulate", spec, "-c", label, "--steps", "2", "--out", out, "--no-progress"]) == 0
    written = sorted(p for p in tmp_path.rglob("*") if p.is_file() and p.parent != spec.parent)
    assert len(written) == 2 and all(p.parent == out for p in written)


def test_out_checked_before_the_loop_and_overwrite_refused(tmp_path, capsys):
    blocker = tmp_path / "file"
    blocker.write_text("")
    argv = ["simulate", SCALAR, "-c", "exact-diamond", "--steps", "2", "--no-progress"]
    assert run(argv + ["--out", blocker]) == 2
    assert "exists and is not a folder" in one_error_line(capsys)
    out = tmp_path / "out"
    assert run(argv + ["--out", out, "--plot"]) == 0
    assert len(list(out.iterdir())) == 3
    capsys.readouterr()
    assert run(argv + ["--out", out]) == 2
    assert "--force" in one_error_line(capsys)
    assert run(argv + ["--out", out, "--force"]) == 0
    assert sorted(p.suffix for p in out.iterdir()) == [".csv", ".json"]  # the stale plot is gone


@pytest.mark.parametrize("argv,message", [
    (["simulate", SCALAR, "-c", "NL-1", "--time-limit", "nan"], "expected a finite number"),
    (["simulate", SCALAR, "-c", "NL-1", "--time-limit", "inf"], "expected a finite number"),
    (["simulate", SCALAR, "-c", "NL-1", "--time-limit", "-1"], "expected seconds >= 0"),
    (["simulate", SCALAR, "-c", "NL-1", "--horizon", "100000"], "horizon in 1..1000"),
    (["simulate", SCALAR, "-c", "NL-1", "--mip-gap", "0.1"], "--mip-gap does not apply to NL controllers"),
    (["simulate", SCALAR, "-c", "NL-1", "--budget", "0.05"], "--budget does not apply to NL controllers"),
    (["simulate", SCALAR, "-c", "exact-diamond", "--jit"], "--jit does not apply to hybrid controllers"),
    (["simulate", SCALAR, "-c", "NL-1", "--mu", "nan"], "expected a finite number"),
    (["compile", SCALAR, "--temperature", "inf"], "expected a finite number"),
    (["compile", SCALAR, "--target", "milp", "--temperature", "0.1"], "--temperature does not apply"),
    (["compile", SCALAR, "--horizon", "100000"], "horizon in 1..1000"),
    (["compile", SCALAR, "-o", "/no/such/folder/m.mps"], "does not exist; create it first"),
    (["solve", SCALAR, "--x0", "9"], "outside the state box [-5, 5]"),
    (["solve", SCALAR, "--x0", "nan"], "outside the state box"),
    (["solve", SCALAR, "--time-limit", "nan"], "expected a finite number"),
    (["solve", SCALAR, "--target", "nlp", "--mip-gap", "0.1"], "--mip-gap does not apply to target nlp"),
    (["bench", "--scheduler", "not an address", "--dry-run"], "expected 'local' or an address"),
    (["bench", "--scheduler", "tcp://host:99999", "--dry-run"], "expected 'local' or an address"),
    (["bench", "--workers", "0", "--dry-run"], "expected a whole number >= 1"),
])
def test_bad_options_are_one_line_exit_2(tmp_path, capsys, argv, message):
    assert run(argv + (["--out", tmp_path / "o"] if argv[0] == "simulate" else [])) == 2
    assert message in one_error_line(capsys)
    assert not (tmp_path / "o").exists() or not any((tmp_path / "o").iterdir())


def test_compile_refuses_to_overwrite_without_force(tmp_path, capsys):
    target = tmp_path / "m.mps"
    assert run(["compile", SCALAR, "-o", target]) == 0
    assert target.is_file()
    capsys.readouterr()
    assert run(["compile", SCALAR, "-o", target]) == 2
    assert "--force" in one_error_line(capsys)
    assert run(["compile", SCALAR, "-o", target, "--force"]) == 0


def test_broken_pipe_is_silent():
    proc = subprocess.Popen([sys.executable, "-m", "mmps", "compile", str(SCALAR), "--show-m"], cwd=ROOT,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, env={"PYTHONPATH": str(ROOT),
                                                                                  "PATH": "/usr/bin:/bin"})
    proc.stdout.close()  # the reader is gone before anything is written
    err = proc.stderr.read().decode()
    proc.wait(timeout=60)
    assert "Traceback" not in err and "BrokenPipe" not in err and err == ""


def test_missing_optional_package_is_one_line(capsys, monkeypatch):
    import mmps.cli.validate as validate

    def needs_a_package(args):
        raise ModuleNotFoundError("No module named 'gurobipy'", name="gurobipy")

    monkeypatch.setattr(validate, "run", needs_a_package)
    assert run(["validate", SCALAR]) == 2
    assert "pip install gurobipy" in one_error_line(capsys)


def test_warnings_are_one_line_each(tmp_path, capsys):
    spec = tmp_path / "s.yaml"
    spec.write_text("mmps: 1\nname: t\nstates:\n  x: {bounds: [-2, 2]}\ninputs:\n  u: {bounds: [-1, 1]}\n"
                    "hybrid:\n  constraints:\n    box: {mmps: 'max(x, -x)/2'}\n")
    assert run(["validate", spec]) == 0
    err = capsys.readouterr().err
    assert err.startswith("mmps validate: warning: ") and err.count("\n") == 1
