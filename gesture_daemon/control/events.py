"""Inputs to the control layer, and the log records it hands back.

Owns: the frozen event dataclasses the daemon feeds into ``Pilot.feed(event, now)`` and the
``LogEvent`` record every control component returns instead of logging itself. Must not: import the
wire protocol (``ardrone``), sockets, OpenCV, asyncio or a clock. Units are in the field names; times
are seconds on the daemon's monotonic clock, always passed in.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Literal

if TYPE_CHECKING:
    from gesture_daemon.config import Settings

# Major control states (``ctrl_state >> 16``), as the SDK numbers them. Kept as plain ints so this
# module does not depend on ``ardrone``.
CTRL_DEFAULT = 0
CTRL_INIT = 1
CTRL_LANDED = 2
CTRL_FLYING = 3
CTRL_HOVERING = 4
CTRL_TEST = 5
CTRL_TRANS_TAKEOFF = 6
CTRL_TRANS_GOTOFIX = 7
CTRL_TRANS_LANDING = 8
CTRL_TRANS_LOOPING = 9

CTRL_STATE_NAMES: dict[int, str] = {
    CTRL_DEFAULT: "default",
    CTRL_INIT: "init",
    CTRL_LANDED: "landed",
    CTRL_FLYING: "flying",
    CTRL_HOVERING: "hovering",
    CTRL_TEST: "test",
    CTRL_TRANS_TAKEOFF: "trans_takeoff",
    CTRL_TRANS_GOTOFIX: "trans_gotofix",
    CTRL_TRANS_LANDING: "trans_landing",
    CTRL_TRANS_LOOPING: "trans_looping",
}

STEADY_FLIGHT_STATES: frozenset[int] = frozenset({CTRL_FLYING, CTRL_HOVERING, CTRL_TRANS_GOTOFIX})
"""Major states in which the drone accepts motion commands from us."""

# Navdata state bits (``ardrone_state``), SDK numbering.
_BIT_FLYING = 0
_BIT_MOTORS = 12
_BIT_COM_LOST = 13
_BIT_SOFTWARE_FAULT = 14
_BIT_VBAT_LOW = 15
_BIT_CUTOUT = 22
_BIT_EMERGENCY = 31


def _bit(state: int, n: int) -> bool:
    return bool((state >> n) & 1)


def _finite_or_none(x: float | None) -> float | None:
    if x is None or not math.isfinite(x):
        return None
    return float(x)


@dataclass(frozen=True)
class DroneStatus:
    """What one navdata packet says about the drone.

    ``ctrl_state`` is the MAJOR control state (0..9, see ``CTRL_*``) or ``None`` when the packet had no
    demo option (bootstrap mode); ``battery_pct`` and ``altitude_m`` are ``None`` for the same reason.
    A status counts as navdata seen.
    """

    flying: bool
    ctrl_state: int | None = None
    battery_pct: float | None = None
    altitude_m: float | None = None
    emergency: bool = False
    motors_problem: bool = False
    cutout: bool = False
    software_fault: bool = False
    com_lost: bool = False
    vbat_low: bool = False

    @classmethod
    def from_navdata(
        cls,
        state: int,
        ctrl_state: int | None = None,
        battery_pct: float | None = None,
        altitude_mm: float | None = None,
    ) -> DroneStatus:
        """Build a status from the navdata header's 32-bit ``state`` word and the demo option's fields.

        ``ctrl_state`` may be the major state or the raw 32-bit demo value (major in the high 16 bits);
        both are understood. Non-finite numbers become ``None``.
        """
        major: int | None = None
        if ctrl_state is not None:
            major = ctrl_state >> 16 if ctrl_state > 0xFFFF else ctrl_state
        alt_mm = _finite_or_none(altitude_mm)
        return cls(
            flying=_bit(state, _BIT_FLYING),
            ctrl_state=major,
            battery_pct=_finite_or_none(battery_pct),
            altitude_m=None if alt_mm is None else alt_mm / 1000.0,
            emergency=_bit(state, _BIT_EMERGENCY),
            motors_problem=_bit(state, _BIT_MOTORS),
            cutout=_bit(state, _BIT_CUTOUT),
            software_fault=_bit(state, _BIT_SOFTWARE_FAULT),
            com_lost=_bit(state, _BIT_COM_LOST),
            vbat_low=_bit(state, _BIT_VBAT_LOW),
        )

    @property
    def landed(self) -> bool:
        """The drone is on the ground: major state LANDED, or the flying bit clear."""
        return self.ctrl_state == CTRL_LANDED or not self.flying

    @property
    def airborne(self) -> bool:
        """The opposite of ``landed``."""
        return not self.landed

    @property
    def ctrl_state_name(self) -> str:
        """Readable name of the major state, for logs."""
        if self.ctrl_state is None:
            return "unknown"
        return CTRL_STATE_NAMES.get(self.ctrl_state, f"state_{self.ctrl_state}")


@dataclass(frozen=True)
class NavdataSeen:
    """A navdata packet arrived that the daemon did not turn into a ``DroneStatus``.

    It keeps the navdata watchdog quiet; it does not make the pilot ready.
    """


@dataclass(frozen=True)
class VideoFrameSeen:
    """A decodable video frame arrived (keeps the video watchdog quiet)."""

    frame_number: int


@dataclass(frozen=True)
class ClassifierResult:
    """The recognizer's verdict on one frame.

    ``gesture`` is ``None`` when no hand was found. ``frame_age_s`` is the age of the frame (since it
    arrived) when this result is fed; results older than ``video.max_frame_age_s`` are never acted on.
    ``bearing_deg`` is where the operator is in the picture (``vision.detection``: degrees from the
    camera's axis, positive to the drone's right), ``None`` when unknown.
    """

    frame_number: int
    gesture: str | None
    score: float = 0.0
    distance_m: float | None = None
    frame_age_s: float = 0.0
    bearing_deg: float | None = None


@dataclass(frozen=True)
class ShutdownRequested:
    """SIGTERM or SIGINT: land now and finish."""

    reason: str = "signal"


@dataclass(frozen=True)
class ConfigReloaded:
    """SIGHUP: new settings (mapping and thresholds) replace the old ones; flight state is kept."""

    settings: Settings


OPERATOR_COMMANDS: frozenset[str] = frozenset({"hover", "land"})
"""What an operator may ask for outside gestures: nothing that takes off or flies."""


@dataclass(frozen=True)
class OperatorRequest:
    """A person asked for ``hover`` or ``land`` by other means than a gesture (the console's buttons).

    It goes through the same state machine as a gesture: land latches like a fist held in the air;
    hover stops motion like a palm in the air (and motion then needs a fresh gesture); neither can
    take off. ``source`` names where it came from, for the logs.
    """

    command: Literal["hover", "land"]
    source: str = "console"


Event = (
    DroneStatus
    | NavdataSeen
    | VideoFrameSeen
    | ClassifierResult
    | ShutdownRequested
    | ConfigReloaded
    | OperatorRequest
)
"""Everything ``Pilot.feed`` accepts."""

LogLevel = Literal["debug", "info", "warning", "error"]


@dataclass(frozen=True)
class LogEvent:
    """One structured log record decided by the control layer, emitted by the daemon.

    ``event`` is a stable snake_case name; ``fields`` its key/value context; ``time_s`` the control
    time it happened at.
    """

    event: str
    time_s: float
    level: LogLevel = "info"
    fields: Mapping[str, Any] = field(default_factory=dict)

    def emit(self, logger: Any) -> None:
        """Send this record to a structlog logger (``logs.get_logger(...)``)."""
        getattr(logger, self.level)(self.event, control_time_s=round(self.time_s, 3), **self.fields)
