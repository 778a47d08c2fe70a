"""The Tello's state lines and command replies as the drone status the pilot and watchdog use; sans-IO.

Owns: the flight phase a Tello does not report (it is known from what we sent and what it answered:
``takeoff`` → taking off → ``ok`` → flying; ``land`` → landing → ``ok`` → landed; ``emergency`` →
motors cut), the mapping onto ``DroneStatus`` (major control state, flying bit, battery from ``bat``,
altitude from ``tof`` while it is in range and ``h`` above it, the high-temperature rule), and noticing
a landing the drone made by itself (its 15 s rule, a low battery): ``h`` at 0 for ``LANDED_LINES``
lines in a row. Must not: open sockets, read clocks, send commands.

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


class TelloPhase(StrEnum):
    LANDED = "landed"
    TAKING_OFF = "taking_off"
    FLYING = "flying"
    LANDING = "landing"
    EMERGENCY = "emergency"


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
        self._zero_lines = 0

    def _go(self, phase: TelloPhase) -> tuple[TelloPhase | None, TelloPhase] | None:
        old = self.phase
        if old is phase:
            return None
        self.phase = phase
        return old, phase

    def sent(self, name: str) -> tuple[TelloPhase | None, TelloPhase] | None:
        """We sent ``name`` (``takeoff``, ``land``, ``emergency``); returns the phase change, if any."""
        if name == "takeoff" and self.phase is TelloPhase.LANDED:
            return self._go(TelloPhase.TAKING_OFF)
        if name == "land" and self.phase in (TelloPhase.TAKING_OFF, TelloPhase.FLYING):
            return self._go(TelloPhase.LANDING)
        if name == "emergency" and self.phase is not TelloPhase.LANDED:
            return self._go(TelloPhase.EMERGENCY)
        return None

    def answered(self, name: str, ok: bool, h_cm: int | None) -> tuple[TelloPhase | None, TelloPhase] | None:
        """``name`` got a reply (``ok``) or failed (an error, a time-out; ``h_cm`` the last height)."""
        up = h_cm is not None and h_cm >= AIRBORNE_H_CM
        if name == "takeoff" and self.phase is TelloPhase.TAKING_OFF:
            return self._go(TelloPhase.FLYING if ok or up else TelloPhase.LANDED)
        if name == "land" and self.phase is TelloPhase.LANDING and ok:
            return self._go(TelloPhase.LANDED)
        return None

    def status(self, state: TelloState) -> tuple[DroneStatus, tuple[TelloPhase | None, TelloPhase] | None]:
        """The status for one state line, and the phase change it caused (found, landed by itself)."""
        change = None
        self._zero_lines = self._zero_lines + 1 if state.h <= 0 else 0
        if self.phase is None:
            change = self._go(TelloPhase.FLYING if state.h >= AIRBORNE_H_CM else TelloPhase.LANDED)
        elif self._zero_lines >= LANDED_LINES and self.phase in (
            TelloPhase.FLYING,
            TelloPhase.LANDING,
            TelloPhase.EMERGENCY,
        ):
            change = self._go(TelloPhase.LANDED)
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
