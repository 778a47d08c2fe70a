"""A minimal AR.Drone 2.0 ground station for the simulator tests, built on our own protocol layer.

AT commands through ``ardrone.at.AtEncoder``, navdata through ``decode_navdata`` on a real UDP
socket, video through ``PaveParser`` on a real TCP connection and PyAV decoding. Nothing here knows
the simulator's internals: it only talks to its ports, like any client would.
"""

from __future__ import annotations

import asyncio
import contextlib
import socket
from collections.abc import Callable

import av
import numpy as np

from gesture_daemon.ardrone import at
from gesture_daemon.ardrone.navdata import Navdata, StateFlag, decode_navdata
from gesture_daemon.ardrone.pave import FrameType, PaveFrame, PaveParser
from tests.guard import GUARD_S

HOST = "127.0.0.1"


class NavdataClient:
    """A navdata socket on an ephemeral port."""

    def __init__(self, port: int) -> None:
        self.port = port
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind((HOST, 0))
        self.sock.setblocking(False)

    def trigger(self, data: bytes = b"\x01\x00\x00\x00") -> None:
        self.sock.sendto(data, (HOST, self.port))

    async def recv_raw(self, timeout_s: float = GUARD_S) -> bytes:
        loop = asyncio.get_running_loop()
        return await asyncio.wait_for(loop.sock_recv(self.sock, 65535), timeout_s)

    async def recv(self, timeout_s: float = GUARD_S) -> Navdata:
        return decode_navdata(await self.recv_raw(timeout_s))

    def drain(self) -> int:
        n = 0
        while True:
            try:
                self.sock.recv(65535)
            except BlockingIOError:
                return n
            n += 1

    async def latest(self, timeout_s: float = GUARD_S) -> Navdata:
        """The newest packet: drop what is queued, then wait for a fresh one."""
        self.drain()
        return await self.recv(timeout_s)

    async def until(self, pred: Callable[[Navdata], bool], timeout_s: float = GUARD_S) -> Navdata:
        loop = asyncio.get_running_loop()
        deadline = loop.time() + timeout_s
        while True:
            left = deadline - loop.time()
            if left <= 0:
                raise TimeoutError("no navdata packet matched")
            n = await self.recv(left)
            if pred(n):
                return n

    async def count_for(self, seconds: float) -> int:
        """How many datagrams arrive within ``seconds``."""
        loop = asyncio.get_running_loop()
        deadline = loop.time() + seconds
        n = 0
        while True:
            left = deadline - loop.time()
            if left <= 0:
                return n
            try:
                await self.recv_raw(left)
            except TimeoutError:
                return n
            n += 1

    def close(self) -> None:
        self.sock.close()


class AtClient:
    """AT commands from an ephemeral port; ``loop_task`` resends REF + PCMD at 30 Hz like a pilot."""

    def __init__(self, port: int) -> None:
        self.port = port
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.encoder = at.AtEncoder()
        self.takeoff = False
        self.emergency = False
        self.move: tuple[float, float, float, float] | None = None
        self.extra: list[at.AtCommand] = []
        self._task: asyncio.Task[None] | None = None

    def send(self, commands: list[at.AtCommand]) -> None:
        now = asyncio.get_running_loop().time()
        for dg in self.encoder.encode(commands, now):
            self.sock.sendto(dg, (HOST, self.port))

    def send_raw(self, data: bytes) -> None:
        self.sock.sendto(data, (HOST, self.port))

    def _tick(self) -> None:
        cmds = [*self.extra, at.ref(self.takeoff, self.emergency)]
        self.extra = []
        cmds.append(at.hover() if self.move is None else at.pcmd(*self.move))
        self.send(cmds)

    def start_loop(self) -> None:
        async def run() -> None:
            while True:
                self._tick()
                await asyncio.sleep(1 / 30)

        self._task = asyncio.create_task(run())

    async def stop_loop(self) -> None:
        if self._task is not None:
            self._task.cancel()
            with contextlib.suppress(asyncio.CancelledError):
                await self._task
            self._task = None

    def close(self) -> None:
        self.sock.close()


async def bootstrap(nav: NavdataClient, atc: AtClient, demo: bool = True) -> Navdata:
    """The SDK handshake: trigger, bootstrap packet, navdata_demo CONFIG, ACK, CTRL 5, ACK cleared."""
    nav.trigger()
    first = await nav.recv(GUARD_S)
    assert first.flag(StateFlag.NAVDATA_BOOTSTRAP)
    atc.send([at.config("general:navdata_demo", "TRUE" if demo else "FALSE")])
    await nav.until(lambda n: n.flag(StateFlag.COMMAND_ACK), GUARD_S)
    atc.send([at.ctrl(at.CTRL_ACK)])
    return await nav.until(lambda n: not n.flag(StateFlag.COMMAND_ACK) and n.demo is not None, GUARD_S)


class VideoClient:
    """A TCP video client: PaVE frames in, pictures out (PyAV, frames before the first IDR dropped)."""

    def __init__(self) -> None:
        self.parser = PaveParser()
        self.frames: list[PaveFrame] = []
        self.reader: asyncio.StreamReader | None = None
        self.writer: asyncio.StreamWriter | None = None
        self._codec = av.CodecContext.create("h264", "r")
        self.decoded: list[np.ndarray] = []
        self.decode_errors = 0
        self._seen_idr = False

    async def connect(self, port: int) -> None:
        self.reader, self.writer = await asyncio.open_connection(HOST, port)

    async def read_frames(self, n: int, timeout_s: float = GUARD_S) -> list[PaveFrame]:
        assert self.reader is not None
        loop = asyncio.get_running_loop()
        deadline = loop.time() + timeout_s
        start = len(self.frames)
        while len(self.frames) - start < n:
            left = deadline - loop.time()
            if left <= 0:
                raise TimeoutError(f"got {len(self.frames) - start} of {n} frames")
            data = await asyncio.wait_for(self.reader.read(65536), left)
            if not data:
                raise ConnectionError("video connection closed")
            self.frames.extend(self.parser.feed(data))
        return self.frames[start:]

    def decode(self, frames: list[PaveFrame]) -> list[np.ndarray]:
        out = []
        for f in frames:
            if f.header.frame_type == FrameType.IDR:
                self._seen_idr = True
            if not self._seen_idr:
                continue
            try:
                # One PaVE frame is one access unit: decode it whole, no parser delay.
                for picture in self._codec.decode(av.Packet(f.payload)):
                    out.append(picture.to_ndarray(format="bgr24"))
            except av.error.FFmpegError:
                self.decode_errors += 1
        self.decoded.extend(out)
        return out

    async def close(self) -> None:
        if self.writer is not None:
            self.writer.close()
            with contextlib.suppress(ConnectionError, OSError):
                await self.writer.wait_closed()
