"""The hand-shape classifier: which shape the 21 landmarks make, or none of ours.

Owns: the shape features (the landmarks normalised for position, size, roll and which hand), the
small network that names the shape from them (plain numpy at run time), and its weights file.
Must not: look at pixels, know the hand's direction in the picture (go against a raised index is
the rules' job, ``gestures``), or train (``train.gesture_trainer`` does).

Theory of operation
-------------------
- Shapes: ``fist``, ``palm``, ``v_shape``, ``little_finger``, ``index`` (one index finger out: go
  when it points sideways, none when it points up) and ``none`` (every other pose: thumbs up or
  down, call, OK, rock, pinch, three or four fingers, a relaxed or half-closed hand, ...).
- Features use the picture's x and y only (the model's z is the least reliable coordinate, and 2-D
  sets can then be scored too): the wrist is moved to the origin, the points are divided by the
  palm's 2-D size, turned so that the wrist-to-middle-base direction points up, and mirrored so that
  the index base lies left of the little finger's base (a left hand, a right hand, the palm and the
  back of the hand all look alike then). Then: those 20 points, each finger's tip-to-wrist and
  tip-to-base distance, each finger's 2-D bend, and the thumb tip's distance to the index base, the
  little finger's base and the other four tips.
- The network: standardised features, one hidden tanh layer, a softmax over the shapes. The shape
  counts when its probability reaches ``min_probability``.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

SHAPES: tuple[str, ...] = ("fist", "palm", "v_shape", "little_finger", "index", "none")
SHAPE_OF_GESTURE: dict[str, str] = {
    "fist": "fist",
    "palm": "palm",
    "v_shape": "v_shape",
    "little_finger": "little_finger",
    "go": "index",
}
CHAINS: tuple[tuple[int, int, int, int], ...] = (
    (1, 2, 3, 4),
    (5, 6, 7, 8),
    (9, 10, 11, 12),
    (13, 14, 15, 16),
    (17, 18, 19, 20),
)
"""Thumb, index, middle, ring, little finger: base to tip."""
_PALM_2D = ((0, 5), (0, 9), (0, 13), (0, 17), (5, 17), (5, 9), (9, 13), (13, 17))
DEFAULT_WEIGHTS = Path(__file__).with_name("shape_classifier.json")


def canonical_points(points: np.ndarray) -> np.ndarray:
    """(21, 2): the picture's x and y of the 21 points, wrist at the origin, palm size 1, the
    wrist-to-middle-base direction up (negative y), the index base on the left."""
    p = np.asarray(points, dtype=np.float64)[:, :2]
    p = p - p[0]
    size = float(np.mean([np.linalg.norm(p[i] - p[j]) for i, j in _PALM_2D]))
    if size < 1e-9:
        return np.zeros((21, 2))
    p = p / size
    d = p[9]
    angle = math.atan2(float(d[0]), float(-d[1]))  # clockwise from up
    c, s = math.cos(angle), math.sin(angle)
    # rotate counter-clockwise by ``angle`` (image y points down)
    x = c * p[:, 0] + s * p[:, 1]
    y = -s * p[:, 0] + c * p[:, 1]
    out = np.column_stack([x, y])
    if out[5, 0] > out[17, 0]:
        out[:, 0] = -out[:, 0]
    return out


def _bend(p: np.ndarray, chain: tuple[int, int, int, int]) -> float:
    total = 0.0
    for a, b, c in ((chain[0], chain[1], chain[2]), (chain[1], chain[2], chain[3])):
        u, v = p[b] - p[a], p[c] - p[b]
        nu, nv = float(np.linalg.norm(u)), float(np.linalg.norm(v))
        if nu > 1e-9 and nv > 1e-9:
            total += math.acos(max(-1.0, min(1.0, float(np.dot(u, v)) / (nu * nv))))
    return total


def features_of_canonical(p: np.ndarray) -> np.ndarray:
    """The feature vector of canonical points (``canonical_points``)."""
    parts: list[float] = list(p[1:].reshape(-1))
    for chain in CHAINS:
        tip, base = p[chain[3]], p[chain[0]]
        parts.append(float(np.linalg.norm(tip)))
        parts.append(float(np.linalg.norm(tip - base)))
        parts.append(_bend(p, chain))
    thumb = p[4]
    for j in (5, 17, 8, 12, 16, 20):
        parts.append(float(np.linalg.norm(thumb - p[j])))
    return np.asarray(parts, dtype=np.float64)


def shape_features(points: np.ndarray) -> np.ndarray:
    """The feature vector of 21 landmarks (frame pixels; only x and y are used)."""
    return features_of_canonical(canonical_points(points))


@dataclass(frozen=True)
class ShapeReading:
    shape: str
    probability: float
    probabilities: dict[str, float]


class ShapeClassifier:
    """The trained network (weights from ``train-gestures``)."""

    def __init__(self, weights: dict[str, Any]) -> None:
        try:
            self.shapes = tuple(str(s) for s in weights["shapes"])
            self.mean = np.asarray(weights["mean"], dtype=np.float64)
            self.scale = np.asarray(weights["scale"], dtype=np.float64)
            self.w1 = np.asarray(weights["w1"], dtype=np.float64)
            self.b1 = np.asarray(weights["b1"], dtype=np.float64)
            self.w2 = np.asarray(weights["w2"], dtype=np.float64)
            self.b2 = np.asarray(weights["b2"], dtype=np.float64)
        except (KeyError, TypeError, ValueError) as err:
            raise ValueError(f"shape classifier weights: {err}") from None
        n = self.mean.shape[0]
        if (
            self.scale.shape != (n,)
            or self.w1.shape[0] != n
            or self.w2.shape != (self.w1.shape[1], len(self.shapes))
            or self.b1.shape != (self.w1.shape[1],)
            or self.b2.shape != (len(self.shapes),)
        ):
            raise ValueError("shape classifier weights: inconsistent array shapes")
        self.info: dict[str, Any] = dict(weights.get("info", {}))

    @classmethod
    def load(cls, path: Path = DEFAULT_WEIGHTS) -> ShapeClassifier:
        try:
            return cls(json.loads(path.read_text(encoding="utf-8")))
        except (OSError, ValueError) as err:
            raise ValueError(f"{path}: cannot load the shape classifier ({err})") from None

    def probabilities(self, features: np.ndarray) -> np.ndarray:
        """(N, shapes) softmax probabilities for (N, features) rows."""
        x = (np.atleast_2d(features) - self.mean) / self.scale
        h = np.tanh(x @ self.w1 + self.b1)
        z = h @ self.w2 + self.b2
        z = z - z.max(axis=1, keepdims=True)
        e = np.exp(z)
        return np.asarray(e / e.sum(axis=1, keepdims=True))

    def read(self, points: np.ndarray) -> ShapeReading:
        probs = self.probabilities(shape_features(points))[0]
        best = int(np.argmax(probs))
        return ShapeReading(
            self.shapes[best], float(probs[best]), {s: round(float(v), 4) for s, v in zip(self.shapes, probs)}
        )


def weights_json(
    shapes: tuple[str, ...],
    mean: np.ndarray,
    scale: np.ndarray,
    layers: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray],
    info: dict[str, Any],
) -> dict[str, Any]:
    """The weights file's content."""
    w1, b1, w2, b2 = layers

    def r(a: np.ndarray) -> Any:
        return np.round(a, 6).tolist()

    return {
        "shapes": list(shapes),
        "mean": r(mean),
        "scale": r(scale),
        "w1": r(w1),
        "b1": r(b1),
        "w2": r(w2),
        "b2": r(b2),
        "info": info,
    }
