"""Daemon figures on this machine: the whole system against the simulator over loopback.

Measures, for thread and process classifier pools:
- frame-to-decision latency p50/p95/p99 (frame arrival at the daemon to the classifier's result),
- frames dropped (queue, too old) and the oldest frame acted on,
- command-loop period jitter p99 with the classifiers at full load,
- gesture onset (the simulated operator starts showing ``go``) to the first motion command the
  simulated drone receives, against the debounce window plus 100 ms.

Run by hand: ``.venv/bin/python benchmarks/bench_daemon.py [--kinds thread,process] [--workers 2]``.
"""

from __future__ import annotations

import argparse
import asyncio
import io
import statistics
import sys
import tempfile
from pathlib import Path
from typing import Any

import yaml

from gesture_daemon.commands.run import _with_sim_ports
from gesture_daemon.config import parse_settings
from gesture_daemon.daemon import Daemon
from gesture_daemon.logs import configure_logging
from gesture_daemon.sim.scenario import parse_scenario
from gesture_daemon.sim.simulator import SimPorts, Simulator
from gesture_daemon.stats import percentile

ROOT = Path(__file__).resolve().parents[1]

ONSETS = [12.0, 17.0, 22.0, 27.0, 32.0]


def _scenario() -> dict[str, Any]:
    steps: list[dict[str, Any]] = [{"at": 1.0, "gesture": "palm", "hold": 1.8}]
    for t in ONSETS:
        steps.append({"at": t, "gesture": "go", "hold": 1.5})
    steps.append({"at": 36.0, "gesture": "fist", "hold": 1.8})
    return {"end": 42, "steps": steps}


async def _run(kind: str, workers: int, vision: dict[str, Any]) -> dict[str, Any]:
    with tempfile.TemporaryDirectory() as tmp:
        settings = parse_settings(
            {
                "vision": {
                    "cascades_dir": str(ROOT / "cascades"),
                    "worker_kind": kind,
                    "workers": workers,
                    **vision,
                },
                "pictures": {"dir": tmp},
            }
        )
        configure_logging("warning", "json", stream=io.StringIO())
        sim = Simulator(settings, parse_scenario(_scenario()), SimPorts.free())
        await sim.start()
        try:
            daemon = Daemon(_with_sim_ports(settings, sim.ports), simulator=sim)
            code = await daemon.run()
            events = list(sim.events)
        finally:
            await sim.stop()
    assert daemon.frames.pool is not None
    lat = sorted(daemon.frames.pool.stats.latencies_s)
    periods = daemon.drone.figures().period
    scene = [e for e in events if e["event"] == "sim_scene_changed" and e["gesture"] == "go"]
    moves = [e for e in events if e["event"] == "sim_phase_changed" and e.get("new") == "flying"]
    onset_ms = []
    for s in scene:
        later = [m["t_s"] for m in moves if m["t_s"] >= s["t_s"]]
        if later:
            onset_ms.append(1000 * (later[0] - s["t_s"]))

    def pct(q: float) -> float:
        value = percentile(lat, 100.0 * q)
        return float("nan") if value is None else round(1000 * value, 1)

    return {
        "kind": kind,
        "workers": workers,
        "exit_code": code,
        "frames_decoded": daemon.frames_decoded,
        "classified": daemon.frames.pool.stats.classified,
        "dropped_queue": daemon.frames.queue.dropped,
        "dropped_stale": daemon.frames.pool.stats.stale_dropped,
        "latency_ms": {"p50": pct(0.5), "p95": pct(0.95), "p99": pct(0.99), "max": pct(1.0)},
        "loop_period_ms": {"p50": round(1000 * periods.p50_s, 2), "p99": round(1000 * periods.p99_s, 2)},
        "onset_to_command_ms": [round(x) for x in onset_ms],
        "onset_median_ms": round(statistics.median(onset_ms)) if onset_ms else None,
        "stale_results": daemon.pilot.stale_results,
    }


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--kinds", default="thread,process")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument(
        "--vision",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="override a vision.* key (YAML value)",
    )
    args = parser.parse_args()
    base = parse_settings({})
    window_ms = 1000 * base.control.debounce_k / 30.0
    print(
        f"debounce window {base.control.debounce_k}/{base.control.debounce_n} at 30 frames/s = {window_ms:.0f} ms"
    )
    vision: dict[str, Any] = {}
    for item in args.vision:
        key, _, value = item.partition("=")
        vision[key] = yaml.safe_load(value)
    for kind in args.kinds.split(","):
        result = asyncio.run(_run(kind, args.workers, vision))
        print(result)
    return 0


if __name__ == "__main__":
    sys.exit(main())
