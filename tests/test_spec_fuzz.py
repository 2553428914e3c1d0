"""Random mutations of valid specs either load or raise SpecError: never another exception or a warning."""

from __future__ import annotations

import copy
import random

import pytest
import yaml
from conftest import EXAMPLES, ROOT

from mmps.errors import SpecError
from mmps.spec import loads

VALUES = [None, True, 0, -1, 1.5, 1e308, float("nan"), "", "x", "max(x, u)", "x*u", [], [1], [1, 2], [[1, 2]],
          {}, {"a": 1}, "pi", "-", {"file": "nope.yaml"}, {"csv": "scalar-reference.csv"}, "1e999", "x1", "theta"]


def bases():
    out = [yaml.safe_load((EXAMPLES / f).read_text()) for f in ("scalar.yaml", "bemporad_morari.yaml")]
    doc = (ROOT / "docs" / "spec.md").read_text().split("## A complete example")[1]
    out.append(yaml.safe_load(doc.split("```yaml\n")[1].split("```")[0]))
    return out


def paths(obj, prefix=()):
    yield prefix
    if isinstance(obj, dict):
        for k, v in obj.items():
            yield from paths(v, prefix + (k,))
    elif isinstance(obj, list):
        for i, v in enumerate(obj):
            yield from paths(v, prefix + (i,))


def mutate(rng: random.Random, data):
    for _ in range(rng.randint(1, 3)):
        p = rng.choice(list(paths(data))[1:])
        parent = data
        for k in p[:-1]:
            parent = parent[k]
        r = rng.random()
        if r < 0.7:
            parent[p[-1]] = copy.deepcopy(rng.choice(VALUES))
        elif r < 0.85 and isinstance(parent, dict):
            del parent[p[-1]]
        elif isinstance(parent, dict):
            parent[str(p[-1]) + "x"] = parent.pop(p[-1])
    return data


@pytest.mark.filterwarnings("error::RuntimeWarning")
@pytest.mark.parametrize("seed", range(4))
def test_mutated_specs_fail_cleanly(seed):
    rng = random.Random(seed)
    specs = bases()
    refused = 0
    for _ in range(100):
        text = yaml.safe_dump(mutate(rng, copy.deepcopy(rng.choice(specs))))
        try:
            loads(text, file=str(EXAMPLES / "fuzz.yaml"))
        except SpecError:
            refused += 1
    assert refused > 50  # most mutations break something
