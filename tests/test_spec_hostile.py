"""Hostile specs are refused with a clear SpecError and no side effect.

(Their speed, milliseconds each, is measured outside the unit tests: see the report of issue 2.)
"""

from __future__ import annotations

import pytest
from conftest import MINIMAL

from mmps.errors import SpecError
from mmps.spec import load, loads
from mmps.spec.safeyaml import MAX_FILE_BYTES


def equation(expr: str) -> str:
    return MINIMAL + f"model:\n  kind: discrete\n  equations:\n    x: {expr!r}\n"


def laughs(levels: int = 9) -> str:
    lines = ["a0: &a0 [lol, lol, lol, lol, lol, lol, lol, lol, lol]"]
    for i in range(1, levels + 1):
        refs = ", ".join([f"*a{i - 1}"] * 9)
        lines.append(f"a{i}: &a{i} [{refs}]")
    return "\n".join(lines) + "\n"


def test_code_execution_is_refused_without_side_effect(tmp_path):
    marker = tmp_path / "pwned"
    for expr in (f"__import__('os').system('touch {marker}')", f"open('{marker}', 'w')",
                 "exec('x')", "eval('1')", "globals()"):
        with pytest.raises(SpecError, match="only these functions may be called"):
            loads(equation(expr))
    assert not marker.exists()


@pytest.mark.parametrize("expr,message", [
    ("x.real", "attribute access not allowed"),
    ("x.__class__.__bases__", "attribute access not allowed"),
    ("x[0]", "subscripts not allowed"),
    ("(lambda: 1)()", "only these functions may be called"),
    ("lambda: x", "lambdas not allowed"),
    ("9**9**9", "exponents must be numeric literals"),
    ("x**1000", "too large"),
    ("[x for x in ()]", "ListComp syntax not allowed"),
    ("'a' * 10", "only numbers are allowed as constants"),
    ("max(x, u, key=abs)", "keyword arguments not allowed"),
    ("(" * 5000 + "x" + ")" * 5000, "nests 5000 levels deep"),
    ("-" * 5000 + "x", "too"),
    ("+".join(["x"] * 15000), "characters long"),
    ("1e999", "finite"),
])
def test_hostile_expressions(expr, message):
    with pytest.raises(SpecError, match=message) as info:
        loads(equation(expr), file="h.yaml")
    assert info.value.path == "model.equations.x"


@pytest.mark.parametrize("text,message", [
    (MINIMAL + "a: !!python/object/apply:os.system ['echo pwned']\n", "YAML tag .* is not allowed"),
    (MINIMAL + "a: !!python/name:os.system\n", "YAML tag .* is not allowed"),
    ("!!python/object:mmps.spec.Problem {name: x}\n", "YAML tag .* is not allowed"),
    (MINIMAL + "description: !custom text\n", "YAML tag '!custom' is not allowed"),
    (laughs(), "expands to more than"),
    ("a: &a [*a]\n", "recursive YAML alias"),
    ("x: " + "[" * 100_000 + "]" * 100_000 + "\n", "nests more than 100 levels"),
    ("- " * 100_000 + "x\n", "nests more than 100 levels"),
    ("".join(f"{' ' * i}k{i}:\n" for i in range(500)), "nests more than 100 levels"),
    ("".join(f"a{i}: &a{i} 1\n" for i in range(200)) + "b: [" + ", ".join(f"*a{i}" for i in range(200)) + "]\n",
     "too many YAML aliases"),
])
def test_hostile_yaml(text, message):
    with pytest.raises(SpecError, match=message):
        loads(text, file="h.yaml")


def test_huge_file_is_refused_before_reading(tmp_path, monkeypatch):
    big = tmp_path / "big.yaml"
    with big.open("wb") as fh:  # 50 MB, sparse: nothing is written but the size
        fh.truncate(50 * 1024 * 1024)
    opened = []
    real_open = type(big).open

    def spy(self, *a, **k):
        opened.append(self)
        return real_open(self, *a, **k)

    monkeypatch.setattr(type(big), "open", spy)
    with pytest.raises(SpecError, match=f"limit {MAX_FILE_BYTES}"):
        load(big)
    assert big not in opened


def test_huge_text_is_refused():
    with pytest.raises(SpecError, match="characters long"):
        loads("a: " + "x" * (MAX_FILE_BYTES + 1))


def test_referenced_device_files_are_refused(write):
    spec = write("s.yaml", MINIMAL + "hybrid: {models: {H: {file: /dev/zero}}}\n")
    with pytest.raises(SpecError, match="outside the spec's folder"):
        load(spec)
    with pytest.raises(SpecError, match="file not found|not a regular file"):
        load(spec, allow=["/dev"])


def test_referenced_file_cannot_chain(write):
    write("a.yaml", "file: b.yaml\n")
    spec = write("s.yaml", MINIMAL + "hybrid: {models: {H: {file: a.yaml}}}\n")
    with pytest.raises(SpecError, match="cannot itself refer to another file"):
        load(spec)


def test_mode_explosion_is_refused():
    terms = " + ".join(f"max({i + 1}*x + {i}*u, {2 * i + 3}*u - {i}*x, {i}*x + 0.{i + 1})" for i in range(12))
    text = MINIMAL + f"hybrid:\n  models:\n    H:\n      outputs:\n        x: {terms!r}\n"
    with pytest.raises(SpecError, match="modes in one max"):
        loads(text)


def test_spec_wide_mode_budget(monkeypatch):
    import mmps.spec.context as context

    monkeypatch.setattr(context, "MAX_SPEC_MODES", 10)
    cons = "".join(f"    c{i}: {{mmps: 'max(x, -x, u, -u)/2'}}\n" for i in range(3))
    with pytest.raises(SpecError, match="more than 10 modes in total") as info:
        loads(MINIMAL + "hybrid:\n  constraints:\n" + cons)
    assert info.value.path == "hybrid.constraints.c2.mmps"


def test_nesting_is_our_error_whatever_libyaml_refuses_first(monkeypatch):
    """A fast parser that gives up in its own words (as libyaml's nesting limit does) still yields our message."""
    import yaml

    import mmps.spec.safeyaml as safeyaml

    class Refusing(yaml.SafeLoader):
        def check_event(self, *choices):
            raise yaml.scanner.ScannerError(problem="a dependency's own wording")

    monkeypatch.setattr(safeyaml, "_FastLoader", Refusing)
    with pytest.raises(SpecError, match="nests more than 100 levels"):
        loads("x: " + "[" * 5000 + "]" * 5000 + "\n", file="h.yaml")
