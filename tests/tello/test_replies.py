"""Reply classification and the matcher, on timelines of bytes and times."""

from __future__ import annotations

from collections.abc import Sequence

import pytest

from gesture_daemon.tello import commands as tc
from gesture_daemon.tello.errors import ReplyError
from gesture_daemon.tello.replies import (
    Answered,
    Discarded,
    Rejected,
    ReplyMatcher,
    ReplyType,
    Sent,
    Superseded,
    TimedOut,
    classify_reply,
)

#: The 32-byte binary packet some drones answer the first ``command`` with (shape as reported).
BINARY_FIRST_REPLY = bytes([0xCC, 0x18, 0x01, 0xB9, 0x88, 0x56]) + bytes(26)


@pytest.mark.parametrize(
    ("data", "kind", "text"),
    [
        (b"ok", ReplyType.OK, "ok"),
        (b"OK", ReplyType.OK, "OK"),
        (b"ok\r\n", ReplyType.OK, "ok"),
        (b"error", ReplyType.ERROR, "error"),
        (b"error Motor stop", ReplyType.ERROR, "error Motor stop"),
        (b"error Not joystick", ReplyType.ERROR, "error Not joystick"),
        (b"error Auto land", ReplyType.ERROR, "error Auto land"),
        (b"error No valid imu", ReplyType.ERROR, "error No valid imu"),
        (b"error Run timeout", ReplyType.ERROR, "error Run timeout"),
        (b"out of range", ReplyType.ERROR, "out of range"),
        (b"unknown command: sdk?", ReplyType.ERROR, "unknown command: sdk?"),
        (b"87\r\n", ReplyType.VALUE, "87"),
        (b"0TQZH77ED00NCH", ReplyType.VALUE, "0TQZH77ED00NCH"),
    ],
)
def test_classify(data: bytes, kind: ReplyType, text: str) -> None:
    reply = classify_reply(data)
    assert reply.type is kind and reply.text == text
    assert reply.ok == (kind is ReplyType.OK)


def test_classify_binary_packet() -> None:
    assert classify_reply(BINARY_FIRST_REPLY).type is ReplyType.BINARY


@pytest.mark.parametrize("data", [b"", b"\xff\xfe", b"\r\n", b"ok\x07", b"x" * 300])
def test_classify_garbage(data: bytes) -> None:
    with pytest.raises(ReplyError):
        classify_reply(data)


def sent(events: Sequence[object]) -> list[str]:
    return [e.command.text for e in events if isinstance(e, Sent)]


def test_one_outstanding_fifo() -> None:
    m = ReplyMatcher()
    assert sent(m.submit(tc.sdk_mode(), 0.0)) == ["command"]
    assert sent(m.submit(tc.streamon(), 0.1)) == []
    assert sent(m.submit(tc.read("battery?"), 0.2)) == []
    assert m.datagrams() == [b"command"]
    events = m.receive(b"ok", 0.3)
    assert isinstance(events[0], Answered) and events[0].command.text == "command"
    assert events[0].elapsed_s == pytest.approx(0.3)
    assert sent(events) == ["streamon"]
    events = m.receive(b"ok", 0.4)
    assert sent(events) == ["battery?"]
    events = m.receive(b"87", 0.5)
    assert isinstance(events[0], Answered) and events[0].reply.text == "87"
    assert m.idle()
    assert m.datagrams() == [b"streamon", b"battery?"]


def test_rc_never_waits_and_never_blocks() -> None:
    m = ReplyMatcher()
    m.submit(tc.takeoff(), 0.0)
    events = m.submit(tc.rc(0, 0, 0, 0), 0.1)
    assert sent(events) == ["rc 0 0 0 0"]
    assert m.waiting is not None and m.waiting.text == "takeoff"
    assert m.datagrams() == [b"takeoff", b"rc 0 0 0 0"]
    m2 = ReplyMatcher()
    m2.submit(tc.rc(1, 2, 3, 4), 0.0)
    assert m2.idle()


def test_takeoff_waits_twenty_seconds() -> None:
    m = ReplyMatcher()
    m.submit(tc.takeoff(), 0.0)
    assert m.poll(19.9) == []
    events = m.receive(b"ok", 19.95)
    assert isinstance(events[0], Answered) and events[0].command.text == "takeoff"


def test_timeout_then_late_reply_not_matched_to_next() -> None:
    m = ReplyMatcher(late_guard_s=1.0)
    m.submit(tc.stop(), 0.0)
    m.submit(tc.streamon(), 0.1)
    events = m.poll(7.0)
    assert isinstance(events[0], TimedOut) and events[0].command.text == "stop"
    assert sent(events) == []  # quiet window: nothing new goes out
    late = m.receive(b"ok", 7.2)
    assert isinstance(late[0], Discarded) and "late" in late[0].reason
    assert sent(m.poll(8.0)) == ["streamon"]
    answered = m.receive(b"ok", 8.1)
    assert isinstance(answered[0], Answered) and answered[0].command.text == "streamon"


def test_late_value_not_matched_to_control() -> None:
    """A take-off "answered" 90 (a late battery? reply) is discarded, the take-off still waits."""
    m = ReplyMatcher(late_guard_s=0.0)
    m.submit(tc.read("battery?"), 0.0)
    m.poll(3.0)  # battery? timed out
    m.submit(tc.takeoff(), 3.0)
    events = m.receive(b"90", 3.5)
    assert isinstance(events[0], Discarded) and "does not fit" in events[0].reason
    assert m.waiting is not None and m.waiting.text == "takeoff"
    assert isinstance(m.receive(b"ok", 9.0)[0], Answered)


def test_late_ok_not_matched_to_read() -> None:
    m = ReplyMatcher(late_guard_s=0.0)
    m.submit(tc.stop(), 0.0)
    m.poll(7.0)
    m.submit(tc.read("battery?"), 7.0)
    assert isinstance(m.receive(b"ok", 7.1)[0], Discarded)
    events = m.receive(b"55", 7.2)
    assert isinstance(events[0], Answered) and events[0].reply.text == "55"


def test_errors_match_any_command() -> None:
    m = ReplyMatcher()
    m.submit(tc.read("sdk?"), 0.0)
    events = m.receive(b"unknown command: sdk?", 0.1)
    assert isinstance(events[0], Answered) and events[0].reply.type is ReplyType.ERROR
    m.submit(tc.takeoff(), 1.0)
    events = m.receive(b"error Motor stop", 1.1)
    assert isinstance(events[0], Answered) and not events[0].reply.ok


def test_binary_and_garbage_and_unsolicited_discarded() -> None:
    m = ReplyMatcher()
    assert isinstance(m.receive(b"ok", 0.0)[0], Discarded)
    m.submit(tc.sdk_mode(), 0.0)
    binary = m.receive(BINARY_FIRST_REPLY, 0.1)
    assert isinstance(binary[0], Discarded) and "binary" in binary[0].reason
    garbage = m.receive(b"\xff\x00", 0.2)
    assert isinstance(garbage[0], Discarded) and isinstance(garbage[0].error, ReplyError)
    assert m.waiting is not None  # still waits for the text reply
    assert isinstance(m.receive(b"OK", 0.3)[0], Answered)
    assert m.counters["discarded"] == 3


def test_urgent_land_supersedes_takeoff() -> None:
    m = ReplyMatcher()
    m.submit(tc.takeoff(), 0.0)
    m.submit(tc.streamon(), 0.1)
    events = m.submit(tc.land(), 1.0)
    assert isinstance(events[0], Superseded) and events[0].command.text == "takeoff"
    assert sent(events) == ["land"]
    assert m.datagrams() == [b"takeoff", b"land"]
    events = m.receive(b"ok", 2.0)
    # the ok may be the take-off's (late): matched to the land, but flagged so that it proves nothing
    assert isinstance(events[0], Answered) and events[0].command.text == "land" and events[0].ambiguous
    events = m.receive(b"ok", 2.5)  # the queued streamon went out after the land's reply
    assert isinstance(events[0], Answered) and events[0].command.text == "streamon"
    m.submit(tc.land(), 3.0)  # superseding nothing: its reply is its own
    events = m.receive(b"ok", 4.0)
    assert isinstance(events[0], Answered) and not events[0].ambiguous


def test_urgent_goes_out_during_quiet_window() -> None:
    m = ReplyMatcher(late_guard_s=5.0)
    m.submit(tc.stop(), 0.0)
    m.poll(7.0)
    assert sent(m.submit(tc.emergency(), 7.1)) == ["emergency"]


def test_queue_is_bounded() -> None:
    m = ReplyMatcher(max_queue=2)
    m.submit(tc.stop(), 0.0)
    m.submit(tc.stop(), 0.0)
    m.submit(tc.stop(), 0.0)
    events = m.submit(tc.stop(), 0.0)
    assert isinstance(events[0], Rejected)
    assert m.queued == 2 and m.counters["rejected"] == 1
    assert [c.text for c in m.clear()] == ["stop", "stop"]
