"""PaVE framing of the AR.Drone 2.0 video stream (TCP 5555).

Owns: the ``parrot_video_encapsulation_t`` header (SDK 2.0 ``video_encapsulation.h``, packed,
little-endian, 64 bytes or 68 on some 2.0 firmware: ``header_size`` is always honoured), frame
reassembly across arbitrary TCP segmentation, resynchronisation on the next ``PaVE`` signature after
garbage, a bounded buffer, and an encoder producing headers the parser reads back. Must not: open
sockets, read clocks, import asyncio, decode H.264 (``link/h264.py`` does).

Theory of operation (one parser per TCP connection)::

    feed(bytes) ─▶ buffer ─▶ scan for "PaVE" (bytes before it are garbage: counted, one resync per run)
                          ─▶ header sane? (header_size 64..max, header+payload <= max_buffer)
                               no  ─▶ drop the "P" and rescan (resync)
                               yes ─▶ wait for header_size + payload_size bytes ─▶ PaveFrame
"""

from __future__ import annotations

import struct
from dataclasses import dataclass
from enum import IntEnum

from gesture_daemon.ardrone.errors import CommandValueError, PaveError
from gesture_daemon.logs import get_logger

__all__ = [
    "DEFAULT_MAX_BUFFER",
    "MAX_HEADER_SIZE",
    "PAVE_HEADER_SIZE",
    "PAVE_SIGNATURE",
    "FrameType",
    "PaveFrame",
    "PaveHeader",
    "PaveParser",
    "VideoCodec",
    "decode_header",
    "encode_pave",
]

_log = get_logger("ardrone.pave")

PAVE_SIGNATURE = b"PaVE"
PAVE_HEADER_SIZE = 64
#: Largest header_size we accept; real drones send 64 or 68.
MAX_HEADER_SIZE = 256
#: Default bound on one frame (header + payload); a larger header claim is garbage.
DEFAULT_MAX_BUFFER = 4 * 1024 * 1024

# signature, version, codec, header_size, payload_size, enc w/h, disp w/h, frame_number, timestamp,
# total_chunks, chunk_index, frame_type, control, byte pos lw/uw, stream_id, total_slices, slice_index,
# header1_size, header2_size, reserved2 (2 bytes), advertised_size, reserved3 (12 bytes)
_HEADER = struct.Struct("<4sBBHIHHHHIIBBBBIIHBBBB2sI12s")
assert _HEADER.size == PAVE_HEADER_SIZE


class FrameType(IntEnum):
    """``frame_type``: 1 IDR (SPS/PPS + I slice), 2 I, 3 P, 4 headers only (0 = unknown)."""

    UNKNOWN = 0
    IDR = 1
    I = 2  # noqa: E741 - the SDK's name
    P = 3
    HEADERS = 4


class VideoCodec(IntEnum):
    """``video_codec``: 4 is H.264 (MPEG4_AVC)."""

    UNKNOWN = 0
    VLIB = 1
    P264 = 2
    MPEG4_VISUAL = 3
    MPEG4_AVC = 4


@dataclass(frozen=True, slots=True)
class PaveHeader:
    """Every field of the 64-byte header, plus ``extra``: the bytes between 64 and ``header_size``."""

    version: int
    video_codec: int
    header_size: int
    payload_size: int
    encoded_width: int
    encoded_height: int
    display_width: int
    display_height: int
    frame_number: int
    timestamp_ms: int
    total_chunks: int
    chunk_index: int
    frame_type: int
    control: int
    stream_byte_position_lw: int
    stream_byte_position_uw: int
    stream_id: int
    total_slices: int
    slice_index: int
    header1_size: int
    header2_size: int
    reserved2: bytes
    advertised_size: int
    reserved3: bytes
    extra: bytes = b""

    @property
    def stream_byte_position(self) -> int:
        return (self.stream_byte_position_uw << 32) | self.stream_byte_position_lw

    @property
    def kind(self) -> FrameType:
        """``frame_type`` as an enum (UNKNOWN for values outside the table)."""
        try:
            return FrameType(self.frame_type)
        except ValueError:
            return FrameType.UNKNOWN

    @property
    def keyframe(self) -> bool:
        """True for an IDR or I frame starting at slice 0 (a decoder may start here)."""
        return self.frame_type in (FrameType.IDR, FrameType.I) and self.slice_index == 0


@dataclass(frozen=True, slots=True)
class PaveFrame:
    """One reassembled frame: its header and exactly ``header.payload_size`` payload bytes."""

    header: PaveHeader
    payload: bytes


def decode_header(data: bytes | bytearray | memoryview) -> PaveHeader:
    """Decode a header from the start of ``data`` (at least ``header_size`` bytes); raises ``PaveError``."""
    if len(data) < PAVE_HEADER_SIZE:
        raise PaveError(f"PaVE header needs 64 bytes, got {len(data)}")
    v = _HEADER.unpack_from(data, 0)
    if v[0] != PAVE_SIGNATURE:
        raise PaveError(f"bad PaVE signature {bytes(v[0])!r}")
    header_size = v[3]
    if not PAVE_HEADER_SIZE <= header_size <= MAX_HEADER_SIZE:
        raise PaveError(f"PaVE header_size {header_size} outside 64..{MAX_HEADER_SIZE}")
    if len(data) < header_size:
        raise PaveError(f"PaVE header_size {header_size} but only {len(data)} bytes")
    return PaveHeader(
        version=v[1],
        video_codec=v[2],
        header_size=header_size,
        payload_size=v[4],
        encoded_width=v[5],
        encoded_height=v[6],
        display_width=v[7],
        display_height=v[8],
        frame_number=v[9],
        timestamp_ms=v[10],
        total_chunks=v[11],
        chunk_index=v[12],
        frame_type=v[13],
        control=v[14],
        stream_byte_position_lw=v[15],
        stream_byte_position_uw=v[16],
        stream_id=v[17],
        total_slices=v[18],
        slice_index=v[19],
        header1_size=v[20],
        header2_size=v[21],
        reserved2=v[22],
        advertised_size=v[23],
        reserved3=v[24],
        extra=bytes(data[PAVE_HEADER_SIZE:header_size]),
    )


class PaveParser:
    """Reassembles PaVE frames from TCP bytes cut anywhere; never raises on bad input.

    ``max_buffer`` bounds one frame (header + payload): a header claiming more is treated as garbage.
    The buffer holds at most one frame in progress plus whatever one ``feed`` brought. Counters:
    ``frames`` (emitted), ``resyncs`` (times we had to skip bytes to find a signature), ``garbage_bytes``.
    """

    def __init__(self, max_buffer: int = DEFAULT_MAX_BUFFER) -> None:
        if max_buffer < MAX_HEADER_SIZE:
            raise CommandValueError(f"max_buffer {max_buffer} is smaller than a header")
        self.max_buffer = max_buffer
        self._buf = bytearray()
        self._skipping = False
        self.frames = 0
        self.resyncs = 0
        self.garbage_bytes = 0

    @property
    def buffered(self) -> int:
        """Bytes waiting for the rest of their frame."""
        return len(self._buf)

    def reset(self) -> None:
        """Forget buffered bytes (for a new connection; counters are kept)."""
        self._buf.clear()
        self._skipping = False

    def _discard(self, n: int, reason: str) -> None:
        if n <= 0:
            return
        del self._buf[:n]
        self.garbage_bytes += n
        if not self._skipping:
            self._skipping = True
            self.resyncs += 1
            _log.info("pave_resync", reason=reason, resyncs=self.resyncs)

    def feed(self, data: bytes | bytearray | memoryview) -> list[PaveFrame]:
        """Add received bytes; return every frame now complete, in order."""
        buf = self._buf
        buf += data
        frames: list[PaveFrame] = []
        while buf:
            if not buf.startswith(PAVE_SIGNATURE):
                i = buf.find(PAVE_SIGNATURE)
                if i < 0:
                    # keep a tail that could be the start of a signature split across feeds
                    keep = 0
                    for k in (3, 2, 1):
                        if len(buf) >= k and PAVE_SIGNATURE.startswith(bytes(buf[-k:])):
                            keep = k
                            break
                    self._discard(len(buf) - keep, "no_signature")
                    break
                self._discard(i, "garbage_before_signature")
            if len(buf) < 12:
                break
            header_size, payload_size = struct.unpack_from("<HI", buf, 6)
            if not PAVE_HEADER_SIZE <= header_size <= MAX_HEADER_SIZE:
                self._discard(1, "bad_header_size")
                continue
            total = header_size + payload_size
            if total > self.max_buffer:
                self._discard(1, "payload_too_large")
                continue
            if len(buf) < total:
                break
            header = decode_header(bytes(buf[:header_size]))
            payload = bytes(buf[header_size:total])
            del buf[:total]
            self._skipping = False
            self.frames += 1
            frames.append(PaveFrame(header, payload))
        return frames


def encode_pave(
    payload: bytes,
    *,
    frame_number: int,
    timestamp_ms: int,
    frame_type: int,
    display_width: int = 640,
    display_height: int = 360,
    encoded_width: int = 640,
    encoded_height: int = 368,
    header_size: int = 64,
    header1_size: int = 0,
    header2_size: int = 0,
    stream_id: int = 1,
    stream_byte_position: int = 0,
    slice_index: int = 0,
    control: int = 0,
    extra: bytes | None = None,
) -> bytes:
    """A PaVE header (64 bytes, or ``header_size`` with ``extra`` / zero filling) followed by ``payload``.

    Version 2, codec H.264, one chunk, one slice, ``advertised_size`` = payload size, as captures show.
    """
    if not PAVE_HEADER_SIZE <= header_size <= MAX_HEADER_SIZE:
        raise CommandValueError(f"header_size {header_size} outside 64..{MAX_HEADER_SIZE}")
    fill = bytes(header_size - PAVE_HEADER_SIZE) if extra is None else bytes(extra)
    if len(fill) != header_size - PAVE_HEADER_SIZE:
        raise CommandValueError(f"extra must be {header_size - PAVE_HEADER_SIZE} bytes, got {len(fill)}")
    try:
        head = _HEADER.pack(
            PAVE_SIGNATURE,
            2,
            VideoCodec.MPEG4_AVC,
            header_size,
            len(payload),
            encoded_width,
            encoded_height,
            display_width,
            display_height,
            frame_number,
            timestamp_ms,
            1,
            0,
            frame_type,
            control,
            stream_byte_position & 0xFFFFFFFF,
            stream_byte_position >> 32,
            stream_id,
            1,
            slice_index,
            header1_size,
            header2_size,
            b"\x00\x00",
            len(payload),
            bytes(12),
        )
    except struct.error as exc:
        raise CommandValueError(f"PaVE header field out of range: {exc}") from exc
    return head + fill + bytes(payload)
