"""The pinhole model of the AR.Drone 2.0 front camera."""

from __future__ import annotations

import math

import pytest

from gesture_daemon.config import CameraConfig
from gesture_daemon.synth import camera


def test_focal_matches_config_semantics() -> None:
    cfg = CameraConfig()
    assert camera.focal_px() == pytest.approx(cfg.focal_px, rel=1e-12)
    assert camera.focal_px() == pytest.approx(354.6, abs=0.1)
    cfg2 = CameraConfig(width_px=1280, height_px=720, diagonal_fov_deg=80.0)
    assert camera.focal_px(1280, 720, 80.0) == pytest.approx(cfg2.focal_px, rel=1e-12)


def test_hand_heights_at_three_feet_and_far() -> None:
    assert camera.hand_height_px(camera.THREE_FEET_M) == pytest.approx(73.7, abs=0.5)
    assert camera.hand_height_px(2.5) == pytest.approx(26.95, abs=0.1)
    assert camera.hand_height_px(1.0, hand_height_m=0.38) == pytest.approx(
        4 * camera.hand_height_px(2.0, 0.19)
    )


@pytest.mark.parametrize("d", [0.3, 0.9, 1.7, 2.5, 6.0])
def test_distance_inverts_height(d: float) -> None:
    assert camera.distance_from_height_px(camera.hand_height_px(d)) == pytest.approx(d, rel=1e-12)


@pytest.mark.parametrize(
    "call",
    [
        lambda: camera.focal_px(0, 360),
        lambda: camera.focal_px(640, 360, 180.0),
        lambda: camera.hand_height_px(0.0),
        lambda: camera.hand_height_px(-1.0),
        lambda: camera.distance_from_height_px(0.0),
        lambda: camera.focal_px(640, 360, math.nan),
    ],
)
def test_bad_arguments_raise_value_error(call: object) -> None:
    with pytest.raises(ValueError):
        call()  # type: ignore[operator]
