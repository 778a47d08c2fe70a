"""``gesture-daemon train``: train an OpenCV-compatible Haar cascade from info.dat and bg.txt.

Owns: the command-line flags (opencv_traincascade's meaning for each) and turning them into
``TrainParams``. Must not: hold training logic (that is ``gesture_daemon.train.trainer``).
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path
from typing import Any

from gesture_daemon.errors import UserInputError
from gesture_daemon.logs import configure_logging


def register(sub: Any) -> None:
    p = sub.add_parser(
        "train",
        help="train a Haar cascade (opencv_traincascade-compatible output)",
        description=(
            "Train a HAAR cascade with Gentle AdaBoost, like opencv_traincascade. Finished stages are kept in "
            "OUT.stages/; rerunning the same command continues from them."
        ),
    )
    p.add_argument(
        "--info", action="append", required=True, metavar="INFO", help="info.dat of positives (repeatable)"
    )
    p.add_argument("--bg", required=True, metavar="BG", help="bg.txt listing background images")
    p.add_argument("--out", required=True, metavar="OUT", help="cascade XML to write, e.g. cascades/fist.xml")
    p.add_argument("--width", type=int, default=20, help="window width (-w), default 20")
    p.add_argument("--height", type=int, default=20, help="window height (-h), default 20")
    p.add_argument(
        "--num-pos", type=int, default=None, help="positives per stage (-numPos); default 90%% of usable"
    )
    p.add_argument("--num-neg", type=int, default=1000, help="negatives per stage (-numNeg), default 1000")
    p.add_argument("--stages", type=int, default=20, help="number of stages (-numStages), default 20")
    p.add_argument("--min-hit-rate", type=float, default=0.995, help="per stage (-minHitRate), default 0.995")
    p.add_argument(
        "--max-false-alarm", type=float, default=0.5, help="per stage (-maxFalseAlarmRate), default 0.5"
    )
    p.add_argument("--weight-trim", type=float, default=0.95, help="(-weightTrimRate), default 0.95")
    p.add_argument("--max-weak", type=int, default=100, help="trees per stage at most (-maxWeakCount), 100")
    p.add_argument("--max-depth", type=int, default=1, help="tree depth (-maxDepth), default 1 (stumps)")
    p.add_argument(
        "--mode", choices=("BASIC", "CORE", "ALL"), default="BASIC", help="Haar feature set (-mode)"
    )
    p.add_argument(
        "--acceptance-break",
        type=float,
        default=-1.0,
        help="stop when the negatives' acceptance ratio is at most this (-acceptanceRatioBreakValue); -1 = off",
    )
    p.add_argument("--seed", type=int, default=0, help="random seed (sampling, feature subsets), default 0")
    p.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="threads, default: all cores")
    p.add_argument(
        "--feature-fraction",
        type=float,
        default=0.1,
        help="share of the features each tree searches, drawn at random per tree (default 0.1; 1 searches "
        "them all like traincascade, about 10x slower)",
    )
    p.add_argument(
        "--max-neg-windows",
        type=int,
        default=50_000_000,
        help="windows scanned per stage at most while mining negatives, default 50,000,000",
    )
    p.add_argument("--log-level", default="info", choices=("debug", "info", "warning", "error"))
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from gesture_daemon.train.trainer import TrainParams, train_cascade

    for info in args.info:
        if not Path(info).is_file():
            raise UserInputError(f"{info}: no such info file")
    if not Path(args.bg).is_file():
        raise UserInputError(f"{args.bg}: no such background list")
    params = TrainParams(
        width=args.width,
        height=args.height,
        num_pos=args.num_pos,
        num_neg=args.num_neg,
        num_stages=args.stages,
        min_hit_rate=args.min_hit_rate,
        max_false_alarm=args.max_false_alarm,
        weight_trim=args.weight_trim,
        max_weak=args.max_weak,
        max_depth=args.max_depth,
        mode=args.mode,
        acceptance_break=args.acceptance_break,
        seed=args.seed,
        workers=args.workers,
        feature_fraction=args.feature_fraction,
        max_neg_windows=args.max_neg_windows,
    )
    params.validate()
    configure_logging(args.log_level, "auto", sys.stdout)
    result = train_cascade(args.info, args.bg, args.out, params, progress_stream=sys.stderr)
    print(
        f"wrote {args.out}: {len(result.cascade.stages)} stages, "
        f"{sum(len(s.weak) for s in result.cascade.stages)} weak classifiers (stopped: {result.stop_reason})",
        file=sys.stderr,
    )
    return 0
