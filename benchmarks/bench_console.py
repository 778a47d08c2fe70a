"""Console figures on this machine: what watching costs the daemon, with 0, 1 and 2 clients.

Flies the simulator (take-off by palm, then ``go`` gestures, as ``bench_daemon``) with the console
on, and lets N browser-like clients watch from separate processes (each reads ``/video.mjpg`` and
polls ``/api/state`` 5 times a second, as the page does). Reports per run:

- the command loop's period p50/p99/max (``CommandLoop.period_stats``, its last 1024 ticks);
- the CPU of the console's encoder thread (drawing + JPEG) per second of flight, and the whole
  process's CPU per second (daemon + simulator, both in this process);
- frames encoded per second and the classifier latency, to see if the recognizer suffered.

Run by hand: ``.venv/bin/python benchmarks/bench_console.py [--clients 0,1,2] [--seconds 40]
[--max-frame-age-s 3]``.
"""

from __future__ import annotations

import argparse
import asyncio
import io
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

from gesture_daemon.commands.run import _with_sim_ports
from gesture_daemon.config import parse_settings
from gesture_daemon.daemon import Daemon
from gesture_daemon.logs import configure_logging
from gesture_daemon.sim.scenario import parse_scenario
from gesture_daemon.sim.simulator import SimPorts, Simulator

ROOT = Path(__file__).resolve().parents[1]

CLIENT = r"""
import asyncio, sys, aiohttp
async def main(url):
    async with aiohttp.ClientSession() as http:
        async def state():
            while True:
                async with http.get(url + "api/state") as r:
                    await r.read()
                await asyncio.sleep(0.2)
        poller = asyncio.create_task(state())
        async with http.get(url + "video.mjpg") as r:
            while await r.content.readany():
                pass
        poller.cancel()
asyncio.run(main(sys.argv[1]))
"""


def _scenario(seconds: float) -> dict[str, Any]:
    steps: list[dict[str, Any]] = [{"at": 1.0, "gesture": "palm", "hold": 6.0}]
    t = 10.0
    while t + 3 < seconds - 4:
        steps.append({"at": t, "gesture": "go", "hold": 1.5})
        t += 5.0
    steps.append({"at": seconds - 4, "gesture": "fist", "hold": 2.0})
    return {"end": seconds, "steps": steps}


async def _run(clients: int, seconds: float, max_frame_age_s: float | None) -> dict[str, Any]:
    with tempfile.TemporaryDirectory() as tmp:
        settings = parse_settings(
            {
                "vision": {"cascades_dir": str(ROOT / "cascades")},
                "pictures": {"dir": tmp},
                "console": {"enabled": True, "bind": "127.0.0.1:0"},
                "video": {} if max_frame_age_s is None else {"max_frame_age_s": max_frame_age_s},
            }
        )
        configure_logging("warning", "json", stream=io.StringIO())
        sim = Simulator(settings, parse_scenario(_scenario(seconds)), SimPorts.free())
        await sim.start()
        procs: list[subprocess.Popen[bytes]] = []
        marks: dict[str, float] = {}
        try:
            daemon = Daemon(_with_sim_ports(settings, sim.ports), simulator=sim)

            async def watch() -> None:
                await daemon.console.started.wait()
                for _ in range(clients):
                    procs.append(subprocess.Popen([sys.executable, "-c", CLIENT, daemon.console.url]))
                marks["wall"], marks["cpu"] = time.monotonic(), time.process_time()
                marks["enc"], marks["frames"] = daemon.console.encode_cpu_s, daemon.console.frames_encoded

            watcher = asyncio.create_task(watch())
            code = await daemon.run()
            wall, cpu = time.monotonic() - marks["wall"], time.process_time() - marks["cpu"]
            await watcher
        finally:
            for p in procs:
                p.terminate()
                p.wait()
            await sim.stop()
    periods = daemon.drone.figures().period
    assert daemon.frames.pool is not None
    lat = sorted(daemon.frames.pool.stats.latencies_s)
    return {
        "clients": clients,
        "exit_code": code,
        "accepted": dict(daemon.summary.commands),
        "loop_period_ms": {
            "p50": round(1000 * periods.p50_s, 2),
            "p99": round(1000 * periods.p99_s, 2),
            "max": round(1000 * periods.max_s, 2),
        },
        "console_encoder_cpu_pct": round(100 * (daemon.console.encode_cpu_s - marks["enc"]) / wall, 1),
        "process_cpu_pct": round(100 * cpu / wall, 1),
        "frames_encoded_per_s": round((daemon.console.frames_encoded - marks["frames"]) / wall, 1),
        "classifier_latency_p50_ms": round(1000 * lat[len(lat) // 2], 1) if lat else None,
        "classified": daemon.frames.pool.stats.classified,
    }


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--clients", default="0,1,2")
    parser.add_argument("--seconds", type=float, default=40.0)
    parser.add_argument(
        "--max-frame-age-s",
        type=float,
        default=None,
        help="video.max_frame_age_s (on a loaded machine raise it, or the drone never takes off)",
    )
    args = parser.parse_args()
    for n in (int(x) for x in args.clients.split(",")):
        print(asyncio.run(_run(n, args.seconds, args.max_frame_age_s)), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
