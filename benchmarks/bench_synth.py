"""Synthetic dataset speed: images per second in one process and with workers, and the live camera.

Run by hand: ``.venv/bin/python benchmarks/bench_synth.py [--count 80] [--workers 0]``.
It renders a slice of the default (paper-sized) plan, so the mix of gestures, negatives and
conditions is the real one, extrapolates the time of the full 8,302-image dataset, and times
``OperatorCamera.frame`` at 640x360.
"""

from __future__ import annotations

import argparse
import os
import statistics
import tempfile
import time

from gesture_daemon.synth.dataset import plan_dataset, write_dataset
from gesture_daemon.synth.live import OperatorCamera
from gesture_daemon.synth.render import render_scene


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--count", type=int, default=80, help="images per measurement")
    ap.add_argument("--workers", type=int, default=0, help="workers for the parallel run (0 = all cores)")
    args = ap.parse_args()
    plan = plan_dataset()
    total = len(plan)
    step = max(1, total // args.count)
    sample = plan[::step][: args.count]

    t0 = time.perf_counter()
    c0 = time.process_time()
    for job in sample:
        render_scene(job.spec)
    single = len(sample) / (time.perf_counter() - t0)
    cpu_per_image = (time.process_time() - c0) / len(sample)

    workers = args.workers or (os.cpu_count() or 1)
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        write_dataset(tmp, sample, workers=workers)
        parallel = len(sample) / (time.perf_counter() - t0)

    cam = OperatorCamera(seed=1)
    cam.warm(["palm"], "well_lit", "cluttered", [1.0])
    times = []
    for i in range(150):
        t0 = time.perf_counter()
        cam.frame("palm", "well_lit", "cluttered", 1.0, i / 30.0)
        times.append(time.perf_counter() - t0)

    try:
        load = os.getloadavg()[0]
    except OSError:
        load = float("nan")
    print(f"load average (1 min) while measuring: {load:.1f} on {os.cpu_count()} cores")
    print(
        f"render_scene, 1 process:        {single:6.1f} images/s  ({1000 / single:.0f} ms/image wall, "
        f"{1000 * cpu_per_image:.0f} ms CPU)"
    )
    print(
        f"write_dataset, {workers} workers:      {parallel:6.1f} images/s  (JPEG files, info.dat, manifest)"
    )
    print(
        f"paper-sized dataset ({total} images): {total / single / 60:5.1f} min in 1 process, "
        f"{total / parallel / 60:5.1f} min with {workers} workers"
    )
    print(f"  CPU-bound estimate on {workers} idle cores: {total * cpu_per_image / workers / 60:5.1f} min")
    print(
        f"OperatorCamera.frame 640x360:   median {1000 * statistics.median(times):.2f} ms, "
        f"p95 {1000 * sorted(times)[int(0.95 * len(times))]:.2f} ms (cached sprite)"
    )


if __name__ == "__main__":
    main()
