"""The one drone interface the daemon talks to, and the one factory that picks the driver.

Owns: the ``Drone`` protocol every driver implements and ``open_drone(settings, hooks)``, which
chooses the driver from ``drone.model``; it re-exports the neutral values the interface passes
(``link.neutral``: ``DroneReport``, ``DronePhase``, ``DroneHooks``, ``LinkFigures``) and
``DecodedFrame``, so nothing above ``link/`` imports anything else of it. Must not: speak a drone's
protocol (``ardrone_driver`` and ``tello_driver`` do), decide what to fly (the pilot does).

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
from typing import Protocol

from gesture_daemon.config import Settings
from gesture_daemon.control.pilot import Decision
from gesture_daemon.errors import InternalError
from gesture_daemon.link.ardrone_driver import ArDroneDriver
from gesture_daemon.link.h264 import DecodedFrame
from gesture_daemon.link.neutral import (
    DroneHooks,
    DronePhase,
    DroneReport,
    LinkFigures,
    phase_of,
)
from gesture_daemon.link.tello_driver import TelloDriver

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
        return ArDroneDriver(settings, hooks, clock=clock)
    if model == "tello":
        return TelloDriver(settings, hooks, clock=clock)
    raise InternalError(f"no driver for drone model {model!r}")
