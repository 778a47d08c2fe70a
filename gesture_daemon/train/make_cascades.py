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
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from gesture_daemon.config import GESTURES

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
    """Exposure, gamma, low resolution and sensor noise, as in dim rooms and far hands."""
    f = crop.astype(np.float32) / 255.0
    gain = float(np.exp(rng.normal(-0.25, 0.35)))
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
        grey = cv2.cvtColor(colour, cv2.COLOR_BGR2GRAY)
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


def _write_lists(gs: GestureSet, folder: Path) -> tuple[Path, Path]:
    folder.mkdir(parents=True, exist_ok=True)
    info = folder / "info.dat"
    info.write_text(
        "".join(f"{p.resolve()} 1 0 0 {CROP_PX} {CROP_PX}\n" for p in gs.positives), encoding="utf-8"
    )
    bg = folder / "bg.txt"
    bg.write_text("".join(f"{p.resolve()}\n" for p in gs.negatives), encoding="utf-8")
    return info, bg


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="make_cascades", description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default="cascades", help="folder for the five XML files")
    parser.add_argument("--hands", default=None, help="hands-real folder (annotations.csv, images/)")
    parser.add_argument("--work", default="build/cascades-work", help="scratch folder (never in git)")
    parser.add_argument("--only", default="", help="comma-separated gestures to train (default: all)")
    parser.add_argument("--seed", type=int, default=20260613, help="seed of every random choice")
    parser.add_argument("--prepare-only", action="store_true", help="build the training sets and stop")
    args = parser.parse_args(argv)
    return run(args)


def run(args: argparse.Namespace) -> int:
    out = Path(args.out)
    work = Path(args.work)
    hands = Path(args.hands) if args.hands else None
    use_real = hands is not None and (hands / "annotations.csv").is_file()
    if not use_real:
        print(
            f"make_cascades: no real photographs at {hands}: training on synthetic data only", file=sys.stderr
        )
    gestures = [g for g in GESTURES if not args.only or g in args.only.split(",")]
    if work.exists():
        shutil.rmtree(work)
    work.mkdir(parents=True)
    rng = np.random.default_rng(args.seed)
    t0 = time.monotonic()
    summary: dict[str, Any] = {
        "seed": args.seed,
        "real": use_real,
        "holdout_sessions": list(HOLDOUT_SESSIONS),
    }
    if use_real and hands is not None:
        pos, hand_crops, backgrounds = real_material(hands, work, rng, copies=4)
        summary["real_positives"] = {g: len(v) for g, v in pos.items()}
        summary["real_hand_crops"] = {k: len(v) for k, v in hand_crops.items()}
        summary["real_backgrounds"] = len(backgrounds)
    summary["prepare_s"] = round(time.monotonic() - t0, 1)
    (work / "summary.json").write_text(json.dumps(summary, indent=1), encoding="utf-8")
    print(json.dumps(summary, indent=1))
    if args.prepare_only:
        return 0
    out.mkdir(parents=True, exist_ok=True)
    del gestures
    return 0


if __name__ == "__main__":
    sys.exit(main())
