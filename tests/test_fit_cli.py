"""``mmps fit`` end to end on the vehicle spec with a few samples: files written, reloaded identically,
deterministic for a seed, clear errors for bad options."""

from pathlib import Path

import numpy as np
import pytest
import yaml

from mmps.cli import main
from mmps.fit.constraints import accepts
from mmps.fit.pipeline import FitContext, FitSettings, fit_hybrid_constraint, fit_hybrid_model, load_for_fit
from mmps.spec import dump_hybrid_constraint, dump_hybrid_model, loads

SPEC = Path(__file__).resolve().parents[1] / "specs" / "vehicle.yaml"
SMALL = FitSettings(samples=300, constraint_samples=300, test_samples=200, restarts=2, constraint_restarts=2)


@pytest.fixture(scope="module")
def ctx():
    return FitContext(load_for_fit(SPEC), SMALL)


def _reload(tmp_path: Path, models: dict, constraints: dict):
    """Write the objects as fitted files, reference them from a copy of the spec, load it."""
    raw = yaml.safe_load(SPEC.read_text())
    raw.pop("controllers", None)
    raw["hybrid"] = {"models": {}, "constraints": {}}
    for name, m in models.items():
        path = tmp_path / f"model-{name}.yaml"
        path.write_text(yaml.safe_dump(dump_hybrid_model(m), sort_keys=False))
        raw["hybrid"]["models"][name] = {"file": str(path)}
    for name, c in constraints.items():
        path = tmp_path / f"constraint-{name}.yaml"
        path.write_text(yaml.safe_dump(dump_hybrid_constraint(c), sort_keys=False))
        raw["hybrid"]["constraints"][name] = {"file": str(path)}
    return loads(yaml.safe_dump(raw, sort_keys=False), file=SPEC, allow=[tmp_path])


def test_fitted_objects_reload_and_evaluate_identically(ctx, tmp_path):
    model, report = fit_hybrid_model(ctx, "T")
    assert set(report["held_out_T"]) >= set(ctx.states)
    cons = {k: fit_hybrid_constraint(ctx, k)[0] for k in ("RMP", "REL")}
    p = _reload(tmp_path, {"T": model}, cons)
    rng = np.random.default_rng(0)
    Z = rng.uniform(ctx.lo, ctx.hi, size=(500, len(ctx.lo)))
    for s in ctx.states:
        np.testing.assert_array_equal(p.hybrid_models["T"].outputs[s].evaluate(Z), model.outputs[s].evaluate(Z))
        assert p.hybrid_models["T"].outputs[s].counts == model.outputs[s].counts
    for k, c in cons.items():
        np.testing.assert_array_equal(accepts(p.hybrid_constraints[k], Z), accepts(c, Z))
    assert p.hybrid_models["T"].fit["grid"] == "T"


def test_fit_is_deterministic_for_a_seed(ctx):
    a, _ = fit_hybrid_model(ctx, "S")
    b, _ = fit_hybrid_model(ctx, "S")
    for s in ctx.states:
        np.testing.assert_array_equal(a.outputs[s].plus.A, b.outputs[s].plus.A)
        np.testing.assert_array_equal(a.outputs[s].minus.b, b.outputs[s].minus.b)


def test_cli_writes_files_and_report(tmp_path, capsys):
    rc = main(["fit", str(SPEC), "--model", "R", "--constraints", "BMP,BEL", "--samples", "300",
               "--constraint-samples", "300",
               "--test-samples", "200", "--restarts", "1", "--out", str(tmp_path), "--modes", "vx=1+1,vy=1+1,r=2+1"])
    assert rc == 0
    out = capsys.readouterr().out
    assert "model R" in out and "held-out T grid" in out and "coverage" in out
    m = yaml.safe_load((tmp_path / "model-R.yaml").read_text())
    assert len(m["outputs"]["r"]["plus"]["A"]) == 2 and len(m["outputs"]["r"]["minus"]["A"]) == 1
    assert m["fit"]["report"]["binaries_per_step"] == 2 + 2 + 3
    signs = m["fit"]["report"]["gain_signs_wrong_pct"]  # every state and input, a share or None (no response)
    assert set(signs) == {"vx", "vy", "r"} and all(set(d) == {"Fxf", "Fxr", "delta"} for d in signs.values())
    assert all(v is None or 0 <= v <= 100 for d in signs.values() for v in d.values())
    assert "wrong-signed input gains" in out
    assert "ellipsoids" in yaml.safe_load((tmp_path / "constraint-BEL.yaml").read_text())


def test_cli_names_one_constraint(tmp_path):
    """``--name`` with one ``--constraints`` kind names its file, so a variant sits beside the shipped one."""
    rc = main(["fit", str(SPEC), "--constraints", "BMP", "--name", "BMP3", "--constraint-modes", "BMP=3+1",
               "--constraint-samples", "300", "--test-samples", "200", "--out", str(tmp_path)])
    assert rc == 0 and not (tmp_path / "constraint-BMP.yaml").exists()
    c = yaml.safe_load((tmp_path / "constraint-BMP3.yaml").read_text())
    assert len(c["plus"]["A"]) == 3 and len(c["minus"]["A"]) == 1


@pytest.mark.parametrize("argv,message", [
    (["--model", "Q"], "unknown 'Q'"),
    ([], "nothing to fit"),
    (["--model", "T", "--modes", "vx=0+1"], "counts >= 1"),
    (["--model", "T", "--restarts", "0"], "at least 1"),
    (["--model", "T", "--samples", "10"], "at least 50"),
    (["--model", "T", "--modes", "speed=1+1"], "not states"),
    (["--model", "T", "--domain", "beta_r>1"], "NAME<=LIMIT"),
    (["--model", "T", "--domain", "nope<=1"], "not an output"),
    (["--model", "T", "--mirror", "vx"], "not symmetric"),
    (["--model", "T", "--mirror", "speed"], "not a state or input"),
    (["--model", "T", "--constraints", "BMP", "--name", "X"], "exactly one --model or one --constraints"),
    (["--constraints", "BMP,RMP", "--name", "X"], "exactly one --model or one --constraints"),
])
def test_cli_errors(argv, message, capsys):
    assert main(["fit", str(SPEC), *argv]) == 2
    assert message in capsys.readouterr().err


def test_sweep_rows(ctx):
    from mmps.fit.sweep import sweep_modes

    rows = sweep_modes(ctx, "T", counts=((1, 1), (2, 2)))
    assert [(r["state"], r["modes"]) for r in rows] == [(s, m) for s in ctx.states for m in ("1+1", "2+2")]
    for r in rows:
        assert 0 <= r["T_rmse_pct"] <= r["T_max_pct"] and 0 <= r["man_rmse_pct"] <= r["man_max_pct"]
