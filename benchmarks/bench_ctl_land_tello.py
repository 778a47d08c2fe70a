"""Benchmark: how soon the Tello panic button acts: exec of ``gesture-daemon ctl land`` to its first
datagram (``command``) and to its first ``land``, with ``--model tello`` and with a Tello config.

Owns: nothing but the measurement. Must not: be imported by the package or run in the test suite.
A UDP socket on loopback stands in for the Tello's command port (nothing answers, nothing sends
state: ``land`` does not wait for either); the clock starts just before the process is spawned and
stops at the first datagram, then at the first ``land``; the process is then killed. The config
variant writes a temporary file (``drone.model: tello`` and the socket's address) and removes it.
Run: ``.venv/bin/python benchmarks/bench_ctl_land_tello.py [--runs 5]`` (a few seconds), on a quiet
machine. The target (issue #23) is 0.3 s to the first datagram, best of 5.
"""

from __future__ import annotations

import argparse
import os
import socket
import statistics
import subprocess
import tempfile
import time

from bench_ctl_start import TARGET_S, _command, python_start


def one_run(variant: str, timeout_s: float = 10.0) -> tuple[float, float]:
    """Wall seconds from spawning ``ctl land`` to its first datagram and to its first ``land``."""
    drone = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    drone.bind(("127.0.0.1", 0))
    drone.settimeout(timeout_s)
    state = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)  # a free state port for ctl to bind
    state.bind(("127.0.0.1", 0))
    state_port = state.getsockname()[1]
    state.close()
    port = drone.getsockname()[1]
    words = ["ctl", "land", "--timeout", "5"]
    config = None
    if variant == "config":
        fd, config = tempfile.mkstemp(suffix=".yaml")
        with os.fdopen(fd, "w") as f:
            f.write(
                f"drone:\n  model: tello\n  host: 127.0.0.1\n  command_port: {port}\n  state_port: {state_port}\n"
            )
        words += ["--config", config]
    else:
        words += ["--model", "tello", "--host", "127.0.0.1", "--at-port", str(port)]
        words += ["--navdata-port", str(state_port)]
    env = {**os.environ, "GESTURE_DAEMON_RUN_DIR": "/nonexistent-bench-run-dir"}
    start = time.perf_counter()
    proc = subprocess.Popen(
        [*_command(), *words], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL
    )
    first = None
    try:
        while True:
            data = drone.recv(4096)
            now = time.perf_counter() - start
            if first is None:
                first = now
            if data == b"land":
                return first, now
    finally:
        proc.kill()
        proc.wait()
        drone.close()
        if config is not None:
            os.unlink(config)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5)
    args = parser.parse_args()
    for variant in ("model", "config"):
        runs = [one_run(variant) for _ in range(args.runs)]
        firsts = [f for f, _ in runs]
        best = min(firsts)
        label = "--model tello" if variant == "model" else "--config (tello)"
        print(
            f"ctl land {label}: exec -> first datagram: best {1000 * best:.0f} ms, "
            f"median {1000 * statistics.median(firsts):.0f} ms; -> first land: best "
            f"{1000 * min(land for _, land in runs):.0f} ms; "
            f"target {1000 * TARGET_S:.0f} ms: {'met' if best <= TARGET_S else 'NOT met'}"
        )
    bare = [python_start() for _ in range(args.runs)]
    print(f"python -c pass: best {1000 * min(w for w, _ in bare):.0f} ms wall (how loaded the machine is)")


if __name__ == "__main__":
    main()
