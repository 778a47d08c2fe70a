"""State lines of SDK 1.3 / 2.0 / 3.0: fixtures as drones send them, malformed ones refused."""

from __future__ import annotations

import pytest

from gesture_daemon.errors import DroneDataError
from gesture_daemon.tello.errors import StateError
from gesture_daemon.tello.state import TelloState, encode_state, parse_state

SDK13 = (
    b"pitch:0;roll:-1;yaw:0;vgx:0;vgy:0;vgz:0;templ:46;temph:49;tof:10;h:0;bat:100;baro:18.92;"
    b"time:0;agx:-12.00;agy:16.00;agz:-993.00;\r\n"
)
SDK20 = (
    b"mid:-1;x:0;y:0;z:0;mpry:0,0,0;pitch:0;roll:5;yaw:-3;vgx:0;vgy:0;vgz:0;templ:44;temph:47;"
    b"tof:10;h:0;bat:87;baro:17.84;time:0;agx:10.00;agy:-98.00;agz:-988.00;\r\n"
)
#: SDK 3.0 (Tello EDU / RoboMaster TT): a pad seen, and a key this parser does not know.
SDK30 = (
    b"mid:3;x:12;y:-40;z:95;mpry:1,-2,178;pitch:1;roll:0;yaw:90;vgx:3;vgy:-2;vgz:0;templ:60;"
    b"temph:63;tof:102;h:90;bat:41;baro:120.55;time:37;agx:4.00;agy:-1.00;agz:-1001.00;newkey:7;\r\n"
)


def test_sdk13_line() -> None:
    s = parse_state(SDK13)
    assert (s.pitch, s.roll, s.yaw, s.tof, s.h, s.bat, s.temph, s.templ) == (0, -1, 0, 10, 0, 100, 49, 46)
    assert s.baro == pytest.approx(18.92) and s.agz == pytest.approx(-993.0) and s.time == 0
    assert s.mid is None and s.sdk == "1.3" and dict(s.extra) == {}


def test_sdk20_line() -> None:
    s = parse_state(SDK20)
    assert s.mid == -1 and s.mpry == (0, 0, 0) and s.sdk == "2.0+"
    assert (s.roll, s.yaw, s.bat) == (5, -3, 87)


def test_sdk30_line_keeps_unknown_keys() -> None:
    s = parse_state(SDK30)
    assert (s.mid, s.x, s.y, s.z, s.mpry) == (3, 12, -40, 95, (1, -2, 178))
    assert s.h == 90 and s.tof == 102 and s.time == 37
    assert dict(s.extra) == {"newkey": "7"}


def test_without_crlf_and_without_optional_keys() -> None:
    s = parse_state(b"pitch:0;roll:0;yaw:0;vgx:0;vgy:0;vgz:0;templ:1;temph:2;tof:3;h:4;bat:5;")
    assert s.baro is None and s.time is None and s.h == 4


@pytest.mark.parametrize("line", [SDK13, SDK20, SDK30])
def test_encode_round_trip(line: bytes) -> None:
    s = parse_state(line)
    assert parse_state(encode_state(s)) == s


def test_encode_matches_the_drone() -> None:
    assert encode_state(parse_state(SDK20)) == SDK20


@pytest.mark.parametrize(
    ("line", "match"),
    [
        (b"", "lacks"),
        (b"\xff\xfe", "not ASCII"),
        (SDK13.replace(b"bat:100", b"bat:x"), "'bat': expected an integer"),
        (SDK13.replace(b"bat:100", b"bat:250"), "outside 0..100"),
        (SDK13.replace(b"bat:100", b"bat:"), "no value"),
        (SDK13.replace(b"baro:18.92", b"baro:1e9"), "decimal"),
        (SDK13.replace(b"vgy:0", b"vgy0"), "without ':'"),
        (SDK13.replace(b";h:0;", b";"), "lacks \\['h'\\]"),
        (SDK13 + SDK13, "printable line"),
        (SDK13.replace(b"tof:10", b"tof:10;tof:11"), "twice"),
        (SDK20.replace(b"mpry:0,0,0", b"mpry:0,0"), "three integers"),
        (SDK13.replace(b"pitch", b"pi tch"), "not a name"),
        (b"x" * 2000, "at most"),
    ],
)
def test_malformed_lines(line: bytes, match: str) -> None:
    with pytest.raises(StateError, match=match) as info:
        parse_state(line)
    assert isinstance(info.value, DroneDataError)


def test_state_is_frozen() -> None:
    s = parse_state(SDK13)
    assert isinstance(s, TelloState)
    with pytest.raises(AttributeError):
        s.bat = 3  # type: ignore[misc]
