"""The claims section: each claim confirmed, refuted or not tested, from the runs a store holds."""

from __future__ import annotations

from mmps.bench.claims import check, load_claims, section
from mmps.bench.scenarios import RunConfig
from mmps.bench.store import Row

CLAIMS = ["MILP controllers beat MIQCP ones in accuracy and speed (ideal case, maneuver 2).",
          "NL-5 costs about 10x NL-1 (maneuver 5, friction offset).",
          "A claim nobody wrote a check for."]


def _row(scenario, controller, maneuver, err, time, target, plant="single-track", **cfg):
    c = RunConfig(scenario=scenario, spec="s.yaml", controller=controller, maneuver=maneuver, horizon=10,
                  plant=plant, **cfg)
    m = {"error_mean": err, "error_max": 2 * err, "time_mean": time, "target": target}
    return Row("k", c, "v", "h", "ok", None, m, {}, 1.0, None, "now")


def test_verdicts_follow_the_numbers():
    good = [_row("ideal", "T-BMP", 2, 1.0, 0.1, "milp"), _row("ideal", "T-BEL", 2, 2.0, 0.5, "miqcp"),
            _row("offset", "NL-1", 5, 1.0, 0.1, "nlp", mu=0.7), _row("offset", "NL-5", 5, 1.0, 1.0, "nlp", mu=0.7)]
    v = check(CLAIMS, good)
    assert [x.verdict for x in v] == ["confirmed", "confirmed", "not tested"]
    assert "10.0x" in v[1].ours and "runs of NL-1, NL-5" in v[1].runs
    bad = [_row("ideal", "T-BMP", 2, 3.0, 0.1, "milp"), _row("ideal", "T-BEL", 2, 2.0, 0.5, "miqcp"),
           _row("offset", "NL-1", 5, 1.0, 0.1, "nlp", mu=0.7), _row("offset", "NL-5", 5, 1.0, 0.15, "nlp", mu=0.7)]
    assert [x.verdict for x in check(CLAIMS, bad)] == ["refuted", "refuted", "not tested"]
    assert [x.verdict for x in check(CLAIMS, [])] == ["not tested"] * 3


def test_the_section_checks_each_plant_on_its_own_runs():
    rows = [_row("ideal", "T-BMP", 2, 1.0, 0.1, "milp"), _row("ideal", "T-BEL", 2, 2.0, 0.5, "miqcp"),
            _row("ideal", "T-BMP", 2, 3.0, 0.1, "milp", plant="high-fidelity"),
            _row("ideal", "T-BEL", 2, 2.0, 0.5, "miqcp", plant="high-fidelity")]
    md = "\n".join(section(rows, CLAIMS[:1]))
    single, high = md.split("### Plant: high-fidelity")
    assert "### Plant: single-track" in single and "**confirmed**" in single and "**refuted**" in high


def test_claims_load_from_the_named_file(tmp_path, monkeypatch):
    p = tmp_path / "numbers.yaml"
    p.write_text("claims:\n  - one\n  - two\n")
    monkeypatch.setenv("MMPS_PAPER_NUMBERS", str(p))
    assert load_claims() == ["one", "two"]
    monkeypatch.setenv("MMPS_PAPER_NUMBERS", str(tmp_path / "missing.yaml"))
    assert load_claims() == [] and "No claims file found" in "\n".join(section([], None))


def test_the_nl5_time_claim_compares_with_the_papers_four_hybrid_controllers():
    claim = ["Disturbance: NL-5 needs 10x the time of the slowest hybrid controller."]
    rows = [_row("disturbance", "NL-5", 1, 1.0, 1.0, "nlp", disturbance=(0.25, 0.5, 0.4)),
            _row("disturbance", "T-BMP", 1, 2.0, 0.08, "milp", disturbance=(0.25, 0.5, 0.4)),
            _row("disturbance", "R-BMP", 1, 2.0, 0.05, "milp", disturbance=(0.25, 0.5, 0.4))]
    assert check(claim, rows)[0].verdict == "confirmed"  # 12.5x the slowest of the four
    slow_miqcp = _row("disturbance", "T-BEL", 1, 2.0, 0.9, "miqcp", disturbance=(0.25, 0.5, 0.4))
    v = check(claim, rows + [slow_miqcp])[0]
    assert v.verdict == "confirmed" and "12.5x" in v.ours and "T-BEL (slowest hybrid in the store) 1.1x" in v.ours
