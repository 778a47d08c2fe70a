"""What the Tello link tests share: ``Wants``, a plain stand-in for the fields of the pilot's
``Decision`` that ``TelloLink._intent_from`` reads (the real pilot flies the end-to-end tests), and
``tello_rig``, the real ``TelloLink`` against the Tello simulator on loopback, in lockstep."""

from __future__ import annotations

import asyncio
import contextlib
import math
from collections.abc import AsyncIterator, Callable
from dataclasses import dataclass
from typing import Any

from gesture_daemon.config import Settings
from gesture_daemon.control.events import DroneStatus
from gesture_daemon.control.pilot import Intent
from gesture_daemon.link.tello_link import TelloLink
from gesture_daemon.sim.lockstep import Lockstep
from gesture_daemon.sim.tello_server import TelloSimulator, start_for_daemon
from gesture_daemon.sim.video_encoder import VideoMode
from tests.guard import GUARD_S

#: A small stream nobody decodes: 960x720 rendered and encoded each lockstep frame made a
#: 15-second Tello flight take minutes on 2 cores; these tests look at the link, not the picture.
SMALL_VIDEO = VideoMode(
    codec=0, display_width=160, display_height=128, encoded_width=160, encoded_height=128, stream_id=0
)


@dataclass
class Wants:
    """What a test wants of the drone; ``intent`` is the pilot's word for it."""

    ready: bool = True
    keepalive: bool = True
    airborne: bool = False
    emergency: bool = False
    motion: tuple[float, float, float, float] | None = None
    shutting_down: bool = False

    @property
    def intent(self) -> Intent:
        if self.emergency:
            return Intent.EMERGENCY
        return Intent.FLY if self.airborne else Intent.GROUNDED


@dataclass
class Rig:
    sim: TelloSimulator
    link: TelloLink
    wants: Wants
    statuses: list[DroneStatus]
    health: list[bool]


@contextlib.asynccontextmanager
async def tello_rig(**sim_kwargs: Any) -> AsyncIterator[Rig]:
    """The link's command loop runs on the simulator's (virtual) clock; ``sim_kwargs`` go to the
    simulator (``video_mode`` is SMALL_VIDEO unless a test asks for another)."""
    lockstep = Lockstep(speed=math.inf)
    sim_kwargs.setdefault("video_mode", SMALL_VIDEO)
    sim, settings = await start_for_daemon(Settings(), None, lockstep=lockstep, **sim_kwargs)
    wants = Wants()
    statuses: list[DroneStatus] = []
    health = [True]
    link = TelloLink.from_config(
        settings.drone,
        decide=lambda now: wants,
        healthy=lambda now: health[0],
        on_status=lambda status, t: statuses.append(status),
        # no pipeline: each frame is "classified" as it arrives, so frames do not hold the clock
        on_frame=lambda frame, t: lockstep.frame_classified(frame.header.frame_number),
        clock=sim.clock,
    )
    await link.start()
    task = asyncio.create_task(link.commands.run())
    try:
        yield Rig(sim, link, wants, statuses, health)
    finally:
        link.commands.stop()
        await asyncio.wait_for(task, GUARD_S)
        await sim.stop()


async def until(pred: Callable[[], bool], timeout_s: float = GUARD_S) -> None:
    """Wait for ``pred`` (polled; ``timeout_s`` is a failure guard, not a wait)."""
    async with asyncio.timeout(timeout_s):
        while not pred():
            await asyncio.sleep(0.02)
