"""``gesture-daemon fetch-models``: put the landmark backend's model files in place, checked.

Owns: the command line of ``vision.landmarks.models.fetch_models``. Must not: run a model.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from gesture_daemon.vision.landmarks.models import (
    MEDIAPIPE_WHEEL,
    MODEL_FILES,
    default_models_dir,
    fetch_models,
)


def register(sub: Any) -> None:
    p = sub.add_parser(
        "fetch-models",
        help=f"fetch MediaPipe's hand models (Apache-2.0) from the pinned {MEDIAPIPE_WHEEL} wheel, checked by SHA-256",
    )
    p.add_argument(
        "--dir",
        metavar="DIR",
        help="target folder (default: $GESTURE_DAEMON_MODELS or ~/.cache/gesture-daemon/models)",
    )
    p.add_argument(
        "--wheel", metavar="FILE", help="take the files from this local mediapipe wheel instead of pip"
    )
    p.add_argument(
        "--force", action="store_true", help="fetch again even if the files are present and intact"
    )
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    folder = Path(args.dir) if args.dir else default_models_dir()
    written = fetch_models(folder, force=args.force, wheel=Path(args.wheel) if args.wheel else None)
    if written:
        print(f"{folder}: wrote {', '.join(written)}")
    else:
        print(f"{folder}: all {len(MODEL_FILES)} model files present and intact")
    return 0
