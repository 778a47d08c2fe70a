"""The AT command endpoint of the simulated drone (UDP, port 5556 on a real drone).

Owns: the asyncio datagram endpoint that hands every received datagram to ``SimDrone`` with the
arrival time, after the AT faults (loss, latency) and while the drone is not rebooting. Must not:
interpret commands (``sim/drone.py`` does) or send anything back (the real drone answers on other
ports).
"""

from __future__ import annotations

import asyncio
from collections.abc import Callable
from typing import cast

MAX_DELAYED = 256


class AtServer(asyncio.DatagramProtocol):
    """Receives AT datagrams; ``deliver(data, now)`` runs for each one that survives the faults."""

    def __init__(
        self,
        deliver: Callable[[bytes, float], None],
        *,
        drop: Callable[[], bool],
        delay_s: Callable[[], float],
        offline: Callable[[], bool],
    ) -> None:
        self._deliver = deliver
        self._drop = drop
        self._delay_s = delay_s
        self._offline = offline
        self._delayed = 0
        self.transport: asyncio.DatagramTransport | None = None
        self.received = 0
        self.dropped = 0

    def connection_made(self, transport: asyncio.BaseTransport) -> None:
        self.transport = cast(asyncio.DatagramTransport, transport)

    def datagram_received(self, data: bytes, addr: tuple[str | bytes, int] | tuple[object, ...]) -> None:
        self.received += 1
        if self._offline() or self._drop():
            self.dropped += 1
            return
        loop = asyncio.get_running_loop()
        delay = self._delay_s()
        if delay <= 0.0:
            self._deliver(data, loop.time())
            return
        if self._delayed >= MAX_DELAYED:
            self.dropped += 1
            return
        self._delayed += 1
        loop.call_later(delay, self._late, data)

    def _late(self, data: bytes) -> None:
        self._delayed -= 1
        if not self._offline():
            self._deliver(data, asyncio.get_running_loop().time())

    def error_received(self, exc: Exception) -> None:
        pass  # ICMP errors on a receive-only socket carry nothing useful

    def close(self) -> None:
        if self.transport is not None:
            self.transport.close()
