"""PaVE: header layout, 64/68-byte headers, reassembly across any segmentation, resync, bounds."""

from __future__ import annotations

import random
import struct

import pytest

from gesture_daemon.ardrone import pave
from gesture_daemon.ardrone.errors import CommandValueError, PaveError


def hand_header(payload_size: int, frame_number: int, frame_type: int, header_size: int = 64) -> bytes:
    """A header written field by field from the SDK table (offsets in comments), independent of encode_pave."""
    h = bytearray(header_size)
    h[0:4] = b"PaVE"
    h[4] = 2  # version
    h[5] = 4  # codec H.264
    struct.pack_into("<H", h, 6, header_size)
    struct.pack_into("<I", h, 8, payload_size)
    struct.pack_into("<HHHH", h, 12, 640, 368, 640, 360)
    struct.pack_into("<II", h, 20, frame_number, frame_number * 33)
    h[28], h[29], h[30], h[31] = 1, 0, frame_type, 0
    struct.pack_into("<II", h, 32, 0x89ABCDEF, 0x2)
    struct.pack_into("<H", h, 40, 1)
    h[42], h[43], h[44], h[45] = 1, 0, 14 if frame_type == 1 else 0, 10 if frame_type == 1 else 0
    struct.pack_into("<I", h, 48, payload_size)
    if header_size == 68:
        h[52:68] = struct.pack("<Ifff", 2, 0.005, 0.023, 0.019)
    return bytes(h)


def frame(n: int, size: int = 500, header_size: int = 64, frame_type: int = 3) -> tuple[bytes, bytes]:
    payload = bytes((n * 7 + i) % 256 for i in range(size))
    return hand_header(size, n, frame_type, header_size) + payload, payload


def test_header_fields_per_reference_table() -> None:
    data, payload = frame(15, 300, frame_type=1)
    frames = pave.PaveParser().feed(data)
    assert len(frames) == 1
    h = frames[0].header
    assert (h.version, h.video_codec, h.header_size, h.payload_size) == (2, 4, 64, 300)
    assert (h.encoded_width, h.encoded_height, h.display_width, h.display_height) == (640, 368, 640, 360)
    assert (h.frame_number, h.timestamp_ms) == (15, 495)
    assert (h.total_chunks, h.chunk_index, h.frame_type, h.control) == (1, 0, 1, 0)
    assert h.stream_byte_position == (2 << 32) | 0x89ABCDEF
    assert (h.stream_id, h.total_slices, h.slice_index) == (1, 1, 0)
    assert (h.header1_size, h.header2_size, h.advertised_size) == (14, 10, 300)
    assert h.kind is pave.FrameType.IDR and h.keyframe
    assert h.extra == b""
    assert frames[0].payload == payload


def test_68_byte_header_is_honoured() -> None:
    data, payload = frame(3, 100, header_size=68)
    frames = pave.PaveParser().feed(data)
    assert len(frames) == 1
    assert frames[0].header.header_size == 68
    assert frames[0].payload == payload  # would include 4 header bytes if 64 were assumed
    assert frames[0].header.extra == data[64:68]


def test_decode_header_errors_are_typed() -> None:
    with pytest.raises(PaveError):
        pave.decode_header(b"PaVE")
    with pytest.raises(PaveError):
        pave.decode_header(b"XaVE" + bytes(60))
    bad = bytearray(hand_header(0, 1, 3))
    struct.pack_into("<H", bad, 6, 10)
    with pytest.raises(PaveError):
        pave.decode_header(bytes(bad))


def stream(n: int) -> tuple[bytes, list[bytes]]:
    parts, payloads = [], []
    for i in range(n):
        data, payload = frame(
            i, 50 + 37 * i, header_size=68 if i % 3 == 2 else 64, frame_type=1 if i % 4 == 0 else 3
        )
        parts.append(data)
        payloads.append(payload)
    return b"".join(parts), payloads


def test_one_byte_at_a_time() -> None:
    blob, payloads = stream(8)
    parser = pave.PaveParser()
    out = []
    for b in blob:
        out.extend(parser.feed(bytes([b])))
    assert [f.payload for f in out] == payloads
    assert [f.header.frame_number for f in out] == list(range(8))
    assert parser.resyncs == 0 and parser.garbage_bytes == 0 and parser.frames == 8 and parser.buffered == 0


@pytest.mark.parametrize("seed", range(5))
def test_random_segmentation(seed: int) -> None:
    rng = random.Random(seed)
    blob, payloads = stream(12)
    parser = pave.PaveParser()
    out, i = [], 0
    while i < len(blob):
        n = rng.randint(1, 400)
        out.extend(parser.feed(blob[i : i + n]))
        i += n
    assert [f.payload for f in out] == payloads
    assert parser.resyncs == 0


def test_resync_after_garbage_counts_bytes_and_runs() -> None:
    a, pa = frame(1, 100)
    b, pb = frame(2, 100, header_size=68)
    c, pc = frame(3, 100)
    garbage1 = b"\x00\x01\x02PaV"  # 6 bytes, ends with a partial signature
    garbage2 = b"PaVE" + b"\xff" * 20  # a signature with an absurd header_size
    blob = garbage1 + a + garbage2 + b + c[:30] + c[30:]
    for chunk in (len(blob), 1, 7):
        parser = pave.PaveParser()
        out = []
        for i in range(0, len(blob), chunk):
            out.extend(parser.feed(blob[i : i + chunk]))
        assert [f.payload for f in out] == [pa, pb, pc]
        assert parser.garbage_bytes == len(garbage1) + len(garbage2)
        assert parser.resyncs == 2
        assert parser.frames == 3


def test_tail_of_cut_frame_then_new_stream() -> None:
    """A reconnect: the tail of a cut-off frame followed by a fresh stream resynchronises."""
    old, _ = frame(9, 1000)
    new, pnew = frame(0, 200, frame_type=1)
    parser = pave.PaveParser()
    out = parser.feed(old[300:] + new)
    assert [f.payload for f in out] == [pnew]
    assert parser.garbage_bytes == len(old) - 300
    assert parser.resyncs == 1


def test_oversized_payload_claim_is_garbage() -> None:
    huge = bytearray(hand_header(10, 1, 3))
    struct.pack_into("<I", huge, 8, 5 * 1024 * 1024)  # 5 MiB payload claim
    good, payload = frame(2, 64)
    parser = pave.PaveParser(max_buffer=4 * 1024 * 1024)
    out = parser.feed(bytes(huge) + good)
    assert [f.payload for f in out] == [payload]
    assert parser.resyncs == 1 and parser.garbage_bytes == 64
    assert parser.buffered == 0


def test_buffer_stays_bounded_on_endless_garbage() -> None:
    parser = pave.PaveParser(max_buffer=1 << 16)
    rng = random.Random(1)
    for _ in range(200):
        parser.feed(bytes(rng.getrandbits(8) for _ in range(1000)).replace(b"P", b"Q"))
        assert parser.buffered <= 3
    assert parser.garbage_bytes >= 199_000
    assert parser.resyncs == 1


def test_waiting_frame_bounded_by_max_buffer() -> None:
    parser = pave.PaveParser(max_buffer=10_000)
    data, payload = frame(1, 9000)
    assert parser.feed(data[:5000]) == []
    assert parser.buffered == 5000
    assert [f.payload for f in parser.feed(data[5000:])] == [payload]
    too_big, _ = frame(2, 10_000)
    assert parser.feed(too_big) == []
    assert parser.resyncs == 1
    assert parser.buffered < 10_000


def test_encode_pave_matches_hand_header_and_round_trips() -> None:
    payload = b"\x00\x00\x00\x01\x67" + bytes(95)
    ours = pave.encode_pave(
        payload, frame_number=15, timestamp_ms=495, frame_type=1, header1_size=14, header2_size=10
    )
    expected = bytearray(hand_header(100, 15, 1)) + payload
    struct.pack_into("<II", expected, 32, 0, 0)  # the hand header has a byte position; ours defaults to 0
    assert ours == bytes(expected)
    for hs in (64, 68, 100):
        data = pave.encode_pave(
            payload,
            frame_number=7,
            timestamp_ms=1234,
            frame_type=pave.FrameType.P,
            display_width=1280,
            display_height=720,
            encoded_width=1280,
            encoded_height=720,
            header_size=hs,
            stream_id=5,
            stream_byte_position=(3 << 32) | 5,
        )
        (f,) = pave.PaveParser().feed(data)
        h = f.header
        assert (h.header_size, h.payload_size, h.frame_number, h.timestamp_ms) == (hs, 100, 7, 1234)
        assert (h.display_width, h.display_height, h.encoded_width, h.encoded_height) == (
            1280,
            720,
            1280,
            720,
        )
        assert h.kind is pave.FrameType.P and not h.keyframe
        assert h.stream_id == 5 and h.stream_byte_position == (3 << 32) | 5
        assert f.payload == payload and len(h.extra) == hs - 64


def test_encode_pave_refuses_bad_fields() -> None:
    with pytest.raises(CommandValueError):
        pave.encode_pave(b"", frame_number=1, timestamp_ms=0, frame_type=3, header_size=60)
    with pytest.raises(CommandValueError):
        pave.encode_pave(b"", frame_number=-1, timestamp_ms=0, frame_type=3)
    with pytest.raises(CommandValueError):
        pave.encode_pave(b"", frame_number=1, timestamp_ms=0, frame_type=3, header_size=68, extra=b"x")
