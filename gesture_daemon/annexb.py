"""H.264 Annex-B byte streams: where each NAL unit starts, its type, the stream cut into units.

Owns: the one scan for start codes (``00 00 01``, and ``00 00 00 01`` whose leading zero belongs
to the start code, not to the unit before) that the AR.Drone's PaVE frames (``link.h264``), the
Tello's datagrams (``tello.video``) and the simulator's encoder (``sim.video_encoder``) share;
sans-IO, bytes in and positions out. Must not: parse slices or parameter sets, or decode.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

START_CODE_3 = b"\x00\x00\x01"
START_CODE_4 = b"\x00\x00\x00\x01"


@dataclass(frozen=True)
class NalSpan:
    """One NAL unit in a stream: its start code at ``start``, its header byte at ``header``, and
    the unit running up to ``end`` (the next unit's start code, or the end of the data)."""

    start: int
    header: int
    end: int


def start_code_at(data: bytes | bytearray, i: int) -> int:
    """Length of the start code at ``i`` (3 or 4), or 0 when there is none."""
    if data[i : i + 3] == START_CODE_3:
        return 3
    if data[i : i + 4] == START_CODE_4:
        return 4
    return 0


def nal_spans(data: bytes | bytearray, limit: int | None = None) -> Iterator[NalSpan]:
    """The NAL units of ``data`` in order (at most ``limit``); bytes before the first start code
    belong to no unit."""
    starts: list[tuple[int, int]] = []
    i = data.find(START_CODE_3)
    while i >= 0 and (limit is None or len(starts) <= limit):
        starts.append((i - 1 if i > 0 and data[i - 1] == 0 else i, i + 3))
        i = data.find(START_CODE_3, i + 3)
    for k, (start, header) in enumerate(starts[:limit]):
        end = starts[k + 1][0] if k + 1 < len(starts) else len(data)
        yield NalSpan(start, header, end)


def nal_types(data: bytes | bytearray, limit: int = 32) -> tuple[int, ...]:
    """The ``nal_unit_type`` of the first ``limit`` units (a start code at the very end has none)."""
    return tuple(data[s.header] & 0x1F for s in nal_spans(data, limit) if s.header < len(data))


def split_nals(data: bytes) -> list[bytes]:
    """``data`` cut into its NAL units, each given a 4-byte start code."""
    return [START_CODE_4 + data[s.header : s.end] for s in nal_spans(data)]
