"""Scenarios played by a running simulator: the clock start, the timeline, faults and the end."""

from __future__ import annotations

import asyncio

import numpy as np

from gesture_daemon.ardrone import at
from gesture_daemon.ardrone.navdata import StateFlag
from gesture_daemon.config import Settings
from gesture_daemon.sim.scenario import parse_scenario
from gesture_daemon.sim.simulator import SimPorts, Simulator
from gesture_daemon.synth.live import OperatorCamera
from tests.guard import GUARD_S
from tests.sim.client import AtClient, NavdataClient, VideoClient


async def test_connect_start_timeline_faults_and_end() -> None:
    sc = parse_scenario(
        {
            "start_on": "connect",
            "end": 1.2,
            "steps": [
                {"at": 0.2, "gesture": "palm", "hold": 0.4, "lighting": "dim"},
                {"at": 0.9, "gesture": "fist"},
            ],
            "faults": [{"at": 0.3, "fault": "battery", "level_pct": 10}],
        }
    )
    sim = Simulator(Settings(), sc, SimPorts.free())
    await sim.start()
    nav = NavdataClient(sim.ports.navdata)
    try:
        await asyncio.sleep(0.3)
        assert sim.scenario_time_s() is None and sim.state()["gesture"] == "none"  # waits for a client
        nav.trigger()
        await sim.wait_for(lambda s: s["gesture"] == "palm", GUARD_S)
        assert sim.state()["lighting"] == "dim"
        await nav.until(lambda n: n.flag(StateFlag.VBAT_LOW), GUARD_S)
        await sim.wait_for(lambda s: s["gesture"] == "none", GUARD_S)  # hold over
        await asyncio.wait_for(sim.run_scenario(), GUARD_S)
        assert sim.state()["gesture"] == "fist" and sim.state()["scenario_done"]
        names = [e["event"] for e in sim.events]
        assert (
            names.index("sim_scenario_started")
            < names.index("sim_fault_started")
            < names.index("sim_scenario_ended")
        )
    finally:
        nav.close()
        await sim.stop()


async def test_takeoff_start_and_the_gesture_on_the_video() -> None:
    sc = parse_scenario({"start_on": "takeoff", "end": 5, "steps": [{"at": 0.0, "gesture": "palm"}]})
    sim = Simulator(Settings(), sc, SimPorts.free())
    await sim.start()
    atc = AtClient(sim.ports.at)
    video = VideoClient()
    try:
        await video.connect(sim.ports.video)
        pictures = video.decode(await video.read_frames(16))
        before = pictures[-1]
        assert sim.scenario_time_s() is None
        atc.send([at.ref(True)])
        await sim.wait_for(lambda s: s["gesture"] == "palm", GUARD_S)
        assert sim.scenario_time_s() is not None
        await asyncio.sleep(0.2)
        after = video.decode(await video.read_frames(10))[-1]
        # The hand appeared: compare with the clean backdrop the camera renders without a gesture.
        cam = OperatorCamera(640, 360, Settings().simulator.seed)
        blank = cam.frame("none", "well_lit", "clear", 2.0, 0.0).astype(np.int16)
        changed_before = (np.abs(before[:360].astype(np.int16) - blank).max(axis=2) > 40).sum()
        changed_after = (np.abs(after[:360].astype(np.int16) - blank).max(axis=2) > 40).sum()
        assert changed_after > 200 and changed_after > 10 * max(changed_before, 1)
    finally:
        atc.close()
        await video.close()
        await sim.stop()
