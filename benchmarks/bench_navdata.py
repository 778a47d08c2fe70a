"""Benchmark: navdata decoding rate (packets/s) for demo and full-mode packets.

Owns: nothing but the measurement. Must not: be imported by the package or run in the test suite.
The drone sends about 15 packets/s in demo mode and 200/s in full mode; the figures printed here show
the headroom. Run: ``.venv/bin/python benchmarks/bench_navdata.py`` (about 5 s on one core).
"""

from __future__ import annotations

import time
from collections.abc import Callable

from gesture_daemon.ardrone import navdata as nd

# Option sizes of a captured fw 2.4.x full-mode packet (tag 27 = GPS, 216 B), plus tags 28 and 29.
FULL_SIZES = {
    0: 148, 1: 8, 2: 52, 3: 46, 4: 16, 5: 12, 6: 88, 7: 16, 8: 24, 9: 76, 10: 56, 11: 16, 12: 44, 13: 92,
    14: 108, 15: 364, 16: 328, 17: 8, 18: 40, 19: 65, 20: 12, 21: 18, 22: 75, 23: 56, 24: 72, 25: 32,
    26: 8, 27: 216, 28: 24, 29: 40,
}  # fmt: skip

DEMO = nd.Demo(4, 0, 73, 1500.0, -2500.0, 179000.0, 812, 10.0, -20.0, 30.0)


def demo_packet() -> bytes:
    return nd.encode_navdata(1 << 10, 1, 0, [(0, nd.encode_demo(DEMO)), (16, bytes(324))])


def full_packet() -> bytes:
    opts: list[tuple[int, bytes]] = []
    for tag, size in FULL_SIZES.items():
        if tag == 0:
            opts.append((0, nd.encode_demo(DEMO)))
        elif tag == 1:
            opts.append((1, nd.encode_time(12.5)))
        elif tag == 26:
            opts.append((26, nd.encode_wifi(nd.Wifi(1))))
        else:
            opts.append((tag, bytes(size - 4)))
    return nd.encode_navdata(0, 1, 0, opts)


def rate(fn: Callable[[], object], seconds: float = 1.0) -> float:
    n, start = 0, time.perf_counter()
    deadline = start + seconds
    while True:
        for _ in range(200):
            fn()
        n += 200
        now = time.perf_counter()
        if now >= deadline:
            return n / (now - start)


def main() -> None:
    demo, full = demo_packet(), full_packet()
    assert nd.decode_navdata(full).checksum_ok and nd.decode_navdata(demo).demo == DEMO
    print(f"demo packet {len(demo)} B: {rate(lambda: nd.decode_navdata(demo)):,.0f} packets/s")
    print(
        f"full packet {len(full)} B ({len(FULL_SIZES)} options): {rate(lambda: nd.decode_navdata(full)):,.0f} packets/s"
    )
    blob = full * 200
    per_blob = rate(lambda: sum(1 for _ in nd.iter_navdata_stream(blob)), seconds=1.0)
    print(f"stream of full packets: {per_blob * 200:,.0f} packets/s")
    seq = nd.NavdataSequence()
    counter = iter(range(10**9))
    print(f"NavdataSequence.accept: {rate(lambda: seq.accept(next(counter), False)):,.0f} calls/s")
    print(f"encode full packet: {rate(full_packet):,.0f} packets/s")


if __name__ == "__main__":
    main()
