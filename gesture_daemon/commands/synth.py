"""``gesture-daemon synth --out DIR`` writes a synthetic training dataset; ``--preview FILE.png`` a contact sheet.

Either or both: ``synth --preview sheet.png`` alone only draws the renderer's conditions.

Owns: the command-line options of the dataset writer and turning them into a plan. Must not: hold
rendering or file-format logic (that is ``gesture_daemon.synth``).
"""

from __future__ import annotations

import argparse
import re
import sys
import time
from pathlib import Path
from typing import Any

from gesture_daemon.config import GESTURES
from gesture_daemon.errors import UserInputError
from gesture_daemon.logs import get_logger


def register(sub: Any) -> None:
    p = sub.add_parser(
        "synth",
        help="render a synthetic dataset of the five gestures (info.dat, bg.txt, manifest.csv)",
        description=(
            "Render DIR/<gesture>/info.dat + img/ for each gesture, DIR/negatives/bg.txt + img/ "
            "(other hand poses, distractors, empty scenes) and DIR/manifest.csv with the full truth. "
            "Defaults follow the paper's Table 1: 1,390-1,570 positives per gesture and 900 negatives."
        ),
    )
    p.add_argument(
        "--out", type=Path, default=None, help="output folder for the dataset (needed unless only --preview)"
    )
    p.add_argument(
        "--per-gesture",
        type=int,
        default=None,
        metavar="N",
        help="positives per gesture (default: the paper's counts, 1,390-1,570 each)",
    )
    p.add_argument("--negatives", type=int, default=None, metavar="M", help="negative images (default 900)")
    p.add_argument(
        "--conditions",
        default="all",
        help="'all' or a comma-separated list such as dim-cluttered-far,well_lit-clear-near",
    )
    p.add_argument("--size", default="640x360", help="image size WIDTHxHEIGHT (default 640x360)")
    p.add_argument("--seed", type=int, default=0, help="dataset seed (same seed, same images)")
    p.add_argument(
        "--workers", type=int, default=0, metavar="K", help="worker processes (default: all cores)"
    )
    p.add_argument("--format", choices=("jpg", "png"), default="jpg", help="image file format (default jpg)")
    p.add_argument("--jpeg-quality", type=int, default=95, help="JPEG quality 50..100 (default 95)")
    p.add_argument(
        "--preview",
        type=Path,
        default=None,
        metavar="FILE.png",
        help="write a contact sheet of the renderer's conditions (alone, or besides --out)",
    )
    p.add_argument(
        "--force",
        action="store_true",
        help="write into a folder that already holds a dataset (older images not in the new lists stay on disk)",
    )
    p.set_defaults(func=run)


def parse_size(text: str) -> tuple[int, int]:
    """``640x360`` → (640, 360); even sizes from 32 to 4096."""
    m = re.fullmatch(r"\s*(\d+)\s*[xX]\s*(\d+)\s*", text)
    if not m:
        raise UserInputError(f"--size must look like 640x360, got {text!r}")
    w, h = int(m.group(1)), int(m.group(2))
    if not (32 <= w <= 4096 and 32 <= h <= 4096) or w % 2 or h % 2:
        raise UserInputError(f"--size must be even and within 32..4096 pixels, got {w}x{h}")
    return w, h


def run(args: argparse.Namespace) -> int:
    from gesture_daemon.synth.dataset import (
        DEFAULT_NEGATIVES,
        DEFAULT_POSITIVES,
        MANIFEST_NAME,
        Progress,
        parse_conditions,
        plan_dataset,
        write_dataset,
    )

    size = parse_size(args.size)
    conditions = parse_conditions(args.conditions)
    if args.per_gesture is not None and args.per_gesture < 0:
        raise UserInputError("--per-gesture must not be negative")
    if args.negatives is not None and args.negatives < 0:
        raise UserInputError("--negatives must not be negative")
    if not 50 <= args.jpeg_quality <= 100:
        raise UserInputError("--jpeg-quality must be within 50..100")
    if args.workers < 0:
        raise UserInputError("--workers must not be negative")
    if args.out is None and args.preview is None:
        raise UserInputError("give --out DIR (a dataset), --preview FILE.png (a contact sheet), or both")
    if args.out is None:
        _write_preview(args, size, conditions)
        return 0
    positives = (
        dict(DEFAULT_POSITIVES) if args.per_gesture is None else dict.fromkeys(GESTURES, args.per_gesture)
    )
    negatives = DEFAULT_NEGATIVES if args.negatives is None else args.negatives
    out: Path = args.out
    if (out / MANIFEST_NAME).exists() and not args.force:
        raise UserInputError(f"{out} already holds a dataset ({MANIFEST_NAME}); use --force to overwrite it")
    jobs = plan_dataset(positives, negatives, conditions, size, args.seed, image_ext=args.format)
    bar = Progress(len(jobs), sys.stderr)
    t0 = time.monotonic()
    summary = write_dataset(
        out, jobs, workers=args.workers, jpeg_quality=args.jpeg_quality, progress=bar.update
    )
    elapsed = time.monotonic() - t0
    print(
        f"wrote {sum(summary.positives.values())} positives "
        f"({', '.join(f'{g} {n}' for g, n in summary.positives.items())}) and {summary.negatives} negatives "
        f"to {out} in {elapsed:.1f} s"
    )
    if args.preview is not None:
        _write_preview(args, size, conditions)
    return 0


def _write_preview(args: argparse.Namespace, size: tuple[int, int], conditions: Any) -> None:
    from gesture_daemon.synth.preview import write_contact_sheet

    write_contact_sheet(args.preview, seed=args.seed, size=size, conditions=conditions)
    get_logger("synth").info("synth_preview_written", path=str(args.preview))
    print(f"contact sheet: {args.preview}")
