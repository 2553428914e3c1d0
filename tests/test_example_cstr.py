"""The second application (examples/cstr) end to end in YAML alone, at reduced size: `mmps fit`,
`mmps compile`, `mmps simulate` with a hybrid and an NL controller (plots included); and the shipped
fitted files load."""

from __future__ import annotations

import json
import shutil

import pytest
from conftest import ROOT

from mmps.cli import main
from mmps.spec import load

APP = ROOT / "examples" / "cstr"


def test_the_shipped_spec_and_fitted_files_load():
    p = load(APP / "cstr.yaml")
    assert p.hybrid_models["T"].modes == {"C": (2, 2), "T": (2, 2)}
    assert set(p.controllers) == {"T-RMP", "T-BMP", "NL-1"}


@pytest.mark.slow
def test_the_pipeline_at_reduced_size(tmp_path, capsys):
    for name in ("cstr.yaml", "reference.csv"):
        shutil.copy(APP / name, tmp_path / name)
    spec = str(tmp_path / "cstr.yaml")
    assert main(["fit", spec, "--model", "T", "--constraints", "RMP,BMP", "--domain", "none", "--mirror", "none",
                 "--samples", "600", "--constraint-samples", "300", "--test-samples", "200", "--restarts", "1"]) == 0
    assert (tmp_path / "fitted" / "model-T.yaml").is_file() and (tmp_path / "fitted" / "constraint-BMP.yaml").is_file()
    capsys.readouterr()
    assert main(["compile", spec, "--controller", "T-RMP", "--horizon", "3", "--json"]) == 0
    info = json.loads(capsys.readouterr().out)
    assert info["binaries"] == info["binaries_expected"] == 3 * (8 + 3)
    out = tmp_path / "out"
    for controller in ("T-RMP", "NL-1"):
        assert main(["simulate", spec, "--controller", controller, "--horizon", "3", "--steps", "4", "--out", str(out),
                     "--plot", "--no-progress", "--json"]) == 0
        summary = json.loads(capsys.readouterr().out)
        assert summary["metrics"]["steps"] == 4 and summary["metrics"]["fallbacks"] == 0
        assert (out / f"cstr-{controller}-Np3-time.png").is_file()
