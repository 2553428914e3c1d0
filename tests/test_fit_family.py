"""``mmps fit --bands``: one member per band of a state, each fitted inside its band widened by the margin,
bit-identical for a seed; the family's errors are the members' errors where each predicts; the written
files load as a family; bad options are refused in one line."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from mmps.cli import main
from mmps.fit.family import HELD_OUT_SEED, band_limits, family_errors, fit_family, held_out_errors
from mmps.fit.model import model_errors
from mmps.fit.multistep import rollout_errors
from mmps.fit.pipeline import FitContext, FitSettings, fit_hybrid_model, horizon_summary, load_for_fit
from mmps.spec import dump_hybrid_model, loads

SPEC = Path(__file__).resolve().parents[1] / "specs" / "vehicle.yaml"
SMALL = FitSettings(samples=200, test_samples=100, restarts=1, multistep=2, multistep_segments=60)
EDGES = [27.0, 37.0]


@pytest.fixture(scope="module")
def ctx():
    return FitContext(load_for_fit(SPEC), SMALL)


@pytest.fixture(scope="module")
def fitted(ctx):
    return fit_family(ctx, "T", "vx", EDGES, "F", margin=2.0)


def test_each_member_is_fitted_inside_its_widened_band(ctx, fitted):
    members, report = fitted
    assert [m.name for m in members] == ["F1", "F2", "F3"]
    assert [r["window"] for r in report["members"]] == [[5.0, 29.0], [25.0, 39.0], [35.0, 50.0]]
    assert [r["band"] for r in report["members"]] == [list(b) for b in band_limits(EDGES, 5.0, 50.0)] \
        == [[5, 27], [27, 37], [37, 50]]
    for lo, hi in ([5.0, 29.0], [25.0, 39.0], [35.0, 50.0]):
        band = ctx.band(0, (lo, hi), (lo, hi))
        for grid in ("T", "S"):
            vx = band.grid(grid, 200, 0).Z[:, 0]
            assert vx.min() >= lo and vx.max() <= hi
        seg = band.segments(band.grid("T", 50, 0).Z, 30, 0)
        assert seg.X[:, :, 0].min() >= lo and seg.X[:, :, 0].max() <= hi


def test_grid_c_members_keep_the_anchors_of_their_window(ctx):
    anchors = np.vstack(list(ctx.maneuvers.values()))
    c = FitContext(ctx.problem, SMALL, anchors=anchors).band(0, (25.0, 39.0), (27.0, 37.0))
    assert c.anchors[:, 0].min() >= 25.0 and c.anchors[:, 0].max() <= 39.0
    assert len(c.anchors) == int(np.sum((anchors[:, 0] >= 25.0) & (anchors[:, 0] <= 39.0)))
    vx = c.grid("C", 200, 0).Z[:, 0]
    assert vx.min() >= 25.0 and vx.max() <= 39.0


def test_refitting_is_deterministic_for_a_seed(ctx, fitted):
    again, _ = fit_family(ctx, "T", "vx", EDGES, "F", margin=2.0)
    for a, b in zip(fitted[0], again, strict=True):
        for s in ctx.states:
            np.testing.assert_array_equal(a.outputs[s].plus.A, b.outputs[s].plus.A)
            np.testing.assert_array_equal(a.outputs[s].minus.b, b.outputs[s].minus.b)
        assert a.fit["family"] == b.fit["family"]


def test_a_family_of_one_model_has_that_models_errors(ctx):
    model, _ = fit_hybrid_model(ctx, "T")
    fam = family_errors(ctx, [model.outputs] * 3, 0, EDGES)
    Z, Xn = ctx.maneuver_samples()
    one = model_errors(model.outputs, Z, Xn, ctx.states, ctx.span).as_dict()
    for s in ctx.states:
        assert fam["maneuvers_all"][s]["rmse_pct"] == pytest.approx(one[s]["rmse_pct"], abs=1e-6)
        assert fam["maneuvers_all"][s]["max_pct"] == pytest.approx(one[s]["max_pct"], abs=1e-6)
    seg = ctx.maneuver_segments(SMALL.multistep)
    own = horizon_summary(rollout_errors(model.outputs, ctx.states, seg, ctx.scale, ctx.span), len(seg))
    assert fam["multistep"] == {"horizon": SMALL.multistep} | own
    assert sum(fam["rows_per_member"]) == len(Z)


def test_the_held_out_loss_is_the_rollout_loss_around_every_anchor(ctx):
    """What band edges are judged by: one model's held-out errors are its own rollout errors on segments around
    all the anchors (seed + HELD_OUT_SEED), whatever the edges when every member is that model; without
    anchors there is none."""
    anchors = np.vstack(list(ctx.maneuvers.values()))
    c = FitContext(ctx.problem, SMALL, anchors=anchors)
    model, _ = fit_hybrid_model(ctx, "T")
    seg = c.segments(anchors, SMALL.multistep_segments, SMALL.seed + HELD_OUT_SEED)
    own = {"horizon": SMALL.multistep} | horizon_summary(
        rollout_errors(model.outputs, c.states, seg, c.scale, c.span), len(seg))
    assert held_out_errors(c, [model.outputs], 0, []) == own
    assert held_out_errors(c, [model.outputs] * 3, 0, EDGES) == own
    assert family_errors(c, [model.outputs] * 3, 0, EDGES)["held_out"] == own
    other, _ = fit_hybrid_model(c.band(0, (25.0, 39.0), (27.0, 37.0)), "T")
    assert held_out_errors(c, [model.outputs, other.outputs, model.outputs], 0, EDGES)["loss"] != own["loss"]
    assert held_out_errors(ctx, [model.outputs], 0, []) is None


def test_the_member_files_load_as_a_family(ctx, fitted, tmp_path):
    raw = yaml.safe_load(SPEC.read_text())
    raw["controllers"] = {"F-BMP": {"model": "F", "constraints": [], "target": "milp"}}
    files = []
    for m in fitted[0]:
        path = tmp_path / f"model-{m.name}.yaml"
        path.write_text(yaml.safe_dump(dump_hybrid_model(m), sort_keys=False))
        files.append({"file": str(path)})
    raw["hybrid"] = {"models": {"F": {"family": {"select": "vx", "bands": EDGES, "members": files}}}}
    p = loads(yaml.safe_dump(raw, sort_keys=False), file=SPEC, allow=[tmp_path])
    f = p.model_families["F"]
    assert f.bands == tuple(EDGES) and [f.member_of([v, 0, 0]) for v in (20, 27, 36.9, 37, 45)] == [0, 1, 1, 2, 2]
    for a, b in zip(f.members, fitted[0], strict=True):
        np.testing.assert_array_equal(a.outputs["r"].plus.A, b.outputs["r"].plus.A)
        assert a.fit["family"]["member"] == int(b.name[-1])


@pytest.mark.parametrize("argv,message", [
    (["--model", "T", "--bands", "vx"], "expected STATE=E1,E2"),
    (["--model", "T", "--bands", "speed=27"], "'speed' is not a state"),
    (["--model", "T", "--bands", "vx=60"], "band edges must increase strictly inside"),
    (["--model", "T", "--bands", "vx=37,27"], "band edges must increase strictly inside"),
    (["--model", "T", "--bands", "vx=a"], "expected comma-separated numbers"),
    (["--model", "T", "--bands", "vx=27,none"], "--bands: expected numbers"),
    (["--model", "T,S", "--bands", "vx=27"], "exactly one --model"),
    (["--model", "T", "--band-margin", "1"], "--band-margin needs --bands"),
    (["--model", "T", "--bands", "vx=27", "--band-margin", "-1"], "--band-margin must be >= 0"),
])
def test_cli_errors(argv, message, capsys, tmp_path):
    assert main(["fit", str(SPEC), "--samples", "50", "--out", str(tmp_path), *argv]) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err
