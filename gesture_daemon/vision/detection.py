"""What every recognizer backend answers for one frame, and the camera geometry they share.

Owns: the ``Detection`` record (gesture, box, score, distance, bearing, and the landmarks when the
backend has them), the ``Recognizer`` protocol the daemon, ``detect``, ``evaluate`` and the
benchmarks use, and the bearing of an image point through the camera model. Must not: run a
model, or know which backend made a detection beyond its ``backend`` name.

Bearing convention: degrees from the camera's optical axis, positive to the drone's right (the
right of the picture, since the drone's front camera is not mirrored), ``atan((x - cx) / f)``
with the focal length of the frame actually seen (``vision.distance.focal_for_frame``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from gesture_daemon.config import CameraConfig
from gesture_daemon.vision.distance import focal_for_frame

Box = tuple[int, int, int, int]
"""``(x, y, width, height)`` in frame pixels."""


@dataclass(frozen=True)
class Detection:
    """A recognizer's answer for one frame: one hand showing one gesture.

    ``landmarks`` are the 21 hand points in frame pixels (x, y, and z relative to the wrist, in the
    same pixel scale) when the backend computes them, else ``None``; ``handedness`` is ``"left"`` or
    ``"right"`` (the person's own hand) when known. ``bearing_deg`` is where the operator is: the
    wrist with landmarks, the box centre without.
    """

    gesture: str
    box: Box
    score: float
    distance_m: float
    neighbors: int = 0
    bearing_deg: float = 0.0
    landmarks: tuple[tuple[float, float, float], ...] | None = None
    handedness: str | None = None
    presence: float | None = None
    backend: str = "cascades"
    extra: dict[str, float] = field(default_factory=dict, compare=False)


class Recognizer(Protocol):
    """What callers need of a backend (``vision.backends.make_recognizer`` builds one).

    ``recognize`` is the video path (tracking across consecutive frames, the search spread over
    frames); ``recognize_full`` treats the frame as a still (no memory of earlier frames);
    ``reset`` forgets any tracked hand; ``tracking`` says whether one is tracked (the classifier pool
    sends a tracked hand's frames to its worker, ``vision.lanes``).
    """

    @property
    def tracking(self) -> bool: ...

    def recognize(self, frame: np.ndarray) -> Detection | None: ...

    def recognize_full(self, frame: np.ndarray) -> Detection | None: ...

    def reset(self) -> None: ...


def bearing_deg(x_px: float, camera: CameraConfig, frame_width_px: int, frame_height_px: int) -> float:
    """Horizontal bearing of image column ``x_px``, in degrees, positive to the right of the picture."""
    focal = focal_for_frame(camera, frame_width_px, frame_height_px)
    return math.degrees(math.atan2(x_px - frame_width_px / 2.0, focal))
