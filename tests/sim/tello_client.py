"""A minimal Tello ground station for the simulator tests, built on our own ``tello/`` core.

Three real UDP sockets on loopback (commands and their replies, state lines, video datagrams),
``classify_reply``, ``parse_state``, ``VideoReassembler`` and PyAV decoding. Nothing here knows the
simulator's internals: it only talks to its ports, like any client would.
"""

from __future__ import annotations

import asyncio
import socket
from collections.abc import Callable

import av
import numpy as np
import numpy.typing as npt

from gesture_daemon.tello.replies import Reply, classify_reply
from gesture_daemon.tello.state import TelloState, parse_state
from gesture_daemon.tello.video import AccessUnit, VideoReassembler
from tests.guard import GUARD_S

HOST = "127.0.0.1"


def _udp() -> socket.socket:
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sock.bind((HOST, 0))
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 1 << 20)
    sock.setblocking(False)
    return sock


class TelloClient:
    """Command, state and video sockets on ephemeral ports (``state_port``/``video_port`` are what
    the simulator must send to)."""

    def __init__(self) -> None:
        self.cmd = _udp()
        self.state_sock = _udp()
        self.video_sock = _udp()
        self.command_port = 0
        self.reassembler = VideoReassembler()
        self.datagram_sizes: list[int] = []

    @property
    def state_port(self) -> int:
        return int(self.state_sock.getsockname()[1])

    @property
    def video_port(self) -> int:
        return int(self.video_sock.getsockname()[1])

    def send(self, text: str) -> None:
        self.cmd.sendto(text.encode("ascii"), (HOST, self.command_port))

    async def reply(self, timeout_s: float = GUARD_S) -> Reply:
        data = await asyncio.wait_for(asyncio.get_running_loop().sock_recv(self.cmd, 4096), timeout_s)
        return classify_reply(data)

    async def ask(self, text: str, timeout_s: float = GUARD_S) -> Reply:
        self.send(text)
        return await self.reply(timeout_s)

    async def state(self, timeout_s: float = GUARD_S) -> TelloState:
        data = await asyncio.wait_for(asyncio.get_running_loop().sock_recv(self.state_sock, 4096), timeout_s)
        return parse_state(data)

    async def state_until(self, pred: Callable[[TelloState], bool], timeout_s: float = GUARD_S) -> TelloState:
        async def wait() -> TelloState:
            while True:
                s = await self.state(timeout_s)
                if pred(s):
                    return s

        return await asyncio.wait_for(wait(), timeout_s)

    async def access_units(self, n: int, timeout_s: float = GUARD_S) -> list[AccessUnit]:
        loop = asyncio.get_running_loop()
        out: list[AccessUnit] = []

        async def collect() -> None:
            while len(out) < n:
                data = await loop.sock_recv(self.video_sock, 65535)
                self.datagram_sizes.append(len(data))
                out.extend(self.reassembler.feed(data))

        await asyncio.wait_for(collect(), timeout_s)
        return out

    def close(self) -> None:
        for s in (self.cmd, self.state_sock, self.video_sock):
            s.close()


def decode_units(units: list[AccessUnit]) -> list[npt.NDArray[np.uint8]]:
    """Decode from the first unit with parameter sets on; returns BGR pictures."""
    codec = av.CodecContext.create("h264", "r")
    pictures: list[npt.NDArray[np.uint8]] = []
    started = False
    for unit in units:
        started = started or unit.has_parameters
        if not started:
            continue
        # One access unit is one packet: no parser, so no frame waits for the next one's start code.
        for frame in codec.decode(av.Packet(unit.data)):
            pictures.append(frame.to_ndarray(format="bgr24"))
    return pictures
