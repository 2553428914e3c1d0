"""Run functions that fail the way real sweeps fail, for the fault-injection tests (importable by workers)."""

from __future__ import annotations

import os
import signal
from pathlib import Path

from test_bench_toy import toy_run

#: environment variable naming a flag file: the first KILL run creates it and kills its own worker
KILL_FLAG = "MMPS_TEST_KILL_FLAG"


def killer_run(config: dict) -> dict:
    """``toy_run``, except that the first run of controller ``KILL`` kills its worker process (SIGKILL)."""
    if config["controller"] == "KILL":
        flag = Path(os.environ[KILL_FLAG])
        if not flag.exists():
            flag.write_text("killed once")
            os.kill(os.getpid(), signal.SIGKILL)
    return toy_run(config)
