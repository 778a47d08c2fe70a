"""``gesture-daemon detect IMAGE... [--json] [--draw DIR] [--config FILE]``.

Owns: running the recognizer on image files and printing (or drawing) what it saw. Must not: hold
recognition logic (``vision.cascades`` and ``vision.landmarks``) or touch the drone.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from gesture_daemon.config import Settings, load_settings
from gesture_daemon.errors import UserInputError
from gesture_daemon.vision.backends import BACKENDS, make_recognizer
from gesture_daemon.vision.detection import Detection
from gesture_daemon.vision.overlay import draw_detection


def register(sub: Any) -> None:
    p = sub.add_parser("detect", help="recognize the gesture in image files")
    p.add_argument("images", nargs="+", metavar="IMAGE", help="image files (JPEG, PNG, ...)")
    p.add_argument("--json", action="store_true", help="print one JSON object per image")
    p.add_argument("--draw", metavar="DIR", help="write annotated copies of the images into DIR")
    p.add_argument("--config", metavar="FILE", help="config file (default: built-in settings)")
    p.add_argument(
        "--backend",
        choices=BACKENDS,
        default=None,
        help="recognizer backend (default: vision.backend of the config)",
    )
    p.set_defaults(func=run)


def settings_and_base(config: str | None) -> tuple[Settings, Path | None]:
    """Settings from ``--config`` (or the defaults) and the folder relative paths start from."""
    if config is None:
        return Settings(), None
    return load_settings(config), Path(config).resolve().parent


def read_image(path: Path) -> np.ndarray:
    """A BGR image, or a ``UserInputError`` naming the file."""
    if not path.is_file():
        raise UserInputError(f"{path}: no such image file")
    image = cv2.imread(str(path), cv2.IMREAD_COLOR)
    if image is None:
        raise UserInputError(f"{path}: not a readable image")
    return image


def detection_record(path: Path, d: Detection | None) -> dict[str, Any]:
    if d is None:
        return {"image": str(path), "gesture": None}
    return {
        "image": str(path),
        "gesture": d.gesture,
        "box": list(d.box),
        "score": d.score,
        "distance_m": round(d.distance_m, 3) if math.isfinite(d.distance_m) else None,
        "neighbors": d.neighbors,
        "bearing_deg": d.bearing_deg,
        "backend": d.backend,
        "handedness": d.handedness,
        "presence": d.presence,
        "landmarks": [list(p) for p in d.landmarks] if d.landmarks is not None else None,
    }


def run(args: argparse.Namespace) -> int:
    settings, base = settings_and_base(args.config)
    paths = [Path(p) for p in args.images]
    images = [read_image(p) for p in paths]  # every file checked before any output
    recognizer = make_recognizer(settings.vision, base, args.backend)
    draw_dir = Path(args.draw) if args.draw else None
    if draw_dir is not None:
        try:
            draw_dir.mkdir(parents=True, exist_ok=True)
        except OSError as err:
            raise UserInputError(f"--draw {draw_dir}: cannot create folder ({err.strerror})") from None
    for path, image in zip(paths, images):
        d = recognizer.recognize_full(image)  # a still image: every level, no tracking
        rec = detection_record(path, d)
        if args.json:
            print(json.dumps(rec))
        elif d is None:
            print(f"{path}: none")
        else:
            print(
                f"{path}: {d.gesture} box={d.box[0]},{d.box[1]},{d.box[2]},{d.box[3]} "
                f"score={d.score:.3f} distance={d.distance_m:.2f}m bearing={d.bearing_deg:+.1f}deg backend={d.backend}"
            )
        if draw_dir is not None:
            out = draw_dir / (path.stem + ".png")
            if not cv2.imwrite(str(out), draw_detection(image, d)):
                raise UserInputError(f"--draw: cannot write {out}")
    sys.stdout.flush()
    return 0
