"""Fault injection on spec loading: bad tags, huge numbers and grids, and references outside the spec's folder.

Each case must end in one SpecError naming the place, cheaply (the limits hold before the work starts),
and a marker written in a referenced file must never appear in a message.
"""

from __future__ import annotations

import resource
import time

import pytest
from conftest import MINIMAL

from mmps.cli import main
from mmps.errors import SpecError
from mmps.spec import limits, load, loads
from mmps.spec.limits import MAX_HORIZON

MARKER = "SECRET-MARKER-1b2c"

CSV_SPEC = MINIMAL + """\
model: {kind: continuous, sample_time: 0.05, equations: {x: u}}
mpc:
  horizon: 2
  weights: {states: {x: 1}}
  reference: {csv: ref.csv}
"""


@pytest.mark.parametrize("value,message", [
    ("!!int foo", "tagged !!int is not a valid int"),
    ("!!int ''", "tagged !!int is not a valid int"),
    ("!!int 1.5", "tagged !!int is not a valid int"),
    ("!!float foo", "tagged !!float is not a valid float"),
    ("!!bool foo", "tagged !!bool is not a valid bool"),
    ("1" * 5000, "number written with 5000 characters"),
    ("0x" + "f" * 5000, "number written with 5002 characters"),
    ("2001-13-45", "cannot be read as the YAML type"),
])
def test_bad_scalars_are_spec_errors(value, message):
    with pytest.raises(SpecError, match=message):
        loads(MINIMAL + f"description: {value}\n", file="h.yaml")


def test_integer_beyond_float_range_is_refused():
    with pytest.raises(SpecError, match="magnitude at most"):
        loads(MINIMAL.replace("[-2, 2]", "[-2, " + "9" * 99 + "]"), file="h.yaml")


def _cheap(fn) -> float:
    """Seconds ``fn`` takes; it must not grow the peak memory of this process by 100 MB."""
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    start = time.perf_counter()
    fn()
    elapsed = time.perf_counter() - start
    assert resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - before < 100_000  # kB
    return elapsed


@pytest.mark.parametrize("csv_text,message", [
    ("t,x\n0,0\n1e9,1\n", "limit 100000 points"),             # a 149 GiB grid before the limit
    ("t,x\n0,0\n1e308,1\n", "expected a finite number"),       # beyond the magnitude limit
    ("t,x\n-1e12,0\n1e12,1\n", "limit 100000 points"),
    ("t,x\n0,1e300\n1,0\n", "magnitude at most"),
    ("t,x\n0,\"" + "9" * 200_000 + "\"\n", "not readable as CSV"),  # over csv's field limit
    ("t,x\n0,0\x00\n", "expected a number"),
])
def test_hostile_csv_is_refused_cheaply(write, csv_text, message):
    write("ref.csv", csv_text)
    spec = write("spec.yaml", CSV_SPEC)

    def run():
        with pytest.raises(SpecError, match=message):
            load(spec)

    assert _cheap(run) < 1.0


def test_csv_header_is_never_quoted(write):
    write("ref.csv", f"t,{MARKER}\n0,0\n")
    spec = write("spec.yaml", CSV_SPEC)
    with pytest.raises(SpecError, match="header column 2 is not") as info:
        load(spec)
    assert MARKER not in str(info.value)
    write("ref.csv", f"t,x\n0,{MARKER}\n")
    with pytest.raises(SpecError, match="expected a number") as info:
        load(spec)
    assert MARKER not in str(info.value)


def test_referenced_yaml_content_is_never_quoted(write):
    write("model.yaml", f"{MARKER}: 1\n")
    spec = write("spec.yaml", MINIMAL + "hybrid: {models: {H: {file: model.yaml}}}\n")
    with pytest.raises(SpecError, match="unknown key") as info:
        load(spec)
    assert MARKER not in str(info.value)
    write("model.yaml", f"{MARKER}\n")
    with pytest.raises(SpecError, match="a text of") as info:
        load(spec)
    assert MARKER not in str(info.value)


def test_references_stay_in_the_spec_folder_unless_allowed(tmp_path, capsys, monkeypatch):
    outside = tmp_path / "outside"
    outside.mkdir()
    (outside / "ref.csv").write_text(f"{MARKER},x\n0,0\n")
    (outside / "model.yaml").write_text(f"{MARKER}: 1\n")
    folder = tmp_path / "project"
    folder.mkdir()
    (folder / "a.yaml").write_text(CSV_SPEC.replace("ref.csv", "../outside/ref.csv"))
    (folder / "b.yaml").write_text(MINIMAL + f"hybrid: {{models: {{H: {{file: {outside / 'model.yaml'}}}}}}}\n")
    (folder / "link.csv").symlink_to(outside / "ref.csv")
    (folder / "c.yaml").write_text(CSV_SPEC.replace("ref.csv", "link.csv"))
    monkeypatch.delenv("MMPS_ALLOW_FILES", raising=False)
    for name in ("a.yaml", "b.yaml", "c.yaml"):
        assert main(["validate", str(folder / name)]) == 2
        err = capsys.readouterr().err
        assert "outside the spec's folder" in err and "--allow-files" in err and MARKER not in err
        assert err.count("\n") == 1
    # allowed: the file is read, and its content still not quoted
    assert main(["--allow-files", str(outside), "validate", str(folder / "a.yaml")]) == 2
    err = capsys.readouterr().err
    assert "header column 1 is not" in err and MARKER not in err


def test_horizon_limits_hold_at_load(monkeypatch):
    body = MINIMAL + """\
model: {kind: discrete, equations: {x: "max(x, u) - max(-x, 0.5*u)"}}
hybrid: {models: {H: {outputs: {x: "max(x, u, 0.5*x + u, -x) - max(-x, 0.5*u)"}}}}
controllers: {C: {model: H}}
mpc: {horizon: HORIZON, weights: {states: {x: 1}}, reference: {x: 0}, steps: 5}
"""
    loads(body.replace("HORIZON", "10"))
    with pytest.raises(SpecError, match=f"integer in 1..{MAX_HORIZON}"):
        loads(body.replace("HORIZON", str(MAX_HORIZON + 1)))
    monkeypatch.setattr(limits, "MAX_MODE_STEPS", 50)  # H has 4 + 2 modes: 60 at horizon 10
    with pytest.raises(SpecError, match="limit 50.*at most 8") as info:
        loads(body.replace("HORIZON", "10"), file="h.yaml")
    assert info.value.path == "mpc.horizon"


def test_from_sympy_never_sympifies_a_string(tmp_path):
    import sympy as sp

    from mmps.errors import ExprError
    from mmps.expr import Space
    from mmps.expr.sympy_bridge import from_sympy

    space = Space.of(["x", "u"])
    marker = tmp_path / "pwned"
    for text in (f"__import__('os').system('touch {marker}')", "x.__class__", "exec('1')"):
        with pytest.raises(ExprError):
            from_sympy(text, space)
    assert not marker.exists()
    via_text = from_sympy("max(x, 2*u) - 1", space)
    x, u = sp.symbols("x u", real=True)
    via_sympy = from_sympy(sp.Max(x, 2 * u) - 1, space)
    import numpy as np

    Z = np.random.default_rng(0).uniform(-3, 3, (50, 2))
    assert np.allclose(via_text.evaluate(Z), via_sympy.evaluate(Z))
    with pytest.raises(ExprError, match="expected a sympy expression"):
        from_sympy(b"x", space)
    with pytest.raises(ExprError, match="finite"):
        from_sympy(x + sp.oo, space)


@pytest.mark.parametrize("text,message", [
    ("a: [" + ", ".join(["0"] * 60_000) + "]\n", "more than 50000 values"),
    (MINIMAL + "hybrid: {models: {H: {outputs: {x: 'max(" + ", ".join(f"{i + 1}*x + {i}*u" for i in range(150))
     + ")'}}}}\n", "more than 100 modes in total"),
])
def test_cheap_files_asking_costly_work_are_refused_cheaply(text, message):
    def run():
        with pytest.raises(SpecError, match=message):
            loads(text, file="h.yaml")

    assert _cheap(run) < 1.0
