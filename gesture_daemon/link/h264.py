"""H.264 decoding of the drone's live stream with PyAV.

Owns: one libavcodec H.264 decoder per stream, the rule that nothing is decoded before the first
sync point (an IDR, or an I-frame with ``slice_index`` 0, carrying its SPS), recovery from corrupt
packets (counted; output is withheld until the next sync point), skipping a backlog to its newest
sync point, and the conversion to BGR ``numpy`` images cropped to the display size (the drone
encodes 640x368 and displays 640x360). Must not: touch sockets, the event loop or the clock; the
caller passes the arrival time. ``decode`` and ``decode_backlog`` hold a lock, so the daemon may call
them from a worker thread (``asyncio.to_thread``).

Theory of operation::

    state     frame                          action
    WAITING   not a sync point               skipped += 1, nothing decoded
    WAITING   sync point                     -> SYNCED, decode
    SYNCED    any                            decode; each picture -> DecodedFrame
    SYNCED    libav error / corrupt picture  errors += 1, fresh decoder -> WAITING
    any       HEADERS frame (SPS/PPS only)   kept; the next IDR/I slice 0 without in-band SPS is
                                             then a sync point and is decoded with them in front
"""

from __future__ import annotations

import threading
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import av
import numpy as np
import numpy.typing as npt

from gesture_daemon.annexb import nal_types
from gesture_daemon.ardrone.pave import FrameType, PaveFrame
from gesture_daemon.logs import get_logger

_SPS_NAL_TYPE = 7
_IDR_NAL_TYPE = 5
_MAX_HEADERS_SIZE = 4096

log = get_logger("link.h264")


@dataclass(frozen=True)
class DecodedFrame:
    """One decoded picture.

    ``image`` is BGR ``uint8`` of the display size (height, width, 3); ``drone_timestamp_ms`` is the
    PaVE timestamp; ``arrival_s`` is the caller's clock when the PaVE frame arrived; ``keyframe`` is
    True for pictures decoded from a sync point.
    """

    image: npt.NDArray[np.uint8]
    frame_number: int
    drone_timestamp_ms: int
    arrival_s: float
    keyframe: bool


def is_sync_point(frame: PaveFrame) -> bool:
    """True when decoding may start at ``frame``.

    The header must say IDR, or I with ``slice_index`` 0, and carry the SPS: ``header1_size`` > 0.
    A stream whose muxer leaves ``header1_size`` at 0 still syncs when the payload itself starts with
    an SPS and holds an IDR slice.
    """
    h = frame.header
    if h.frame_type == FrameType.IDR or (h.frame_type == FrameType.I and h.slice_index == 0):
        if h.header1_size > 0:
            return True
        types = nal_types(frame.payload, 8)
        return _SPS_NAL_TYPE in types and _IDR_NAL_TYPE in types
    return False


class H264Decoder:
    """Decode PaVE frames into BGR pictures; see the module docstring for the state table.

    Counters: ``decoded`` (pictures returned), ``errors`` (libav errors plus corrupt pictures),
    ``skipped`` (frames dropped while waiting for a sync point or skipped in a backlog), ``resets``
    (fresh decoder contexts after an error).
    """

    def __init__(self, *, threads: int = 1) -> None:
        self._threads = threads
        self._lock = threading.Lock()
        self._codec = self._new_codec()
        self._synced = False
        self._headers: bytes | None = None
        self.decoded = 0
        self.errors = 0
        self.skipped = 0
        self.resets = 0

    def _new_codec(self) -> Any:
        codec = av.CodecContext.create("h264", "r")
        codec.thread_count = self._threads
        return codec

    @property
    def synced(self) -> bool:
        """True once a sync point was decoded and no error happened since."""
        return self._synced

    def decode(self, frame: PaveFrame, arrival_s: float) -> list[DecodedFrame]:
        """Decode one PaVE frame; returns zero or more pictures (one per access unit, normally)."""
        with self._lock:
            return self._decode_locked(frame, arrival_s)

    def decode_backlog(self, frames: Sequence[tuple[PaveFrame, float]]) -> list[DecodedFrame]:
        """Decode a backlog of ``(frame, arrival_s)``, oldest first, skipping to its newest sync point.

        Everything before the last sync point in ``frames`` is dropped (counted in ``skipped``): the
        newest picture depends only on it and what follows. Without a sync point in the backlog every
        frame is decoded, since the P-frames need their predecessors.
        """
        with self._lock:
            start = 0
            for i in range(len(frames) - 1, -1, -1):
                f = frames[i][0]
                if is_sync_point(f):
                    start = i
                    break
                if f.header.keyframe:
                    if i > 0 and frames[i - 1][0].header.frame_type == FrameType.HEADERS:
                        start = i - 1  # keep the SPS/PPS frame that goes with it
                        break
                    if self._headers is not None:
                        start = i
                        break
            if start:
                self.skipped += start
                log.debug("h264_backlog_skipped", frames=start, kept=len(frames) - start)
                # The reference chain restarts at the sync point: anything already buffered is stale.
                self._synced = False
            out: list[DecodedFrame] = []
            for frame, arrival_s in frames[start:]:
                out.extend(self._decode_locked(frame, arrival_s))
            return out

    def _decode_locked(self, frame: PaveFrame, arrival_s: float) -> list[DecodedFrame]:
        h = frame.header
        if h.frame_type == FrameType.HEADERS:
            # SPS/PPS sent on their own (libavcodec rejects such a packet): keep them for the next
            # IDR / I slice 0, which then becomes a sync point and is fed with them in front
            if _SPS_NAL_TYPE in nal_types(frame.payload, 8):
                self._headers = bytes(frame.payload[:_MAX_HEADERS_SIZE])
            return []
        sync = is_sync_point(frame) or (self._headers is not None and h.keyframe)
        if not self._synced:
            if not sync:
                self.skipped += 1
                return []
            self._synced = True
            log.debug("h264_synced", frame_number=h.frame_number)
        payload = frame.payload
        if h.keyframe and self._headers is not None and not is_sync_point(frame):
            payload = self._headers + payload
        return self._feed(frame, payload, arrival_s, keyframe=sync)

    def _feed(
        self, frame: PaveFrame, payload: bytes, arrival_s: float, *, keyframe: bool
    ) -> list[DecodedFrame]:
        h = frame.header
        if not payload:
            # an empty packet would put libavcodec into draining (end of stream) mode
            self.skipped += 1
            return []
        try:
            pictures = self._codec.decode(av.Packet(bytes(payload)))
        except (av.FFmpegError, ValueError) as err:
            self._fail(h.frame_number, type(err).__name__)
            return []
        out: list[DecodedFrame] = []
        for picture in pictures:
            if picture.is_corrupt:
                self._fail(h.frame_number, "corrupt_picture")
                return []
            image = picture.to_ndarray(format="bgr24")
            dw, dh = h.display_width, h.display_height
            if 0 < dw <= image.shape[1] and 0 < dh <= image.shape[0]:
                image = image[:dh, :dw]
            out.append(
                DecodedFrame(
                    image=np.ascontiguousarray(image),
                    frame_number=h.frame_number,
                    drone_timestamp_ms=h.timestamp_ms,
                    arrival_s=arrival_s,
                    keyframe=keyframe,
                )
            )
        self.decoded += len(out)
        return out

    def _fail(self, frame_number: int, reason: str) -> None:
        # a fresh context: nothing of the damaged reference chain survives into the next sync point
        self.errors += 1
        self._synced = False
        self._codec = self._new_codec()
        self.resets += 1
        log.info("h264_decode_error", frame_number=frame_number, reason=reason, errors=self.errors)
