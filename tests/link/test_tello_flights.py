"""Issue #23's cases as flights: the real ``TelloLink`` against the Tello simulator over loopback,
in lockstep, with scripted decisions (no vision pipeline: the full 960x720 daemon flights took
minutes; the rig's video is a small stream nobody decodes).

Wi-Fi loss and return, a reboot, a refused take-off, a lost take-off reply, land while taking off.
"""

from __future__ import annotations

from collections.abc import AsyncIterator

import pytest

from gesture_daemon.link.tello_status import TelloPhase
from gesture_daemon.sim.faults import ImuInvalid, Reboot, ReplyLoss, WifiLoss
from tests.guard import GUARD_S

from .tello_wants import Rig, tello_rig, until


@pytest.fixture
async def rig() -> AsyncIterator[Rig]:
    async with tello_rig() as r:
        await until(lambda: r.link.streaming and r.link.tracker.phase is TelloPhase.LANDED, GUARD_S)
        yield r


async def fly(rig: Rig) -> None:
    rig.wants.airborne = True
    await until(lambda: rig.link.tracker.phase is TelloPhase.FLYING, GUARD_S)
    await rig.sim.wait_for(lambda s: s["phase"] == "hovering", GUARD_S)


async def test_wifi_loss_and_return(rig: Rig) -> None:
    await fly(rig)
    rig.wants.motion = (0.3, 0.0, 0.0, 0.0)
    await rig.sim.wait_for(lambda s: s["rc"][0] > 0, GUARD_S)
    rig.wants.motion = None  # the pilot hovers on the state silence
    rig.sim.inject(WifiLoss(duration=3.0))
    await until(lambda: not rig.link.sdk_mode, GUARD_S)  # state silent: SDK mode is entered again
    await until(lambda: rig.link.sdk_mode and rig.link.streaming, GUARD_S)  # back
    assert rig.link.counters["sdk_reentries"] == 1
    snap = rig.sim.state()
    assert snap["phase"] in ("hovering", "flying") and snap["streaming"]
    rc_before = rig.link.counters["rc_sent"]
    await until(lambda: rig.link.counters["rc_sent"] > rc_before + 10, GUARD_S)  # the sticks again
    await rig.sim.wait_for(lambda s: s["rc"] == (0.0, 0.0, 0.0, 0.0), GUARD_S)
    rig.wants.airborne = False
    await until(lambda: rig.link.tracker.phase is TelloPhase.LANDED, GUARD_S)
    assert rig.sim.state()["phase"] == "landed" and rig.sim.state()["tello"]["auto_lands"] == 0


async def test_reboot_enters_sdk_mode_and_the_stream_again(rig: Rig) -> None:
    frames = rig.link.frames
    rig.sim.inject(Reboot(duration=1.0))
    await rig.sim.wait_for(lambda s: not s["sdk_mode"], GUARD_S)
    await until(lambda: rig.link.counters["sdk_reentries"] == 1, GUARD_S)
    await rig.sim.wait_for(lambda s: s["sdk_mode"] and s["streaming"], GUARD_S)
    await until(lambda: rig.link.sdk_mode and rig.link.streaming, GUARD_S)
    await until(lambda: rig.link.frames > frames + 5, GUARD_S)  # the video is back too
    await fly(rig)  # and it flies


async def test_refused_takeoff_needs_a_fresh_gesture(rig: Rig) -> None:
    rig.sim.inject(ImuInvalid(duration=1.0))
    rig.wants.airborne = True
    await rig.sim.wait_for(lambda s: s["tello"]["refused"] == 1, GUARD_S)
    await until(lambda: rig.link.matcher.idle(), GUARD_S)
    await rig.sim.wait_for(lambda s: all(f["fault"] != "imu_invalid" for f in s["faults"]), GUARD_S)
    t0 = rig.sim.clock()
    await rig.sim.wait_for(lambda s: rig.sim.clock() > t0 + 3.0, GUARD_S)  # held on, 3 s after it passed
    snap = rig.sim.state()
    assert snap["phase"] == "landed" and snap["tello"]["refused"] == 1
    assert rig.link.tracker.phase is TelloPhase.LANDED
    rig.wants.airborne = False  # released
    t1 = rig.sim.clock()
    await rig.sim.wait_for(lambda s: rig.sim.clock() > t1 + 0.3, GUARD_S)  # a few ticks see it
    await fly(rig)  # held again: it flies
    assert rig.sim.state()["tello"]["refused"] == 1


async def test_lost_takeoff_reply_flies_from_the_state_lines(rig: Rig) -> None:
    rig.sim.inject(ReplyLoss(percent=100, duration=30))
    rig.wants.airborne = True
    await until(lambda: rig.link.tracker.phase is TelloPhase.FLYING, GUARD_S)
    waiting = rig.link.matcher.waiting
    assert waiting is not None and waiting.name == "takeoff"  # its 20 s reply time is not over
    rc_before = rig.link.counters["rc_sent"]
    await until(lambda: rig.link.counters["rc_sent"] > rc_before + 10, GUARD_S)
    rig.wants.motion = (0.0, 0.0, 0.0, 0.3)
    await rig.sim.wait_for(lambda s: s["rc"][3] > 0, GUARD_S)  # the drone takes the sticks


async def test_land_while_taking_off(rig: Rig) -> None:
    rig.wants.airborne = True
    await rig.sim.wait_for(lambda s: s["phase"] == "takeoff", GUARD_S)
    rig.wants.airborne = False  # the operator lands during the take-off: the Tello ignores it
    await rig.sim.wait_for(lambda s: s["tello"]["lands_ignored"] >= 1, GUARD_S)
    believed_landed_in_the_air = []

    def watch() -> bool:
        s = rig.sim.state()
        if rig.link.tracker.phase is TelloPhase.LANDED and s["phase"] != "landed":
            believed_landed_in_the_air.append(s["phase"])
        return s["phase"] == "landed" and rig.link.tracker.phase is TelloPhase.LANDED

    await until(watch, GUARD_S)  # the take-off's late ok proves nothing; the retried land lands it
    assert believed_landed_in_the_air == []
    assert rig.sim.state()["tello"]["auto_lands"] == 0
