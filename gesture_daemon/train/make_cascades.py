"""``make cascades``: regenerate the five shipped cascades deterministically.

Usage: ``python -m gesture_daemon.train.make_cascades --out cascades --hands DIR [--work DIR]``.

Owns: building each gesture's training set (real photographs where they exist, synthetic renders,
real and synthetic hard negatives), calling the project's trainer with fixed parameters and seeds,
fitting the distance calibration (box height to hand height) on synthetic frames, and writing
``<out>/<gesture>.xml`` plus a JSON summary of what was used into the work folder.
Must not: commit or copy photographs (or crops of them) anywhere but the work folder, which lives
outside git (default ``build/cascades-work``), or depend on the daemon.

Data (see cascades/README.md for the figures):
- Real positives (hands-real, Apache-2.0, SubhiH/HandsDataset): fist, palm, two_fingers as v_shape,
  one_finger turned 90 degrees so it points left as go (counter-clockwise for right hands, and
  clockwise then mirrored for left hands: both variants are used, since the photographs do not say
  which hand it is). little_finger has no photographs: synthetic only.
- The sessions in ``HOLDOUT_SESSIONS`` are never used for training: they are the real validation.
- Every photograph and render is first contrast-stretched exactly as the recognizer stretches
  frames (``vision.cascades.recognizer.stretch_contrast``), so the cascades learn what they will see.
- Positive crops are squares of side ``max(w, h)`` around the box centre (the cascades have square
  20x20 windows), augmented with small turns, scale and shift jitter, exposure/gamma changes, blur
  and downsampling (far hands), and mirroring where the gesture is symmetric in meaning.
- Negatives: the parts of each training photograph away from every hand box, other gestures'
  crops, three/four fingers (and upright one finger for go), synthetic backgrounds and synthetic
  scenes with other hand poses.
Without ``--hands`` (or when the folder is missing) the cascades are trained on synthetic data only,
and the summary says so.
"""

from __future__ import annotations

import argparse
import csv
import json
import shutil
import sys
import time
from collections.abc import Iterator, Sequence
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from gesture_daemon.config import GESTURES
from gesture_daemon.vision.cascades.recognizer import stretch_contrast

Box = tuple[int, int, int, int]

HOLDOUT_SESSIONS: tuple[str, ...] = ("1528664299.56", "16")
"""hands-real sessions kept for validation: together they hold fist, palm, two and one finger."""

REAL_LABELS: dict[str, list[tuple[str, str]]] = {
    "fist": [("fist", "")],
    "palm": [("palm", "")],
    "v_shape": [("two_fingers", "")],
    "go": [("one_finger", "ccw"), ("one_finger", "cw+mirror")],
    "little_finger": [],
}
"""Per gesture: (hands-real label, transform) pairs giving its real positives."""

MIRROR_OK: frozenset[str] = frozenset({"fist", "palm", "v_shape"})
"""Gestures whose mirror image is the same gesture (go points left: its mirror points right)."""

CROP_PX = 40
"""Side of the stored positive crops (the trainer resizes them to the 20x20 window)."""


@dataclass(frozen=True)
class RealBox:
    file: str
    label: str
    box: Box
    session: str
    width: int
    height: int


def read_real(hands: Path) -> dict[str, list[RealBox]]:
    """hands-real's annotations grouped by image file."""
    out: dict[str, list[RealBox]] = {}
    with (hands / "annotations.csv").open(newline="", encoding="utf-8") as fh:
        for row in csv.DictReader(fh):
            rb = RealBox(
                row["file"],
                row["label"],
                (int(row["x"]), int(row["y"]), int(row["w"]), int(row["h"])),
                row.get("session") or "",
                int(row["width"]),
                int(row["height"]),
            )
            out.setdefault(rb.file, []).append(rb)
    return dict(sorted(out.items()))


def square_around(box: Box, scale: float = 1.0) -> tuple[float, float, float]:
    """(cx, cy, side) of the square of side ``max(w, h) * scale`` centred on the box."""
    x, y, w, h = box
    return x + w / 2.0, y + h / 2.0, max(w, h) * scale


def crop_square(
    image: np.ndarray, cx: float, cy: float, side: float, angle_deg: float = 0.0, out_px: int = CROP_PX
) -> np.ndarray:
    """The square of ``side`` around (cx, cy), turned by ``angle_deg``, resampled to ``out_px``."""
    s = out_px / side
    m = cv2.getRotationMatrix2D((cx, cy), angle_deg, s)
    m[0, 2] += out_px / 2.0 - cx
    m[1, 2] += out_px / 2.0 - cy
    interp = cv2.INTER_AREA if s < 1 else cv2.INTER_LINEAR
    return cv2.warpAffine(image, m, (out_px, out_px), flags=interp, borderMode=cv2.BORDER_REPLICATE)


def _transform(image: np.ndarray, transform: str) -> np.ndarray:
    from gesture_daemon.train.evaluate import apply_transform

    return apply_transform(image, transform)


def _tbox(box: Box, w: int, h: int, transform: str) -> Box:
    from gesture_daemon.train.evaluate import transform_box

    return transform_box(box, w, h, transform)


def augment(
    image: np.ndarray, box: Box, rng: np.random.Generator, copies: int, mirror: bool
) -> Iterator[np.ndarray]:
    """``copies`` jittered grey square crops of ``box`` (the first one unjittered)."""
    cx, cy, side = square_around(box)
    for k in range(copies):
        if k == 0:
            crop = crop_square(image, cx, cy, side)
        else:
            jx, jy = rng.normal(0.0, 0.04 * side, 2)
            js = float(np.exp(rng.normal(0.0, 0.06)))
            crop = crop_square(image, cx + jx, cy + jy, side * js, float(rng.normal(0.0, 7.0)))
            if mirror and rng.random() < 0.5:
                crop = cv2.flip(crop, 1)
            crop = photometric(crop, rng)
        yield crop


def photometric(crop: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Exposure, gamma, low resolution and sensor noise, as in dim rooms and far hands (frames are
    contrast-stretched first, as the recognizer does, so the exposure jitter is mild)."""
    f = crop.astype(np.float32) / 255.0
    gain = float(np.exp(rng.normal(0.0, 0.2)))
    gamma = float(np.exp(rng.normal(0.0, 0.25)))
    f = np.clip(f * gain, 0.0, 1.0) ** gamma
    out = np.clip(f * 255.0, 0, 255).astype(np.uint8)
    if rng.random() < 0.5:
        small = int(rng.integers(18, CROP_PX))
        out = cv2.resize(cv2.resize(out, (small, small), interpolation=cv2.INTER_AREA), (CROP_PX, CROP_PX))
    if rng.random() < 0.5:
        noise = rng.normal(0.0, float(rng.uniform(2.0, 9.0)), out.shape)
        out = np.clip(out.astype(np.float32) + noise, 0, 255).astype(np.uint8)
    return out


def away_from_hands(grey: np.ndarray, boxes: Sequence[Box], margin: float = 0.15) -> list[np.ndarray]:
    """Parts of a photograph that touch no hand box: the strips left and right of all boxes, and
    the band above them (each at least 48 px on both sides)."""
    w = grey.shape[1]
    x0 = min(b[0] for b in boxes)
    x1 = max(b[0] + b[2] for b in boxes)
    y0 = min(b[1] for b in boxes)
    pad = int(margin * max(max(b[2], b[3]) for b in boxes))
    parts = []
    if x0 - pad >= 48:
        parts.append(grey[:, : x0 - pad])
    if w - (x1 + pad) >= 48:
        parts.append(grey[:, x1 + pad :])
    if y0 - pad >= 48 and x1 - x0 >= 48:
        parts.append(grey[: y0 - pad, max(0, x0 - pad) : min(w, x1 + pad)])
    return [p for p in parts if p.shape[0] >= 48 and p.shape[1] >= 48]


@dataclass
class GestureSet:
    """One cascade's training material on disk."""

    gesture: str
    positives: list[Path]
    negatives: list[Path]
    real_positives: int = 0
    synth_positives: int = 0
    real_negatives: int = 0
    synth_negatives: int = 0


def _save(img: np.ndarray, path: Path) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    if not cv2.imwrite(str(path), img):
        raise OSError(f"cannot write {path}")
    return path


def real_material(
    hands: Path, work: Path, rng: np.random.Generator, copies: int
) -> tuple[dict[str, list[Path]], dict[str, list[Path]], list[Path]]:
    """Real positive crops per gesture, real hand crops per source label, and hand-free backgrounds.

    Only training sessions are used. Returns (positives by gesture, hand crops by label, backgrounds).
    """
    by_file = read_real(hands)
    pos: dict[str, list[Path]] = {g: [] for g in GESTURES}
    hand_crops: dict[str, list[Path]] = {}
    backgrounds: list[Path] = []
    for file, boxes in by_file.items():
        if boxes[0].session in HOLDOUT_SESSIONS:
            continue
        colour = cv2.imread(str(hands / file), cv2.IMREAD_COLOR)
        if colour is None:
            continue
        grey = stretch_contrast(cv2.cvtColor(colour, cv2.COLOR_BGR2GRAY))
        stem = Path(file).stem
        for i, part in enumerate(away_from_hands(grey, [b.box for b in boxes])):
            backgrounds.append(_save(part, work / "real_bg" / f"{stem}_{i}.png"))
        for j, rb in enumerate(boxes):
            cx, cy, side = square_around(rb.box, 1.15)
            hand_crops.setdefault(rb.label, []).append(
                _save(
                    crop_square(grey, cx, cy, side, 0.0, 64),
                    work / "real_hands" / rb.label / f"{stem}_{j}.png",
                )
            )
            if rb.label == "one_finger":
                for t in ("ccw", "cw+mirror"):
                    turned = _transform(grey, t)
                    tb = _tbox(rb.box, rb.width, rb.height, t)
                    cx, cy, side = square_around(tb, 1.15)
                    hand_crops.setdefault("one_finger@" + t, []).append(
                        _save(
                            crop_square(turned, cx, cy, side, 0.0, 64),
                            work / "real_hands" / ("one_finger_" + t.replace("+", "_")) / f"{stem}_{j}.png",
                        )
                    )
        for gesture, sources in REAL_LABELS.items():
            for label, t in sources:
                for j, rb in enumerate(boxes):
                    if rb.label != label:
                        continue
                    img = _transform(grey, t)
                    tb = _tbox(rb.box, rb.width, rb.height, t)
                    for k, crop in enumerate(augment(img, tb, rng, copies, gesture in MIRROR_OK)):
                        name = f"{stem}_{j}_{t.replace('+', '_') or 'up'}_{k}.png"
                        pos[gesture].append(_save(crop, work / "pos" / gesture / "real" / name))
    return pos, hand_crops, backgrounds


SYNTH_SEED_BASE = 10_000_000
"""Training renders use seeds from here (evaluation datasets use ``gesture-daemon synth`` seeds)."""

CONDITIONS: tuple[tuple[str, str, tuple[float, float]], ...] = tuple(
    (light, bg, band)
    for light in ("well_lit", "dim")
    for bg in ("clear", "cluttered")
    for band in ((0.3, 0.9144), (0.9144, 2.5))
)


def _synth_spec(gesture: str, k: int, i: int) -> Any:
    from gesture_daemon.synth.render import SceneSpec

    light, bg, (lo, hi) = CONDITIONS[i % len(CONDITIONS)]
    seed = SYNTH_SEED_BASE + 100_000 * k + i
    u = np.random.default_rng(seed).uniform()
    return SceneSpec(gesture, light, bg, round(lo + (hi - lo) * u, 4), seed=seed)


def _render_crops(job: tuple[str, int, int, int, str]) -> list[tuple[str, np.ndarray]]:
    """Render one scene; return named grey crops: positives (3) or context crops / whole frames."""
    from gesture_daemon.synth.render import render_scene

    gesture, k, i, copies, _ = job
    scene = render_scene(_synth_spec(gesture, k, i))
    grey = stretch_contrast(cv2.cvtColor(scene.image, cv2.COLOR_BGR2GRAY))
    if scene.box is None:
        return [(f"frame_{gesture}_{i}", grey)]
    rng = np.random.default_rng([SYNTH_SEED_BASE, k, i])
    out = [(f"pos_{gesture}_{i}_{n}", c) for n, c in enumerate(augment(grey, scene.box, rng, copies, False))]
    cx, cy, side = square_around(scene.box, 1.6)
    out.append((f"ctx_{gesture}_{i}", crop_square(grey, cx, cy, side, 0.0, 64)))
    return out


def synth_material(
    work: Path, counts: dict[str, int], negatives: int, copies: int, workers: int
) -> tuple[dict[str, list[Path]], dict[str, list[Path]], list[Path]]:
    """Synthetic positives per gesture, context crops per gesture (hard negatives for the others),
    and whole gesture-free frames (empty rooms and "other" poses and distractors)."""
    import multiprocessing

    jobs = [(g, k, i, copies, "") for k, g in enumerate(GESTURES) for i in range(counts.get(g, 0))]
    jobs += [("other" if i % 10 < 7 else "none", 9, i, 1, "") for i in range(negatives)]
    pos: dict[str, list[Path]] = {g: [] for g in GESTURES}
    ctx: dict[str, list[Path]] = {g: [] for g in GESTURES}
    frames: list[Path] = []
    if workers > 1:
        with multiprocessing.get_context("fork").Pool(workers) as pool:
            results = list(pool.imap(_render_crops, jobs, chunksize=8))
    else:
        results = [_render_crops(j) for j in jobs]
    for crops in results:
        for name, img in crops:
            kind, gesture = name.split("_", 2)[:2]
            if gesture == "little":
                gesture = "little_finger"
            elif gesture == "v":
                gesture = "v_shape"
            if kind == "pos":
                pos[gesture].append(_save(img, work / "pos" / gesture / "synth" / f"{name}.png"))
            elif kind == "ctx":
                ctx[gesture].append(_save(img, work / "synth_hands" / gesture / f"{name}.png"))
            else:
                frames.append(_save(img, work / "synth_bg" / f"{name}.png"))
    return pos, ctx, frames


def _write_lists(gs: GestureSet, folder: Path) -> tuple[Path, Path]:
    folder.mkdir(parents=True, exist_ok=True)
    info = folder / "info.dat"
    info.write_text(
        "".join(f"{p.resolve()} 1 0 0 {CROP_PX} {CROP_PX}\n" for p in gs.positives), encoding="utf-8"
    )
    bg = folder / "bg.txt"
    bg.write_text("".join(f"{p.resolve()}\n" for p in gs.negatives), encoding="utf-8")
    return info, bg


def _read_lists(gesture: str, work: Path, counts: dict[str, int]) -> GestureSet:
    folder = work / "lists" / gesture
    pos = [
        Path(line.split(" ", 1)[0]) for line in (folder / "info.dat").read_text(encoding="utf-8").splitlines()
    ]
    neg = [Path(line) for line in (folder / "bg.txt").read_text(encoding="utf-8").splitlines() if line]
    return GestureSet(
        gesture,
        pos,
        neg,
        counts["positives_real"],
        counts["positives_synthetic"],
        counts["negative_images_real"],
        counts["negative_images_synthetic"],
    )


HARD_NEGATIVE_LABELS: dict[str, tuple[str, ...]] = {
    "fist": ("palm", "two_fingers", "one_finger", "three_fingers", "four_fingers"),
    "palm": ("fist", "two_fingers", "one_finger", "three_fingers", "four_fingers"),
    "v_shape": ("fist", "palm", "one_finger", "three_fingers", "four_fingers"),
    "go": ("fist", "palm", "two_fingers", "one_finger", "three_fingers", "four_fingers"),
    "little_finger": ("fist", "palm", "two_fingers", "one_finger", "three_fingers", "four_fingers"),
}
"""Real hand crops (by hands-real label) used as negatives of each cascade; upright one_finger is a
negative for go, since go is only the turned finger."""


@dataclass(frozen=True)
class CascadeParams:
    """Trainer parameters of one shipped cascade (``gesture-daemon train`` flags)."""

    stages: int
    num_neg: int = 1500
    max_false_alarm: float = 0.5
    min_hit_rate: float = 0.995
    mode: str = "BASIC"
    feature_fraction: float = 0.3
    max_weak: int = 100


PARAMS: dict[str, CascadeParams] = {
    "fist": CascadeParams(stages=16),
    "palm": CascadeParams(stages=16),
    "go": CascadeParams(stages=16),
    "v_shape": CascadeParams(stages=16),
    "little_finger": CascadeParams(stages=16),
}


def build_sets(
    work: Path,
    real_pos: dict[str, list[Path]],
    real_hands: dict[str, list[Path]],
    real_bg: list[Path],
    synth_pos: dict[str, list[Path]],
    synth_ctx: dict[str, list[Path]],
    synth_bg: list[Path],
) -> dict[str, GestureSet]:
    """Each gesture's positives and negatives (paths) from the real and synthetic material."""
    sets = {}
    for g in GESTURES:
        negatives = list(real_bg) + list(synth_bg)
        real_neg = len(real_bg)
        for label in HARD_NEGATIVE_LABELS[g]:
            if g == "go" and label == "one_finger":
                negatives += real_hands.get("one_finger", [])
                real_neg += len(real_hands.get("one_finger", []))
                continue
            crops = real_hands.get(label, [])
            if label == "one_finger":
                crops = (
                    crops + real_hands.get("one_finger@ccw", []) + real_hands.get("one_finger@cw+mirror", [])
                )
            negatives += crops
            real_neg += len(crops)
        for other in GESTURES:
            if other != g:
                negatives += synth_ctx.get(other, [])
        if g == "go":  # go points left: the mirror image (pointing right) is not go
            mirrored = []
            for p in synth_ctx.get("go", []) + real_hands.get("one_finger@ccw", []):
                img = cv2.imread(str(p), cv2.IMREAD_GRAYSCALE)
                if img is not None:
                    mirrored.append(_save(cv2.flip(img, 1), work / "mirrored_go" / p.name))
            negatives += mirrored
        gs = GestureSet(
            g,
            list(real_pos.get(g, [])) + list(synth_pos.get(g, [])),
            negatives,
            real_positives=len(real_pos.get(g, [])),
            synth_positives=len(synth_pos.get(g, [])),
            real_negatives=real_neg,
            synth_negatives=len(negatives) - real_neg,
        )
        sets[g] = gs
    return sets


def train_one(
    gs: GestureSet, work: Path, out: Path, params: CascadeParams, seed: int, workers: int
) -> dict[str, Any]:
    """Train one cascade with the project's trainer and copy it to ``out/<gesture>.xml``."""
    from gesture_daemon.train.trainer import TrainParams, train_cascade

    info, bg = _write_lists(gs, work / "lists" / gs.gesture)
    xml = work / "xml" / f"{gs.gesture}.xml"
    xml.parent.mkdir(parents=True, exist_ok=True)
    tp = TrainParams(
        num_neg=params.num_neg,
        num_stages=params.stages,
        min_hit_rate=params.min_hit_rate,
        max_false_alarm=params.max_false_alarm,
        mode=params.mode,
        seed=seed,
        workers=workers,
        feature_fraction=params.feature_fraction,
        max_weak=params.max_weak,
    )
    t0 = time.monotonic()
    result = train_cascade([info], bg, xml, tp, progress_stream=sys.stderr)
    seconds = time.monotonic() - t0
    out.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(xml, out / f"{gs.gesture}.xml")
    return {
        "gesture": gs.gesture,
        "positives": {"real": gs.real_positives, "synthetic": gs.synth_positives},
        "negative_images": {"real": gs.real_negatives, "synthetic": gs.synth_negatives},
        "params": asdict(params),
        "stages": len(result.cascade.stages),
        "weak_classifiers": sum(len(st.weak) for st in result.cascade.stages),
        "stop_reason": result.stop_reason,
        "train_seconds": round(seconds, 1),
        "acceptance_ratio": result.reports[-1].acceptance_ratio if result.reports else None,
        "stage_reports": [asdict(r) for r in result.reports],
    }


MAX_THRESHOLD_LOSS = 0.05
"""A score threshold may drop at most this share of a gesture's correct calibration detections."""

CALIBRATION_PER_GESTURE = 60
CALIBRATION_NEGATIVES = 400

CALIBRATION_SEED_BASE = 20_000_000
"""Calibration renders (distance constant, score thresholds) use seeds from here."""


def _render_calibration(
    job: tuple[str, int, int],
) -> tuple[str, np.ndarray, tuple[int, int, int, int] | None, float]:
    from gesture_daemon.synth.render import SceneSpec, render_scene

    gesture, k, i = job
    light, bg, (lo, hi) = CONDITIONS[i % len(CONDITIONS)]
    seed = CALIBRATION_SEED_BASE + 100_000 * k + i
    u = np.random.default_rng(seed).uniform()
    scene = render_scene(SceneSpec(gesture, light, bg, round(lo + (hi - lo) * u, 4), seed=seed))
    return gesture, scene.image, scene.box, scene.truth.distance_m


def tune_thresholds(frame_cands: Sequence[tuple[str, Any, list[Any]]], rounds: int = 3) -> dict[str, float]:
    """Per-gesture score thresholds chosen jointly on whole calibration frames: coordinate ascent
    on (correct gesture frames - false-positive gesture-free frames), each frame resolved exactly
    as the recognizer resolves it (a false detection elsewhere that outscores the hand costs the
    frame, so raising another gesture's threshold can win frames back)."""
    from gesture_daemon.train.evaluate import box_matches
    from gesture_daemon.vision.cascades.recognizer import resolve

    def objective(thr: dict[str, float]) -> int:
        total = 0
        for gesture, box, cands in frame_cands:
            w = resolve(cands, thr)
            if gesture in GESTURES and box is not None:
                total += int(w is not None and w.gesture == gesture and box_matches(w.box, box))
            elif w is not None:
                total -= 1
        return total

    thr = dict.fromkeys(GESTURES, 0.0)
    grid = [round(0.25 + 0.01 * k, 2) for k in range(46)]
    best = objective(thr)
    for _ in range(rounds):
        changed = False
        for g in GESTURES:
            for t in grid:
                trial = {**thr, g: t}
                v = objective(trial)
                if v > best:
                    best, thr, changed = v, trial, True
        if not changed:
            break
    return thr


def calibrate(
    cascades: Path, per_gesture: int, negatives: int, workers: int, fp_per_1000: float = 1.0
) -> dict[str, Any]:
    """Fit ``vision.hand_per_box`` and choose score thresholds on calibration renders.

    ``score_thresholds_joint`` (what config.yaml ships) comes from :func:`tune_thresholds` on the
    whole frames; ``score_thresholds`` is the older per-gesture rule below, kept for comparison.

    hand_per_box: per gesture, the median ratio of the true hand height (from the true distance)
    to the box height over correct detections, which makes the median distance error zero.
    score_thresholds: per gesture, the lowest threshold at which that gesture's detections on the
    gesture-free frames stay within ``fp_per_1000 / 5`` per 1,000 frames (a fifth of the budget
    each), but never so high that it drops more than ``MAX_THRESHOLD_LOSS`` of its correct
    detections (accuracy first; the false positives left are reported, and the debouncer's
    K-of-N rule absorbs isolated ones).
    """
    import multiprocessing

    from gesture_daemon.config import CameraConfig, VisionConfig
    from gesture_daemon.train.evaluate import box_matches
    from gesture_daemon.vision.cascades.recognizer import Recognizer
    from gesture_daemon.vision.distance import fit_hand_per_box

    present = {g: f"{g}.xml" for g in GESTURES if (cascades / f"{g}.xml").is_file()}
    jobs = [(g, k, i) for k, g in enumerate(GESTURES) if g in present for i in range(per_gesture)]
    jobs += [("other" if i % 10 < 7 else "none", 9, i) for i in range(negatives)]
    with multiprocessing.get_context("fork").Pool(max(1, workers)) as pool:
        frames = list(pool.imap(_render_calibration, jobs, chunksize=8))
    rec = Recognizer(VisionConfig(cascades_dir=cascades.resolve(), cascades=present))
    camera = CameraConfig()
    pos_scores: dict[str, list[float]] = {g: [] for g in GESTURES}
    neg_scores: dict[str, list[float]] = {g: [] for g in GESTURES}
    heights: dict[str, list[tuple[float, float]]] = {g: [] for g in GESTURES}
    n_free = 0
    frame_cands: list[tuple[str, tuple[int, int, int, int] | None, list[Any]]] = []
    for gesture, image, box, distance in frames:
        cands = rec.candidates(image)
        frame_cands.append((gesture, box, cands))
        if gesture in GESTURES and box is not None:
            for c in cands:
                if c.gesture == gesture and box_matches(c.box, box):
                    pos_scores[gesture].append(c.score)
            best = max(
                (c for c in cands if c.gesture == gesture and box_matches(c.box, box)),
                key=lambda c: c.score,
                default=None,
            )
            if best is not None:
                heights[gesture].append((best.box[3], distance))
        else:
            n_free += 1
            for g in GESTURES:
                top = max((c.score for c in cands if c.gesture == g), default=None)
                if top is not None:
                    neg_scores[g].append(top)
    out: dict[str, Any] = {"hand_per_box": {}, "score_thresholds": {}, "gesture_free_frames": n_free}
    if len(present) == len(GESTURES):
        out["score_thresholds_joint"] = tune_thresholds(frame_cands)
    for g in present:
        if heights[g]:
            hs, ds = zip(*heights[g], strict=True)
            out["hand_per_box"][g] = round(fit_hand_per_box(hs, ds, camera, 640, 360), 4)
        allowed = int(fp_per_1000 / len(GESTURES) * n_free / 1000.0)
        negs = sorted(neg_scores[g], reverse=True)
        thr = 0.0 if len(negs) <= allowed else negs[allowed] + 1e-4
        pos = sorted(pos_scores[g])
        if pos:  # never give up more than MAX_THRESHOLD_LOSS of the correct detections
            thr = min(thr, pos[int(MAX_THRESHOLD_LOSS * len(pos))])
        out["score_thresholds"][g] = round(thr, 4)
        kept = sum(s >= thr for s in pos_scores[g])
        out.setdefault("kept_positive_share", {})[g] = round(kept / max(1, len(pos_scores[g])), 3)
    return out


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="make_cascades", description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default="cascades", help="folder for the five XML files")
    parser.add_argument("--hands", default=None, help="hands-real folder (annotations.csv, images/)")
    parser.add_argument("--work", default="build/cascades-work", help="scratch folder (never in git)")
    parser.add_argument("--only", default="", help="comma-separated gestures to train (default: all)")
    parser.add_argument("--seed", type=int, default=20260613, help="seed of every random choice")
    parser.add_argument("--prepare-only", action="store_true", help="build the training sets and stop")
    parser.add_argument("--workers", type=int, default=2, help="processes/threads for rendering and training")
    parser.add_argument("--synth-negatives", type=int, default=240, help="gesture-free synthetic frames")
    parser.add_argument(
        "--stages", type=int, default=0, help="override every cascade's stage count (0 = keep)"
    )
    parser.add_argument(
        "--resume", action="store_true", help="reuse the work folder's material and continue saved stages"
    )
    parser.add_argument(
        "--calibrate-only", action="store_true", help="only fit distance and thresholds for --out"
    )
    args = parser.parse_args(argv)
    return run(args)


def run(args: argparse.Namespace) -> int:
    out = Path(args.out)
    if args.calibrate_only:
        print(
            json.dumps(calibrate(out, CALIBRATION_PER_GESTURE, CALIBRATION_NEGATIVES, args.workers), indent=1)
        )
        return 0
    work = Path(args.work)
    hands = Path(args.hands) if args.hands else None
    use_real = hands is not None and (hands / "annotations.csv").is_file()
    if not use_real:
        print(
            f"make_cascades: no real photographs at {hands}: training on synthetic data only", file=sys.stderr
        )
    gestures = [g for g in GESTURES if not args.only or g in args.only.split(",")]
    t0 = time.monotonic()
    summary: dict[str, Any] = {
        "seed": args.seed,
        "real": use_real,
        "holdout_sessions": list(HOLDOUT_SESSIONS),
    }
    if args.resume and (work / "summary.json").is_file():
        # The material is a pure function of the seed and the inputs: reuse it, and let the
        # trainer continue from the stages it saved (it trains exactly what a fresh run would).
        summary = json.loads((work / "summary.json").read_text(encoding="utf-8"))
        sets = {g: _read_lists(g, work, summary["sets"][g]) for g in gestures}
    else:
        if work.exists():
            shutil.rmtree(work)
        work.mkdir(parents=True)
        rng = np.random.default_rng(args.seed)
        real_pos: dict[str, list[Path]] = {}
        real_hands: dict[str, list[Path]] = {}
        real_bg: list[Path] = []
        if use_real and hands is not None:
            real_pos, real_hands, real_bg = real_material(hands, work, rng, copies=4)
        synth_counts = {g: (900 if not use_real or g == "little_finger" else 350) for g in GESTURES}
        if use_real and hands is not None:
            synth_counts["v_shape"] = 500
        synth_pos, synth_ctx, synth_bg = synth_material(
            work, synth_counts, args.synth_negatives, 3, args.workers
        )
        sets = build_sets(work, real_pos, real_hands, real_bg, synth_pos, synth_ctx, synth_bg)
        for gs in sets.values():
            _write_lists(gs, work / "lists" / gs.gesture)
        summary["prepare_s"] = round(time.monotonic() - t0, 1)
    summary.setdefault("sets", {}).update(
        {
            g: {
                "positives_real": s.real_positives,
                "positives_synthetic": s.synth_positives,
                "negative_images_real": s.real_negatives,
                "negative_images_synthetic": s.synth_negatives,
            }
            for g, s in sets.items()
        }
    )
    print(json.dumps(summary, indent=1))
    if args.prepare_only:
        (work / "summary.json").write_text(json.dumps(summary, indent=1), encoding="utf-8")
        return 0
    summary.setdefault("cascades", {})
    for g in gestures:
        params = PARAMS[g] if args.stages <= 0 else replace(PARAMS[g], stages=args.stages)
        seed = args.seed + GESTURES.index(g)
        summary["cascades"][g] = train_one(sets[g], work, out, params, seed, args.workers)
        (work / "summary.json").write_text(json.dumps(summary, indent=1), encoding="utf-8")
    summary["calibration"] = calibrate(out, CALIBRATION_PER_GESTURE, CALIBRATION_NEGATIVES, args.workers)
    (work / "summary.json").write_text(json.dumps(summary, indent=1), encoding="utf-8")
    print(json.dumps(summary["calibration"], indent=1))
    print(f"wrote {', '.join(str(out / (g + '.xml')) for g in gestures)}; summary in {work / 'summary.json'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
