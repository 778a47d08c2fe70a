"""The control endpoint of the simulated drone (TCP, port 5559 on a real drone).

Owns: accepting clients (at most ``MAX_CLIENTS``), writing the configuration dumps that
``AT*CTRL=n,4,0`` / ``AT*CTRL=n,6,0`` asked for to every connected client, reading and discarding
whatever clients send, and closing connections on a ``tcp_drop`` fault or a reboot. Must not: build
the dump text (``sim/drone_config.py``) or interpret AT commands.
"""

from __future__ import annotations

import asyncio
import contextlib
from collections.abc import Callable

MAX_CLIENTS = 4
WRITE_BUFFER_LIMIT = 256 * 1024


class ControlServer:
    """TCP server; ``send(data)`` writes one dump to every client."""

    def __init__(self, on_event: Callable[[str, dict[str, object]], None]) -> None:
        self._on_event = on_event
        self._writers: set[asyncio.StreamWriter] = set()
        self._tasks: set[asyncio.Task[None]] = set()
        self.server: asyncio.Server | None = None
        self.dumps_sent = 0

    async def start(self, host: str, port: int) -> int:
        self.server = await asyncio.start_server(self._client, host, port)
        return int(self.server.sockets[0].getsockname()[1])

    @property
    def clients(self) -> int:
        return len(self._writers)

    async def _client(self, reader: asyncio.StreamReader, writer: asyncio.StreamWriter) -> None:
        peer = writer.get_extra_info("peername")
        if len(self._writers) >= MAX_CLIENTS:
            self._on_event("sim_control_client_refused", {"peer": str(peer)})
            writer.close()
            return
        self._writers.add(writer)
        self._on_event("sim_control_client_connected", {"peer": str(peer)})
        try:
            while await reader.read(4096):
                pass
        except (ConnectionError, OSError):
            pass
        finally:
            self._writers.discard(writer)
            writer.close()
            self._on_event("sim_control_client_disconnected", {"peer": str(peer)})

    def send(self, data: bytes) -> int:
        """Write ``data`` to every client; returns how many got it."""
        n = 0
        for w in list(self._writers):
            if w.is_closing() or w.transport.get_write_buffer_size() > WRITE_BUFFER_LIMIT:
                continue
            w.write(data)
            n += 1
        if n:
            self.dumps_sent += 1
        return n

    def drop_clients(self) -> int:
        n = len(self._writers)
        for w in list(self._writers):
            w.close()
        self._writers.clear()
        return n

    async def close(self) -> None:
        self.drop_clients()
        if self.server is not None:
            self.server.close()
            with contextlib.suppress(asyncio.TimeoutError):
                await asyncio.wait_for(self.server.wait_closed(), 2.0)
