"""The daemon's start-up and shutdown sequencing: the order things start in, the signal handlers,
and the landing wait at the end.

Owns: ``start_up`` (the recognizer loaded before anything else, so a bad model is a start-up error;
then the drone's sockets; then the signal handlers; then READY=1), ``Signals`` (SIGTERM/SIGINT ask
for a stop, SIGHUP for a reload, SIGUSR1 dumps every task's stack; a handler only calls its callback)
and ``wait_for_pilot`` (after ``ShutdownRequested``: until the pilot says it is done, or the drone was
never found, or ``land_timeout_s`` plus ``LAND_MARGIN_S`` passes). Must not: decide what to fly (the
pilot lands), know which drone flies, own a task group (``daemon`` does).
"""

from __future__ import annotations

import asyncio
import signal
from collections.abc import Callable

from gesture_daemon.control.pilot import Decision, Pilot
from gesture_daemon.frame_path import FramePath
from gesture_daemon.link.drone import Drone
from gesture_daemon.logs import get_logger
from gesture_daemon.sdnotify import Notifier

LAND_MARGIN_S = 2.0
"""Extra time past ``shutdown.land_timeout_s`` before the daemon gives up waiting for the pilot."""

POLL_S = 0.05
"""How often the shutdown looks at the pilot's latest decision."""

log = get_logger("daemon")

STOP_SIGNALS = (signal.SIGTERM, signal.SIGINT)


class Signals:
    """The daemon's signal handlers on the running loop (``install`` / ``remove``)."""

    def __init__(self, on_stop: Callable[[str], None], on_reload: Callable[[], None]) -> None:
        self._on_stop = on_stop
        self._on_reload = on_reload

    def install(self) -> None:
        loop = asyncio.get_running_loop()
        for sig in STOP_SIGNALS:
            loop.add_signal_handler(sig, self._on_stop, sig.name)
        loop.add_signal_handler(signal.SIGHUP, self._on_reload)
        loop.add_signal_handler(signal.SIGUSR1, dump_tasks)

    def remove(self) -> None:
        loop = asyncio.get_running_loop()
        for sig in (*STOP_SIGNALS, signal.SIGHUP, signal.SIGUSR1):
            loop.remove_signal_handler(sig)


def dump_tasks() -> None:
    """SIGUSR1: log every asyncio task with where it is waiting (for a daemon that seems stuck)."""
    for task in asyncio.all_tasks():
        frames = task.get_stack(limit=8)
        where = [f"{f.f_code.co_filename.rsplit('/', 1)[-1]}:{f.f_lineno} {f.f_code.co_name}" for f in frames]
        log.warning("task_dump", task=task.get_name(), done=task.done(), stack=where)


async def start_up(
    frames: FramePath, drone: Drone, signals: Signals, notifier: Notifier, status: Callable[[], str]
) -> None:
    """Everything before the task groups, in order; an error here is a start-up error (nothing flies)."""
    frames.open()
    await drone.start()
    signals.install()
    notifier.ready(status())


async def wait_for_pilot(
    pilot: Pilot,
    last_decision: Callable[[], Decision | None],
    *,
    clock: Callable[[], float],
    land_timeout_s: float,
) -> None:
    """Wait (bounded) until the pilot is done landing after ``ShutdownRequested``."""
    deadline = clock() + land_timeout_s + LAND_MARGIN_S
    while clock() < deadline:
        d = last_decision()
        if d is not None and d.done:
            return
        if d is None and not pilot.ready:
            return
        await asyncio.sleep(POLL_S)
