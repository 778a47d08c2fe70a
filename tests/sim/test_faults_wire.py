"""Every fault type has an effect a client can see on the wire."""

from __future__ import annotations

import asyncio
import itertools
from collections.abc import AsyncIterator

import pytest

from gesture_daemon.ardrone import at
from gesture_daemon.ardrone.navdata import ControlState, StateFlag
from gesture_daemon.config import Settings
from gesture_daemon.sim.faults import (
    AtLoss,
    Battery,
    Emergency,
    Latency,
    Motors,
    NavdataBlackout,
    NavdataLoss,
    Reboot,
    TcpDrop,
    VideoCorrupt,
    VideoStall,
    Wind,
)
from gesture_daemon.sim.simulator import SimPorts, Simulator
from tests.guard import GUARD_S
from tests.sim.client import AtClient, NavdataClient, VideoClient, bootstrap


@pytest.fixture
async def sim() -> AsyncIterator[Simulator]:
    s = Simulator(Settings(), None, SimPorts.free())
    await s.start()
    yield s
    await s.stop()


@pytest.fixture
async def link(sim: Simulator) -> AsyncIterator[tuple[NavdataClient, AtClient]]:
    nav, atc = NavdataClient(sim.ports.navdata), AtClient(sim.ports.at)
    await bootstrap(nav, atc)
    atc.start_loop()
    yield nav, atc
    await atc.stop_loop()
    atc.close()
    nav.close()


async def test_at_loss_starves_the_drone_of_commands(
    sim: Simulator, link: tuple[NavdataClient, AtClient]
) -> None:
    nav, atc = link
    n = await nav.latest()
    assert not n.flag(StateFlag.COM_WATCHDOG)
    sim.inject(AtLoss(percent=100, duration=1.0))
    atc.takeoff = True
    n = await nav.until(lambda n: n.flag(StateFlag.COM_WATCHDOG), GUARD_S)
    assert n.demo is not None and n.demo.ctrl_state == ControlState.LANDED  # the take-off never arrived
    n = await nav.until(
        lambda n: n.demo is not None and n.demo.ctrl_state == ControlState.TRANS_TAKEOFF, GUARD_S
    )
    assert [e["event"] for e in sim.events if e["event"].startswith("sim_fault")] == [
        "sim_fault_started",
        "sim_fault_ended",
    ]


async def test_at_latency_delays_the_ack(sim: Simulator, link: tuple[NavdataClient, AtClient]) -> None:
    nav, atc = link
    sim.inject(Latency(channel="at", latency_ms=400))
    loop = asyncio.get_running_loop()
    t0 = loop.time()
    atc.extra = [at.config("control:altitude_max", 2000)]
    await nav.until(lambda n: n.flag(StateFlag.COMMAND_ACK), GUARD_S)
    assert loop.time() - t0 >= 0.38


async def test_navdata_loss_leaves_sequence_gaps(
    sim: Simulator, link: tuple[NavdataClient, AtClient]
) -> None:
    nav, _ = link
    sim.inject(NavdataLoss(percent=50, duration=3.0))
    nav.drain()
    seqs = [(await nav.recv()).sequence for _ in range(12)]
    gaps = sum(1 for a, b in itertools.pairwise(seqs) if b - a > 1)
    assert gaps >= 2
    assert seqs == sorted(seqs)


async def test_navdata_latency_delays_packets(sim: Simulator, link: tuple[NavdataClient, AtClient]) -> None:
    nav, _ = link
    sim.inject(Latency(channel="navdata", latency_ms=300, jitter_ms=20))
    nav.drain()
    assert await nav.count_for(0.25) == 0  # packets sent since the fault are still in flight
    n = await nav.recv(GUARD_S)
    assert n.sequence > 0


async def test_navdata_blackout_silences_then_resumes(
    sim: Simulator, link: tuple[NavdataClient, AtClient]
) -> None:
    nav, _ = link
    sim.inject(NavdataBlackout(duration=0.6))
    nav.drain()
    assert await nav.count_for(0.45) == 0
    n = await nav.recv(GUARD_S)
    assert n.demo is not None


async def test_battery_drop_sets_vbat_low(sim: Simulator, link: tuple[NavdataClient, AtClient]) -> None:
    nav, _ = link
    assert not (await nav.latest()).flag(StateFlag.VBAT_LOW)
    sim.inject(Battery(level_pct=15))
    n = await nav.until(lambda n: n.flag(StateFlag.VBAT_LOW), GUARD_S)
    assert n.demo is not None and n.demo.battery_pct == 15


async def test_motors_fault_sets_the_motor_bits_and_emergency(
    sim: Simulator, link: tuple[NavdataClient, AtClient]
) -> None:
    nav, _ = link
    sim.inject(Motors(duration=0.5))
    n = await nav.until(lambda n: n.flag(StateFlag.MOTORS_PROBLEM), GUARD_S)
    assert n.flag(StateFlag.EMERGENCY) and n.flag(StateFlag.CUTOUT)


async def test_wind_drifts_and_emergency_falls(sim: Simulator, link: tuple[NavdataClient, AtClient]) -> None:
    nav, atc = link
    atc.takeoff = True
    await nav.until(lambda n: n.demo is not None and n.demo.ctrl_state == ControlState.HOVERING, GUARD_S)
    x0 = sim.state()["x_m"]
    sim.inject(Wind(speed_m_s=3.0, direction_deg=90, duration=1.5))
    await sim.wait_for(lambda s: s["x_m"] > x0 + 0.2, GUARD_S)  # blown to the drone's right (+x)
    n = await nav.latest()
    assert n.demo is not None and n.demo.vy_mm_s > 300  # and still drifting while the gust blows
    sim.inject(Emergency())
    n = await nav.until(lambda n: n.flag(StateFlag.EMERGENCY), GUARD_S)
    falling = await nav.until(
        lambda n: n.demo is not None and n.demo.vz_mm_s > 1000, 1.0
    )  # vz is down-positive
    assert falling.demo is not None and falling.demo.altitude_mm < 1000
    n = await nav.until(lambda n: n.demo is not None and n.demo.altitude_mm == 0, GUARD_S)
    assert not n.flag(StateFlag.FLYING) and n.flag(StateFlag.EMERGENCY)


async def test_reboot_goes_back_to_bootstrap(sim: Simulator, link: tuple[NavdataClient, AtClient]) -> None:
    nav, _atc = link
    before = (await nav.latest()).sequence
    assert before > 3
    sim.inject(Reboot(duration=0.5))
    nav.drain()
    assert await nav.count_for(0.3) == 0  # silent while rebooting, and the client was forgotten
    await asyncio.sleep(0.3)
    nav.trigger()
    n = await nav.recv(GUARD_S)
    assert n.flag(StateFlag.NAVDATA_BOOTSTRAP) and n.sequence == 1 and n.demo is None
    assert sim.state()["navdata_demo"] is False  # config back to defaults
    assert [e["event"] for e in sim.events if e["event"] == "sim_rebooted"] == ["sim_rebooted"]


async def test_video_stall_then_resume(sim: Simulator) -> None:
    video = VideoClient()
    await video.connect(sim.ports.video)
    await video.read_frames(2)
    sim.inject(VideoStall(duration=0.6))
    await asyncio.sleep(0.1)
    before = sim.state()["video_frames_sent"]
    with pytest.raises(TimeoutError):
        await video.read_frames(100, timeout_s=0.3)
    assert sim.state()["video_frames_sent"] == before
    await video.read_frames(2, timeout_s=2.0)
    await video.close()


async def test_corrupt_video_headers_make_the_parser_resync(sim: Simulator) -> None:
    video = VideoClient()
    await video.connect(sim.ports.video)
    await video.read_frames(2)
    sim.inject(VideoCorrupt(percent=50, mode="header", duration=1.0))
    await video.read_frames(8, timeout_s=GUARD_S)
    assert video.parser.resyncs > 0 and video.parser.garbage_bytes > 0
    assert sim.state()["video_frames_corrupted"] > 0
    await video.close()


async def test_corrupt_video_payload_breaks_the_pictures(sim: Simulator) -> None:
    clean = VideoClient()
    await clean.connect(sim.ports.video)
    sim.inject(VideoCorrupt(percent=100, mode="payload"))
    frames = await clean.read_frames(30, timeout_s=GUARD_S)
    clean.decode(frames)
    assert clean.decode_errors > 0
    await clean.close()


async def test_tcp_drop_closes_the_video_connection(sim: Simulator) -> None:
    video = VideoClient()
    await video.connect(sim.ports.video)
    await video.read_frames(1)
    sim.inject(TcpDrop(channel="video"))
    with pytest.raises(ConnectionError):
        await video.read_frames(1000, timeout_s=2.0)
    again = VideoClient()
    await again.connect(sim.ports.video)  # the drone accepts a new connection afterwards
    await again.read_frames(1)
    await again.close()
    await video.close()


async def test_tcp_drop_closes_the_control_connection(sim: Simulator) -> None:
    reader, writer = await asyncio.open_connection("127.0.0.1", sim.ports.control)
    await sim.wait_for(lambda s: s["control_clients"] == 1, GUARD_S)
    sim.inject({"fault": "tcp_drop", "channel": "control"})
    assert await asyncio.wait_for(reader.read(10), GUARD_S) == b""
    writer.close()
