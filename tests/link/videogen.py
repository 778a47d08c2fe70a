"""Real H.264 test streams: PyAV libx264 (Baseline, no B-frames, like the drone) wrapped in PaVE."""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import av
import numpy as np
import numpy.typing as npt

from gesture_daemon.ardrone.pave import FrameType, encode_pave


@dataclass(frozen=True)
class EncodedFrame:
    """One access unit as the drone would send it."""

    data: bytes
    keyframe: bool
    sps_size: int
    pps_size: int


def sample_image(i: int, width: int = 640, height: int = 368) -> npt.NDArray[np.uint8]:
    """A frame whose content depends on ``i``: a moving white bar on a grey ramp, bottom rows red."""
    img = np.zeros((height, width, 3), np.uint8)
    img[:, :, 1] = np.linspace(0, 200, width, dtype=np.uint8)[None, :]
    x = (i * 16) % (width - 48)
    img[: height - 8, x : x + 48] = 255
    img[height - 8 :, :] = (0, 0, 255)  # the 8 rows the display crop removes
    return img


def _nal_sizes(data: bytes) -> dict[int, int]:
    """Size (start code included) of the first NAL of each type in an Annex-B access unit."""
    starts: list[tuple[int, int]] = []
    i = data.find(b"\x00\x00\x01")
    while i >= 0:
        begin = i - 1 if i > 0 and data[i - 1] == 0 else i
        starts.append((begin, i + 3))
        i = data.find(b"\x00\x00\x01", i + 3)
    sizes: dict[int, int] = {}
    for k, (begin, body) in enumerate(starts):
        end = starts[k + 1][0] if k + 1 < len(starts) else len(data)
        sizes.setdefault(data[body] & 0x1F, end - begin)
    return sizes


def encode_clip(n: int, *, gop: int = 15, width: int = 640, height: int = 368) -> list[EncodedFrame]:
    """``n`` access units of Baseline H.264 with an IDR every ``gop`` frames (SPS/PPS in band)."""
    enc = av.CodecContext.create("libx264", "w")
    enc.width = width
    enc.height = height
    enc.pix_fmt = "yuv420p"
    enc.time_base = Fraction(1, 30)
    enc.framerate = Fraction(30, 1)
    enc.gop_size = gop
    enc.max_b_frames = 0
    enc.options = {
        "preset": "ultrafast",
        "tune": "zerolatency",
        "profile": "baseline",
        "keyint_min": str(gop),
    }
    out: list[EncodedFrame] = []

    def collect(packets: list[av.Packet]) -> None:
        for p in packets:
            data = bytes(p)
            sizes = _nal_sizes(data)
            out.append(EncodedFrame(data, bool(p.is_keyframe), sizes.get(7, 0), sizes.get(8, 0)))

    for i in range(n):
        frame = av.VideoFrame.from_ndarray(sample_image(i, width, height), format="bgr24")
        frame.pts = i
        collect(enc.encode(frame))
    collect(enc.encode(None))
    return out


def pave_frames(
    clip: list[EncodedFrame],
    *,
    header_size: int = 64,
    first_number: int = 0,
    set_header_sizes: bool = True,
) -> list[bytes]:
    """Wrap each access unit in a PaVE header (IDR or P, numbered, 33 ms apart)."""
    out: list[bytes] = []
    for k, f in enumerate(clip):
        n = first_number + k
        out.append(
            encode_pave(
                f.data,
                frame_number=n,
                timestamp_ms=n * 33,
                frame_type=FrameType.IDR if f.keyframe else FrameType.P,
                header_size=header_size,
                header1_size=f.sps_size if set_header_sizes else 0,
                header2_size=f.pps_size if set_header_sizes else 0,
            )
        )
    return out
