"""The distance estimate: pinhole camera model from a detected box to metres.

Owns: the focal length for the frame actually seen (scaled when it differs from the configured
camera resolution), the box-to-hand calibration (a cascade's square box is not the hand's true
height), and the ``distance_m`` formula. Must not: run a classifier or know about the drone.

Model: ``distance_m = hand_height_m * focal_px / hand_height_px`` where
``hand_height_px = box_height_px * hand_per_box`` and ``hand_per_box`` is the per-gesture ratio of
the hand's true height to the recognizer's box height, fitted on synthetic frames with known
distance (``VisionConfig.hand_per_box``; see cascades/README.md for the fit and its error).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from gesture_daemon.config import CameraConfig


def focal_for_frame(camera: CameraConfig, width_px: int, height_px: int) -> float:
    """Focal length in pixels for a frame of ``width_px`` x ``height_px``.

    The configured focal (from the diagonal field of view at ``camera.width_px`` x
    ``camera.height_px``) is scaled by the width ratio: a resized frame scales both sides alike, and
    the drone's 640x368 encoded frames only pad rows, which must not change the focal.
    """
    if width_px <= 0 or height_px <= 0:
        raise ValueError(f"frame size must be positive, got {width_px}x{height_px}")
    return camera.focal_px * (width_px / camera.width_px)


def estimate_distance_m(
    box_height_px: float,
    camera: CameraConfig,
    frame_width_px: int,
    frame_height_px: int,
    hand_per_box: float = 1.0,
) -> float:
    """Distance to the hand from a detected box's height, in metres (``inf`` for an empty box)."""
    hand_px = box_height_px * hand_per_box
    if hand_px <= 0:
        return math.inf
    return camera.hand_height_m * focal_for_frame(camera, frame_width_px, frame_height_px) / hand_px


def fit_hand_per_box(
    box_heights_px: Sequence[float],
    true_distances_m: Sequence[float],
    camera: CameraConfig,
    frame_width_px: int,
    frame_height_px: int,
) -> float:
    """The ``hand_per_box`` ratio that makes the estimate unbiased in the median.

    Each pair gives the ratio of the true hand height in pixels (from the true distance) to the box
    height; the median of those ratios makes the median signed relative error zero.
    """
    focal = focal_for_frame(camera, frame_width_px, frame_height_px)
    ratios = sorted(
        camera.hand_height_m * focal / d / h
        for h, d in zip(box_heights_px, true_distances_m, strict=True)
        if h > 0 and d > 0
    )
    if not ratios:
        raise ValueError("no usable (box height, distance) pairs to fit")
    mid = len(ratios) // 2
    if len(ratios) % 2:
        return ratios[mid]
    return 0.5 * (ratios[mid - 1] + ratios[mid])
