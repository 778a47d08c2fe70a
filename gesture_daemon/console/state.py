"""The console's picture of the daemon, built from the telemetry stream alone.

Owns: ``ConsoleState``, which folds published items (``decision``, ``event``, ``navdata``,
``frame``, ``classified``) into one JSON-able snapshot: flight phase, the steady gesture and how far
its hold has come toward the command it will fire, the last accepted and refused commands, active
failsafes, battery, altitude, operator distance, link and video health, frame counters. Must not:
touch the pilot, the links or a socket; it is fed items and asked for snapshots, with times passed
in (the daemon's monotonic clock).

Hold progress comes from the ``gesture_recognized`` / ``gesture_released`` / ``operator_lost``
events and the mapping's hold times: the binding the gesture reaches next (the shortest ``hold_s``
above the time held, in the table of the current phase) and the fraction of its hold done.
"""

from __future__ import annotations

import collections
from dataclasses import dataclass
from typing import Any

from gesture_daemon.config import Settings
from gesture_daemon.telemetry import Item

FPS_WINDOW_S = 2.0
"""Frame rates are averaged over this many seconds."""


@dataclass
class _Hold:
    gesture: str
    since_s: float


def _round(x: float | None, nd: int = 2) -> float | None:
    return None if x is None else round(float(x), nd)


class ConsoleState:
    """Folds telemetry items into a snapshot; one instance per console."""

    def __init__(self, settings: Settings) -> None:
        self.settings = settings
        self.decision: Any = None
        self._hold: _Hold | None = None
        self.last_accepted: dict[str, Any] | None = None
        self.last_refused: dict[str, Any] | None = None
        self.battery_pct: float | None = None
        self.altitude_m: float | None = None
        self.drone_state: int | None = None
        self.last_navdata_s: float | None = None
        self.last_frame_s: float | None = None
        self.last_frame_number: int | None = None
        self.operator_distance_m: float | None = None
        self.detection: Any = None
        self.frames_decoded = 0
        self.frames_classified = 0
        self.frames_missing = 0
        self._frame_times: collections.deque[float] = collections.deque(maxlen=256)
        self.dropped_items = 0

    # ------------------------------------------------------------------ feeding

    def apply(self, item: Item) -> None:
        """Take one published item into account."""
        kind, t, p = item.kind, item.t_s, item.payload
        if kind == "decision":
            self.decision = p
        elif kind == "event":
            name, fields = p
            self._on_event(str(name), dict(fields), t)
        elif kind == "navdata":
            nav, arrival = p
            self.last_navdata_s = float(arrival)
            demo = nav.demo
            if demo is not None:
                self.battery_pct = float(demo.battery_pct)
                self.altitude_m = float(demo.altitude_mm) / 1000.0
                self.drone_state = (
                    int(demo.ctrl_state) >> 16 if demo.ctrl_state > 0xFFFF else int(demo.ctrl_state)
                )
        elif kind == "frame":
            n = int(p.frame_number)
            if self.last_frame_number is not None and n > self.last_frame_number + 1:
                self.frames_missing += n - self.last_frame_number - 1
            self.last_frame_number = n
            self.frames_decoded += 1
            self.last_frame_s = t
            self._frame_times.append(t)
        elif kind == "classified":
            self.frames_classified += 1
            det = p.detection
            self.detection = det
            if det is not None:
                self.operator_distance_m = float(det.distance_m)

    def _on_event(self, name: str, fields: dict[str, Any], t: float) -> None:
        if name == "gesture_recognized":
            self._hold = _Hold(str(fields.get("gesture")), t)
        elif name in ("gesture_released", "operator_lost"):
            self._hold = None
        elif name == "command_accepted":
            self.last_accepted = {
                "command": fields.get("command"),
                "gesture": fields.get("gesture"),
                "source": fields.get("source", "gesture"),
                "phase": fields.get("phase"),
                "t_s": t,
            }
        elif name == "command_rejected":
            self.last_refused = {
                "command": fields.get("command"),
                "gesture": fields.get("gesture"),
                "source": fields.get("source", "gesture"),
                "reason": fields.get("reason"),
                "phase": fields.get("phase"),
                "t_s": t,
            }

    # ------------------------------------------------------------------ reading

    def hold(self, now: float) -> dict[str, Any] | None:
        """The steady gesture's hold: time held, the command it reaches next, and the fraction done."""
        h = self._hold
        if h is None:
            return None
        held = max(0.0, now - h.since_s)
        phase = str(self.decision.phase) if self.decision is not None else "unknown"
        table = self.settings.control.mapping.get("landed" if phase == "landed" else "flying", {})
        bindings = sorted(table.get(h.gesture, []), key=lambda b: b.hold_s)
        pending = [b for b in bindings if b.hold_s > held]
        out: dict[str, Any] = {"gesture": h.gesture, "held_s": round(held, 2)}
        if pending:
            target = pending[0]
            out.update(
                command=target.command.value,
                hold_s=target.hold_s,
                progress=round(held / target.hold_s, 3),
                remaining_s=round(target.hold_s - held, 2),
            )
        elif bindings:
            out.update(
                command=bindings[-1].command.value, hold_s=bindings[-1].hold_s, progress=1.0, remaining_s=0.0
            )
        else:
            out.update(command=None, hold_s=None, progress=None, remaining_s=None)
        return out

    def fps(self, now: float) -> float:
        """Decoded frames per second over the last ``FPS_WINDOW_S``."""
        recent = [t for t in self._frame_times if now - t <= FPS_WINDOW_S]
        return round(len(recent) / FPS_WINDOW_S, 1)

    def snapshot(self, now: float) -> dict[str, Any]:
        """Everything the page shows, as plain JSON types."""
        d = self.decision
        w = self.settings.watchdog
        nav_age = None if self.last_navdata_s is None else max(0.0, now - self.last_navdata_s)
        vid_age = None if self.last_frame_s is None else max(0.0, now - self.last_frame_s)

        def ago(rec: dict[str, Any] | None) -> dict[str, Any] | None:
            if rec is None:
                return None
            return {**{k: v for k, v in rec.items() if k != "t_s"}, "ago_s": round(now - rec["t_s"], 1)}

        det = self.detection
        return {
            "ready": bool(d is not None and d.ready),
            "phase": "starting" if d is None else str(d.phase),
            "gesture": None if d is None else d.gesture,
            "active_command": None if d is None or d.active_command is None else str(d.active_command),
            "armed": bool(d is not None and d.armed),
            "shutting_down": bool(d is not None and d.shutting_down),
            "hold": self.hold(now),
            "detection": None
            if det is None
            else {"gesture": det.gesture, "score": round(float(det.score), 3), "box": list(det.box)},
            "last_accepted": ago(self.last_accepted),
            "last_refused": ago(self.last_refused),
            "failsafe": "none" if d is None else str(d.failsafe),
            "failsafes": [] if d is None else list(d.failsafe_rules),
            "battery_pct": _round(self.battery_pct, 0),
            "altitude_m": _round(self.altitude_m),
            "operator_distance_m": _round(self.operator_distance_m),
            "link": {"up": nav_age is not None and nav_age < w.navdata_hover_s, "age_s": _round(nav_age)},
            "video": {
                "up": vid_age is not None and vid_age < w.video_hover_s,
                "age_s": _round(vid_age),
                "fps": self.fps(now),
            },
            "frames": {
                "decoded": self.frames_decoded,
                "classified": self.frames_classified,
                "missing": self.frames_missing,
                "not_classified": max(0, self.frames_decoded - self.frames_classified),
                "console_dropped": self.dropped_items,
            },
        }
