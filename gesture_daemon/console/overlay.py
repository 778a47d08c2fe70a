"""The recognizer's output drawn on a video frame, and the frame as a JPEG for the console.

Owns: ``draw_overlay`` (hand box, landmarks with the hand's skeleton when the backend has them,
gesture and score) and ``encode_frame`` (overlay + JPEG). Must not: decide anything or touch the
event loop; the console calls ``encode_frame`` in its own worker thread.
"""

from __future__ import annotations

from typing import Any

import cv2
import numpy as np

from gesture_daemon.vision.overlay import BONES

BOX_BGR = (0, 220, 0)
"""Colour of the hand box and label background (green)."""

LANDMARK_BGR = (0, 200, 255)
"""Colour of the landmark points and skeleton (amber)."""

HAND_CONNECTIONS = BONES
"""The 21-point hand skeleton, shared with ``detect --draw`` (``vision.overlay``)."""


class OverlayError(ValueError):
    """A frame that cannot be drawn on or encoded (not an HxWx3 uint8 picture)."""


def draw_overlay(image: np.ndarray, detection: Any) -> np.ndarray:
    """A copy of ``image`` (BGR uint8) with ``detection`` (a ``Detection`` or None) drawn on it."""
    if image.ndim != 3 or image.shape[2] != 3 or image.dtype != np.uint8:
        raise OverlayError(f"expected an HxWx3 uint8 frame, got {image.shape} {image.dtype}")
    out = image.copy()
    if detection is None:
        return out
    x, y, w, h = (int(v) for v in detection.box)
    cv2.rectangle(out, (x, y), (x + w, y + h), BOX_BGR, 2)
    landmarks = getattr(detection, "landmarks", None)
    if landmarks:
        pts = [(round(p[0]), round(p[1])) for p in landmarks]
        for a, b in HAND_CONNECTIONS:
            if a < len(pts) and b < len(pts):
                cv2.line(out, pts[a], pts[b], LANDMARK_BGR, 1, cv2.LINE_AA)
        for p in pts:
            cv2.circle(out, p, 3, LANDMARK_BGR, -1, cv2.LINE_AA)
    label = f"{detection.gesture} {float(detection.score):.2f}"
    (tw, th), base = cv2.getTextSize(label, cv2.FONT_HERSHEY_SIMPLEX, 0.5, 1)
    ty = y - 4 if y - th - base - 4 >= 0 else y + h + th + 4
    cv2.rectangle(out, (x, ty - th - 2), (x + tw + 4, ty + base), BOX_BGR, -1)
    cv2.putText(out, label, (x + 2, ty), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (0, 0, 0), 1, cv2.LINE_AA)
    return out


def encode_frame(image: np.ndarray, detection: Any, quality: int) -> bytes:
    """``image`` with the overlay, as JPEG bytes."""
    ok, data = cv2.imencode(".jpg", draw_overlay(image, detection), [cv2.IMWRITE_JPEG_QUALITY, int(quality)])
    if not ok:
        raise OverlayError("JPEG encoding failed")
    return bytes(data.tobytes())
