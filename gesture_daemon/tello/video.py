"""Tello video framing (UDP 11111): 1460-byte datagrams into H.264 access units, and back.

Owns: the framing rule of the drone's raw H.264 stream (datagrams of ``DATAGRAM_SIZE`` bytes, a
shorter one ends a frame), holding the short SPS/PPS datagrams that precede a key frame so they go out
in front of it, resynchronisation after loss, the bounds on a frame and on the parameter sets, and
``packetize`` for the simulator. Must not: open sockets, read clocks, decode H.264 (``link/h264.py``
does).

Theory of operation (one reassembler per stream)::

    feed(datagram)
      len > DATAGRAM_SIZE         garbage: the frame being built is dropped, resync
      appended; len == SIZE       wait for more (frame > max_frame: dropped, resync)
      len <  SIZE                 the frame ends:
          first datagram lacked an Annex-B start code   its head was lost: dropped (resync)
          only SPS/PPS                                  held, put in front of the next frame
          otherwise                                     AccessUnit (keyframe when it holds an IDR)
    resync: everything up to the next short datagram is dropped (no start code → no frame)

Lost datagrams inside a frame cannot be seen (no sequence numbers): the decoder reports the corrupt
picture and waits for the next sync point.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

from gesture_daemon.annexb import nal_spans, nal_types, start_code_at

__all__ = [
    "DATAGRAM_SIZE",
    "DEFAULT_MAX_FRAME",
    "AccessUnit",
    "VideoReassembler",
    "nal_types",
    "packetize",
]

DATAGRAM_SIZE = 1460
#: A key frame is ~35 kB; anything past this without a short datagram is a broken stream.
DEFAULT_MAX_FRAME = 512 * 1024
_MAX_PARAMS = 1024
_SPS, _PPS, _IDR = 7, 8, 5


@dataclass(frozen=True)
class AccessUnit:
    """One frame of H.264 (Annex-B), SPS/PPS in front when they came before it.

    ``keyframe``: it holds an IDR slice; ``has_parameters``: it holds an SPS (a decoder can start
    here); ``datagrams``: how many datagrams it was carried in (held parameter sets included).
    """

    data: bytes
    keyframe: bool
    has_parameters: bool
    datagrams: int


class VideoReassembler:
    """Datagrams in, ``AccessUnit`` out; see the module docstring. Never raises on any bytes."""

    def __init__(self, max_frame: int = DEFAULT_MAX_FRAME) -> None:
        if max_frame < DATAGRAM_SIZE:
            raise ValueError(f"max_frame must be at least {DATAGRAM_SIZE}")
        self._max_frame = max_frame
        self._buf = bytearray()
        self._count = 0
        self._params = bytearray()
        self._params_count = 0
        self._discarding = False
        self.counters = {
            "datagrams": 0,
            "frames": 0,
            "dropped_bytes": 0,
            "resyncs": 0,
            "oversized_datagrams": 0,
            "oversized_frames": 0,
        }

    @property
    def buffered(self) -> int:
        return len(self._buf) + len(self._params)

    def reset(self) -> None:
        """Forget everything (a new stream: after ``streamon`` or a link loss)."""
        self._drop_partial()
        self._params.clear()
        self._params_count = 0
        self._discarding = False

    def _drop_partial(self) -> None:
        self.counters["dropped_bytes"] += len(self._buf)
        self._buf.clear()
        self._count = 0

    def _resync(self) -> None:
        self._drop_partial()
        self.counters["resyncs"] += 1
        self._discarding = True

    def feed(self, datagram: bytes) -> list[AccessUnit]:
        """One datagram; returns the access unit it completes, if any."""
        self.counters["datagrams"] += 1
        if len(datagram) > DATAGRAM_SIZE:
            self.counters["oversized_datagrams"] += 1
            self.counters["dropped_bytes"] += len(datagram)
            self._resync()
            return []
        ends = len(datagram) < DATAGRAM_SIZE
        if self._discarding:
            self.counters["dropped_bytes"] += len(datagram)
            if ends:
                self._discarding = False
            return []
        if len(self._buf) + len(datagram) > self._max_frame:
            self.counters["oversized_frames"] += 1
            self.counters["dropped_bytes"] += len(datagram)
            self._resync()
            if ends:
                self._discarding = False
            return []
        self._buf += datagram
        self._count += 1
        if not ends:
            return []
        return self._end_frame()

    def _end_frame(self) -> list[AccessUnit]:
        frame, count = bytes(self._buf), self._count
        self._buf.clear()
        self._count = 0
        if not frame:
            return []
        if not start_code_at(frame, 0):
            self.counters["dropped_bytes"] += len(frame)
            self.counters["resyncs"] += 1
            return []
        types = nal_types(frame)
        if types and all(t in (_SPS, _PPS) for t in types):
            if len(self._params) + len(frame) > _MAX_PARAMS:
                self.counters["dropped_bytes"] += len(self._params)
                self._params.clear()
                self._params_count = 0
            self._params += frame
            self._params_count += count
            return []
        data = bytes(self._params) + frame
        count += self._params_count
        self._params.clear()
        self._params_count = 0
        all_types = nal_types(data)
        self.counters["frames"] += 1
        return [AccessUnit(data, _IDR in all_types, _SPS in all_types, count)]


def _split_parameter_sets(unit: bytes) -> Iterator[bytes]:
    """``unit`` as the drone sends it: each leading SPS/PPS NAL on its own, then the rest."""
    rest = unit
    while True:
        sc = start_code_at(rest, 0)
        if not sc or len(rest) <= sc or (rest[sc] & 0x1F) not in (_SPS, _PPS):
            break
        nxt = next(nal_spans(rest, 1)).end
        if nxt >= len(rest):
            break
        yield rest[:nxt]
        rest = rest[nxt:]
    if rest:
        yield rest


def packetize(unit: bytes) -> list[bytes]:
    """Datagrams carrying one access unit the way a Tello does (SPS and PPS in short datagrams of
    their own, then 1460-byte pieces, the last one shorter: an empty one when the size divides)."""
    out: list[bytes] = []
    for part in _split_parameter_sets(unit):
        for i in range(0, len(part), DATAGRAM_SIZE):
            out.append(part[i : i + DATAGRAM_SIZE])
        if len(part) % DATAGRAM_SIZE == 0:
            out.append(b"")
    return out
