"""Benchmark: train one gesture cascade at the paper's size and report stage by stage.

The paper trained each 20x20 gesture cascade (about 1,500 positives, 900 background images) with
opencv_traincascade in about 15 minutes. This script trains one with ``gesture_daemon.train`` and
prints, per stage, the seconds, weak count, hit rate, false-alarm rate and acceptance ratio, then
the total time and the peak resident memory (``resource.getrusage``).

Data: ``--info``/``--bg`` point at an existing dataset; otherwise a synthetic one is rendered with
``gesture_daemon.synth`` into ``--data`` (default ``/tmp/gesture-bench-data``, reused when present).

    .venv/bin/python benchmarks/bench_train.py                    # render palm data, train 20 stages
    .venv/bin/python benchmarks/bench_train.py --info D/palm/info.dat --bg D/negatives/bg.txt
"""

from __future__ import annotations

import argparse
import os
import resource
import shutil
import sys
import tempfile
import time
from pathlib import Path


def _ensure_data(data: Path, gesture: str, positives: int, negatives: int) -> tuple[Path, Path]:
    info = data / gesture / "info.dat"
    bg = data / "negatives" / "bg.txt"
    if info.is_file() and bg.is_file():
        return info, bg
    from gesture_daemon.synth.dataset import plan_dataset, write_dataset

    t0 = time.monotonic()
    jobs = plan_dataset({gesture: positives}, negatives=negatives)
    write_dataset(data, jobs, workers=0)
    print(f"rendered {len(jobs)} images into {data} in {time.monotonic() - t0:.0f} s", file=sys.stderr)
    return info, bg


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--info", type=Path, default=None)
    ap.add_argument("--bg", type=Path, default=None)
    ap.add_argument("--data", type=Path, default=Path("/tmp/gesture-bench-data"))
    ap.add_argument("--gesture", default="palm")
    ap.add_argument("--positives", type=int, default=1500, help="positives to render (default 1500)")
    ap.add_argument("--negatives", type=int, default=900, help="background images to render (default 900)")
    ap.add_argument("--num-pos", type=int, default=None)
    ap.add_argument("--num-neg", type=int, default=1000)
    ap.add_argument("--stages", type=int, default=20)
    ap.add_argument("--mode", default="BASIC")
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--feature-fraction", type=float, default=0.1)
    ap.add_argument("--max-neg-windows", type=int, default=50_000_000)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--stop-after", type=int, default=None, help="end after this many stages (cost probes)")
    args = ap.parse_args()

    from gesture_daemon.logs import configure_logging
    from gesture_daemon.train.trainer import StageReport, TrainParams, train_cascade

    configure_logging("warning", "console", sys.stderr)
    if args.info is None or args.bg is None:
        info, bg = _ensure_data(args.data, args.gesture, args.positives, args.negatives)
    else:
        info, bg = args.info, args.bg
    params = TrainParams(
        width=20,
        height=20,
        num_pos=args.num_pos,
        num_neg=args.num_neg,
        num_stages=args.stages,
        mode=args.mode,
        workers=args.workers,
        feature_fraction=args.feature_fraction,
        max_neg_windows=args.max_neg_windows,
        seed=args.seed,
    )
    work = Path(tempfile.mkdtemp(prefix="bench-train-"))
    out = work / f"{args.gesture}.xml"
    print(
        f"{'stage':>5} {'seconds':>8} {'weak':>5} {'HR':>7} {'FA':>7} {'accept ratio':>13} {'pos':>5} {'neg':>5}"
    )

    def row(r: StageReport) -> None:
        print(
            f"{r.stage:>5} {r.seconds:>8.1f} {r.weak_count:>5} {r.hit_rate:>7.4f} {r.false_alarm:>7.4f} "
            f"{r.acceptance_ratio:>13.3e} {r.num_pos:>5} {r.num_neg:>5}",
            flush=True,
        )

    t0 = time.monotonic()
    try:
        result = train_cascade(
            [info], bg, out, params, on_stage=row, progress_stream=sys.stderr, stop_after=args.stop_after
        )
        total = time.monotonic() - t0
        peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
        weak = sum(len(s.weak) for s in result.cascade.stages)
        print(
            f"total {total:.1f} s, {len(result.cascade.stages)} stages, {weak} weak classifiers, "
            f"stopped: {result.stop_reason}, peak RSS {peak_mb:.0f} MB, workers {args.workers}, "
            f"feature fraction {args.feature_fraction}"
        )
        import cv2

        clf = cv2.CascadeClassifier(str(out))
        print(f"cv2 loads the result: {not clf.empty()}")
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
