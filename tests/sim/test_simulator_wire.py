"""The simulator over loopback, driven by a minimal client on our own protocol layer."""

from __future__ import annotations

import asyncio
import itertools
import socket
from collections.abc import AsyncIterator, Iterator
from typing import Any

import numpy as np
import pytest

from gesture_daemon.ardrone import at
from gesture_daemon.ardrone.navdata import ControlState, StateFlag
from gesture_daemon.ardrone.pave import FrameType
from gesture_daemon.config import Settings
from gesture_daemon.errors import UserInputError
from gesture_daemon.sim.simulator import SimPorts, Simulator
from gesture_daemon.synth.live import OperatorCamera
from tests.guard import GUARD_S
from tests.sim.client import AtClient, NavdataClient, VideoClient, bootstrap


@pytest.fixture
async def sim() -> AsyncIterator[Simulator]:
    s = Simulator(Settings(), None, SimPorts.free())
    await s.start()
    yield s
    await s.stop()


@pytest.fixture
def nav(sim: Simulator) -> Iterator[NavdataClient]:
    c = NavdataClient(sim.ports.navdata)
    yield c
    c.close()


@pytest.fixture
async def atc(sim: Simulator) -> AsyncIterator[AtClient]:
    c = AtClient(sim.ports.at)
    yield c
    await c.stop_loop()
    c.close()


async def test_take_off_move_watch_and_land(sim: Simulator, nav: NavdataClient, atc: AtClient) -> None:
    first = await bootstrap(nav, atc)
    assert first.demo is not None and first.demo.ctrl_state == ControlState.LANDED
    video = VideoClient()
    await video.connect(sim.ports.video)
    atc.start_loop()
    atc.takeoff = True
    n = await nav.until(
        lambda n: n.demo is not None and n.demo.ctrl_state == ControlState.TRANS_TAKEOFF, GUARD_S
    )
    assert n.flag(StateFlag.FLYING) and n.flag(StateFlag.USER_FEEDBACK_START)
    n = await nav.until(lambda n: n.demo is not None and n.demo.ctrl_state == ControlState.HOVERING, GUARD_S)
    assert 900 <= n.demo.altitude_mm <= 1200  # type: ignore[union-attr]

    frames = await video.read_frames(20)
    assert all(f.header.encoded_width == 640 and f.header.encoded_height == 368 for f in frames)
    assert all(f.header.display_height == 360 and f.header.header_size == 64 for f in frames)
    idrs = [f for f in frames if f.header.frame_type == FrameType.IDR]
    assert idrs and all(f.header.header1_size > 0 and f.header.header2_size > 0 for f in idrs)
    assert all(f.payload[4] & 0x1F == 7 for f in idrs)  # SPS first
    assert any(f.header.frame_type == FrameType.P for f in frames)
    assert [f.header.frame_number for f in frames] == sorted(f.header.frame_number for f in frames)
    pictures = video.decode(frames)
    assert pictures and pictures[0].shape == (368, 640, 3) and video.decode_errors == 0

    d0 = sim.state()["operator_distance_m"]
    atc.move = (0.0, -0.5, 0.0, 0.0)  # forward: toward the operator
    n = await nav.until(lambda n: n.demo is not None and n.demo.ctrl_state == ControlState.FLYING, GUARD_S)
    await sim.wait_for(lambda s: s["operator_distance_m"] < d0 - 0.3, GUARD_S)
    n = await nav.latest()
    assert n.demo is not None and n.demo.theta_mdeg < -3000 and n.demo.vx_mm_s > 300
    atc.move = None
    await nav.until(lambda n: n.demo is not None and n.demo.ctrl_state == ControlState.HOVERING, GUARD_S)

    atc.takeoff = False
    await nav.until(lambda n: n.demo is not None and n.demo.ctrl_state == ControlState.TRANS_LANDING, GUARD_S)
    n = await nav.until(lambda n: n.demo is not None and n.demo.ctrl_state == ControlState.LANDED, GUARD_S)
    assert not n.flag(StateFlag.FLYING) and n.demo.altitude_mm == 0  # type: ignore[union-attr]
    phases = [e["new"] for e in sim.events if e["event"] == "sim_phase_changed"]
    assert phases == ["takeoff", "hovering", "flying", "hovering", "landing", "landed"]
    await video.close()


async def test_one_byte_trigger_is_answered_to_the_source_port(sim: Simulator, nav: NavdataClient) -> None:
    other = NavdataClient(sim.ports.navdata)
    try:
        nav.trigger(b"\x01")
        n = await nav.recv()
        assert n.sequence == 1 and n.flag(StateFlag.NAVDATA_BOOTSTRAP)
        other.trigger()  # a new trigger from elsewhere moves the stream there
        await other.recv()
        nav.drain()
        assert await nav.count_for(0.2) == 0
        seqs = [(await other.recv()).sequence for _ in range(3)]
        assert seqs == sorted(seqs) and len(set(seqs)) == 3
    finally:
        other.close()


async def test_navdata_rates_demo_and_full(sim: Simulator, nav: NavdataClient, atc: AtClient) -> None:
    await bootstrap(nav, atc, demo=True)
    atc.start_loop()
    demo = await nav.count_for(1.0)
    assert 10 <= demo <= 20
    atc.extra = [at.config("general:navdata_demo", "FALSE")]
    await nav.until(lambda n: not n.flag(StateFlag.NAVDATA_DEMO), GUARD_S)
    full = await nav.count_for(1.0)
    assert full > 3 * demo
    n = await nav.latest()
    assert n.raw_measures is not None and n.altitude is not None and n.time_s is not None


async def test_second_video_client_is_refused(sim: Simulator) -> None:
    a, b = VideoClient(), VideoClient()
    await a.connect(sim.ports.video)
    await a.read_frames(1)
    await b.connect(sim.ports.video)
    assert b.reader is not None
    assert await asyncio.wait_for(b.reader.read(100), GUARD_S) == b""
    await a.read_frames(3)  # the first client keeps streaming
    assert [e["event"] for e in sim.events if e["event"].startswith("sim_video_client")][:2] == [
        "sim_video_client_connected",
        "sim_video_client_refused",
    ]
    await a.close()
    await b.close()


async def test_ctrl_4_dumps_the_config_on_the_control_port(sim: Simulator, atc: AtClient) -> None:
    reader, writer = await asyncio.open_connection("127.0.0.1", sim.ports.control)
    await sim.wait_for(lambda s: s["control_clients"] == 1, GUARD_S)
    atc.send([at.config("control:altitude_max", 2500), at.ctrl(at.CTRL_CFG_GET)])
    blob = await asyncio.wait_for(reader.readuntil(b"\x00"), GUARD_S)
    table = dict(line.split(" = ", 1) for line in blob[:-1].decode().splitlines())
    assert table["control:altitude_max"] == "2500"
    assert table["general:num_version_soft"] == "2.4.8"
    writer.close()


async def test_720p_with_config_ids(sim: Simulator, nav: NavdataClient, atc: AtClient) -> None:
    await bootstrap(nav, atc)
    ids = ("4a1d0c3e", "6a7e5f21", "9c0b1d7a")
    atc.send([at.config("video:video_codec", 131)])  # without CONFIG_IDS: ignored
    await nav.until(lambda n: n.flag(StateFlag.COMMAND_ACK), GUARD_S)
    atc.send([at.ctrl(at.CTRL_ACK)])
    await nav.until(lambda n: not n.flag(StateFlag.COMMAND_ACK), GUARD_S)
    video = VideoClient()
    await video.connect(sim.ports.video)
    first = await video.read_frames(1)
    assert first[0].header.encoded_width == 640
    atc.send([at.config_ids(*ids), at.config("video:video_codec", 131)])
    frames = await video.read_frames(25)
    big = [f for f in frames if f.header.encoded_width == 1280]
    assert big and big[0].header.frame_type == FrameType.IDR and big[0].header.display_height == 720
    pictures = video.decode(big)
    assert pictures and pictures[-1].shape == (720, 1280, 3)
    await video.close()


async def test_codec_fps_in_the_session_slows_the_stream() -> None:
    # In lockstep, with this test acknowledging each frame as a daemon would, the stream's
    # timestamps are simulated time: the pacing shows exactly (to the clock's 5 ms beat), however
    # busy the machine is.
    sim = Simulator(Settings(), None, SimPorts.free(), lockstep=True)
    await sim.start()
    nav = NavdataClient(sim.ports.navdata)
    atc = AtClient(sim.ports.at)
    video = VideoClient()
    try:
        await bootstrap(nav, atc)
        await video.connect(sim.ports.video)

        async def frames(n: int) -> list[Any]:
            got = []
            for _ in range(n):
                (f,) = await video.read_frames(1, timeout_s=GUARD_S)
                sim.frame_classified(f.header.frame_number)
                got.append(f)
            return got

        def gaps(fs: list[Any]) -> set[int]:
            return {b.header.timestamp_ms - a.header.timestamp_ms for a, b in itertools.pairwise(fs)}

        before = await frames(8)
        assert gaps(before) <= set(range(29, 37)), gaps(before)  # 30 frames/s
        atc.send([at.config_ids("4a1d0c3e", "6a7e5f21", "9c0b1d7a"), at.config("video:codec_fps", 15)])
        await nav.until(lambda n: n.flag(StateFlag.COMMAND_ACK), GUARD_S)
        after = (await frames(30))[-16:]
        assert gaps(after) <= set(range(64, 72)), gaps(after)  # 15 frames/s
        assert video.decode(after)
    finally:
        await video.close()
        await atc.stop_loop()
        atc.close()
        nav.close()
        await sim.stop()


async def test_68_byte_headers_when_configured() -> None:
    settings = Settings.model_validate({"simulator": {"video_header_size": 68}})
    sim = Simulator(settings, None, SimPorts.free())
    await sim.start()
    try:
        video = VideoClient()
        await video.connect(sim.ports.video)
        frames = await video.read_frames(16)
        assert {f.header.header_size for f in frames} == {68}
        assert video.decode(frames)
        await video.close()
    finally:
        await sim.stop()


async def test_picture_shows_the_hand_smaller_when_the_drone_is_farther() -> None:
    sizes = []
    for distance in (1.0, 3.0):
        sim = Simulator(Settings(), None, SimPorts.free())
        await sim.start()
        try:
            sim.drone.model.move_operator(distance)
            sim.set_gesture("palm")
            video = VideoClient()
            await video.connect(sim.ports.video)
            pictures: list[np.ndarray] = []
            while len(pictures) < 2:
                pictures += video.decode(await video.read_frames(1))
            none_sim_picture = pictures[-1]
            sizes.append(_changed_pixels(none_sim_picture, distance, sim))
            await video.close()
        finally:
            await sim.stop()
    assert sizes[0] > sizes[1] * 2


def _changed_pixels(picture: np.ndarray, distance: float, sim: Simulator) -> int:
    """Pixels where the picture with the hand differs from the same scene with no gesture."""
    camera = OperatorCamera(640, 360, sim.settings.simulator.seed)
    blank = camera.frame("none", "well_lit", "clear", distance, 0.0)
    diff = np.abs(picture[:360].astype(np.int16) - blank.astype(np.int16)).max(axis=2)
    return int((diff > 40).sum())


async def test_a_taken_port_is_a_user_error() -> None:
    taken = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    taken.bind(("127.0.0.1", 0))
    try:
        sim = Simulator(Settings(), None, SimPorts(taken.getsockname()[1], 0, 0, 0))
        with pytest.raises(UserInputError, match="cannot bind"):
            await sim.start()
    finally:
        taken.close()
