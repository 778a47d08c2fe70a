"""Keeping the recorder's folder under its cap: which old flights to delete.

Owns: measuring flight folders and deleting the oldest ones (``prune``). Must not: delete anything
that is not a flight folder the recorder made (a folder holding ``flight.json``), or write files.

At the start of a flight the oldest flights (by folder name: their UTC start time) are deleted
until at most ``keep_flights - 1`` remain and they use at most ``KEEP_FRACTION`` of the cap; the new
flight may then use the rest of the cap (its budget).
"""

from __future__ import annotations

import shutil
from dataclasses import dataclass, field
from pathlib import Path

from gesture_daemon.recorder.layout import is_flight_folder

KEEP_FRACTION = 0.75
"""Old flights may keep at most this share of ``record.max_total_mb`` when a new flight starts."""


@dataclass
class Pruned:
    """What ``prune`` did."""

    deleted: list[str] = field(default_factory=list)
    kept: int = 0
    used_bytes: int = 0
    """Bytes the folder still uses (every file in it, flights or not)."""


def folder_bytes(path: Path) -> int:
    """Bytes of every regular file under ``path``."""
    total = 0
    for p in path.rglob("*"):
        try:
            if p.is_file() and not p.is_symlink():
                total += p.stat().st_size
        except OSError:
            continue
    return total


def prune(root: Path, keep_flights: int, max_total_bytes: int) -> Pruned:
    """Delete the oldest flights under ``root`` to make room for a new one."""
    out = Pruned()
    if not root.is_dir():
        return out
    flights = sorted((p for p in root.iterdir() if is_flight_folder(p)), key=lambda p: p.name)
    sizes = {p: folder_bytes(p) for p in flights}
    others = folder_bytes(root) - sum(sizes.values())
    limit = int(KEEP_FRACTION * max_total_bytes)
    while flights and (len(flights) > keep_flights - 1 or others + sum(sizes[p] for p in flights) > limit):
        oldest = flights.pop(0)
        shutil.rmtree(oldest, ignore_errors=True)
        out.deleted.append(oldest.name)
    out.kept = len(flights)
    out.used_bytes = others + sum(sizes[p] for p in flights)
    return out
