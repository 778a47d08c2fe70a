"""``gesture-daemon ctl`` through ``cli.main`` against a fake drone on real loopback sockets.

The CLI runs its own event loop (``asyncio.run``), so it runs in a worker thread while the fake
drone serves from the test's loop.
"""

from __future__ import annotations

import asyncio
import itertools
import json
import subprocess
import sys
from pathlib import Path

import pytest
from link.fakedrone import FakeDrone

from gesture_daemon.ardrone.at import REF_BASE, REF_EMERGENCY_BIT, REF_TAKEOFF_BIT, float_to_int
from gesture_daemon.cli import main
from gesture_daemon.commands.ctl import LED_ANIMATIONS, led_animation
from gesture_daemon.errors import UserInputError


async def ctl(drone: FakeDrone, *args: str, timeout: float = 3.0) -> int:
    argv = [
        "ctl",
        *args,
        "--host",
        "127.0.0.1",
        "--at-port",
        str(drone.at_port),
        "--navdata-port",
        str(drone.navdata_port),
        "--timeout",
        str(timeout),
    ]
    return await asyncio.to_thread(main, argv)


def _no_traceback(err: str) -> None:
    assert "Traceback" not in err


async def test_land_without_navdata_sends_land_for_its_whole_timeout(
    capsys: pytest.CaptureFixture[str],
) -> None:
    async with FakeDrone() as drone:
        drone.answer_triggers = False  # navdata dead (or the daemon hogging it): AT still gets through
        t0 = asyncio.get_running_loop().time()
        code = await ctl(drone, "land", timeout=0.8)
        elapsed = asyncio.get_running_loop().time() - t0
    err = capsys.readouterr().err
    assert code == 1
    assert "could not confirm" in err and "no navdata" in err
    _no_traceback(err)
    assert elapsed >= 0.8
    refs = drone.model.refs
    assert len(refs) >= 10  # ~24 at 30 Hz: every tick, from the first one
    assert set(refs) == {REF_BASE}
    pcmds = [c for c in drone.at_log if c.name == "PCMD"]
    assert pcmds and all(c.args == ("0", "0", "0", "0", "0") for c in pcmds)
    seqs = [c.seq for c in drone.at_log]
    assert seqs[0] == 1 and seqs == sorted(seqs)


async def test_takeoff_then_land_confirmed_by_navdata(capsys: pytest.CaptureFixture[str]) -> None:
    async with FakeDrone() as drone:
        assert await ctl(drone, "takeoff") == 0
        out = capsys.readouterr().out
        assert "take-off confirmed" in out and "HOVERING" in out
        assert drone.model.flying
        assert any(r & REF_TAKEOFF_BIT for r in drone.model.refs)
        drone.model.refs.clear()
        assert await ctl(drone, "land") == 0
        out = capsys.readouterr().out
        assert "landed" in out and "LANDED" in out
        assert not drone.model.flying
        assert drone.model.refs and not any(r & REF_TAKEOFF_BIT for r in drone.model.refs)


async def test_land_is_not_confirmed_while_navdata_says_flying(capsys: pytest.CaptureFixture[str]) -> None:
    async with FakeDrone() as drone:
        drone.fly()
        drone.ignore_ref = True  # e.g. another client holds a higher sequence number
        assert await ctl(drone, "land", timeout=0.6) == 1
    err = capsys.readouterr().err
    assert "land not confirmed" in err and "HOVERING" in err


async def test_takeoff_unreachable_drone_exits_2(capsys: pytest.CaptureFixture[str]) -> None:
    async with FakeDrone() as drone:
        drone.answer_triggers = False
        assert await ctl(drone, "takeoff", timeout=0.5) == 2
        assert not any(r & REF_TAKEOFF_BIT for r in drone.model.refs)  # never asked to take off blind
    err = capsys.readouterr().err
    _no_traceback(err)
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "no navdata from 127.0.0.1" in lines[0]


async def test_takeoff_refused_in_emergency(capsys: pytest.CaptureFixture[str]) -> None:
    async with FakeDrone() as drone:
        drone.model.emergency = True
        assert await ctl(drone, "takeoff") == 1
    assert "ctl reset" in capsys.readouterr().err


async def test_emergency_then_reset(capsys: pytest.CaptureFixture[str]) -> None:
    async with FakeDrone() as drone:
        drone.fly()
        assert await ctl(drone, "emergency") == 0
        assert drone.model.emergency and not drone.model.flying
        assert "motors cut" in capsys.readouterr().out
        assert drone.model.refs[-1] == REF_BASE  # the bit is released once the emergency shows
        drone.model.refs.clear()
        assert await ctl(drone, "reset") == 0
        assert not drone.model.emergency
        assert any(r & REF_EMERGENCY_BIT for r in drone.model.refs)
        assert "emergency cleared" in capsys.readouterr().out
        # nothing to do the second time
        assert await ctl(drone, "reset") == 0
        assert "not in emergency" in capsys.readouterr().out


async def test_reset_not_confirmed_when_the_cause_remains(capsys: pytest.CaptureFixture[str]) -> None:
    async with FakeDrone() as drone:
        drone.model.emergency = True
        drone.emergency_clearable = False
        assert await ctl(drone, "reset", timeout=1.2) == 1
        # bit 8 was toggled, not held: several rising edges
        bits = [bool(r & REF_EMERGENCY_BIT) for r in drone.model.refs]
        edges = sum(1 for a, b in itertools.pairwise(bits) if b and not a)
        assert edges >= 2
    assert "not cleared" in capsys.readouterr().err


async def test_hover_needs_a_flying_drone(capsys: pytest.CaptureFixture[str]) -> None:
    async with FakeDrone() as drone:
        assert await ctl(drone, "hover") == 1
        assert "not flying" in capsys.readouterr().err
        drone.fly()
        assert await ctl(drone, "hover") == 0
        assert "hovering" in capsys.readouterr().out
        assert drone.model.flying
        assert all(r & REF_TAKEOFF_BIT for r in drone.model.refs)  # hover never lands it


async def test_config_goes_through_the_ack_flow(capsys: pytest.CaptureFixture[str]) -> None:
    async with FakeDrone() as drone:
        assert await ctl(drone, "config", "control:altitude_max", "2500") == 0
        assert ("control:altitude_max", "2500") in drone.model.configs
        assert "acknowledged" in capsys.readouterr().out
        names = [(c.name, c.args[0] if c.args else "") for c in drone.at_log]
        i = names.index(("CONFIG", "control:altitude_max"))
        assert ("CTRL", "5") in names[i + 1 :]
        assert await ctl(drone, "config", "video:video_codec", "131", "--scoped") == 0
        kinds = [c.name for c in drone.at_log]
        j = max(
            k for k, c in enumerate(drone.at_log) if c.name == "CONFIG" and c.args[0] == "video:video_codec"
        )
        assert kinds[j - 1] == "CONFIG_IDS" and drone.at_log[j].seq == drone.at_log[j - 1].seq + 1


async def test_config_without_ack_exits_1(capsys: pytest.CaptureFixture[str]) -> None:
    async with FakeDrone() as drone:
        drone.model.bootstrap = False
        drone.model.demo_mode = True
        drone.ack_configs = False
        assert await ctl(drone, "config", "control:outdoor", "TRUE", timeout=1.0) == 1
    err = capsys.readouterr().err
    assert "control:outdoor" in err and "no acknowledgement" in err


async def test_led_by_name_sends_led_and_the_config(capsys: pytest.CaptureFixture[str]) -> None:
    async with FakeDrone() as drone:
        assert await ctl(drone, "led", "blinkGreen", "--freq", "4", "--duration", "2") == 0
        assert ("leds:leds_anim", f"1,{float_to_int(4.0)},2") in drone.model.configs
        leds = [c for c in drone.at_log if c.name == "LED"]
        assert leds and leds[0].args == ("1", str(float_to_int(4.0)), "2")
    assert "blinkGreen" in capsys.readouterr().out


async def test_status_prints_one_readable_line_a_second(capsys: pytest.CaptureFixture[str]) -> None:
    async with FakeDrone() as drone:
        assert await ctl(drone, "status", "--count", "2") == 0
        assert not drone.model.refs
    lines = capsys.readouterr().out.splitlines()
    assert len(lines) == 2
    assert all(not line.startswith("{") for line in lines)
    for line in lines:
        assert "landed" in line and "battery" in line and "altitude" in line and "m/s" in line
    # the second line has a second of packets behind it: the link's navdata rate
    assert "navdata/s" in lines[1] and "navdata/s" not in lines[0]


async def test_status_prints_json_lines(capsys: pytest.CaptureFixture[str]) -> None:
    async with FakeDrone() as drone:
        assert await ctl(drone, "status", "--json", "--count", "3") == 0
        assert not drone.model.refs  # status never flies anything
    lines = capsys.readouterr().out.splitlines()
    assert len(lines) == 3
    packets = [json.loads(x) for x in lines]
    assert all(len(p["state"]) == 32 for p in packets)
    assert [p["sequence"] for p in packets] == sorted(p["sequence"] for p in packets)


async def test_ftrim_on_ground_and_calib_in_flight(capsys: pytest.CaptureFixture[str]) -> None:
    async with FakeDrone() as drone:
        assert await ctl(drone, "magneto-calib") == 1
        assert "in flight" in capsys.readouterr().err
        assert await ctl(drone, "ftrim") == 0
        assert drone.model.others.count("FTRIM") >= 3
        drone.fly()
        assert await ctl(drone, "ftrim") == 1
        assert "ground only" in capsys.readouterr().err
        assert await ctl(drone, "magneto-calib") == 0
        assert "CALIB" in drone.model.others
        assert drone.model.flying


@pytest.mark.parametrize(
    ("argv", "needle"),
    [
        (["ctl", "land", "--timeout", "-1"], "--timeout"),
        (["ctl", "takeoff", "--host", "no-such-drone.invalid", "--timeout", "0.5"], "cannot resolve"),
        (["ctl", "led", "sparkle", "--host", "127.0.0.1", "--timeout", "0.5"], "unknown LED animation"),
        (["ctl", "status", "--count", "0"], "--count"),
        (["ctl", "land", "--config", "/no/such/config.yaml"], "config.yaml"),
        (["ctl", "land", "--at-port", "70000"], "not a port"),
    ],
)
def test_bad_input_exits_2_with_one_line(
    argv: list[str], needle: str, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(argv) == 2
    err = capsys.readouterr().err
    _no_traceback(err)
    lines = err.strip().splitlines()
    assert len(lines) == 1 and needle in lines[0]


def test_led_animation_names_and_ids() -> None:
    assert led_animation("0") == 0 and led_animation("20") == 20
    assert led_animation("BLINKRED") == 2 and led_animation("redSnake") == 9
    assert len(LED_ANIMATIONS) == 21
    with pytest.raises(UserInputError):
        led_animation("21")


def _marker(run_dir: Path, pid: int, host: str, port: int) -> None:
    (run_dir / "daemon.json").write_text(json.dumps({"pid": pid, "host": host, "at_port": port}))


async def test_ctl_refuses_while_a_live_daemon_flies_that_drone(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.setenv("GESTURE_DAEMON_RUN_DIR", str(tmp_path))
    sleeper = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(60)"])
    try:
        async with FakeDrone() as drone:
            _marker(tmp_path, sleeper.pid, "127.0.0.1", drone.at_port)
            assert await ctl(drone, "status", "--count", "2") == 3
            err = capsys.readouterr().err
            assert f"pid {sleeper.pid}" in err and "--force" in err
            _no_traceback(err)
            assert drone.at_log == []  # nothing reached the drone: its navdata stays with the daemon
            # --force overrides; land, the panic button, only warns
            assert await ctl(drone, "status", "--count", "2", "--force") == 0
            assert await ctl(drone, "land") == 0
            assert "landing anyway" in capsys.readouterr().err
            # a daemon flying another drone (another port) is no reason to refuse
            _marker(tmp_path, sleeper.pid, "127.0.0.1", drone.at_port + 1)
            assert await ctl(drone, "status", "--count", "1") == 0
        # once the daemon has gone, its marker is stale and ignored
        sleeper.kill()
        sleeper.wait()
        async with FakeDrone() as drone:
            _marker(tmp_path, sleeper.pid, "127.0.0.1", drone.at_port)
            assert await ctl(drone, "status", "--count", "1") == 0
    finally:
        if sleeper.poll() is None:
            sleeper.kill()
            sleeper.wait()
