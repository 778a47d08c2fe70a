"""``gesture-daemon evaluate --data DIR [--json FILE] [--report DIR] [--labels a=b,...] [--config FILE]``.

Owns: the command line around ``train.evaluate``, ``train.report`` and ``train.report_page``: reading the dataset,
running the recognizer, printing Table 2 and the other figures, writing JSON and the report.
Must not: hold evaluation logic.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

from gesture_daemon.commands.detect import settings_and_base
from gesture_daemon.errors import UserInputError
from gesture_daemon.train.evaluate import Sample, evaluate, load_dataset
from gesture_daemon.train.report import summary_text, write_report
from gesture_daemon.train.report_page import write_report_page
from gesture_daemon.train.shrink import held_out, parse_frame, photo_backgrounds, shrink_samples
from gesture_daemon.vision.backends import BACKENDS, make_recognizer


def register(sub: Any) -> None:
    p = sub.add_parser(
        "evaluate",
        help="measure the recognizer on a labelled dataset (the paper's Table 2 and more)",
        description=(
            "DIR is a synth dataset (manifest.jsonl), a folder with annotations.csv "
            "(file,width,height,label,x,y,w,h[,session], like hands-real), or photographs with "
            "info.dat/bg.txt (DIR/<gesture>/info.dat, or DIR/info.dat with --labels info=GESTURE)."
        ),
    )
    p.add_argument("--data", required=True, metavar="DIR", help="the labelled dataset folder")
    p.add_argument("--json", metavar="FILE", help="write every figure as JSON to FILE")
    p.add_argument(
        "--report",
        metavar="DIR",
        help="write report.md, table2.png, confusion.png and report.html (recall against hand size, "
        "the confusion table, tiles of misses and false gestures) into DIR",
    )
    p.add_argument(
        "--labels",
        metavar="A=B,...",
        help="map dataset labels to gestures or none; label=gesture@ccw turns the photo 90 degrees first "
        "(hands-real default: fist=fist,palm=palm,two_fingers=v_shape,one_finger=none,one_finger=go@ccw,"
        "three_fingers=none,four_fingers=none)",
    )
    p.add_argument("--config", metavar="FILE", help="config file (default: built-in settings)")
    p.add_argument(
        "--backend",
        choices=BACKENDS,
        default=None,
        help="recognizer backend (default: vision.backend of the config)",
    )
    p.add_argument(
        "--sessions", metavar="S,...", help="only these recording sessions (annotations.csv's session column)"
    )
    p.add_argument(
        "--hand-px",
        metavar="N|full",
        help="shrink each photograph onto a drone-sized frame so its hand is N px tall (full: scaled 0.75), "
        "over rooms and other sessions' photographs with their hands painted out, through JPEG 75",
    )
    p.add_argument(
        "--frame", metavar="WxH", default="640x360", help="frame size for --hand-px (default 640x360)"
    )
    p.add_argument("--seed", type=int, default=1, help="seed of the --hand-px placement and backgrounds")
    p.set_defaults(func=run)


def _select(samples: list[Sample], args: argparse.Namespace) -> list[Sample]:
    everything = samples
    if args.sessions:
        wanted = [s.strip() for s in args.sessions.split(",") if s.strip()]
        samples = held_out(samples, wanted)
        if not samples:
            raise UserInputError(f"--sessions {args.sessions}: no samples from those sessions")
    if args.hand_px:
        try:
            hand_px = None if args.hand_px == "full" else int(args.hand_px)
            frame = parse_frame(args.frame)
        except ValueError:
            raise UserInputError(
                f"--hand-px {args.hand_px} --frame {args.frame}: expected N|full and WxH"
            ) from None
        if hand_px is not None and not 8 <= hand_px <= frame[1]:
            raise UserInputError(f"--hand-px {hand_px}: expected 8..{frame[1]} (the frame's height)")
        used = {s.session or "" for s in samples}
        samples = shrink_samples(
            samples, hand_px, frame=frame, photos=photo_backgrounds(everything, used), seed=args.seed
        )
    return samples


def run(args: argparse.Namespace) -> int:
    settings, base = settings_and_base(args.config)
    data = Path(args.data)
    samples = load_dataset(data, args.labels)
    samples = _select(samples, args)
    backend = args.backend or settings.vision.backend
    recognizer = make_recognizer(settings.vision, base, backend)
    result = evaluate(recognizer, samples, dataset=str(data))
    infos = getattr(recognizer, "cascade_infos", None)
    if infos is not None:
        result.cascades = {
            g: {"stages": i.stages, "weak_classifiers": i.weak_classifiers} for g, i in infos.items()
        }
    out = result.to_json()
    print(summary_text(out))
    if args.json:
        path = Path(args.json)
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(json.dumps(out, indent=1), encoding="utf-8")
        except OSError as err:
            raise UserInputError(f"--json {path}: cannot write ({err.strerror})") from None
    if args.report:
        try:
            written = write_report(out, Path(args.report))
            written["page"] = write_report_page(result, Path(args.report))
        except OSError as err:
            raise UserInputError(f"--report {args.report}: cannot write ({err})") from None
        print("report: " + ", ".join(str(p) for p in written.values()))
    return 0
