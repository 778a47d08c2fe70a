"""Recognizer internals on real numbers: OpenCV-equal grouping, scores, conflict resolution, distance."""

from __future__ import annotations

import math
from pathlib import Path

import cv2
import numpy as np
import pytest

from gesture_daemon.config import GESTURES, CameraConfig, VisionConfig
from gesture_daemon.errors import UserInputError
from gesture_daemon.synth.camera import distance_from_height_px, hand_height_px
from gesture_daemon.vision.cascades.recognizer import (
    Candidate,
    CascadeInfo,
    Recognizer,
    candidate_score,
    group_windows,
    read_cascade_info,
    resolve,
)
from gesture_daemon.vision.distance import estimate_distance_m, fit_hand_per_box, focal_for_frame

FACE = Path(cv2.data.haarcascades) / "haarcascade_frontalface_default.xml"


def _raw_windows(seed: int) -> np.ndarray:
    """Clusters of jittered boxes like a cascade's raw output, plus loners."""
    rng = np.random.default_rng(seed)
    rects = []
    for _ in range(4):
        x, y, s = rng.integers(0, 400), rng.integers(0, 200), rng.integers(24, 120)
        for _ in range(int(rng.integers(1, 9))):
            d = rng.integers(-3, 4, size=3)
            rects.append((x + d[0], y + d[1], s + d[2], s + d[2]))
    return np.asarray(rects, dtype=np.int32)


@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("k", [1, 2, 3, 5])
def test_grouping_equals_opencv_group_rectangles(seed: int, k: int) -> None:
    rects = _raw_windows(seed)
    ours = group_windows(rects, np.zeros(len(rects)), k)
    cv_rects, cv_weights = cv2.groupRectangles(rects.tolist(), k, 0.2)
    got = sorted((box, n) for box, n, _ in ours)
    want = sorted((tuple(int(v) for v in r), int(n)) for r, n in zip(cv_rects, cv_weights))
    assert got == want


def test_grouping_keeps_the_best_weight_of_each_cluster() -> None:
    rects = np.array([[10, 10, 40, 40], [11, 10, 40, 40], [12, 11, 41, 41], [300, 100, 30, 30]])
    weights = np.array([0.5, 2.5, 1.0, 9.0])
    ((box, n, best),) = group_windows(rects, weights, 2)
    assert n == 3 and best == 2.5 and box == (11, 10, 40, 40)


def test_cascade_info_reads_the_last_stage() -> None:
    info = read_cascade_info(FACE)
    assert info.window == (24, 24) and info.stages == 25 and info.weak_classifiers == 2913
    assert info.last_threshold == pytest.approx(-2.9928, abs=1e-3)
    assert info.last_max_sum > info.last_threshold


INFO = CascadeInfo(window=(20, 20), stages=10, weak_classifiers=60, last_threshold=-1.0, last_max_sum=3.0)


def test_score_grows_with_margin_and_support_and_is_bounded() -> None:
    assert candidate_score(-1.0, 0, INFO) == 0.0
    assert candidate_score(3.0, 10_000, INFO) == pytest.approx(1.0, abs=1e-3)
    assert candidate_score(1.0, 4, INFO) == pytest.approx(0.5)
    assert candidate_score(1.0, 8, INFO) > candidate_score(1.0, 4, INFO)
    assert candidate_score(2.0, 4, INFO) > candidate_score(1.0, 4, INFO)
    other = CascadeInfo((20, 20), 16, 200, last_threshold=-5.0, last_max_sum=15.0)
    # the same raw level weight means less for a cascade whose last stage spans more
    assert candidate_score(1.0, 4, other) < candidate_score(1.0, 4, INFO)


def test_resolve_picks_the_best_score_over_its_threshold() -> None:
    fist = Candidate("fist", (100, 100, 60, 60), 1.2, 7, candidate_score(1.2, 7, INFO))
    palm = Candidate("palm", (104, 98, 62, 62), 0.3, 4, candidate_score(0.3, 4, INFO))
    assert fist.score > palm.score
    assert resolve([palm, fist]) is fist
    assert resolve([palm, fist], {"fist": 0.9}) is palm
    assert resolve([palm, fist], {"fist": 0.9, "palm": 0.9}) is None
    assert resolve([]) is None


def test_resolve_breaks_ties_by_members_then_size() -> None:
    a = Candidate("go", (0, 0, 40, 40), 1.0, 5, 0.6)
    b = Candidate("v_shape", (200, 0, 40, 40), 1.0, 6, 0.6)
    c = Candidate("palm", (300, 0, 80, 80), 1.0, 6, 0.6)
    assert resolve([a, b]) is b
    assert resolve([a, b, c]) is c


def test_recognizer_with_real_cascades_returns_none_on_a_flat_frame() -> None:
    cfg = VisionConfig(cascades_dir=FACE.parent, cascades={g: FACE.name for g in GESTURES}, verifier=False)
    r = Recognizer(cfg)
    assert r.recognize(np.full((360, 640, 3), 128, np.uint8)) is None
    assert r.recognize_naive(np.full((360, 640), 90, np.uint8)) is None


def test_missing_and_broken_cascades_are_user_errors(tmp_path: Path) -> None:
    with pytest.raises(UserInputError, match="not found"):
        Recognizer(VisionConfig(cascades_dir=tmp_path))
    for g in GESTURES:
        (tmp_path / f"{g}.xml").write_text("<opencv_storage><x>1</x></opencv_storage>")
    with pytest.raises(UserInputError):
        Recognizer(VisionConfig(cascades_dir=tmp_path))


def test_focal_scales_with_the_frame_width() -> None:
    cam = CameraConfig()
    assert focal_for_frame(cam, 640, 360) == pytest.approx(cam.focal_px)
    assert focal_for_frame(cam, 1280, 720) == pytest.approx(2 * cam.focal_px)
    assert focal_for_frame(cam, 640, 368) == pytest.approx(cam.focal_px)


@pytest.mark.parametrize("distance", [0.4, 0.9144, 2.0, 3.5])
def test_distance_matches_the_synthetic_camera(distance: float) -> None:
    cam = CameraConfig()
    px = hand_height_px(distance)
    assert estimate_distance_m(px, cam, 640, 360) == pytest.approx(distance, rel=1e-9)
    assert estimate_distance_m(px, cam, 640, 360) == pytest.approx(distance_from_height_px(px))
    # a box 25 % taller than the hand, with the matching calibration, gives the same answer
    assert estimate_distance_m(px * 1.25, cam, 640, 360, hand_per_box=0.8) == pytest.approx(distance)
    # the same hand in a frame twice the size is twice as many pixels
    assert estimate_distance_m(2 * px, cam, 1280, 720) == pytest.approx(distance)
    assert math.isinf(estimate_distance_m(0, cam, 640, 360))


def test_fit_hand_per_box_recovers_the_ratio() -> None:
    cam = CameraConfig()
    rng = np.random.default_rng(3)
    d = rng.uniform(0.4, 3.0, 51)
    boxes = [hand_height_px(x) / 0.7 * float(rng.uniform(0.97, 1.03)) for x in d]
    ratio = fit_hand_per_box(boxes, list(d), cam, 640, 360)
    assert ratio == pytest.approx(0.7, rel=0.02)
    with pytest.raises(ValueError):
        fit_hand_per_box([], [], cam, 640, 360)
