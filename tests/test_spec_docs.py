"""docs/spec.md: its complete example loads and `mmps validate` prints what the document says."""

from __future__ import annotations

import numpy as np
from conftest import ROOT

from mmps.cli.validate import summary
from mmps.spec import loads

DOC = (ROOT / "docs" / "spec.md").read_text()


def complete_example() -> tuple[str, str]:
    section = DOC.split("## A complete example", 1)[1]
    spec = section.split("```yaml\n", 1)[1].split("```", 1)[0]
    printed = section.split("`mmps validate` prints", 1)[1].split("```\n", 1)[1].split("```", 1)[0].strip()
    return spec, printed


def test_complete_example_loads_and_summary_matches_the_doc():
    spec, printed = complete_example()
    p = loads(spec, file="pendulum.yaml")
    assert printed == f"ok {summary(p)}"
    assert p.controllers["Lin-oval"].target == "miqcp"
    assert p.constraints["energy"].lo == -np.inf
    # the mode-matrix linearization equals one Euler step of the linearized model
    Z = np.random.default_rng(0).uniform(p.lo, p.hi, (100, 3))
    theta, omega, torque = Z.T
    lin = p.hybrid_models["Lin"].outputs
    assert np.allclose(lin["omega"].evaluate(Z), omega + 0.05 * (-9.81 * theta - 0.2 * omega + torque))
    assert np.allclose(lin["theta"].evaluate(Z), theta + 0.05 * omega)
    # PWL: sin replaced by the saturation max(-1, min(1, theta))
    pwl = p.hybrid_models["PWL"].outputs["omega"].evaluate(Z)
    sat = np.clip(theta, -1, 1)
    assert np.allclose(pwl, omega + 0.05 * (-9.81 * sat - 0.2 * omega + torque))


def test_every_accepted_key_is_documented():
    import importlib

    from mmps.spec import hybrid

    load = importlib.import_module("mmps.spec.load")  # the module (mmps.spec.load is also the function)
    keys = set(load.TOP_KEYS) | set(hybrid.MODEL_KEYS) | set(hybrid.MMPS_CONSTRAINT_KEYS) | set(hybrid.ELLIPSOID_KEYS)
    keys |= {"bounds", "unit", "value", "expr", "kind", "equations", "sample_time", "substeps", "lo", "hi",
             "models", "target", "solver", "starts", "options", "horizon", "weights", "reference",
             "initial_state", "steps", "csv", "file", "center", "Q", "A", "b"}
    missing = sorted(k for k in keys if f"`{k}`" not in DOC and f"{k}:" not in DOC)
    assert not missing
