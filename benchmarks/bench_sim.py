"""Benchmark: the simulator's CPU share of one core while a client flies it and reads everything.

Owns: nothing but the measurement. Must not: be imported by the package or run in the test suite.

The simulator runs as its own process (``gesture-daemon simulate`` on free ports) so its CPU time is
measured alone (``resource.getrusage(RUSAGE_CHILDREN)`` after it exits). This process is the client:
navdata bootstrap, a 30 Hz REF+PCMD loop with the drone hovering, and a TCP video reader that parses
PaVE frames (no decoding, to keep the client cheap). Two runs: demo navdata (15 Hz) and full navdata
(200 Hz), each with 30 frames/s H.264 at 640x360.

Run: ``.venv/bin/python benchmarks/bench_sim.py [--seconds 10] [--hd]`` (about 2 or 3 x (seconds + 6) s).
"""

from __future__ import annotations

import argparse
import asyncio
import os
import resource
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

from gesture_daemon.ardrone import at
from gesture_daemon.ardrone.navdata import StateFlag, decode_navdata
from gesture_daemon.ardrone.pave import PaveParser

HOST = "127.0.0.1"


def free_port(kind: int) -> int:
    with socket.socket(socket.AF_INET, kind) as s:
        s.bind((HOST, 0))
        return int(s.getsockname()[1])


def proc_cpu_s(pid: int) -> float:
    """utime + stime of a running process, from /proc (Linux)."""
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


async def client(
    ports: tuple[int, int, int, int], demo: bool, seconds: float, pid: int, hd: bool = False
) -> dict[str, float]:
    at_port, nav_port, video_port, _ = ports
    loop = asyncio.get_running_loop()
    nav = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    nav.bind((HOST, 0))
    nav.setblocking(False)
    cmd = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    enc = at.AtEncoder()

    def send(cmds: list[at.AtCommand]) -> None:
        for dg in enc.encode(cmds, loop.time()):
            cmd.sendto(dg, (HOST, at_port))

    deadline = loop.time() + 10.0
    while True:  # the child needs a moment to start and bind
        nav.sendto(b"\x01\x00\x00\x00", (HOST, nav_port))
        try:
            await asyncio.wait_for(loop.sock_recv(nav, 65535), 0.3)
            break
        except TimeoutError:
            if loop.time() > deadline:
                raise
    send([at.config("general:navdata_demo", "TRUE" if demo else "FALSE")])
    await asyncio.sleep(0.1)
    send([at.ctrl(at.CTRL_ACK)])
    if hd:  # 720p needs multiconfig: CONFIG_IDS right before the session-scoped key
        await asyncio.sleep(0.1)
        send([at.config_ids("4a1d0c3e", "6a7e5f21", "9c0b1d7a"), at.config("video:video_codec", 131)])
        await asyncio.sleep(0.1)
        send([at.ctrl(at.CTRL_ACK)])
    reader, writer = await asyncio.open_connection(HOST, video_port)
    parser = PaveParser()
    counts = {"navdata": 0.0, "frames": 0.0}

    async def at_loop() -> None:
        while True:
            send([at.ref(True), at.hover()])
            await asyncio.sleep(1 / 30)

    async def nav_loop() -> None:
        while True:
            data = await loop.sock_recv(nav, 65535)
            n = decode_navdata(data)
            if n.flag(StateFlag.NAVDATA_DEMO) == demo:
                counts["navdata"] += 1

    async def video_loop() -> None:
        while True:
            data = await reader.read(65536)
            if not data:
                return
            counts["frames"] += len(parser.feed(data))

    tasks = [asyncio.create_task(c()) for c in (at_loop, nav_loop, video_loop)]
    await asyncio.sleep(5.0)  # take off and settle into hover
    counts["navdata"] = counts["frames"] = 0.0
    cpu0, t0 = proc_cpu_s(pid), time.monotonic()
    await asyncio.sleep(seconds)
    cpu1, t1 = proc_cpu_s(pid), time.monotonic()
    rates = {k: v / seconds for k, v in counts.items()}
    rates["window_share"] = (cpu1 - cpu0) / (t1 - t0)
    for t in tasks:
        t.cancel()
    writer.close()
    nav.close()
    cmd.close()
    return rates


def run(demo: bool, seconds: float, hd: bool = False) -> None:
    ports = (
        free_port(socket.SOCK_DGRAM),
        free_port(socket.SOCK_DGRAM),
        free_port(socket.SOCK_STREAM),
        free_port(socket.SOCK_STREAM),
    )
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    env = dict(os.environ, PYTHONUNBUFFERED="1")
    child = subprocess.Popen(
        [sys.executable, "-m", "gesture_daemon.cli", "simulate", "--ports", ",".join(map(str, ports))],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        env=env,
    )
    start = time.monotonic()
    try:
        rates = asyncio.run(client(ports, demo, seconds, child.pid, hd))
    finally:
        child.send_signal(signal.SIGTERM)
        child.wait(10)
    wall = time.monotonic() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    mode = ("demo 15 Hz" if demo else "full 200 Hz") + (", video 1280x720" if hd else ", video 640x360")
    print(
        f"navdata {mode}: simulator CPU {100 * rates['window_share']:.1f}% of one core in the "
        f"{seconds:.0f} s hover window (/proc); {100 * cpu / wall:.1f}% over the whole {wall:.1f} s run "
        f"incl. start-up and take-off (getrusage); client saw {rates['navdata']:.1f} navdata/s, "
        f"{rates['frames']:.1f} video frames/s"
    )


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seconds", type=float, default=10.0, help="measured window per run (after 5 s settling)")
    p.add_argument("--hd", action="store_true", help="also measure 720p video (video:video_codec 131)")
    args = p.parse_args()
    run(True, args.seconds)
    run(False, args.seconds)
    if args.hd:
        run(True, args.seconds, hd=True)


if __name__ == "__main__":
    main()
