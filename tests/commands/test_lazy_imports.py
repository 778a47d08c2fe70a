"""Each subcommand imports only what it needs: ``ctl`` and ``check-config`` load no numpy, OpenCV, PyAV or simulator.

The command runs through the real CLI dispatcher in a fresh interpreter (``sys.modules`` of this
test process holds everything already), then the subprocess reports which heavy modules it loaded.
``ctl land`` runs against a loopback UDP socket standing in for the drone, so its whole code path
(command loop, navdata link, the land REF) really runs.
"""

from __future__ import annotations

import json
import os
import re
import socket
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

HEAVY_PACKAGES = ("numpy", "cv2", "av")
HEAVY_MODULES = (
    "gesture_daemon.sim",
    "gesture_daemon.synth",
    "gesture_daemon.vision",
    "gesture_daemon.train",
    "gesture_daemon.daemon",
    "gesture_daemon.link.h264",
)

_PROBE = r"""
import json, sys
from gesture_daemon.cli import main
try:
    rc = main(sys.argv[1:])
except SystemExit as done:
    rc = done.code
loaded = sorted(sys.modules)
print("PROBE " + json.dumps({"rc": rc, "modules": loaded}), file=sys.stderr)
"""


def _run(args: list[str], tmp_path: Path) -> tuple[int, list[str], str]:
    env_run_dir = tmp_path / "run"
    done = subprocess.run(
        [sys.executable, "-c", _PROBE, *args],
        capture_output=True,
        text=True,
        timeout=120,
        cwd=tmp_path,
        env={**os.environ, "GESTURE_DAEMON_RUN_DIR": str(env_run_dir)},
        check=False,
    )
    line = next((x for x in done.stderr.splitlines() if x.startswith("PROBE ")), None)
    assert line is not None, done.stderr
    report = json.loads(line.removeprefix("PROBE "))
    return int(report["rc"] or 0), report["modules"], done.stdout


def _heavy(modules: list[str]) -> list[str]:
    return [
        m
        for m in modules
        if m.split(".")[0] in HEAVY_PACKAGES or any(m == h or m.startswith(h + ".") for h in HEAVY_MODULES)
    ]


def test_ctl_land_loads_no_heavy_module_and_still_sends_land(tmp_path: Path) -> None:
    drone = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    drone.bind(("127.0.0.1", 0))
    silent_navdata = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    silent_navdata.bind(("127.0.0.1", 0))
    try:
        rc, modules, _ = _run(
            [
                *("ctl", "land", "--host", "127.0.0.1", "--timeout", "0.5"),
                *("--at-port", str(drone.getsockname()[1])),
                *("--navdata-port", str(silent_navdata.getsockname()[1])),
            ],
            tmp_path,
        )
        drone.settimeout(0.0)
        received = b""
        while True:
            try:
                received += drone.recv(65536)
            except BlockingIOError:
                break
    finally:
        drone.close()
        silent_navdata.close()
    assert rc == 1  # sent land, but no navdata came to confirm it
    assert re.search(rb"AT\*REF=\d+,290717696\r", received), "ctl land sent no land REF"
    assert "gesture_daemon.commands.ctl" in modules
    assert _heavy(modules) == []
    # without --config the panic button does not even wait for pydantic or YAML
    assert [m for m in modules if m.split(".")[0] in ("pydantic", "pydantic_core", "yaml")] == []


def test_ctl_link_defaults_are_the_config_defaults() -> None:
    from dataclasses import asdict

    from gesture_daemon.commands.ctl import LinkParams
    from gesture_daemon.config import RENAMED_DRONE_KEYS, DroneConfig

    params = asdict(LinkParams())
    assert params == {k: getattr(DroneConfig(), RENAMED_DRONE_KEYS.get(k, k)) for k in params}
    read = LinkParams.from_drone(DroneConfig(host="10.0.0.9", command_port=7000, state_port=7001))
    assert (read.host, read.at_port, read.navdata_port) == ("10.0.0.9", 7000, 7001)


def test_check_config_loads_no_heavy_module(tmp_path: Path) -> None:
    rc, modules, out = _run(["check-config", str(ROOT / "config.yaml")], tmp_path)
    assert rc == 0
    assert "drone:" in out
    assert "gesture_daemon.config" in modules
    assert _heavy(modules) == []


# the command modules each subcommand is allowed to load: its own, and the helpers it borrows
NEEDS = {
    "check-config": {"check_config"},
    "ctl": {"ctl", "inspect"},  # inspect.navdata_json prints ctl status
    "inspect": {"inspect"},
    "run": {"run"},
    "simulate": {"simulate"},
    "synth": {"synth"},
    "detect": {"detect"},
    "evaluate": {"evaluate", "detect"},  # detect.settings_and_base
}


@pytest.mark.parametrize("command", sorted(NEEDS))
def test_a_subcommand_loads_no_other_subcommand(tmp_path: Path, command: str) -> None:
    rc, modules, _ = _run([command, "--help"], tmp_path)
    assert rc == 0
    commands = {
        m.removeprefix("gesture_daemon.commands.")
        for m in modules
        if m.startswith("gesture_daemon.commands.")
    }
    assert commands == NEEDS[command]


def test_top_level_help_still_lists_every_subcommand(tmp_path: Path) -> None:
    _, _, out = _run(["--help"], tmp_path)
    for name in ("check-config", "run", "simulate", "ctl", "inspect", "synth", "train", "detect"):
        assert name in out
