"""Evaluation of the recognizer on labelled frames: the paper's Table 2 and more.

Owns: reading labelled datasets (a synth dataset with its manifest, a user's own info.dat/bg.txt
photographs, or a folder with ``annotations.csv`` like hands-real, with a label mapping), running a
recognizer frame by frame, and the figures: per-condition accuracy cells, false positives per 1,000
gesture-free frames, the confusion matrix including ``none``, precision and recall per gesture,
distance-estimate error and frames per second. Must not: draw or write reports (``train.report``)
or depend on the daemon.

Definitions (also in cascades/README.md)
- A frame is **correct** when the recognizer's single output has the truth gesture and its box
  matches a truth box of that gesture: IoU >= 0.3, or the output box's centre inside the truth box
  (cascade boxes are square, hand boxes are often tall, so IoU alone punishes a right answer).
  A gesture-free frame is correct when the output is None.
- The confusion matrix counts each frame once, under the truth gesture of its largest box (or
  ``none``); the predicted column is the output gesture when its box matches any labelled hand
  (or the frame is gesture-free), else ``none`` (a detection away from every hand, counted in
  ``mislocated``).
- Distance bands: ``lt3ft`` is a truth distance below 3 ft (0.9144 m), ``gt3ft`` at or beyond.
- Label mapping (``--labels a=b,...``): each source label maps to one of the five gestures or
  ``none``; ``label=gesture@ccw`` (or ``@cw``, ``@cw+mirror``) also turns the photograph by 90
  degrees first, boxes included. A label may be mapped twice (``one_finger=none,one_finger=go@ccw``)
  to use each photograph twice. hands-real's default is ``HANDS_REAL_LABELS``: its ``one_finger``
  points up, which is none of the five upright; turned 90 degrees counter-clockwise it points left,
  which is ``go``.
"""

from __future__ import annotations

import csv
import math
import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol

import cv2
import numpy as np

from gesture_daemon.config import GESTURES
from gesture_daemon.errors import UserInputError
from gesture_daemon.stats import percentile

Box = tuple[int, int, int, int]

LIGHTINGS: tuple[str, ...] = ("dim", "well")
BACKGROUNDS: tuple[str, ...] = ("cluttered", "clear")
DISTANCE_BANDS: tuple[str, ...] = ("lt3ft", "gt3ft")
THREE_FT_M = 0.9144
MATCH_IOU = 0.3
NONE = "none"
LABELS: tuple[str, ...] = (*GESTURES, NONE)

PAPER_MEAN: dict[str, float] = {"lt3ft": 0.90, "gt3ft": 0.71}
"""The paper's mean per-frame accuracy per distance band (it gives no per-cell figures)."""
PAPER_BEST_SCENE = 0.95

HANDS_REAL_LABELS = (
    "fist=fist,palm=palm,two_fingers=v_shape,one_finger=none,one_finger=go@ccw,"
    "three_fingers=none,four_fingers=none"
)
TRANSFORMS: tuple[str, ...] = ("", "ccw", "cw", "cw+mirror", "ccw+mirror", "mirror")


class DatasetError(UserInputError):
    """A dataset folder that cannot be read as any of the supported layouts."""


class RecognizerLike(Protocol):
    def recognize_full(self, frame: np.ndarray) -> Any: ...


@dataclass(frozen=True)
class Truth:
    """One labelled object in a frame; ``gesture`` is one of GESTURES or ``none``."""

    gesture: str
    box: Box


@dataclass(frozen=True)
class Sample:
    """One labelled frame."""

    path: Path
    objects: tuple[Truth, ...] = ()
    lighting: str | None = None
    background: str | None = None
    distance_m: float | None = None
    session: str | None = None
    transform: str = ""
    source: str = "synth"
    composite: Any = None
    """A ``train.shrink.Composite``: the photograph shrunk onto a drone-sized frame (else ``None``);
    its ``apply(photo)`` makes the frame (typed ``Any`` so this module need not import ``shrink``)."""
    pose: str | None = None
    """What the frame's largest hand shows, by its own name (``three_fingers``, ``thumbs_up``, ...)."""

    @property
    def gesture(self) -> str:
        """The truth gesture of the frame: that of its largest gesture box, or ``none``."""
        boxes = [t for t in self.objects if t.gesture != NONE]
        if not boxes:
            return NONE
        return max(boxes, key=lambda t: t.box[2] * t.box[3]).gesture

    @property
    def band(self) -> str | None:
        if self.distance_m is None:
            return None
        return "lt3ft" if self.distance_m < THREE_FT_M else "gt3ft"

    def load(self) -> np.ndarray:
        """The frame as BGR, with the sample's transform applied."""
        image = cv2.imread(str(self.path), cv2.IMREAD_COLOR)
        if image is None:
            raise DatasetError(f"cannot read image {self.path}")
        image = apply_transform(image, self.transform)
        if self.composite is not None:
            image = self.composite.apply(image)
        return image


def apply_transform(image: np.ndarray, transform: str) -> np.ndarray:
    """Turn (and mirror) an image; the box counterpart is ``transform_box``."""
    if not transform:
        return image
    out = image
    for step in transform.split("+"):
        if step == "ccw":
            out = cv2.rotate(out, cv2.ROTATE_90_COUNTERCLOCKWISE)
        elif step == "cw":
            out = cv2.rotate(out, cv2.ROTATE_90_CLOCKWISE)
        elif step == "mirror":
            out = cv2.flip(out, 1)
        else:
            raise DatasetError(f"unknown transform {step!r}")
    return out


def transform_box(box: Box, width: int, height: int, transform: str) -> Box:
    """The box of an image of ``width`` x ``height`` after ``transform``."""
    x, y, w, h = box
    for step in transform.split("+") if transform else []:
        if step == "ccw":  # (x, y) -> (y, W - x)
            x, y, w, h = y, width - (x + w), h, w
            width, height = height, width
        elif step == "cw":  # (x, y) -> (H - y, x)
            x, y, w, h = height - (y + h), x, h, w
            width, height = height, width
        elif step == "mirror":
            x = width - (x + w)
        else:
            raise DatasetError(f"unknown transform {step!r}")
    return (x, y, w, h)


# -- label mapping ------------------------------------------------------------------------------


@dataclass(frozen=True)
class LabelRule:
    source: str
    target: str
    transform: str = ""


def parse_labels(text: str | None) -> list[LabelRule]:
    """Parse ``a=b,c=d@ccw``; targets must be one of the five gestures or ``none``."""
    rules: list[LabelRule] = []
    if not text:
        return rules
    for part in text.split(","):
        part = part.strip()
        if not part:
            continue
        src, sep, dst = part.partition("=")
        if not sep or not src.strip() or not dst.strip():
            raise UserInputError(f"--labels: {part!r} is not source=target")
        target, _, transform = dst.strip().partition("@")
        if target not in LABELS:
            raise UserInputError(f"--labels: {target!r} is not one of {', '.join(LABELS)}")
        if transform not in TRANSFORMS:
            raise UserInputError(
                f"--labels: transform {transform!r} is not one of ccw, cw, cw+mirror, mirror"
            )
        rules.append(LabelRule(src.strip(), target, transform))
    return rules


# -- dataset readers ----------------------------------------------------------------------------


def load_dataset(data_dir: Path, labels: str | None = None) -> list[Sample]:
    """Read a labelled dataset folder in whichever supported layout it has."""
    if not data_dir.is_dir():
        raise DatasetError(f"{data_dir}: not a folder")
    if (data_dir / "annotations.csv").is_file():
        rules = parse_labels(labels) or parse_labels(HANDS_REAL_LABELS)
        return read_annotations_csv(data_dir, rules)
    if (data_dir / "manifest.csv").is_file():
        return read_synth_manifest(data_dir)
    if any((data_dir / g / "info.dat").is_file() for g in GESTURES) or (data_dir / "info.dat").is_file():
        return read_info_folders(data_dir, parse_labels(labels))
    raise DatasetError(
        f"{data_dir}: no annotations.csv, manifest.csv or info.dat found (see `gesture-daemon evaluate --help`)"
    )


def read_annotations_csv(data_dir: Path, rules: Sequence[LabelRule]) -> list[Sample]:
    """hands-real layout: ``file,width,height,label,x,y,w,h[,session]``, one row per box."""
    path = data_dir / "annotations.csv"
    rows: dict[str, list[dict[str, str]]] = {}
    try:
        with path.open(newline="", encoding="utf-8") as fh:
            reader = csv.DictReader(fh)
            need = {"file", "width", "height", "label", "x", "y", "w", "h"}
            if reader.fieldnames is None or not need <= set(reader.fieldnames):
                raise DatasetError(f"{path}: header must hold {','.join(sorted(need))}")
            for row in reader:
                rows.setdefault(row["file"], []).append(row)
    except (OSError, UnicodeDecodeError, csv.Error) as err:
        raise DatasetError(f"{path}: {err}") from None
    known = {r.source for r in rules}
    transforms = sorted({r.transform for r in rules})
    samples: list[Sample] = []
    for file, group in rows.items():
        try:
            width, height = int(group[0]["width"]), int(group[0]["height"])
            raw = [(g["label"], (int(g["x"]), int(g["y"]), int(g["w"]), int(g["h"]))) for g in group]
        except (ValueError, KeyError) as err:
            raise DatasetError(f"{path}: bad row for {file} ({err})") from None
        session = group[0].get("session") or None
        labels_here = {lab for lab, _ in raw}
        if not labels_here & known:
            continue
        for transform in transforms:
            # An image is used under a transform only if one of its labels asks for it.
            if not any(r.transform == transform and r.source in labels_here for r in rules):
                continue
            objects = []
            for lab, box in raw:
                target = _target(rules, lab, transform)
                if target is None:
                    continue
                objects.append(Truth(target, transform_box(box, width, height, transform)))
            largest = max(raw, key=lambda lb: lb[1][2] * lb[1][3])[0]
            pose = largest + (f"@{transform}" if transform else "")
            samples.append(
                Sample(
                    data_dir / file,
                    tuple(objects),
                    session=session,
                    transform=transform,
                    source="real",
                    pose=pose,
                )
            )
    if not samples:
        raise DatasetError(f"{path}: no rows match the label mapping")
    return samples


def _target(rules: Sequence[LabelRule], label: str, transform: str) -> str | None:
    for r in rules:
        if r.source == label and r.transform == transform:
            return r.target
    # Under a transform, labels without their own rule for it are still objects in the frame:
    # other hands are none of the five once turned.
    if transform and any(r.source == label for r in rules):
        return NONE
    return None


def read_info_folders(data_dir: Path, rules: Sequence[LabelRule]) -> list[Sample]:
    """A user's photographs: ``DIR/<gesture>/info.dat`` (or ``DIR/info.dat`` named by --labels) and
    gesture-free photographs listed in ``DIR/negatives/bg.txt`` or ``DIR/bg.txt``."""
    from gesture_daemon.synth.dataset import read_bg_txt, read_info_dat

    samples: list[Sample] = []
    parts: list[tuple[str, Path]] = [
        (g, data_dir / g) for g in GESTURES if (data_dir / g / "info.dat").is_file()
    ]
    if (data_dir / "info.dat").is_file():
        mapped = {r.source: r.target for r in rules}
        gesture = mapped.get(data_dir.name, mapped.get("info", data_dir.name))
        if gesture not in LABELS:
            raise DatasetError(
                f"{data_dir}/info.dat: which gesture is it? name the folder after one or pass --labels info=GESTURE"
            )
        parts.append((gesture, data_dir))
    for gesture, folder in parts:
        for entry in read_info_dat(folder / "info.dat"):
            objects = tuple(Truth(gesture, as_box(b)) for b in entry.boxes)
            samples.append(Sample(entry.resolved, objects, source="user"))
    for bg in (data_dir / "negatives" / "bg.txt", data_dir / "bg.txt"):
        if bg.is_file():
            samples.extend(Sample(p, (), source="user") for p in read_bg_txt(bg))
    return samples


def read_synth_manifest(data_dir: Path) -> list[Sample]:
    """A synth dataset (``gesture-daemon synth``): manifest.csv holds each frame's conditions and truth."""
    from gesture_daemon.synth.dataset import read_manifest

    path = data_dir / "manifest.csv"
    samples = []
    for i, row in enumerate(read_manifest(path)):
        try:
            samples.append(_synth_sample(data_dir, row))
        except (KeyError, TypeError, ValueError) as err:
            raise DatasetError(f"{path}: row {i + 2}: {err}") from None
    return samples


_LIGHTING = {"well_lit": "well", "well": "well", "dim": "dim"}


def _synth_sample(data_dir: Path, row: dict[str, str]) -> Sample:
    gesture = row.get("gesture") or NONE
    if gesture not in GESTURES:
        gesture = NONE  # "other" poses and empty scenes are gesture-free frames
    objects: tuple[Truth, ...] = ()
    if gesture != NONE and row.get("box_w"):
        box = as_box([row["box_x"], row["box_y"], row["box_w"], row["box_h"]])
        objects = (Truth(gesture, box),)
    lighting = row.get("lighting") or None
    if lighting is not None and lighting not in _LIGHTING:
        raise ValueError(f"unknown lighting {lighting!r}")
    distance = row.get("distance_m")
    return Sample(
        data_dir / row["path"],
        objects,
        lighting=None if lighting is None else _LIGHTING[lighting],
        background=row.get("background") or None,
        distance_m=float(distance) if distance else None,
        session=None,
        source="synth",
        pose=row.get("pose") or None,
    )


# -- matching and the figures -------------------------------------------------------------------


def as_box(values: Sequence[Any]) -> Box:
    """Four numbers as an integer (x, y, w, h) box."""
    if len(values) != 4:
        raise ValueError(f"a box needs 4 numbers, got {len(values)}")
    return (int(values[0]), int(values[1]), int(values[2]), int(values[3]))


def box_iou(a: Box, b: Box) -> float:
    ax, ay, aw, ah = a
    bx, by, bw, bh = b
    ix = max(0, min(ax + aw, bx + bw) - max(ax, bx))
    iy = max(0, min(ay + ah, by + bh) - max(ay, by))
    inter = ix * iy
    union = aw * ah + bw * bh - inter
    return inter / union if union > 0 else 0.0


def box_matches(pred: Box, truth: Box) -> bool:
    """IoU >= 0.3, or the predicted box's centre inside the truth box."""
    cx, cy = pred[0] + pred[2] / 2.0, pred[1] + pred[3] / 2.0
    inside = truth[0] <= cx <= truth[0] + truth[2] and truth[1] <= cy <= truth[1] + truth[3]
    return inside or box_iou(pred, truth) >= MATCH_IOU


@dataclass(frozen=True)
class FrameResult:
    sample: Sample
    predicted: str
    located: bool
    correct: bool
    seconds: float
    box: Box | None = None
    score: float | None = None
    distance_m: float | None = None
    output: str | None = None


def judge(sample: Sample, detection: Any, seconds: float) -> FrameResult:
    """Score one frame's output against its truth (see the module docstring)."""
    if detection is None:
        return FrameResult(sample, NONE, False, sample.gesture == NONE, seconds)
    box = as_box(detection.box)
    correct = any(t.gesture == detection.gesture and box_matches(box, t.box) for t in sample.objects)
    on_a_hand = any(box_matches(box, t.box) for t in sample.objects)
    predicted = detection.gesture if on_a_hand or sample.gesture == NONE else NONE
    return FrameResult(
        sample,
        predicted,
        on_a_hand,
        correct,
        seconds,
        box,
        float(detection.score),
        float(detection.distance_m),
        str(detection.gesture),
    )


@dataclass
class Evaluation:
    """Every figure of one evaluation run; ``to_json`` gives the documented keys."""

    results: list[FrameResult]
    dataset: str = ""
    cascades: dict[str, Any] = field(default_factory=dict)

    @property
    def gesture_results(self) -> list[FrameResult]:
        return [r for r in self.results if r.sample.gesture != NONE]

    @property
    def free_results(self) -> list[FrameResult]:
        return [r for r in self.results if r.sample.gesture == NONE]

    def cells(self) -> list[dict[str, Any]]:
        """Table 2: accuracy per gesture x lighting x background x distance band (conditions known)."""
        out = []
        for g in GESTURES:
            for light in LIGHTINGS:
                for bg in BACKGROUNDS:
                    for band in DISTANCE_BANDS:
                        rs = [
                            r
                            for r in self.gesture_results
                            if r.sample.gesture == g
                            and r.sample.lighting == light
                            and r.sample.background == bg
                            and r.sample.band == band
                        ]
                        out.append(
                            {
                                "gesture": g,
                                "lighting": light,
                                "background": bg,
                                "distance": band,
                                "accuracy": (sum(r.correct for r in rs) / len(rs)) if rs else None,
                                "n": len(rs),
                                "paper": PAPER_MEAN[band],
                            }
                        )
        return out

    def band_means(self) -> dict[str, float | None]:
        """Mean per-frame accuracy per distance band over all gesture frames with conditions."""
        out: dict[str, float | None] = {}
        for band in DISTANCE_BANDS:
            rs = [r for r in self.gesture_results if r.sample.band == band]
            out[band] = sum(r.correct for r in rs) / len(rs) if rs else None
        return out

    def false_positives_per_1000(self) -> dict[str, Any]:
        """Detections per 1,000 gesture-free frames: overall and per lighting x background."""
        free = self.free_results
        out: dict[str, Any] = {"all": _fp_rate(free), "n": len(free), "conditions": []}
        for light in LIGHTINGS:
            for bg in BACKGROUNDS:
                rs = [r for r in free if r.sample.lighting == light and r.sample.background == bg]
                if rs:
                    out["conditions"].append(
                        {"lighting": light, "background": bg, "per_1000": _fp_rate(rs), "n": len(rs)}
                    )
        return out

    def confusion(self) -> dict[str, Any]:
        """Rows = truth, columns = predicted, both over the five gestures and ``none``."""
        index = {lab: i for i, lab in enumerate(LABELS)}
        m = [[0] * len(LABELS) for _ in LABELS]
        mislocated = 0
        for r in self.results:
            m[index[r.sample.gesture]][index[r.predicted]] += 1
            if r.sample.gesture != NONE and r.box is not None and not r.located:
                mislocated += 1
        return {"labels": list(LABELS), "matrix": m, "mislocated": mislocated}

    def other_poses(self) -> dict[str, dict[str, Any]]:
        """Per pose shown on gesture-free frames (three fingers, thumbs up, ...): frames, and how many
        were read as each gesture; ``false_rate`` is the share read as any gesture."""
        out: dict[str, dict[str, Any]] = {}
        for r in self.free_results:
            if not r.sample.pose:
                continue
            row = out.setdefault(r.sample.pose, {"n": 0, "read_as": dict.fromkeys(LABELS, 0)})
            row["n"] += 1
            row["read_as"][r.predicted] += 1
        for row in out.values():
            row["false_rate"] = round(1.0 - row["read_as"][NONE] / row["n"], 4)
        return dict(sorted(out.items()))

    def per_gesture(self) -> dict[str, dict[str, Any]]:
        """Precision, recall and accuracy per gesture (a wrong-place detection costs precision)."""
        out = {}
        for g in GESTURES:
            truth = [r for r in self.results if r.sample.gesture == g]
            tp = sum(r.correct for r in truth)
            fired = sum(1 for r in self.results if r.output == g)
            out[g] = {
                "n": len(truth),
                "true_positives": tp,
                "detections": fired,
                "recall": tp / len(truth) if truth else None,
                "precision": tp / fired if fired else None,
            }
        return out

    def distance_error(self) -> dict[str, Any]:
        """Relative distance error |est - true| / true over correct frames with a known distance."""
        errs, signed = [], []
        for r in self.results:
            d = r.sample.distance_m
            if r.correct and d and r.distance_m is not None and math.isfinite(r.distance_m):
                errs.append(abs(r.distance_m - d) / d)
                signed.append((r.distance_m - d) / d)
        return {
            "n": len(errs),
            "median_rel": percentile(errs, 50),
            "p90_rel": percentile(errs, 90),
            "median_signed_rel": percentile(signed, 50),
        }

    def fps(self) -> dict[str, Any]:
        secs = [r.seconds for r in self.results]
        total = sum(secs)
        return {
            "frames": len(secs),
            "fps": len(secs) / total if total > 0 else None,
            "p50_ms": None if not secs else 1000 * (percentile(secs, 50) or 0.0),
            "p95_ms": None if not secs else 1000 * (percentile(secs, 95) or 0.0),
        }

    def per_session(self) -> dict[str, dict[str, Any]]:
        """Accuracy per recording session and gesture (real photographs)."""
        out: dict[str, dict[str, Any]] = {}
        for r in self.gesture_results:
            if r.sample.session is None:
                continue
            cell = out.setdefault(r.sample.session, {}).setdefault(r.sample.gesture, [0, 0])
            cell[0] += int(r.correct)
            cell[1] += 1
        return {
            s: {g: {"accuracy": c / n, "n": n} for g, (c, n) in sorted(d.items())}
            for s, d in sorted(out.items())
        }

    def to_json(self) -> dict[str, Any]:
        return {
            "dataset": self.dataset,
            "frames": len(self.results),
            "gesture_frames": len(self.gesture_results),
            "gesture_free_frames": len(self.free_results),
            "match_rule": f"same gesture and (IoU >= {MATCH_IOU} or predicted centre inside the truth box)",
            "cells": self.cells(),
            "band_means": self.band_means(),
            "paper": {"mean": PAPER_MEAN, "best_scene": PAPER_BEST_SCENE, "per_cell": None},
            "false_positives_per_1000": self.false_positives_per_1000(),
            "confusion": self.confusion(),
            "other_poses": self.other_poses(),
            "per_gesture": self.per_gesture(),
            "per_session": self.per_session(),
            "distance_error": self.distance_error(),
            "fps": self.fps(),
            "cascades": self.cascades,
        }


def _fp_rate(rs: Sequence[FrameResult]) -> float | None:
    if not rs:
        return None
    return 1000.0 * sum(1 for r in rs if r.box is not None) / len(rs)


def evaluate(
    recognizer: RecognizerLike,
    samples: Iterable[Sample],
    *,
    dataset: str = "",
    progress: Callable[[int], None] | None = None,
) -> Evaluation:
    """Run the recognizer's whole-frame search on each frame independently (no tracking)."""
    results = []
    for i, sample in enumerate(samples):
        image = sample.load()
        t0 = time.perf_counter()
        detection = recognizer.recognize_full(image)
        seconds = time.perf_counter() - t0
        results.append(judge(sample, detection, seconds))
        if progress is not None:
            progress(i + 1)
    return Evaluation(results, dataset=dataset)
