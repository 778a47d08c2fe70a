"""The video link: TCP client to the drone's port 5555 with reconnect and capped backoff.

Owns: the TCP connection, reading in bounded chunks with a read timeout (a stalled stream counts as
a dead one), a fresh ``PaveParser`` per connection (so the tail of a frame cut by a disconnect can
never poison the next connection), reconnecting with capped exponential backoff (optionally
jittered), and handing each complete ``PaveFrame`` with its arrival time to ``on_frame``. Must not:
decode H.264 or do anything slow in the read loop; ``on_frame`` must only hand the frame over (put it
in a queue); decoding happens elsewhere (``link.h264`` in a worker thread).

Theory of operation::

    DISCONNECTED ─ connect (connect_timeout_s) ─ ok ──▶ CONNECTED (video_connected, fresh parser)
         ▲                                   └ fail ─▶ wait backoff, double it (cap max_s)
         │
    CONNECTED ─ read(chunk) within read_timeout_s ─▶ parser.feed ─▶ on_frame(frame, arrival_s)
         │      EOF / error / timeout / buffer overflow ─▶ video_disconnected(reason), close
         └──────────────────────────────────────── wait backoff (reset to initial if frames came)
"""

from __future__ import annotations

import asyncio
import contextlib
import random
import time
from collections.abc import Callable
from typing import Any

from gesture_daemon.ardrone.pave import PaveFrame, PaveParser
from gesture_daemon.config import DroneConfig
from gesture_daemon.logs import get_logger

OnFrame = Callable[[PaveFrame, float], None]

log = get_logger("link.video")


class Backoff:
    """Capped exponential backoff: ``initial_s``, doubling to ``max_s``; ``jitter`` spreads each delay.

    With ``jitter`` j each delay is multiplied by a uniform factor in [1 - j, 1 + j] and capped again.
    """

    def __init__(
        self, initial_s: float, max_s: float, *, jitter: float = 0.0, rng: random.Random | None = None
    ) -> None:
        if not 0 < initial_s <= max_s:
            raise ValueError(f"backoff needs 0 < initial_s <= max_s, got {initial_s}, {max_s}")
        if not 0 <= jitter < 1:
            raise ValueError(f"jitter must be in [0, 1), got {jitter}")
        self.initial_s = initial_s
        self.max_s = max_s
        self.jitter = jitter
        self._rng = rng or random.Random()
        self._next = initial_s

    def reset(self) -> None:
        self._next = self.initial_s

    def next_delay(self) -> float:
        """The delay to wait now; the following one doubles (up to the cap)."""
        delay = self._next
        self._next = min(self.max_s, self._next * 2)
        if self.jitter:
            delay *= 1 + self._rng.uniform(-self.jitter, self.jitter)
        return min(self.max_s, delay)


class VideoLink:
    """Keep a TCP video connection to ``host:port`` and deliver its PaVE frames.

    ``on_frame(frame, arrival_s)`` is called from the event loop for every complete frame
    (``arrival_s`` from ``clock``); an exception from it ends ``run()`` with that exception.
    Counters: ``connects``, ``disconnects``, ``frames``, ``bytes_received``, ``resyncs`` and
    ``garbage_bytes`` (summed over connections); ``connected``, ``last_frame_s``.
    """

    def __init__(
        self,
        host: str,
        port: int,
        on_frame: OnFrame,
        *,
        reconnect_initial_s: float = 0.5,
        reconnect_max_s: float = 8.0,
        jitter: float = 0.0,
        connect_timeout_s: float = 2.0,
        read_timeout_s: float = 2.0,
        chunk_size: int = 64 * 1024,
        max_buffer: int = 2 * 1024 * 1024,
        clock: Callable[[], float] = time.monotonic,
        rng: random.Random | None = None,
    ) -> None:
        self.host = host
        self.port = port
        self.on_frame = on_frame
        self.backoff = Backoff(reconnect_initial_s, reconnect_max_s, jitter=jitter, rng=rng)
        self.connect_timeout_s = connect_timeout_s
        self.read_timeout_s = read_timeout_s
        self.chunk_size = chunk_size
        self.max_buffer = max_buffer
        self._clock = clock
        self._stop = asyncio.Event()
        self._writer: asyncio.StreamWriter | None = None
        self.parser: PaveParser | None = None
        self.connected = False
        self.connects = 0
        self.connect_failures = 0
        self.disconnects = 0
        self.frames = 0
        self.bytes_received = 0
        self.resyncs = 0
        self.garbage_bytes = 0
        self.last_frame_s: float | None = None
        self.delays: list[float] = []  # the last few backoff delays, newest last (bounded)

    @classmethod
    def from_config(cls, drone: DroneConfig, on_frame: OnFrame, **overrides: Any) -> VideoLink:
        """A link set up from the ``drone:`` config section (``overrides`` win)."""
        kwargs: dict[str, Any] = {
            "reconnect_initial_s": drone.video_reconnect_initial_s,
            "reconnect_max_s": max(drone.video_reconnect_max_s, drone.video_reconnect_initial_s),
            "read_timeout_s": drone.video_read_timeout_s,
        }
        kwargs.update(overrides)
        return cls(drone.host, drone.video_port, on_frame, **kwargs)

    def stop(self) -> None:
        """Ask ``run()`` to return (closing the connection)."""
        self._stop.set()
        if self._writer is not None:
            self._writer.close()

    async def run(self) -> None:
        """Connect, read, reconnect, until ``stop()`` or cancellation."""
        while not self._stop.is_set():
            got_frames = await self._session()
            if self._stop.is_set():
                break
            if got_frames:
                self.backoff.reset()
            delay = self.backoff.next_delay()
            self.delays = [*self.delays[-15:], delay]
            log.debug("video_reconnect_wait", delay_s=round(delay, 3))
            with contextlib.suppress(TimeoutError):
                async with asyncio.timeout(delay):
                    await self._stop.wait()

    async def _session(self) -> bool:
        """One connection attempt and its read loop; True if it delivered at least one frame."""
        try:
            async with asyncio.timeout(self.connect_timeout_s):
                reader, writer = await asyncio.open_connection(self.host, self.port, limit=self.chunk_size)
        except (OSError, TimeoutError) as err:
            self.connect_failures += 1
            log.info("video_connect_failed", host=self.host, port=self.port, error=type(err).__name__)
            return False
        self._writer = writer
        self.connected = True
        self.connects += 1
        parser = PaveParser(max_buffer=self.max_buffer)
        self.parser = parser
        log.info("video_connected", host=self.host, port=self.port, connects=self.connects)
        frames = 0
        reason = "stopped"
        try:
            while not self._stop.is_set():
                try:
                    async with asyncio.timeout(self.read_timeout_s):
                        data = await reader.read(self.chunk_size)
                except TimeoutError:
                    reason = "read_timeout"
                    break
                except OSError as err:
                    reason = f"error:{type(err).__name__}"
                    break
                if not data:
                    reason = "eof"
                    break
                now = self._clock()
                self.bytes_received += len(data)
                resyncs_before = parser.resyncs
                out = parser.feed(data)
                if parser.resyncs != resyncs_before:
                    self.resyncs += parser.resyncs - resyncs_before
                    log.info("video_resync", resyncs=self.resyncs, garbage_bytes=parser.garbage_bytes)
                for frame in out:
                    frames += 1
                    self.frames += 1
                    self.last_frame_s = now
                    try:
                        self.on_frame(frame, now)
                    except Exception:
                        reason = "callback_failed"
                        raise
        except asyncio.CancelledError:
            reason = "cancelled"
            raise
        finally:
            self.garbage_bytes += parser.garbage_bytes
            self.connected = False
            self._writer = None
            writer.close()
            with contextlib.suppress(OSError, TimeoutError):
                async with asyncio.timeout(1.0):
                    await writer.wait_closed()
            self.disconnects += 1
            log.info("video_disconnected", reason=reason, frames=frames, buffered=parser.buffered)
        return frames > 0
