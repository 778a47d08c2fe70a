"""``TelloLink`` against the Tello simulator on loopback: SDK mode, take-off, rc, earned keep-alive.

The decisions come from a plain stand-in with the fields the link reads (the real pilot flies the
end-to-end tests); everything on the wire is real.
"""

from __future__ import annotations

import asyncio
import math
from collections.abc import AsyncIterator
from dataclasses import dataclass

import pytest

from gesture_daemon.config import Settings
from gesture_daemon.control.events import DroneStatus
from gesture_daemon.link.tello_link import TelloLink
from gesture_daemon.link.tello_status import TelloPhase
from gesture_daemon.sim.faults import AtLoss
from gesture_daemon.sim.lockstep import Lockstep
from gesture_daemon.sim.tello_server import TelloSimulator, start_for_daemon

from .tello_wants import Wants


@dataclass
class Rig:
    sim: TelloSimulator
    link: TelloLink
    wants: Wants
    statuses: list[DroneStatus]
    health: list[bool]


@pytest.fixture
async def rig() -> AsyncIterator[Rig]:
    sim, settings = await start_for_daemon(Settings(), None, lockstep=Lockstep(speed=math.inf))
    wants = Wants()
    statuses: list[DroneStatus] = []
    health = [True]
    link = TelloLink.from_config(
        settings.drone,
        decide=lambda now: wants,
        healthy=lambda now: health[0],
        on_status=lambda status, t: statuses.append(status),
        on_frame=lambda frame, t: None,
        clock=sim.clock,
    )
    await link.start()
    task = asyncio.create_task(link.commands.run())
    try:
        yield Rig(sim, link, wants, statuses, health)
    finally:
        link.commands.stop()
        await asyncio.wait_for(task, 5)
        await sim.stop()


async def until(pred, timeout_s: float) -> None:  # type: ignore[no-untyped-def]
    async with asyncio.timeout(timeout_s):
        while not pred():
            await asyncio.sleep(0.02)


async def test_sdk_mode_is_retried_until_answered(rig: Rig) -> None:
    rig.sim.inject(AtLoss(percent=100, duration=2.5))
    await until(lambda: rig.link.sdk_mode, 10)
    assert rig.link.matcher.counters["timeouts"] >= 1  # the lost ones timed out, then one got through
    await until(lambda: bool(rig.statuses), 5)
    assert rig.statuses[-1].landed and rig.statuses[-1].battery_pct == 100


async def test_takeoff_rc_and_land(rig: Rig) -> None:
    await until(lambda: rig.link.sdk_mode, 10)
    rig.wants.takeoff_bit = True
    await until(lambda: rig.link.tracker.phase is TelloPhase.FLYING, 15)
    assert rig.sim.state()["phase"] == "hovering" and rig.statuses[-1].airborne
    x0 = rig.sim.state()["x_m"]
    rig.wants.motion = (-0.5, 0.0, 0.0, 0.0)  # left
    await rig.sim.wait_for(lambda s: s["x_m"] < x0 - 0.3, 5)
    assert rig.link.counters["rc_sent"] > 10
    rig.wants.motion = None
    rig.wants.takeoff_bit = False
    await until(lambda: rig.link.tracker.phase is TelloPhase.LANDED, 20)
    assert rig.sim.state()["phase"] == "landed"
    await until(lambda: rig.statuses[-1].landed, 2)  # the next state line says so


async def test_withheld_keepalive_zeroes_the_sticks_then_the_drone_lands_itself(rig: Rig) -> None:
    await until(lambda: rig.link.sdk_mode, 10)
    rig.wants.takeoff_bit = True
    await until(lambda: rig.link.tracker.phase is TelloPhase.FLYING, 15)
    rig.wants.motion = (0.0, -0.4, 0.0, 0.0)  # forward
    await rig.sim.wait_for(lambda s: s["phase"] == "flying", 5)
    rig.health[0] = False  # the daemon wedges
    snap = await rig.sim.wait_for(lambda s: s["rc"] == (0.0, 0.0, 0.0, 0.0), 2)
    assert snap["phase"] in ("flying", "hovering")
    snap = await rig.sim.wait_for(lambda s: s["phase"] == "landed", 30)
    assert snap["tello"]["auto_lands"] == 1
    await until(lambda: rig.link.tracker.phase is TelloPhase.LANDED, 5)
