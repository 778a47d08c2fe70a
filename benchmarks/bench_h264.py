"""Benchmark: H.264 decoding of the drone's 640x360 live stream with ``link.h264.H264Decoder``.

Owns: nothing but the measurement. Must not: be imported by the package or run in the test suite.
The clip is the simulator's operator camera (``synth.live.OperatorCamera``, 640x360 padded to the
drone's 640x368 encoded size), encoded once with libx264 Baseline at about the drone's bitrate
(1 Mbit/s, an IDR every 15 frames), wrapped in PaVE. Reported: frames/s of ``decode`` (H.264 decode
+ BGR conversion + crop), wall and CPU time per frame, and the share of one core needed at the
drone's 30 frames/s; also ``decode_backlog`` on 10-frame backlogs (skip to the newest IDR).
Run: ``.venv/bin/python benchmarks/bench_h264.py [--frames N] [--hd]`` (about 10 s on one core);
``--hd`` measures the 1280x720 stream (``drone.video_codec: h264_720p``, for far operators) instead.
"""

from __future__ import annotations

import argparse
import statistics
import time
from fractions import Fraction

import av
import numpy as np

from gesture_daemon.ardrone.pave import FrameType, PaveFrame, PaveParser, encode_pave
from gesture_daemon.link.h264 import H264Decoder
from gesture_daemon.synth.live import OperatorCamera

DRONE_FPS = 30.0


def make_stream(n: int, hd: bool = False) -> list[PaveFrame]:
    width, height, coded = (1280, 720, 720) if hd else (640, 360, 368)
    cam = OperatorCamera(width, height, seed=3)
    enc = av.CodecContext.create("libx264", "w")
    enc.width, enc.height, enc.pix_fmt = width, coded, "yuv420p"
    enc.time_base = Fraction(1, 30)
    enc.framerate = Fraction(30, 1)
    enc.gop_size = 15
    enc.max_b_frames = 0
    enc.bit_rate = 4_000_000 if hd else 1_000_000
    enc.options = {"preset": "veryfast", "tune": "zerolatency", "profile": "baseline", "keyint_min": "15"}
    blobs: list[bytes] = []
    gestures = ["palm", "fist", "go", "v_shape", "little_finger", "none"]
    for i in range(n):
        img = np.zeros((coded, width, 3), np.uint8)
        img[:height] = cam.frame(
            gestures[(i // 45) % len(gestures)], "well_lit", "cluttered", 1.5, i / DRONE_FPS
        )
        frame = av.VideoFrame.from_ndarray(img, format="bgr24")
        frame.pts = i
        for p in [*enc.encode(frame), *(enc.encode(None) if i == n - 1 else [])]:
            k = len(blobs)
            blobs.append(
                encode_pave(
                    bytes(p),
                    frame_number=k,
                    timestamp_ms=int(k * 1000 / DRONE_FPS),
                    frame_type=FrameType.IDR if p.is_keyframe else FrameType.P,
                    header1_size=1 if p.is_keyframe else 0,
                    display_width=width,
                    display_height=height,
                    encoded_width=width,
                    encoded_height=coded,
                )
            )
    return PaveParser().feed(b"".join(blobs))


def bench_decode(frames: list[PaveFrame], threads: int) -> tuple[float, float, int]:
    dec = H264Decoder(threads=threads)
    wall0, cpu0 = time.perf_counter(), time.process_time()
    n = 0
    for f in frames:
        n += len(dec.decode(f, 0.0))
    return time.perf_counter() - wall0, time.process_time() - cpu0, n


def bench_backlog(frames: list[PaveFrame], size: int) -> tuple[float, int, int]:
    dec = H264Decoder()
    wall0 = time.perf_counter()
    out = 0
    for i in range(0, len(frames), size):
        out += len(dec.decode_backlog([(f, 0.0) for f in frames[i : i + size]]))
    return time.perf_counter() - wall0, out, dec.skipped


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=450, help="frames in the clip (450 = 15 s of video)")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--hd", action="store_true", help="the 1280x720 stream (h264_720p)")
    args = ap.parse_args()
    t0 = time.perf_counter()
    frames = make_stream(args.frames, args.hd)
    kbps = sum(len(f.payload) for f in frames) * 8 / (len(frames) / DRONE_FPS) / 1000
    size = "1280x720" if args.hd else "640x368 -> 640x360"
    print(
        f"clip: {len(frames)} frames {size}, {kbps:.0f} kbit/s at 30 fps "
        f"(encoded in {time.perf_counter() - t0:.1f} s)"
    )
    for threads in (1, 2):
        walls, cpus = [], []
        for _ in range(args.repeats):
            wall, cpu, n = bench_decode(frames, threads)
            assert n == len(frames), (n, len(frames))
            walls.append(wall)
            cpus.append(cpu)
        wall, cpu = statistics.median(walls), statistics.median(cpus)
        fps = len(frames) / wall
        core_share = (cpu / len(frames)) * DRONE_FPS
        print(
            f"decode threads={threads}: {fps:7.1f} frames/s, {1000 * wall / len(frames):.2f} ms wall/frame, "
            f"{1000 * cpu / len(frames):.2f} ms CPU/frame -> {100 * core_share:.1f} % of a core at 30 fps"
        )
    wall, out, skipped = bench_backlog(frames, 10)
    print(f"decode_backlog(10): {len(frames) / wall:7.1f} input frames/s, {out} decoded, {skipped} skipped")


if __name__ == "__main__":
    main()
