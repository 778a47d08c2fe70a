"""Benchmark: how soon the panic button acts: exec of ``gesture-daemon ctl land`` to its first land REF.

Owns: nothing but the measurement. Must not: be imported by the package or run in the test suite.
A UDP socket on loopback stands in for the drone's AT port (nothing answers on the navdata port,
which ``land`` does not wait for); the clock starts just before the process is spawned and stops
when the first datagram holding ``AT*REF=<seq>,290717696`` (land, no emergency) arrives; the
process is then killed, and its CPU time up to that moment is reported too (steadier than the wall
time on a busy machine).
Run: ``.venv/bin/python benchmarks/bench_ctl_start.py [--runs 5]`` (a few seconds). The target
(issue #12) is 0.3 s, best of 5. Also prints ``python -c pass`` for the interpreter's own start-up.
"""

from __future__ import annotations

import argparse
import os
import re
import socket
import statistics
import subprocess
import sys
import time
from pathlib import Path

LAND_REF = re.compile(rb"AT\*REF=\d+,290717696\r")
TARGET_S = 0.3


def _command() -> list[str]:
    script = Path(sys.executable).with_name("gesture-daemon")
    if script.exists():
        return [str(script)]  # the console script, as a person types it
    return [sys.executable, "-m", "gesture_daemon.cli"]


def one_run(timeout_s: float = 10.0) -> tuple[float, float]:
    """Wall seconds from spawning ``ctl land`` to its first land REF on our socket, and the CPU
    seconds (user + system) the process had used by then (it is killed on that datagram)."""
    at_sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    at_sock.bind(("127.0.0.1", 0))
    nav_sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)  # a silent navdata port
    nav_sock.bind(("127.0.0.1", 0))
    at_sock.settimeout(timeout_s)
    cmd = [
        *_command(),
        *("ctl", "land", "--host", "127.0.0.1", "--timeout", "5"),
        *("--at-port", str(at_sock.getsockname()[1]), "--navdata-port", str(nav_sock.getsockname()[1])),
    ]
    env = {**os.environ, "GESTURE_DAEMON_RUN_DIR": "/nonexistent-bench-run-dir"}
    start = time.perf_counter()
    proc = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        while True:
            data = at_sock.recv(65536)
            if LAND_REF.search(data):
                wall = time.perf_counter() - start
                proc.kill()
                _, _, usage = os.wait4(proc.pid, 0)
                proc.returncode = -9
                return wall, usage.ru_utime + usage.ru_stime
    finally:
        if proc.returncode is None:
            proc.kill()
            proc.wait()
        at_sock.close()
        nav_sock.close()


def python_start() -> tuple[float, float]:
    start = time.perf_counter()
    proc = subprocess.Popen([sys.executable, "-c", "pass"])
    _, _, usage = os.wait4(proc.pid, 0)
    proc.returncode = 0
    return time.perf_counter() - start, usage.ru_utime + usage.ru_stime


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5)
    args = parser.parse_args()
    runs = [one_run() for _ in range(args.runs)]
    bare = [python_start() for _ in range(args.runs)]
    walls = [w for w, _ in runs]
    best = min(walls)
    print(
        f"ctl land: exec -> first land REF: best {1000 * best:.0f} ms, median {1000 * statistics.median(walls):.0f} ms"
        f" (runs: {', '.join(f'{1000 * w:.0f}' for w in walls)})"
    )
    print(f"          CPU used by then: best {1000 * min(c for _, c in runs):.0f} ms")
    print(
        f"python -c pass: best {1000 * min(w for w, _ in bare):.0f} ms wall, "
        f"{1000 * min(c for _, c in bare):.0f} ms CPU (how loaded the machine is)"
    )
    print(
        f"target {1000 * TARGET_S:.0f} ms (best of {args.runs}): {'met' if best <= TARGET_S else 'NOT met'}"
    )


if __name__ == "__main__":
    main()
