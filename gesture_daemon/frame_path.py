"""The frame path past the decoder: decoded pictures → frame queue → classifier pool → the pilot.

Owns: the bounded newest-wins ``FrameQueue``, the ``ClassifierPool`` built on it, the newest decoded
picture (for ``pictures``), telling the pilot that video arrives (``VideoFrameSeen``) and what the
recognizer saw (``ClassifierResult``, with the frame's age), and publishing both for the console and
the recorder. Must not: decode (the drone's driver does), look at pixels (``vision`` does), decide
what to fly.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from gesture_daemon.config import Settings
from gesture_daemon.control.events import ClassifierResult, Event, VideoFrameSeen
from gesture_daemon.link.drone import DecodedFrame
from gesture_daemon.telemetry import Telemetry
from gesture_daemon.vision.pipeline import Classified, ClassifierPool, FrameQueue

Feed = Callable[[Event, float], None]


class FramePath:
    """``on_picture`` takes each decoded picture; ``run`` classifies until cancelled."""

    def __init__(
        self,
        settings: Settings,
        recognizer_factory: Callable[[], Any],
        feed: Feed,
        telemetry: Telemetry,
        *,
        clock: Callable[[], float],
        on_classified: Callable[[int], None] | None = None,
    ) -> None:
        self._settings = settings
        self._factory = recognizer_factory
        self._feed = feed
        self._telemetry = telemetry
        self._clock = clock
        self._after = on_classified
        self.queue = FrameQueue(settings.video.frame_queue_size)
        self.pool: ClassifierPool | None = None
        self.last_picture: DecodedFrame | None = None

    def open(self) -> None:
        """Build the pool, and load one recognizer up front so a bad model is a start-up error."""
        v = self._settings.vision
        self.pool = ClassifierPool(
            self.queue,
            self._factory,
            self._on_classified,
            workers=v.workers,
            kind=v.worker_kind,
            max_age_s=self._settings.video.max_frame_age_s,
            clock=self._clock,
            fan_out=v.search_fan_out,
        )
        self._factory()

    async def run(self) -> None:
        """Classify until cancelled (``open`` first)."""
        assert self.pool is not None, "FramePath.open() first"
        await self.pool.run()

    def oldest_in_flight_s(self) -> float | None:
        """When the longest-running classification began (None when idle)."""
        return None if self.pool is None else self.pool.oldest_in_flight_s()

    def on_picture(self, picture: DecodedFrame, now: float) -> None:
        """One decoded picture: the newest, published, queued for a classifier, seen by the pilot."""
        self.last_picture = picture
        self._telemetry.publish("frame", now, picture)
        self.queue.put(picture)
        self._feed(VideoFrameSeen(picture.frame_number), now)

    async def _on_classified(self, result: Classified) -> None:
        now = self._clock()
        det = result.detection
        self._telemetry.publish("classified", now, result)
        self._feed(
            ClassifierResult(
                frame_number=result.frame_number,
                gesture=None if det is None else det.gesture,
                score=0.0 if det is None else float(det.score),
                distance_m=None if det is None else float(det.distance_m),
                frame_age_s=now - result.arrival_s,
                bearing_deg=None if det is None else float(det.bearing_deg),
            ),
            now,
        )
        if self._after is not None:  # lockstep: the in-process simulator's clock may run on
            self._after(result.frame_number)
