"""AT commands of the AR.Drone 2.0 (UDP 5556): encoding, sequence numbers, datagram packing, parsing.

Owns: the wire format of every AT command we send (SDK 2.0 ``at_msgs.h`` formats, ``\\r`` terminators,
floats as the IEEE-754 bit pattern read as int32, REF always with its base bits), the sequence
numbering rule (from 1, one per command, restart at 1 after more than 2 s without a command), packing
into datagrams of at most 1024 bytes without ever splitting a command, and a tolerant parser for the
simulator. Must not: open sockets, read clocks (time is an argument), import asyncio, decide what to fly.

Theory of operation::

    constructors (ref, pcmd, hover, config, ...) ──▶ AtCommand(name, args)   wire-formatted, validated
    AtEncoder.encode([AtCommand, ...], now)    ──▶ [datagram bytes, ...]   numbered, packed <= 1024 B
    parse_datagram(bytes)                      ──▶ ([ParsedAt, ...], [AtParseError, ...])

Every validation failure of a value we were asked to send is a ``CommandValueError`` (our bug); every
malformed command received by the parser is an ``AtParseError`` reported in a list, never raised.
"""

from __future__ import annotations

import math
import numbers
import re
import struct
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from gesture_daemon.ardrone.errors import AtParseError, CommandValueError
from gesture_daemon.logs import get_logger

__all__ = [
    "CTRL_ACK",
    "CTRL_CFG_GET",
    "CTRL_CUSTOM_CFG_GET",
    "CTRL_NO_CONTROL",
    "MAX_DATAGRAM",
    "PCMD_FLAG_COMBINED_YAW",
    "PCMD_FLAG_MAGNETO",
    "PCMD_FLAG_PROGRESSIVE",
    "REF_BASE",
    "REF_EMERGENCY_BIT",
    "REF_TAKEOFF_BIT",
    "SEQUENCE_GAP_S",
    "AtCommand",
    "AtEncoder",
    "ParsedAt",
    "anim",
    "calib",
    "comwdg",
    "config",
    "config_ids",
    "config_value",
    "ctrl",
    "float_to_int",
    "ftrim",
    "hover",
    "int_to_float",
    "led",
    "parse_datagram",
    "pcmd",
    "pcmd_mag",
    "ref",
]

_log = get_logger("ardrone.at")

#: REF base value: legacy pad bits 18, 20, 22, 24 and 28, which the Developer Guide says to set.
REF_BASE = 290717696
#: REF bit 9 (START): 1 = take off / stay airborne, 0 = land.
REF_TAKEOFF_BIT = 1 << 9
#: REF bit 8 (SELECT): the emergency toggle.
REF_EMERGENCY_BIT = 1 << 8

#: PCMD flag bits (SDK ``ARDRONE_PROGRESSIVE_CMD_FLAG``).
PCMD_FLAG_PROGRESSIVE = 1 << 0
PCMD_FLAG_COMBINED_YAW = 1 << 1
PCMD_FLAG_MAGNETO = 1 << 2

#: AT*CTRL modes (SDK ``ARDRONE_CONTROL_MODE``).
CTRL_NO_CONTROL = 0
CTRL_CFG_GET = 4
CTRL_ACK = 5
CTRL_CUSTOM_CFG_GET = 6

#: The drone rejects a whole datagram longer than this.
MAX_DATAGRAM = 1024
#: More than this many seconds without a command and the drone restarts its counter: so do we.
SEQUENCE_GAP_S = 2.0
_SEQ_MAX = 2**31 - 1

_INT32 = struct.Struct("<i")
_FLOAT32 = struct.Struct("<f")
_NAME_RE = re.compile(r"[A-Z][A-Z0-9_]*\Z")
_INT_RE = re.compile(r"-?[0-9]+\Z")
_LINE_SPLIT = re.compile(r"[\r\n]")


def float_to_int(x: float) -> int:
    """The IEEE-754 single-precision bit pattern of ``x`` read as a signed int32 (-0.8 → -1085485875).

    NaN and infinities encode like any other float (NaN → 2143289344); use the command constructors,
    which refuse them. A finite value beyond the float32 range raises ``CommandValueError``.
    """
    try:
        return int(_INT32.unpack(_FLOAT32.pack(x))[0])
    except (OverflowError, struct.error, TypeError) as exc:
        raise CommandValueError(f"cannot encode {x!r} as a float32") from exc


def int_to_float(i: int) -> float:
    """Inverse of ``float_to_int``: the float32 whose bit pattern is the int32 (or uint32) ``i``."""
    if not -(2**31) <= i < 2**32:
        raise CommandValueError(f"{i} is not a 32-bit bit pattern")
    return float(_FLOAT32.unpack(struct.pack("<I", i & 0xFFFFFFFF))[0])


@dataclass(frozen=True, slots=True)
class AtCommand:
    """One AT command before numbering. ``args`` are wire-formatted: ints, or strings sent double-quoted."""

    name: str
    args: tuple[int | str, ...] = ()

    def __post_init__(self) -> None:
        if not _NAME_RE.match(self.name):
            raise CommandValueError(f"bad AT command name {self.name!r}")
        for arg in self.args:
            if isinstance(arg, bool) or not isinstance(arg, int | str):
                raise CommandValueError(f"AT*{self.name} argument {arg!r} is neither int nor str")
            if isinstance(arg, str):
                _check_quotable(arg, f"AT*{self.name} argument")
            elif not -(2**31) <= arg < 2**32:
                raise CommandValueError(f"AT*{self.name} argument {arg} does not fit 32 bits")

    def encode(self, seq: int) -> bytes:
        """``AT*NAME=seq,arg,...\\r`` with strings double-quoted."""
        parts = [str(seq)]
        for arg in self.args:
            parts.append(f'"{arg}"' if isinstance(arg, str) else str(int(arg)))
        return f"AT*{self.name}={','.join(parts)}\r".encode("ascii")


def _check_quotable(text: str, what: str) -> None:
    if not text.isascii():
        raise CommandValueError(f"{what} {text!r} is not ASCII")
    for bad in ('"', "\r", "\n", "\x00"):
        if bad in text:
            raise CommandValueError(f"{what} {text!r} contains {bad!r}")


def _real(value: float, name: str) -> float:
    """``value`` as a finite Python float (numpy scalars accepted); ``CommandValueError`` naming ``name``."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise CommandValueError(f"{name} must be a number, got {value!r}")
    f = float(value)
    if not math.isfinite(f):
        raise CommandValueError(f"{name} must be finite, got {value!r}")
    return f


def _unit(value: float, name: str) -> int:
    """Validate a PCMD-style float: finite, clamped to [-1, 1], encoded as float-as-int."""
    return float_to_int(min(1.0, max(-1.0, _real(value, name))))


def _int(value: int, name: str, low: int = -(2**31), high: int = 2**31 - 1) -> int:
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise CommandValueError(f"{name} must be an int, got {value!r}")
    v = int(value)
    if not low <= v <= high:
        raise CommandValueError(f"{name} must be in [{low}, {high}], got {v}")
    return v


def ref(takeoff: bool, emergency: bool = False) -> AtCommand:
    """``AT*REF``: base bits, plus bit 9 to take off / stay airborne, plus bit 8 to toggle emergency."""
    value = REF_BASE | (REF_TAKEOFF_BIT if takeoff else 0) | (REF_EMERGENCY_BIT if emergency else 0)
    return AtCommand("REF", (value,))


def pcmd(roll: float, pitch: float, gaz: float, yaw: float, *, combined_yaw: bool = False) -> AtCommand:
    """``AT*PCMD`` with the progressive flag (bit 0) set: move by fractions of the configured limits.

    roll < 0 flies left, pitch < 0 flies forward (nose down), gaz > 0 climbs, yaw > 0 spins clockwise.
    NaN/inf raise ``CommandValueError`` naming the argument; values are clamped to [-1, 1].
    """
    flag = PCMD_FLAG_PROGRESSIVE | (PCMD_FLAG_COMBINED_YAW if combined_yaw else 0)
    values = (_unit(roll, "roll"), _unit(pitch, "pitch"), _unit(gaz, "gaz"), _unit(yaw, "yaw"))
    return AtCommand("PCMD", (flag, *values))


def hover() -> AtCommand:
    """``AT*PCMD=seq,0,0,0,0,0``: flag 0, the drone holds position (not the same as flag 1 with zeros)."""
    return AtCommand("PCMD", (0, 0, 0, 0, 0))


def pcmd_mag(
    roll: float,
    pitch: float,
    gaz: float,
    yaw: float,
    psi: float,
    psi_accuracy: float,
    *,
    combined_yaw: bool = False,
    magneto: bool = True,
) -> AtCommand:
    """``AT*PCMD_MAG``: PCMD plus the controller's normalised magnetic heading ``psi`` and its accuracy.

    Flag bit 2 (absolute control) is set when ``magneto``; all six floats are validated like ``pcmd``.
    """
    flag = (
        PCMD_FLAG_PROGRESSIVE
        | (PCMD_FLAG_COMBINED_YAW if combined_yaw else 0)
        | (PCMD_FLAG_MAGNETO if magneto else 0)
    )
    values = (
        _unit(roll, "roll"),
        _unit(pitch, "pitch"),
        _unit(gaz, "gaz"),
        _unit(yaw, "yaw"),
        _unit(psi, "psi"),
        _unit(psi_accuracy, "psi_accuracy"),
    )
    return AtCommand("PCMD_MAG", (flag, *values))


def ftrim() -> AtCommand:
    """``AT*FTRIM=seq``: flat trim, on the ground only."""
    return AtCommand("FTRIM", ())


def calib(device: int) -> AtCommand:
    """``AT*CALIB=seq,device`` (0 = magnetometer; in flight only, the drone yaws 360°)."""
    return AtCommand("CALIB", (_int(device, "device", 0, 255),))


def config_value(value: str | bool | int | float) -> str:
    """The text of a CONFIG value: bools TRUE/FALSE, ints decimal, floats ``%f`` (SDK style), strings as is."""
    if isinstance(value, bool):
        return "TRUE" if value else "FALSE"
    if isinstance(value, int):
        return str(int(value))
    if isinstance(value, float):
        if not math.isfinite(value):
            raise CommandValueError(f"CONFIG value must be finite, got {value!r}")
        return f"{value:f}"
    if isinstance(value, str):
        _check_quotable(value, "CONFIG value")
        return value
    raise CommandValueError(f"unsupported CONFIG value {value!r}")


def config(key: str, value: str | bool | int | float) -> AtCommand:
    """``AT*CONFIG=seq,"section:key","value"``; the value is formatted by ``config_value``."""
    if not isinstance(key, str) or key.count(":") != 1 or not all(key.split(":")):
        raise CommandValueError(f"CONFIG key must look like 'section:name', got {key!r}")
    _check_quotable(key, "CONFIG key")
    return AtCommand("CONFIG", (key, config_value(value)))


def config_ids(session: str, profile: str, application: str) -> AtCommand:
    """``AT*CONFIG_IDS=seq,"session","profile","application"`` (8 hex digits each, by convention)."""
    for what, text in (("session", session), ("profile", profile), ("application", application)):
        if not isinstance(text, str) or not text:
            raise CommandValueError(f"CONFIG_IDS {what} id must be a non-empty string, got {text!r}")
        _check_quotable(text, f"CONFIG_IDS {what} id")
    return AtCommand("CONFIG_IDS", (session, profile, application))


def comwdg() -> AtCommand:
    """``AT*COMWDG=seq``: reset the drone's communication watchdog (state bit 30)."""
    return AtCommand("COMWDG", ())


def ctrl(mode: int) -> AtCommand:
    """``AT*CTRL=seq,mode,0`` (5 = ACK reset, 4 = config dump, 6 = multiconfig id lists)."""
    return AtCommand("CTRL", (_int(mode, "mode", 0, 255), 0))


def led(anim: int, freq_hz: float, duration_s: int) -> AtCommand:
    """``AT*LED=seq,anim,freq_as_int,duration_s`` (1.x-era; 2.0 clients may use ``leds:leds_anim``)."""
    freq = _real(freq_hz, "freq_hz")
    if freq < 0:
        raise CommandValueError(f"freq_hz must not be negative, got {freq_hz!r}")
    return AtCommand(
        "LED", (_int(anim, "anim", 0, 255), float_to_int(freq), _int(duration_s, "duration_s", 0))
    )


def anim(anim: int, duration: int) -> AtCommand:
    """``AT*ANIM=seq,anim,duration`` (1.x-era; 2.0 clients may use ``control:flight_anim``)."""
    return AtCommand("ANIM", (_int(anim, "anim", 0, 255), _int(duration, "duration", 0)))


class AtEncoder:
    """Numbers commands and packs them into datagrams.

    Sequence numbers start at 1 and go up by one per command (a CONFIG_IDS+CONFIG pair takes two
    consecutive numbers). When more than ``SEQUENCE_GAP_S`` passed since the last command, the drone
    has restarted its counter, so numbering restarts at 1. Datagrams never exceed ``max_datagram``
    bytes and never split a command; one command longer than that raises ``CommandValueError``.
    """

    def __init__(self, max_datagram: int = MAX_DATAGRAM, gap_s: float = SEQUENCE_GAP_S) -> None:
        if max_datagram < 16:
            raise CommandValueError(f"max_datagram {max_datagram} is too small")
        self.max_datagram = max_datagram
        self.gap_s = gap_s
        self._next = 1
        self._last: float | None = None
        self.commands_sent = 0
        self.restarts = 0

    @property
    def next_seq(self) -> int:
        """The number the next command will carry (if sent without a gap)."""
        return self._next

    def reset(self) -> None:
        """Restart numbering at 1 on the next command."""
        self._next = 1
        self._last = None

    def encode(self, commands: Iterable[AtCommand], now: float) -> list[bytes]:
        """Number ``commands`` in order and pack them; returns the datagrams to send, in order."""
        cmds = list(commands)
        if not cmds:
            return []
        seq = self._next
        gap = 0.0 if self._last is None else now - self._last
        restarted = False
        if gap > self.gap_s and seq != 1:
            seq = 1
            restarted = True
        encoded: list[bytes] = []
        for cmd in cmds:
            if seq > _SEQ_MAX:
                seq = 1
            data = cmd.encode(seq)
            if len(data) > self.max_datagram:
                raise CommandValueError(
                    f"AT*{cmd.name} is {len(data)} bytes, over the {self.max_datagram}-byte datagram limit"
                )
            encoded.append(data)
            seq += 1
        if restarted:
            self.restarts += 1
            _log.debug("at_sequence_restarted", gap_s=round(gap, 3))
        self._next = seq
        self._last = now
        self.commands_sent += len(encoded)
        return pack_datagrams(encoded, self.max_datagram)


def pack_datagrams(encoded: Sequence[bytes], max_datagram: int = MAX_DATAGRAM) -> list[bytes]:
    """Concatenate encoded commands, in order, into as few datagrams of at most ``max_datagram`` as fit."""
    out: list[bytes] = []
    current: list[bytes] = []
    size = 0
    for data in encoded:
        if len(data) > max_datagram:
            raise CommandValueError(f"a {len(data)}-byte command cannot fit a {max_datagram}-byte datagram")
        if size + len(data) > max_datagram:
            out.append(b"".join(current))
            current, size = [], 0
        current.append(data)
        size += len(data)
    if current:
        out.append(b"".join(current))
    return out


@dataclass(frozen=True, slots=True)
class ParsedAt:
    """One received AT command: name, sequence number and its arguments as text (quotes removed)."""

    name: str
    seq: int
    args: tuple[str, ...]

    def int_arg(self, index: int) -> int:
        """Argument ``index`` as a signed 32-bit int; ``AtParseError`` if missing or not an int."""
        text = self._arg(index)
        if not _INT_RE.match(text):
            raise AtParseError(f"AT*{self.name} argument {index} is not an integer", text)
        value = int(text)
        if not -(2**31) <= value < 2**32:
            raise AtParseError(f"AT*{self.name} argument {index} does not fit 32 bits", text)
        return value

    def float_arg(self, index: int) -> float:
        """Argument ``index`` decoded from float-as-int; ``AtParseError`` if missing or not an int."""
        return int_to_float(self.int_arg(index))

    def _arg(self, index: int) -> str:
        if not 0 <= index < len(self.args):
            raise AtParseError(f"AT*{self.name} has no argument {index}", ",".join(self.args))
        return self.args[index]


def _split_args(text: str, raw: str) -> list[str]:
    """Split on commas outside double quotes and unquote; ``AtParseError`` on a stray or open quote."""
    args: list[str] = []
    i, n = 0, len(text)
    while True:
        if i < n and text[i] == '"':
            end = text.find('"', i + 1)
            if end < 0:
                raise AtParseError("unterminated quoted string", raw)
            args.append(text[i + 1 : end])
            i = end + 1
            if i < n and text[i] != ",":
                raise AtParseError("characters after a closing quote", raw)
        else:
            end = text.find(",", i)
            token = text[i:] if end < 0 else text[i:end]
            if '"' in token:
                raise AtParseError("quote inside an unquoted argument", raw)
            args.append(token)
            i = n if end < 0 else end
        if i >= n:
            return args
        i += 1  # the comma
        if i >= n:
            args.append("")
            return args


def _parse_one(raw: str) -> ParsedAt:
    if not raw.startswith("AT*"):
        raise AtParseError("command does not start with AT*", raw)
    name, eq, rest = raw[3:].partition("=")
    if not _NAME_RE.match(name):
        raise AtParseError("bad command name", raw)
    if not eq:
        raise AtParseError("no '=' and sequence number", raw)
    parts = _split_args(rest, raw)
    seq_text = parts[0]
    if not seq_text.isascii() or not seq_text.isdigit():
        raise AtParseError("sequence number is not a non-negative integer", raw)
    seq = int(seq_text)
    if seq > _SEQ_MAX:
        raise AtParseError("sequence number does not fit int32", raw)
    return ParsedAt(name, seq, tuple(parts[1:]))


def parse_datagram(
    data: bytes | bytearray | memoryview, max_datagram: int | None = MAX_DATAGRAM
) -> tuple[list[ParsedAt], list[AtParseError]]:
    """Parse a datagram of AT commands as the drone would; never raises on bad input.

    Commands end with ``\\r`` or ``\\n`` (a last unterminated command is accepted); empty lines are
    skipped; quoted arguments are unquoted and may contain commas. Malformed commands come back as
    ``AtParseError`` entries in the second list. Like the drone, a datagram longer than
    ``max_datagram`` bytes is rejected whole (one error, no commands); pass ``None`` to accept any size.
    """
    if max_datagram is not None and len(data) > max_datagram:
        return [], [AtParseError(f"datagram of {len(data)} bytes is over {max_datagram} bytes")]
    text = bytes(data).decode("latin-1")
    commands: list[ParsedAt] = []
    errors: list[AtParseError] = []
    for line in _LINE_SPLIT.split(text):
        raw = line.strip(" \t\x00")
        if not raw:
            continue
        try:
            commands.append(_parse_one(raw))
        except AtParseError as exc:
            errors.append(exc)
    return commands, errors
