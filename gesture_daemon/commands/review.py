"""``gesture-daemon review FLIGHT [--out FILE.html]``: a recorded flight as one offline page of plots.

Owns: the subcommand's arguments and printing where the page went and what the folder lacked.
Must not: hold review logic (``gesture_daemon.review``).
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path
from typing import Any


def register(sub: Any) -> None:
    p = sub.add_parser("review", help="a recorded flight as one self-contained HTML page of plots")
    p.add_argument("flight", type=Path, metavar="FLIGHT", help="a flight folder written by the recorder")
    p.add_argument(
        "--out",
        type=Path,
        default=None,
        metavar="FILE.html",
        help="where to write (default FLIGHT/review.html)",
    )
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from gesture_daemon.recorder.layout import REVIEW
    from gesture_daemon.review.page import write_review

    started = time.monotonic()
    out = args.out if args.out is not None else args.flight / REVIEW
    write_review(args.flight, out)
    size_kb = out.stat().st_size / 1024
    print(f"review: {out} ({size_kb:.0f} kB, {time.monotonic() - started:.1f} s)")
    return 0
