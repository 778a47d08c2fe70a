"""Training the hand-shape classifier from landmark sets.

Owns: the training set (landmark records, plus hands composed from their fingers), the fitting of
``vision.landmarks.classifier``'s network (full-batch Adam, numpy only, seeded) and the scoring of
a classifier on landmark records. Must not: run the landmark model (``train.gesture_data``) or
decide gestures at run time.

Composed hands (``compose_hands``): real hands give the other poses real data lacks. In canonical
points (``classifier.canonical_points``) each finger is a chain from its base; a new hand keeps a
recipient's palm and takes each finger's chain, relative to its base, from a donor where that finger
is out (a palm, a V, four fingers, one finger) or folded (a fist, the folded fingers of a V or of one
finger). Every pattern of five fingers out or folded is made; its shape is the gesture it is
(``pattern_shape``), else ``none`` (a gesture's pattern 4 times in 10): so thumbs up (thumb only), call (thumb and little finger),
rock, three fingers with the thumb, L, ... Also made as ``none``: OK and pinch (the index's tip
moved onto the thumb's tip, the other fingers out or folded) and half-closed hands (each finger
half way between a donor's out and folded chain).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from gesture_daemon.train.adam import Adam
from gesture_daemon.train.gesture_data import HandRecord
from gesture_daemon.vision.landmarks.classifier import (
    CHAINS,
    SHAPE_OF_GESTURE,
    SHAPES,
    ShapeClassifier,
    canonical_points,
    features_of_canonical,
    weights_json,
)

OUT: dict[str, tuple[int, ...]] = {
    # pose: fingers (thumb, index, middle, ring, little) that are out
    "palm": (0, 1, 2, 3, 4),
    "fist": (),
    "two_fingers": (1, 2),
    "one_finger": (1,),
    "one_finger_ccw": (1,),
    "four_fingers": (1, 2, 3, 4),
}
"""Which fingers each real pose has out (the donors of composed hands)."""


INDEX_POSES = frozenset({"one_finger", "one_finger_ccw", "one_finger_left", "pointer"})
"""Poses of one raised index: the ``index`` shape whichever way it points (go only sideways)."""


def record_shape(r: HandRecord) -> str:
    """The shape a record shows."""
    if r.pose in INDEX_POSES:
        return "index"
    return SHAPE_OF_GESTURE.get(r.gesture, "none")


def pattern_shape(out: tuple[int, ...]) -> str:
    """The shape of a five-finger pattern (the indices of the fingers out)."""
    s = set(out)
    if not s:
        return "fist"
    if s == {0, 1, 2, 3, 4}:
        return "palm"
    if s == {1, 2}:
        return "v_shape"
    if s == {4}:
        return "little_finger"
    if s in ({1}, {0, 1}):
        return "index"
    return "none"


def _chain_offsets(p: np.ndarray, k: int) -> np.ndarray:
    c = CHAINS[k]
    return p[list(c[1:])] - p[c[0]]


def compose_hands(
    records: Sequence[HandRecord], n: int, rng: np.random.Generator
) -> tuple[list[np.ndarray], list[str]]:
    """``n`` composed canonical hands and their shapes (see the module docstring)."""
    donors_out: list[list[np.ndarray]] = [[] for _ in range(5)]
    donors_in: list[list[np.ndarray]] = [[] for _ in range(5)]
    recipients: list[np.ndarray] = []
    for r in records:
        if r.points is None or r.pose not in OUT:
            continue
        p = canonical_points(r.points)
        recipients.append(p)
        out = set(OUT[r.pose])
        for k in range(5):
            (donors_out if k in out else donors_in)[k].append(_chain_offsets(p, k))
    if not recipients or any(not d for d in donors_out) or any(not d for d in donors_in):
        raise ValueError("composed hands need palms, fists and V hands among the records")
    patterns = [tuple(k for k in range(5) if m >> k & 1) for m in range(32)]
    gesture_patterns = [p for p in patterns if pattern_shape(p) != "none"]
    other_patterns = [p for p in patterns if pattern_shape(p) == "none"]
    hands: list[np.ndarray] = []
    shapes: list[str] = []
    for i in range(n):
        base = recipients[int(rng.integers(len(recipients)))].copy()
        kind = i % 8
        if kind < 5:  # a five-finger pattern: a gesture's 4 times in 10, else another pose's
            pool_pats = gesture_patterns if rng.uniform() < 0.4 else other_patterns
            pat = pool_pats[int(rng.integers(len(pool_pats)))]
            for k in range(5):
                pool = donors_out[k] if k in pat else donors_in[k]
                base[list(CHAINS[k][1:])] = base[CHAINS[k][0]] + pool[int(rng.integers(len(pool)))]
            hands.append(base)
            shapes.append(pattern_shape(pat))
        elif kind < 7:  # OK (others out) or pinch (others folded): index tip on the thumb tip
            others_out = kind == 5
            for k in (2, 3, 4):
                pool = donors_out[k] if others_out else donors_in[k]
                base[list(CHAINS[k][1:])] = base[CHAINS[k][0]] + pool[int(rng.integers(len(pool)))]
            pool = donors_out[0]
            base[[2, 3, 4]] = base[1] + pool[int(rng.integers(len(pool)))]
            tip = base[4] + rng.normal(0.0, 0.08, 2)
            mcp = base[5]
            mid = (mcp + tip) / 2.0
            normal = np.array([-(tip - mcp)[1], (tip - mcp)[0]])
            normal = normal / max(1e-9, float(np.linalg.norm(normal)))
            if float(np.dot(normal, -mcp)) > 0:  # bulge away from the palm's centre
                normal = -normal
            bulge = float(rng.uniform(0.15, 0.35))
            base[6] = mcp + (mid - mcp) * 0.8 + normal * bulge
            base[7] = mid + (tip - mid) * 0.6 + normal * bulge * 0.8
            base[8] = tip
            hands.append(base)
            shapes.append("none")
        else:  # half-closed: each finger half way between out and folded
            for k in range(5):
                t = float(rng.uniform(0.35, 0.65))
                a = donors_out[k][int(rng.integers(len(donors_out[k])))]
                b = donors_in[k][int(rng.integers(len(donors_in[k])))]
                base[list(CHAINS[k][1:])] = base[CHAINS[k][0]] + (1 - t) * a + t * b
            hands.append(base)
            shapes.append("none")
    return hands, shapes


@dataclass(frozen=True)
class TrainParams:
    hidden: int = 32
    steps: int = 1500
    learning_rate: float = 0.01
    l2: float = 1e-3
    composed: int = 4000
    seed: int = 0
    jitter: tuple[float, ...] = (0.03, 0.08)
    """Per level, a copy of every real hand with this Gaussian noise on each canonical point (palm
    sizes): small hands' landmarks are noisier."""


def training_matrix(
    records: Sequence[HandRecord], params: TrainParams, rng: np.random.Generator
) -> tuple[np.ndarray, np.ndarray]:
    """Features and shape indices: every real hand, its jittered copies, and the composed hands."""
    canon: list[np.ndarray] = []
    labels: list[str] = []
    for r in records:
        if r.points is None:
            continue
        p = canonical_points(r.points)
        canon += [p] + [p + rng.normal(0.0, j, p.shape) for j in params.jitter]
        labels += [record_shape(r)] * (1 + len(params.jitter))
    if params.composed:
        hands, shapes = compose_hands(records, params.composed, rng)
        canon += hands
        labels += shapes
    x = np.stack([features_of_canonical(p) for p in canon])
    y = np.array([SHAPES.index(s) for s in labels])
    return x, y


def fit(x: np.ndarray, y: np.ndarray, params: TrainParams) -> dict[str, Any]:
    """Fit the network; returns its weights file's content (``classifier.weights_json``)."""
    rng = np.random.default_rng(params.seed)
    mean = x.mean(axis=0)
    scale = x.std(axis=0) + 1e-6
    xs = (x - mean) / scale
    n, d = xs.shape
    k = len(SHAPES)
    counts = np.bincount(y, minlength=k).astype(np.float64)
    class_w = np.where(counts > 0, n / (k * np.maximum(counts, 1)), 0.0)
    sample_w = class_w[y] / n
    onehot = np.eye(k)[y]
    params_list = [
        rng.normal(0.0, 1.0 / np.sqrt(d), (d, params.hidden)),
        np.zeros(params.hidden),
        rng.normal(0.0, 1.0 / np.sqrt(params.hidden), (params.hidden, k)),
        np.zeros(k),
    ]
    adam = Adam(params_list, params.learning_rate)
    for _ in range(params.steps):
        w1, c1, w2, c2 = params_list
        h = np.tanh(xs @ w1 + c1)
        z = h @ w2 + c2
        z = z - z.max(axis=1, keepdims=True)
        e = np.exp(z)
        prob = e / e.sum(axis=1, keepdims=True)
        dz = (prob - onehot) * sample_w[:, None]
        grads = [
            xs.T @ ((dz @ w2.T) * (1 - h * h)) + params.l2 * w1,
            ((dz @ w2.T) * (1 - h * h)).sum(axis=0),
            h.T @ dz + params.l2 * w2,
            dz.sum(axis=0),
        ]
        adam.step(grads)
    w1, c1, w2, c2 = params_list
    info = {
        "samples": int(n),
        "per_shape": {s: int(c) for s, c in zip(SHAPES, counts)},
        "params": params.__dict__,
    }
    return weights_json(SHAPES, mean, scale, (w1, c1, w2, c2), info)


def train(records: Sequence[HandRecord], params: TrainParams) -> dict[str, Any]:
    """Weights for a classifier trained on ``records`` (and hands composed from them)."""
    rng = np.random.default_rng(params.seed)
    x, y = training_matrix(records, params, rng)
    return fit(x, y, params)


def shape_accuracy(classifier: ShapeClassifier, records: Sequence[HandRecord]) -> dict[str, float]:
    """Per shape, the share of records (with points) the classifier names right."""
    hits: dict[str, list[int]] = {}
    for r in records:
        if r.points is None:
            continue
        want = record_shape(r)
        hits.setdefault(want, []).append(int(classifier.read(r.points).shape == want))
    return {s: round(float(np.mean(v)), 4) for s, v in sorted(hits.items())}
