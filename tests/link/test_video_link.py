"""VideoLink against real TCP servers on loopback streaming real PaVE/H.264."""

from __future__ import annotations

import asyncio
import functools
import random
import socket
from collections.abc import Callable

import pytest
from structlog.testing import capture_logs

from gesture_daemon.ardrone.pave import PaveFrame
from gesture_daemon.config import DroneConfig
from gesture_daemon.link.h264 import H264Decoder
from gesture_daemon.link.video_link import Backoff, VideoLink
from tests.guard import GUARD_S

from .fakedrone import VideoServer
from .videogen import EncodedFrame, encode_clip, pave_frames


@functools.cache
def _clip() -> list[EncodedFrame]:
    return encode_clip(30, gop=15)


async def _until(cond: Callable[[], bool], timeout: float = GUARD_S) -> None:
    end = asyncio.get_running_loop().time() + timeout
    while not cond():
        if asyncio.get_running_loop().time() > end:
            raise AssertionError("condition not reached in time")
        await asyncio.sleep(0.01)


class Sink:
    def __init__(self) -> None:
        self.frames: list[PaveFrame] = []
        self.arrivals: list[float] = []

    def __call__(self, frame: PaveFrame, arrival_s: float) -> None:
        self.frames.append(frame)
        self.arrivals.append(arrival_s)


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


async def test_frames_arrive_whole_across_odd_segmentation() -> None:
    blobs = pave_frames(_clip(), header_size=68)
    stream = b"".join(blobs)

    async def script(k: int, writer: asyncio.StreamWriter) -> None:
        rng = random.Random(3)
        pos = 0
        while pos < len(stream):
            n = rng.randint(1, 700)
            writer.write(stream[pos : pos + n])
            await writer.drain()
            pos += n
        await asyncio.sleep(10)

    sink = Sink()
    async with VideoServer(script) as server:
        link = VideoLink("127.0.0.1", server.port, sink, chunk_size=512)
        task = asyncio.create_task(link.run())
        await _until(lambda: len(sink.frames) == 30)
        link.stop()
        await asyncio.wait_for(task, GUARD_S)
    assert [f.header.frame_number for f in sink.frames] == list(range(30))
    assert all(f.header.header_size == 68 for f in sink.frames)
    assert [f.payload for f in sink.frames] == [c.data for c in _clip()]
    assert sink.arrivals == sorted(sink.arrivals)
    assert link.resyncs == 0 and link.connects == 1
    # and they decode
    dec = H264Decoder()
    assert sum(len(dec.decode(f, 0.0)) for f in sink.frames) == 30


async def test_reconnect_after_drop_with_a_fresh_parser() -> None:
    first = pave_frames(_clip()[:6])
    second = pave_frames(_clip(), first_number=100)

    async def script(k: int, writer: asyncio.StreamWriter) -> None:
        if k == 0:
            # five whole frames and the first half of the sixth, then the drone drops the stream
            writer.write(b"".join(first[:5]) + first[5][: len(first[5]) // 2])
            return
        writer.write(b"".join(second))
        await asyncio.sleep(10)

    sink = Sink()
    async with VideoServer(script) as server:
        with capture_logs() as logs:
            link = VideoLink("127.0.0.1", server.port, sink, reconnect_initial_s=0.02, reconnect_max_s=0.1)
            task = asyncio.create_task(link.run())
            await _until(lambda: len(sink.frames) == 35)
            link.stop()
            await asyncio.wait_for(task, GUARD_S)
    numbers = [f.header.frame_number for f in sink.frames]
    assert numbers == [0, 1, 2, 3, 4, *range(100, 130)]
    assert [f.payload for f in sink.frames[5:]] == [c.data for c in _clip()]
    assert link.resyncs == 0  # the cut-off frame did not leak into the second connection
    assert link.connects == 2
    events = [e["event"] for e in logs if e["event"] in ("video_connected", "video_disconnected")]
    assert events[:3] == ["video_connected", "video_disconnected", "video_connected"]
    dropped = next(e for e in logs if e["event"] == "video_disconnected")
    assert dropped["reason"] == "eof" and dropped["buffered"] > 0


async def test_backoff_doubles_and_is_capped_while_the_drone_is_unreachable() -> None:
    port = _free_port()  # nobody listens: connection refused
    link = VideoLink("127.0.0.1", port, Sink(), reconnect_initial_s=0.01, reconnect_max_s=0.04)
    task = asyncio.create_task(link.run())
    await _until(lambda: link.connect_failures >= 6)
    link.stop()
    await asyncio.wait_for(task, GUARD_S)
    assert link.delays[:6] == [0.01, 0.02, 0.04, 0.04, 0.04, 0.04]
    assert link.connects == 0


def test_backoff_jitter_stays_within_bounds_and_cap() -> None:
    b = Backoff(1.0, 8.0, jitter=0.25, rng=random.Random(5))
    delays = [b.next_delay() for _ in range(12)]
    nominal = [1.0, 2.0, 4.0, 8.0, *[8.0] * 8]
    assert all(n * 0.75 <= d <= min(8.0, n * 1.25) for d, n in zip(delays, nominal))
    assert len(set(delays)) > 3  # jittered, not constant
    b.reset()
    assert b.next_delay() <= 1.25
    with pytest.raises(ValueError):
        Backoff(2.0, 1.0)


async def test_read_timeout_on_a_stalled_stream_reconnects() -> None:
    blobs = pave_frames(_clip()[:4])

    async def script(k: int, writer: asyncio.StreamWriter) -> None:
        writer.write(b"".join(blobs))
        await asyncio.sleep(10)  # stalled, socket still open

    sink = Sink()
    async with VideoServer(script) as server:
        with capture_logs() as logs:
            link = VideoLink("127.0.0.1", server.port, sink, read_timeout_s=0.15, reconnect_initial_s=0.02)
            task = asyncio.create_task(link.run())
            await _until(lambda: link.connects >= 2 and len(sink.frames) >= 8)
            link.stop()
            await asyncio.wait_for(task, GUARD_S)
    reasons = [e["reason"] for e in logs if e["event"] == "video_disconnected"]
    assert reasons[0] == "read_timeout"
    assert [f.header.frame_number for f in sink.frames[:8]] == [0, 1, 2, 3, 0, 1, 2, 3]


async def test_garbage_in_the_stream_is_a_resync_not_a_crash() -> None:
    blobs = pave_frames(_clip()[:10])
    stream = b"".join(blobs[:3]) + b"\x00junk PaV junk" * 20 + b"".join(blobs[3:])

    async def script(k: int, writer: asyncio.StreamWriter) -> None:
        writer.write(stream)
        await asyncio.sleep(10)

    sink = Sink()
    async with VideoServer(script) as server:
        with capture_logs() as logs:
            link = VideoLink("127.0.0.1", server.port, sink)
            task = asyncio.create_task(link.run())
            await _until(lambda: len(sink.frames) == 10)
            link.stop()
            await asyncio.wait_for(task, GUARD_S)
    assert [f.header.frame_number for f in sink.frames] == list(range(10))
    assert link.resyncs >= 1
    assert any(e["event"] == "video_resync" for e in logs)


async def test_on_frame_exception_ends_run() -> None:
    blobs = pave_frames(_clip()[:2])

    async def script(k: int, writer: asyncio.StreamWriter) -> None:
        writer.write(b"".join(blobs))
        await asyncio.sleep(10)

    def boom(frame: PaveFrame, arrival_s: float) -> None:
        raise RuntimeError("queue bug")

    async with VideoServer(script) as server:
        link = VideoLink("127.0.0.1", server.port, boom)
        with pytest.raises(RuntimeError, match="queue bug"):
            await asyncio.wait_for(link.run(), 5)
    assert not link.connected


def test_from_config() -> None:
    cfg = DroneConfig(
        host="10.1.2.3", video_port=7000, video_reconnect_initial_s=0.25, video_reconnect_max_s=4.0
    )
    link = VideoLink.from_config(cfg, Sink())
    assert (link.host, link.port, link.backoff.initial_s, link.backoff.max_s) == ("10.1.2.3", 7000, 0.25, 4.0)
