"""The numpy evaluator against stock OpenCV on OpenCV's own cascades (stumps, trees, tilted features).

Method (see docs/haar-cascades reference): a window of exactly the cascade's size scanned with
``detectMultiScale3(win, 1.5, 0, outputRejectLevels=True)`` has one position at factor 1; an empty
result means rejected, otherwise ``levelWeights[0]`` is the last stage's sum. Truncated copies (first
k stages, written by ``save_cascade``) expose early stages, where most windows are decided.
"""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import pytest

from gesture_daemon.vision.cascades.model import (
    Cascade,
    CascadeEvaluator,
    integral_images,
    load_cascade,
    save_cascade,
    window_integrals,
)

DATA = Path(cv2.data.haarcascades)
BUNDLED = {
    "frontalface_default": "haarcascade_frontalface_default.xml",  # stumps
    "russian_plate_number": "haarcascade_russian_plate_number.xml",  # tilted features
    "eye_tree_eyeglasses": "haarcascade_eye_tree_eyeglasses.xml",  # trees and tilted features
    "lefteye_2splits": "haarcascade_lefteye_2splits.xml",  # depth-2 trees
}


def _windows(c: Cascade, n: int, seed: int) -> np.ndarray:
    """Smooth random windows (they get through early stages), plus flat and near-gate windows."""
    rng = np.random.default_rng(seed)
    out = []
    for i in range(n):
        cells = rng.integers(0, 256, (c.height // 3 + 1, c.width // 3 + 1)).astype(np.uint8)
        out.append(
            cv2.resize(
                cells, (c.width, c.height), interpolation=cv2.INTER_LINEAR if i % 2 else cv2.INTER_CUBIC
            )
        )
    out.append(np.full((c.height, c.width), 77, np.uint8))  # flat: variance gate
    for amp in (9, 10, 11, 12, 40):  # sigma around the gate's 10 grey levels
        checker = np.indices((c.height, c.width)).sum(axis=0) % 2
        out.append((100 + amp * (2 * checker - 1)).astype(np.uint8))
    return np.stack(out)


def _opencv(path: Path, wins: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    clf = cv2.CascadeClassifier(str(path))
    assert not clf.empty()
    acc = np.zeros(len(wins), bool)
    sums = np.full(len(wins), np.nan)
    for i, w in enumerate(wins):
        rects, _levels, weights = clf.detectMultiScale3(w, 1.5, 0, outputRejectLevels=True)
        if len(rects):
            assert len(rects) == 1
            acc[i] = True
            sums[i] = weights[0]
    return acc, sums


@pytest.mark.parametrize("name", sorted(BUNDLED))
@pytest.mark.parametrize("k", [2, 3, 5])
def test_truncated_bundled_cascades_match_opencv_exactly(name: str, k: int, tmp_path: Path) -> None:
    full = load_cascade(DATA / BUNDLED[name])
    part = full.truncated(k)
    path = tmp_path / f"{name}_{k}.xml"
    save_cascade(part, path)
    wins = _windows(part, 240, seed=k)
    acc, sums = _opencv(path, wins)
    res = CascadeEvaluator(part).evaluate_full(wins)
    assert 5 < acc.sum() < len(wins) - 5, "the check needs both outcomes"
    np.testing.assert_array_equal(res.accepted, acc)
    np.testing.assert_array_equal(res.stage_sums[acc, -1], sums[acc])  # exact, as in the reference
    assert not res.variance_ok[240] and not res.accepted[240]  # the flat window
    # checkerboard amplitude a has sigma exactly a: the gate passes only sigma > 10
    assert list(res.variance_ok[241:]) == [False, False, True, True, True]
    assert (res.stages_passed[res.accepted] == k).all()
    assert (res.stages_passed[~res.accepted] < k).all()


@pytest.mark.parametrize("name", sorted(BUNDLED))
def test_full_bundled_cascades_reach_the_same_decisions(name: str) -> None:
    path = DATA / BUNDLED[name]
    c = load_cascade(path)
    wins = _windows(c, 150, seed=11)
    acc, sums = _opencv(path, wins)
    res = CascadeEvaluator(c).evaluate_full(wins)
    np.testing.assert_array_equal(res.accepted, acc)
    np.testing.assert_array_equal(res.stage_sums[acc, -1], sums[acc])
    reached = res.stages_passed
    assert reached.max() >= 2  # windows travel some way into the cascade
    # every stage a window passed has a sum at or above its threshold; the failing one below it
    for i in np.flatnonzero(res.variance_ok)[:50]:
        s = reached[i]
        if s < len(c.stages):
            thr = np.float32(np.float32(c.stages[s].threshold) - np.float32(1e-5))
            assert res.stage_sums[i, s] < thr
            assert np.isnan(res.stage_sums[i, s + 1 :]).all()


def test_scan_agrees_with_window_evaluation_and_with_opencv_positions() -> None:
    c = load_cascade(DATA / BUNDLED["frontalface_default"]).truncated(3)
    ev = CascadeEvaluator(c)
    rng = np.random.default_rng(5)
    img = cv2.resize(
        rng.integers(0, 256, (20, 26)).astype(np.uint8), (104, 80), interpolation=cv2.INTER_CUBIC
    )
    xs, ys, res = ev.scan(img, step=1)
    assert len(xs) == (104 - 24 + 1) * (80 - 24 + 1)
    wins = np.stack([img[y : y + 24, x : x + 24] for x, y in zip(xs, ys, strict=True)])
    alone = ev.evaluate_full(wins)
    np.testing.assert_array_equal(res.accepted, alone.accepted)
    np.testing.assert_array_equal(res.stage_sums, alone.stage_sums)
    assert 0 < res.accepted.sum() < len(xs)
    for step, offset in ((2, (1, 0)), (3, (2, 1)), (4, (0, 3))):  # strided grids read like gathers
        gx, gy, sub = ev.scan(img, step=step, offset=offset)
        assert gx.min() == offset[0] and gy.min() == offset[1] and gx.max() <= 104 - 24
        pick = (gy - 0) * (104 - 24 + 1) + gx
        np.testing.assert_array_equal(sub.accepted, res.accepted[pick])
        np.testing.assert_array_equal(sub.stage_sums, res.stage_sums[pick])


def test_tilted_integrals_of_batches_equal_opencvs() -> None:
    rng = np.random.default_rng(2)
    wins = rng.integers(0, 256, (5, 13, 17)).astype(np.uint8)
    ii, origins = window_integrals(wins, tilted=True)
    assert ii.tilted is not None
    for i, w in enumerate(wins):
        s, q, t = cv2.integral3(w, sdepth=cv2.CV_32S, sqdepth=cv2.CV_64F)
        size = s.size
        np.testing.assert_array_equal(ii.sum[origins[i] : origins[i] + size], s.ravel())
        np.testing.assert_array_equal(ii.sqsum[origins[i] : origins[i] + size], q.ravel())
        np.testing.assert_array_equal(ii.tilted[origins[i] : origins[i] + size], t.ravel())
        one = integral_images(w, tilted=True)
        assert one.tilted is not None
        np.testing.assert_array_equal(one.tilted, t.ravel())


def test_evaluator_rejects_wrong_window_shapes() -> None:
    ev = CascadeEvaluator(load_cascade(DATA / BUNDLED["frontalface_default"]).truncated(2))
    with pytest.raises(ValueError, match="shape"):
        ev.evaluate(np.zeros((3, 20, 20), np.uint8))
    acc, sums = ev.evaluate(np.zeros((24, 24), np.uint8))
    assert acc.shape == (1,) and not acc[0] and np.isnan(sums).all()
