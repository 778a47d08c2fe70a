"""``run --lockstep-speed``: refused below real time, and without ``--lockstep``."""

from __future__ import annotations

import subprocess
import sys

import pytest


def _run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "gesture_daemon.cli", "run", *args],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )


@pytest.mark.parametrize("speed", ["0.5", "nan", "fast"])
def test_a_speed_below_one_or_not_a_number_is_refused(speed: str) -> None:
    proc = _run("--simulate", "--lockstep", "--lockstep-speed", speed)
    assert proc.returncode == 2
    assert "--lockstep-speed" in proc.stderr and "at least 1" in proc.stderr


def test_a_speed_needs_lockstep() -> None:
    proc = _run("--simulate", "--lockstep-speed", "4")
    assert proc.returncode == 2
    assert "--lockstep-speed needs --lockstep" in proc.stderr
