"""The README's "Library use" snippet and every code block of docs/api.md run as written (from the
repository root, the blocks of one page in one namespace, in order)."""

from __future__ import annotations

import re

import pytest
from conftest import ROOT


def python_blocks(text: str) -> list[str]:
    return re.findall(r"```python\n(.*?)```", text, flags=re.S)


def run_blocks(blocks: list[str], monkeypatch) -> dict:
    monkeypatch.chdir(ROOT)
    namespace: dict = {"__name__": "__doc__"}
    for i, block in enumerate(blocks):
        try:
            exec(compile(block, f"<block {i}>", "exec"), namespace)
        except Exception as exc:  # name the block that failed
            raise AssertionError(f"block {i} failed: {type(exc).__name__}: {exc}\n{block}") from exc
    return namespace


def test_readme_library_use_runs(monkeypatch):
    section = (ROOT / "README.md").read_text().split("## Library use", 1)[1]
    blocks = python_blocks(section)
    assert blocks
    ns = run_blocks(blocks, monkeypatch)
    assert ns["result"].metrics["steps"] > 0


def test_api_doc_runs(monkeypatch):
    blocks = python_blocks((ROOT / "docs" / "api.md").read_text())
    assert len(blocks) >= 5
    ns = run_blocks(blocks, monkeypatch)
    assert ns["step"].status == "optimal"
    assert ns["step"].violation["level"][0] > 0


@pytest.mark.parametrize("module", ["mmps.api", "mmps.spec.build", "mmps.spec.problem"])
def test_docstring_examples_run(module, monkeypatch):
    import doctest
    import importlib

    monkeypatch.chdir(ROOT)
    res = doctest.testmod(importlib.import_module(module), optionflags=doctest.ELLIPSIS)
    assert res.attempted > 0 and res.failed == 0
