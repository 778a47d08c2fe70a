"""Flight review figures on this machine: the time to build a review and the page's size.

With a FLIGHT folder, reviews that flight (as ``gesture-daemon review`` does). Without one, writes a
flight folder of ``--minutes`` with the recorder's own writer (navdata at 15 packets/s, a recognizer
result per frame at 30 frames/s, a command every 4 s, no video: the pictures are left out) and
reviews that. Reports the time to read, to draw each plot, the whole build, and the page's size.

Run by hand: ``.venv/bin/python benchmarks/bench_review.py [FLIGHT] [--minutes 10]``.
"""

from __future__ import annotations

import argparse
import math
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def synthetic_flight(folder: Path, minutes: float) -> Path:
    from gesture_daemon.ardrone.navdata import Demo, encode_demo, encode_navdata
    from gesture_daemon.recorder.writer import EventItem, FlightWriter, NavdataItem

    t0 = 1000.0
    end = 60.0 * minutes
    writer = FlightWriter(folder, 10**10, t0)
    for i in range(int(end * 15)):
        t = i / 15
        demo = Demo(4, 0, 100 - int(t / 20), 0.0, 0.0, 1000.0 * t, 1000, 100.0 * math.sin(t), 0.0, 0.0)
        writer.navdata(NavdataItem(encode_navdata(0x0F800001, i, 0, [(0, encode_demo(demo))]), t0 + t))
    gestures = ("palm", "fist", "go", "v_shape", "little_finger", None)
    for i in range(int(end * 30)):
        t = i / 30
        g = gestures[int(t / 3) % len(gestures)]
        writer.event(
            EventItem(
                {
                    "t_s": t0 + t,
                    "kind": "classified",
                    "frame_number": i,
                    "latency_s": 0.02,
                    "gesture": g,
                    "score": None if g is None else 0.9,
                    "distance_m": None if g is None else 1.5,
                    "bearing_deg": None if g is None else 3.0 * math.sin(t / 5),
                }
            )
        )
        if i % 120 == 0:
            writer.event(
                EventItem({"t_s": t0 + t, "kind": "event", "event": "command_accepted", "command": "hover"})
            )
    writer.close({"exit_code": 0, "reason": "synthetic"})
    return folder


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("flight", type=Path, nargs="?", default=None)
    parser.add_argument("--minutes", type=float, default=10.0)
    args = parser.parse_args()
    from gesture_daemon.review import plots
    from gesture_daemon.review.flight_data import load_review_data
    from gesture_daemon.review.page import build_review

    with tempfile.TemporaryDirectory() as tmp:
        folder = args.flight
        if folder is None:
            folder = synthetic_flight(Path(tmp) / "flight", args.minutes)
            print(f"synthetic flight: {args.minutes:g} min, no video")
        started = time.perf_counter()
        data = load_review_data(folder)
        print(f"read            {time.perf_counter() - started:6.2f} s  ({data.duration_s:.0f} s of flight)")
        for draw in plots.PLOTS:
            t = time.perf_counter()
            draw(data)
            print(f"plot {draw.__name__:<10} {time.perf_counter() - t:6.2f} s")
        t = time.perf_counter()
        page = build_review(folder)
        print(f"whole review    {time.perf_counter() - t:6.2f} s, {len(page.encode()) / 1024:.0f} kB")
    return 0


if __name__ == "__main__":
    sys.exit(main())
