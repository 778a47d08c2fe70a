"""Landmark sets for the gesture classifier: real photographs (and renders) read by the landmark model.

Owns: turning a labelled photograph folder (hands-real's ``annotations.csv``) or a synth dataset
(``manifest.csv`` with its ``pose`` column) into hands, one record per photograph and size: the
pose's name, its session, the hand size it was shown at, and the 21 points, world points, presence
and handedness the landmark backend gave; reading and writing those sets as JSON. Must not: train
or decide gestures (``train.gesture_trainer``, ``vision.landmarks.classifier``).

- One record per labelled hand: the hand the backend found whose landmarks' box matches the label's
  box (``train.evaluate.box_matches``), or no points when it found none there (a miss when scored).
- hands-real's ``one_finger`` is used twice: upright (pose ``one_finger``, none of the five) and
  turned 90 degrees counter-clockwise (pose ``one_finger_ccw``, which is ``go``).
- Sizes: ``full`` is the photograph at 0.75 on a 640x360 frame, a number N is the hand N px tall
  (``train.shrink``, backgrounds from the other sessions' photographs and the renderer's rooms).
"""

from __future__ import annotations

import csv
import json
import zlib
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from gesture_daemon.errors import UserInputError
from gesture_daemon.train.evaluate import Sample, Truth, as_box, box_matches
from gesture_daemon.train.shrink import photo_backgrounds, shrink_samples

POSE_GESTURE: dict[str, str] = {
    # hands-real
    "fist": "fist",
    "palm": "palm",
    "two_fingers": "v_shape",
    "one_finger_ccw": "go",
    "one_finger": "none",
    "three_fingers": "none",
    "four_fingers": "none",
    # renderer names and other sets' names
    "v_shape": "v_shape",
    "one_finger_left": "go",
    "go": "go",
    "little_finger": "little_finger",
}
"""The gesture each pose means; every pose not named here is none of the five."""


def gesture_of(pose: str) -> str:
    """The gesture a pose means (``none`` for every other pose)."""
    return POSE_GESTURE.get(pose, "none")


@dataclass(frozen=True)
class HandRecord:
    """One photograph's hand as the landmark backend read it (``points`` is None: no hand found)."""

    pose: str
    source: str
    session: str
    size: str
    file: str
    points: np.ndarray | None
    world: np.ndarray | None
    presence: float
    right_label: float

    @property
    def gesture(self) -> str:
        return gesture_of(self.pose)

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "pose": self.pose,
            "source": self.source,
            "session": self.session,
            "size": self.size,
            "file": self.file,
            "presence": round(self.presence, 4),
            "right_label": round(self.right_label, 4),
        }
        if self.points is not None and self.world is not None:
            out["points"] = [[round(float(v), 2) for v in p] for p in self.points]
            out["world"] = [[round(float(v), 4) for v in p] for p in self.world]
        return out

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> HandRecord:
        pts = d.get("points")
        world = d.get("world")
        return cls(
            pose=str(d["pose"]),
            source=str(d.get("source", "")),
            session=str(d.get("session", "")),
            size=str(d.get("size", "full")),
            file=str(d.get("file", "")),
            points=None if pts is None else np.asarray(pts, dtype=np.float64).reshape(21, 3),
            world=None if world is None else np.asarray(world, dtype=np.float64).reshape(21, 3),
            presence=float(d.get("presence", 0.0)),
            right_label=float(d.get("right_label", 0.0)),
        )


def write_records(path: Path, records: Sequence[HandRecord], note: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    body = {"source": note, "hands": [r.to_json() for r in records]}
    path.write_text(json.dumps(body, separators=(",", ":")) + "\n", encoding="utf-8")


def read_records(path: Path) -> list[HandRecord]:
    """A landmark set written by ``write_records``; a clear error for a file that is not one."""
    try:
        body = json.loads(path.read_text(encoding="utf-8"))
        return [HandRecord.from_json(d) for d in body["hands"]]
    except (OSError, ValueError, KeyError, TypeError) as err:
        raise UserInputError(f"{path}: not a landmark set ({err})") from None


def hands_real_samples(data_dir: Path) -> list[Sample]:
    """hands-real's photographs as samples whose truths name the raw poses (not gestures); a
    photograph with a ``one_finger`` is also used turned counter-clockwise, with that hand only."""
    from gesture_daemon.train.evaluate import transform_box

    path = data_dir / "annotations.csv"
    if not path.is_file():
        raise UserInputError(f"{data_dir}: no annotations.csv (a hands-real folder is expected)")
    rows: dict[str, list[dict[str, str]]] = {}
    with path.open(newline="", encoding="utf-8") as fh:
        for row in csv.DictReader(fh):
            rows.setdefault(row["file"], []).append(row)
    out = []
    for file, group in rows.items():
        session = group[0].get("session") or ""
        truths = tuple(Truth(r["label"], as_box([r["x"], r["y"], r["w"], r["h"]])) for r in group)
        out.append(Sample(data_dir / file, truths, session=session, source="real"))
        w, h = int(group[0]["width"]), int(group[0]["height"])
        turned = tuple(
            Truth("one_finger_ccw", transform_box(t.box, w, h, "ccw"))
            for t in truths
            if t.gesture == "one_finger"
        )
        if turned:
            out.append(Sample(data_dir / file, turned, session=session, transform="ccw", source="real"))
    return out


def _landmark_box(points: np.ndarray) -> tuple[int, int, int, int]:
    x0, y0 = float(points[:, 0].min()), float(points[:, 1].min())
    x1, y1 = float(points[:, 0].max()), float(points[:, 1].max())
    return (round(x0), round(y0), max(1, round(x1 - x0)), max(1, round(y1 - y0)))


def _record(pose: str, source: str, session: str, size: str, name: str, hand: Any) -> HandRecord:
    """The record of one labelled hand, from the backend's ``HandLandmarks`` on it (or None)."""
    if hand is None:
        return HandRecord(pose, source, session, size, name, None, None, 0.0, 0.0)
    return HandRecord(
        pose,
        source,
        session,
        size,
        name,
        np.asarray(hand.points, dtype=np.float64),
        np.asarray(hand.world, dtype=np.float64),
        float(hand.presence),
        float(hand.right_label),
    )


def read_samples(recognizer: Any, samples: Sequence[Sample], size: str, source: str) -> Iterator[HandRecord]:
    """Each sample through ``recognize_full``; per labelled box, the hand on it if the backend found one."""
    for s in samples:
        recognizer.recognize_full(s.load())
        hands = list(recognizer.last_hands)
        name = s.path.name + (f"@{s.transform}" if s.transform else "")
        for truth in s.objects:
            chosen = next((h for h in hands if box_matches(_landmark_box(h.points), truth.box)), None)
            yield _record(truth.gesture, source, s.session or "", size, name, chosen)


def extract_hands_real(
    recognizer: Any,
    data_dir: Path,
    sizes: Sequence[str],
    sessions: set[str],
    every: int = 1,
    no_backgrounds_from: set[str] = frozenset(),  # type: ignore[assignment]
) -> Iterator[HandRecord]:
    """hands-real's photographs of ``sessions`` at each size, through the landmark backend; the
    backgrounds come from the photographs of the other sessions except ``no_backgrounds_from``."""
    everything = hands_real_samples(data_dir)
    # a fixed shuffle (the file lists sessions one after the other): any first part of the output
    # already spans the sessions
    mine = sorted(
        (s for s in everything if (s.session or "") in sessions),
        key=lambda s: zlib.crc32(f"{s.path.name}{s.transform}".encode()),
    )
    chosen = mine[::every]
    photos = photo_backgrounds(everything, set(sessions) | set(no_backgrounds_from))
    for size in sizes:
        hand_px = None if size == "full" else int(size)
        shrunk = shrink_samples(chosen, hand_px, frame=(640, 360), photos=photos, seed=1)
        yield from read_samples(recognizer, shrunk, size, "hands-real")


def extract_renders(
    recognizer: Any,
    poses: Sequence[str],
    per_pose: int,
    seed: int,
    distances: tuple[float, float] = (0.6, 2.0),
) -> Iterator[HandRecord]:
    """``per_pose`` renders of each pose (a gesture or a ``synth.hand.OTHER_HAND_POSES`` name), well
    lit, clear and cluttered rooms in turn, at distances drawn in ``distances``, through the backend."""
    from gesture_daemon.config import GESTURES
    from gesture_daemon.synth.render import SceneSpec, render_scene

    rng = np.random.default_rng(seed)
    for pose in poses:
        for i in range(per_pose):
            spec = SceneSpec(
                gesture=pose if pose in GESTURES else "other",
                other=None if pose in GESTURES else pose,
                lighting="well_lit",
                background=("clear", "cluttered")[i % 2],
                distance_m=round(float(rng.uniform(*distances)), 3),
                seed=int(rng.integers(1 << 30)),
            )
            scene = render_scene(spec)
            box = scene.truth.box or scene.truth.subject_box
            if box is None:
                continue
            recognizer.recognize_full(scene.image)
            hands = list(recognizer.last_hands)
            chosen = next((h for h in hands if box_matches(_landmark_box(h.points), box)), None)
            yield _record(pose, "synth", "synth", "render", f"{pose}_{i:04d}", chosen)


def read_keypoint_csv(path: Path, poses: Sequence[str], source: str) -> list[HandRecord]:
    """A public 2-D keypoint set: rows of ``class index, x0, y0, ..., x20, y20`` (any position and
    scale, picture axes: y down), class ``k`` being pose ``poses[k]``. Only x and y are known: z is 0
    (the shape classifier reads x and y only; the rules' bends are then 2-D)."""
    records = []
    try:
        with path.open(newline="", encoding="utf-8-sig") as fh:
            for i, row in enumerate(csv.reader(fh)):
                if not row:
                    continue
                if len(row) != 43:
                    raise UserInputError(f"{path}: row {i + 1} has {len(row)} values, expected 43")
                k = int(row[0])
                if not 0 <= k < len(poses):
                    raise UserInputError(f"{path}: row {i + 1}: class {k} has no pose name")
                xy = np.asarray([float(v) for v in row[1:]], dtype=np.float64).reshape(21, 2)
                # to a hand about 200 px tall, so pixel-scale code sees a plausible hand
                pts = np.column_stack([xy * 100.0 + 300.0, np.zeros(21)])
                records.append(
                    HandRecord(
                        poses[k], source, source, "keypoints", f"row{i + 1}", pts, pts * 0.001, 1.0, 0.0
                    )
                )
    except (OSError, ValueError) as err:
        raise UserInputError(f"{path}: {err}") from None
    return records
