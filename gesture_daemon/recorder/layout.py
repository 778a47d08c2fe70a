"""What a recorded flight folder holds, and reading it back.

Owns: the file names and formats of one flight folder, and readers for them (``read_flight``).
Must not: write anything (``recorder.writer`` does) or interpret what was recorded.

A flight folder (named by its start time in UTC, ``20261217T212132Z``) holds:

- ``video.mp4``: the drone's H.264 exactly as received (no re-encoding), remuxed by PyAV into a
  fragmented MP4 (playable even when the daemon was killed mid-flight); times in milliseconds
  since the first recorded frame; it starts at the first IDR frame;
- ``frames.csv``: one row per video frame in the MP4: ``pts_ms,arrival_s,frame_number,keyframe,bytes``;
- ``navdata.bin``: every navdata packet as received: the magic ``GDNAV001``, then per packet a
  little-endian ``float64`` arrival time and ``uint32`` length, then the packet's bytes;
- ``events.jsonl``: the daemon's structured events (``"kind": "event"``), its decisions when they
  change (``"kind": "decision"``) and every recognizer result (``"kind": "classified"``), one JSON
  object per line, each with ``t_s``;
- ``flight.json``: a summary: start time, clock, counters, sizes, why recording stopped;
- ``review.html``, later: the flight's review page (``gesture-daemon review``), not the recorder's.

Times (``arrival_s``, ``t_s``) are the daemon's monotonic clock; ``flight.json`` maps it to UTC.
"""

from __future__ import annotations

import csv
import json
import struct
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from gesture_daemon.errors import UserInputError

VIDEO = "video.mp4"
FRAMES = "frames.csv"
NAVDATA = "navdata.bin"
EVENTS = "events.jsonl"
SUMMARY = "flight.json"
REVIEW = "review.html"
NAVDATA_MAGIC = b"GDNAV001"
NAVDATA_RECORD = struct.Struct("<dI")
FRAME_COLUMNS = ("pts_ms", "arrival_s", "frame_number", "keyframe", "bytes")
MAX_NAVDATA_PACKET = 65536


@dataclass(frozen=True)
class FrameRow:
    """One recorded video frame's timing."""

    pts_ms: int
    arrival_s: float
    frame_number: int
    keyframe: bool
    size: int


@dataclass
class RecordedFlight:
    """A flight folder, read back."""

    folder: Path
    summary: dict[str, Any]
    frames: list[FrameRow]
    navdata: list[tuple[float, bytes]]
    events: list[dict[str, Any]]

    @property
    def video(self) -> Path:
        return self.folder / VIDEO

    def accepted_commands(self) -> list[str]:
        """The commands the daemon accepted during the flight, in order."""
        return [
            str(e.get("command"))
            for e in self.events
            if e.get("kind") == "event" and e.get("event") == "command_accepted"
        ]


def is_flight_folder(path: Path) -> bool:
    """A folder the recorder made (it holds ``flight.json``)."""
    return path.is_dir() and (path / SUMMARY).is_file()


def iter_navdata(path: Path) -> Iterator[tuple[float, bytes]]:
    """Every ``(arrival_s, packet)`` of a ``navdata.bin``; a truncated last record is ignored."""
    with path.open("rb") as f:
        if f.read(len(NAVDATA_MAGIC)) != NAVDATA_MAGIC:
            raise UserInputError(f"{path}: not a recorded navdata file (bad magic)")
        while True:
            head = f.read(NAVDATA_RECORD.size)
            if len(head) < NAVDATA_RECORD.size:
                return
            arrival, size = NAVDATA_RECORD.unpack(head)
            if size > MAX_NAVDATA_PACKET:
                raise UserInputError(f"{path}: corrupt record ({size} bytes)")
            data = f.read(size)
            if len(data) < size:
                return
            yield arrival, data


def read_frames(path: Path) -> list[FrameRow]:
    """The rows of a ``frames.csv``."""
    rows: list[FrameRow] = []
    with path.open(newline="") as f:
        for r in csv.DictReader(f):
            try:
                rows.append(
                    FrameRow(
                        int(r["pts_ms"]),
                        float(r["arrival_s"]),
                        int(r["frame_number"]),
                        r["keyframe"] == "1",
                        int(r["bytes"]),
                    )
                )
            except (KeyError, TypeError, ValueError):
                break  # a torn last line (the daemon was killed while writing)
    return rows


def read_events(path: Path) -> list[dict[str, Any]]:
    """The records of an ``events.jsonl`` (a torn last line is ignored)."""
    out: list[dict[str, Any]] = []
    with path.open(encoding="utf-8") as f:
        for line in f:
            try:
                out.append(json.loads(line))
            except json.JSONDecodeError:
                break
    return out


def read_flight(folder: Path) -> RecordedFlight:
    """Read a flight folder; a missing or foreign folder is a ``UserInputError`` naming it."""
    if not folder.is_dir():
        raise UserInputError(f"{folder}: no such flight folder")
    missing = [n for n in (VIDEO, FRAMES, NAVDATA, EVENTS) if not (folder / n).is_file()]
    if missing:
        raise UserInputError(f"{folder}: not a recorded flight (missing {', '.join(missing)})")
    summary: dict[str, Any] = {}
    if (folder / SUMMARY).is_file():
        try:
            summary = json.loads((folder / SUMMARY).read_text())
        except json.JSONDecodeError:
            summary = {}
    return RecordedFlight(
        folder=folder,
        summary=summary,
        frames=read_frames(folder / FRAMES),
        navdata=list(iter_navdata(folder / NAVDATA)),
        events=read_events(folder / EVENTS),
    )
