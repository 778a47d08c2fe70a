"""The one drone interface the daemon talks to, and the one factory that picks the driver.

Owns: the ``Drone`` protocol every driver implements, the drone-neutral ``DroneReport`` (phase,
battery, altitude, speeds, link health, the drone's own alarms), ``DroneHooks`` (the callables a
driver is handed: never the daemon itself), ``LinkFigures`` (the counters the run summary prints),
``DecodedFrame`` (a decoded picture, re-exported so nothing above ``link/`` imports the decoder),
and ``open_drone(settings, hooks)``, which chooses the driver from ``drone.model``. Must not: speak
a drone's protocol (``ardrone_driver`` and ``tello_driver`` do), decide what to fly (the pilot does).

Theory of operation
-------------------
A driver is built with hooks and owns its sockets. ``start()`` binds them. ``run()`` is the *core*
(the state stream and the command loop; it returns only after ``stop()``, and an exception from it
is a core crash: the caller lands with ``last_ditch_land()``); ``run_video()`` receives and decodes
the pictures and hands each one to ``hooks.on_picture``. Each command-loop tick the driver asks
``hooks.decide(now)`` for the pilot's decision and ``apply``\\ s it: the intent and motion go to the
wire in the drone's own words; keep-alive is earned (a decision whose keep-alive the daemon withholds
through ``hooks.healthy(now)`` sends nothing but a landing in progress). The drone's state reaches
the pilot as ``DroneStatus`` through ``hooks.on_status``; ``report()`` is the same for people.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from enum import StrEnum
from typing import TYPE_CHECKING, Any, Protocol

from gesture_daemon.control.events import (
    CTRL_TRANS_LANDING,
    CTRL_TRANS_TAKEOFF,
    STEADY_FLIGHT_STATES,
    DroneStatus,
)
from gesture_daemon.control.pilot import Decision
from gesture_daemon.errors import InternalError
from gesture_daemon.link.h264 import DecodedFrame

__all__ = [
    "DecodedFrame",
    "Drone",
    "DroneHooks",
    "DronePhase",
    "DroneReport",
    "LinkFigures",
    "open_drone",
    "phase_of",
]

if TYPE_CHECKING:
    from gesture_daemon.config import Settings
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


class Drone(Protocol):
    """One drone behind its driver (see the module docstring)."""

    model: str

    async def start(self) -> None:
        """Bind the sockets and resolve the drone; ``UserInputError`` when that is impossible."""

    async def run(self) -> None:
        """The core: state stream and command loop, until ``stop()``."""

    async def run_video(self) -> None:
        """Receive and decode pictures until ``stop_video()`` or cancellation."""

    def stop_video(self) -> None:
        """Ask ``run_video`` to return."""

    async def stop(self) -> None:
        """End everything and close the sockets (idempotent)."""

    def apply(self, decision: Decision | None, now: float) -> int:
        """The pilot's decision for this tick to the wire; returns the datagrams sent."""

    def report(self) -> DroneReport:
        """The drone now, for people (status lines, picture notes, the console)."""

    def figures(self) -> LinkFigures:
        """Counters for the run summary."""

    async def last_ditch_land(self) -> None:
        """The core died: land from a fresh socket for a moment, whatever else is broken."""


def open_drone(settings: Settings, hooks: DroneHooks, *, clock: Callable[[], float]) -> Drone:
    """The driver for ``settings.drone.model`` (the only place the model is looked at)."""
    model = settings.drone.model
    if model == "ardrone2":
        from gesture_daemon.link.ardrone_driver import ArDroneDriver

        return ArDroneDriver(settings, hooks, clock=clock)
    if model == "tello":
        from gesture_daemon.link.tello_driver import TelloDriver

        return TelloDriver(settings, hooks, clock=clock)
    raise InternalError(f"no driver for drone model {model!r}")
