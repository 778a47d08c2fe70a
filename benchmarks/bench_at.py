"""Benchmark: AT command encoding rate (commands/s) and parsing rate, as the 30 Hz loop uses them.

Owns: nothing but the measurement. Must not: be imported by the package or run in the test suite.
Run: ``.venv/bin/python benchmarks/bench_at.py`` (about 4 s on one core).
"""

from __future__ import annotations

import time
from collections.abc import Callable

from gesture_daemon.ardrone import at


def rate(fn: Callable[[], object], per_call: int, seconds: float = 1.0) -> float:
    n, start = 0, time.perf_counter()
    deadline = start + seconds
    while True:
        for _ in range(200):
            fn()
        n += 200 * per_call
        now = time.perf_counter()
        if now >= deadline:
            return n / (now - start)


def main() -> None:
    enc = at.AtEncoder()
    clock = iter(i * 0.03 for i in range(10**9))

    def tick() -> list[bytes]:  # one command-loop tick: build REF + PCMD, number and pack them
        return enc.encode([at.ref(True), at.pcmd(0.1, -0.2, 0.0, 0.3)], next(clock))

    print(f"REF+PCMD tick (construct + encode): {rate(tick, 2):,.0f} commands/s")
    cmds = [at.ref(True), at.pcmd(0.1, -0.2, 0.0, 0.3)] * 10
    print(
        f"encode prebuilt commands: {rate(lambda: enc.encode(cmds, next(clock)), len(cmds)):,.0f} commands/s"
    )
    print(f"float_to_int: {rate(lambda: at.float_to_int(0.25), 1):,.0f} calls/s")
    datagram = b"".join(at.AtEncoder().encode([*cmds, at.config("leds:leds_anim", "9,1073741824,3")], 0.0))
    n = len(at.parse_datagram(datagram)[0])
    print(
        f"parse_datagram ({len(datagram)} B, {n} commands): {rate(lambda: at.parse_datagram(datagram), n):,.0f} commands/s"
    )


if __name__ == "__main__":
    main()
