"""The navdata endpoint of the simulated drone (UDP, port 5554 on a real drone).

Owns: the trigger handshake (any short datagram, e.g. ``01 00 00 00`` from the SDK or the single
byte ``01`` from node-ar-drone, makes the drone stream to that datagram's source address and port;
a later trigger from elsewhere moves the stream there), when streaming stops (``IDLE_STOP_S`` with
neither a trigger nor an AT command, as real drones go quiet when the client does), and sending with
the navdata faults (loss, blackout, latency). Must not: build packets (``SimDrone.navdata_packet``)
or decide the rate (the simulator's tick does).
"""

from __future__ import annotations

import asyncio
from collections.abc import Callable
from typing import Any, cast

MAX_TRIGGER_BYTES = 64
IDLE_STOP_S = 5.0
MAX_DELAYED = 512


class NavdataServer(asyncio.DatagramProtocol):
    """Keeps the client address; ``send(packet)`` delivers one packet to it, faults applied."""

    def __init__(
        self,
        on_trigger: Callable[[tuple[Any, ...], bytes, float], None],
        *,
        drop: Callable[[], bool],
        delay_s: Callable[[], float],
    ) -> None:
        self._on_trigger = on_trigger
        self._drop = drop
        self._delay_s = delay_s
        self._delayed = 0
        self.transport: asyncio.DatagramTransport | None = None
        self.client: tuple[Any, ...] | None = None
        self.last_trigger_s: float | None = None
        self.sent = 0
        self.dropped = 0
        self.triggers = 0

    def connection_made(self, transport: asyncio.BaseTransport) -> None:
        self.transport = cast(asyncio.DatagramTransport, transport)

    def datagram_received(self, data: bytes, addr: tuple[Any, ...]) -> None:
        if not data or len(data) > MAX_TRIGGER_BYTES:
            return
        now = asyncio.get_running_loop().time()
        self.triggers += 1
        self.last_trigger_s = now
        self.client = addr
        self._on_trigger(addr, data, now)

    def error_received(self, exc: Exception) -> None:
        pass  # the client's port went away (ICMP unreachable); keep serving whoever triggers next

    def streaming(self, now: float, last_command_s: float | None) -> bool:
        """Whether the drone still sends: a client triggered and it (or AT traffic) is recent."""
        if self.client is None or self.last_trigger_s is None:
            return False
        last = max(self.last_trigger_s, last_command_s or self.last_trigger_s)
        return now - last <= IDLE_STOP_S

    def forget_client(self) -> None:
        self.client = None
        self.last_trigger_s = None

    def send(self, packet: bytes) -> None:
        if self.transport is None or self.client is None:
            return
        if self._drop():
            self.dropped += 1
            return
        delay = self._delay_s()
        if delay <= 0.0:
            self._sendto(packet, self.client)
            return
        if self._delayed >= MAX_DELAYED:
            self.dropped += 1
            return
        self._delayed += 1
        asyncio.get_running_loop().call_later(delay, self._late, packet, self.client)

    def _late(self, packet: bytes, addr: tuple[Any, ...]) -> None:
        self._delayed -= 1
        self._sendto(packet, addr)

    def _sendto(self, packet: bytes, addr: tuple[Any, ...]) -> None:
        if self.transport is None or self.transport.is_closing():
            return
        self.transport.sendto(packet, addr)
        self.sent += 1

    def close(self) -> None:
        if self.transport is not None:
            self.transport.close()
