"""The Tello panic path: ``ctl land`` / ``ctl emergency`` speak the Tello SDK when the config or
``--model`` says tello, refuse a mismatch, and land the Tello simulator on loopback."""

from __future__ import annotations

import asyncio
import socket
import sys
from pathlib import Path

import pytest

from gesture_daemon.cli import main
from gesture_daemon.commands.panic import LAND_REF, TELLO_PANIC, panic_plan
from gesture_daemon.config import Settings
from gesture_daemon.sim.tello_server import start_for_daemon
from gesture_daemon.tello.replies import classify_reply
from tests.guard import GUARD_S

from .cli_run import drain, run_cli

ROOT = Path(__file__).resolve().parents[2]
TELLO_CONFIG = str(ROOT / "config-tello.yaml")


@pytest.mark.parametrize(
    ("words", "plan"),
    [
        (["ctl", "land", "--model", "tello"], (("192.168.10.1", 8889), (b"command", b"land"))),
        (["ctl", "emergency", "--model=tello"], (("192.168.10.1", 8889), (b"command", b"emergency"))),
        (["ctl", "land", "--config", TELLO_CONFIG], (("192.168.10.1", 8889), TELLO_PANIC["land"])),
        (
            ["ctl", "land", "--config", TELLO_CONFIG, "--host", "10.0.0.7", "--at-port", "9000"],
            (("10.0.0.7", 9000), TELLO_PANIC["land"]),
        ),
        (["ctl", "land"], (("192.168.1.1", 5556), (LAND_REF,))),
        (["ctl", "land", "--config", str(ROOT / "config.yaml")], (("192.168.1.1", 5556), (LAND_REF,))),
        (["ctl", "emergency"], None),  # the AR.Drone's emergency is the real ctl's
        (["ctl", "land", "--config", TELLO_CONFIG, "--model", "ardrone2"], None),  # refused later
        (["ctl", "land", "--model", "mavic"], None),
        (["ctl", "land", "--config", "missing.yaml"], None),
    ],
)
def test_the_early_datagrams_follow_the_model(words: list[str], plan: object) -> None:
    assert panic_plan(words) == plan


def test_a_model_mismatch_is_refused(capsys: pytest.CaptureFixture[str]) -> None:
    drone = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    drone.bind(("127.0.0.1", 0))
    try:
        code = main(
            [
                *("ctl", "land", "--config", TELLO_CONFIG, "--model", "ardrone2"),
                *("--host", "127.0.0.1", "--at-port", str(drone.getsockname()[1]), "--timeout", "0.5"),
            ]
        )
        drone.settimeout(0.0)
        with pytest.raises(BlockingIOError):
            drone.recv(4096)  # nothing was sent
    finally:
        drone.close()
    err = capsys.readouterr().err
    assert code == 2
    assert "--model ardrone2" in err and "drone.model: tello" in err and "refusing" in err


def test_other_commands_refuse_a_tello(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["ctl", "takeoff", "--model", "tello", "--timeout", "0.5"]) == 2
    assert "does not speak to a Tello" in capsys.readouterr().err


async def _fly(command_port: int) -> socket.socket:
    """Put the simulator in the air from a client of our own (the test's, not ctl's)."""
    loop = asyncio.get_running_loop()
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sock.bind(("127.0.0.1", 0))
    sock.setblocking(False)
    for text in ("command", "takeoff"):
        await loop.sock_sendto(sock, text.encode(), ("127.0.0.1", command_port))
        async with asyncio.timeout(GUARD_S):  # take-off answers once it hovers
            reply = classify_reply(await loop.sock_recv(sock, 4096))
        assert reply.ok, reply.text
    return sock


async def test_ctl_land_with_a_tello_config_lands_the_simulator(tmp_path: Path) -> None:
    sim, settings = await start_for_daemon(Settings.model_validate({"drone": {"model": "tello"}}), None)
    client = None
    try:
        d = settings.drone
        client = await _fly(d.command_port)
        assert sim.state()["phase"] == "hovering"
        config = tmp_path / "tello.yaml"
        config.write_text(
            f"drone:\n  model: tello\n  host: 127.0.0.1\n  command_port: {d.command_port}\n"
            f"  state_port: {d.state_port}\n"
        )
        proc = await asyncio.create_subprocess_exec(
            *(sys.executable, "-m", "gesture_daemon.cli", "ctl", "land", "--config", str(config)),
            *("--timeout", "20"),
            stdout=asyncio.subprocess.PIPE,
            stderr=asyncio.subprocess.PIPE,
        )
        async with asyncio.timeout(GUARD_S):
            out, err = await proc.communicate()
        assert proc.returncode == 0, err.decode()
        assert "on the ground" in out.decode()
        snap = sim.state()
        assert snap["phase"] == "landed"
        assert snap["tello"]["auto_lands"] == 0  # our land, not its 15 s rule
    finally:
        if client is not None:
            client.close()
        await sim.stop()


def test_ctl_land_model_tello_sends_the_sdk_pair_first_and_keeps_at_it() -> None:
    """The early pair (before the imports), then the real ctl's; no state lines: not confirmed."""
    drone = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    drone.bind(("127.0.0.1", 0))
    state = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    state.bind(("127.0.0.1", 0))
    state_port = state.getsockname()[1]
    state.close()  # free: ctl binds it and hears nothing
    try:
        done = run_cli(
            *("ctl", "land", "--model", "tello", "--host", "127.0.0.1"),
            *("--at-port", str(drone.getsockname()[1])),
            *("--navdata-port", str(state_port), "--timeout", "0.5"),
        )
        datagrams = drain(drone)
    finally:
        drone.close()
    assert done.returncode == 1, done.stderr
    assert "no state lines" in done.stderr
    assert datagrams[:2] == [b"command", b"land"]
    assert datagrams.count(b"land") >= 1 + 3  # the early one and the real ctl's burst
    assert set(datagrams) == {b"command", b"land"}  # no AT text to the Tello


async def test_last_ditch_land_sends_sdk_mode_and_land_and_emergency_only_when_asked(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    from gesture_daemon.link import tello_link

    monkeypatch.setattr(tello_link, "LAST_DITCH_GAP_S", 0.0)
    drone = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    drone.bind(("127.0.0.1", 0))
    drone.setblocking(False)
    loop = asyncio.get_running_loop()
    try:
        for emergency in (False, True):
            sent = await tello_link.last_ditch_land("127.0.0.1", drone.getsockname()[1], emergency=emergency)
            got = []
            async with asyncio.timeout(GUARD_S):
                while len(got) < sent:
                    got.append(await loop.sock_recv(drone, 4096))
            assert got[:2] == [b"command", b"land"] and got.count(b"land") == tello_link.LAST_DITCH_ROUNDS
            assert (b"emergency" in got) is emergency
    finally:
        drone.close()
