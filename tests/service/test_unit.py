"""The systemd unit: `systemd-analyze verify` accepts it and `security --offline` rates it at most 2.0."""

from __future__ import annotations

import os
import re
import stat
import subprocess
from pathlib import Path

from gesture_daemon.service_install import UNIT_NAME, make_layout, render_unit
from tests.system_programs import require

ROOT = Path(__file__).resolve().parents[2]
TEMPLATE = ROOT / "systemd" / UNIT_NAME


def unit_settings(text: str) -> dict[str, list[str]]:
    out: dict[str, list[str]] = {}
    for line in text.splitlines():
        line = line.strip()
        if not line or line.startswith(("#", ";", "[")):
            continue
        key, _, value = line.partition("=")
        out.setdefault(key, []).append(value)
    return out


def staged_unit(tmp_path: Path) -> Path:
    """The unit rendered for a prefix in tmp_path, with an executable where ExecStart points."""
    layout = make_layout(tmp_path / "root")
    layout.executable.parent.mkdir(parents=True)
    layout.executable.write_text("#!/bin/sh\nexit 0\n")
    layout.executable.chmod(layout.executable.stat().st_mode | stat.S_IXUSR | stat.S_IXGRP | stat.S_IXOTH)
    unit_dir = tmp_path / "units"
    unit_dir.mkdir()
    unit = unit_dir / UNIT_NAME
    unit.write_text(render_unit(TEMPLATE.read_text(), layout))
    return unit


def analyze(*args: str, cwd: Path) -> subprocess.CompletedProcess[str]:
    program = require("systemd-analyze", "systemd", "checking the unit with systemd")
    env = {**os.environ, "SYSTEMD_LOG_COLOR": "0", "SYSTEMD_PAGER": "cat", "LC_ALL": "C.UTF-8"}
    return subprocess.run([program, *args], capture_output=True, text=True, cwd=cwd, env=env, timeout=120)


def test_unit_has_the_service_contract() -> None:
    s = unit_settings(TEMPLATE.read_text())
    assert s["Type"] == ["notify"]
    assert s["NotifyAccess"] == ["main"]
    assert s["ExecStart"] == [
        "/opt/gesture-daemon/venv/bin/gesture-daemon run --config /etc/gesture-daemon/config.yaml"
    ]
    assert s["ExecReload"] == ["/bin/kill -HUP $MAINPID"]
    assert s["KillMode"] == ["mixed"]
    assert s["Restart"] == ["on-failure"]
    assert "StartLimitIntervalSec" in s and "StartLimitBurst" in s
    assert s["WatchdogSec"] == ["10s"]
    # SIGTERM lands the drone: stopping must outlast the default landing timeout (15 s).
    stop_s = int(s["TimeoutStopSec"][0].removesuffix("s"))
    assert stop_s > 15
    assert s["After"] == ["network-online.target"] and s["Wants"] == ["network-online.target"]
    assert s["StateDirectory"] == ["gesture-daemon"] and s["ConfigurationDirectory"] == ["gesture-daemon"]
    assert s["Environment"] == ["PYTHONUNBUFFERED=1"]
    assert s["CapabilityBoundingSet"] == [""]
    assert s["RestrictAddressFamilies"] == ["AF_INET AF_INET6 AF_UNIX"]
    assert s["IPAddressDeny"] == ["any"]
    assert "192.168.1.0/24" in s["IPAddressAllow"][0].split()  # the drone, 192.168.1.1
    assert s["MemoryDenyWriteExecute"] == ["yes"]


def test_systemd_analyze_verify_accepts_the_unit(tmp_path: Path) -> None:
    unit = staged_unit(tmp_path)
    proc = analyze("verify", str(unit), cwd=tmp_path)
    ours = [line for line in (proc.stdout + proc.stderr).splitlines() if "gesture-daemon" in line]
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert ours == []


def test_systemd_analyze_verify_catches_a_missing_executable(tmp_path: Path) -> None:
    # The check above is only worth something if verify really looks at ExecStart.
    unit = staged_unit(tmp_path)
    make_layout(tmp_path / "root").executable.unlink()
    proc = analyze("verify", str(unit), cwd=tmp_path)
    assert proc.returncode != 0
    assert "gesture-daemon" in proc.stdout + proc.stderr


def test_security_exposure_is_at_most_2(tmp_path: Path) -> None:
    unit = staged_unit(tmp_path)
    proc = analyze("security", "--offline=yes", "--no-pager", str(unit), cwd=tmp_path)
    text = proc.stdout + proc.stderr
    match = re.search(r"Overall exposure level for gesture-daemon\.service:\s*([0-9]+(?:\.[0-9]+)?)", text)
    assert match, text
    score = float(match.group(1))
    assert score <= 2.0, text
    # The rating must come from our hardening, not from a unit systemd failed to read.
    assert "✓ PrivateDevices=" in text and "✓ MemoryDenyWriteExecute=" in text, text
