"""Benchmark: how soon after a gesture's onset the daemon recognises it, on a simulated flight.

Owns: nothing but the measurement. Must not: be imported by the package or run in the test suite.
Run: ``.venv/bin/python benchmarks/bench_onset.py [--scenario scenarios/demo.yaml] [--realtime]``
(one flight: about a minute of simulated time), or ``--log FILE.jsonl`` to read a flight's log.

For every change of the simulated operator's gesture to one of the five (``sim_scene_changed``),
the time to the first ``gesture_recognized`` of that gesture after it, on the one clock of the
simulator's ``t_s`` and the daemon's ``control_time_s`` (in
lockstep, simulated time: no processing time; with ``--realtime``, the machine's). Reported
against the K-of-N debounce alone (K frames at the camera's rate).
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

from gesture_daemon.config import GESTURES, Settings

ROOT = Path(__file__).resolve().parents[1]


def onsets(log: Path) -> list[tuple[float, str, float | None]]:
    """(scene time, gesture, seconds to its recognition or None) per gesture onset in the log."""
    records = [json.loads(line) for line in log.read_text().splitlines() if line.startswith("{")]
    shown: list[tuple[float, str, float]] = []
    recognized: list[tuple[float, str]] = []
    scenario_t0: float | None = None
    for r in records:
        if r.get("event") == "sim_scenario_started":
            scenario_t0 = float(r["t_s"])
        elif r.get("event") == "sim_scene_changed" and "t_s" in r:
            shown.append((float(r["t_s"]), r["gesture"], float(r.get("scenario_t_s", 0.0))))
        elif r.get("event") == "gesture_recognized" and "control_time_s" in r:
            recognized.append((float(r["control_time_s"]), r["gesture"]))
    out: list[tuple[float, str, float | None]] = []
    for i, (t, gesture, scene_t) in enumerate(shown):
        if gesture not in GESTURES:
            continue
        until = shown[i + 1][0] if i + 1 < len(shown) else float("inf")
        hits = [rt for rt, g in recognized if g == gesture and t <= rt < until]
        at = scene_t if scenario_t0 is None else t - scenario_t0
        out.append((at, gesture, (hits[0] - t) if hits else None))
    return out


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenario", default=str(ROOT / "scenarios" / "demo.yaml"))
    ap.add_argument("--config", default=str(ROOT / "config.yaml"))
    ap.add_argument("--realtime", action="store_true", help="without --lockstep: processing time counts")
    ap.add_argument("--log", help="read this flight log instead of flying")
    args = ap.parse_args()
    if args.log:
        log = Path(args.log)
    else:
        log = Path(tempfile.mkdtemp(prefix="bench-onset-")) / "flight.jsonl"
        cmd = [sys.executable, "-m", "gesture_daemon.cli", "run", "--simulate", "--scenario", args.scenario]
        cmd += ["--config", args.config, "--log-file", str(log)]
        if not args.realtime:
            cmd.append("--lockstep")
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    settings = Settings()
    debounce_s = settings.control.debounce_k / settings.drone.video_fps
    rows = onsets(log)
    for at, gesture, latency in rows:
        shown = "not recognised" if latency is None else f"{1000 * latency:.0f} ms"
        print(f"  {at:6.1f} s  {gesture:<14} {shown}")
    found = sorted(x for _a, _g, x in rows if x is not None)
    if not found:
        print("no gesture recognised")
        return
    p95 = found[min(len(found) - 1, round(0.95 * (len(found) - 1)))]
    print(
        f"{len(found)} of {len(rows)} onsets recognised; onset to gesture_recognized median "
        f"{1000 * statistics.median(found):.0f} ms, p95 {1000 * p95:.0f} ms, max {1000 * found[-1]:.0f} ms "
        f"(the {settings.control.debounce_k}-of-{settings.control.debounce_n} debounce alone: "
        f"{1000 * debounce_s:.0f} ms; goal: median <= {1000 * debounce_s + 100:.0f}, p95 <= {1000 * debounce_s + 250:.0f})"
    )


if __name__ == "__main__":
    main()
