"""``TelloLink`` against the Tello simulator on loopback: SDK mode, take-off, rc, earned keep-alive.

The decisions come from a plain stand-in with the fields the link reads (the real pilot flies the
end-to-end tests); everything on the wire is real.
"""

from __future__ import annotations

from collections.abc import AsyncIterator

import pytest

from gesture_daemon.link.tello_status import TelloPhase
from gesture_daemon.sim.faults import AtLoss
from tests.guard import GUARD_S

from .tello_wants import Rig, tello_rig, until


@pytest.fixture
async def rig() -> AsyncIterator[Rig]:
    async with tello_rig() as r:
        yield r


async def test_sdk_mode_is_retried_until_answered(rig: Rig) -> None:
    rig.sim.inject(AtLoss(percent=100, duration=2.5))
    await until(lambda: rig.link.sdk_mode, GUARD_S)
    assert rig.link.matcher.counters["timeouts"] >= 1  # the lost ones timed out, then one got through
    await until(lambda: bool(rig.statuses), GUARD_S)
    assert rig.statuses[-1].landed and rig.statuses[-1].battery_pct == 100


async def test_takeoff_rc_and_land(rig: Rig) -> None:
    await until(lambda: rig.link.sdk_mode, GUARD_S)
    rig.wants.airborne = True
    await until(lambda: rig.link.tracker.phase is TelloPhase.FLYING, GUARD_S)
    assert rig.sim.state()["phase"] == "hovering" and rig.statuses[-1].airborne
    x0 = rig.sim.state()["x_m"]
    rig.wants.motion = (-0.5, 0.0, 0.0, 0.0)  # left
    await rig.sim.wait_for(lambda s: s["x_m"] < x0 - 0.3, GUARD_S)
    assert rig.link.counters["rc_sent"] > 10
    rig.wants.motion = None
    rig.wants.airborne = False
    await until(lambda: rig.link.tracker.phase is TelloPhase.LANDED, GUARD_S)
    assert rig.sim.state()["phase"] == "landed"
    await until(lambda: rig.statuses[-1].landed, GUARD_S)  # the next state line says so


async def test_withheld_keepalive_zeroes_the_sticks_then_the_drone_lands_itself(rig: Rig) -> None:
    await until(lambda: rig.link.sdk_mode, GUARD_S)
    rig.wants.airborne = True
    await until(lambda: rig.link.tracker.phase is TelloPhase.FLYING, GUARD_S)
    rig.wants.motion = (0.0, -0.4, 0.0, 0.0)  # forward
    await rig.sim.wait_for(lambda s: s["phase"] == "flying", GUARD_S)
    rig.health[0] = False  # the daemon wedges
    snap = await rig.sim.wait_for(lambda s: s["rc"] == (0.0, 0.0, 0.0, 0.0), GUARD_S)
    assert snap["phase"] in ("flying", "hovering")
    snap = await rig.sim.wait_for(lambda s: s["phase"] == "landed", GUARD_S)
    assert snap["tello"]["auto_lands"] == 1
    await until(lambda: rig.link.tracker.phase is TelloPhase.LANDED, GUARD_S)
