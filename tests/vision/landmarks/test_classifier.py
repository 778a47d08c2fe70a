"""The hand-shape classifier and the gesture decision built on it: real hands from hands-real's
training sessions (the landmark fixture), hands composed from their fingers, the shipped weights."""

from __future__ import annotations

import json
import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from gesture_daemon.config import ConfigError, VisionConfig
from gesture_daemon.train.gesture_trainer import compose_hands
from gesture_daemon.vision.landmarks.classifier import (
    DEFAULT_WEIGHTS,
    SHAPES,
    ShapeClassifier,
    canonical_points,
    shape_features,
)
from gesture_daemon.vision.landmarks.gestures import read_hand
from gesture_daemon.vision.landmarks.recognizer import rule_config, shape_classifier

FIXTURE = Path(__file__).parent / "fixtures" / "hands_real_landmarks.json"
HANDS = json.loads(FIXTURE.read_text())["hands"]
RULES = rule_config(VisionConfig())


def _points(label: str) -> list[np.ndarray]:
    return [np.array(h["points"]) for h in HANDS if h["label"] == label]


def _moved(
    points: np.ndarray, angle_deg: float, scale: float, shift: tuple[float, float], mirror: bool
) -> np.ndarray:
    p = points.copy()
    if mirror:
        p[:, 0] = -p[:, 0]
    a = math.radians(angle_deg)
    x, y = p[:, 0].copy(), p[:, 1].copy()
    p[:, 0] = math.cos(a) * x - math.sin(a) * y
    p[:, 1] = math.sin(a) * x + math.cos(a) * y
    p[:, :2] = p[:, :2] * scale + np.array(shift)
    p[:, 2] *= scale
    return p


@pytest.mark.parametrize("mirror", [False, True])
def test_features_do_not_depend_on_place_size_roll_or_which_hand(mirror: bool) -> None:
    for points in _points("palm")[:2] + _points("two_fingers")[:2]:
        f0 = shape_features(points)
        f1 = shape_features(_moved(points, 37.0, 0.31, (55.0, -20.0), mirror))
        assert np.allclose(f0, f1, atol=1e-6)


def test_canonical_points_put_the_middle_base_up_and_the_index_left() -> None:
    for points in _points("fist") + _points("palm"):
        p = canonical_points(_moved(points, 120.0, 2.0, (3.0, 4.0), False))
        assert p[0] == pytest.approx([0.0, 0.0])
        assert abs(p[9, 0]) < 1e-9 and p[9, 1] < 0  # straight up (y points down)
        assert p[5, 0] < p[17, 0]


def test_a_hand_with_no_size_gives_zero_features_not_an_error() -> None:
    assert np.all(np.isfinite(shape_features(np.zeros((21, 3)))))


def test_composed_hands_name_their_shapes() -> None:
    from gesture_daemon.train.gesture_data import HandRecord

    records = [
        HandRecord(
            h["label"], "fixture", h["session"], "full", h["file"], np.array(h["points"]), None, 1.0, 0.0
        )
        for h in HANDS
    ]
    hands, shapes = compose_hands(records, 400, np.random.default_rng(3))
    assert len(hands) == len(shapes) == 400
    assert set(shapes) <= set(SHAPES)
    assert shapes.count("none") > 200  # other poses outnumber the gestures
    assert {"fist", "palm", "v_shape", "little_finger", "index"} <= set(shapes)


def test_bad_weights_are_a_clear_error(tmp_path: Path) -> None:
    bad = tmp_path / "w.json"
    bad.write_text(json.dumps({"shapes": ["a"], "mean": [0.0], "scale": [1.0], "w1": [[1.0]], "b1": [0.0]}))
    with pytest.raises(ValueError, match="w2"):
        ShapeClassifier.load(bad)
    config = VisionConfig.model_validate({"landmarks": {"decision": "both", "shape_classifier": str(bad)}})
    with pytest.raises(ConfigError, match=r"vision\.landmarks\.shape_classifier"):
        shape_classifier(config)


def test_the_rules_alone_need_no_classifier() -> None:
    config = VisionConfig.model_validate(
        {"landmarks": {"decision": "rules", "shape_classifier": "/nonexistent"}}
    )
    assert shape_classifier(config) is None


# -- the shipped classifier ------------------------------------------------------------------------

SHIPPED = ShapeClassifier.load(DEFAULT_WEIGHTS) if DEFAULT_WEIGHTS.is_file() else None


@pytest.mark.parametrize("hand", HANDS, ids=lambda h: f"{h['label']}-{Path(h['file']).stem}")
def test_real_hands_keep_their_gesture_with_the_classifier(hand: dict) -> None:
    assert SHIPPED is not None, f"{DEFAULT_WEIGHTS} is shipped with the package"
    for decision in ("both", "classifier"):
        reading = read_hand(np.array(hand["points"]), replace(RULES, decision=decision), SHIPPED)
        assert reading.gesture == hand["gesture"], (decision, reading)


def _with_thumb_of(recipient: np.ndarray, donor: np.ndarray) -> np.ndarray:
    """``recipient``'s hand with ``donor``'s thumb (in the recipient's canonical frame)."""
    r, d = canonical_points(recipient), canonical_points(donor)
    r[[2, 3, 4]] = r[1] + (d[[2, 3, 4]] - d[1])
    return np.column_stack([r * 100.0 + 300.0, np.zeros(21)])


def test_a_fist_with_the_thumb_out_is_no_gesture() -> None:
    """Thumbs up (a fist, the thumb out): the rules alone read a fist; with the classifier, nothing."""
    assert SHIPPED is not None
    fired = by_rules = 0
    pairs = [(f, p) for f in _points("fist") for p in _points("palm")]
    for fist, palm in pairs:
        hand = _with_thumb_of(fist, palm)
        by_rules += read_hand(hand, RULES).gesture == "fist"
        fired += read_hand(hand, RULES, SHIPPED).gesture != "none"
    assert by_rules == len(pairs)  # the rules leave the thumb free for a fist
    assert fired <= len(pairs) // 5


def test_the_shipped_weights_fit_the_committed_training_set() -> None:
    """The weights belong to these features and this training set (retrain after changing either)."""
    from gesture_daemon.train.gesture_data import read_records
    from gesture_daemon.train.gesture_trainer import shape_accuracy

    assert SHIPPED is not None
    root = Path(__file__).resolve().parents[3]
    records = read_records(root / "training" / "gestures" / "hands_real_train.json")
    acc = shape_accuracy(SHIPPED, records)
    assert set(acc) == {"fist", "palm", "v_shape", "index", "none"}
    assert min(acc.values()) >= 0.95, acc
