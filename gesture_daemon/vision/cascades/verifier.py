"""The verifier: a second look at every window the five cascades propose.

Owns: the description of a candidate window (a HOG of the square around it, plus which cascade
proposed it and how strongly), loading the verifier network (a one-hidden-layer perceptron whose
weights are stored with ``cv2.FileStorage`` as ``cascades/verifier.xml``, written by
``gesture_daemon.train.verifier``), its forward pass (numpy), and its verdict per window: the best
of the five gestures and its margin over ``none``.
Must not: scan frames (the cascades do that), keep state between frames, or know about the drone.

Why: the cascades find the hand (on synthetic evaluation frames some cascade proposes a window
on the hand in about 96 % of frames) but they also fire on clutter, faces and other poses, and
on each other's gestures, so the frame's winner by cascade score alone is often wrong. The
verifier sees more than a 20x20 window at once (a 36x36 HOG of the window and a margin around it),
was trained on exactly what the cascades propose (their hits and their false alarms), and
decides which gesture, if any, each window shows.

The network's outputs are the logits of a softmax over the five gestures and ``none``; the margin
of a window is ``logit[gesture] - logit[none]`` (the log of how many times likelier the gesture is
than none), and a window counts when its margin is at least ``vision.verifier_margin``.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from gesture_daemon.config import GESTURES
from gesture_daemon.errors import UserInputError

Box = tuple[int, int, int, int]

CLASSES: tuple[str, ...] = (*GESTURES, "none")
"""The verifier's output classes, in output order."""

PATCH_PX = 36
"""Side of the square the window is resampled to before the HOG."""

CONTEXT = 1.2
"""The square's side over the window's longer side (a little of the hand's surroundings)."""

_HOG = cv2.HOGDescriptor((PATCH_PX, PATCH_PX), (12, 12), (6, 6), (6, 6), 9)

FEATURES = int(_HOG.getDescriptorSize()) + len(GESTURES) + 2
"""HOG, the proposing cascade (one-hot), its score, and its member count (log)."""


class VerifierLoadError(UserInputError):
    """A verifier file that is missing, unreadable, or holds a network of the wrong shape."""


NODES = ("mean", "scale", "w1", "b1", "w2", "b2")
"""The matrices of a verifier file: input standardisation, hidden layer, output layer."""


@dataclass(frozen=True)
class Network:
    """Standardise, one ReLU hidden layer, linear logits."""

    mean: np.ndarray  # (FEATURES,)
    scale: np.ndarray  # (FEATURES,)
    w1: np.ndarray  # (FEATURES, hidden)
    b1: np.ndarray  # (hidden,)
    w2: np.ndarray  # (hidden, classes)
    b2: np.ndarray  # (classes,)

    def logits(self, features: np.ndarray) -> np.ndarray:
        z = (np.asarray(features, np.float32) - self.mean) / self.scale
        hidden = np.maximum(z @ self.w1 + self.b1, 0.0)
        return np.asarray(hidden @ self.w2 + self.b2, dtype=np.float32)

    def save(self, path: Path) -> None:
        fs = cv2.FileStorage(str(path), cv2.FILE_STORAGE_WRITE)
        try:
            fs.write("classes", ",".join(CLASSES))
            for name in NODES:
                fs.write(name, np.atleast_2d(np.asarray(getattr(self, name), np.float32)))
        finally:
            fs.release()


def load_network(path: Path) -> Network:
    """Read a verifier file; any problem is a ``VerifierLoadError`` naming the file."""
    if not path.is_file():
        raise VerifierLoadError(f"verifier file {path} does not exist (make cascades writes it)")
    try:
        fs = cv2.FileStorage(str(path), cv2.FILE_STORAGE_READ)
    except (cv2.error, SystemError) as exc:  # OpenCV's parser errors surface as either
        raise VerifierLoadError(f"{path}: not a readable OpenCV file ({exc})") from None
    try:
        if not fs.isOpened():
            raise VerifierLoadError(f"{path}: not a readable OpenCV file")
        classes = fs.getNode("classes").string()
        mats = {name: fs.getNode(name).mat() for name in NODES}
    finally:
        fs.release()
    if classes != ",".join(CLASSES) or any(m is None for m in mats.values()):
        raise VerifierLoadError(f"{path}: not a verifier network (classes {classes!r})")
    net = Network(
        mats["mean"].reshape(-1),
        mats["scale"].reshape(-1),
        mats["w1"],
        mats["b1"].reshape(-1),
        mats["w2"],
        mats["b2"].reshape(-1),
    )
    hidden = net.w1.shape[1] if net.w1.ndim == 2 else -1
    shapes_ok = (
        net.mean.shape == (FEATURES,)
        and net.scale.shape == (FEATURES,)
        and net.w1.shape == (FEATURES, hidden)
        and net.b1.shape == (hidden,)
        and net.w2.shape == (hidden, len(CLASSES))
        and net.b2.shape == (len(CLASSES),)
    )
    if not shapes_ok or not bool(np.all(net.scale > 0)):
        raise VerifierLoadError(
            f"{path}: network of shape {net.w1.shape} -> {net.w2.shape}; expected {FEATURES} inputs "
            f"and {len(CLASSES)} outputs"
        )
    return net


@dataclass(frozen=True)
class Verdict:
    """What the verifier says about one window."""

    gesture: str  # the best of the five gestures
    margin: float  # output[gesture] - output[none]: above 0, the window is more that gesture than none


def patch(grey: np.ndarray, box: Box) -> np.ndarray:
    """The square of side ``CONTEXT * max(w, h)`` around the box's centre, as PATCH_PX x PATCH_PX."""
    x, y, w, h = box
    side = CONTEXT * max(w, h)
    cx, cy = x + w / 2.0, y + h / 2.0
    s = PATCH_PX / side
    m = np.array([[s, 0.0, PATCH_PX / 2.0 - s * cx], [0.0, s, PATCH_PX / 2.0 - s * cy]])
    interp = cv2.INTER_AREA if s < 1 else cv2.INTER_LINEAR
    return cv2.warpAffine(grey, m, (PATCH_PX, PATCH_PX), flags=interp, borderMode=cv2.BORDER_REPLICATE)


def describe(grey: np.ndarray, box: Box, proposed_by: str, score: float, neighbors: int) -> np.ndarray:
    """The feature vector of one candidate window of a (contrast-stretched) grey frame."""
    hog = np.asarray(_HOG.compute(patch(grey, box)), dtype=np.float32).reshape(-1)
    onehot = np.zeros(len(GESTURES), dtype=np.float32)
    if proposed_by in GESTURES:
        onehot[GESTURES.index(proposed_by)] = 1.0
    extra = np.array([score, np.log1p(max(0, neighbors))], dtype=np.float32)
    return np.concatenate([hog, onehot, extra])


class Verifier:
    """The loaded network; ``judge`` gives a verdict per candidate window."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.network = load_network(path)

    def outputs(self, features: np.ndarray) -> np.ndarray:
        """The network's logits, one row per feature row."""
        if len(features) == 0:
            return np.zeros((0, len(CLASSES)), dtype=np.float32)
        return self.network.logits(features)

    def judge_features(self, features: np.ndarray) -> list[Verdict]:
        return [verdict_from(row) for row in self.outputs(features)]

    def judge(self, grey: np.ndarray, windows: Sequence[tuple[Box, str, float, int]]) -> list[Verdict]:
        """Verdicts for windows given as (box, proposing gesture, score, member count)."""
        if not windows:
            return []
        feats = np.vstack([describe(grey, b, g, s, n) for b, g, s, n in windows])
        return self.judge_features(feats)


def verdict_from(row: np.ndarray) -> Verdict:
    """The verdict of one output row: the best gesture and by how much it beats ``none``."""
    k = int(np.argmax(row[: len(GESTURES)]))
    return Verdict(GESTURES[k], float(row[k] - row[len(GESTURES)]))
