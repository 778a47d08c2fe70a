"""The panic button's first datagram: ``gesture-daemon ctl land`` sends a land REF before it imports
the protocol, asyncio or logging, and then the real ``ctl land`` goes on sending land."""

from __future__ import annotations

import json
import re
import socket
import subprocess
import sys

import pytest

from gesture_daemon.commands.ctl import LinkParams
from gesture_daemon.commands.panic import DEFAULT_AT_PORT, DEFAULT_HOST, LAND_REF, land_target
from tests.guard import PROCESS_GUARD_S

from .cli_run import drain, run_cli


@pytest.mark.parametrize(
    ("words", "target"),
    [
        (["ctl", "land"], (DEFAULT_HOST, DEFAULT_AT_PORT)),
        (["ctl", "land", "--host", "10.0.0.7", "--at-port", "6000"], ("10.0.0.7", 6000)),
        (["ctl", "land", "--host=10.0.0.7", "--timeout", "3"], ("10.0.0.7", DEFAULT_AT_PORT)),
        (["ctl", "takeoff"], None),
        (["ctl", "status"], None),
        (["run", "land"], None),
        (["ctl", "land", "--help"], None),
        (["ctl", "land", "--config", "c.yaml"], None),  # the address is in the file
        (["ctl", "land", "--host", "drone.local"], None),  # a name: no DNS lookup before the real ctl
        (["ctl", "land", "--at-port", "x"], None),
        (["ctl", "land", "--at-port", "70000"], None),
        ([], None),
    ],
)
def test_which_command_lines_send_early(words: list[str], target: tuple[str, int] | None) -> None:
    assert land_target(words) == target


def test_defaults_are_ctl_s_own() -> None:
    params = LinkParams()
    assert (params.host, params.at_port) == (DEFAULT_HOST, DEFAULT_AT_PORT)


def test_the_land_ref_is_the_protocol_s() -> None:
    from gesture_daemon.ardrone import at

    cmd = at.ref(takeoff=False)
    assert f"AT*REF=1,{cmd.args[0]}\r".encode() == LAND_REF


def test_the_module_loads_only_the_standard_library() -> None:
    probe = "import sys, json; import gesture_daemon.commands.panic; print(json.dumps(sorted(sys.modules)))"
    done = subprocess.run(
        [sys.executable, "-c", probe], capture_output=True, text=True, timeout=PROCESS_GUARD_S, check=True
    )
    ours = [m for m in json.loads(done.stdout) if m.startswith("gesture_daemon")]
    assert ours == ["gesture_daemon", "gesture_daemon.commands", "gesture_daemon.commands.panic"]


def test_ctl_land_sends_the_early_land_first_then_the_real_loop_lands() -> None:
    drone = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    drone.bind(("127.0.0.1", 0))
    silent_navdata = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    silent_navdata.bind(("127.0.0.1", 0))
    try:
        done = run_cli(
            *("ctl", "land", "--host", "127.0.0.1", "--timeout", "0.5"),
            *("--at-port", str(drone.getsockname()[1])),
            *("--navdata-port", str(silent_navdata.getsockname()[1])),
        )
        datagrams = drain(drone)
    finally:
        drone.close()
        silent_navdata.close()
    assert done.returncode == 1, done.stderr  # land sent, but no navdata came to confirm it
    assert datagrams and datagrams[0] == LAND_REF  # alone, before the command loop's first tick
    later = b"".join(datagrams[1:])
    assert re.search(rb"AT\*REF=\d+,290717696\r", later), "the real ctl land sent no land REF"
