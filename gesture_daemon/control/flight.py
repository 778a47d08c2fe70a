"""The flight state machine: our view of the flight phase and whether the drone should be airborne.

Owns: the flight phase (unknown, landed, taking off, flying, landing), ``wants_airborne``, the
take-off timeout and the land latch, and the ``flight_state_changed`` log events. Must not: read
gestures, apply the mapping, evaluate failsafes (the pilot asks for take-off and landing), or
touch sockets and clocks.

Theory of operation
-------------------
The phase combines what we asked for with what navdata says. ``landed`` means the drone reports
major state LANDED or the flying bit clear; ``airborne`` is the opposite; ``steady`` means a major
state of FLYING, HOVERING or TRANS_GOTOFIX (or no demo data while airborne). REF bit 9 is high
exactly in TAKING_OFF and FLYING. LANDING is a latch: nothing but a landed report leaves it.

| phase      | input                                          | next       | note |
|------------|------------------------------------------------|------------|------|
| UNKNOWN    | status: landed                                 | LANDED     | |
| UNKNOWN    | status: major TRANS_LANDING                    | LANDING    | found landing: let it land |
| UNKNOWN    | status: major TRANS_TAKEOFF                    | TAKING_OFF | found taking off |
| UNKNOWN    | status: airborne (otherwise)                   | FLYING     | found flying (restart): hover, disarmed |
| LANDED     | ``request_takeoff`` (pilot accepted it)        | TAKING_OFF | |
| LANDED     | status: airborne                               | FLYING     | someone else flew it: mirror, hover |
| TAKING_OFF | status: airborne and steady                    | FLYING     | |
| TAKING_OFF | ``takeoff_timeout_s`` passes, still landed (and not in TRANS_TAKEOFF) | LANDED | ``takeoff_failed`` |
| TAKING_OFF | ``request_land``                               | LANDING    | |
| FLYING     | ``request_land``                               | LANDING    | |
| FLYING     | status: landed for ``LANDED_CONFIRM_S``         | LANDED     | the drone came down by itself |
| LANDING    | status: landed                                 | LANDED     | |
| any        | anything else                                  | (same)     | |

FLYING leaves for LANDED only when every report for ``LANDED_CONFIRM_S`` says landed: LANDED
clears the take-off bit, which tells a flying drone to land, so one corrupt or glitchy navdata
packet must not do it. (Reports that say landed also make ``steady`` false: no motion meanwhile.)
"""

from __future__ import annotations

from enum import StrEnum

from gesture_daemon.control.events import (
    CTRL_TRANS_LANDING,
    CTRL_TRANS_TAKEOFF,
    STEADY_FLIGHT_STATES,
    DroneStatus,
    LogEvent,
)

LANDED_CONFIRM_S = 0.3
"""How long a flying drone must report landed before the phase follows (several navdata packets)."""


class FlightPhase(StrEnum):
    """Our flight phase."""

    UNKNOWN = "unknown"
    LANDED = "landed"
    TAKING_OFF = "taking_off"
    FLYING = "flying"
    LANDING = "landing"


def is_steady(status: DroneStatus) -> bool:
    """The drone is airborne in a state that takes motion commands."""
    if not status.airborne:
        return False
    return status.ctrl_state is None or status.ctrl_state in STEADY_FLIGHT_STATES


class FlightMachine:
    """Flight phase and whether the drone should be airborne; every transition goes through ``_go`` and is logged."""

    def __init__(self, takeoff_timeout_s: float) -> None:
        self.takeoff_timeout_s = takeoff_timeout_s
        self.phase = FlightPhase.UNKNOWN
        self.phase_since_s: float | None = None
        self.status: DroneStatus | None = None
        self.entered_flying_s: float | None = None
        """When the phase last became FLYING (motion needs a gesture started after this)."""
        self.airborne_since_s: float | None = None
        """When the drone last started reporting airborne."""
        self.landed_since_s: float | None = None
        """When the drone last started reporting landed (None while it reports airborne)."""

    @property
    def wants_airborne(self) -> bool:
        """The drone should be in the air: taking off or flying (the AR.Drone's REF bit 9)."""
        return self.phase in (FlightPhase.TAKING_OFF, FlightPhase.FLYING)

    @property
    def steady(self) -> bool:
        """Flying in a steady state: the only time motion commands may be sent."""
        return self.phase is FlightPhase.FLYING and self.status is not None and is_steady(self.status)

    def _go(self, to: FlightPhase, now: float, reason: str) -> list[LogEvent]:
        if to is self.phase:
            return []
        fields: dict[str, object] = {"from_phase": self.phase.value, "to_phase": to.value, "reason": reason}
        if self.status is not None:
            fields["drone_state"] = self.status.ctrl_state_name
        self.phase = to
        self.phase_since_s = now
        if to is FlightPhase.FLYING:
            self.entered_flying_s = now
        return [LogEvent("flight_state_changed", now, "info", fields)]

    def on_status(self, status: DroneStatus, now: float) -> list[LogEvent]:
        """Apply one navdata status."""
        previous = self.status
        self.status = status
        logs: list[LogEvent] = []
        if previous is None or previous.ctrl_state != status.ctrl_state or previous.flying != status.flying:
            logs.append(
                LogEvent(
                    "drone_state_changed",
                    now,
                    "info",
                    {
                        "drone_state": status.ctrl_state_name,
                        "flying_bit": status.flying,
                        "from_drone_state": previous.ctrl_state_name if previous is not None else "none",
                    },
                )
            )
        if status.airborne and (previous is None or not previous.airborne):
            self.airborne_since_s = now
        elif not status.airborne:
            self.airborne_since_s = None
        if not status.landed:
            self.landed_since_s = None
        elif self.landed_since_s is None:
            self.landed_since_s = now

        phase = self.phase
        if phase is FlightPhase.UNKNOWN:
            if status.landed:
                logs += self._go(FlightPhase.LANDED, now, "found_landed")
            elif status.ctrl_state == CTRL_TRANS_LANDING:
                logs += self._go(FlightPhase.LANDING, now, "found_landing")
            elif status.ctrl_state == CTRL_TRANS_TAKEOFF:
                logs += self._go(FlightPhase.TAKING_OFF, now, "found_taking_off")
            else:
                logs += self._go(FlightPhase.FLYING, now, "found_flying")
        elif phase is FlightPhase.LANDED:
            if status.airborne:
                logs += self._go(FlightPhase.FLYING, now, "drone_airborne")
        elif phase is FlightPhase.TAKING_OFF:
            if is_steady(status):
                logs += self._go(FlightPhase.FLYING, now, "takeoff_complete")
        elif phase is FlightPhase.FLYING:
            since = self.landed_since_s
            if since is not None and now - since >= LANDED_CONFIRM_S - 1e-9:
                logs += self._go(FlightPhase.LANDED, now, "drone_landed")
        elif phase is FlightPhase.LANDING and status.landed:
            logs += self._go(FlightPhase.LANDED, now, "landing_complete")
        return logs

    def request_takeoff(self, now: float) -> list[LogEvent]:
        """Take off (the pilot checked that it is allowed: LANDED)."""
        if self.phase is not FlightPhase.LANDED:
            return []
        return self._go(FlightPhase.TAKING_OFF, now, "takeoff_requested")

    def request_land(self, now: float, reason: str) -> list[LogEvent]:
        """Land (latched until the drone reports landed). No-op on the ground or before navdata."""
        if self.phase in (FlightPhase.TAKING_OFF, FlightPhase.FLYING):
            return self._go(FlightPhase.LANDING, now, reason)
        return []

    def tick(self, now: float) -> list[LogEvent]:
        """Time-driven transitions: the take-off timeout."""
        if (
            self.phase is FlightPhase.TAKING_OFF
            and self.phase_since_s is not None
            and now - self.phase_since_s >= self.takeoff_timeout_s
            and (self.status is None or (self.status.landed and self.status.ctrl_state != CTRL_TRANS_TAKEOFF))
        ):
            logs = [
                LogEvent("takeoff_failed", now, "warning", {"waited_s": round(now - self.phase_since_s, 3)})
            ]
            return logs + self._go(FlightPhase.LANDED, now, "takeoff_timeout")
        return []
