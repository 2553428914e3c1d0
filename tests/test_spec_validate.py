"""``mmps validate``: one summary line and exit 0, or one clear error line and exit 2."""

from __future__ import annotations

from conftest import EXAMPLES, MINIMAL

from mmps.cli import main


def test_validate_ok(capsys):
    assert main(["validate", str(EXAMPLES / "scalar.yaml")]) == 0
    out = capsys.readouterr().out.strip().splitlines()
    assert len(out) == 1
    assert out[0].startswith("ok scalar: 1 states (x); 1 inputs (u); model discrete;")
    assert "hybrid model exact (modes x 2+2)" in out[0]
    assert "hybrid constraint ellipses (2 ellipsoids)" in out[0]


def test_validate_error_exit_2(write, capsys):
    spec = write("bad.yaml", MINIMAL + "model: {kind: discrete, equations: {x: 'x + uu'}}\n")
    assert main(["validate", str(spec)]) == 2
    err = capsys.readouterr().err.strip()
    assert err == (f"mmps validate: error: {spec}: model.equations.x: unknown name 'uu' in 'x + uu'; "
                   "did you mean 'u'? (line 7)")
    assert "Traceback" not in err


def test_validate_missing_file(capsys, tmp_path):
    assert main(["validate", str(tmp_path / "nope.yaml")]) == 2
    assert "file not found" in capsys.readouterr().err
