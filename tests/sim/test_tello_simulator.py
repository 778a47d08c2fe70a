"""The Tello simulator over loopback, driven by a minimal client on our own ``tello/`` core."""

from __future__ import annotations

import math
from collections.abc import AsyncIterator

import pytest

from gesture_daemon.config import Settings
from gesture_daemon.sim.faults import Battery, ImuInvalid, OddFirstReply, Reboot, ReplyLoss, WifiLoss
from gesture_daemon.sim.lockstep import Lockstep
from gesture_daemon.sim.tello_server import TelloPorts, TelloSimulator
from gesture_daemon.tello.replies import ReplyType
from gesture_daemon.tello.video import DATAGRAM_SIZE, packetize
from tests.guard import GUARD_S
from tests.sim.tello_client import TelloClient, decode_units


@pytest.fixture
async def client() -> AsyncIterator[TelloClient]:
    c = TelloClient()
    yield c
    c.close()


async def start(client: TelloClient, **kwargs: object) -> TelloSimulator:
    sim = TelloSimulator(
        Settings(),
        None,
        TelloPorts(0, client.state_port, client.video_port),
        **kwargs,  # type: ignore[arg-type]
    )
    await sim.start()
    client.command_port = sim.tello_ports.command
    return sim


@pytest.fixture
async def sim(client: TelloClient) -> AsyncIterator[TelloSimulator]:
    s = await start(client)
    yield s
    await s.stop()


async def test_nothing_before_command(sim: TelloSimulator, client: TelloClient) -> None:
    client.send("takeoff")
    client.send("battery?")
    reply = await client.ask("command")
    assert reply.type is ReplyType.OK  # the first answer is command's: nothing was taken before it
    snap = sim.state()
    assert snap["phase"] == "landed" and snap["tello"]["ignored_before_sdk"] == 2


async def test_state_lines_after_command(sim: TelloSimulator, client: TelloClient) -> None:
    assert (await client.ask("command")).ok
    s = await client.state()
    assert s.sdk == "2.0+" and s.mid == -1 and s.h == 0 and s.tof == 10 and s.bat == 100
    assert sim.state()["state_sent"] >= 1


async def test_rc_unanswered_reads_answered(sim: TelloSimulator, client: TelloClient) -> None:
    assert (await client.ask("command")).ok
    client.send("rc 0 0 0 0")
    reply = await client.ask("battery?")
    assert reply.type is ReplyType.VALUE and reply.text == "100"
    assert (await client.ask("sdk?")).text == "20"
    assert (await client.ask("speed 101")).text == "out of range"
    assert (await client.ask("flyaway")).text.startswith("unknown command")
    assert sim.state()["tello"]["rc"] == 1


async def test_motion_on_the_ground_refused(sim: TelloSimulator, client: TelloClient) -> None:
    assert (await client.ask("command")).ok
    reply = await client.ask("forward 50")
    assert reply.type is ReplyType.ERROR and reply.text == "error Motor stop"
    client.send("rc 0 80 0 0")
    assert (await client.ask("battery?")).type is ReplyType.VALUE
    assert sim.state()["phase"] == "landed"


async def test_take_off_fly_land(sim: TelloSimulator, client: TelloClient) -> None:
    assert (await client.ask("command")).ok
    reply = await client.ask("takeoff")
    assert reply.ok
    s = await client.state_until(lambda s: s.h >= 80, GUARD_S)
    assert s.tof == s.h + 10 and sim.state()["phase"] == "hovering"
    d0 = sim.state()["operator_distance_m"]
    client.send("rc 0 60 0 0")  # forward: toward the operator
    await sim.wait_for(lambda snap: snap["operator_distance_m"] < d0 - 0.3, GUARD_S)
    client.send("rc 0 0 0 0")
    reply = await client.ask("land")
    assert reply.ok and sim.state()["phase"] == "landed"
    s = await client.state_until(lambda s: s.h == 0, GUARD_S)
    assert s.time is not None and s.time >= 2


async def test_takeoff_refused_on_low_battery(sim: TelloSimulator, client: TelloClient) -> None:
    assert (await client.ask("command")).ok
    sim.inject(Battery(level_pct=5))
    reply = await client.ask("takeoff")
    assert reply.type is ReplyType.ERROR and sim.state()["phase"] == "landed"


async def test_reply_loss_still_flies(sim: TelloSimulator, client: TelloClient) -> None:
    assert (await client.ask("command")).ok
    sim.inject(ReplyLoss(percent=100))
    client.send("takeoff")
    await sim.wait_for(lambda snap: snap["phase"] == "hovering", GUARD_S)
    assert sim.state()["replies_dropped"] >= 1


async def test_wifi_loss_silences_everything(sim: TelloSimulator, client: TelloClient) -> None:
    assert (await client.ask("command")).ok
    await client.state()
    sim.inject(WifiLoss(duration=60))
    client.send("battery?")
    await sim.wait_for(lambda snap: snap["state_dropped"] >= 3, GUARD_S)
    assert sim.state()["replies_sent"] == 1


async def test_video_datagrams_and_pictures(sim: TelloSimulator, client: TelloClient) -> None:
    assert (await client.ask("command")).ok
    assert (await client.ask("streamon")).ok
    units = await client.access_units(35)
    assert all(n <= DATAGRAM_SIZE for n in client.datagram_sizes)
    assert DATAGRAM_SIZE in client.datagram_sizes
    assert units[0].keyframe and units[0].has_parameters  # the first frame of a stream is an IDR
    assert sum(u.keyframe for u in units) >= 2 and not all(u.keyframe for u in units)
    pictures = decode_units(units)
    assert len(pictures) == len(units) and pictures[0].shape == (720, 960, 3)
    assert client.reassembler.counters["resyncs"] == 0


async def test_auto_land_after_fifteen_silent_seconds(client: TelloClient) -> None:
    sim = await start(client, lockstep=Lockstep(speed=math.inf))
    try:
        assert (await client.ask("command")).ok
        assert (await client.ask("takeoff")).ok
        t0 = sim.state()["last_command_s"]
        snap = await sim.wait_for(lambda snap: snap["phase"] == "landed", GUARD_S)
        assert snap["tello"]["auto_lands"] == 1
        (event,) = [e for e in sim.events if e["event"] == "sim_tello_auto_land"]
        assert 14.999 <= event["t_s"] - t0 <= 15.1  # event times are rounded to 0.1 ms
    finally:
        await sim.stop()


async def test_odd_first_reply_then_ok(sim: TelloSimulator, client: TelloClient) -> None:
    sim.inject(OddFirstReply())
    first = await client.ask("command")
    assert first.type is ReplyType.BINARY and first.text.startswith("cc")
    assert (await client.ask("command")).ok  # only the first after power-on
    await client.state()  # SDK mode was entered all the same


async def test_imu_invalid_refuses_takeoff_while_it_lasts(sim: TelloSimulator, client: TelloClient) -> None:
    assert (await client.ask("command")).ok
    sim.inject(ImuInvalid(duration=60))
    reply = await client.ask("takeoff")
    assert reply.type is ReplyType.ERROR and reply.text == "error No valid imu"
    assert sim.state()["phase"] == "landed" and sim.state()["tello"]["refused"] == 1


async def test_land_while_taking_off_is_ignored_and_the_takeoff_answers(
    sim: TelloSimulator, client: TelloClient
) -> None:
    assert (await client.ask("command")).ok
    client.send("takeoff")
    await sim.wait_for(lambda snap: snap["phase"] == "takeoff", GUARD_S)
    client.send("land")
    reply = await client.reply()  # the only reply: the take-off's, once it hovers
    assert reply.ok and sim.state()["phase"] == "hovering"
    assert sim.state()["tello"]["lands_ignored"] == 1
    assert (await client.ask("land")).ok  # taken once it hovers
    assert sim.state()["phase"] == "landed"


async def test_reboot_drops_sdk_mode_until_command_and_streamon(
    sim: TelloSimulator, client: TelloClient
) -> None:
    assert (await client.ask("command")).ok
    assert (await client.ask("streamon")).ok
    await client.access_units(1)
    sim.inject(Reboot(duration=0.5))
    await sim.wait_for(lambda snap: not snap["sdk_mode"] and not snap["streaming"], GUARD_S)
    await sim.wait_for(lambda snap: not snap["rebooting"], GUARD_S)
    sent = sim.state()["state_sent"]
    client.send("battery?")  # not taken before command
    assert (await client.ask("command")).ok
    assert sim.state()["tello"]["ignored_before_sdk"] >= 1
    snap = await sim.wait_for(lambda snap: snap["state_sent"] > sent, GUARD_S)  # state lines again
    assert not snap["streaming"]
    assert (await client.ask("streamon")).ok


async def test_a_frame_whose_size_divides_1460_still_ends_with_an_empty_datagram(
    sim: TelloSimulator, client: TelloClient
) -> None:
    """asyncio's ``sendto`` drops ``b""`` (Python 3.11); without the empty end the receiver joins the
    frame to the next one, which once hung the lockstep flights (a frame never classified)."""
    unit = b"\x00\x00\x00\x01\x41" + bytes(2 * DATAGRAM_SIZE - 5)  # one P slice, two full datagrams
    grams = packetize(unit)
    assert [len(g) for g in grams] == [DATAGRAM_SIZE, DATAGRAM_SIZE, 0]
    assert (await client.ask("command")).ok
    for gram in grams:
        sim._send(gram, "127.0.0.1", client.video_port)  # the one place the simulator sends from
    units = await client.access_units(1)
    assert client.datagram_sizes == [DATAGRAM_SIZE, DATAGRAM_SIZE, 0]
    assert len(units) == 1 and units[0].data == unit
