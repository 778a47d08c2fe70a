"""Training the verifier (``cascades/verifier.xml``) on what the shipped cascades propose.

Usage: ``python -m gesture_daemon.train.verifier --cascades cascades [--hands DIR] [--work DIR]``
(``make cascades`` runs it after the cascades).

Owns: collecting candidate windows (every cascade, whole frames, no thresholds) on training frames,
labelling them against the truth, describing them (``vision.cascades.verifier.describe``), training the
perceptron (numpy, Adam; ``train_network``), and choosing ``vision.verifier_margin`` on separate calibration frames.
Must not: touch the evaluation seeds (``gesture-daemon synth`` datasets, the held-out sessions of
hands-real), or write anything but ``<cascades>/verifier.xml`` and files in the work folder.

Labels: a window with IoU >= ``POSITIVE_IOU`` with a gesture's true box is that gesture; a window
that touches no hand (``evaluate.box_matches`` false for every box) is ``none``; windows between
the two (on the hand but badly framed) are left out. Windows on the hard-negative poses (three or
four fingers, an upright finger, the renderer's "other" poses) are ``none``. Each hand also gives
``JITTER`` extra windows around its true box (shifted and scaled as the cascades' boxes are),
described with the score and proposer of a real window on that hand.
Sources: synthetic renders at seeds from ``VERIFIER_SEED_BASE`` in the paper's eight conditions,
and, when present, the training sessions of hands-real (fist, palm, two fingers as v_shape, one
finger turned to point left as go, the other poses as none).
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import sys
import time
import zlib
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from gesture_daemon.config import GESTURES, VisionConfig
from gesture_daemon.train.adam import Adam
from gesture_daemon.vision.cascades.verifier import (
    CLASSES,
    FEATURES,
    Network,
    describe,
    load_network,
    verdict_from,
)

Box = tuple[int, int, int, int]

VERIFIER_SEED_BASE = 30_000_000
"""Verifier training renders use seeds from here (cascades: 10,000,000; calibration: 20,000,000)."""

POSITIVE_IOU = 0.35
JITTER = 3
HIDDEN = 128
EPOCHS = 30
BATCH = 256
LEARNING_RATE = 1e-3
WEIGHT_DECAY = 1e-4
NONE_WEIGHT = 4.0
REAL_CLASSES: dict[str, str] = {
    "fist": "fist",
    "palm": "palm",
    "two_fingers": "v_shape",
    "one_finger": "none",
    "three_fingers": "none",
    "four_fingers": "none",
}
"""hands-real labels as they are photographed (upright); one_finger turned to point left is go."""

_REC: Any = None


def _init(cascades: str) -> None:
    global _REC
    from gesture_daemon.vision.cascades.recognizer import Recognizer

    cv2.setNumThreads(1)
    present = {g: f"{g}.xml" for g in GESTURES}
    _REC = Recognizer(VisionConfig(cascades_dir=Path(cascades).resolve(), cascades=present, verifier=False))


def label_windows(
    grey: np.ndarray,
    cands: Sequence[Any],
    truths: Sequence[tuple[str, Box]],
    rng: np.random.Generator,
) -> tuple[list[np.ndarray], list[int]]:
    """Feature rows and class indices of one frame's candidates (plus jittered hand windows)."""
    from gesture_daemon.train.evaluate import box_iou, box_matches

    feats: list[np.ndarray] = []
    labels: list[int] = []
    on_hand: dict[int, list[Any]] = {}
    for c in cands:
        label: int | None = CLASSES.index("none")
        for k, (gesture, tbox) in enumerate(truths):
            if box_matches(c.box, tbox) or box_iou(c.box, tbox) > 0.1:
                if gesture != "none" and box_iou(c.box, tbox) >= POSITIVE_IOU:
                    label = CLASSES.index(gesture)
                    on_hand.setdefault(k, []).append(c)
                elif gesture != "none":
                    label = None  # on the hand but badly framed: neither class
                break
        if label is None:
            continue
        feats.append(describe(grey, c.box, c.gesture, c.score, c.neighbors))
        labels.append(label)
    for k, (gesture, (x, y, w, h)) in enumerate(truths):
        if gesture == "none":
            continue
        donors = on_hand.get(k) or []
        for _ in range(JITTER if donors else 0):
            d = donors[int(rng.integers(len(donors)))]
            s = float(np.exp(rng.normal(0.0, 0.1)))
            side = max(w, h) * s
            cx = x + w / 2.0 + rng.normal(0.0, 0.06) * side
            cy = y + h / 2.0 + rng.normal(0.0, 0.06) * side
            box = (int(cx - side / 2), int(cy - side / 2), int(side), int(side))
            feats.append(describe(grey, box, d.gesture, d.score, d.neighbors))
            labels.append(CLASSES.index(gesture))
    return feats, labels


def _synth_job(job: tuple[str, int, int]) -> tuple[np.ndarray, np.ndarray]:
    from gesture_daemon.synth.render import SceneSpec, render_scene
    from gesture_daemon.train.make_cascades import CONDITIONS
    from gesture_daemon.vision.cascades.recognizer import prepare_frame

    gesture, k, i = job
    light, bg, (lo, hi) = CONDITIONS[i % len(CONDITIONS)]
    seed = VERIFIER_SEED_BASE + 100_000 * k + i
    rng = np.random.default_rng(seed)
    scene = render_scene(SceneSpec(gesture, light, bg, round(lo + (hi - lo) * rng.uniform(), 4), seed=seed))
    grey = prepare_frame(scene.image)
    truths: list[tuple[str, Box]] = []
    if scene.box is not None:
        truths.append((gesture if gesture in GESTURES else "none", scene.box))
    feats, labels = label_windows(grey, _REC.candidates(scene.image), truths, rng)
    return _stack(feats, labels)


def _real_job(job: tuple[str, str, list[tuple[str, Box, int, int]]]) -> tuple[np.ndarray, np.ndarray]:
    from gesture_daemon.train.evaluate import apply_transform, transform_box
    from gesture_daemon.vision.cascades.recognizer import prepare_frame

    path, transform, boxes = job
    colour = cv2.imread(path, cv2.IMREAD_COLOR)
    if colour is None:
        return _stack([], [])
    image = apply_transform(colour, transform)
    truths: list[tuple[str, Box]] = []
    for label, box, w, h in boxes:
        cls = "go" if transform and label == "one_finger" else REAL_CLASSES.get(label, "none")
        truths.append((cls, transform_box(box, w, h, transform) if transform else box))
    rng = np.random.default_rng(zlib.crc32(f"{Path(path).name}|{transform}".encode()))
    feats, labels = label_windows(prepare_frame(image), _REC.candidates(image), truths, rng)
    return _stack(feats, labels)


def _stack(feats: list[np.ndarray], labels: list[int]) -> tuple[np.ndarray, np.ndarray]:
    if not feats:
        return np.zeros((0, FEATURES), np.float32), np.zeros(0, np.int32)
    return np.vstack(feats).astype(np.float32), np.asarray(labels, np.int32)


def real_jobs(hands: Path) -> list[tuple[str, str, list[tuple[str, Box, int, int]]]]:
    """One job per training photograph, plus the two turned copies of each one-finger photograph."""
    from gesture_daemon.train.make_cascades import HOLDOUT_SESSIONS, read_real

    jobs = []
    for file, boxes in read_real(hands).items():
        if boxes[0].session in HOLDOUT_SESSIONS:
            continue
        rows = [(b.label, b.box, b.width, b.height) for b in boxes]
        jobs.append((str(hands / file), "", rows))
        if any(b.label == "one_finger" for b in boxes):
            jobs += [(str(hands / file), t, rows) for t in ("ccw", "cw+mirror")]
    return jobs


EXTRA_FRAMES: dict[str, int] = {"go": 400}
"""More synthetic frames for the gestures the verifier found hardest on the calibration frames
(go: 0.47 right, the others 0.68-0.77, with 200 frames each)."""


def extra_jobs(per_gesture: int, extra: dict[str, int]) -> list[tuple[str, int, int]]:
    """More frames of some gestures, at the seeds after their first ``per_gesture``."""
    return [(g, GESTURES.index(g), per_gesture + i) for g, n in extra.items() for i in range(n)]


def hard_negative_jobs(count: int) -> list[tuple[str, int, int]]:
    """Synthetic frames of the renderer's other hand poses only (its hardest negatives)."""
    return [("other", 10, i) for i in range(count)]


def collect(
    cascades: Path,
    hands: Path | None,
    per_gesture: int,
    negatives: int,
    hard: int,
    workers: int,
    extra: dict[str, int] | None = None,
) -> tuple[np.ndarray, np.ndarray, dict[str, Any]]:
    """Every labelled window of the training frames, and counts of where they came from: the
    synthetic gesture and gesture-free frames, the real photographs, ``hard`` frames of other hand
    poses, then ``extra`` (default ``EXTRA_FRAMES``) frames of some gestures."""
    extra = EXTRA_FRAMES if extra is None else extra
    synth = [(g, k, i) for k, g in enumerate(GESTURES) for i in range(per_gesture)]
    synth += [("other" if i % 10 < 7 else "none", 9, i) for i in range(negatives)]
    real = real_jobs(hands) if hands is not None and (hands / "annotations.csv").is_file() else []
    with multiprocessing.get_context("spawn").Pool(max(1, workers), _init, (str(cascades),)) as pool:
        parts = list(pool.imap(_synth_job, synth, chunksize=4))
        parts += list(pool.imap(_real_job, real, chunksize=4))
        parts += list(pool.imap(_synth_job, hard_negative_jobs(hard), chunksize=4))
        parts += list(pool.imap(_synth_job, extra_jobs(per_gesture, extra), chunksize=4))
    x = np.vstack([p[0] for p in parts])
    y = np.concatenate([p[1] for p in parts])
    info = {
        "synthetic_frames": len(synth),
        "real_images": len(real),
        "hard_negative_frames": hard,
        "extra_frames": extra,
        "windows": {c: int((y == i).sum()) for i, c in enumerate(CLASSES)},
    }
    return x, y, info


CalibrationFrame = tuple[str, np.ndarray, np.ndarray, np.ndarray]
"""(true gesture or "none", candidate features, candidate on the hand?, candidate boxes)."""


def _calibration_job(job: tuple[str, int, int]) -> CalibrationFrame:
    from gesture_daemon.train.evaluate import box_matches
    from gesture_daemon.train.make_cascades import _render_calibration
    from gesture_daemon.vision.cascades.recognizer import prepare_frame

    gesture, image, box, _distance = _render_calibration(job)
    grey = prepare_frame(image)
    cands = _REC.candidates(image)
    feats = [describe(grey, c.box, c.gesture, c.score, c.neighbors) for c in cands]
    on_hand = [box is not None and box_matches(c.box, box) for c in cands]
    x = np.vstack(feats).astype(np.float32) if feats else np.zeros((0, FEATURES), np.float32)
    truth = gesture if gesture in GESTURES else "none"
    return truth, x, np.asarray(on_hand, bool), np.asarray([c.box for c in cands], np.int32).reshape(-1, 4)


def calibration_frames(
    cascades: Path, per_gesture: int, negatives: int, workers: int
) -> list[CalibrationFrame]:
    """The calibration renders (make_cascades' seeds from 20,000,000) with their candidates."""
    jobs = [(g, k, i) for k, g in enumerate(GESTURES) for i in range(per_gesture)]
    jobs += [("other" if i % 10 < 7 else "none", 9, i) for i in range(negatives)]
    with multiprocessing.get_context("spawn").Pool(max(1, workers), _init, (str(cascades),)) as pool:
        return list(pool.imap(_calibration_job, jobs, chunksize=4))


def frame_outcomes(net: Network, frames: Sequence[CalibrationFrame]) -> list[tuple[str, float, bool]]:
    """Per frame: (truth, the best window's margin, is that window right?). At a margin m the
    frame is right when its best window is right and reaches m, a false positive when it is
    gesture-free and its best window reaches m."""
    out = []
    for truth, x, on_hand, _boxes in frames:
        if len(x) == 0:
            out.append((truth, -np.inf, False))
            continue
        verdicts = [verdict_from(r) for r in net.logits(x)]
        k = int(np.argmax([v.margin for v in verdicts]))
        best = verdicts[k]
        right = truth != "none" and best.gesture == truth and bool(on_hand[k])
        out.append((truth, best.margin, right))
    return out


MARGIN_GRID = tuple(round(0.25 * k, 2) for k in range(0, 81))
"""Margins tried by :func:`choose_margin` (0 to 20)."""


def _rates(outcomes: Sequence[tuple[str, float, bool]], margin: float) -> tuple[float, float, int, int]:
    """(accuracy on gesture frames, false positives per gesture-free frame, counts of each)."""
    gest = [(m, r) for t, m, r in outcomes if t != "none"]
    free = [m for t, m, _ in outcomes if t == "none"]
    acc = sum(r and m >= margin for m, r in gest) / max(1, len(gest))
    fp = sum(m >= margin for m in free) / max(1, len(free))
    return acc, fp, len(gest), len(free)


def choose_margin(outcomes: Sequence[tuple[str, float, bool]], fp_per_1000: float = 1.0) -> dict[str, Any]:
    """The margin to ship: the one of ``MARGIN_GRID`` that maximises (share of gesture frames
    right) - (share of gesture-free frames with a false gesture), each frame resolved as the
    recognizer does. Also reported: the lowest margin that keeps the false positives within
    ``fp_per_1000`` per 1,000 gesture-free frames (the target), and what it leaves."""

    def gain(margin: float) -> float:
        acc, fp, _, _ = _rates(outcomes, margin)
        return acc - fp

    best = max(MARGIN_GRID, key=gain)
    acc, fp, n_gest, n_free = _rates(outcomes, best)
    budget = next((m for m in MARGIN_GRID if _rates(outcomes, m)[1] * 1000.0 <= fp_per_1000), MARGIN_GRID[-1])
    b_acc, b_fp, _, _ = _rates(outcomes, budget)
    return {
        "verifier_margin": best,
        "calibration_accuracy": round(acc, 4),
        "calibration_false_positives_per_1000": round(1000.0 * fp, 1),
        "calibration_gesture_frames": n_gest,
        "calibration_free_frames": n_free,
        "budget_margin": budget,
        "budget_accuracy": round(b_acc, 4),
        "budget_false_positives_per_1000": round(1000.0 * b_fp, 1),
    }


def train_network(
    x: np.ndarray,
    y: np.ndarray,
    seed: int,
    hidden: int = HIDDEN,
    epochs: int = EPOCHS,
    none_weight: float = NONE_WEIGHT,
) -> Network:
    """A one-hidden-layer ReLU perceptron with a softmax over CLASSES, trained by Adam on the
    class-weighted cross-entropy (minibatches, weight decay), from ``seed``.

    Classes are weighted to balance, and ``none`` is then weighted ``none_weight`` times more:
    a frame holds tens of gesture-free windows and one hand, so a false gesture costs more."""
    rng = np.random.default_rng(seed)
    x = np.asarray(x, np.float32)
    mean = x.mean(axis=0)
    scale = (x.std(axis=0) + 1e-3).astype(np.float32)
    z = (x - mean) / scale
    counts = np.bincount(y, minlength=len(CLASSES)).astype(np.float64)
    cw = len(y) / (len(CLASSES) * np.maximum(counts, 1.0))
    cw[CLASSES.index("none")] *= none_weight
    class_w = cw.astype(np.float32)
    w1 = rng.normal(0.0, np.sqrt(2.0 / z.shape[1]), (z.shape[1], hidden)).astype(np.float32)
    b1 = np.zeros(hidden, np.float32)
    w2 = rng.normal(0.0, np.sqrt(2.0 / hidden), (hidden, len(CLASSES))).astype(np.float32)
    b2 = np.zeros(len(CLASSES), np.float32)
    adam = Adam([w1, b1, w2, b2], LEARNING_RATE)
    for _ in range(epochs):
        order = rng.permutation(len(y))
        for i in range(0, len(order), BATCH):
            b = order[i : i + BATCH]
            zb, yb = z[b], y[b]
            h = np.maximum(zb @ w1 + b1, 0.0)
            o = h @ w2 + b2
            o -= o.max(axis=1, keepdims=True)
            e = np.exp(o)
            g = e / e.sum(axis=1, keepdims=True)
            g[np.arange(len(b)), yb] -= 1.0
            wb = class_w[yb]
            g *= (wb / wb.sum())[:, None]
            gh = g @ w2.T
            gh[h <= 0] = 0.0
            grads = [
                zb.T @ gh + WEIGHT_DECAY * w1,
                gh.sum(axis=0),
                h.T @ g + WEIGHT_DECAY * w2,
                g.sum(axis=0),
            ]
            adam.step(grads)
    return Network(mean, scale, w1, b1, w2, b2)


def window_accuracy(net: Network, x: np.ndarray, y: np.ndarray) -> dict[str, float]:
    """Per class, the share of windows whose best logit is their class."""
    pred = np.argmax(net.logits(x), axis=1)
    return {c: round(float((pred[y == i] == i).mean()), 4) for i, c in enumerate(CLASSES) if (y == i).any()}


def cached_calibration(work: Path, cascades: Path, args: argparse.Namespace) -> list[CalibrationFrame]:
    """The calibration frames' candidates, collected once per work folder (``--reuse`` keeps them)."""
    cache = work / "calibration.npz"
    if args.reuse and cache.is_file():
        z = np.load(cache, allow_pickle=True)
        return [tuple(f) for f in z["frames"]]
    frames = calibration_frames(
        cascades, args.calibration_per_gesture, args.calibration_negatives, args.workers
    )
    arr = np.empty(len(frames), dtype=object)
    arr[:] = frames
    np.savez(cache, frames=arr)
    return frames


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="train-verifier", description=__doc__.split("\n\n")[0])
    ap.add_argument(
        "--cascades", default="cascades", help="folder of the five cascades; verifier.xml goes here"
    )
    ap.add_argument("--hands", default=None, help="hands-real folder (annotations.csv, images/)")
    ap.add_argument("--work", default="build/verifier-work", help="scratch folder (never in git)")
    ap.add_argument("--per-gesture", type=int, default=200, help="synthetic frames per gesture")
    ap.add_argument("--negatives", type=int, default=500, help="synthetic gesture-free frames")
    ap.add_argument("--hard-negatives", type=int, default=1000, help="synthetic frames of other hand poses")
    ap.add_argument("--calibration-per-gesture", type=int, default=60)
    ap.add_argument("--calibration-negatives", type=int, default=500)
    ap.add_argument("--seed", type=int, default=20261213)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--calibrate-only", action="store_true", help="only choose the margin for verifier.xml")
    ap.add_argument("--reuse", action="store_true", help="reuse the windows collected in the work folder")
    args = ap.parse_args(argv)
    cascades, work = Path(args.cascades), Path(args.work)
    work.mkdir(parents=True, exist_ok=True)
    if args.calibrate_only:
        frames = cached_calibration(work, cascades, args)
        net = load_network(cascades / "verifier.xml")
        print(json.dumps(choose_margin(frame_outcomes(net, frames)), indent=1))
        return 0
    cache = work / "windows.npz"
    t0 = time.monotonic()
    if args.reuse and cache.is_file():
        z = np.load(cache)
        x, y, info = z["x"], z["y"], json.loads(str(z["info"]))
    else:
        hands = Path(args.hands) if args.hands else None
        x, y, info = collect(
            cascades, hands, args.per_gesture, args.negatives, args.hard_negatives, args.workers
        )
        np.savez_compressed(cache, x=x, y=y, info=json.dumps(info))
    info["collect_s"] = round(time.monotonic() - t0, 1)
    t1 = time.monotonic()
    # a tenth of the windows, chosen at random, is held out to report window accuracy (windows of
    # one frame overlap, so this is optimistic: the calibration frames below are the honest check)
    order = np.random.default_rng(args.seed).permutation(len(y))
    held, fit = order[: len(y) // 10], order[len(y) // 10 :]
    info["held_out_window_accuracy"] = window_accuracy(
        train_network(x[fit], y[fit], args.seed), x[held], y[held]
    )
    net = train_network(x, y, args.seed)
    info["train_s"] = round(time.monotonic() - t1, 1)
    net.save(cascades / "verifier.xml")
    t2 = time.monotonic()
    frames = cached_calibration(work, cascades, args)
    info["calibration"] = choose_margin(frame_outcomes(net, frames))
    info["calibration"]["seconds"] = round(time.monotonic() - t2, 1)
    (work / "summary.json").write_text(json.dumps(info, indent=1), encoding="utf-8")
    print(json.dumps(info, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
