"""Benchmark: the five-gesture recognizer, each speed choice against the naive baseline, same run.

Owns: nothing but the measurement. Must not: be imported by the package or run in the test suite.
Run: ``.venv/bin/python benchmarks/bench_recognizer.py [--frames N] [--cascades DIR]`` (about a
minute with the default 240 frames on 2 cores).

The frames are a live operator sequence (``synth.live.OperatorCamera``, 640x360, 30 frames/s):
segments of each gesture at near and far distances, in both lightings and backgrounds, with
gesture-free segments between them, so tracking is measured on realistic footage, not a still.

Variants (each a ``VisionConfig`` or a method of the same ``Recognizer``):
- ``naive``: each cascade's own ``detectMultiScale3`` over the whole frame at scale 1.1 (OpenCV
  builds five pyramids), no tracking: the baseline.
- ``shared_pyramid``: one pyramid per frame shared by the five cascades, scale 1.1 everywhere.
- ``bands``: shared pyramid, plus ``near_scale_factor`` for boxes of at least ``near_box_px``.
- ``bands+slices``: whole-frame sweeps spread over ``search_slices`` frames (no tracking).
- ``bands+tracking``: tracking window first, whole frame (one go) when it finds nothing.
- ``default``: the shipped configuration (bands, tracking, slices).
- ``default, 2 workers x 1 thread``: the daemon's layout: two recognizers in two threads, OpenCV
  single-threaded in each; the figure is throughput (frames/s over both workers).
Accuracy on the same frames (share of frames whose output equals the shown gesture, box ignored)
is printed beside each variant so a faster variant that loses detections shows it.
"""

from __future__ import annotations

import argparse
import statistics
import threading
import time
from collections.abc import Callable
from pathlib import Path

import cv2
import numpy as np

from gesture_daemon.config import GESTURES, VisionConfig
from gesture_daemon.synth.live import OperatorCamera
from gesture_daemon.vision.cascades.recognizer import Detection, Recognizer

SEGMENT = 20  # frames per segment


def sequence(n: int) -> list[tuple[np.ndarray, str]]:
    """``n`` frames of a live operator: gesture segments with gesture-free gaps, varied scenes."""
    cam = OperatorCamera(640, 360, seed=4242)
    plan = []
    conditions = [("well_lit", "clear"), ("dim", "cluttered"), ("well_lit", "cluttered"), ("dim", "clear")]
    k = 0
    while len(plan) * SEGMENT < n:
        g = GESTURES[k % len(GESTURES)]
        light, bg = conditions[(k // len(GESTURES)) % len(conditions)]
        distance = (0.6, 1.6, 2.2)[k % 3]
        plan.append((g, light, bg, distance))
        if k % 2 == 1:
            plan.append(("none", light, bg, distance))
        k += 1
    frames = []
    for i in range(n):
        g, light, bg, d = plan[i // SEGMENT]
        frames.append((cam.frame(g, light, bg, d, i / 30.0), g))
    return frames


def run_variant(
    fn: Callable[[np.ndarray], Detection | None], frames: list[tuple[np.ndarray, str]]
) -> dict[str, float]:
    times, right = [], 0
    for image, truth in frames:
        t0 = time.perf_counter()
        d = fn(image)
        times.append(time.perf_counter() - t0)
        got = "none" if d is None else d.gesture
        right += got == truth
    times.sort()
    return {
        "fps": len(times) / sum(times),
        "mean_ms": 1000 * statistics.fmean(times),
        "p50_ms": 1000 * times[len(times) // 2],
        "p95_ms": 1000 * times[min(len(times) - 1, int(0.95 * len(times)))],
        "accuracy": right / len(frames),
    }


def two_workers(cfg: VisionConfig, frames: list[tuple[np.ndarray, str]]) -> dict[str, float]:
    """Two recognizers in two threads, frames dealt alternately (the classifier pool's layout)."""
    cv2.setNumThreads(1)
    recs = [Recognizer(cfg), Recognizer(cfg)]
    lat: list[list[float]] = [[], []]
    right = [0, 0]

    def work(k: int) -> None:
        for image, truth in frames[k::2]:
            t0 = time.perf_counter()
            d = recs[k].recognize(image)
            lat[k].append(time.perf_counter() - t0)
            right[k] += ("none" if d is None else d.gesture) == truth

    t0 = time.perf_counter()
    threads = [threading.Thread(target=work, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    wall = time.perf_counter() - t0
    all_lat = sorted(lat[0] + lat[1])
    return {
        "fps": len(frames) / wall,
        "mean_ms": 1000 * wall / len(frames),
        "p50_ms": 1000 * all_lat[len(all_lat) // 2],
        "p95_ms": 1000 * all_lat[int(0.95 * len(all_lat))],
        "accuracy": sum(right) / len(frames),
    }


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--frames", type=int, default=240)
    ap.add_argument("--cascades", default="cascades")
    args = ap.parse_args()
    frames = sequence(args.frames)
    base = VisionConfig(cascades_dir=Path(args.cascades))
    default_threads = cv2.getNumThreads()
    print(f"{len(frames)} frames 640x360, OpenCV threads {default_threads}, cascades {args.cascades}")
    print(f"{'variant':<34}{'frames/s':>9}{'mean ms':>9}{'p50 ms':>8}{'p95 ms':>8}{'accuracy':>10}")

    def show(name: str, r: dict[str, float]) -> None:
        print(
            f"{name:<34}{r['fps']:>9.1f}{r['mean_ms']:>9.1f}{r['p50_ms']:>8.1f}{r['p95_ms']:>8.1f}"
            f"{r['accuracy']:>10.3f}",
            flush=True,
        )

    rec = Recognizer(base)
    show("naive (5 x detectMultiScale3)", run_variant(rec.recognize_naive, frames))
    shared = Recognizer(base.model_copy(update={"near_box_px": 0}))
    show("shared_pyramid", run_variant(shared.recognize_full, frames))
    show("bands", run_variant(rec.recognize_full, frames))
    sliced = Recognizer(base.model_copy(update={"tracking": False}))
    show(f"bands+slices ({base.search_slices})", run_variant(sliced.recognize, frames))
    tracked = Recognizer(base.model_copy(update={"search_slices": 1}))
    show("bands+tracking", run_variant(tracked.recognize, frames))
    default = Recognizer(base)
    show("default (bands+tracking+slices)", run_variant(default.recognize, frames))
    print(f"  default: tracking hits {default.track_hits}, whole-frame searches {default.full_searches}")
    cv2.setNumThreads(1)
    one = Recognizer(base)
    show("default, 1 OpenCV thread", run_variant(one.recognize, frames))
    show("default, 2 workers x 1 thread", two_workers(base, frames))
    cv2.setNumThreads(default_threads)


if __name__ == "__main__":
    main()
