"""The sans-IO control layer: events in, one decision per command-loop tick out.

Owns: the gesture debouncer (``debouncer``), the flight state machine (``flight``), the failsafe
watchdog (``watchdog``) and the per-tick pilot that composes them with the gesture-to-command
mapping (``pilot``); the event types it takes (``events``). Must not: open sockets, read clocks,
import asyncio or OpenCV. Time is always an argument: ``Pilot.feed(event, now)`` and
``Pilot.poll(now) -> Decision``.

Typical use by the daemon, every tick of the 30 Hz command loop::

    pilot = Pilot(settings)
    pilot.feed(DroneStatus.from_navdata(nav.state, demo.ctrl_state, demo.battery_pct, demo.altitude_mm), now)
    pilot.feed(ClassifierResult(frame_number, gesture, score, distance_m, frame_age_s), now)
    decision = pilot.poll(now)
    # the drone's driver sends decision.intent and decision.motion in its words; emit decision.log
"""

from gesture_daemon.control.events import (
    ClassifierResult,
    ConfigReloaded,
    DroneStatus,
    Event,
    LogEvent,
    NavdataSeen,
    OperatorRequest,
    ShutdownRequested,
    VideoFrameSeen,
)
from gesture_daemon.control.flight import FlightPhase
from gesture_daemon.control.pilot import Decision, Intent, LedRequest, Motion, PictureRequest, Pilot
from gesture_daemon.control.watchdog import FailsafeAction

__all__ = [
    "ClassifierResult",
    "ConfigReloaded",
    "Decision",
    "DroneStatus",
    "Event",
    "FailsafeAction",
    "FlightPhase",
    "Intent",
    "LedRequest",
    "LogEvent",
    "Motion",
    "NavdataSeen",
    "OperatorRequest",
    "PictureRequest",
    "Pilot",
    "ShutdownRequested",
    "VideoFrameSeen",
]
