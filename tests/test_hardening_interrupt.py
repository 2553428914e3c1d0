"""Ctrl-C during ``mmps simulate``: the steps done are written, marked partial, and the exit code is 130,
for a hybrid controller and for NL-1 (whose IPOPT would otherwise take the signal for itself)."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
SCALAR = ROOT / "examples" / "scalar.yaml"


@pytest.mark.parametrize("controller", ["exact-diamond", "NL-1"])
def test_ctrl_c_writes_the_steps_done(tmp_path, controller):
    out = tmp_path / "out"
    proc = subprocess.Popen([sys.executable, "-m", "mmps", "simulate", str(SCALAR), "-c", controller,
                             "--steps", "200000", "--out", str(out)], cwd=ROOT,
                            env={**os.environ, "PYTHONPATH": str(ROOT)},
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            # a terminal's Ctrl-C, even when this suite runs where SIGINT is ignored (a background job)
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    err = bytearray()

    def read() -> None:  # drain stderr (the progress bar) so the child never blocks on a full pipe
        while chunk := os.read(proc.stderr.fileno(), 65536):
            err.extend(chunk)

    reader = threading.Thread(target=read, daemon=True)
    reader.start()
    try:
        deadline = time.monotonic() + 60
        while b"step" not in err and time.monotonic() < deadline and proc.poll() is None:
            time.sleep(0.05)  # the progress bar says the loop runs
        time.sleep(0.5)
        proc.send_signal(signal.SIGINT)
        assert proc.wait(timeout=60) == 130
    finally:
        if proc.poll() is None:
            proc.kill()
    reader.join(timeout=5)
    text = err.decode(errors="replace")
    assert "Traceback" not in text and "interrupted after" in text
    summary = json.loads(next(out.glob("*.json")).read_text())
    partial = summary["settings"]["partial"]
    assert 1 <= partial["steps_done"] < 200000 == partial["steps_planned"]
    rows = next(out.glob("*.csv")).read_text().splitlines()
    assert len(rows) == partial["steps_done"] + 2  # header, x(0..K)
    assert summary["steps"] == partial["steps_done"]
