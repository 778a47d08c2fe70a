"""Run ``gesture-daemon`` as a process (the console script's early path included) against loopback
sockets the test holds, and read what they received."""

from __future__ import annotations

import socket
import subprocess
import sys

from tests.guard import PROCESS_GUARD_S


def run_cli(*words: str) -> subprocess.CompletedProcess[str]:
    """``python -m gesture_daemon.cli WORDS`` to its end (a generous guard, not a wait)."""
    return subprocess.run(
        [sys.executable, "-m", "gesture_daemon.cli", *words],
        capture_output=True,
        text=True,
        timeout=PROCESS_GUARD_S,
        check=False,
    )


def drain(sock: socket.socket) -> list[bytes]:
    """Every datagram already waiting on ``sock``, in order."""
    sock.settimeout(0.0)
    out = []
    while True:
        try:
            out.append(sock.recv(65536))
        except BlockingIOError:
            return out
