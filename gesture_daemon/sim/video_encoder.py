"""H.264 encoding for the simulated front camera, as the AR.Drone 2.0 encodes it (PyAV libx264).

Owns: one libx264 encoder per video session, set up like the drone's live stream: Baseline profile,
no B-frames, low-latency settings (``tune=zerolatency``, one thread, no lookahead), an IDR every
``gop`` frames with SPS and PPS in front of it, P-frames in between, Annex-B output. It pads the
display picture (e.g. 640x360) to the encoded size (640x368) and strips the SEI x264 adds, so an IDR
payload is exactly SPS, PPS, IDR slice (``EncodedFrame.sps_size``/``pps_size`` feed the PaVE
``header1_size``/``header2_size``). Must not: touch sockets or know about PaVE framing.

Blocking: ``encode`` burns CPU; call it from a worker thread (``asyncio.to_thread``).
"""

from __future__ import annotations

import contextlib
from dataclasses import dataclass
from fractions import Fraction

import av
import numpy as np
import numpy.typing as npt

from gesture_daemon.annexb import split_nals
from gesture_daemon.errors import InternalError

NAL_SLICE = 1
NAL_IDR = 5
NAL_SEI = 6
NAL_SPS = 7
NAL_PPS = 8


@dataclass(frozen=True)
class VideoMode:
    """A live stream mode: the display picture and the encoded (macroblock-aligned) size."""

    codec: int
    display_width: int
    display_height: int
    encoded_width: int
    encoded_height: int
    stream_id: int


H264_360P = VideoMode(
    codec=0x81, display_width=640, display_height=360, encoded_width=640, encoded_height=368, stream_id=1
)
H264_720P = VideoMode(
    codec=0x83, display_width=1280, display_height=720, encoded_width=1280, encoded_height=720, stream_id=2
)


def mode_for_codec(codec: int) -> VideoMode:
    """The stream mode for a ``video:video_codec`` value: 131 (0x83) is 720p, anything else 360p."""
    return H264_720P if codec == H264_720P.codec else H264_360P


@dataclass(frozen=True)
class EncodedFrame:
    """One encoded picture as the drone would send it."""

    payload: bytes  # Annex-B NAL units
    keyframe: bool
    sps_size: int  # bytes of the SPS NAL (with its start code) at the front, 0 on P-frames
    pps_size: int


class H264Encoder:
    """A libx264 encoder for one stream mode. ``encode(image, force_idr)`` gives one frame."""

    def __init__(
        self, mode: VideoMode = H264_360P, *, fps: int = 30, gop: int = 15, bitrate: int = 1_000_000
    ):
        self.mode = mode
        self.fps = fps
        self.gop = gop
        ctx = av.CodecContext.create("libx264", "w")
        assert isinstance(ctx, av.VideoCodecContext)
        ctx.width = mode.encoded_width
        ctx.height = mode.encoded_height
        ctx.pix_fmt = "yuv420p"
        ctx.time_base = Fraction(1, fps)
        ctx.framerate = Fraction(fps, 1)
        ctx.gop_size = gop
        ctx.max_b_frames = 0
        ctx.bit_rate = bitrate
        ctx.options = {
            "preset": "ultrafast",
            "tune": "zerolatency",
            "profile": "baseline",
            "forced-idr": "1",
            "x264-params": (
                "keyint=infinite:scenecut=0:bframes=0:repeat-headers=1:annexb=1"
                ":threads=1:sliced-threads=0:rc-lookahead=0:sync-lookahead=0"
            ),
        }
        self._ctx = ctx
        self._pts = 0
        self._pad: npt.NDArray[np.uint8] | None = None

    def _padded(self, image: npt.NDArray[np.uint8]) -> npt.NDArray[np.uint8]:
        m = self.mode
        h, w = image.shape[:2]
        if (w, h) == (m.encoded_width, m.encoded_height):
            return image
        if self._pad is None:
            self._pad = np.zeros((m.encoded_height, m.encoded_width, 3), np.uint8)
        self._pad[: min(h, m.encoded_height), : min(w, m.encoded_width)] = image[
            : m.encoded_height, : m.encoded_width
        ]
        return self._pad

    def encode(self, image: npt.NDArray[np.uint8], *, force_idr: bool = False) -> EncodedFrame:
        """Encode one BGR picture of the display size; ``force_idr`` makes it an IDR."""
        frame = av.VideoFrame.from_ndarray(np.ascontiguousarray(self._padded(image)), format="bgr24")
        frame = frame.reformat(format="yuv420p")
        frame.pts = self._pts
        if force_idr:
            frame.pict_type = av.video.frame.PictureType.I
        self._pts += 1
        packets = self._ctx.encode(frame)
        if not packets:
            raise InternalError("libx264 buffered a frame despite zero-latency settings")
        data = b"".join(bytes(p) for p in packets)
        nals = [n for n in split_nals(data) if (n[4] & 0x1F) != NAL_SEI]
        types = [n[4] & 0x1F for n in nals]
        keyframe = NAL_IDR in types
        sps = next((len(n) for n in nals if n[4] & 0x1F == NAL_SPS), 0)
        pps = next((len(n) for n in nals if n[4] & 0x1F == NAL_PPS), 0)
        if keyframe:
            # SPS, PPS, then the slices: the order the drone sends and header1/header2 describe.
            nals.sort(key=lambda n: {NAL_SPS: 0, NAL_PPS: 1}.get(n[4] & 0x1F, 2))
        return EncodedFrame(b"".join(nals), keyframe, sps if keyframe else 0, pps if keyframe else 0)

    def close(self) -> None:
        with contextlib.suppress(av.error.FFmpegError, ValueError):
            self._ctx.encode(None)
