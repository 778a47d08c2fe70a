"""Benchmark: the full Table 2 evaluation of the shipped cascades, synthetic and real.

Owns: nothing but the measurement. Must not: be imported by the package or run in the test suite.
Run: ``.venv/bin/python benchmarks/bench_evaluate.py [--per-gesture N] [--negatives M] [--hands DIR]``
(defaults 80 per gesture and 1,000 gesture-free frames: several minutes on 2 cores, most of it
rendering).

1. Renders a synth dataset with ``gesture-daemon synth`` at seed 777 (make_cascades trains on
   seeds from 10,000,000 on, so no frame here was seen in training) into benchmarks/results/ and
   runs ``gesture-daemon evaluate`` on it: Table 2, false positives per 1,000 gesture-free frames,
   confusion, precision/recall, distance error, frames/s; report in benchmarks/results/synth/.
2. If hands-real is present, evaluates the held-out recording sessions only (make_cascades never
   trains on them): a copy of annotations.csv restricted to those sessions, images linked, not
   copied; report in benchmarks/results/real/.
"""

from __future__ import annotations

import argparse
import csv
import json
import sys
from pathlib import Path

from gesture_daemon.cli import main as cli
from gesture_daemon.train.make_cascades import HOLDOUT_SESSIONS

RESULTS = Path(__file__).resolve().parent / "results"


def holdout_copy(hands: Path, out: Path) -> Path:
    """A folder with annotations.csv of the held-out sessions and a link to hands-real's images."""
    out.mkdir(parents=True, exist_ok=True)
    with (hands / "annotations.csv").open(newline="", encoding="utf-8") as fh:
        rows = list(csv.DictReader(fh))
    keep = [r for r in rows if r.get("session") in HOLDOUT_SESSIONS]
    with (out / "annotations.csv").open("w", newline="", encoding="utf-8") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(keep)
    link = out / "images"
    if not link.exists():
        link.symlink_to((hands / "images").resolve())
    return out


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--per-gesture", type=int, default=80)
    ap.add_argument("--negatives", type=int, default=1000)
    ap.add_argument("--seed", type=int, default=777)
    ap.add_argument("--hands", default=str(Path(__file__).resolve().parents[2] / "shared/data/hands-real"))
    ap.add_argument("--config", default=None)
    args = ap.parse_args()
    data = RESULTS / f"synth-{args.seed}-{args.per_gesture}-{args.negatives}"
    if not (data / "manifest.csv").is_file():
        rc = cli(
            [
                "synth",
                "--out",
                str(data),
                "--per-gesture",
                str(args.per_gesture),
                "--negatives",
                str(args.negatives),
                "--seed",
                str(args.seed),
                "--force",
            ]
        )
        if rc:
            return rc
    extra = ["--config", args.config] if args.config else []
    print("== synthetic (seed", args.seed, ")", flush=True)
    rc = cli(
        [
            "evaluate",
            "--data",
            str(data),
            "--json",
            str(RESULTS / "synth.json"),
            "--report",
            str(RESULTS / "synth"),
            *extra,
        ]
    )
    if rc:
        return rc
    hands = Path(args.hands)
    if (hands / "annotations.csv").is_file():
        real = holdout_copy(hands, RESULTS / "real-holdout")
        print("== real photographs, held-out sessions", ", ".join(HOLDOUT_SESSIONS), flush=True)
        rc = cli(
            [
                "evaluate",
                "--data",
                str(real),
                "--json",
                str(RESULTS / "real.json"),
                "--report",
                str(RESULTS / "real"),
                *extra,
            ]
        )
        if rc:
            return rc
        per = json.loads((RESULTS / "real.json").read_text())["per_gesture"]
        print("real per-gesture recall:", {g: v["recall"] for g, v in per.items()})
    else:
        print(f"no hands-real at {hands}: real figures skipped")
    return 0


if __name__ == "__main__":
    sys.exit(main())
