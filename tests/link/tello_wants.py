"""The fields of the pilot's ``Decision`` that ``TelloLink._intent_from`` reads, as a plain stand-in
the Tello link tests set directly (the real pilot flies the end-to-end tests)."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass
class Wants:
    ready: bool = True
    keepalive: bool = True
    takeoff_bit: bool = False
    emergency_bit: bool = False
    motion: tuple[float, float, float, float] | None = None
    shutting_down: bool = False
