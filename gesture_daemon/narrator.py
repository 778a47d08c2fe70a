"""Readable progress for a person watching (``run --narrate``, used by ``make run``), and the
simulated drone's track.

Owns: ``Narrator`` (one line per event a person cares about: gestures, commands, phases, failsafes,
pictures, shutdown) and ``SimTrack`` (the in-process simulator's position sampled for the run
summary and narrated when it moves, with its phase changes and faults). Must not: decide anything,
read the drone's wire (the simulator's ``state()`` and ``events`` are its own API).
"""

from __future__ import annotations

import time
from collections import deque
from typing import Any, ClassVar, TextIO


class Narrator:
    """Readable progress lines for a person watching (``run --narrate``, used by ``make run``)."""

    _EVENTS: ClassVar[dict[str, str]] = {
        "gesture_recognized": "seen",
        "gesture_released": "released",
        "operator_lost": "operator lost",
        "command_accepted": "command",
        "command_rejected": "rejected",
        "flight_state_changed": "daemon phase",
        "failsafe_triggered": "FAILSAFE",
        "failsafe_cleared": "failsafe cleared",
        "picture_countdown_started": "countdown",
        "picture_saved": "picture",
        "shutdown_started": "shutdown",
    }

    def __init__(self, out: TextIO, t0: float) -> None:
        self._out = out
        self._t0 = t0

    def say(self, now: float, what: str, text: str) -> None:
        """Print one line: time since start, a tag, the text."""
        self._out.write(f"{now - self._t0:7.1f}s  {what:<16} {text}\n")
        self._out.flush()

    def event(self, now: float, name: str, fields: dict[str, Any]) -> None:
        """Narrate a structured event if it is one a person cares about."""
        tag = self._EVENTS.get(name)
        if tag is None or fields.get("reason") == "landing_latched":
            return  # the fist still held while the drone lands says nothing new
        keys = (
            "gesture",
            "command",
            "score",
            "distance_m",
            "held_s",
            "from_phase",
            "to_phase",
            "rule",
            "action",
            "reason",
            "countdown_s",
            "path",
        )
        parts = [f"{k}={fields[k]}" for k in keys if k in fields and fields[k] is not None]
        self.say(now, tag, " ".join(parts))


class SimTrack:
    """The in-process simulator's track (``sample(now)`` every status round), narrated if asked."""

    def __init__(self, simulator: Any, narrator: Narrator | None, started_s: float) -> None:
        self._sim = simulator
        self._narrator = narrator
        self.started_s = started_s
        self.points: deque[dict[str, Any]] = deque(maxlen=4000)
        self._last_event_t = -float("inf")
        self._last_told: tuple[float, float, float] | None = None

    def sample(self, now: float) -> None:
        """Take one point of the track; narrate a move of more than 25 cm and new simulator events."""
        state = self._sim.state()
        point = {
            "t_s": round(now - self.started_s, 2),
            "clock_s": round(now, 3),  # the daemon's clock, as in the pilot's control_time_s
            "unix_s": round(time.time(), 3),
            "phase": state["phase"],
            "x_m": round(state["x_m"], 3),
            "y_m": round(state["y_m"], 3),
            "z_m": round(state["z_m"], 3),
            "operator_distance_m": round(state["operator_distance_m"], 3),
            "heading_deg": round(state.get("psi_deg", 0.0), 1),
            "operator_bearing_deg": round(state.get("operator_bearing_deg", 0.0), 1),
        }
        self.points.append(point)
        if self._narrator is None:
            return
        where = (point["x_m"], point["operator_distance_m"], point["z_m"])
        if self._last_told is None or max(abs(a - b) for a, b in zip(where, self._last_told)) > 0.25:
            self._last_told = where
            self._narrator.say(
                now,
                "drone at",
                f"x={where[0]:+.2f} m (right +), {where[1]:.2f} m from the operator, altitude {where[2]:.2f} m",
            )
        events = self._sim.events
        fresh = [r for r in events if float(r.get("t_s", 0.0)) > self._last_event_t]
        if fresh:
            self._last_event_t = max(float(r.get("t_s", 0.0)) for r in fresh)
        for record in fresh:
            if record.get("event") == "sim_phase_changed":
                self._narrator.say(
                    now, "drone", f"{record.get('old')} -> {record.get('new')} ({record.get('reason')})"
                )
            elif record.get("event") == "sim_fault_started":
                self._narrator.say(now, "fault", str(record.get("fault")))
            elif record.get("event") == "sim_fault_ended":
                self._narrator.say(now, "fault over", str(record.get("fault")))
