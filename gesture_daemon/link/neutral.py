"""The drone-neutral values of the drone interface (``link.drone``), shared by every driver.

Owns: ``DronePhase`` and ``DroneReport`` (phase, battery, altitude, speeds, link health, the drone's
own alarms) with ``phase_of`` (a ``DroneStatus``'s phase), ``DroneHooks`` (the callables a driver is
handed: never the daemon itself) and ``LinkFigures`` (the counters the run summary prints). Must not:
import a driver or a protocol (the drivers import this; ``link.drone`` re-exports it).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from enum import StrEnum
from typing import TYPE_CHECKING, Any

from gesture_daemon.control.events import (
    CTRL_TRANS_LANDING,
    CTRL_TRANS_TAKEOFF,
    STEADY_FLIGHT_STATES,
    DroneStatus,
)
from gesture_daemon.control.pilot import Decision
from gesture_daemon.link.h264 import DecodedFrame

if TYPE_CHECKING:
    from gesture_daemon.link.command_loop import PeriodStats


class DronePhase(StrEnum):
    """What the drone says it is doing, in no drone's words."""

    UNKNOWN = "unknown"
    LANDED = "landed"
    TAKING_OFF = "taking_off"
    FLYING = "flying"
    LANDING = "landing"
    EMERGENCY = "emergency"


_ALARMS = ("emergency", "motors_problem", "cutout", "software_fault", "com_lost", "vbat_low")


@dataclass(frozen=True)
class DroneReport:
    """The drone as its driver last heard it (``None``: not reported yet, or not by this drone)."""

    model: str
    phase: DronePhase
    battery_pct: float | None
    altitude_m: float | None
    velocity_m_s: tuple[float, float, float] | None
    """(forward, right, up) in the drone's frame, as the drone estimates it."""
    link_up: bool
    """The state stream arrives."""
    video_up: bool
    """Pictures arrive."""
    alarms: tuple[str, ...]
    """The drone's own alarms (``emergency``, ``motors_problem``, ``cutout``, ``software_fault``,
    ``com_lost``, ``vbat_low``) that are raised now."""

    @classmethod
    def from_status(
        cls,
        model: str,
        status: DroneStatus | None,
        *,
        velocity_m_s: tuple[float, float, float] | None,
        link_up: bool,
        video_up: bool,
    ) -> DroneReport:
        """The report for the pilot's ``DroneStatus`` (the drivers build both from one packet)."""
        if status is None:
            return cls(model, DronePhase.UNKNOWN, None, None, velocity_m_s, link_up, video_up, ())
        alarms = tuple(name for name in _ALARMS if getattr(status, name))
        return cls(
            model,
            phase_of(status),
            status.battery_pct,
            status.altitude_m,
            velocity_m_s,
            link_up,
            video_up,
            alarms,
        )


def phase_of(status: DroneStatus) -> DronePhase:
    """The drone-neutral phase of a status (the major states both drivers map onto)."""
    if status.emergency or status.cutout:
        return DronePhase.EMERGENCY
    if status.landed:
        return DronePhase.LANDED
    if status.ctrl_state == CTRL_TRANS_TAKEOFF:
        return DronePhase.TAKING_OFF
    if status.ctrl_state == CTRL_TRANS_LANDING:
        return DronePhase.LANDING
    if status.ctrl_state is None or status.ctrl_state in STEADY_FLIGHT_STATES:
        return DronePhase.FLYING
    return DronePhase.UNKNOWN


@dataclass(frozen=True)
class DroneHooks:
    """What a driver may call: the daemon's decisions, health, and sinks for what the drone says."""

    decide: Callable[[float], Decision | None]
    """The pilot's decision for the tick at ``now`` (None: the pilot failed; the driver lands)."""
    healthy: Callable[[float], bool]
    """Whether the daemon earns the keep-alive at ``now``."""
    on_status: Callable[[DroneStatus, float], None]
    """Every drone status, with its arrival time."""
    on_picture: Callable[[DecodedFrame, float], None]
    """Every decoded picture, with the time it was decoded."""
    beat: Callable[[str, float], None] = lambda name, now: None
    """A task of the driver's made progress (the daemon's wedged-task rule)."""
    publish: Callable[[str, float, Any], None] = lambda kind, t, item: None
    """Raw material for the recorder and the console (``telemetry.Telemetry.publish``)."""


@dataclass(frozen=True)
class LinkFigures:
    """The driver's counters for the run summary."""

    frames_received: int
    frames_decoded: int
    dropped_backlog: int
    decode_errors: int
    ticks: int
    period: PeriodStats
    """Measured command-loop periods."""
    work: PeriodStats
    """Real time one tick took."""
