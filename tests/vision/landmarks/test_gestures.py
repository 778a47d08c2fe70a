"""Gestures and distance from landmarks: real landmark sets from hands-real photographs (kept as a
small fixture, not the photographs) and constructed ones."""

from __future__ import annotations

import json
import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from gesture_daemon.config import VisionConfig
from gesture_daemon.vision.landmarks.gestures import (
    distance_from_landmarks_m,
    finger_extension,
    index_angle_deg,
    pixels_per_metre,
    read_hand,
)
from gesture_daemon.vision.landmarks.hand import HandLandmarks
from gesture_daemon.vision.landmarks.recognizer import rule_config
from gesture_daemon.vision.landmarks.region import Region

FIXTURE = Path(__file__).parent / "fixtures" / "hands_real_landmarks.json"
HANDS = json.loads(FIXTURE.read_text())["hands"]
RULES = rule_config(VisionConfig())


def _turn_ccw(points: np.ndarray) -> np.ndarray:
    """The landmarks of the photograph turned 90 degrees counter-clockwise (y down: up becomes left)."""
    p = points.copy()
    p[:, 0], p[:, 1] = points[:, 1], -points[:, 0]
    return p


@pytest.mark.parametrize("hand", HANDS, ids=lambda h: f"{h['label']}-{Path(h['file']).stem}")
def test_real_hands_read_as_their_gesture(hand: dict) -> None:
    reading = read_hand(np.array(hand["points"]), RULES)
    assert reading.gesture == hand["gesture"], reading


@pytest.mark.parametrize(
    "hand", [h for h in HANDS if h["label"] == "one_finger"], ids=lambda h: Path(h["file"]).stem
)
def test_one_finger_turned_sideways_is_go_only_towards_the_configured_side(hand: dict) -> None:
    up = np.array(hand["points"])
    left = _turn_ccw(up)
    right = _turn_ccw(_turn_ccw(left))
    assert read_hand(up, RULES).gesture == "none"  # a raised index is not go
    assert index_angle_deg(left) == pytest.approx(index_angle_deg(up) - 90.0, abs=1e-6)
    assert read_hand(left, RULES).gesture == "go"  # default: go points to the picture's left
    assert read_hand(right, RULES).gesture == "none"
    other_side = replace(RULES, go_points_to="picture_right")
    assert read_hand(right, other_side).gesture == "go"
    assert read_hand(left, other_side).gesture == "none"


def test_gestures_do_not_depend_on_the_hands_size_or_place() -> None:
    for hand in HANDS:
        p = np.array(hand["points"])
        small = p * 0.2 + np.array([17.0, -40.0, 0.0])
        assert read_hand(small, RULES).gesture == read_hand(p, RULES).gesture


def _straight_hand() -> np.ndarray:
    """An upright open hand: four straight fingers, the thumb out to the side."""
    p = np.zeros((21, 3))
    p[0] = (0, 100, 0)
    p[1:5] = [(-30, 90, 0), (-45, 70, 0), (-55, 55, 0), (-60, 45, 0)]
    for k, base in enumerate((5, 9, 13, 17)):
        x = -24 + 16 * k
        for j in range(4):
            p[base + j] = (x, -25.0 * j, 0)
    return p


def test_straight_and_curled_fingers() -> None:
    ext_straight = finger_extension(_straight_hand(), RULES)
    assert all(ext_straight[f] == 1.0 for f in ("index", "middle", "ring", "pinky"))
    assert read_hand(_straight_hand(), RULES).gesture == "palm"
    # fingers folded back towards the wrist: the tip is nearer the wrist than the PIP joint
    p = _straight_hand()
    for base in (5, 9, 13, 17):
        p[base + 2] = p[base + 1] + (0, 20, -10)
        p[base + 3] = p[base + 2] + (0, 20, 0)
    ext_curled = finger_extension(p, RULES)
    assert all(ext_curled[f] == 0.0 for f in ("index", "middle", "ring", "pinky"))
    assert read_hand(p, RULES).gesture == "fist"


def test_distance_scales_inversely_with_the_hands_size_in_pixels() -> None:
    hand = next(h for h in HANDS if h["label"] == "palm")
    pts, world = np.array(hand["points"]), np.array(hand["world"])
    d1 = distance_from_landmarks_m(pts, world, focal_px=355.0, hand_height_m=0.19)
    d2 = distance_from_landmarks_m(pts * 0.5, world, focal_px=355.0, hand_height_m=0.19)
    assert d2 == pytest.approx(2 * d1)
    # a bigger hand (by the config) at the same pixel size is farther away
    assert distance_from_landmarks_m(pts, world, 355.0, 0.21) == pytest.approx(d1 * 0.21 / 0.19)
    # a webcam selfie: a 640x480 photo's palm is 0.25-1 m from the camera
    assert 0.2 < d1 < 1.2
    assert pixels_per_metre(np.zeros((21, 3)), world, 0.19) == 0.0
    assert math.isinf(distance_from_landmarks_m(np.zeros((21, 3)), world, 355.0, 0.19))


def test_handedness_for_mirrored_and_unmirrored_pictures() -> None:
    region = Region(0.0, 0.0, 10.0)
    right_in_mirror = HandLandmarks(np.zeros((21, 3)), np.zeros((21, 3)), 0.99, 0.97, region)
    assert right_in_mirror.person_hand(mirrored=True) == "right"
    assert right_in_mirror.person_hand(mirrored=False) == "left"  # the drone's camera does not mirror
    left_in_mirror = replace(right_in_mirror, right_label=0.02)
    assert left_in_mirror.person_hand(mirrored=False) == "right"
