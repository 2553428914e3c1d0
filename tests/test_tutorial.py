"""docs/tutorial.md as written: its YAML file, every command (``mmps ...`` run in-process through the
CLI's ``main``) and every Python block, in order, in an empty folder; then checks that what it claims
holds (the Python problem equals the YAML one, the plots exist)."""

from __future__ import annotations

import re
import shlex
from pathlib import Path

from conftest import ROOT

from mmps.cli import main
from mmps.encode.compile import compile_mpc
from mmps.spec import load

DOC = (ROOT / "docs" / "tutorial.md").read_text()


def blocks() -> list[tuple[str, str, str]]:
    """``(language, body, the text before the block)`` for every fenced block."""
    out, pos = [], 0
    for m in re.finditer(r"```(\w+)\n(.*?)```", DOC, flags=re.S):
        out.append((m.group(1), m.group(2), DOC[pos:m.start()]))
        pos = m.end()
    return out


def run_command(line: str, cwd: Path) -> Path:
    """One shell line of the tutorial; returns the working directory after it."""
    for part in (p.strip() for p in line.split("&&")):
        words = shlex.split(part)
        if words[0] == "mkdir":
            (cwd / words[1]).mkdir()
        elif words[0] == "cd":
            cwd = cwd / words[1]
        elif words[0] == "ls":
            assert any((cwd / words[1]).iterdir())
        elif words[0] == "mmps":
            import os

            old = os.getcwd()
            os.chdir(cwd)
            try:
                assert main(words[1:] + (["--no-progress"] if words[1] == "simulate" else [])) == 0, part
            finally:
                os.chdir(old)
        else:
            raise AssertionError(f"the tutorial runs a command the test does not know: {part!r}")
    return cwd


def test_the_tutorial_runs_as_written(tmp_path, monkeypatch, capsys):
    cwd = tmp_path
    namespace: dict = {"__name__": "__tutorial__"}
    ran = {"yaml": 0, "bash": 0, "python": 0}
    for lang, body, before in blocks():
        ran[lang] += 1
        if lang == "yaml":
            name = re.findall(r"`([\w.-]+\.yaml)`", before)[-1]
            (cwd / name).write_text(body)
        elif lang == "bash":
            for line in body.splitlines():
                if line.strip() and not line.startswith("#"):
                    cwd = run_command(line, cwd)
        elif lang == "python":
            monkeypatch.chdir(cwd)
            exec(compile(body, "<tutorial>", "exec"), namespace)
    assert ran["yaml"] == 1 and ran["bash"] >= 3 and ran["python"] >= 3
    for name in ("mass-PWA-speed-time.png", "mass-NL-1-time.png", "mass-python.png"):
        assert (cwd / "results" / name).is_file()
    # the Python problem compiles to the same MILP as the YAML one, and its YAML reloads to it again
    yaml_p, py_p = load(cwd / "mass.yaml"), namespace["problem"]
    again = load(cwd / "mass-from-python.yaml")
    texts = [compile_mpc(p, controller="PWA-speed")[0].model.to_text() for p in (yaml_p, py_p, again)]
    assert texts[0] == texts[1] == texts[2]
    assert "optimal" in capsys.readouterr().out
