"""Video reassembly: byte fixtures shaped like the drone's datagrams, loss and garbage."""

from __future__ import annotations

from gesture_daemon.tello.video import DATAGRAM_SIZE, VideoReassembler, nal_types, packetize

SPS = b"\x00\x00\x00\x01\x67\x4d\x40\x28"  # 8 bytes, as the drone's short datagram
PPS = b"\x00\x00\x00\x01\x68\xee\x3c\x80\x12\x34\x56\x78\x9a"  # 13 bytes
IDR = b"\x00\x00\x00\x01\x65" + bytes(range(256)) * 140  # ~35 kB
P_FRAME = b"\x00\x00\x00\x01\x41" + bytes(range(7, 200)) * 52  # ~10 kB


def key_unit() -> bytes:
    return SPS + PPS + IDR


def test_packetize_like_the_drone() -> None:
    grams = packetize(key_unit())
    assert [len(g) for g in grams[:2]] == [8, 13]
    assert all(len(g) == DATAGRAM_SIZE for g in grams[2:-1])
    assert len(grams[-1]) < DATAGRAM_SIZE
    assert b"".join(grams) == key_unit()
    p = packetize(P_FRAME)
    assert len(p) == len(P_FRAME) // DATAGRAM_SIZE + 1


def test_packetize_exact_multiple_ends_with_empty_datagram() -> None:
    unit = b"\x00\x00\x00\x01\x41" + bytes(DATAGRAM_SIZE * 2 - 5)
    grams = packetize(unit)
    assert [len(g) for g in grams] == [DATAGRAM_SIZE, DATAGRAM_SIZE, 0]


def feed_all(r: VideoReassembler, grams: list[bytes]) -> list[bytes]:
    out = []
    for g in grams:
        out += [u.data for u in r.feed(g)]
    return out


def test_reassembles_key_and_p_frames_with_parameters_in_front() -> None:
    r = VideoReassembler()
    units = []
    for g in packetize(key_unit()) + packetize(P_FRAME):
        units += r.feed(g)
    assert [u.data for u in units] == [key_unit(), P_FRAME]
    assert units[0].keyframe and units[0].has_parameters and not units[1].keyframe
    assert units[0].datagrams == len(packetize(key_unit()))
    assert nal_types(units[0].data)[:3] == (7, 8, 5)
    assert r.counters["frames"] == 2 and r.counters["resyncs"] == 0


def test_resync_after_losing_the_head_of_a_frame() -> None:
    r = VideoReassembler()
    grams = packetize(P_FRAME)
    out = feed_all(r, grams[1:] + packetize(P_FRAME))
    assert out == [P_FRAME]
    assert r.counters["resyncs"] == 1 and r.counters["dropped_bytes"] == len(P_FRAME) - DATAGRAM_SIZE


def test_lost_short_datagram_merges_two_frames() -> None:
    r = VideoReassembler()
    a, b = packetize(P_FRAME), packetize(P_FRAME)
    out = feed_all(r, a[:-1] + b)
    assert out == [P_FRAME[: len(P_FRAME) - len(a[-1])] + P_FRAME]


def test_oversized_datagram_resyncs_to_next_boundary() -> None:
    r = VideoReassembler()
    grams = packetize(P_FRAME)
    out = feed_all(r, [*grams[:2], bytes(2000), *grams[2:], *packetize(P_FRAME)])
    assert out == [P_FRAME]
    assert r.counters["oversized_datagrams"] == 1


def test_frame_size_is_bounded() -> None:
    r = VideoReassembler(max_frame=4 * DATAGRAM_SIZE)
    big = b"\x00\x00\x00\x01\x41" + bytes(10 * DATAGRAM_SIZE)
    out = feed_all(r, packetize(big) + packetize(P_FRAME[: 3 * DATAGRAM_SIZE]))
    assert out == [P_FRAME[: 3 * DATAGRAM_SIZE]]
    assert r.counters["oversized_frames"] == 1
    assert r.buffered == 0


def test_parameter_sets_are_bounded() -> None:
    r = VideoReassembler()
    for _ in range(500):
        assert r.feed(SPS) == []
    assert r.buffered <= 1024
    (unit,) = r.feed(P_FRAME[:100])
    assert unit.data.endswith(P_FRAME[:100]) and len(unit.data) <= 1024 + 100


def test_reset_forgets_partial_frame() -> None:
    r = VideoReassembler()
    grams = packetize(P_FRAME)
    feed_all(r, grams[:3])
    r.reset()
    assert r.buffered == 0
    assert feed_all(r, packetize(P_FRAME)) == [P_FRAME]
