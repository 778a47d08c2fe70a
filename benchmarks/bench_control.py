"""Benchmark: cost of one control tick (status + frame + classifier result fed, then ``poll``).

Owns: nothing but the measurement. Must not: be imported by the package or run in the test suite.
The command loop polls the pilot 30 times a second; the figure printed here is the per-tick CPU
time in flight with an operator moving the drone. Run: ``.venv/bin/python benchmarks/bench_control.py``
(about 3 s on one core).
"""

from __future__ import annotations

import time

from gesture_daemon.config import Settings
from gesture_daemon.control import ClassifierResult, DroneStatus, Pilot, VideoFrameSeen
from gesture_daemon.control.events import CTRL_HOVERING, CTRL_LANDED


def run(ticks: int) -> float:
    pilot = Pilot(Settings())
    now = 0.0
    landed = DroneStatus(flying=False, ctrl_state=CTRL_LANDED, battery_pct=80.0, altitude_m=0.0)
    air = DroneStatus(flying=True, ctrl_state=CTRL_HOVERING, battery_pct=80.0, altitude_m=1.0)
    # A gesture cycle of 2 s: 1 s of `go`, 1 s of nothing (so the drone moves half the time).
    start = time.perf_counter()
    for i in range(ticks):
        status = landed if i < 60 else air
        gesture = "palm" if i < 60 else ("go" if (i // 30) % 2 == 0 else None)
        pilot.feed(status, now)
        pilot.feed(VideoFrameSeen(i), now)
        pilot.feed(ClassifierResult(i, gesture, 1.0, 1.2, 0.05), now)
        pilot.poll(now)
        now += 1 / 30
    return (time.perf_counter() - start) / ticks


def main() -> None:
    run(1000)  # warm-up
    best = min(run(30_000) for _ in range(3))
    print(f"control tick (3 feeds + poll): {best * 1e6:.1f} us  ({1 / best:,.0f} ticks/s; the loop needs 30)")


if __name__ == "__main__":
    main()
