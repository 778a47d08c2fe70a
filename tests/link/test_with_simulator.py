"""The whole link layer and ``ctl`` against the built-in simulator over loopback."""

from __future__ import annotations

import asyncio
from collections.abc import AsyncIterator

import pytest

from gesture_daemon.ardrone import at
from gesture_daemon.ardrone.at import AtCommand
from gesture_daemon.ardrone.navdata import ControlState, Navdata, StateFlag
from gesture_daemon.ardrone.pave import PaveFrame
from gesture_daemon.cli import main
from gesture_daemon.config import Settings
from gesture_daemon.link.command_loop import CommandLoop
from gesture_daemon.link.h264 import DecodedFrame, H264Decoder
from gesture_daemon.link.navdata_link import NavdataLink
from gesture_daemon.link.video_link import VideoLink
from gesture_daemon.sim.simulator import SimPorts, Simulator
from tests.guard import GUARD_S


@pytest.fixture
async def sim() -> AsyncIterator[Simulator]:
    s = Simulator(Settings(), None, SimPorts.free())
    await s.start()
    try:
        yield s
    finally:
        await s.stop()


async def _until(cond: object, timeout: float = GUARD_S) -> None:
    assert callable(cond)
    end = asyncio.get_running_loop().time() + timeout
    while not cond():
        if asyncio.get_running_loop().time() > end:
            raise AssertionError("condition not reached in time")
        await asyncio.sleep(0.02)


async def test_link_stack_bootstraps_and_decodes_video(sim: Simulator) -> None:
    navs: list[Navdata] = []
    reasons: list[str] = []
    frames: asyncio.Queue[tuple[PaveFrame, float]] = asyncio.Queue(maxsize=64)
    decoded: list[DecodedFrame] = []
    decoder = H264Decoder()

    def on_frame(frame: PaveFrame, arrival_s: float) -> None:
        if frames.full():
            frames.get_nowait()
        frames.put_nowait((frame, arrival_s))

    nav = NavdataLink(
        "127.0.0.1",
        sim.ports.navdata,
        on_navdata=lambda n, t: navs.append(n),
        on_bootstrap=reasons.append,
        local_host="127.0.0.1",
    )

    def produce(now: float) -> list[AtCommand]:
        return [*nav.pending_commands(), at.ref(takeoff=False), at.hover()]

    loop = CommandLoop("127.0.0.1", sim.ports.at, 30.0, produce)
    video = VideoLink("127.0.0.1", sim.ports.video, on_frame)

    async def decode_worker() -> None:
        while True:
            backlog = [await frames.get()]
            while not frames.empty():
                backlog.append(frames.get_nowait())
            decoded.extend(await asyncio.to_thread(decoder.decode_backlog, backlog))

    tasks = [asyncio.create_task(t) for t in (nav.run(), loop.run(), video.run(), decode_worker())]
    try:
        await _until(lambda: nav.bootstrapped and len(decoded) >= 5)
        # a reboot of the drone: bootstrap bit comes back, the link bootstraps again
        sim.inject({"fault": "reboot", "duration": 0.3})
        await _until(lambda: reasons[-1:] == ["drone_rebooted"] and nav.bootstrapped)
        await _until(lambda: video.connects >= 2 and decoder.decoded > len(decoded) - 1)
    finally:
        nav.stop()
        loop.stop()
        video.stop()
        for t in tasks:
            t.cancel()
        await asyncio.gather(*tasks, return_exceptions=True)
    assert reasons[0] == "first"
    demo = [n.demo for n in navs if n.demo is not None]
    assert demo and demo[-1].ctrl_state == ControlState.LANDED
    assert navs[-1].flag(StateFlag.NAVDATA_DEMO)
    assert nav.invalid == nav.bad_checksum == nav.foreign_dropped == 0
    assert decoded[0].keyframe and decoded[0].image.shape == (360, 640, 3)
    assert loop.send_errors == 0 and loop.ticks > 10


async def test_ctl_takeoff_and_land_against_the_simulator(
    sim: Simulator, capsys: pytest.CaptureFixture[str]
) -> None:
    common = [
        "--host",
        "127.0.0.1",
        "--at-port",
        str(sim.ports.at),
        "--navdata-port",
        str(sim.ports.navdata),
        "--timeout",
        "15",
    ]
    assert await asyncio.to_thread(main, ["ctl", "takeoff", *common]) == 0
    assert "take-off confirmed" in capsys.readouterr().out
    assert sim.state()["phase"] in ("hovering", "flying")
    assert await asyncio.to_thread(main, ["ctl", "land", *common]) == 0
    assert "landed" in capsys.readouterr().out
    assert sim.state()["phase"] == "landed"
