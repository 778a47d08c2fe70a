"""A recorded flight folder turned into the time series and marks a review draws.

Owns: ``load_review_data``: reading a flight folder tolerantly (a flight cut short by a kill or a
full disk gives what is there, with ``missing`` saying what is not), decoding the navdata into
altitude, battery, velocities and yaw rate, and sorting the events into the timeline's marks.
Must not: draw anything (``review.plots``), decode video (``review.thumbnails``), or write files.

Times are seconds since the recording started (``flight.json``'s ``clock_t0_s``; without it, the
first recorded time).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from gesture_daemon.ardrone.navdata import decode_navdata
from gesture_daemon.errors import DroneDataError, UserInputError
from gesture_daemon.recorder import layout

FLIGHT_FILES = (layout.SUMMARY, layout.EVENTS, layout.NAVDATA, layout.FRAMES, layout.VIDEO)


class NotAFlightError(UserInputError):
    """The folder holds none of the files the flight recorder writes."""


@dataclass(frozen=True)
class Mark:
    """One thing on the timeline: at ``t_s``, of a ``lane`` (phase, command, refused, failsafe,
    fault, picture), with a short label; ``end_s`` for what lasts (a phase, a failsafe, a
    simulated fault with a duration)."""

    lane: str
    t_s: float
    label: str
    end_s: float | None = None
    detail: str = ""


@dataclass
class Series:
    """Sampled values: ``t`` in seconds since the start, and named columns of the same length."""

    t: np.ndarray
    columns: dict[str, np.ndarray] = field(default_factory=dict)

    def __len__(self) -> int:
        return len(self.t)


def _empty() -> Series:
    return Series(np.zeros(0))


@dataclass
class ReviewData:
    """Everything the review page shows of one flight."""

    folder: Path
    summary: dict[str, Any]
    t0_s: float
    duration_s: float
    navdata: Series = field(default_factory=_empty)
    """altitude_m, battery_pct, vx_m_s, vy_m_s, vz_m_s, yaw_rate_deg_s."""
    navdata_gaps: Series = field(default_factory=_empty)
    """gap_s: time since the packet before."""
    frames: Series = field(default_factory=_empty)
    """pts_ms, frame_number: one row per recorded video frame."""
    classified: Series = field(default_factory=_empty)
    """score, distance_m, bearing_deg, latency_s (NaN where no hand), and ``gestures`` alongside."""
    gestures: list[str | None] = field(default_factory=list)
    navdata_packets: int = 0
    marks: list[Mark] = field(default_factory=list)
    commands: list[Mark] = field(default_factory=list)
    missing: list[str] = field(default_factory=list)
    """Lines saying what the folder lacks or what is cut short."""

    @property
    def has_video(self) -> bool:
        return (self.folder / layout.VIDEO).is_file() and len(self.frames) > 0


def _read_summary(folder: Path, missing: list[str]) -> dict[str, Any]:
    path = folder / layout.SUMMARY
    if not path.is_file():
        missing.append(f"{layout.SUMMARY} is missing: no start time, counters or settings")
        return {}
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (json.JSONDecodeError, UnicodeDecodeError, OSError):
        missing.append(f"{layout.SUMMARY} is unreadable: no start time, counters or settings")
        return {}
    if not isinstance(data, dict):
        missing.append(f"{layout.SUMMARY} is not a JSON object")
        return {}
    if "exit_code" not in data and "stopped_early" not in data:
        missing.append("the recording has no end (flight.json was never finished: killed or out of disk)")
    elif data.get("stopped_early"):
        missing.append(f"recording stopped early: {data['stopped_early']}")
    return data


def _read_navdata(folder: Path, missing: list[str]) -> list[tuple[float, bytes]]:
    path = folder / layout.NAVDATA
    if not path.is_file():
        missing.append(f"{layout.NAVDATA} is missing: no altitude, battery, velocities or navdata gaps")
        return []
    out: list[tuple[float, bytes]] = []
    try:
        for record in layout.iter_navdata(path):
            out.append(record)
    except UserInputError as err:
        missing.append(f"{layout.NAVDATA}: {err} (kept the {len(out)} packets before)")
    return out


def _navdata_series(packets: list[tuple[float, bytes]], t0: float) -> tuple[Series, Series]:
    rows: list[tuple[float, float, float, float, float, float, float]] = []
    for arrival, data in packets:
        try:
            nav = decode_navdata(data)
        except DroneDataError:
            continue
        demo = nav.demo
        if not nav.checksum_ok or demo is None:
            continue
        rows.append(
            (
                arrival - t0,
                demo.altitude_mm / 1000.0,
                float(demo.battery_pct),
                demo.vx_mm_s / 1000.0,
                demo.vy_mm_s / 1000.0,
                demo.vz_mm_s / 1000.0,
                demo.psi_mdeg / 1000.0,
            )
        )
    arrivals = np.array([a - t0 for a, _ in packets], dtype=float)
    gaps = Series(arrivals[1:], {"gap_s": np.diff(arrivals)}) if len(arrivals) > 1 else _empty()
    if not rows:
        return _empty(), gaps
    a = np.array(rows, dtype=float)
    t, yaw = a[:, 0], np.unwrap(np.radians(a[:, 6]))
    dt = np.diff(t)
    rate = np.zeros(len(t))
    ok = dt > 1e-6
    rate[1:][ok] = np.degrees(np.diff(yaw)[ok] / dt[ok])
    columns = {
        "altitude_m": a[:, 1],
        "battery_pct": a[:, 2],
        "vx_m_s": a[:, 3],
        "vy_m_s": a[:, 4],
        "vz_m_s": a[:, 5],
        "yaw_rate_deg_s": rate,
    }
    return Series(t, columns), gaps


def _num(value: Any) -> float:
    return float(value) if isinstance(value, int | float) else math.nan


FAULT_DETAIL_KEYS = ("percent", "channel", "latency_ms", "level_pct", "speed_m_s", "mode")
"""The fields of a simulator fault worth a word on the timeline (``sim.faults``)."""


def _fault_detail(e: dict[str, Any]) -> str:
    """``simulated`` and the fault's own figures, e.g. ``simulated, percent 30``."""
    extra = [f"{k} {e[k]}" for k in FAULT_DETAIL_KEYS if e.get(k) is not None]
    return ", ".join(["simulated", *extra])


def _marks(events: list[dict[str, Any]], t0: float, end: float) -> tuple[list[Mark], list[Mark]]:
    """The timeline's marks and the accepted commands (for the thumbnails), from ``events.jsonl``."""
    marks: list[Mark] = []
    commands: list[Mark] = []
    phase: tuple[str, float] | None = None
    open_failsafes: dict[str, tuple[float, str]] = {}
    open_faults: dict[str, tuple[float, str]] = {}
    for e in events:
        if e.get("kind") != "event" or not isinstance(e.get("t_s"), int | float):
            continue
        t, name = float(e["t_s"]) - t0, str(e.get("event"))
        if name == "flight_state_changed":
            if phase is not None:
                marks.append(Mark("phase", phase[1], phase[0], end_s=t))
            phase = (str(e.get("to_phase")), t)
        elif name == "command_accepted":
            source = e.get("gesture") or e.get("source") or ""
            m = Mark("command", t, str(e.get("command")), detail=f"from {source}" if source else "")
            marks.append(m)
            commands.append(m)
        elif name == "command_rejected":
            marks.append(Mark("refused", t, str(e.get("command")), detail=str(e.get("reason", ""))))
        elif name == "failsafe_triggered":
            rule = str(e.get("rule"))
            open_failsafes.setdefault(rule, (t, str(e.get("action", ""))))
        elif name == "failsafe_cleared":
            rule = str(e.get("rule"))
            if rule in open_failsafes:
                start, action = open_failsafes.pop(rule)
                marks.append(Mark("failsafe", start, rule, end_s=t, detail=action))
        elif name == "sim_fault_started":
            fault = str(e.get("fault"))
            if isinstance(e.get("duration"), int | float):
                open_faults.setdefault(fault, (t, _fault_detail(e)))
            else:  # a fault with no duration (a TCP drop, a battery set to a level) is a moment
                marks.append(Mark("fault", t, fault, detail=_fault_detail(e)))
        elif name == "sim_fault_ended":
            fault = str(e.get("fault"))
            if fault in open_faults:
                start, detail = open_faults.pop(fault)
                marks.append(Mark("fault", start, fault, end_s=t, detail=detail))
        elif name in ("takeoff_failed", "decision_error") or (
            name == "drone_state_changed" and e.get("drone_state") == "emergency"
        ):
            marks.append(Mark("fault", t, name if name != "drone_state_changed" else "emergency"))
        elif name in ("picture_requested", "picture_saved", "picture_taken"):
            marks.append(Mark("picture", t, name.removeprefix("picture_")))
    if phase is not None:
        marks.append(Mark("phase", phase[1], phase[0], end_s=max(end, phase[1])))
    for fault, (start, detail) in open_faults.items():
        marks.append(Mark("fault", start, fault, end_s=max(end, start), detail=detail))
    for rule, (start, action) in open_failsafes.items():
        marks.append(Mark("failsafe", start, rule, end_s=max(end, start), detail=f"{action} (never cleared)"))
    marks.sort(key=lambda m: m.t_s)
    return marks, commands


def load_review_data(folder: Path) -> ReviewData:
    """Read ``folder`` for a review; a folder that is not a flight is a ``NotAFlightError``."""
    if not folder.is_dir():
        raise NotAFlightError(f"{folder}: no such folder (expected a recorded flight folder)")
    present = [n for n in FLIGHT_FILES if (folder / n).is_file()]
    if not present:
        raise NotAFlightError(
            f"{folder}: not a recorded flight (none of {', '.join(FLIGHT_FILES)}); "
            "flights are the sub-folders of record.dir"
        )
    missing: list[str] = []
    summary = _read_summary(folder, missing)
    packets = _read_navdata(folder, missing)
    frames: list[layout.FrameRow] = []
    if (folder / layout.FRAMES).is_file():
        frames = layout.read_frames(folder / layout.FRAMES)
    else:
        missing.append(f"{layout.FRAMES} is missing: no video frames/s, dropped frames or thumbnails")
    if not (folder / layout.VIDEO).is_file():
        missing.append(f"{layout.VIDEO} is missing: no thumbnails")
    events: list[dict[str, Any]] = []
    if (folder / layout.EVENTS).is_file():
        events = layout.read_events(folder / layout.EVENTS)
    else:
        missing.append(f"{layout.EVENTS} is missing: no timeline, gestures or latency")
    times = [p[0] for p in packets] + [f.arrival_s for f in frames]
    times += [float(e["t_s"]) for e in events if isinstance(e.get("t_s"), int | float)]
    t0 = summary.get("clock_t0_s")
    if not isinstance(t0, int | float):
        t0 = min(times) if times else 0.0
    t0 = float(t0)
    duration = max(times) - t0 if times else 0.0
    nav, gaps = _navdata_series(packets, t0)
    data = ReviewData(folder, summary, t0, max(0.0, duration), nav, gaps, missing=missing)
    data.navdata_packets = len(packets)
    if frames:
        data.frames = Series(
            np.array([f.arrival_s - t0 for f in frames]),
            {
                "pts_ms": np.array([f.pts_ms for f in frames], dtype=float),
                "frame_number": np.array([f.frame_number for f in frames], dtype=float),
            },
        )
    seen = [e for e in events if e.get("kind") == "classified" and isinstance(e.get("t_s"), int | float)]
    if seen:
        data.classified = Series(
            np.array([float(e["t_s"]) - t0 for e in seen]),
            {k: np.array([_num(e.get(k)) for e in seen]) for k in ("score", "distance_m", "bearing_deg")}
            | {"latency_s": np.array([_num(e.get("latency_s")) for e in seen])},
        )
        data.gestures = [None if e.get("gesture") is None else str(e["gesture"]) for e in seen]
    elif events:
        missing.append("no recognizer results in events.jsonl (recorded before they were): no gesture strip")
    data.marks, data.commands = _marks(events, t0, data.duration_s)
    return data
