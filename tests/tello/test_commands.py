"""Command encoding: texts, reply kinds, deadlines, clamping and range checks."""

from __future__ import annotations

import math

import pytest

from gesture_daemon.tello import commands as tc
from gesture_daemon.tello.errors import TelloCommandValueError


def test_control_texts_and_kinds() -> None:
    assert tc.sdk_mode().encode() == b"command"
    assert tc.takeoff().encode() == b"takeoff"
    assert tc.land().encode() == b"land"
    assert tc.emergency().encode() == b"emergency"
    assert tc.stop().encode() == b"stop"
    assert tc.streamon().encode() == b"streamon"
    assert tc.streamoff().encode() == b"streamoff"
    assert tc.speed(55).encode() == b"speed 55"
    for cmd in (tc.sdk_mode(), tc.takeoff(), tc.land(), tc.stop(), tc.speed(10)):
        assert cmd.reply is tc.ReplyKind.ACK
    assert tc.land().urgent and tc.emergency().urgent and not tc.takeoff().urgent


def test_takeoff_waits_longest() -> None:
    assert tc.takeoff().timeout_s == pytest.approx(20.0)
    assert tc.takeoff().timeout_s > tc.stop().timeout_s > tc.read("battery?").timeout_s


def test_reads() -> None:
    cmd = tc.read("battery?")
    assert cmd.encode() == b"battery?" and cmd.reply is tc.ReplyKind.VALUE and cmd.name == "battery?"
    with pytest.raises(TelloCommandValueError, match="unknown Tello read"):
        tc.read("battery")


def test_rc_rounds_and_clamps() -> None:
    cmd = tc.rc(12.4, -12.6, 250, -1e9)
    assert cmd.text == "rc 12 -13 100 -100"
    assert cmd.reply is tc.ReplyKind.NONE and cmd.name == "rc"
    assert tc.rc(0, 0, 0, 0).encode() == b"rc 0 0 0 0"


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_rc_refuses_non_finite(bad: float) -> None:
    with pytest.raises(TelloCommandValueError, match="finite"):
        tc.rc(0, bad, 0, 0)


@pytest.mark.parametrize("bad", [9, 101, 50.0, True])
def test_speed_range(bad: object) -> None:
    with pytest.raises(TelloCommandValueError, match=r"10\.\.100"):
        tc.speed(bad)  # type: ignore[arg-type]
