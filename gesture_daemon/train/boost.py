"""Gentle AdaBoost of Haar regression trees for one cascade stage (traincascade's GAB, binned search).

Owns: binning feature values, the weighted least-squares split search, weight trimming, the GentleBoost
update, and the stage rule (threshold from the positives' sorted scores at index
``int((1 - min_hit_rate) * n_pos)``; add trees until the false-alarm rate is at most
``max_false_alarm`` or ``max_weak`` trees exist). Must not: read files, sample windows or know XML.

How the split search is made fast (and how it differs from traincascade):
- Every feature's values over the stage's samples are quantised once per stage into 256 equal-width
  bins spanning ``mean +- 4 sd`` (clipped to the observed range). A split candidate is a bin edge;
  the best one maximises ``Ls^2/Lw + Rs^2/Rw`` from per-bin weight histograms (``np.bincount``), as
  LightGBM does. traincascade instead tries the midpoint of every pair of adjacent sorted values.
- The chosen threshold (the edge, as a float32) is then applied to the exact float32 feature values
  -- the detector's own arithmetic -- to split the samples, to compute the leaf values
  (weighted means of y, GentleBoost) and to score every sample. So the stage threshold, hit rate and
  false-alarm rate are exact for the detector; binning only limits where a threshold may sit.
- Optionally each tree searches a random fraction of the features (``feature_fraction``).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from typing import Any

import cv2
import numpy as np
from numpy.typing import NDArray

from gesture_daemon.train.features import FeaturePool, SampleIntegrals
from gesture_daemon.vision.cascades.model import THRESHOLD_EPS, TreeNode, WeakClassifier

__all__ = [
    "NBINS",
    "BinnedFeatures",
    "BoostParams",
    "StageModel",
    "Tree",
    "bin_features",
    "train_stage",
    "trim_mask",
]

NBINS = 256
_saturate_u8: Any = cv2.add  # cv2.add(float32, 0.0, dtype=CV_8U): round and saturate in one pass
_CHUNK = 64
_EPS = 1e-12


@dataclass(frozen=True)
class BinnedFeatures:
    """uint8 bins (F, N) of every feature's values, with the per-feature affine map ``(v - lo) * scale``."""

    bins: NDArray[np.uint8]
    lo: NDArray[np.float32]
    scale: NDArray[np.float32]

    def edge(self, feature: int, b: int) -> np.float32:
        """The float32 value of the lower edge of bin ``b`` of ``feature``."""
        return np.float32(np.float32(self.lo[feature]) + np.float32(b) / np.float32(self.scale[feature]))


def _bin_block(
    raw: NDArray[np.int32], vnf: NDArray[np.float32], stat_cols: NDArray[np.intp] | None
) -> tuple[NDArray[np.uint8], NDArray[np.float32], NDArray[np.float32]]:
    """Bins of one block of raw values: ``floor((raw * vnf - lo) * scale)`` clipped to 0..255."""
    if stat_cols is None:
        sub = raw.astype(np.float32) * vnf[None, :]
    else:
        sub = raw[:, stat_cols].astype(np.float32) * vnf[None, stat_cols]
    mean = sub.mean(axis=1, dtype=np.float64)
    sd = sub.std(axis=1, dtype=np.float64)
    lo = np.maximum(sub.min(axis=1).astype(np.float64), mean - 4 * sd)
    hi = np.minimum(sub.max(axis=1).astype(np.float64), mean + 4 * sd)
    span = hi - lo
    scale = np.where(span > 0, NBINS / np.where(span > 0, span, 1.0), 0.0).astype(np.float32)
    lo32 = lo.astype(np.float32)
    u = np.multiply(raw, np.multiply.outer(scale, vnf), dtype=np.float32, casting="unsafe")
    u -= (lo32 * scale + np.float32(0.5))[:, None]
    bins = _saturate_u8(u, 0.0, dtype=cv2.CV_8U)  # saturating round: floor((v - lo) * scale) in 0..255
    return np.asarray(bins, dtype=np.uint8).reshape(raw.shape), lo32, scale


def bin_features(
    pool: FeaturePool, si: SampleIntegrals, workers: int = 1, stat_samples: int = 1024
) -> BinnedFeatures:
    """Quantise every feature of ``pool`` over the samples of ``si`` (the expensive per-stage step).

    The bin range (mean +- 4 sd, clipped to the observed min/max) is estimated from up to
    ``stat_samples`` evenly spaced samples; min and max use all of them.
    """
    f = len(pool)
    out = BinnedFeatures(
        np.empty((f, si.n), dtype=np.uint8), np.zeros(f, dtype=np.float32), np.zeros(f, dtype=np.float32)
    )
    stat_cols = None if si.n <= stat_samples else np.linspace(0, si.n - 1, stat_samples).astype(np.intp)

    def work(item: tuple[NDArray[np.intp], NDArray[np.int32]]) -> None:
        idx, raw = item
        b, lo, sc = _bin_block(raw, si.vnf, stat_cols)
        out.bins[idx] = b
        out.lo[idx] = lo
        out.scale[idx] = sc

    blocks = pool.raw_blocks(si)
    if workers > 1:
        with ThreadPoolExecutor(max_workers=workers) as ex:
            for _ in ex.map(work, blocks):
                pass
    else:
        for item in blocks:
            work(item)
    return out


def trim_mask(weights: NDArray[np.float64], rate: float) -> NDArray[np.bool_]:
    """traincascade's weight trimming: drop the lightest samples holding ``1 - rate`` of the weight."""
    if rate <= 0 or rate >= 1:
        return np.ones(weights.size, dtype=bool)
    total = float(weights.sum())
    srt = np.sort(weights)
    csum = np.cumsum(srt)
    i = int(np.searchsorted(csum, (1.0 - rate) * total, side="left"))
    i = min(i, srt.size - 1)
    return np.asarray(weights >= srt[i])


@dataclass(frozen=True)
class _Split:
    gain: float
    feature: int
    bin: int


def _search_chunk(
    bf: BinnedFeatures,
    feats: NDArray[np.intp],
    cols_p: NDArray[np.intp],
    cols_n: NDArray[np.intp],
    wp: NDArray[np.float64],
    wn: NDArray[np.float64],
) -> _Split | None:
    block = bf.bins[feats]
    k = feats.size
    offs = (np.arange(k, dtype=np.intp) * NBINS)[:, None]
    hist: list[NDArray[np.float64]] = []
    for cols, w in ((cols_p, wp), (cols_n, wn)):
        if cols.size == 0:
            hist.append(np.zeros((k, NBINS)))
            continue
        idx = np.add(block[:, cols], offs, dtype=np.intp)
        h = np.bincount(idx.ravel(), weights=np.broadcast_to(w, idx.shape).ravel(), minlength=k * NBINS)
        hist.append(h.reshape(k, NBINS).astype(np.float64))
    hp, hn = hist
    cp = np.cumsum(hp, axis=1)[:, :-1]
    cn = np.cumsum(hn, axis=1)[:, :-1]
    tp = hp.sum(axis=1)[:, None]
    tn = hn.sum(axis=1)[:, None]
    lw = cp + cn
    ls = cp - cn
    rw = (tp + tn) - lw
    rs = (tp - tn) - ls
    valid = (lw > _EPS) & (rw > _EPS)
    with np.errstate(divide="ignore", invalid="ignore"):
        gain = np.where(
            valid, ls * ls / np.where(valid, lw, 1.0) + rs * rs / np.where(valid, rw, 1.0), -np.inf
        )
    flat = int(np.argmax(gain))
    g = float(gain.flat[flat])
    if not math.isfinite(g):
        return None
    r, b = divmod(flat, NBINS - 1)
    return _Split(g, int(feats[r]), b + 1)


def best_split(
    bf: BinnedFeatures,
    features: NDArray[np.intp],
    mask: NDArray[np.bool_],
    weights: NDArray[np.float64],
    n_pos: int,
    workers: int = 1,
) -> _Split | None:
    """The best bin-edge split over ``features`` for the samples in ``mask`` (positives come first)."""
    cols = np.flatnonzero(mask)
    cols_p = cols[cols < n_pos]
    cols_n = cols[cols >= n_pos]
    wp = weights[cols_p]
    wn = weights[cols_n]
    chunks = [features[s : s + _CHUNK] for s in range(0, features.size, _CHUNK)]

    def run(c: NDArray[np.intp]) -> _Split | None:
        return _search_chunk(bf, c, cols_p, cols_n, wp, wn)

    if workers > 1:
        with ThreadPoolExecutor(max_workers=workers) as ex:
            results = list(ex.map(run, chunks))
    else:
        results = [run(c) for c in chunks]
    best: _Split | None = None
    for res in results:
        if res is not None and (best is None or res.gain > best.gain):
            best = res
    return best


@dataclass
class Tree:
    """A trained regression tree: internal nodes (pool feature, float32 threshold) and leaves.

    ``children[i] = (left, right)`` uses the cascade encoding: > 0 is a node, <= 0 is leaf ``-value``.
    """

    features: list[int]
    thresholds: list[float]
    children: list[tuple[int, int]]
    leaves: list[float]

    def to_weak(self, remap: Callable[[int], int]) -> WeakClassifier:
        return WeakClassifier(
            tuple(
                TreeNode(lc, rc, remap(f), t)
                for (lc, rc), f, t in zip(self.children, self.features, self.thresholds, strict=True)
            ),
            tuple(self.leaves),
        )


def _leaf_value(weights: NDArray[np.float64], y: NDArray[np.float64], mask: NDArray[np.bool_]) -> float:
    w = float(weights[mask].sum())
    if w <= _EPS:
        return 0.0
    return float(np.float32(float((weights[mask] * y[mask]).sum()) / w))


@dataclass(frozen=True)
class BoostParams:
    """traincascade's stage parameters, plus the speed knobs of this implementation."""

    min_hit_rate: float = 0.995
    max_false_alarm: float = 0.5
    weight_trim: float = 0.95
    max_weak: int = 100
    max_depth: int = 1
    feature_fraction: float = 1.0
    min_node_samples: int = 10
    workers: int = 1


def _fit_tree(
    pool: FeaturePool,
    si: SampleIntegrals,
    bf: BinnedFeatures,
    features: NDArray[np.intp],
    weights: NDArray[np.float64],
    y: NDArray[np.float64],
    trim: NDArray[np.bool_],
    n_pos: int,
    params: BoostParams,
) -> tuple[Tree, NDArray[np.float64]] | None:
    """Grow one tree breadth first; returns it and its output for every sample."""
    # each pending item: (node id, mask over all samples, depth); masks restricted to trimmed samples
    tree = Tree([], [], [], [])
    out = np.zeros(si.n, dtype=np.float64)
    full = np.ones(si.n, dtype=bool)
    split = best_split(bf, features, trim, weights, n_pos, params.workers)
    if split is None:
        return None
    queue: list[tuple[int, NDArray[np.bool_], NDArray[np.bool_], int, _Split]] = []
    queue.append((0, trim, full, 1, split))
    tree.features.append(split.feature)
    tree.thresholds.append(0.0)
    tree.children.append((0, 0))
    pending_leaves: list[tuple[int, int, NDArray[np.bool_], NDArray[np.bool_]]] = []
    head = 0
    while head < len(queue):
        node, tmask, amask, depth, sp = queue[head]
        head += 1
        thr = bf.edge(sp.feature, sp.bin)
        tree.thresholds[node] = float(thr)
        v = pool.value(si, sp.feature)
        go_left = v < thr
        kids: list[int] = []
        for side in (go_left, ~go_left):
            t_side = tmask & side
            a_side = amask & side
            child_split = None
            n_side = int(t_side.sum())
            has_both = bool(t_side[:n_pos].any()) and bool(t_side[n_pos:].any())
            if depth < params.max_depth and n_side >= params.min_node_samples and has_both:
                child_split = best_split(bf, features, t_side, weights, n_pos, params.workers)
            if child_split is not None:
                cid = len(tree.features)
                tree.features.append(child_split.feature)
                tree.thresholds.append(0.0)
                tree.children.append((0, 0))
                queue.append((cid, t_side, a_side, depth + 1, child_split))
                kids.append(cid)
            else:
                kids.append(-1)  # placeholder, numbered below in BFS order
                pending_leaves.append((node, len(kids) - 1, t_side, a_side))
        tree.children[node] = (kids[0], kids[1])
    # leaves are numbered in the order met: BFS over nodes, left before right
    leaf_no = 0
    by_node: dict[tuple[int, int], tuple[NDArray[np.bool_], NDArray[np.bool_]]] = {
        (n, s): (t, a) for n, s, t, a in pending_leaves
    }
    for node in range(len(tree.features)):
        kids2 = list(tree.children[node])
        for s in (0, 1):
            if (node, s) in by_node:
                t_side, a_side = by_node[(node, s)]
                value = _leaf_value(weights, y, t_side)
                tree.leaves.append(value)
                kids2[s] = -leaf_no
                out[a_side] = value
                leaf_no += 1
        tree.children[node] = (kids2[0], kids2[1])
    return tree, out


@dataclass
class StageModel:
    """A trained stage: its trees, float32 threshold and the training-set rates it reached."""

    trees: list[Tree]
    threshold: float
    hit_rate: float
    false_alarm: float


def stage_threshold(pos_scores: NDArray[np.float64], min_hit_rate: float) -> float:
    """traincascade's rule: the positive score at sorted index int((1 - min_hit_rate) * n_pos)."""
    srt = np.sort(pos_scores)
    # in float32 like traincascade's ``(int)((1.0F - minHitRate) * numPos)``; in double,
    # (1 - 0.995) * 1000 is 4.99999... and would pick a different index
    idx = int(np.float32(np.float32(1.0) - np.float32(min_hit_rate)) * np.float32(srt.size))
    idx = min(max(idx, 0), srt.size - 1)
    return float(np.float32(srt[idx]))


def train_stage(
    pool: FeaturePool,
    si: SampleIntegrals,
    n_pos: int,
    params: BoostParams,
    rng: np.random.Generator,
    bf: BinnedFeatures | None = None,
    on_tree: Callable[[int, float, float], None] | None = None,
) -> StageModel:
    """Boost one stage on samples ``si`` (the first ``n_pos`` are positives, the rest negatives)."""
    n = si.n
    if n_pos <= 0 or n_pos >= n:
        raise ValueError("a stage needs both positives and negatives")
    if bf is None:
        bf = bin_features(pool, si, params.workers)
    y = np.where(np.arange(n) < n_pos, 1.0, -1.0)
    weights = np.full(n, 1.0 / n)
    scores = np.zeros(n, dtype=np.float64)
    trees: list[Tree] = []
    n_feat = len(pool)
    k = max(1, round(n_feat * params.feature_fraction))
    thr = 0.0
    hr = fa = 1.0
    for _ in range(params.max_weak):
        feats = (
            np.arange(n_feat, dtype=np.intp)
            if k >= n_feat
            else np.sort(rng.choice(n_feat, size=k, replace=False)).astype(np.intp)
        )
        trim = trim_mask(weights, params.weight_trim)
        fitted = _fit_tree(pool, si, bf, feats, weights, y, trim, n_pos, params)
        if fitted is None:
            break
        tree, out = fitted
        trees.append(tree)
        scores += out
        weights = weights * np.exp(-y * out)
        total = weights.sum()
        if total > 0:
            weights /= total
        thr = stage_threshold(scores[:n_pos], params.min_hit_rate)
        eff = np.float64(np.float32(np.float32(thr) - THRESHOLD_EPS))
        hr = float(np.mean(scores[:n_pos] >= eff))
        fa = float(np.mean(scores[n_pos:] >= eff))
        if on_tree is not None:
            on_tree(len(trees), hr, fa)
        if fa <= params.max_false_alarm:
            break
    if not trees:
        raise ValueError("no weak classifier could be trained (all features constant?)")
    return StageModel(trees, thr, hr, fa)
