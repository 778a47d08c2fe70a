"""Gentle AdaBoost pieces: weight trimming, the stage-threshold rule, stumps and depth-2 trees."""

from __future__ import annotations

import numpy as np

from gesture_daemon.train.boost import BoostParams, bin_features, stage_threshold, train_stage, trim_mask
from gesture_daemon.train.features import FeatureMode, FeaturePool, sample_integrals
from gesture_daemon.vision.cascades.model import Cascade, CascadeEvaluator, Stage


def test_trimming_drops_the_lightest_samples_holding_five_percent() -> None:
    w = np.array([0.001] * 40 + [0.01] * 10 + [0.8])
    w = w / w.sum()
    keep = trim_mask(w, 0.95)
    assert not keep[:40].any() and keep[40:].all()
    assert w[~keep].sum() <= 0.05 + 1e-12
    assert trim_mask(np.full(10, 0.1), 0.95).all()  # equal weights: nothing is lighter than the cut
    assert trim_mask(w, 1.0).all() and trim_mask(w, 0.0).all()  # disabled outside (0, 1)


def test_stage_threshold_takes_the_sorted_index_rule_in_float32() -> None:
    # traincascade: thresholdIdx = (int)((1.0F - minHitRate) * numPos) with a float minHitRate
    scores = np.arange(200, dtype=np.float64)[::-1] * 0.5
    assert stage_threshold(scores, 0.9) == 10.0  # (1 - 0.9f) * 200 = 20.000005 -> index 20
    assert stage_threshold(scores, 0.995) == 0.0  # (1 - 0.995f) * 200 = 0.999999 -> index 0
    assert stage_threshold(np.arange(1000.0), 0.995) == 4.0  # 4.999995 -> index 4
    assert stage_threshold(np.arange(1000.0), 0.99) == 9.0  # 9.99999 -> index 9
    assert stage_threshold(scores, 1.0) == 0.0
    assert np.float32(stage_threshold(np.array([0.1, 0.2]), 0.5)) == np.float32(0.2)


def _bright_left(rng: np.random.Generator, n: int, positive: bool) -> np.ndarray:
    wins = rng.integers(60, 200, (n, 12, 12)).astype(np.int32)
    if positive:
        wins[:, :, :6] += 50
    return np.clip(wins, 0, 255).astype(np.uint8)


def test_a_stump_separates_a_simple_problem_and_meets_the_stage_rule() -> None:
    rng = np.random.default_rng(0)
    pool = FeaturePool(12, 12, FeatureMode.BASIC)
    wins = np.concatenate([_bright_left(rng, 120, True), _bright_left(rng, 200, False)])
    si = sample_integrals(wins, tilted=False)
    model = train_stage(pool, si, 120, BoostParams(), rng)
    assert model.hit_rate >= 0.995 and model.false_alarm <= 0.5
    assert len(model.trees) <= 3
    feats = [pool.haar_feature(f) for f in model.trees[0].features]
    assert next((r.w, r.h) for r in feats[0].rects)[0] >= 2  # a horizontal contrast feature
    # leaves are float32 weighted means of y, so in [-1, 1]
    assert all(-1 <= v <= 1 and np.float32(v) == v for t in model.trees for v in t.leaves)


def test_depth_two_trees_solve_xor_and_serialise_in_bfs_order() -> None:
    rng = np.random.default_rng(1)
    pool = FeaturePool(12, 12, FeatureMode.BASIC)

    def make(n: int, label: bool) -> np.ndarray:
        wins = rng.integers(90, 160, (n, 12, 12)).astype(np.int32)
        a = rng.random(n) < 0.5
        b = a if label else ~a  # positives: both halves bright or both dark; negatives: one of each
        wins[a, :6, :] += 60
        wins[b, 6:, :] += 60
        return np.clip(wins, 0, 255).astype(np.uint8)

    wins = np.concatenate([make(150, True), make(150, False)])
    si = sample_integrals(wins, tilted=False)
    params = BoostParams(max_depth=2, max_weak=10)
    model = train_stage(pool, si, 150, params, rng, bf=bin_features(pool, si))
    assert model.false_alarm <= 0.5 and model.hit_rate >= 0.995
    deep = [t for t in model.trees if len(t.features) > 1]
    assert deep, "some tree must use its second level"
    for tree in model.trees:
        weak = tree.to_weak(lambda f: f)
        assert weak.depth <= 2 and len(weak.leaves) == len(weak.nodes) + 1
        # BFS numbering: internal children are 1, 2, ... in order met; leaves 0, -1, -2, ... likewise
        children = [c for n in weak.nodes for c in (n.left, n.right)]
        assert [c for c in children if c > 0] == list(range(1, len(weak.nodes)))
        assert [-c for c in children if c <= 0] == list(range(len(weak.leaves)))
    # the evaluator (OpenCV's walk) reproduces the trainer's scores on the training windows
    used = sorted({f for t in model.trees for f in t.features})
    remap = {f: i for i, f in enumerate(used)}
    stage = Stage(model.threshold, tuple(t.to_weak(remap.__getitem__) for t in model.trees))
    cascade = Cascade(12, 12, [stage, stage], [pool.haar_feature(f) for f in used])
    res = CascadeEvaluator(cascade).evaluate_full(wins)
    ok = res.variance_ok
    accepted_pos = res.accepted[:150][ok[:150]].mean()
    assert accepted_pos >= 0.99
    assert res.accepted[150:].mean() <= 0.5
