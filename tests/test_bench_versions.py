"""Run keys change with the code that computes a run and with the spec's data, and only then."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

from mmps.bench.versions import code_version, spec_hash

ROOT = Path(__file__).resolve().parents[1]


def test_code_version_format():
    import mmps

    v = code_version()
    assert re.fullmatch(re.escape(mmps.__version__) + r"\+[0-9a-f]{12}", v) and code_version() == v


def test_spec_hash_follows_spec_referenced_files_and_maneuvers(tmp_path):
    shutil.copytree(ROOT / "specs" / "maneuvers", tmp_path / "maneuvers")
    (tmp_path / "fitted").mkdir()
    (tmp_path / "fitted" / "T.yaml").write_text("outputs: {}\n")
    spec = tmp_path / "s.yaml"
    spec.write_text("mmps: 1\nhybrid: {models: {T: {file: fitted/T.yaml}}}\n")
    h0 = spec_hash(spec)
    assert spec_hash(spec) == h0 and len(h0) == 16
    (tmp_path / "unrelated.txt").write_text("x")
    assert spec_hash(spec) == h0
    (tmp_path / "fitted" / "T.yaml").write_text("outputs: {vx: '1'}\n")
    h1 = spec_hash(spec)
    assert h1 != h0
    m1 = tmp_path / "maneuvers" / "maneuver-1.csv"
    m1.write_text(m1.read_text().replace("36.16", "36.17", 1))
    h2 = spec_hash(spec)
    assert h2 != h1
    spec.write_text(spec.read_text() + "# comment\n")
    assert spec_hash(spec) != h2


def test_run_key_uses_the_spec_hash_not_its_path():
    from mmps.bench.scenarios import RunConfig
    from mmps.bench.store import run_key

    a = RunConfig("ideal", "/a/vehicle.yaml", "T-BMP", 1, 10)
    b = RunConfig("ideal", "/b/vehicle.yaml", "T-BMP", 1, 10)
    assert run_key(a, "v", "h") == run_key(b, "v", "h")
    assert len({run_key(a, "v", "h"), run_key(a, "v2", "h"), run_key(a, "v", "h2"),
                run_key(RunConfig("ideal", "/a/vehicle.yaml", "T-BMP", 1, 15), "v", "h")}) == 4
