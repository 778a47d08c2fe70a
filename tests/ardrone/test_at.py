"""AT commands: exact SDK 2.0 bytes, float-as-int, sequence numbers, packing, and the parser."""

from __future__ import annotations

import itertools
import math
import struct
from typing import Any

import pytest

from gesture_daemon.ardrone import at
from gesture_daemon.ardrone.errors import AtParseError, CommandValueError, ProtocolError
from gesture_daemon.errors import DroneDataError, InternalError

# The reference table of float-as-int values (SDK / node-ar-drone test-at.js).
FLOAT_TABLE = [
    (0.0, 0),
    (-0.0, -2147483648),
    (0.1, 1036831949),
    (-0.1, -1110651699),
    (0.25, 1048576000),
    (0.3, 1050253722),
    (0.5, 1056964608),
    (-0.5, -1090519040),
    (0.75, 1061158912),
    (-0.75, -1086324736),
    (0.8, 1061997773),
    (-0.8, -1085485875),
    (1.0, 1065353216),
    (-1.0, -1082130432),
    (2.0, 1073741824),
]


@pytest.mark.parametrize(("value", "expected"), FLOAT_TABLE)
def test_float_to_int_reference_table(value: float, expected: int) -> None:
    assert at.float_to_int(value) == expected


def test_float_to_int_nan_and_back() -> None:
    assert at.float_to_int(float("nan")) == 2143289344
    assert math.isnan(at.int_to_float(2143289344))
    for value, bits in FLOAT_TABLE:
        back = at.int_to_float(bits)
        assert back == pytest.approx(value, abs=1e-7)
        assert math.copysign(1.0, back) == math.copysign(1.0, value)


def test_float_to_int_out_of_range_is_typed() -> None:
    with pytest.raises(CommandValueError):
        at.float_to_int(1e300)
    with pytest.raises(CommandValueError):
        at.int_to_float(2**40)


def enc(*cmds: at.AtCommand, now: float = 0.0) -> bytes:
    datagrams = at.AtEncoder().encode(list(cmds), now)
    assert len(datagrams) == 1
    return datagrams[0]


def test_ref_values_always_carry_base_bits() -> None:
    assert at.REF_BASE == 290717696
    assert enc(at.ref(False)) == b"AT*REF=1,290717696\r"
    assert enc(at.ref(True)) == b"AT*REF=1,290718208\r"
    assert enc(at.ref(False, emergency=True)) == b"AT*REF=1,290717952\r"
    assert enc(at.ref(True, emergency=True)) == b"AT*REF=1,290718464\r"
    assert at.REF_EMERGENCY_BIT == 256 and at.REF_TAKEOFF_BIT == 512


def test_pcmd_exact_bytes() -> None:
    assert enc(at.pcmd(0, 0, 0, 0.75)) == b"AT*PCMD=1,1,0,0,0,1061158912\r"
    assert enc(at.pcmd(0, -0.5, 0, 0.25)) == b"AT*PCMD=1,1,0,-1090519040,0,1048576000\r"
    assert enc(at.pcmd(-0.8, 0.1, -0.1, 1.0)) == (
        b"AT*PCMD=1,1,-1085485875,1036831949,-1110651699,1065353216\r"
    )
    assert enc(at.pcmd(0.5, 0, 0, 0, combined_yaw=True)) == b"AT*PCMD=1,3,1056964608,0,0,0\r"


def test_hover_is_flag_zero_and_not_progressive_zero() -> None:
    assert enc(at.hover()) == b"AT*PCMD=1,0,0,0,0,0\r"
    assert at.hover() != at.pcmd(0, 0, 0, 0)
    assert enc(at.pcmd(0, 0, 0, 0)) == b"AT*PCMD=1,1,0,0,0,0\r"


def test_pcmd_clamps_to_unit_range() -> None:
    assert at.pcmd(5.0, -3.0, 1.0000001, -1e9) == at.pcmd(1.0, -1.0, 1.0, -1.0)
    assert at.pcmd(5, 0, 0, 0).args[1] == 1065353216


@pytest.mark.parametrize("name", ["roll", "pitch", "gaz", "yaw"])
@pytest.mark.parametrize("bad", [float("nan"), float("inf"), float("-inf")])
def test_pcmd_refuses_non_finite_naming_the_argument(name: str, bad: float) -> None:
    values = {"roll": 0.1, "pitch": 0.1, "gaz": 0.1, "yaw": 0.1, name: bad}
    with pytest.raises(CommandValueError, match=name):
        at.pcmd(values["roll"], values["pitch"], values["gaz"], values["yaw"])
    assert issubclass(CommandValueError, InternalError)


def test_pcmd_mag_format() -> None:
    got = enc(at.pcmd_mag(0, 0, 0, 0, 0.5, -0.5))
    assert got == b"AT*PCMD_MAG=1,5,0,0,0,0,1056964608,-1090519040\r"
    with pytest.raises(CommandValueError, match="psi_accuracy"):
        at.pcmd_mag(0, 0, 0, 0, 0, float("nan"))


def test_simple_commands_exact_bytes() -> None:
    assert enc(at.ftrim()) == b"AT*FTRIM=1\r"
    assert enc(at.calib(0)) == b"AT*CALIB=1,0\r"
    assert enc(at.comwdg()) == b"AT*COMWDG=1\r"
    assert enc(at.ctrl(at.CTRL_ACK)) == b"AT*CTRL=1,5,0\r"
    assert enc(at.ctrl(at.CTRL_CFG_GET)) == b"AT*CTRL=1,4,0\r"
    assert enc(at.ctrl(at.CTRL_CUSTOM_CFG_GET)) == b"AT*CTRL=1,6,0\r"
    assert enc(at.anim(3, 1000)) == b"AT*ANIM=1,3,1000\r"


def test_led_frequency_is_float_as_int() -> None:
    assert enc(at.led(9, 2.0, 3)) == b"AT*LED=1,9,1073741824,3\r"
    assert enc(at.led(1, 0.5, 2)) == b"AT*LED=1,1,1056964608,2\r"
    with pytest.raises(CommandValueError):
        at.led(1, float("nan"), 2)


def test_config_values_are_quoted_in_sdk_format() -> None:
    assert enc(at.config("general:navdata_demo", True)) == b'AT*CONFIG=1,"general:navdata_demo","TRUE"\r'
    assert enc(at.config("control:outdoor", False)) == b'AT*CONFIG=1,"control:outdoor","FALSE"\r'
    assert enc(at.config("control:altitude_max", 3000)) == b'AT*CONFIG=1,"control:altitude_max","3000"\r'
    assert enc(at.config("control:euler_angle_max", 0.52)) == (
        b'AT*CONFIG=1,"control:euler_angle_max","0.520000"\r'
    )
    assert (
        enc(at.config("leds:leds_anim", "9,1073741824,3"))
        == b'AT*CONFIG=1,"leds:leds_anim","9,1073741824,3"\r'
    )
    assert enc(at.config_ids("aaaaaaaa", "bbbbbbbb", "cccccccc")) == (
        b'AT*CONFIG_IDS=1,"aaaaaaaa","bbbbbbbb","cccccccc"\r'
    )


@pytest.mark.parametrize(
    ("key", "value"),
    [
        ("general:x", 'a"b'),
        ("general:x", "a\rb"),
        ("nokey", "1"),
        ("a:b:c", "1"),
        ("general:x", float("nan")),
    ],
)
def test_config_refuses_unquotable_input(key: str, value: object) -> None:
    with pytest.raises(CommandValueError):
        at.config(key, value)  # type: ignore[arg-type]


def test_sequence_numbers_from_one_per_command_and_across_calls() -> None:
    e = at.AtEncoder()
    assert e.encode([at.ref(False), at.hover()], 0.0) == [b"AT*REF=1,290717696\rAT*PCMD=2,0,0,0,0,0\r"]
    assert e.encode([at.ref(False), at.hover()], 0.03) == [b"AT*REF=3,290717696\rAT*PCMD=4,0,0,0,0,0\r"]
    assert e.next_seq == 5
    assert e.encode([], 0.06) == []
    assert e.next_seq == 5


def test_sequence_restarts_after_gap_over_two_seconds() -> None:
    e = at.AtEncoder()
    e.encode([at.comwdg()] * 3, 10.0)
    assert e.encode([at.comwdg()], 12.0) == [b"AT*COMWDG=4\r"]  # exactly 2 s: no restart
    assert e.encode([at.comwdg()], 14.01) == [b"AT*COMWDG=1\r"]
    assert e.restarts == 1
    assert e.encode([at.comwdg()], 14.02) == [b"AT*COMWDG=2\r"]
    e.reset()
    assert e.encode([at.comwdg()], 14.03) == [b"AT*COMWDG=1\r"]


def test_datagrams_never_exceed_1024_and_never_split_a_command() -> None:
    e = at.AtEncoder()
    cmds = [at.config(f"general:key{i}", "x" * 50) for i in range(60)]
    datagrams = e.encode(cmds, 0.0)
    assert len(datagrams) > 1
    joined = b"".join(datagrams)
    assert joined == b"".join(c.encode(i + 1) for i, c in enumerate(cmds))
    for d in datagrams:
        assert len(d) <= at.MAX_DATAGRAM
        assert d.endswith(b"\r") and d.startswith(b"AT*CONFIG=")
    # greedy packing: the next command would not have fitted in the previous datagram
    for first, second in itertools.pairwise(datagrams):
        nxt = second.split(b"\r", 1)[0] + b"\r"
        assert len(first) + len(nxt) > at.MAX_DATAGRAM


def test_a_single_command_over_1024_bytes_raises_and_consumes_nothing() -> None:
    e = at.AtEncoder()
    with pytest.raises(CommandValueError, match="1024"):
        e.encode([at.ref(False), at.config("general:ardrone_name", "x" * 1100)], 0.0)
    assert e.next_seq == 1
    assert e.encode([at.ref(False)], 0.0) == [b"AT*REF=1,290717696\r"]


def test_at_command_validates_args() -> None:
    with pytest.raises(CommandValueError):
        at.AtCommand("REF", (True,))
    with pytest.raises(CommandValueError):
        at.AtCommand("bad name", ())
    with pytest.raises(CommandValueError):
        at.AtCommand("REF", (2**40,))


# ---------------------------------------------------------------------------------- parser


def test_parse_round_trip_of_everything_we_encode() -> None:
    cmds = [
        at.ref(True),
        at.pcmd(-0.8, 0.1, 0, 1),
        at.hover(),
        at.config("leds:leds_anim", "9,1073741824,3"),
        at.config_ids("a", "b", "c"),
        at.ftrim(),
        at.ctrl(5),
        at.led(9, 2.0, 3),
    ]
    datagrams = at.AtEncoder().encode(cmds, 0.0)
    parsed, errors = at.parse_datagram(datagrams[0])
    assert errors == []
    assert [p.seq for p in parsed] == list(range(1, len(cmds) + 1))
    assert [p.name for p in parsed] == ["REF", "PCMD", "PCMD", "CONFIG", "CONFIG_IDS", "FTRIM", "CTRL", "LED"]
    for p, c in zip(parsed, cmds):
        assert p.args == tuple(str(a) for a in c.args)
    assert parsed[3].args == ("leds:leds_anim", "9,1073741824,3")
    assert parsed[1].float_arg(1) == pytest.approx(-0.8)
    assert parsed[0].int_arg(0) == 290718208


def test_parse_accepts_lf_crlf_and_unterminated_last() -> None:
    data = b"AT*REF=1,290717696\nAT*PCMD=2,0,0,0,0,0\r\nAT*COMWDG=3"
    parsed, errors = at.parse_datagram(data)
    assert errors == []
    assert [(p.name, p.seq) for p in parsed] == [("REF", 1), ("PCMD", 2), ("COMWDG", 3)]


def test_parse_reports_malformed_commands_and_keeps_good_ones() -> None:
    data = (
        b"AT*REF=1,290717696\r"
        b"garbage\r"
        b"AT*PCMD\r"
        b"AT*PCMD=x,0\r"
        b'AT*CONFIG=4,"open\r'
        b'AT*CONFIG=5,"a"b\r'
        b"AT*bad=6\r"
        b"AT*COMWDG=7\r"
    )
    parsed, errors = at.parse_datagram(data)
    assert [(p.name, p.seq) for p in parsed] == [("REF", 1), ("COMWDG", 7)]
    assert len(errors) == 6
    assert all(isinstance(e, AtParseError) and isinstance(e, ProtocolError) for e in errors)
    assert issubclass(AtParseError, DroneDataError)
    assert errors[0].raw == "garbage"


def test_parse_rejects_oversized_datagram_like_the_drone() -> None:
    data = b"AT*COMWDG=1\r" * 100
    parsed, errors = at.parse_datagram(data)
    assert parsed == [] and len(errors) == 1
    parsed, errors = at.parse_datagram(data, max_datagram=None)
    assert len(parsed) == 100 and errors == []


def test_parsed_arg_accessors_raise_typed_errors() -> None:
    parsed, _ = at.parse_datagram(b'AT*CONFIG=1,"a:b","x"\r')
    with pytest.raises(AtParseError):
        parsed[0].int_arg(0)
    with pytest.raises(AtParseError):
        parsed[0].int_arg(5)
    parsed, errors = at.parse_datagram(b"AT*PCMD=1,1_000,+5, 5,-7,0x10\r")
    assert errors == []
    for i in range(4):
        if i != 3:
            with pytest.raises(AtParseError):
                parsed[0].int_arg(i)
    assert parsed[0].int_arg(3) == -7
    with pytest.raises(AtParseError):
        parsed[0].int_arg(4)


def test_float_as_int_matches_struct_for_random_values() -> None:
    for bits in (0x3F800000, 0xBF4CCCCD, 0x00000001, 0x7F7FFFFF):
        f = struct.unpack("<f", struct.pack("<I", bits))[0]
        assert at.float_to_int(f) & 0xFFFFFFFF == bits


def test_numpy_scalars_accepted_and_bools_refused() -> None:
    import numpy as np

    f32: Any = np.float32
    assert at.pcmd(f32(0.5), np.float64(-0.5), 0, 0) == at.pcmd(0.5, -0.5, 0, 0)
    i64: Any = np.int64
    assert at.led(i64(9), f32(2.0), i64(3)) == at.led(9, 2.0, 3)
    with pytest.raises(CommandValueError, match="yaw"):
        at.pcmd(0, 0, 0, f32("nan"))
    with pytest.raises(CommandValueError, match="gaz"):
        at.pcmd(0, 0, True, 0)
    with pytest.raises(CommandValueError, match="roll"):
        at.pcmd("0.5", 0, 0, 0)  # type: ignore[arg-type]
