"""Tello state lines (UDP 8890, about 10 Hz): parsing and encoding.

Owns: the ``key:value;`` text of SDK 1.3 (``pitch roll yaw vgx vgy vgz templ temph tof h bat baro
time agx agy agz``) and of SDK 2.0 / 3.0 (``mid x y z mpry`` in front; ``mid`` −1: no pad seen, −2:
pad detection off), ending ``\\r\\n``; typed fields with their units, unknown keys kept as text, and
``encode_state`` producing the same text for the simulator and tests. Must not: open sockets, read
clocks, decide what the numbers mean for flight (``link/`` maps them to the drone status).

Units: angles in degrees, ``vg*`` as sent (dm/s per the guide; clients treat them as cm/s),
``templ``/``temph`` °C, ``tof`` and ``h`` cm, ``bat`` %, ``baro`` as sent (metres in practice),
``time`` motor-on seconds, ``ag*`` in 0.001 g.

Any input bytes raise only ``StateError`` here: a line that is not ASCII, a pair without ``:``, an
empty or duplicated key, a value of the wrong type, a missing flight key (``pitch roll yaw vgx vgy
vgz templ temph tof h bat``), a battery outside 0..100, more than one line.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

from gesture_daemon.tello.errors import StateError

__all__ = [
    "INT_KEYS",
    "MAX_STATE_SIZE",
    "REQUIRED_KEYS",
    "TelloState",
    "encode_state",
    "parse_state",
]

#: A state datagram longer than this is garbage (real ones are ~150 bytes).
MAX_STATE_SIZE = 1024
INT_KEYS = ("pitch", "roll", "yaw", "vgx", "vgy", "vgz", "templ", "temph", "tof", "h", "bat", "time")
_FLOAT_KEYS = ("baro", "agx", "agy", "agz")
_PAD_INT_KEYS = ("mid", "x", "y", "z")
REQUIRED_KEYS = frozenset(INT_KEYS) - {"time"}
_KNOWN = frozenset(INT_KEYS + _FLOAT_KEYS + _PAD_INT_KEYS + ("mpry",))
_INT = re.compile(r"-?\d{1,9}")
_FLOAT = re.compile(r"-?\d{1,9}(?:\.\d{1,9})?")
_KEY = re.compile(r"[A-Za-z_][A-Za-z0-9_]{0,31}")
_SDK13_ORDER = (*INT_KEYS[:11], "baro", "time", "agx", "agy", "agz")


@dataclass(frozen=True)
class TelloState:
    """One state line; see the module docstring for units. ``extra`` holds unknown keys as text."""

    pitch: int
    roll: int
    yaw: int
    vgx: int
    vgy: int
    vgz: int
    templ: int
    temph: int
    tof: int
    h: int
    bat: int
    baro: float | None = None
    time: int | None = None
    agx: float | None = None
    agy: float | None = None
    agz: float | None = None
    mid: int | None = None
    x: int | None = None
    y: int | None = None
    z: int | None = None
    mpry: tuple[int, int, int] | None = None
    extra: MappingProxyType[str, str] = field(default_factory=lambda: MappingProxyType({}))

    @property
    def sdk(self) -> str:
        """``"1.3"`` without mission-pad keys, else ``"2.0+"``."""
        return "1.3" if self.mid is None else "2.0+"


def _int(key: str, value: str) -> int:
    if not _INT.fullmatch(value):
        raise StateError(f"state key {key!r}: expected an integer, got {value[:20]!r}")
    return int(value)


def _float(key: str, value: str) -> float:
    if not _FLOAT.fullmatch(value):
        raise StateError(f"state key {key!r}: expected a decimal number, got {value[:20]!r}")
    return float(value)


def _pairs(text: str) -> dict[str, str]:
    pairs: dict[str, str] = {}
    for part in text.split(";"):
        part = part.strip(" ")
        if not part:
            continue
        key, sep, value = part.partition(":")
        if not sep:
            raise StateError(f"state pair without ':': {part[:20]!r}")
        if not _KEY.fullmatch(key):
            raise StateError(f"state key is not a name: {key[:20]!r}")
        if key in pairs:
            raise StateError(f"state key {key!r} twice")
        if not value:
            raise StateError(f"state key {key!r} has no value")
        pairs[key] = value
    return pairs


def parse_state(data: bytes) -> TelloState:
    """Parse one state datagram; raises ``StateError`` (see the module docstring)."""
    if len(data) > MAX_STATE_SIZE:
        raise StateError(f"state datagram of {len(data)} bytes (at most {MAX_STATE_SIZE})")
    try:
        text = data.decode("ascii")
    except UnicodeDecodeError as exc:
        raise StateError(f"state line is not ASCII: {data[:32]!r}") from exc
    if text.endswith("\r\n"):
        text = text[:-2]
    if not text.isprintable():
        raise StateError(f"state datagram is not one printable line: {text[:32]!r}")
    pairs = _pairs(text)
    missing = REQUIRED_KEYS - pairs.keys()
    if missing:
        raise StateError(f"state line lacks {sorted(missing)}")
    values: dict[str, Any] = {}
    for key in INT_KEYS + _PAD_INT_KEYS:
        if key in pairs:
            values[key] = _int(key, pairs[key])
    for key in _FLOAT_KEYS:
        if key in pairs:
            values[key] = _float(key, pairs[key])
    if "mpry" in pairs:
        parts = pairs["mpry"].split(",")
        if len(parts) != 3:
            raise StateError(f"state key 'mpry': expected three integers, got {pairs['mpry'][:20]!r}")
        a, b, c = (_int("mpry", p) for p in parts)
        values["mpry"] = (a, b, c)
    if not 0 <= values["bat"] <= 100:
        raise StateError(f"state key 'bat': {values['bat']} is outside 0..100")
    extra = {k: v for k, v in pairs.items() if k not in _KNOWN}
    return TelloState(**values, extra=MappingProxyType(extra))


def _fmt_float(value: float) -> str:
    text = f"{value:.2f}"
    return text if float(text) == value else f"{value:.9f}"


def encode_state(state: TelloState) -> bytes:
    """The state line as a drone sends it (mission-pad keys first, those that are set)."""
    parts: list[str] = []
    for key in _PAD_INT_KEYS:
        value = getattr(state, key)
        if value is not None:
            parts.append(f"{key}:{value}")
    if state.mpry is not None:
        parts.append("mpry:" + ",".join(str(v) for v in state.mpry))
    for key in _SDK13_ORDER:
        value = getattr(state, key)
        if value is not None:
            parts.append(f"{key}:{_fmt_float(value) if key in _FLOAT_KEYS else value}")
    parts += [f"{k}:{v}" for k, v in state.extra.items()]
    return (";".join(parts) + ";\r\n").encode("ascii")
