"""Benchmark: real hands at the drone's distances, both backends, one answer per frame.

Owns: nothing but the measurement. Must not: be imported by the package or run in the test suite.
Run: ``.venv/bin/python benchmarks/bench_real_distance.py [--every K] [--backends landmarks,cascades]``
(every held-out frame at six sizes takes about half an hour per backend on 2 idle cores).

The held-out recording sessions of hands-real (``HOLDOUT``: never used to tune the landmark rules,
nor to train the cascades) are shrunk onto drone-sized frames (``train.shrink``: the hand N px tall,
over the renderer's rooms and other sessions' photographs with their hands painted out, JPEG 75)
and run through ``recognize_full`` (a still: the whole search, no tracking). Sizes: the photograph
at 0.75 ("full"), 135 / 67 / 45 / 27 px hands on 640x360 (0.5 / 1 / 1.5 / 2.5 m with the drone's
camera) and 54 px on 1280x720 (2.5 m in the 720p stream). Per size: recall of fist, palm, V and go
(one finger turned 90 degrees counter-clockwise), false gestures on the other poses (three and four
fingers, one finger up), false gestures on empty frames (the same backgrounds, no photograph), and
the time per frame. Results: ``benchmarks/results/real_distance.json`` and a Markdown table on stdout.
"""

from __future__ import annotations

import argparse
import json
import time
from collections import Counter
from pathlib import Path

import numpy as np

from gesture_daemon.config import Settings
from gesture_daemon.train.evaluate import judge, load_dataset
from gesture_daemon.train.shrink import background_image, held_out, photo_backgrounds, shrink_samples
from gesture_daemon.vision.backends import make_recognizer

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks" / "results"
HOLDOUT = ("1528664299.56", "16", "26", "96")
"""Sessions the landmark rules were never tuned on (the cascades' two held-out sessions are among them)."""
SIZES = (
    ("full", None, (640, 360)),
    ("135", 135, (640, 360)),
    ("67", 67, (640, 360)),
    ("45", 45, (640, 360)),
    ("27", 27, (640, 360)),
    ("54@720p", 54, (1280, 720)),
)
GESTURES = ("fist", "palm", "v_shape", "go")


def run_size(
    recognizer: object,
    samples: list,
    photos: list[str],
    hand_px: int | None,
    frame: tuple[int, int],
    empty: int,
) -> dict:
    shrunk = shrink_samples(samples, hand_px, frame=frame, photos=photos, seed=1)
    hits: Counter[str] = Counter()
    total: Counter[str] = Counter()
    false_pose = poses = 0
    times = []
    for s in shrunk:
        image = s.load()
        t0 = time.perf_counter()
        d = recognizer.recognize_full(image)  # type: ignore[attr-defined]
        times.append(time.perf_counter() - t0)
        r = judge(s, d, 0.0)
        if s.gesture == "none":
            poses += 1
            false_pose += d is not None
        else:
            total[s.gesture] += 1
            hits[s.gesture] += bool(r.correct)
    empty_false = 0
    rng = np.random.default_rng(99)
    specs = [f"synth:clear:{int(rng.integers(1 << 30))}" for _ in range(empty // 3)]
    specs += [f"synth:cluttered:{int(rng.integers(1 << 30))}" for _ in range(empty // 3)]
    specs += [photos[int(rng.integers(len(photos)))] for _ in range(empty - 2 * (empty // 3))]
    for spec in specs:
        empty_false += recognizer.recognize_full(background_image(spec, *frame)) is not None  # type: ignore[attr-defined]
    t = sorted(times)
    return {
        "recall": {g: (hits[g] / total[g] if total[g] else None) for g in GESTURES},
        "n": dict(total),
        "false_on_other_poses": false_pose / poses if poses else None,
        "other_poses": poses,
        "false_on_empty": empty_false / len(specs) if specs else None,
        "empty": len(specs),
        "ms_p50": round(1000 * t[len(t) // 2], 1) if t else None,
        "ms_p95": round(1000 * t[int(0.95 * (len(t) - 1))], 1) if t else None,
    }


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--hands", default=str(ROOT.parent / "shared" / "data" / "hands-real"))
    ap.add_argument("--every", type=int, default=1, help="take every K-th held-out frame")
    ap.add_argument("--backends", default="landmarks,cascades")
    ap.add_argument("--sizes", default=",".join(s[0] for s in SIZES))
    ap.add_argument("--empty", type=int, default=90, help="empty frames per size")
    ap.add_argument(
        "--split",
        choices=("held", "tune"),
        default="held",
        help="held-out sessions (report) or the others (tuning)",
    )
    args = ap.parse_args()
    everything = load_dataset(Path(args.hands))
    sessions = set(HOLDOUT) if args.split == "held" else {s.session or "" for s in everything} - set(HOLDOUT)
    samples = held_out(everything, sorted(sessions))[:: args.every]
    photos = photo_backgrounds(everything, sessions)
    settings = Settings()
    out: dict = {"split": args.split, "sessions": sorted(sessions), "frames": len(samples), "results": {}}
    wanted = args.sizes.split(",")
    for backend in args.backends.split(","):
        recognizer = make_recognizer(settings.vision, ROOT, backend)
        out["results"][backend] = {}
        for name, hand_px, frame in SIZES:
            if name not in wanted:
                continue
            res = run_size(recognizer, samples, photos, hand_px, frame, args.empty)
            out["results"][backend][name] = res
            rec = " ".join(f"{g}={v:.2f}" if v is not None else f"{g}=-" for g, v in res["recall"].items())
            print(
                f"{backend:9s} {name:8s} {rec}  other-poses false {res['false_on_other_poses']:.3f} "
                f"(n={res['other_poses']})  empty false {res['false_on_empty']:.3f}  p50 {res['ms_p50']} ms",
                flush=True,
            )
    RESULTS.mkdir(parents=True, exist_ok=True)
    (RESULTS / f"real_distance_{args.split}.json").write_text(json.dumps(out, indent=1))
    print(
        "\n| backend | hands | fist | palm | V | go (turned) | false: other poses | false: empty frames | ms/frame p50 |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    for backend, sizes in out["results"].items():
        for name, r in sizes.items():
            cells = [f"{r['recall'][g]:.2f}" if r["recall"][g] is not None else "–" for g in GESTURES]
            print(
                f"| {backend} | {name} | {' | '.join(cells)} | {100 * r['false_on_other_poses']:.1f} % | "
                f"{100 * r['false_on_empty']:.1f} % | {r['ms_p50']} |"
            )


if __name__ == "__main__":
    main()
