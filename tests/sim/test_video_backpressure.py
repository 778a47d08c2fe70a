"""A video client that stops reading: frames are dropped up to the next IDR, memory stays bounded."""

from __future__ import annotations

import asyncio
import contextlib
import socket
from typing import Any

from gesture_daemon.ardrone.pave import FrameType, PaveParser
from gesture_daemon.sim.faults import ActiveFaults
from gesture_daemon.sim.video_encoder import H264_360P
from gesture_daemon.sim.video_server import CameraView, VideoServer
from gesture_daemon.synth.live import OperatorCamera
from tests.guard import GUARD_S


async def test_slow_reader_gets_drops_then_an_idr() -> None:
    events: list[tuple[str, dict[str, Any]]] = []
    loop = asyncio.get_running_loop()
    boot = loop.time()
    server = VideoServer(
        view=lambda: CameraView("palm", "well", "cluttered", 1.0, 0.0),
        mode=lambda: H264_360P,
        camera_factory=lambda w, h: OperatorCamera(w, h, 3),
        faults=ActiveFaults(),
        offline=lambda: False,
        boot_s=lambda: boot,
        emit=lambda e, f: events.append((e, f)),
        write_buffer_limit=16 * 1024,
    )
    port = await server.start("127.0.0.1", 0)
    sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
    sock.setblocking(False)
    try:
        await loop.sock_connect(sock, ("127.0.0.1", port))
        deadline = loop.time() + GUARD_S
        while server.frames_dropped < 3 and loop.time() < deadline:
            await asyncio.sleep(0.1)  # not reading
        assert server.frames_dropped >= 3
        sent_before = server.frames_sent
        parser = PaveParser()
        frames = []
        read_until = loop.time() + 2.0
        while loop.time() < read_until:
            with contextlib.suppress(TimeoutError):
                frames += parser.feed(
                    await asyncio.wait_for(loop.sock_recv(sock, 65536), 0.2)
                )  # a poll within the window
        numbers = [f.header.frame_number for f in frames]
        assert numbers == sorted(numbers)
        # Dropped frames leave a gap in the stream byte position; the first frame after one is an IDR.
        positions = [f.header.stream_byte_position for f in frames]
        holes = [
            i
            for i in range(1, len(frames))
            if positions[i] != positions[i - 1] + frames[i - 1].header.payload_size
        ]
        assert holes
        assert all(frames[i].header.frame_type == FrameType.IDR for i in holes)
        assert server.frames_sent > sent_before
    finally:
        sock.close()
        await server.close()
