"""The trainer end to end: a small cascade that stock OpenCV loads, runs and agrees with us on."""

from __future__ import annotations

import json
import shutil
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np
import pytest
import structlog

from gesture_daemon.errors import UserInputError
from gesture_daemon.train.trainer import TrainParams, TrainResult, stages_dir, train_cascade
from gesture_daemon.vision.cascades.model import CascadeEvaluator, load_cascade

from .conftest import ShapeData, background

# 20 stages asked for; the run ends after a few, when 3M scanned windows no longer yield half of the
# wanted negatives (this easy problem's stages reject far more than half of the windows each)
PARAMS = TrainParams(
    width=16,
    height=16,
    num_pos=180,
    num_neg=300,
    num_stages=20,
    feature_fraction=0.3,
    seed=3,
    max_neg_windows=3_000_000,
)


@dataclass(frozen=True)
class Trained:
    result: TrainResult
    out: Path
    events: list[dict[str, object]]


@pytest.fixture(scope="module")
def trained(shape_data: ShapeData, tmp_path_factory: pytest.TempPathFactory) -> Trained:
    out = tmp_path_factory.mktemp("trained") / "cascades" / "lollipop.xml"
    with structlog.testing.capture_logs() as events:
        result = train_cascade([shape_data.info], shape_data.bg, out, PARAMS)
    return Trained(result, out, events)


def _overlap(a: tuple[int, int, int, int], b: tuple[int, int, int, int]) -> float:
    ax, ay, aw, ah = a
    bx, by, bw, bh = b
    ix = max(0, min(ax + aw, bx + bw) - max(ax, bx))
    iy = max(0, min(ay + ah, by + bh) - max(ay, by))
    inter = ix * iy
    return inter / float(aw * ah + bw * bh - inter)


def test_stock_opencv_loads_the_cascade_and_finds_the_object(trained: Trained, shape_data: ShapeData) -> None:
    clf = cv2.CascadeClassifier(str(trained.out))
    assert not clf.empty()
    assert clf.getOriginalWindowSize() == (16, 16)
    found = 0
    for img, box in shape_data.test_images:
        dets = clf.detectMultiScale(img, 1.1, 3)
        if any(_overlap(tuple(int(v) for v in d), box) > 0.4 for d in dets):
            found += 1
    assert found >= 8, f"found the object in only {found}/12 scenes"


def test_the_cascade_rejects_other_shapes_and_plain_backgrounds(
    trained: Trained, shape_data: ShapeData
) -> None:
    clf = cv2.CascadeClassifier(str(trained.out))
    hits_other = sum(len(clf.detectMultiScale(img, 1.1, 3)) > 0 for img in shape_data.other_images)
    assert hits_other <= 2, f"{hits_other}/12 scenes without the object had detections"
    rng = np.random.default_rng(99)
    plain = sum(len(clf.detectMultiScale(background(rng, 120, 160), 1.1, 3)) > 0 for _ in range(12))
    assert plain <= 2


def test_output_records_params_and_only_used_features(trained: Trained) -> None:
    c = load_cascade(trained.out)
    assert c.stage_params["boostType"] == "GAB"
    assert float(c.stage_params["minHitRate"]) == pytest.approx(0.995)
    assert float(c.stage_params["maxFalseAlarm"]) == pytest.approx(0.5)
    assert float(c.stage_params["weightTrimRate"]) == pytest.approx(0.95)
    assert c.stage_params["maxDepth"] == "1" and c.stage_params["maxWeakCount"] == "100"
    assert c.feature_params == {"maxCatCount": "0", "featSize": "1", "mode": "BASIC"}
    used = {n.feature for s in c.stages for w in s.weak for n in w.nodes}
    assert used == set(range(len(c.features)))
    assert len(c.stages) == len(trained.result.cascade.stages) >= 3


def test_evaluator_agrees_with_opencv_on_our_cascade(trained: Trained, shape_data: ShapeData) -> None:
    clf = cv2.CascadeClassifier(str(trained.out))
    ev = CascadeEvaluator(load_cascade(trained.out))
    rng = np.random.default_rng(7)
    wins = []
    for img, (x, y, s, _) in shape_data.test_images:
        for _ in range(20):  # crops near the object pass many stages; others test early rejection
            dx, dy = int(rng.integers(-3, 4)), int(rng.integers(-3, 4))
            x0, y0 = max(0, x + dx), max(0, y + dy)
            crop = img[y0 : y0 + s, x0 : x0 + s]
            if crop.shape == (s, s):
                wins.append(cv2.resize(crop, (16, 16), interpolation=cv2.INTER_AREA))
        for _ in range(20):
            x0, y0 = int(rng.integers(0, 160 - 16)), int(rng.integers(0, 120 - 16))
            wins.append(img[y0 : y0 + 16, x0 : x0 + 16])
    batch = np.stack(wins)
    res = ev.evaluate_full(batch)
    assert 20 < int(res.accepted.sum()) < len(batch) - 20
    for i, win in enumerate(batch):
        rects, _levels, weights = clf.detectMultiScale3(win, 1.5, 0, outputRejectLevels=True)
        assert (len(rects) > 0) == bool(res.accepted[i])
        if len(rects):
            assert float(weights[0]) == pytest.approx(res.stage_sums[i, -1], rel=1e-6, abs=1e-6)


def test_one_structured_line_per_stage(trained: Trained) -> None:
    done = [e for e in trained.events if e["event"] == "train_stage_done"]
    assert [e["stage"] for e in done] == list(range(len(trained.result.cascade.stages)))
    for e, rep in zip(done, trained.result.reports, strict=True):
        assert e["weak_count"] == rep.weak_count >= 1
        assert e["hit_rate"] >= 0.995
        assert e["false_alarm"] <= 0.5 or e["weak_count"] == 100
        assert 0 < e["acceptance_ratio"] <= 1
        assert e["seconds"] >= 0
    ratios = [e["acceptance_ratio"] for e in done]
    assert ratios == sorted(ratios, reverse=True), "bootstrapping must make negatives ever harder to find"
    assert trained.result.stop_reason == "negatives_exhausted"
    stopped = next(e for e in trained.events if e["event"] == "train_negatives_exhausted")
    assert (
        stopped["stage"] == len(done) and stopped["found"] < 150 and stopped["windows_scanned"] >= 3_000_000
    )


def test_resume_continues_from_saved_stages_and_matches_an_uninterrupted_run(
    trained: Trained, shape_data: ShapeData, tmp_path: Path
) -> None:
    out = tmp_path / "resumed.xml"
    first = train_cascade([shape_data.info], shape_data.bg, out, PARAMS, stop_after=2)
    assert first.stop_reason == "stop_after" and len(first.cascade.stages) == 2
    assert sorted(p.name for p in stages_dir(out).glob("stage_*.xml")) == ["stage_00.xml", "stage_01.xml"]
    with structlog.testing.capture_logs() as events:
        second = train_cascade([shape_data.info], shape_data.bg, out, PARAMS)
    assert second.resumed_stages == 2
    n = len(trained.result.cascade.stages)
    assert [r.stage for r in second.reports] == list(range(2, n))
    started = next(e for e in events if e["event"] == "train_started")
    assert started["resumed_stages"] == 2
    assert out.read_text() == trained.out.read_text()
    third = train_cascade([shape_data.info], shape_data.bg, out, PARAMS)  # nothing left to do
    assert third.resumed_stages == n and third.reports == [] and out.read_text() == trained.out.read_text()
    two = TrainParams(**{**PARAMS.__dict__, "num_stages": 2})  # fewer stages: the first ones, untouched
    fewer = train_cascade([shape_data.info], shape_data.bg, out, two)
    assert len(fewer.cascade.stages) == 2 and fewer.reports == []
    assert load_cascade(out) == load_cascade(trained.out).truncated(2).compacted()


def test_resume_refuses_different_parameters(shape_data: ShapeData, tmp_path: Path) -> None:
    out = tmp_path / "c.xml"
    train_cascade([shape_data.info], shape_data.bg, out, PARAMS, stop_after=1)
    meta = json.loads((stages_dir(out) / "params.json").read_text())
    assert meta["params"]["width"] == 16
    other = TrainParams(**{**PARAMS.__dict__, "min_hit_rate": 0.99})
    with pytest.raises(UserInputError, match="min_hit_rate"):
        train_cascade([shape_data.info], shape_data.bg, out, other)


def test_flat_positives_are_reported_and_left_out(shape_data: ShapeData, tmp_path: Path) -> None:
    root = tmp_path / "flat"
    shutil.copytree(shape_data.root, root)
    flat = np.full((40, 40), 120, np.uint8)
    flat[::2, ::2] = 130  # sigma about 4.3: textured, but below the detector's gate
    cv2.imwrite(str(root / "flat.png"), flat)
    with (root / "info.dat").open("a") as fh:
        fh.write("flat.png 2 0 0 40 40 4 4 30 30\n")
        fh.write("flat.png 1 30 30 20 20\n")  # leaves the image: skipped
    with structlog.testing.capture_logs() as events:
        res = train_cascade([root / "info.dat"], root / "bg.txt", tmp_path / "f.xml", PARAMS, stop_after=1)
    assert res.flat_positives == [f"{root / 'info.dat'}:221#0", f"{root / 'info.dat'}:221#1"]
    assert len(res.skipped_boxes) == 1
    ev = next(e for e in events if e["event"] == "train_flat_positives")
    assert ev["count"] == 2
    started = next(e for e in events if e["event"] == "train_started")
    assert started["positives"] == 220 and started["flat_positives"] == 2


def test_several_info_files_are_concatenated(shape_data: ShapeData, tmp_path: Path) -> None:
    lines = shape_data.info.read_text().splitlines()
    a, b = tmp_path / "a.dat", tmp_path / "b.dat"
    a.write_text("\n".join(f"{shape_data.root}/{ln}" for ln in lines[:100]) + "\n")
    b.write_text("\n".join(f"{shape_data.root}/{ln}" for ln in lines[100:]) + "\n")
    with structlog.testing.capture_logs() as events:
        train_cascade([a, b], shape_data.bg, tmp_path / "m.xml", PARAMS, stop_after=1)
    started = next(e for e in events if e["event"] == "train_started")
    assert started["positives"] == 220


def test_missing_inputs_are_user_errors(shape_data: ShapeData, tmp_path: Path) -> None:
    with pytest.raises(UserInputError, match="no such info file"):
        train_cascade([tmp_path / "nope.dat"], shape_data.bg, tmp_path / "x.xml", PARAMS)
    with pytest.raises(UserInputError, match="no such background list"):
        train_cascade([shape_data.info], tmp_path / "nope.txt", tmp_path / "x.xml", PARAMS)
    with pytest.raises(UserInputError, match="--min-hit-rate"):
        train_cascade([shape_data.info], shape_data.bg, tmp_path / "x.xml", TrainParams(min_hit_rate=1.5))


def test_depth_two_trees_load_in_opencv_and_agree_with_the_evaluator(
    shape_data: ShapeData, tmp_path: Path
) -> None:
    out = tmp_path / "deep.xml"
    params = TrainParams(**{**PARAMS.__dict__, "max_depth": 2, "max_weak": 3, "max_false_alarm": 0.05})
    res = train_cascade([shape_data.info], shape_data.bg, out, params, stop_after=3)
    c = load_cascade(out)
    assert c.stage_params["maxDepth"] == "2" and len(c.stages) == 3
    assert max(w.depth for s in c.stages for w in s.weak) == 2
    assert res.cascade == c
    clf = cv2.CascadeClassifier(str(out))
    ev = CascadeEvaluator(c)
    rng = np.random.default_rng(8)
    wins = []
    for img, (x, y, s, _) in shape_data.test_images:
        wins.append(cv2.resize(img[y : y + s, x : x + s], (16, 16), interpolation=cv2.INTER_AREA))
        for _ in range(15):  # shifted and rescaled crops around the object reach later stages
            dx, dy, ds = (int(v) for v in rng.integers(-6, 7, 3))
            x0, y0, s0 = max(0, x + dx), max(0, y + dy), max(8, s + ds)
            crop = img[y0 : y0 + s0, x0 : x0 + s0]
            if crop.shape == (s0, s0):
                wins.append(cv2.resize(crop, (16, 16), interpolation=cv2.INTER_AREA))
        for _ in range(15):
            x0, y0 = int(rng.integers(0, 160 - 16)), int(rng.integers(0, 120 - 16))
            wins.append(img[y0 : y0 + 16, x0 : x0 + 16])
    batch = np.stack(wins)
    got = ev.evaluate_full(batch)
    assert 12 <= got.accepted.sum() < len(batch) - 12
    for i, win in enumerate(batch):
        rects, _levels, weights = clf.detectMultiScale3(win, 1.5, 0, outputRejectLevels=True)
        assert (len(rects) > 0) == bool(got.accepted[i])
        if len(rects):
            assert float(weights[0]) == got.stage_sums[i, -1]


def test_mode_all_trains_tilted_features_that_opencv_evaluates_like_us(
    shape_data: ShapeData, tmp_path: Path
) -> None:
    out = tmp_path / "all.xml"
    params = TrainParams(**{**PARAMS.__dict__, "mode": "ALL", "max_false_alarm": 0.02, "max_weak": 6})
    train_cascade([shape_data.info], shape_data.bg, out, params, stop_after=2)
    c = load_cascade(out)
    assert c.feature_params["mode"] == "ALL" and len(c.stages) == 2
    assert c.has_tilted, "with this seed the boosting picks tilted features"
    clf = cv2.CascadeClassifier(str(out))
    ev = CascadeEvaluator(c)
    rng = np.random.default_rng(9)
    wins = []
    for img, (x, y, s, _) in shape_data.test_images:
        for _ in range(10):
            dx, dy, ds = (int(v) for v in rng.integers(-5, 6, 3))
            x0, y0, s0 = max(0, x + dx), max(0, y + dy), max(8, s + ds)
            crop = img[y0 : y0 + s0, x0 : x0 + s0]
            if crop.shape == (s0, s0):
                wins.append(cv2.resize(crop, (16, 16), interpolation=cv2.INTER_AREA))
    batch = np.stack(wins)
    got = ev.evaluate_full(batch)
    assert 0 < got.accepted.sum() < len(batch)
    for i, win in enumerate(batch):
        rects, _levels, weights = clf.detectMultiScale3(win, 1.5, 0, outputRejectLevels=True)
        assert (len(rects) > 0) == bool(got.accepted[i])
        if len(rects):
            assert float(weights[0]) == got.stage_sums[i, -1]
