"""A face is not a hand: the veto on a newly found hand that sits on a face.

Owns: ``FaceVeto``, which looks for a frontal face (OpenCV's stock Haar cascade
``haarcascade_frontalface_default.xml``, shipped inside opencv-python-headless) in a small window
around a hand the search has just found, and says whether the hand is that face. Must not: run on
every frame (only on a new find, so it costs nothing while a hand is tracked or nothing is found) or
decide the gesture.

Why: to the palm detector and the landmark model a small face on its neck looks like an open hand on
a wrist. The operator's face is in nearly every frame the drone sees, and at 1.5-2.5 m (a face of
20-40 px) the landmark model gives it a hand presence above 0.9 and the rules read it as a palm: a
take-off nobody asked for. A real hand raised beside the face is not vetoed (its centre is outside
the face's box); a hand held over the face hides the face, so nothing vetoes it either.
"""

from __future__ import annotations

import cv2
import numpy as np

CONTEXT = 2.5
"""The window searched for a face: this many times the hand's box, centred on it."""

FACE_PX = 64.0
"""The window is scaled so that a face the size of the hand's box is about this many pixels."""

MIN_NEIGHBORS = 3
"""Haar detections that must agree on a face (OpenCV's usual 3)."""


class FaceVeto:
    """``vetoes(gray, box)``: whether the hand box ``(x, y, w, h)`` in ``gray`` lies on a face."""

    def __init__(self) -> None:
        path = str(cv2.data.haarcascades) + "haarcascade_frontalface_default.xml"  # type: ignore[attr-defined]
        self._cascade = cv2.CascadeClassifier(path)
        if self._cascade.empty():
            raise RuntimeError(f"OpenCV's frontal face cascade did not load from {path}")
        self.checks = 0
        self.vetoed = 0

    def vetoes(self, gray: np.ndarray, box: tuple[float, float, float, float]) -> bool:
        x, y, w, h = box
        side = max(w, h)
        if side < 4:
            return False
        self.checks += 1
        cx, cy = x + w / 2, y + h / 2
        half = CONTEXT * side / 2
        H, W = gray.shape[:2]
        x0, y0 = max(0, int(cx - half)), max(0, int(cy - half))
        x1, y1 = min(W, int(cx + half) + 1), min(H, int(cy + half) + 1)
        if x1 - x0 < 8 or y1 - y0 < 8:
            return False
        scale = FACE_PX / side
        window = cv2.resize(
            gray[y0:y1, x0:x1],
            (max(1, round((x1 - x0) * scale)), max(1, round((y1 - y0) * scale))),
            interpolation=cv2.INTER_LINEAR if scale > 1 else cv2.INTER_AREA,
        )
        faces = self._cascade.detectMultiScale(
            window,
            scaleFactor=1.1,
            minNeighbors=MIN_NEIGHBORS,
            minSize=(round(FACE_PX * 0.5), round(FACE_PX * 0.5)),
            maxSize=(round(FACE_PX * 2.0), round(FACE_PX * 2.0)),
        )
        hx, hy = (cx - x0) * scale, (cy - y0) * scale
        for fx, fy, fw, fh in np.asarray(faces).reshape(-1, 4):
            if fx <= hx <= fx + fw and fy <= hy <= fy + fh:
                self.vetoed += 1
                return True
        return False
