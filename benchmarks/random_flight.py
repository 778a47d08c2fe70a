"""The 10-minute random flight: write its scenario, and read the figures out of a run.

Owns: the seeded generator of ``scenarios/random_flight.yaml`` (random gesture steps and link
faults over ten minutes, as a new user might fly) and the report of one run of it: commands
accepted and until when, how long the operator was ever out of the picture, the bearing's spread,
the failsafes. Must not: run the daemon itself (it is a long flight; run it by hand).

    python benchmarks/random_flight.py make --seed 13 --out scenarios/random_flight.yaml
    gesture-daemon run --simulate --scenario scenarios/random_flight.yaml \\
        --log-file /tmp/rf.jsonl --summary-json /tmp/rf.json
    python benchmarks/random_flight.py report --summary /tmp/rf.json --log /tmp/rf.jsonl
    python benchmarks/random_flight.py virtual scenarios/random_flight.yaml

``virtual`` flies the scenario's gesture steps in virtual time: the real ``Pilot`` on the
simulator's ``FlightModel`` with an ideal recognizer (the gesture while the operator is inside the
picture, 0.1 s late; no video, and of the faults only a battery swap), for the control loop's own
figures in seconds.
"""

from __future__ import annotations

import argparse
import itertools
import json
import math
import random
import sys
from collections import Counter
from datetime import datetime
from pathlib import Path
from typing import Any

import yaml

HALF_FOV_DEG = 42.1
"""Half the horizontal field of view of the 92° diagonal lens at 16:9 (atan(320 / 354.6))."""

GESTURE_WEIGHTS = {
    "go": 0.2,
    "little_finger": 0.2,
    "v_shape": 0.15,
    "palm": 0.15,
    "none": 0.1,
    "other": 0.12,
    "fist": 0.08,
}
SAFE_FAULTS = (
    "at_loss",
    "navdata_loss",
    "latency",
    "navdata_blackout",
    "video_stall",
    "video_corrupt",
    "tcp_drop",
    "wind",
)


def make_scenario(seed: int, end_s: float = 600.0, n_steps: int = 167, n_faults: int = 21) -> dict[str, Any]:
    """A seeded random flight: take off first, then ``n_steps`` random holds and ``n_faults`` faults."""
    rng = random.Random(seed)
    steps: list[dict[str, Any]] = [{"at": 2.0, "gesture": "palm", "hold": 2.5}]
    gap = (end_s - 10.0) / n_steps
    t = 8.0
    names, weights = zip(*GESTURE_WEIGHTS.items(), strict=True)
    while len(steps) < n_steps + 1 and t < end_s - 5.0:
        g = rng.choices(names, weights)[0]
        hold = round(rng.uniform(1.0, min(4.0, gap * 1.6)), 1)
        steps.append({"at": round(t, 1), "gesture": g, "hold": hold})
        t += rng.uniform(0.6, 1.4) * gap
    faults: list[dict[str, Any]] = []
    for at in sorted(rng.uniform(15.0, end_s - 10.0) for _ in range(n_faults)):
        kind = rng.choice(SAFE_FAULTS)
        f: dict[str, Any] = {"at": round(at, 1), "fault": kind}
        if kind != "tcp_drop":
            f["duration"] = round(rng.uniform(0.5, 4.0), 1)
        if kind in ("at_loss", "navdata_loss"):
            f["percent"] = rng.choice([10, 20, 30, 50])
        elif kind == "latency":
            f.update(
                channel=rng.choice(["at", "navdata", "video", "all"]), latency_ms=rng.choice([40, 80, 150])
            )
            f["jitter_ms"] = 20
        elif kind == "video_corrupt":
            f.update(percent=rng.choice([10, 30]), mode="payload")
        elif kind == "wind":
            f.update(speed_m_s=round(rng.uniform(0.5, 2.0), 1), direction_deg=rng.choice([0, 90, 180, 270]))
        faults.append(f)
    return {
        "start_on": "connect",
        "operator_distance_m": 1.5,
        "lighting": "well",
        "background": "clear",
        "end": end_s,
        "steps": steps,
        "faults": faults,
    }


def _t(text: str) -> float:
    return datetime.fromisoformat(text.replace("Z", "+00:00")).timestamp()


def _by_ten_minutes(times: list[float], duration_s: float | None) -> dict[int, int]:
    """Accepted commands in each ten minutes of the run, keyed by the minute each ends at (a run
    shorter than ten minutes has one key, its length rounded up)."""
    end = max([float(duration_s or 0.0), *times, 0.0])
    buckets = {10 * (k + 1): 0 for k in range(max(1, math.ceil(end / 600.0)))}
    for t in times:
        k = 10 * (min(int(t // 600.0), len(buckets) - 1) + 1)
        buckets[k] += 1
    return buckets


def report(summary: dict[str, Any], logs: list[dict[str, Any]]) -> dict[str, Any]:
    """The figures of one run (times in seconds from the daemon's start)."""
    track = summary["simulator"]["track"]
    t0 = track[0]["unix_s"] - track[0]["t_s"] if track else 0.0
    accepted = [e for e in logs if e.get("event") == "command_accepted"]
    airborne = [p for p in track if p["phase"] in ("takeoff", "hovering", "flying")]
    out_runs: list[float] = []
    start: float | None = None
    for p in track:
        outside = (
            p["phase"] in ("hovering", "flying") and abs(p.get("operator_bearing_deg", 0.0)) > HALF_FOV_DEG
        )
        if outside and start is None:
            start = p["t_s"]
        elif not outside and start is not None:
            out_runs.append(p["t_s"] - start)
            start = None
    if start is not None:
        out_runs.append(track[-1]["t_s"] - start)
    times = [_t(e["timestamp"]) - t0 for e in accepted]
    gaps = [b - a for a, b in itertools.pairwise(times)]
    bearings = sorted(abs(p.get("operator_bearing_deg", 0.0)) for p in airborne if p["phase"] != "takeoff")
    rules = Counter(str(e.get("rule")) for e in logs if e.get("event") == "failsafe_triggered")
    return {
        "duration_s": summary.get("duration_s"),
        "reason": summary.get("reason"),
        "commands_accepted": len(accepted),
        "commands": dict(Counter(str(e.get("command")) for e in accepted)),
        "commands_by_10_min": _by_ten_minutes(times, summary.get("duration_s")),
        "last_command_s": round(times[-1], 1) if times else None,
        "longest_gap_between_commands_s": round(max(gaps), 1) if gaps else None,
        "airborne_s": round(len(airborne) * 0.25, 1),
        "bearing_abs_p50_deg": round(bearings[len(bearings) // 2], 1) if bearings else None,
        "bearing_abs_p95_deg": round(bearings[int(0.95 * (len(bearings) - 1))], 1) if bearings else None,
        "bearing_abs_max_deg": round(bearings[-1], 1) if bearings else None,
        "out_of_picture_runs": len(out_runs),
        "longest_out_of_picture_s": round(max(out_runs), 2) if out_runs else 0.0,
        "failsafes": dict(rules),
        "battery_landing": "battery_critical" in rules,
    }


def virtual(scenario_path: Path, yaw: bool = True) -> dict[str, Any]:
    """Fly the scenario's steps in virtual time (see the module docstring); the figures."""
    from gesture_daemon.config import parse_settings
    from gesture_daemon.control import ClassifierResult, DroneStatus, Pilot, VideoFrameSeen
    from gesture_daemon.control.events import (
        CTRL_FLYING,
        CTRL_HOVERING,
        CTRL_LANDED,
        CTRL_TRANS_LANDING,
        CTRL_TRANS_TAKEOFF,
    )
    from gesture_daemon.sim.flight_model import FlightInputs, FlightModel, Pcmd, Phase
    from gesture_daemon.sim.scenario import ScenarioClock, load_scenario

    ctrl = {
        Phase.LANDED: CTRL_LANDED,
        Phase.TAKEOFF: CTRL_TRANS_TAKEOFF,
        Phase.HOVERING: CTRL_HOVERING,
        Phase.FLYING: CTRL_FLYING,
        Phase.LANDING: CTRL_TRANS_LANDING,
    }
    scenario = load_scenario(scenario_path)
    clock = ScenarioClock(scenario)
    pilot = Pilot(parse_settings({"control": {"yaw_enabled": yaw}}))
    model = FlightModel(start_distance_m=scenario.operator_distance_m, battery_pct=scenario.battery_pct)
    hz, every, late = 200, 7, 3
    pcmd, takeoff, frame = Pcmd(), False, 0
    seen: list[tuple[float, float]] = []
    accepted: list[float] = []
    rules: Counter[str] = Counter()
    commands: Counter[str] = Counter()
    out_runs: list[float] = []
    out_since: float | None = None
    bearings: list[float] = []
    for i in range(round(scenario.end_s * hz)):
        t = i / hz
        scene, _, due = clock.advance(t)
        for f in due:  # of the faults only a battery swap (the long soak's) changes the flight here
            if f.fault == "battery":
                model.set_battery(f.level_pct)
        if scene.in_front:
            model.operator_in_front(scene.operator_distance_m)
        elif scene.operator_distance_m is not None:
            model.move_operator(scene.operator_distance_m)
        model.step(1.0 / hz, FlightInputs(takeoff=takeoff, pcmd=pcmd))
        if i % every:
            continue
        st = model.state
        pilot.feed(DroneStatus(st.airborne, ctrl.get(st.phase), st.battery_pct, st.z_m), t)
        b = math.degrees(model.operator_bearing_rad())
        seen.append((b, model.operator_distance_m()))
        if len(seen) > late:
            sb, sd = seen.pop(0)
            frame += 1
            visible = scene.gesture in GESTURE_WEIGHTS and scene.gesture not in ("none", "other")
            visible = visible and abs(sb) < HALF_FOV_DEG
            pilot.feed(VideoFrameSeen(frame), t)
            pilot.feed(
                ClassifierResult(
                    frame,
                    scene.gesture if visible else None,
                    1.0,
                    sd * math.cos(math.radians(sb)) if visible else None,
                    0.1,
                    bearing_deg=sb if visible else None,
                ),
                t,
            )
        d = pilot.poll(t)
        for e in d.log:
            if e.event == "command_accepted":
                accepted.append(t)
                commands[str(e.fields["command"])] += 1
            elif e.event == "failsafe_triggered":
                rules[str(e.fields["rule"])] += 1
        takeoff = d.intent.airborne
        m = d.motion
        pcmd = Pcmd() if m is None else Pcmd(True, m[0], m[1], m[2], m[3])
        flying = st.phase in (Phase.HOVERING, Phase.FLYING)
        if flying:
            bearings.append(abs(b))
        outside = flying and abs(b) > HALF_FOV_DEG
        if outside and out_since is None:
            out_since = t
        elif not outside and out_since is not None:
            out_runs.append(t - out_since)
            out_since = None
    if out_since is not None:
        out_runs.append(scenario.end_s - out_since)
    bearings.sort()
    gaps = [b - a for a, b in itertools.pairwise(accepted)]
    return {
        "yaw_law": yaw,
        "commands_accepted": len(accepted),
        "commands": dict(commands),
        "commands_by_10_min": _by_ten_minutes(accepted, scenario.end_s),
        "last_command_s": round(accepted[-1], 1) if accepted else None,
        "longest_gap_between_commands_s": round(max(gaps), 1) if gaps else None,
        "bearing_abs_p50_deg": round(bearings[len(bearings) // 2], 1) if bearings else None,
        "bearing_abs_p95_deg": round(bearings[int(0.95 * (len(bearings) - 1))], 1) if bearings else None,
        "bearing_abs_max_deg": round(bearings[-1], 1) if bearings else None,
        "out_of_picture_runs": len(out_runs),
        "longest_out_of_picture_s": round(max(out_runs), 2) if out_runs else 0.0,
        "failsafes": dict(rules),
        "final_battery_pct": round(model.state.battery_pct, 1),
    }


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="what", required=True)
    mk = sub.add_parser("make", help="write the scenario")
    mk.add_argument("--seed", type=int, default=13)
    mk.add_argument("--out", type=Path, default=Path("scenarios/random_flight.yaml"))
    rp = sub.add_parser("report", help="figures from a run's summary JSON and JSON log")
    rp.add_argument("--summary", type=Path, required=True)
    rp.add_argument("--log", type=Path, required=True)
    vt = sub.add_parser("virtual", help="fly the steps in virtual time (pilot + flight model)")
    vt.add_argument("scenario", type=Path)
    vt.add_argument("--no-yaw", action="store_true", help="with the yaw law off, for comparison")
    args = ap.parse_args(argv)
    if args.what == "virtual":
        json.dump(virtual(args.scenario, yaw=not args.no_yaw), sys.stdout, indent=2)
        sys.stdout.write("\n")
        return 0
    if args.what == "make":
        data = make_scenario(args.seed)
        head = (
            "# The 10-minute random flight (benchmarks/random_flight.py make --seed "
            f"{args.seed}): {len(data['steps']) - 1} random gesture\n"
            f"# steps after the take-off and {len(data['faults'])} link faults. Run by hand (long); "
            "read the figures with\n# benchmarks/random_flight.py report.\n"
        )
        args.out.write_text(head + yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=110))
        return 0
    summary = json.loads(args.summary.read_text())
    logs = [json.loads(line) for line in args.log.read_text().splitlines() if line.startswith("{")]
    json.dump(report(summary, logs), sys.stdout, indent=2)
    sys.stdout.write("\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
