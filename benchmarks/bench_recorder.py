"""Flight recorder figures on this machine: disk use per minute of flight, and replay speed.

Flies a scenario (default ``scenarios/demo.yaml``) with the daemon against the simulator, with the
recorder on, in a temporary folder; reports the flight folder's size per minute of flight (per file),
the command loop's period p99 with the recorder on, then replays the flight and reports its speed
against real time.

Run by hand: ``.venv/bin/python benchmarks/bench_recorder.py [--scenario FILE] [--classify-hz 10] [--workers 2]``.
"""

from __future__ import annotations

import argparse
import functools
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", type=Path, default=ROOT / "scenarios" / "demo.yaml")
    parser.add_argument("--classify-hz", type=float, default=10.0)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument(
        "--compare",
        action="store_true",
        help="also fly once without the recorder: command loop p99 off vs on",
    )
    args = parser.parse_args()

    import yaml

    from gesture_daemon.config import parse_settings
    from gesture_daemon.recorder.layout import read_flight
    from gesture_daemon.recorder.replay import replay_flight
    from gesture_daemon.vision.backends import make_recognizer

    with tempfile.TemporaryDirectory(prefix="bench-recorder-") as tmp:
        folder = Path(tmp)
        config = yaml.safe_load((ROOT / "config.yaml").read_text())
        config["vision"]["cascades_dir"] = str(ROOT / "cascades")
        config["pictures"]["dir"] = str(folder / "pictures")
        config["record"]["dir"] = str(folder / "flights")
        (folder / "config.yaml").write_text(yaml.safe_dump(config))
        summary = folder / "summary.json"
        proc = subprocess.run(
            [
                sys.executable,
                "-m",
                "gesture_daemon.cli",
                "run",
                "--simulate",
                "--scenario",
                str(args.scenario),
                "--config",
                str(folder / "config.yaml"),
                "--log-file",
                str(folder / "log.jsonl"),
                "--summary-json",
                str(summary),
            ],
            check=False,
            cwd=ROOT,
        )
        if proc.returncode != 0:
            print(f"the flight failed (exit {proc.returncode})")
            return 1
        import json

        run = json.loads(summary.read_text())
        (flight_dir,) = (p for p in (folder / "flights").iterdir() if p.is_dir())
        duration = float(run["duration_s"])
        print(
            f"flight           {duration:.1f} s, command loop period p99 {run['command_loop']['period_p99_ms']} ms"
        )
        total = 0
        for f in sorted(flight_dir.iterdir()):
            size = f.stat().st_size
            total += size
            print(f"  {f.name:<14} {size / 2**20:7.2f} MB  {size / 2**20 / duration * 60:6.2f} MB/min")
        print(
            f"recorder         {total / 2**20:.2f} MB, {total / 2**20 / duration * 60:.2f} MB per minute of flight"
        )

        flight = read_flight(flight_dir)
        settings = parse_settings(flight.summary["settings"])
        factory = functools.partial(make_recognizer, settings.vision)
        result = replay_flight(
            flight, settings, factory, classify_hz=args.classify_hz or None, workers=args.workers
        )
        print(
            f"replay           {result.flight_s:.1f} s of flight in {result.wall_s:.1f} s: "
            f"{result.speed:.2f}x real time ({result.classified} of {result.frames} frames classified, "
            f"{args.workers} workers)"
        )
        same = result.accepted == flight.accepted_commands()
        print(
            f"commands         replay {result.accepted}; flight {flight.accepted_commands()} (same: {same})"
        )
        if args.compare:
            config["record"]["dir"] = None
            (folder / "config.yaml").write_text(yaml.safe_dump(config))
            off = folder / "summary-off.json"
            cmd = [str(off) if a == str(summary) else a for a in proc.args]
            code = subprocess.run(cmd, check=False, cwd=ROOT).returncode
            if code != 0:
                print(f"the flight without the recorder failed (exit {code})")
            else:
                p99_off = json.loads(off.read_text())["command_loop"]["period_p99_ms"]
                p99_on = run["command_loop"]["period_p99_ms"]
                print(f"command loop     period p99 {p99_off} ms without the recorder, {p99_on} ms with it")
    return 0


if __name__ == "__main__":
    sys.exit(main())
