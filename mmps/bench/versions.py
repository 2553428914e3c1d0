"""Versions that key a stored run besides its configuration.

``code_version()``: ``mmps.__version__`` plus a hash of the sources that compute a closed-loop run
(every ``.py`` under ``mmps/`` except the CLI and, of ``mmps/bench``, all but ``runner.py``), so
editing a figure or the sweep machinery never invalidates stored runs while editing a controller does.
``spec_hash(path)``: a hash of the spec file and of every file it references (``file:``/``csv:``
values) plus the maneuver data shipped beside it and the higher-fidelity plant's spec and references
(``highfidelity.yaml``, ``maneuvers-hf/``) when they are there.
"""

from __future__ import annotations

import hashlib
from functools import lru_cache
from pathlib import Path

import yaml

import mmps

#: the one module of mmps/bench that decides a run's result
_RUN_SIDE = {"runner.py"}


@lru_cache(maxsize=1)
def code_version() -> str:
    """``<version>+<12 hex digits>`` over the result-deciding sources of the installed package."""
    root = Path(mmps.__file__).parent
    h = hashlib.sha256()
    for p in sorted(root.rglob("*.py")):
        rel = p.relative_to(root)
        if rel.parts[0] == "cli" or (rel.parts[0] == "bench" and rel.name not in _RUN_SIDE):
            continue
        h.update(str(rel).encode() + b"\0" + p.read_bytes() + b"\0")
    return f"{mmps.__version__}+{h.hexdigest()[:12]}"


def _referenced(data: object) -> list[str]:
    out: list[str] = []
    if isinstance(data, dict):
        for k, v in data.items():
            if k in ("file", "csv") and isinstance(v, str):
                out.append(v)
            else:
                out.extend(_referenced(v))
    elif isinstance(data, list):
        for v in data:
            out.extend(_referenced(v))
    return out


def spec_hash(path: str | Path) -> str:
    """16 hex digits over the spec's bytes, its referenced files, ``<spec dir>/maneuvers/*`` and the
    higher-fidelity plant's ``highfidelity.yaml`` and ``maneuvers-hf/*`` beside it."""
    spec = Path(path)
    h = hashlib.sha256(spec.read_bytes())
    try:
        data = yaml.safe_load(spec.read_text())
    except yaml.YAMLError:
        data = None
    files = {(spec.parent / f).resolve() for f in _referenced(data)}
    files |= {p.resolve() for d in ("maneuvers", "maneuvers-hf") for p in (spec.parent / d).glob("*") if p.is_file()}
    files.add((spec.parent / "highfidelity.yaml").resolve())
    for f in sorted(files):
        if f.is_file():
            h.update(str(f.name).encode() + b"\0" + f.read_bytes())
    return h.hexdigest()[:16]
