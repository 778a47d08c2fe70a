"""The long soak: the daemon and its simulator in one process, flying a random flight for an hour.

Owns: writing a random-flight scenario of any length (``random_flight.make_scenario`` stretched to
``--minutes``, with the same density of gesture steps and link faults, and a fresh battery every
``BATTERY_SWAP_S`` so the flight never lands for a flat battery, and every ``RELAUNCH_S`` the operator
walking round in front of the drone and showing a palm, which takes a drone that a failsafe landed
(the operator lost from view, a lasting link fault) off again and only steadies one in the air, so
commands flow for the whole run), running
``gesture-daemon run --simulate --scenario ...`` as a child process, and printing its resident
memory (RSS), open files and threads every minute; at the end RSS by ten minutes, the growth over
the last half of the run (end against middle, and the least-squares trend over that half, which
one noisy sample cannot sway) and the spread of open files and threads. With ``--tracemalloc M`` the
child also compares tracemalloc snapshots every M minutes and writes the allocation sites that grew
most (``tracemalloc.txt`` in ``--out``). Must not: change the daemon (it runs as a user would run it).

    nice -n 10 python benchmarks/soak.py --minutes 60 --out /tmp/soak
    nice -n 10 python benchmarks/soak.py --minutes 10 --lockstep --tracemalloc 2 --out /tmp/soak-tm

Real time (the default) is how the service runs; ``--lockstep`` runs the same scenario with
simulated time waiting for the recognizer, at ``--lockstep-speed inf`` (more flight per minute of
the machine, fewer wall-clock timers per frame). The logs go to ``--out``/daemon.jsonl, stdout to
``--out``/stdout.log (a file: never a pipe left unread).
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import threading
import time
import tracemalloc
from pathlib import Path
from typing import Any

import yaml

sys.path.insert(0, str(Path(__file__).resolve().parent))
from random_flight import make_scenario, report

REPO = Path(__file__).resolve().parent.parent
STOP_GRACE_S = 180.0
"""The child is stopped (SIGTERM) this long after ``--minutes`` if the scenario has not ended it."""
STEPS_PER_10_MIN = 167
FAULTS_PER_10_MIN = 21
BATTERY_SWAP_S = 480.0
"""A fresh battery (the simulator's ``battery`` fault at 100 %) this often: a full one lasts about
12 minutes of flight and the daemon warns at 25 %, so every 8 minutes keeps the flight going."""


RELAUNCH_S = 120.0
RELAUNCH_STEP = {"gesture": "palm", "hold": 1.8, "in_front": True, "operator_distance_m": 1.5}
"""Palm held 1.8 s: a take-off on the ground (held 1 s), in the air a hover (a picture needs 2 s)."""


def long_scenario(minutes: float, seed: int = 13) -> dict[str, Any]:
    """A random flight of ``minutes``, as dense in steps and faults as the 10-minute one; the step
    nearest every ``RELAUNCH_S`` becomes ``RELAUNCH_STEP``."""
    end_s = minutes * 60.0
    scale = end_s / 600.0
    sc = make_scenario(
        seed,
        end_s=end_s,
        n_steps=max(1, round(STEPS_PER_10_MIN * scale)),
        n_faults=round(FAULTS_PER_10_MIN * scale),
    )
    steps = sc["steps"]
    for t in _every(RELAUNCH_S, end_s):
        i = min(range(1, len(steps)), key=lambda j: abs(float(steps[j]["at"]) - t), default=None)
        if i is not None:
            steps[i] = {"at": steps[i]["at"], **RELAUNCH_STEP}
    swaps = [{"at": t, "fault": "battery", "level_pct": 100.0} for t in _every(BATTERY_SWAP_S, end_s)]
    sc["faults"] = sorted(sc["faults"] + swaps, key=lambda f: float(f["at"]))
    return sc


def _every(step: float, end: float) -> list[float]:
    out, t = [], step
    while t < end:
        out.append(t)
        t += step
    return out


def proc_sample(pid: int) -> dict[str, float]:
    """RSS (MB), open file descriptors and threads of a process, from ``/proc``."""
    status = Path(f"/proc/{pid}/status").read_text()
    fields = dict(line.split(":", 1) for line in status.splitlines() if ":" in line)
    rss_kb = float(fields["VmRSS"].split()[0])
    return {
        "rss_mb": round(rss_kb / 1024.0, 1),
        "open_files": float(len(os.listdir(f"/proc/{pid}/fd"))),
        "threads": float(fields["Threads"].strip()),
    }


def summarize(samples: list[dict[str, float]]) -> dict[str, Any]:
    """RSS by ten minutes, the growth over the last half, and the spread of files and threads."""
    if not samples:
        return {}
    last = samples[-1]
    by_ten = {
        m: min(samples, key=lambda s: abs(s["minute"] - m))["rss_mb"]
        for m in range(10, int(last["minute"]) + 1, 10)
    }
    half = last["minute"] / 2.0
    mid = min(samples, key=lambda s: abs(s["minute"] - half))
    growth = (last["rss_mb"] - mid["rss_mb"]) / mid["rss_mb"] * 100.0
    later = [s for s in samples if s["minute"] >= half]
    xs, ys = [s["minute"] for s in later], [s["rss_mb"] for s in later]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    var = sum((x - mx) ** 2 for x in xs)
    slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys, strict=True)) / var if var else 0.0
    return {
        "minutes": last["minute"],
        "rss_mb_by_10_min": by_ten,
        "rss_mb_last": last["rss_mb"],
        "rss_growth_last_half_pct": round(growth, 2),
        "rss_growth_last_half_from": mid["minute"],
        "rss_mb_min_max_last_half": [min(ys), max(ys)],
        "rss_trend_last_half_pct": round(slope * (xs[-1] - xs[0]) / my * 100.0, 2) if my else 0.0,
        "open_files_min_max": [min(s["open_files"] for s in samples), max(s["open_files"] for s in samples)],
        "open_files_last_half_min_max": [
            min(s["open_files"] for s in later),
            max(s["open_files"] for s in later),
        ],
        "threads_min_max": [min(s["threads"] for s in samples), max(s["threads"] for s in samples)],
        "threads_last_half_min_max": [min(s["threads"] for s in later), max(s["threads"] for s in later)],
    }


# -- the child: the daemon, optionally with tracemalloc --------------------------------------


def _tracemalloc_loop(every_s: float, out: Path, top: int) -> None:
    first: tracemalloc.Snapshot | None = None
    prev: tracemalloc.Snapshot | None = None
    n = 0
    filters = [tracemalloc.Filter(False, tracemalloc.__file__), tracemalloc.Filter(False, "<frozen *>")]
    while True:
        time.sleep(every_s)
        n += 1
        snap = tracemalloc.take_snapshot().filter_traces(filters)
        total = sum(s.size for s in snap.statistics("filename")) / 1e6
        with out.open("a") as f:
            f.write(f"== snapshot {n} at {n * every_s / 60:.1f} min: traced {total:.1f} MB\n")
            for label, base in (("since the first", first), ("since the previous", prev)):
                if base is None:
                    continue
                f.write(f"-- top growth {label} snapshot\n")
                for stat in snap.compare_to(base, "traceback")[:top]:
                    if stat.size_diff <= 0:
                        break
                    frames = " <- ".join(f"{fr.filename}:{fr.lineno}" for fr in stat.traceback[:4])
                    f.write(
                        f"{stat.size_diff / 1e3:+10.1f} kB {stat.count_diff:+7d} blocks "
                        f"(now {stat.size / 1e3:.1f} kB)  {frames}\n"
                    )
        if first is None:
            first = snap
        prev = snap


def child(argv: list[str]) -> int:
    """Run the daemon in this process (``_child [--tracemalloc M OUT] -- run ...``)."""
    if argv[:1] == ["--tracemalloc"]:
        every_min, out = float(argv[1]), Path(argv[2])
        argv = argv[3:]
        tracemalloc.start(1)  # one frame a trace: deeper ones make snapshots too slow for a long run
        threading.Thread(
            target=_tracemalloc_loop, args=(every_min * 60.0, out, 25), name="soak-tracemalloc", daemon=True
        ).start()
    if argv[:1] == ["--"]:
        argv = argv[1:]
    from gesture_daemon.cli import main as cli_main

    return cli_main(argv)


# -- the parent: start, sample, report --------------------------------------------------------


def main() -> int:
    if sys.argv[1:2] == ["_child"]:
        return child(sys.argv[2:])
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--minutes", type=float, default=60.0, help="length of the flight (default 60)")
    ap.add_argument("--out", type=Path, default=Path("/tmp/gesture-daemon-soak"), help="folder for the files")
    ap.add_argument("--config", type=Path, default=REPO / "config.yaml")
    ap.add_argument("--seed", type=int, default=13)
    ap.add_argument(
        "--lockstep", action="store_true", help="lockstep at --lockstep-speed inf (default: real time)"
    )
    ap.add_argument("--every", type=float, default=60.0, help="seconds between samples (default 60)")
    ap.add_argument("--tracemalloc", type=float, default=None, metavar="M", help="snapshots every M minutes")
    ap.add_argument(
        "--scenario-minutes",
        type=float,
        default=None,
        help="length of the scenario (default --minutes; longer with --lockstep on a slow machine)",
    )
    args = ap.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    scenario = args.out / "scenario.yaml"
    with scenario.open("w") as f:
        f.write(f"# benchmarks/soak.py --minutes {args.minutes:g} --seed {args.seed}\n")
        minutes = args.scenario_minutes or args.minutes
        yaml.safe_dump(long_scenario(minutes, args.seed), f, sort_keys=False, default_flow_style=None)
    run = ["run", "--simulate", "--scenario", str(scenario), "--config", str(args.config)]
    run += ["--log-file", str(args.out / "daemon.jsonl"), "--summary-json", str(args.out / "summary.json")]
    if args.lockstep:
        run += ["--lockstep", "--lockstep-speed", "inf"]
    cmd = [sys.executable, str(Path(__file__).resolve()), "_child"]
    if args.tracemalloc is not None:
        (args.out / "tracemalloc.txt").write_text("")
        cmd += ["--tracemalloc", str(args.tracemalloc), str(args.out / "tracemalloc.txt")]
    cmd += ["--", *run]
    print("soak:", " ".join(cmd), flush=True)
    samples: list[dict[str, float]] = []
    t0 = time.monotonic()
    with (args.out / "stdout.log").open("wb") as stdout:
        proc = subprocess.Popen(cmd, stdout=stdout, stderr=subprocess.STDOUT, cwd=REPO)
        print(f"{'minute':>6} {'RSS MB':>8} {'files':>6} {'threads':>7}", flush=True)
        next_t = 0.0
        while proc.poll() is None:
            now = time.monotonic() - t0
            if now > args.minutes * 60.0 + STOP_GRACE_S:
                proc.terminate()  # the daemon stops as on SIGTERM from systemd: lands, then exits
                break
            if now >= next_t:
                try:
                    s = proc_sample(proc.pid)
                except (FileNotFoundError, ProcessLookupError, KeyError):
                    break
                s["minute"] = round(now / 60.0, 2)
                samples.append(s)
                print(
                    f"{s['minute']:6.1f} {s['rss_mb']:8.1f} {s['open_files']:6.0f} {s['threads']:7.0f}",
                    flush=True,
                )
                next_t += args.every
            time.sleep(min(1.0, max(0.05, next_t - now)))
        rc = proc.wait()
    summary: dict[str, Any] = {"exit_code": rc, **summarize(samples)}
    try:
        logs = [json.loads(line) for line in (args.out / "daemon.jsonl").open()]
        flight = report(json.loads((args.out / "summary.json").read_text()), logs)
        summary["flight"] = {
            k: flight[k]
            for k in (
                "duration_s",
                "reason",
                "commands_accepted",
                "commands_by_10_min",
                "last_command_s",
                "longest_gap_between_commands_s",
                "failsafes",
            )
        }
    except (OSError, ValueError, KeyError, TypeError, IndexError) as err:
        summary["flight"] = f"no flight report: {err!r}"
    summary["samples"] = samples
    (args.out / "soak.json").write_text(json.dumps(summary, indent=2))
    print(json.dumps({k: v for k, v in summary.items() if k != "samples"}, indent=2))
    return 0 if rc == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
