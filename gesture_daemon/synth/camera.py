"""Pinhole model of the AR.Drone 2.0 front camera, as the renderer and the distance estimate see it.

Owns: the focal length from a diagonal field of view, and the two-way mapping between a hand's
distance and its height in pixels. Must not: draw anything or read configuration files.

The focal length follows ``gesture_daemon.config.CameraConfig.focal_px`` exactly:
``f = (diagonal / 2) / tan(fov / 2)``; for 640x360 and 92° that is about 354.6 px.

"Hand height" is the vertical extent, in the image, of the open hand's tight bounding box (from
the wrist crease to the fingertips, forearm excluded) held upright with no in-plane tilt:
``hand_height_m`` (0.19 m by default) at the scene's distance. At 3 ft (0.9144 m) this gives about
74 px; at 2.5 m about 27 px. How the renderer scales the other gestures depends on the look
(``synth.render._sizing_height``): in the ``stylized`` look (the cascades') every gesture's own box
is this tall, so a box height turns straight into a distance with :func:`distance_from_height_px`
(and the cascades' per-gesture ``hand_per_box``); in the ``realistic`` look one hand is drawn
whatever it shows, as a real hand is, so a fist's box is about 0.6 and a sideways go's about 0.5 of
it (the landmark backend reads the hand's own size, not its box).
"""

from __future__ import annotations

import math

DEFAULT_WIDTH_PX = 640
DEFAULT_HEIGHT_PX = 360
DEFAULT_DIAGONAL_FOV_DEG = 92.0
DEFAULT_HAND_HEIGHT_M = 0.19
THREE_FEET_M = 0.9144


def focal_px(
    width: int = DEFAULT_WIDTH_PX,
    height: int = DEFAULT_HEIGHT_PX,
    diagonal_fov_deg: float = DEFAULT_DIAGONAL_FOV_DEG,
) -> float:
    """Focal length in pixels of a pinhole camera with this frame size and diagonal field of view."""
    if width <= 0 or height <= 0:
        raise ValueError(f"frame size must be positive, got {width}x{height}")
    if not 0.0 < diagonal_fov_deg < 180.0:
        raise ValueError(f"diagonal field of view must be in (0, 180) degrees, got {diagonal_fov_deg}")
    diag = math.hypot(width, height)
    return (diag / 2.0) / math.tan(math.radians(diagonal_fov_deg) / 2.0)


def hand_height_px(
    distance_m: float,
    hand_height_m: float = DEFAULT_HAND_HEIGHT_M,
    width: int = DEFAULT_WIDTH_PX,
    height: int = DEFAULT_HEIGHT_PX,
    diagonal_fov_deg: float = DEFAULT_DIAGONAL_FOV_DEG,
) -> float:
    """Height in pixels of a hand ``hand_height_m`` tall at ``distance_m`` from the camera."""
    if distance_m <= 0:
        raise ValueError(f"distance must be positive, got {distance_m}")
    return focal_px(width, height, diagonal_fov_deg) * hand_height_m / distance_m


def distance_from_height_px(
    height_px: float,
    hand_height_m: float = DEFAULT_HAND_HEIGHT_M,
    width: int = DEFAULT_WIDTH_PX,
    height: int = DEFAULT_HEIGHT_PX,
    diagonal_fov_deg: float = DEFAULT_DIAGONAL_FOV_DEG,
) -> float:
    """Distance in metres of a hand whose box is ``height_px`` tall (inverse of :func:`hand_height_px`)."""
    if height_px <= 0:
        raise ValueError(f"height must be positive, got {height_px}")
    return focal_px(width, height, diagonal_fov_deg) * hand_height_m / height_px
