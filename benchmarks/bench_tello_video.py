"""Benchmark: the Tello video path from the last datagram of a frame to the decoded picture.

Owns: nothing but the measurement. Must not: be imported by the package or run in the test suite.
The clip is the simulator's operator camera at the Tello's 960x720, encoded once with the simulator's
encoder (``sim.video_encoder.H264Encoder``, an IDR every 30 frames) and cut into 1460-byte datagrams
(``tello.video.packetize``). Timed per frame, in process (no sockets): every datagram of the frame
through ``VideoReassembler.feed``, the access unit as a PaVE frame (``link.tello_link.as_pave_frame``)
through ``H264Decoder.decode`` to the BGR picture. Reported: p50 / p95 / max of last-datagram to
picture, and of reassembly alone.
Run: ``.venv/bin/python benchmarks/bench_tello_video.py [--frames N]`` (a few seconds on one core).
"""

from __future__ import annotations

import argparse
import statistics
import time

from gesture_daemon.link.h264 import H264Decoder
from gesture_daemon.link.tello_link import as_pave_frame
from gesture_daemon.sim.tello_server import GOP, TELLO_VIDEO
from gesture_daemon.sim.video_encoder import H264Encoder
from gesture_daemon.stats import percentile
from gesture_daemon.synth.live import OperatorCamera
from gesture_daemon.tello.video import VideoReassembler, packetize


def pct(values: list[float], q: float) -> float:
    value = percentile(values, 100.0 * q)
    return float("nan") if value is None else value


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--frames", type=int, default=150)
    args = ap.parse_args()
    cam = OperatorCamera(TELLO_VIDEO.display_width, TELLO_VIDEO.display_height, seed=3)
    enc = H264Encoder(TELLO_VIDEO, fps=30, gop=GOP)
    clip = []
    for i in range(args.frames):
        image = cam.frame("palm", "well_lit", "clear", 1.7, i / 30.0)
        clip.append(packetize(enc.encode(image, force_idr=i % GOP == 0).payload))
    enc.close()
    reassembler = VideoReassembler()
    decoder = H264Decoder()
    total: list[float] = []
    reassembly: list[float] = []
    sizes = [len(g) for grams in clip for g in grams]
    for number, grams in enumerate(clip):
        for g in grams[:-1]:
            reassembler.feed(g)
        t0 = time.perf_counter()
        (unit,) = reassembler.feed(grams[-1])
        t1 = time.perf_counter()
        pictures = decoder.decode(as_pave_frame(unit, number, t0), t0)
        t2 = time.perf_counter()
        assert len(pictures) == 1 and pictures[0].image.shape == (720, 960, 3)
        reassembly.append(t1 - t0)
        total.append(t2 - t0)
    print(
        f"frames {len(total)}, datagrams {len(sizes)} (max {max(sizes)} B, "
        f"{len(sizes) / len(total):.1f} per frame)"
    )
    print(
        "last datagram -> decoded 960x720 picture: "
        f"p50 {1000 * statistics.median(total):.2f} ms, p95 {1000 * pct(total, 0.95):.2f} ms, "
        f"max {1000 * max(total):.2f} ms"
    )
    print(
        f"reassembly alone: p50 {1e6 * statistics.median(reassembly):.1f} us, "
        f"p95 {1e6 * pct(reassembly, 0.95):.1f} us"
    )


if __name__ == "__main__":
    main()
