"""``gesture-daemon run --simulate`` without ``--scenario`` runs until stopped, pinging the watchdog.

The try-it-out form (issue #6): the simulated operator shows nothing, the daemon stays up under a
real notify socket with ``WATCHDOG_USEC`` set, keeps sending ``WATCHDOG=1``, and only a signal
ends it (exit 0, ``STOPPING=1``).
"""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import tempfile
from pathlib import Path

import yaml

from tests.guard import PROCESS_GUARD_S

from .harness import ROOT

WATCHDOG_PINGS = 6
"""Pings to see before stopping: with WATCHDOG_USEC=2 s the daemon pings every second or so."""


def _recv(sock: socket.socket, proc: subprocess.Popen[bytes], timeout_s: float = 60.0) -> str:
    sock.settimeout(timeout_s)
    try:
        return sock.recv(4096).decode()
    except TimeoutError:
        raise AssertionError(
            f"no notify message within {timeout_s} s (daemon exit code {proc.poll()})"
        ) from None


def test_run_simulate_without_scenario_runs_until_sigterm(tmp_path: Path) -> None:
    cfg = tmp_path / "config.yaml"
    cfg.write_text(
        yaml.safe_dump(
            {"vision": {"cascades_dir": str(ROOT / "cascades")}, "pictures": {"dir": str(tmp_path / "pics")}}
        )
    )
    log = tmp_path / "log.jsonl"
    folder = Path(tempfile.mkdtemp(prefix="sdn"))  # AF_UNIX paths are short
    address = str(folder / "notify.sock")
    sock = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
    sock.bind(address)
    env = {**os.environ, "NOTIFY_SOCKET": address, "WATCHDOG_USEC": "2000000", "PYTHONUNBUFFERED": "1"}
    env.pop("WATCHDOG_PID", None)
    env["GESTURE_DAEMON_RUN_DIR"] = str(tmp_path / "run")
    proc = subprocess.Popen(
        [
            *(sys.executable, "-m", "gesture_daemon.cli", "run", "--simulate"),
            *("--config", str(cfg), "--log-file", str(log)),
        ],
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
    )
    messages: list[str] = []
    try:
        while not any(m.startswith("READY=1") for m in messages):
            messages.append(_recv(sock, proc))
        pings = 0
        while pings < WATCHDOG_PINGS:
            msg = _recv(sock, proc)
            messages.append(msg)
            assert not msg.startswith("STOPPING=1"), f"stopped on its own: {messages}"
            pings += msg.split("\n").count("WATCHDOG=1")
        assert proc.poll() is None, "the daemon exited without being asked"
        proc.send_signal(signal.SIGTERM)
        out, _ = proc.communicate(timeout=PROCESS_GUARD_S)
        while True:  # what it sent on the way out
            sock.settimeout(0.0)
            try:
                messages.append(sock.recv(4096).decode())
            except BlockingIOError:
                break
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        sock.close()
        os.unlink(address)
        folder.rmdir()
    assert proc.returncode == 0, out.decode(errors="replace")
    assert any(m.startswith("STOPPING=1") for m in messages)
    names = [json.loads(line)["event"] for line in log.read_text().splitlines() if line.startswith("{")]
    assert "scenario_ended" not in names
    stops = [json.loads(line) for line in log.read_text().splitlines() if '"daemon_stopped"' in line]
    assert stops and stops[-1]["reason"] == "SIGTERM"
