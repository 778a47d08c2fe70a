"""Tello SDK commands (UDP 8889): their text, the reply each expects and how long to wait for it.

Owns: the constructors of every command the daemon and the tools send, the clamping of ``rc`` sticks
to whole numbers in −100..100, range checks of set commands, and the per-command reply deadlines
(take-off and landing reply when they end, up to ~20 s). Must not: open sockets, read clocks, queue
or match replies (``replies.py`` does), decide what to fly.

Reply kinds::

    ReplyKind.NONE     rc                 real drones never answer it: it never waits
    ReplyKind.ACK      control and set    "ok" or an error text
    ReplyKind.VALUE    reads ("battery?") the value read, or an error text
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import Enum

from gesture_daemon.tello.errors import TelloCommandValueError

__all__ = [
    "DEFAULT_TIMEOUT_S",
    "LAND_TIMEOUT_S",
    "RC_LIMIT",
    "READS",
    "READ_TIMEOUT_S",
    "TAKEOFF_TIMEOUT_S",
    "Command",
    "ReplyKind",
    "clamp_stick",
    "emergency",
    "land",
    "rc",
    "read",
    "sdk_mode",
    "speed",
    "stop",
    "streamoff",
    "streamon",
    "takeoff",
]

#: Take-off answers once the drone hovers; public clients wait 20 s.
TAKEOFF_TIMEOUT_S = 20.0
#: Landing answers once the motors are off.
LAND_TIMEOUT_S = 20.0
#: Any other control command (public clients wait 7 s).
DEFAULT_TIMEOUT_S = 7.0
#: Reads answer at once when they answer at all.
READ_TIMEOUT_S = 3.0
RC_LIMIT = 100
#: The reads of SDK 1.3 / 2.0 / 3.0 (1.3 only: height?, temp?, attitude?, baro?, tof?, acceleration?).
READS = frozenset(
    {
        "battery?",
        "speed?",
        "time?",
        "wifi?",
        "sdk?",
        "sn?",
        "height?",
        "temp?",
        "attitude?",
        "baro?",
        "tof?",
        "acceleration?",
    }
)


class ReplyKind(Enum):
    """What a command's reply looks like (see the module docstring)."""

    NONE = "none"
    ACK = "ack"
    VALUE = "value"


@dataclass(frozen=True)
class Command:
    """One SDK command: ``text`` as sent, the reply it expects, how long to wait, and ``urgent``.

    An urgent command (``land``, ``emergency``) does not queue behind a command still waiting for
    its reply: it goes out at once and takes over the wait.
    """

    text: str
    reply: ReplyKind
    timeout_s: float
    urgent: bool = False

    @property
    def name(self) -> str:
        """The first word: ``rc``, ``takeoff``, ``battery?`` …"""
        return self.text.split(" ", 1)[0]

    def encode(self) -> bytes:
        """The datagram: the ASCII text, no terminator."""
        return self.text.encode("ascii")


def _control(text: str, timeout_s: float = DEFAULT_TIMEOUT_S, urgent: bool = False) -> Command:
    return Command(text, ReplyKind.ACK, timeout_s, urgent)


def sdk_mode() -> Command:
    """``command``: enter SDK mode (nothing else is taken before it); also a harmless keep-alive."""
    return _control("command", READ_TIMEOUT_S)


def takeoff() -> Command:
    return _control("takeoff", TAKEOFF_TIMEOUT_S)


def land() -> Command:
    return _control("land", LAND_TIMEOUT_S, urgent=True)


def emergency() -> Command:
    """Motors off at once: the drone falls."""
    return _control("emergency", DEFAULT_TIMEOUT_S, urgent=True)


def stop() -> Command:
    """Hover where it is; the drone takes it at any time."""
    return _control("stop")


def streamon() -> Command:
    return _control("streamon")


def streamoff() -> Command:
    return _control("streamoff")


def speed(cm_s: int) -> Command:
    """``speed x`` with x in 10..100 cm/s."""
    if isinstance(cm_s, bool) or not isinstance(cm_s, int) or not 10 <= cm_s <= 100:
        raise TelloCommandValueError(f"speed must be an int in 10..100 cm/s, got {cm_s!r}")
    return _control(f"speed {cm_s}")


def read(name: str) -> Command:
    """A read such as ``battery?``; ``name`` must be one of ``READS``."""
    if name not in READS:
        raise TelloCommandValueError(f"unknown Tello read {name!r}; expected one of {sorted(READS)}")
    return Command(name, ReplyKind.VALUE, READ_TIMEOUT_S)


def clamp_stick(value: float) -> int:
    """One ``rc`` channel: rounded to the nearest whole number and clamped to −100..100."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise TelloCommandValueError(f"rc channel must be a finite number, got {value!r}")
    return max(-RC_LIMIT, min(RC_LIMIT, round(value)))


def rc(left_right: float, forward_back: float, up_down: float, yaw: float) -> Command:
    """``rc a b c d``: sticks in −100..100 (right, forward, up, clockwise positive). Never answered."""
    a, b, c, d = (clamp_stick(v) for v in (left_right, forward_back, up_down, yaw))
    return Command(f"rc {a} {b} {c} {d}", ReplyKind.NONE, 0.0)
