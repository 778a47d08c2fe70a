"""Training and scoring the shape classifier, and the ``train-gestures`` command, on the committed
landmark fixture (real hands of hands-real's training sessions) and sets made from it."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from gesture_daemon.config import VisionConfig
from gesture_daemon.train.gesture_data import (
    HandRecord,
    gesture_of,
    read_keypoint_csv,
    read_records,
    write_records,
)
from gesture_daemon.train.gesture_score import score_decisions, score_records
from gesture_daemon.train.gesture_trainer import TrainParams, pattern_shape, shape_accuracy, train
from gesture_daemon.vision.landmarks.classifier import ShapeClassifier
from gesture_daemon.vision.landmarks.recognizer import rule_config

ROOT = Path(__file__).resolve().parents[2]
FIXTURE = ROOT / "tests" / "vision" / "landmarks" / "fixtures" / "hands_real_landmarks.json"
RULES = rule_config(VisionConfig())


def _records() -> list[HandRecord]:
    hands = json.loads(FIXTURE.read_text())["hands"]
    return [
        HandRecord(
            h["label"],
            "fixture",
            h["session"],
            "full",
            h["file"],
            np.array(h["points"]),
            np.array(h["world"]),
            1.0,
            0.0,
        )
        for h in hands
    ]


def test_patterns_name_the_gestures_and_everything_else_is_none() -> None:
    assert pattern_shape(()) == "fist"
    assert pattern_shape((0, 1, 2, 3, 4)) == "palm"
    assert pattern_shape((1, 2)) == "v_shape"
    assert pattern_shape((4,)) == "little_finger"
    assert pattern_shape((1,)) == pattern_shape((0, 1)) == "index"
    assert pattern_shape((0,)) == "none"  # thumbs up
    assert pattern_shape((0, 4)) == "none"  # call
    assert pattern_shape((1, 4)) == "none"  # rock
    assert pattern_shape((0, 1, 2)) == "none"  # three with the thumb
    assert pattern_shape((1, 2, 3, 4)) == "none"  # four


def test_a_trained_classifier_fits_its_training_hands() -> None:
    records = _records()
    weights = train(records, TrainParams(hidden=16, steps=150, composed=300, seed=1))
    clf = ShapeClassifier(json.loads(json.dumps(weights)))  # the weights survive JSON
    acc = shape_accuracy(clf, records)
    assert set(acc) == {"fist", "palm", "v_shape", "index", "none"}
    assert min(acc.values()) >= 0.8, acc
    assert weights["info"]["per_shape"]["none"] > weights["info"]["per_shape"]["fist"]


def test_the_pose_table_counts_what_each_pose_is_read_as() -> None:
    records = _records()
    missing = HandRecord("three_fingers", "fixture", "s", "full", "x", None, None, 0.0, 0.0)
    table = score_records([*records, missing], RULES, None)
    n = {pose: sum(row.values()) for pose, row in table.rows.items()}
    assert n["three_fingers"] == sum(r.pose == "three_fingers" for r in records) + 1
    assert table.rows["three_fingers"]["none"] >= 1  # the hand not found counts as no gesture
    recall = table.recall()
    assert recall["fist"] == 1.0 and recall["palm"] == 1.0  # the fixture's hands are read right
    rates = table.false_rates()
    assert set(rates) == {"four_fingers", "one_finger", "three_fingers", "all"}
    assert "| three_fingers |" in table.markdown()
    assert set(score_decisions(records, RULES, None)) == {"rules"}


def test_landmark_sets_round_trip_and_keypoint_csvs_read(tmp_path: Path) -> None:
    records = _records()
    path = tmp_path / "set.json"
    write_records(path, records, "test")
    back = read_records(path)
    assert [r.pose for r in back] == [r.pose for r in records]
    assert np.allclose(back[0].points, records[0].points, atol=0.01)
    rows = []
    for r in records[:4]:
        assert r.points is not None
        xy = (r.points[:, :2] - r.points[0, :2]) / 100.0
        rows.append(",".join(["1" if r.pose == "palm" else "0", *(f"{v:.4f}" for v in xy.reshape(-1))]))
    csv_path = tmp_path / "keypoint.csv"
    csv_path.write_text("\n".join(rows) + "\n")
    kp = read_keypoint_csv(csv_path, ["fist", "palm"], "kp")
    assert [gesture_of(r.pose) for r in kp] == [("palm" if r.pose == "palm" else "fist") for r in records[:4]]
    csv_path.write_text("0,1,2\n")
    with pytest.raises(Exception, match="43"):
        read_keypoint_csv(csv_path, ["fist"], "kp")


def test_the_command_fits_and_scores(tmp_path: Path) -> None:
    data = tmp_path / "set.json"
    write_records(data, _records(), "test")
    weights = tmp_path / "w.json"
    cmd = [sys.executable, "-m", "gesture_daemon.cli", "train-gestures"]
    fit = [*cmd, "fit", "--data", str(data), "--out", str(weights), "--steps", "60", "--composed", "200"]
    subprocess.run([*fit, "--hidden", "8"], check=True, capture_output=True, text=True, cwd=ROOT)
    assert ShapeClassifier.load(weights).shapes[-1] == "none"
    out = subprocess.run(
        [*cmd, "score", "--data", str(data), "--weights", str(weights), "--json"],
        check=True,
        capture_output=True,
        text=True,
        cwd=ROOT,
    ).stdout
    tables = json.loads(out)
    assert set(tables) == {"rules", "classifier", "both"}
    assert tables["rules"]["recall"]["fist"] == 1.0
    bad = subprocess.run(
        [*cmd, "score", "--data", str(tmp_path / "missing.json"), "--weights", str(weights)],
        capture_output=True,
        text=True,
        cwd=ROOT,
    )
    assert bad.returncode == 2 and "not a landmark set" in bad.stderr
