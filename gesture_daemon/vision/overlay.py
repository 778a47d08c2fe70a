"""Drawing what the recognizer saw on a frame: the hand's box, its 21 landmarks and bones, the
gesture, score and distance.

Owns: the one picture of a ``Detection`` that ``detect --draw``, the console and ``replay --draw``
share. Must not: recognize anything, or change the frame it is given (it draws on a copy).
"""

from __future__ import annotations

import math

import cv2
import numpy as np

from gesture_daemon.vision.detection import Detection

BONES: tuple[tuple[int, int], ...] = (
    (0, 1), (1, 2), (2, 3), (3, 4),
    (0, 5), (5, 6), (6, 7), (7, 8),
    (5, 9), (9, 10), (10, 11), (11, 12),
    (9, 13), (13, 14), (14, 15), (15, 16),
    (13, 17), (0, 17), (17, 18), (18, 19), (19, 20),
)  # fmt: skip
"""MediaPipe's hand skeleton: the thumb, each finger, and the palm's outline."""

GREEN = (0, 255, 0)
RED = (0, 0, 255)
WHITE = (255, 255, 255)


def draw_detection(image: np.ndarray, d: Detection | None, *, label: bool = True) -> np.ndarray:
    """A copy of ``image`` (BGR) with ``d`` drawn on it (``none`` in the corner when there is no detection)."""
    out = image.copy()
    scale = max(1.0, out.shape[1] / 640.0)
    thick = max(1, round(2 * scale))
    if d is None:
        if label:
            cv2.putText(
                out,
                "none",
                (8, round(24 * scale)),
                cv2.FONT_HERSHEY_SIMPLEX,
                0.7 * scale,
                RED,
                thick,
                cv2.LINE_AA,
            )
        return out
    x, y, w, h = d.box
    cv2.rectangle(out, (x, y), (x + w, y + h), GREEN, thick)
    if d.landmarks is not None:
        pts = [(round(p[0]), round(p[1])) for p in d.landmarks]
        for a, b in BONES:
            cv2.line(out, pts[a], pts[b], WHITE, max(1, thick - 1), cv2.LINE_AA)
        for i, p in enumerate(pts):
            cv2.circle(out, p, max(2, thick), RED if i in (4, 8, 12, 16, 20) else GREEN, -1, cv2.LINE_AA)
    if label:
        dist = f" {d.distance_m:.2f}m" if math.isfinite(d.distance_m) else ""
        text = f"{d.gesture} {d.score:.2f}{dist}"
        cv2.putText(
            out,
            text,
            (x, max(round(16 * scale), y - 6)),
            cv2.FONT_HERSHEY_SIMPLEX,
            0.55 * scale,
            GREEN,
            thick,
            cv2.LINE_AA,
        )
    return out
