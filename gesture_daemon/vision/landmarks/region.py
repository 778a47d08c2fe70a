"""Hand regions: the rotated square the landmark model looks at, from a palm or from landmarks.

Owns: the region geometry of MediaPipe's ``palm_detection_detection_to_roi`` and
``hand_landmark_landmarks_to_roi`` graphs (the rotation that puts the fingers up, the square of
the long side, the scale and shift), the affine map from the frame into a region's crop, and the
projection of crop points back into the frame. Plain geometry in frame pixels; no model here.

Convention: a region is ``(cx, cy, size, up_x, up_y)``: its centre and side in frame pixels and
the unit vector, in frame coordinates (y down), of the crop's "up" (wrist towards fingers). The
crop's x axis is ``(-up_y, up_x)`` rotated so that the map is a rotation, never a mirror.

Numbers (MediaPipe 0.10.21): from a palm, the direction wrist centre (keypoint 0) to middle-finger
base (keypoint 2), the box's long side, scale 2.6 and a shift of half the box height towards the
fingers; from landmarks, the direction wrist to the mean of the middle PIP and the mean of the index
and ring PIPs, the box of 12 palm-and-base points in the rotated frame, scale 2.0 and a shift of
0.1 of the box height towards the fingers.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

PALM_SCALE = 2.6
PALM_SHIFT_Y = -0.5
LANDMARK_SCALE = 2.0
LANDMARK_SHIFT_Y = -0.1
ROI_POINTS = (0, 1, 2, 3, 5, 6, 9, 10, 13, 14, 17, 18)
"""The landmarks whose box gives the next frame's region (wrist, thumb base, finger bases and PIPs)."""


@dataclass(frozen=True)
class Region:
    """A rotated square region of the frame."""

    cx: float
    cy: float
    size: float
    up_x: float = 0.0
    up_y: float = -1.0

    @property
    def axes(self) -> tuple[np.ndarray, np.ndarray]:
        """The crop's x and y axes in frame coordinates (unit vectors)."""
        ey = np.array([-self.up_x, -self.up_y])
        ex = np.array([ey[1], -ey[0]])
        return ex, ey

    @property
    def angle_deg(self) -> float:
        """The hand's direction, degrees clockwise from the picture's up (0 = fingers up)."""
        return math.degrees(math.atan2(self.up_x, -self.up_y))

    def affine(self, crop_px: int) -> np.ndarray:
        """The 2x3 matrix mapping frame pixels into a ``crop_px`` square crop of this region."""
        ex, ey = self.axes
        k = crop_px / self.size
        c = np.array([self.cx, self.cy])
        half = crop_px / 2.0
        return np.array(
            [
                [k * ex[0], k * ex[1], half - k * float(c @ ex)],
                [k * ey[0], k * ey[1], half - k * float(c @ ey)],
            ],
            dtype=np.float64,
        )

    def to_frame(self, crop_points: np.ndarray, crop_px: int) -> np.ndarray:
        """Points ``(N, 2 or 3)`` in crop pixels into frame pixels; a third column (depth, in crop
        pixels) is scaled by the same factor."""
        pts = np.asarray(crop_points, dtype=np.float64)
        ex, ey = self.axes
        k = self.size / crop_px
        rel = (pts[:, :2] - crop_px / 2.0) * k
        xy = np.array([self.cx, self.cy]) + rel[:, :1] * ex + rel[:, 1:2] * ey
        if pts.shape[1] == 2:
            return xy
        return np.column_stack([xy, pts[:, 2] * k])

    def corners(self) -> np.ndarray:
        """The four corners in frame pixels (top-left, top-right, bottom-right, bottom-left of the crop)."""
        s = self.size / 2.0
        ex, ey = self.axes
        c = np.array([self.cx, self.cy])
        return np.array([c - s * ex - s * ey, c + s * ex - s * ey, c + s * ex + s * ey, c - s * ex + s * ey])


def _unit(dx: float, dy: float) -> tuple[float, float]:
    n = math.hypot(dx, dy)
    if n < 1e-9:
        return 0.0, -1.0
    return dx / n, dy / n


def _transformed(
    cx: float, cy: float, w: float, h: float, up: tuple[float, float], scale: float, shift_y: float
) -> Region:
    """The rect (centre, w along the crop x, h along the crop y) shifted by ``shift_y`` of its height
    along the crop's y, made square on its long side, scaled."""
    ux, uy = up
    # crop y points from fingers to wrist: (-ux, -uy)
    cx2 = cx + shift_y * h * -ux
    cy2 = cy + shift_y * h * -uy
    return Region(cx2, cy2, max(w, h) * scale, ux, uy)


def region_from_palm(cx: float, cy: float, w: float, h: float, keypoints: np.ndarray) -> Region:
    """The landmark model's region for a palm detection (box and keypoints in frame pixels)."""
    wrist = keypoints[0]
    middle = keypoints[2]
    up = _unit(float(middle[0] - wrist[0]), float(middle[1] - wrist[1]))
    return _transformed(cx, cy, w, h, up, PALM_SCALE, PALM_SHIFT_Y)


def region_from_landmarks(points: np.ndarray) -> Region:
    """The next frame's region from this frame's 21 landmarks (frame pixels; only x, y used)."""
    p = np.asarray(points, dtype=np.float64)[:, :2]
    wrist = p[0]
    tip = ((p[6] + p[14]) / 2.0 + p[10]) / 2.0
    up = _unit(float(tip[0] - wrist[0]), float(tip[1] - wrist[1]))
    region = Region(0.0, 0.0, 1.0, *up)
    ex, ey = region.axes
    sub = p[list(ROI_POINTS)]
    along_x = sub @ ex
    along_y = sub @ ey
    mid_x = (along_x.min() + along_x.max()) / 2.0
    mid_y = (along_y.min() + along_y.max()) / 2.0
    centre = mid_x * ex + mid_y * ey
    w = float(along_x.max() - along_x.min())
    h = float(along_y.max() - along_y.min())
    return _transformed(float(centre[0]), float(centre[1]), w, h, up, LANDMARK_SCALE, LANDMARK_SHIFT_Y)
