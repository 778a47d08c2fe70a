"""Property tests: any bytes into the Tello parsers raise only their typed errors (or none)."""

from __future__ import annotations

import contextlib

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gesture_daemon.tello import commands as tc
from gesture_daemon.tello.errors import ReplyError, StateError
from gesture_daemon.tello.replies import Answered, Discarded, ReplyMatcher, classify_reply
from gesture_daemon.tello.state import encode_state, parse_state
from gesture_daemon.tello.video import DATAGRAM_SIZE, VideoReassembler, packetize

FAST = settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
LINE = (
    b"mid:-1;x:0;y:0;z:0;mpry:0,0,0;pitch:0;roll:5;yaw:-3;vgx:0;vgy:0;vgz:0;templ:44;temph:47;"
    b"tof:10;h:0;bat:87;baro:17.84;time:0;agx:10.00;agy:-98.00;agz:-988.00;\r\n"
)


def _parse_or_error(data: bytes) -> None:
    try:
        state = parse_state(data)
    except StateError:
        return
    assert 0 <= state.bat <= 100
    assert parse_state(encode_state(state)) == state


@FAST
@given(st.binary(max_size=1200))
def test_state_arbitrary_bytes(data: bytes) -> None:
    _parse_or_error(data)


@FAST
@given(st.text(alphabet="abmpxyz:;,-.0123456789\r\n ", max_size=300))
def test_state_arbitrary_near_text(text: str) -> None:
    _parse_or_error(text.encode())


@FAST
@given(st.lists(st.tuples(st.integers(0, len(LINE) - 1), st.integers(0, 255)), max_size=6))
def test_state_mutated_line(edits: list[tuple[int, int]]) -> None:
    data = bytearray(LINE)
    for pos, value in edits:
        data[pos] = value
    _parse_or_error(bytes(data))


@FAST
@given(st.binary(max_size=400))
def test_reply_arbitrary_bytes(data: bytes) -> None:
    with contextlib.suppress(ReplyError):
        classify_reply(data)


@FAST
@given(st.lists(st.tuples(st.binary(max_size=40), st.floats(0, 30)), max_size=20))
def test_matcher_survives_any_replies(replies: list[tuple[bytes, float]]) -> None:
    m = ReplyMatcher()
    m.submit(tc.sdk_mode(), 0.0)
    m.submit(tc.takeoff(), 0.0)
    for data, now in sorted(replies, key=lambda r: r[1]):
        for event in m.receive(data, now) + m.poll(now):
            assert not isinstance(event, Discarded) or event.reason
            assert not isinstance(event, Answered) or event.command.reply is not tc.ReplyKind.NONE
    assert m.queued + (m.waiting is not None) <= 2


@FAST
@given(st.lists(st.binary(max_size=DATAGRAM_SIZE + 20), max_size=30))
def test_video_arbitrary_datagrams(grams: list[bytes]) -> None:
    r = VideoReassembler(max_frame=8 * DATAGRAM_SIZE)
    for g in grams:
        for unit in r.feed(g):
            assert unit.data[:3] == b"\x00\x00\x01" or unit.data[:4] == b"\x00\x00\x00\x01"
        assert r.buffered <= 8 * DATAGRAM_SIZE + 1024


@FAST
@given(st.binary(min_size=1, max_size=5000), st.integers(0, 3))
def test_video_round_trip(body: bytes, skip: int) -> None:
    unit = b"\x00\x00\x00\x01\x41" + body
    r = VideoReassembler()
    grams = packetize(unit)
    out = [u.data for g in grams[skip:] + grams for u in r.feed(g)]
    assert out[-1] == unit
