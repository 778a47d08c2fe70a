"""``gesture-daemon train-gestures``: the landmark sets, the shape classifier and its scores.

Owns: the command-line flags of three steps: ``extract`` (photographs or renders through the
landmark backend into a landmark set), ``fit`` (the shape classifier from landmark sets) and
``score`` (recall per gesture and false gestures per other pose of the rules, the classifier and
both, on landmark sets). Must not: hold the logic (``train.gesture_data``, ``train.gesture_trainer``,
``train.gesture_score``).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from gesture_daemon.errors import UserInputError

HANDS_REAL_HOLDOUT = ("1528664299.56", "16", "26", "96")
"""hands-real's sessions the rules and the classifier are never tuned on (as in the benchmarks)."""


def register(sub: Any) -> None:
    p = sub.add_parser(
        "train-gestures",
        help="landmark sets, the shape classifier and its scores",
        description=(
            "extract: photographs (hands-real) or renders through the landmark backend into a landmark set; "
            "fit: train the shape classifier on landmark sets; score: recall and false gestures per pose."
        ),
    )
    steps = p.add_subparsers(dest="step", metavar="STEP", required=True)
    e = steps.add_parser("extract", help="photographs or renders into a landmark set (JSON)")
    e.add_argument("--hands", metavar="DIR", help="a hands-real folder (annotations.csv with sessions)")
    e.add_argument(
        "--split",
        choices=("train", "held", "all"),
        default="train",
        help=f"hands-real sessions: all but the held-out ones {HANDS_REAL_HOLDOUT} (train), those (held), or all",
    )
    e.add_argument(
        "--sizes", default="full,45", help="hand sizes: full and/or hand heights in px (default full,45)"
    )
    e.add_argument("--every", type=int, default=1, help="take every K-th photograph (default 1)")
    e.add_argument("--renders", type=int, default=0, metavar="N", help="instead: N renders of every pose")
    e.add_argument("--seed", type=int, default=0, help="renders: random seed (default 0)")
    e.add_argument(
        "--keypoint-csv",
        type=Path,
        default=None,
        help="instead: a public 2-D keypoint CSV (class index, then x0,y0..x20,y20 per row)",
    )
    e.add_argument(
        "--keypoint-poses",
        default="",
        help="the pose name of each class index of --keypoint-csv, comma-separated (e.g. palm,fist,one_finger,ok)",
    )
    e.add_argument("--config", type=Path, default=None, help="config.yaml for the landmark backend")
    e.add_argument("--out", type=Path, required=True, help="the landmark set to write (JSON)")
    e.set_defaults(func=_extract)

    f = steps.add_parser("fit", help="train the shape classifier")
    f.add_argument("--data", type=Path, action="append", required=True, help="a landmark set (repeatable)")
    f.add_argument("--out", type=Path, required=True, help="the weights to write (JSON)")
    f.add_argument("--hidden", type=int, default=32, help="hidden units (default 32)")
    f.add_argument("--steps", type=int, default=1500, help="Adam steps (default 1500)")
    f.add_argument(
        "--composed", type=int, default=4000, help="hands composed from real fingers (default 4000)"
    )
    f.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    f.set_defaults(func=_fit)

    s = steps.add_parser("score", help="recall and false gestures per pose on landmark sets")
    s.add_argument("--data", type=Path, action="append", required=True, help="a landmark set (repeatable)")
    s.add_argument(
        "--weights", type=Path, default=None, help="classifier weights (default: the shipped ones)"
    )
    s.add_argument("--size", default=None, help="only records of this size (full, 45, render, ...)")
    s.add_argument("--config", type=Path, default=None, help="config.yaml for the rule thresholds")
    s.add_argument("--json", action="store_true", help="print JSON instead of Markdown tables")
    s.set_defaults(func=_score)


def _settings(path: Path | None) -> Any:
    from gesture_daemon.config import Settings, load_settings

    return load_settings(path) if path is not None else Settings()


def _extract(args: argparse.Namespace) -> int:
    from gesture_daemon.train.gesture_data import (
        extract_hands_real,
        extract_renders,
        hands_real_samples,
        write_records,
    )
    from gesture_daemon.vision.backends import make_recognizer

    if args.keypoint_csv is not None:
        from gesture_daemon.train.gesture_data import read_keypoint_csv

        poses = [p.strip() for p in args.keypoint_poses.split(",") if p.strip()]
        if not poses:
            raise UserInputError("--keypoint-csv needs --keypoint-poses")
        records = read_keypoint_csv(args.keypoint_csv, poses, args.keypoint_csv.stem)
        write_records(args.out, records, f"2-D keypoints from {args.keypoint_csv.name}")
        print(f"{args.out}: {len(records)} hands")
        return 0
    settings = _settings(args.config)
    recognizer = make_recognizer(settings.vision, Path.cwd(), "landmarks")
    if args.renders:
        from gesture_daemon.config import GESTURES
        from gesture_daemon.synth.hand import OTHER_HAND_POSES

        records = list(extract_renders(recognizer, [*GESTURES, *OTHER_HAND_POSES], args.renders, args.seed))
        note = f"renders ({args.renders} per pose, seed {args.seed}) read by the landmark backend"
    else:
        if not args.hands:
            raise UserInputError("train-gestures extract: --hands DIR or --renders N is needed")
        data = Path(args.hands)
        sessions = {s.session or "" for s in hands_real_samples(data)}
        held = set(HANDS_REAL_HOLDOUT)
        chosen = held if args.split == "held" else sessions - held if args.split == "train" else sessions
        sizes = [s.strip() for s in args.sizes.split(",") if s.strip()]
        for size in sizes:
            if size != "full" and not size.isdigit():
                raise UserInputError(f"--sizes: {size!r} is neither full nor a hand height in px")
        keep_out = held if args.split == "train" else set()
        records = list(extract_hands_real(recognizer, data, sizes, chosen, args.every, keep_out))
        note = (
            "hands-real (HandsDataset, Apache-2.0; see training/gestures/NOTICE.md): 21 landmarks found by the "
            f"landmark backend, {args.split} sessions, sizes {','.join(sizes)}; the photographs are not included"
        )
    write_records(args.out, records, note)
    found = sum(r.points is not None for r in records)
    print(f"{args.out}: {len(records)} hands, {found} with landmarks")
    return 0


def _fit(args: argparse.Namespace) -> int:
    from gesture_daemon.train.gesture_data import read_records
    from gesture_daemon.train.gesture_trainer import TrainParams, train

    records = [r for path in args.data for r in read_records(path)]
    params = TrainParams(hidden=args.hidden, steps=args.steps, composed=args.composed, seed=args.seed)
    weights = train(records, params)
    weights["info"]["data"] = [p.name for p in args.data]
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(weights, separators=(",", ":")) + "\n", encoding="utf-8")
    print(f"{args.out}: {weights['info']['samples']} samples, per shape {weights['info']['per_shape']}")
    return 0


def _score(args: argparse.Namespace) -> int:
    from gesture_daemon.train.gesture_data import read_records
    from gesture_daemon.train.gesture_score import score_decisions
    from gesture_daemon.vision.landmarks.classifier import DEFAULT_WEIGHTS, ShapeClassifier
    from gesture_daemon.vision.landmarks.recognizer import rule_config

    settings = _settings(args.config)
    rules = rule_config(settings.vision)
    try:
        shapes = ShapeClassifier.load(args.weights or DEFAULT_WEIGHTS)
    except ValueError as err:
        raise UserInputError(str(err)) from None
    records = [r for path in args.data for r in read_records(path)]
    if args.size is not None:
        records = [r for r in records if r.size == args.size]
    if not records:
        raise UserInputError("train-gestures score: no records (check --data and --size)")
    tables = score_decisions(records, rules, shapes)
    if args.json:
        print(json.dumps({d: t.to_json() for d, t in tables.items()}, indent=1))
        return 0
    for decision, table in tables.items():
        print(f"\n## decision: {decision}\n")
        print(table.markdown())
        rec = ", ".join(f"{g} {v:.3f}" for g, v in table.recall().items())
        fal = ", ".join(f"{p} {100 * v:.1f} %" for p, v in table.false_rates().items())
        print(f"\nrecall: {rec}\nfalse gestures: {fal}")
    sys.stdout.flush()
    return 0
