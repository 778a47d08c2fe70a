"""The Tello's state lines and command replies as the drone status the pilot and watchdog use; sans-IO.

Owns: the flight phase a Tello does not report, the mapping onto ``DroneStatus`` (major control
state, flying bit, battery from ``bat``, altitude from ``tof`` while it is in range and ``h`` above
it, the high-temperature rule). Must not: open sockets, read clocks, send commands.

The phase starts from what we sent (``takeoff`` → taking off, ``land`` → landing, ``emergency`` →
motors cut), but what the drone shows wins over any reply, because replies carry no tag and a late
one can answer the wrong command (a take-off's ``ok`` arriving after our ``land``)::

    on the ground     h <= 0 and tof <= TOF_LANDED_CM (both: h alone goes negative in flight below
                      the take-off point) for LANDED_LINES lines → landed, from any phase but
                      taking off; SETTLED_LINES when landing from a take-off never seen in the air
    in the air        h >= AIRBORNE_H_CM for AIRBORNE_LINES lines while landed → flying
    steady            h >= AIRBORNE_H_CM and |vgz| <= STEADY_VGZ for STEADY_LINES lines while
                      taking off → flying (the take-off's reply was lost)
    replies           take-off ok → flying; take-off error or time-out → landed unless the last line
                      is up; land ok → landed only if the last line is on the ground

Rules::

    altitude_m     (tof − TOF_GROUND_CM)/100 when 0 < tof < TOF_OUT_OF_RANGE, else h/100
    software_fault temph >= HIGH_TEMP_LAND_C (the watchdog's drone_fault rule lands)
    emergency      after our ``emergency`` until the drone is down
    flying         in every phase but LANDED
"""

from __future__ import annotations

from enum import StrEnum

from gesture_daemon.control.events import (
    CTRL_DEFAULT,
    CTRL_FLYING,
    CTRL_HOVERING,
    CTRL_LANDED,
    CTRL_TRANS_LANDING,
    CTRL_TRANS_TAKEOFF,
    DroneStatus,
)
from gesture_daemon.tello.state import TelloState

TOF_GROUND_CM = 10
TOF_OUT_OF_RANGE = 6553
HIGH_TEMP_LAND_C = 85
LANDED_LINES = 5
AIRBORNE_H_CM = 20
#: The time-of-flight sensor on the floor reads about 10 cm; above this the drone is not down.
TOF_LANDED_CM = 30
AIRBORNE_LINES = 3
#: A land sent while the drone is still on the floor taking off (motors spinning up) is no proof it
#: stopped: landed then needs five seconds of lines on the ground, not LANDED_LINES.
SETTLED_LINES = 50
#: One second of 10 Hz lines holding height: the take-off has ended even if its reply was lost.
STEADY_LINES = 10
STEADY_VGZ = 1


def on_ground(state: TelloState) -> bool:
    """The line shows a drone on the floor: ``h`` at or below 0 and ``tof`` agreeing."""
    return state.h <= 0 and 0 <= state.tof <= TOF_LANDED_CM


class TelloPhase(StrEnum):
    LANDED = "landed"
    TAKING_OFF = "taking_off"
    FLYING = "flying"
    LANDING = "landing"
    EMERGENCY = "emergency"


Change = tuple[TelloPhase | None, TelloPhase]
"""A phase change: (old, new)."""


_CTRL = {
    TelloPhase.LANDED: CTRL_LANDED,
    TelloPhase.TAKING_OFF: CTRL_TRANS_TAKEOFF,
    TelloPhase.LANDING: CTRL_TRANS_LANDING,
    TelloPhase.EMERGENCY: CTRL_DEFAULT,  # motors cut, still falling: not "landed" until the drone is down
}


class TelloStatusTracker:
    """Follows the phase from commands, replies and state lines; ``status(state)`` → ``DroneStatus``."""

    def __init__(self) -> None:
        self.phase: TelloPhase | None = None  # unknown until the first state line
        self.moving = False
        self.last: TelloState | None = None
        self._ground_lines = 0
        self._up_lines = 0
        self._steady_lines = 0
        self._seen_up = False  # the lines showed it in the air since our last take-off

    def _go(self, phase: TelloPhase) -> Change | None:
        old = self.phase
        if old is phase:
            return None
        self.phase = phase
        return old, phase

    def sent(self, name: str) -> Change | None:
        """We sent ``name`` (``takeoff``, ``land``, ``emergency``); returns the phase change, if any."""
        if name == "takeoff" and self.phase is TelloPhase.LANDED:
            self._seen_up = False
            return self._go(TelloPhase.TAKING_OFF)
        if name == "land" and self.phase in (TelloPhase.TAKING_OFF, TelloPhase.FLYING):
            self._ground_lines = 0  # the lines on the ground that count are those after the land
            return self._go(TelloPhase.LANDING)
        if name == "emergency" and self.phase is not TelloPhase.LANDED:
            return self._go(TelloPhase.EMERGENCY)
        return None

    def answered(self, name: str, ok: bool) -> Change | None:
        """``name`` got a reply (``ok``) or failed (an error, a time-out); the last line decides
        what a reply cannot (see the module docstring)."""
        last = self.last
        up = last is not None and last.h >= AIRBORNE_H_CM
        if name == "takeoff" and self.phase is TelloPhase.TAKING_OFF:
            return self._go(TelloPhase.FLYING if ok or up else TelloPhase.LANDED)
        if (
            name == "land"
            and self.phase is TelloPhase.LANDING
            and ok
            and last is not None
            and on_ground(last)
        ):
            return self._go(TelloPhase.LANDED)
        return None

    def status(self, state: TelloState) -> tuple[DroneStatus, Change | None]:
        """The status for one state line, and the phase change it caused (found, landed by itself)."""
        change = None
        self.last = state
        up = state.h >= AIRBORNE_H_CM
        self._ground_lines = self._ground_lines + 1 if on_ground(state) else 0
        self._up_lines = self._up_lines + 1 if up else 0
        self._steady_lines = self._steady_lines + 1 if up and abs(state.vgz) <= STEADY_VGZ else 0
        self._seen_up = self._seen_up or up
        settled = self.phase is TelloPhase.LANDING and not self._seen_up
        lifted = self._up_lines >= AIRBORNE_LINES and self.phase is TelloPhase.LANDED
        steady = self._steady_lines >= STEADY_LINES and self.phase is TelloPhase.TAKING_OFF
        down = self._ground_lines >= (SETTLED_LINES if settled else LANDED_LINES) and self.phase not in (
            TelloPhase.LANDED,
            TelloPhase.TAKING_OFF,  # still on the floor before it lifts: the reply says how it ended
        )
        if self.phase is None:
            change = self._go(TelloPhase.FLYING if up else TelloPhase.LANDED)
        elif down:
            change = self._go(TelloPhase.LANDED)
        elif lifted or steady:
            change = self._go(TelloPhase.FLYING)
        phase = self.phase or TelloPhase.LANDED
        ctrl = _CTRL.get(phase, CTRL_FLYING if self.moving else CTRL_HOVERING)
        if 0 < state.tof < TOF_OUT_OF_RANGE:
            altitude_m = max(0, state.tof - TOF_GROUND_CM) / 100.0
        else:
            altitude_m = max(0, state.h) / 100.0
        status = DroneStatus(
            flying=phase is not TelloPhase.LANDED,
            ctrl_state=ctrl,
            battery_pct=float(state.bat),
            altitude_m=altitude_m,
            emergency=phase is TelloPhase.EMERGENCY,
            software_fault=state.temph >= HIGH_TEMP_LAND_C,
        )
        return status, change
