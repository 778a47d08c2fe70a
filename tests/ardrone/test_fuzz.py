"""Property tests: arbitrary bytes into every parser raise (or report) only our typed errors."""

from __future__ import annotations

import math
import struct

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gesture_daemon.ardrone import at, pave
from gesture_daemon.ardrone import navdata as nd
from gesture_daemon.ardrone.errors import AtParseError, CommandValueError, NavdataError, PaveError

FAST = settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])

DEMO = nd.Demo(4, 0, 80, 1.0, 2.0, 3.0, 1000, 0.0, 0.0, 0.0)


def valid_packet(seq: int) -> bytes:
    return nd.encode_navdata(
        1 << 10, seq, 0, [(0, nd.encode_demo(DEMO)), (1, nd.encode_time(seq / 10)), (27, bytes(212))]
    )


# ---------------------------------------------------------------------------------- navdata


def _decode_or_error(data: bytes) -> None:
    try:
        pkt = nd.decode_navdata(data)
    except NavdataError:
        return
    assert isinstance(pkt, nd.Navdata)
    assert len(pkt.state_dict()) == 32


@FAST
@given(st.binary(max_size=600))
def test_decode_arbitrary_bytes(data: bytes) -> None:
    _decode_or_error(data)


@FAST
@given(st.sampled_from([0x55667788, 0x55667789]), st.binary(max_size=400))
def test_decode_magic_then_arbitrary(magic: int, rest: bytes) -> None:
    _decode_or_error(struct.pack("<I", magic) + rest)


@FAST
@given(st.integers(1, 1000), st.lists(st.tuples(st.integers(0, 700), st.integers(0, 255)), max_size=8))
def test_decode_mutated_valid_packet(seq: int, edits: list[tuple[int, int]]) -> None:
    data = bytearray(valid_packet(seq))
    for pos, value in edits:
        data[pos % len(data)] = value
    _decode_or_error(bytes(data))
    _decode_or_error(bytes(data[: len(data) - (edits[0][0] % len(data) if edits else 0)]))


@FAST
@given(st.lists(st.tuples(st.integers(0, 40), st.binary(max_size=60)), max_size=6))
def test_decode_random_option_structures_with_good_checksum(opts: list[tuple[int, bytes]]) -> None:
    """Well-framed packets whose known options may be too short: NavdataError or a decoded packet."""
    data = nd.encode_navdata(0, 1, 0, opts)
    try:
        pkt = nd.decode_navdata(data)
    except NavdataError:
        return
    assert pkt.checksum_ok
    assert [(o.tag, o.payload) for o in pkt.options] == opts


@FAST
@given(st.binary(max_size=800))
def test_stream_arbitrary_bytes(blob: bytes) -> None:
    for item in nd.iter_navdata_stream(blob):
        assert isinstance(item, nd.Navdata | NavdataError)


_NO_MAGIC = st.binary(max_size=40).map(lambda b: b.replace(b"\x88", b"\x00").replace(b"\x89", b"\x00"))


@FAST
@given(st.lists(st.tuples(_NO_MAGIC, st.integers(1, 10_000)), min_size=1, max_size=5))
def test_stream_recovers_every_packet_between_garbage(parts: list[tuple[bytes, int]]) -> None:
    blob = b"".join(g + valid_packet(seq) for g, seq in parts)
    packets = [i for i in nd.iter_navdata_stream(blob) if isinstance(i, nd.Navdata)]
    assert [p.sequence for p in packets] == [seq for _, seq in parts]
    assert all(p.checksum_ok and p.demo == DEMO for p in packets)


@FAST
@given(st.integers(0, 2**32 - 1), st.integers(0, 2**32 - 1), st.integers(0, 2**32 - 1))
def test_navdata_header_round_trip(state: int, seq: int, vision: int) -> None:
    pkt = nd.decode_navdata(nd.encode_navdata(state, seq, vision, []))
    assert (pkt.state, pkt.sequence, pkt.vision_flag, pkt.checksum_ok) == (state, seq, vision, True)
    assert sum(pkt.state_dict().values()) == bin(state).count("1")


# ---------------------------------------------------------------------------------- PaVE


@FAST
@given(st.lists(st.binary(max_size=300), max_size=20))
def test_pave_arbitrary_chunks(chunks: list[bytes]) -> None:
    parser = pave.PaveParser(max_buffer=4096)
    for chunk in chunks:
        for f in parser.feed(chunk):
            assert len(f.payload) == f.header.payload_size
            assert f.header.header_size >= 64
        assert parser.buffered <= 4096 + len(chunk)


@FAST
@given(st.lists(st.binary(max_size=300), max_size=20))
def test_pave_signature_then_arbitrary(chunks: list[bytes]) -> None:
    parser = pave.PaveParser(max_buffer=4096)
    for chunk in chunks:
        parser.feed(b"PaVE" + chunk)
    assert parser.buffered <= 4096 + 304


@FAST
@given(st.binary(max_size=300))
def test_pave_decode_header_arbitrary(data: bytes) -> None:
    for candidate in (data, b"PaVE" + data):
        try:
            h = pave.decode_header(candidate)
        except PaveError:
            continue
        assert 64 <= h.header_size <= len(candidate)


_NO_P = st.binary(max_size=50).map(lambda b: b.replace(b"P", b"_"))


@FAST
@given(
    st.lists(st.tuples(_NO_P, st.binary(max_size=200), st.sampled_from([64, 68])), min_size=1, max_size=6),
    st.lists(st.integers(1, 120), min_size=1, max_size=30),
)
def test_pave_recovers_frames_between_garbage_any_split(
    parts: list[tuple[bytes, bytes, int]], cuts: list[int]
) -> None:
    blob = b"".join(
        g + pave.encode_pave(p, frame_number=i, timestamp_ms=i, frame_type=3, header_size=hs)
        for i, (g, p, hs) in enumerate(parts)
    )
    parser = pave.PaveParser()
    out, pos, k = [], 0, 0
    while pos < len(blob):
        n = cuts[k % len(cuts)]
        out.extend(parser.feed(blob[pos : pos + n]))
        pos, k = pos + n, k + 1
    assert [f.payload for f in out] == [p for _, p, _ in parts]
    assert [f.header.header_size for f in out] == [hs for _, _, hs in parts]
    assert parser.garbage_bytes == sum(len(g) for g, _, _ in parts)


# ---------------------------------------------------------------------------------- AT


@FAST
@given(st.binary(max_size=1100))
def test_parse_datagram_arbitrary_bytes(data: bytes) -> None:
    cmds, errors = at.parse_datagram(data)
    assert all(isinstance(e, AtParseError) for e in errors)
    for c in cmds:
        assert c.seq >= 0 and c.name.startswith(tuple("ABCDEFGHIJKLMNOPQRSTUVWXYZ"))
        for i in range(len(c.args) + 1):
            try:
                c.int_arg(i)
                c.float_arg(i)
            except AtParseError:
                pass


_SAFE_TEXT = st.text(st.characters(min_codepoint=32, max_codepoint=126, exclude_characters='"'), max_size=30)


@FAST
@given(st.lists(st.tuples(st.sampled_from(["general", "video", "leds"]), _SAFE_TEXT), max_size=30))
def test_config_round_trip_through_parser(items: list[tuple[str, str]]) -> None:
    cmds = [at.config(f"{section}:k{i}", value) for i, (section, value) in enumerate(items)]
    datagrams = at.AtEncoder().encode(cmds, 0.0)
    parsed = []
    for d in datagrams:
        assert len(d) <= at.MAX_DATAGRAM
        got, errors = at.parse_datagram(d)
        assert errors == []
        parsed.extend(got)
    assert [(p.seq, p.args) for p in parsed] == [(i + 1, c.args) for i, c in enumerate(cmds)]


_ANY_FLOAT = st.floats(allow_nan=True, allow_infinity=True)


@FAST
@given(_ANY_FLOAT, _ANY_FLOAT, _ANY_FLOAT, _ANY_FLOAT)
def test_pcmd_any_float(roll: float, pitch: float, gaz: float, yaw: float) -> None:
    values = (roll, pitch, gaz, yaw)
    try:
        cmd = at.pcmd(*values)
    except CommandValueError as exc:
        bad = [n for n, v in zip(("roll", "pitch", "gaz", "yaw"), values) if not math.isfinite(v)]
        assert bad and bad[0] in str(exc)
        return
    assert all(math.isfinite(v) for v in values)
    decoded = [at.int_to_float(int(a)) for a in cmd.args[1:]]
    for v, d in zip(values, decoded):
        assert -1.0 <= d <= 1.0
        assert math.isclose(d, min(1.0, max(-1.0, v)), rel_tol=1e-6, abs_tol=1e-38)


_MAGICKY = st.lists(
    st.sampled_from([b"\x88\x77\x66\x55", b"\x89\x77\x66\x55", b"\xff\xff\x08\x00", b"\x00", b"\x10"]),
    max_size=12,
).map(b"".join)


@FAST
@given(st.lists(st.tuples(_MAGICKY, st.integers(1, 50), st.integers(0, 400)), min_size=1, max_size=5))
def test_stream_with_magic_laden_garbage_and_cuts(parts: list[tuple[bytes, int, int]]) -> None:
    """Garbage made of magics and checksum tags, packets cut anywhere: only Navdata or NavdataError."""
    blob = b"".join(g + valid_packet(seq)[: cut or None] for g, seq, cut in parts)
    items = list(nd.iter_navdata_stream(blob))
    assert all(isinstance(i, nd.Navdata | NavdataError) for i in items)
    whole = [seq for _, seq, cut in parts if cut == 0]
    got = [i.sequence for i in items if isinstance(i, nd.Navdata) and i.checksum_ok and i.demo == DEMO]
    assert set(whole) <= set(got)


_PAVEY = st.lists(st.sampled_from([b"PaVE", b"P", b"a", b"\x40\x00", b"\x44\x00", b"\x00"]), max_size=30).map(
    b"".join
)


@FAST
@given(st.lists(st.tuples(_PAVEY, st.binary(max_size=100)), min_size=1, max_size=5), st.integers(1, 64))
def test_pave_with_signature_laden_garbage(parts: list[tuple[bytes, bytes]], cut: int) -> None:
    blob = b"".join(g + pave.encode_pave(p, frame_number=1, timestamp_ms=0, frame_type=3) for g, p in parts)
    parser = pave.PaveParser(max_buffer=1 << 16)
    out = []
    for i in range(0, len(blob), cut):
        out.extend(parser.feed(blob[i : i + cut]))
    for f in out:
        assert len(f.payload) == f.header.payload_size
    assert parser.buffered <= (1 << 16) + cut
