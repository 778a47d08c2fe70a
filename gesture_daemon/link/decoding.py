"""The video decoding step every driver shares: encoded frames in, decoded pictures out.

Owns: the bounded backlog of encoded frames waiting for the decoder (the oldest dropped beyond
``MAX_BACKLOG``, counted), the one ``H264Decoder``, and the decode task that runs it off the event
loop (skipping to the newest IDR when it fell behind, if asked) and hands each picture on with
``on_picture(frame, now)``. Must not: receive from a socket (a driver's video side pushes the frames
in), know which drone sent them, or look at the pictures.
"""

from __future__ import annotations

import asyncio
import contextlib
from collections import deque
from collections.abc import Callable

from gesture_daemon.ardrone.pave import PaveFrame
from gesture_daemon.link.h264 import DecodedFrame, H264Decoder

MAX_BACKLOG = 90
"""Encoded frames waiting for the decoder; beyond this the oldest are dropped (3 s of video)."""

IDLE_WAIT_S = 0.5
"""The decode task beats at least this often while no frame arrives."""

OnPicture = Callable[[DecodedFrame, float], None]


class DecodePath:
    """``push`` encoded frames (from the event loop); ``run`` decodes them in a worker thread."""

    def __init__(
        self,
        on_picture: OnPicture,
        *,
        clock: Callable[[], float],
        beat: Callable[[float], None] = lambda now: None,
        skip_to_newest_idr: bool = True,
    ) -> None:
        self._on_picture = on_picture
        self._clock = clock
        self._beat = beat
        self._skip = skip_to_newest_idr
        self.decoder = H264Decoder()
        self._backlog: deque[tuple[PaveFrame, float]] = deque(maxlen=MAX_BACKLOG)
        self._event = asyncio.Event()
        self.dropped = 0
        self.decoded = 0

    def push(self, frame: PaveFrame, arrival_s: float) -> None:
        """One encoded frame as it arrived; the oldest waiting one goes if the backlog is full."""
        if len(self._backlog) == self._backlog.maxlen:
            self.dropped += 1
        self._backlog.append((frame, arrival_s))
        self._event.set()

    async def run(self) -> None:
        """Decode until cancelled; ``beat(now)`` on every round (the daemon's health rule)."""
        loop = asyncio.get_running_loop()
        while True:
            self._beat(self._clock())
            if not self._backlog:
                self._event.clear()
                with contextlib.suppress(TimeoutError):
                    async with asyncio.timeout(IDLE_WAIT_S):
                        await self._event.wait()
                continue
            batch = list(self._backlog)
            self._backlog.clear()
            if self._skip and len(batch) > 1:
                frames = await loop.run_in_executor(None, self.decoder.decode_backlog, batch)
            else:
                frames = []
                for frame, arrival in batch:
                    frames.extend(await loop.run_in_executor(None, self.decoder.decode, frame, arrival))
            now = self._clock()
            for decoded in frames:
                self.decoded += 1
                self._on_picture(decoded, now)
