"""Haar feature pool: traincascade's counts and order, and values equal to the detector's."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from gesture_daemon.train.features import FeatureMode, FeaturePool, sample_integrals
from gesture_daemon.vision.cascades.model import (
    Cascade,
    CascadeEvaluator,
    Stage,
    TreeNode,
    WeakClassifier,
    window_integrals,
)


@pytest.mark.parametrize(
    ("w", "h", "mode", "count"),
    [
        (20, 20, "BASIC", 78_460),
        (20, 20, "CORE", 101_329),
        (20, 20, "ALL", 125_199),
        (24, 24, "BASIC", 162_336),
        (19, 19, "CORE", 82_409),
    ],
)
def test_counts_match_traincascade(w: int, h: int, mode: str, count: int) -> None:
    assert len(FeaturePool(w, h, FeatureMode(mode))) == count


def test_enumeration_order_and_templates_follow_traincascade() -> None:
    pool = FeaturePool(20, 20, FeatureMode.ALL)
    first = [pool.haar_feature(i) for i in range(4)]
    # (x, y, dx, dy) = (0, 0, 1, 1): haar_x2, haar_y2, haar_x3, haar_y3, ...
    assert [(r.x, r.y, r.w, r.h, r.weight) for r in first[0].rects] == [(0, 0, 2, 1, -1.0), (1, 0, 1, 1, 2.0)]
    assert [(r.x, r.y, r.w, r.h, r.weight) for r in first[1].rects] == [(0, 0, 1, 2, -1.0), (0, 1, 1, 1, 2.0)]
    assert [(r.x, r.y, r.w, r.h, r.weight) for r in first[2].rects] == [(0, 0, 3, 1, -1.0), (1, 0, 1, 1, 3.0)]
    assert not any(f.tilted for f in first)
    tilted = [pool.haar_feature(int(i)) for i in np.flatnonzero(pool.tilted)[:2]]
    assert all(f.tilted for f in tilted)
    assert [(r.x, r.y, r.w, r.h) for r in tilted[0].rects] == [(1, 0, 2, 1), (1, 0, 1, 1)]  # x - dy >= 0
    for i in (0, 777, len(pool) - 1):
        assert pool.index_of(pool.haar_feature(i)) == i
    assert FeaturePool(20, 20, FeatureMode.BASIC).tilted.sum() == 0


def test_sigma_and_norm_factor_follow_the_normrect() -> None:
    checker = (np.indices((20, 20)).sum(axis=0) % 2).astype(np.int32)
    wins = np.stack([(100 + a * (2 * checker - 1)).astype(np.uint8) for a in (0, 5, 10, 30)])
    wins[3, 0, :] = 255  # the one-pixel border lies outside the normrect
    si = sample_integrals(wins, tilted=False)
    np.testing.assert_allclose(si.sigma, [0, 5, 10, 30])
    assert list(si.gate_ok) == [False, False, False, True]  # the gate needs sigma > 10
    assert si.vnf[0] == 1.0
    np.testing.assert_allclose(si.vnf[1:], 1 / (18 * 18 * np.array([5.0, 10.0, 30.0])), rtol=1e-6)


@pytest.mark.parametrize("mode", ["BASIC", "ALL"])
def test_values_are_bit_identical_to_the_detectors(mode: str) -> None:
    pool = FeaturePool(14, 12, FeatureMode(mode))
    rng = np.random.default_rng(1)
    wins = np.stack(
        [
            cv2.resize(rng.integers(0, 256, (5, 6)).astype(np.uint8), (14, 12), interpolation=cv2.INTER_CUBIC)
            for _ in range(60)
        ]
    )
    feats = np.sort(rng.choice(len(pool), 300, replace=False))
    if mode == "ALL":
        feats = np.union1d(feats, np.flatnonzero(pool.tilted)[::50])
    si = sample_integrals(wins, tilted=pool.tilted_needed)
    ours = pool.values(si, feats)
    stage = Stage(
        -1e9, tuple(WeakClassifier((TreeNode(0, -1, i, 0.0),), (0.0, 0.0)) for i in range(len(feats)))
    )
    cascade = Cascade(14, 12, [stage], [pool.haar_feature(int(f)) for f in feats])
    ev = CascadeEvaluator(cascade)
    ii, origins = window_integrals(wins, tilted=pool.tilted_needed)
    theirs = ev.feature_values(ii, origins, np.arange(len(feats)), si.vnf)
    np.testing.assert_array_equal(ours, theirs)
    assert np.abs(ours).max() > 0


@pytest.mark.parametrize("mode", ["BASIC", "CORE", "ALL"])
def test_value_blocks_cover_every_feature_with_the_same_values(mode: str) -> None:
    pool = FeaturePool(11, 9, FeatureMode(mode))
    rng = np.random.default_rng(2)
    si = sample_integrals(rng.integers(0, 256, (17, 9, 11)).astype(np.uint8), tilted=pool.tilted_needed)
    everything = pool.values(si, np.arange(len(pool)))
    seen = np.zeros(len(pool), dtype=int)
    for idx, vals in pool.value_blocks(si):
        np.testing.assert_array_equal(vals, everything[idx])
        seen[idx] += 1
    assert (seen == 1).all()
