"""Hand regions: rotation, scale and shift from a palm or from landmarks; the crop map both ways."""

from __future__ import annotations

import math

import numpy as np
import pytest

from gesture_daemon.vision.landmarks.region import Region, region_from_landmarks, region_from_palm


def _kps(wrist: tuple[float, float], middle: tuple[float, float]) -> np.ndarray:
    k = np.zeros((7, 2))
    k[0] = wrist
    k[2] = middle
    return k


def test_upright_palm_region_is_square_scaled_and_shifted_towards_the_fingers() -> None:
    r = region_from_palm(100.0, 200.0, 40.0, 30.0, _kps((100, 220), (100, 180)))
    assert (r.up_x, r.up_y) == pytest.approx((0.0, -1.0))
    assert r.size == pytest.approx(40.0 * 2.6)
    assert (r.cx, r.cy) == pytest.approx((100.0, 200.0 - 0.5 * 30.0))
    assert r.angle_deg == pytest.approx(0.0)


def test_palm_pointing_right_rotates_the_region_and_its_shift() -> None:
    r = region_from_palm(100.0, 200.0, 30.0, 30.0, _kps((80, 200), (120, 200)))
    assert r.angle_deg == pytest.approx(90.0)
    assert (r.cx, r.cy) == pytest.approx((115.0, 200.0))


def test_crop_map_and_its_inverse_round_trip_without_mirroring() -> None:
    r = Region(300.0, 150.0, 80.0, math.sin(0.6), -math.cos(0.6))
    m = r.affine(224)
    pts = np.array([[300.0, 150.0], [320.0, 140.0], [250.0, 190.0]])
    crop = (m[:, :2] @ pts.T).T + m[:, 2]
    assert crop[0] == pytest.approx((112.0, 112.0))
    assert r.to_frame(crop, 224) == pytest.approx(pts)
    assert np.linalg.det(m[:, :2]) > 0  # a rotation and scale, never a mirror
    # the crop's top centre lies along "up" from the centre
    top = r.to_frame(np.array([[112.0, 0.0]]), 224)[0]
    assert top == pytest.approx((300 + 40 * math.sin(0.6), 150 - 40 * math.cos(0.6)))


def test_depth_is_scaled_like_x() -> None:
    r = Region(0.0, 0.0, 112.0)
    out = r.to_frame(np.array([[112.0, 112.0, 22.4]]), 224)
    assert out[0, 2] == pytest.approx(11.2)


def test_next_region_from_landmarks_follows_the_hand() -> None:
    # an upright hand: wrist at the bottom, finger bases and PIPs above
    pts = np.zeros((21, 3))
    pts[0] = (200, 300, 0)
    for i, x in zip((5, 9, 13, 17), (180, 195, 210, 225)):
        pts[i] = (x, 240, 0)
        pts[i + 1] = (x, 215, 0)
        pts[i + 2] = (x, 200, 0)
        pts[i + 3] = (x, 185, 0)
    pts[1:5] = [(175, 290, 0), (160, 275, 0), (150, 260, 0), (145, 250, 0)]
    r = region_from_landmarks(pts)
    assert r.angle_deg == pytest.approx(math.degrees(math.atan2(-5, 85)), abs=1e-6)
    assert r.size == pytest.approx(2.0 * 85.0, rel=0.05)  # long side of the palm box, doubled
    # the same hand moved 50 px right and turned 90 degrees clockwise gives the same region, moved and turned
    c, s = 0.0, 1.0
    rot = np.array([[c, -s], [s, c]])
    turned = pts.copy()
    turned[:, :2] = (pts[:, :2] - (200, 300)) @ rot.T + (250, 300)
    r2 = region_from_landmarks(turned)
    assert r2.size == pytest.approx(r.size, rel=1e-6)
    assert r2.angle_deg == pytest.approx(r.angle_deg + 90.0, abs=1e-6)
