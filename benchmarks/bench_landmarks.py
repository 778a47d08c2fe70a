"""Benchmark: the landmark backend's video path on drone-sized footage of real hands, against the
cascades in the same run; and how soon a small hand is first found.

Owns: nothing but the measurement. Must not: be imported by the package or run in the test suite.
Run: ``.venv/bin/python benchmarks/bench_landmarks.py [--frames N]`` (a few minutes on 2 cores).

Footage: held-out hands-real photographs (fist, palm, two fingers) shrunk onto 640x360 rooms so the
hand is 135, 67 or 45 px tall (``train.shrink``), each held for ``SEGMENT`` frames while drifting a
few pixels per frame, with an empty room between segments, so tracking, losing the hand and the
search all happen. Variants: each backend's ``recognize`` (the daemon's path) with one worker, and
the daemon's classifier pool with two thread workers (a tracked hand's frames go to one worker,
``vision.lanes``; frames/s is throughput, the latencies are per classification). ``first find``: for each 45 px segment, the frames from the hand's appearance to its
first right answer with one worker, and the processing time that took.
"""

from __future__ import annotations

import argparse
import asyncio
import contextlib
import statistics
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from gesture_daemon.config import VisionConfig
from gesture_daemon.train.evaluate import load_dataset
from gesture_daemon.train.shrink import Composite, background_image, compose, held_out
from gesture_daemon.vision.backends import make_recognizer
from gesture_daemon.vision.pipeline import Classified, ClassifierPool, FrameQueue

ROOT = Path(__file__).resolve().parents[1]
HOLDOUT = ("1528664299.56", "16", "26", "96")
SEGMENT = 24
GAP = 8
WANT = {"fist": "fist", "palm": "palm", "v_shape": "v_shape"}


def footage(hands: Path, n: int) -> list[tuple[np.ndarray, str, int]]:
    """``n`` frames: (image, truth gesture or "none", hand height or 0)."""
    samples = [s for s in held_out(load_dataset(hands), HOLDOUT) if s.gesture in WANT and len(s.objects) == 1]
    rng = np.random.default_rng(7)
    frames: list[tuple[np.ndarray, str, int]] = []
    k = 0
    while len(frames) < n:
        s = samples[int(rng.integers(len(samples)))]
        hand_px = (135, 67, 45)[k % 3]
        k += 1
        bg = f"synth:{('clear', 'cluttered')[k % 2]}:{int(rng.integers(1 << 30))}"
        empty = background_image(bg, 640, 360)
        frames.extend((empty, "none", 0) for _ in range(GAP))
        photo = s.load()
        box = s.objects[0].box
        scale = hand_px / box[3]
        ox = int(320 - (box[0] + box[2] / 2) * scale + rng.integers(-120, 120))
        oy = int(180 - (box[1] + box[3] / 2) * scale + rng.integers(-40, 40))
        for i in range(SEGMENT):
            c = Composite(scale, (ox + 2 * i, oy), (640, 360), bg)
            frames.append((compose(photo, c), s.gesture, hand_px))
    return frames[:n]


def one_worker(rec: Any, frames: list[tuple[np.ndarray, str, int]]) -> dict[str, Any]:
    times, right, finds, tracked = [], 0, [], []
    appeared: int | None = None
    spent = 0.0
    for i, (image, truth, px) in enumerate(frames):
        was_tracking = bool(getattr(rec, "tracking", False))
        t0 = time.perf_counter()
        d = rec.recognize(image)
        dt = time.perf_counter() - t0
        times.append(dt)
        if was_tracking:
            tracked.append(dt)
        got = "none" if d is None else d.gesture
        right += got == truth
        if truth != "none" and (i == 0 or frames[i - 1][1] == "none"):
            appeared, spent = i, 0.0
        if appeared is not None:
            spent += dt
            if got == truth:
                if px == 45:
                    finds.append((i - appeared + 1, spent))
                appeared = None
    times.sort()
    tracked.sort()
    return {
        "tracking_frames": len(tracked),
        "tracking_p95_ms": 1000 * tracked[int(0.95 * (len(tracked) - 1))] if tracked else None,
        "fps": len(times) / sum(times),
        "p50_ms": 1000 * times[len(times) // 2],
        "p95_ms": 1000 * times[int(0.95 * (len(times) - 1))],
        "accuracy": right / len(frames),
        "finds45": finds,
    }


@dataclass
class _Frame:
    image: np.ndarray
    frame_number: int
    arrival_s: float


def two_workers(make: Any, frames: list[tuple[np.ndarray, str, int]], fan_out: bool) -> dict[str, Any]:
    """The daemon's classifier pool with two thread workers (``vision.lanes``: a tracked hand's
    frames go to one worker; ``fan_out``: a frame searched while nothing is tracked goes to both).
    Every frame is classified: the next goes in once the pool took the last."""
    got: dict[int, Any] = {}
    lat: list[float] = []
    tracked: list[float] = []

    def on_result(c: Classified) -> None:
        got[c.frame_number] = c.detection
        lat.append(c.finished_s - c.started_s)

    async def feed() -> float:
        queue = FrameQueue(1)
        pool = ClassifierPool(queue, make, on_result, workers=2, max_age_s=1e9, fan_out=fan_out)
        runner = asyncio.create_task(pool.run())
        t0 = time.perf_counter()
        for i, (image, _truth, _px) in enumerate(frames):
            if pool.lanes.lane is not None:
                tracked.append(i)
            queue.put(_Frame(image, i, time.monotonic()))
            while len(queue):
                await asyncio.sleep(0.001)
        while len(got) < len(frames):
            await asyncio.sleep(0.002)
        wall = time.perf_counter() - t0
        runner.cancel()
        with contextlib.suppress(asyncio.CancelledError):
            await runner
        return wall

    wall = asyncio.run(feed())
    right = sum(
        ("none" if got[i] is None else got[i].gesture) == truth for i, (_im, truth, _px) in enumerate(frames)
    )
    all_lat = sorted(lat)
    return {
        "tracking_frames": len(tracked),
        "tracking_p95_ms": None,
        "fps": len(frames) / wall,
        "p50_ms": 1000 * all_lat[len(all_lat) // 2],
        "p95_ms": 1000 * all_lat[int(0.95 * (len(all_lat) - 1))],
        "accuracy": right / len(frames),
    }


def _ms(value: float | None) -> str:
    return "-" if value is None else f"{value:.1f}"


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--frames", type=int, default=480)
    ap.add_argument("--hands", default=str(ROOT.parent / "shared" / "data" / "hands-real"))
    ap.add_argument("--backends", default="landmarks,cascades")
    ap.add_argument("--two-only", action="store_true", help="only the two-worker pool variants")
    ap.add_argument(
        "--tracking-model", choices=("full", "lite"), default=None, help="vision.landmarks.tracking_model"
    )
    args = ap.parse_args()
    cv2.setNumThreads(1)
    frames = footage(Path(args.hands), args.frames)
    print(
        f"{len(frames)} frames 640x360 of held-out real hands (135/67/45 px), segments of {SEGMENT}, gaps of {GAP}"
    )
    print(f"{'variant':<30}{'frames/s':>9}{'p50 ms':>8}{'p95 ms':>8}{'accuracy':>10}{'tracking p95 ms':>17}")
    for backend in args.backends.split(","):
        cfg = VisionConfig(backend=backend)
        if args.tracking_model is not None:
            cfg = cfg.model_copy(
                update={"landmarks": cfg.landmarks.model_copy(update={"tracking_model": args.tracking_model})}
            )

        def make(cfg: VisionConfig = cfg) -> Any:
            return make_recognizer(cfg, ROOT)

        if not args.two_only:
            r = one_worker(make(), frames)
            print(
                f"{backend + ', 1 worker':<30}{r['fps']:>9.1f}{r['p50_ms']:>8.1f}{r['p95_ms']:>8.1f}"
                f"{r['accuracy']:>10.3f}{_ms(r['tracking_p95_ms']):>17}"
            )
            if r["finds45"]:
                n = [f[0] for f in r["finds45"]]
                s = [f[1] for f in r["finds45"]]
                print(
                    f"  first find of a 45 px hand: {len(n)} segments found, frames median "
                    f"{statistics.median(n)} (max {max(n)}), processing time median "
                    f"{1000 * statistics.median(s):.0f} ms (max {1000 * max(s):.0f} ms)"
                )
        for fan_out in (True, False):
            r2 = two_workers(make, frames, fan_out)
            name = f"{backend}, 2 workers" + (", fan-out" if fan_out else "")
            print(
                f"{name:<30}{r2['fps']:>9.1f}{r2['p50_ms']:>8.1f}{r2['p95_ms']:>8.1f}{r2['accuracy']:>10.3f}"
                f"{_ms(r2['tracking_p95_ms']):>17}"
            )


if __name__ == "__main__":
    main()
