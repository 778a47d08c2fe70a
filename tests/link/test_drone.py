"""The one drone interface: ``open_drone`` picks the driver, each driver flies its simulator from the
pilot's intents, and the AR.Drone driver's AT words for each intent.

The decisions are real ``Decision`` objects (from a real pilot, with the fields a test sets replaced);
the drones are the built-in simulators on loopback, or a plain UDP socket standing in for the drone
where the test reads the AT text itself.
"""

from __future__ import annotations

import asyncio
import dataclasses
import math
import socket
from collections.abc import Callable
from typing import Any

import pytest

from gesture_daemon.config import Settings, parse_settings
from gesture_daemon.control.events import (
    CTRL_DEFAULT,
    CTRL_HOVERING,
    CTRL_LANDED,
    CTRL_TRANS_LANDING,
    CTRL_TRANS_TAKEOFF,
    DroneStatus,
)
from gesture_daemon.control.pilot import Decision, Intent, LedRequest, Pilot
from gesture_daemon.link.ardrone_driver import ArDroneDriver
from gesture_daemon.link.drone import Drone, DroneHooks, DronePhase, DroneReport, open_drone, phase_of
from gesture_daemon.link.h264 import DecodedFrame
from gesture_daemon.link.tello_driver import TelloDriver
from gesture_daemon.sim.lockstep import Lockstep
from gesture_daemon.sim.simulator import SimPorts, Simulator
from gesture_daemon.sim.tello_server import start_for_daemon


def decision(**fields: Any) -> Decision:
    """A real pilot's first decision with ``fields`` replaced (ready and keep-alive by default)."""
    base = Pilot(Settings()).poll(0.0)
    return dataclasses.replace(base, **{"ready": True, "keepalive": True, **fields})


class Wants:
    """The decision the hooks hand the driver each tick, and what the driver handed back."""

    def __init__(self) -> None:
        self.decision: Decision = decision(intent=Intent.GROUNDED)
        self.healthy = True
        self.statuses: list[DroneStatus] = []
        self.pictures: list[DecodedFrame] = []
        self.published: dict[str, int] = {}
        self.beats: set[str] = set()

    def hooks(self) -> DroneHooks:
        def publish(kind: str, t: float, item: Any) -> None:
            self.published[kind] = self.published.get(kind, 0) + 1

        return DroneHooks(
            decide=lambda now: self.decision,
            healthy=lambda now: self.healthy,
            on_status=lambda status, t: self.statuses.append(status),
            on_picture=lambda picture, t: self.pictures.append(picture),
            beat=lambda name, now: self.beats.add(name),
            publish=publish,
        )


async def until(pred: Callable[[], bool], timeout_s: float) -> None:
    async with asyncio.timeout(timeout_s):
        while not pred():
            await asyncio.sleep(0.02)


# ---------------------------------------------------------------- the factory and the report


def test_open_drone_chooses_the_driver_from_the_model() -> None:
    hooks = Wants().hooks()
    ar = open_drone(Settings(), hooks, clock=lambda: 0.0)
    tello = open_drone(parse_settings({"drone": {"model": "tello"}}), hooks, clock=lambda: 0.0)
    assert isinstance(ar, ArDroneDriver) and ar.model == "ardrone2"
    assert isinstance(tello, TelloDriver) and tello.model == "tello"
    assert tello.link.command_port == 8889 and tello.link.state_port == 8890


def test_the_report_is_drone_neutral() -> None:
    cases = [
        (DroneStatus(flying=False, ctrl_state=CTRL_LANDED), DronePhase.LANDED),
        (DroneStatus(flying=True, ctrl_state=CTRL_TRANS_TAKEOFF), DronePhase.TAKING_OFF),
        (DroneStatus(flying=True, ctrl_state=CTRL_HOVERING), DronePhase.FLYING),
        (DroneStatus(flying=True, ctrl_state=None), DronePhase.FLYING),
        (DroneStatus(flying=True, ctrl_state=CTRL_TRANS_LANDING), DronePhase.LANDING),
        (DroneStatus(flying=True, ctrl_state=CTRL_DEFAULT, emergency=True), DronePhase.EMERGENCY),
    ]
    for status, phase in cases:
        assert phase_of(status) is phase, status
    r = DroneReport.from_status(
        "tello",
        DroneStatus(flying=True, ctrl_state=CTRL_HOVERING, battery_pct=80, altitude_m=1.2, vbat_low=True),
        velocity_m_s=(0.1, 0.0, 0.0),
        link_up=True,
        video_up=False,
    )
    assert (r.phase, r.battery_pct, r.altitude_m, r.alarms) == (DronePhase.FLYING, 80, 1.2, ("vbat_low",))
    empty = DroneReport.from_status("ardrone2", None, velocity_m_s=None, link_up=False, video_up=False)
    assert empty.phase is DronePhase.UNKNOWN and empty.alarms == ()


# ---------------------------------------------------------------- AR.Drone: intents to AT


@pytest.fixture
def at_listener() -> Any:
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sock.bind(("127.0.0.1", 0))
    sock.settimeout(2.0)
    yield sock
    sock.close()


def _ref_value(text: str) -> int:
    ref = next(c for c in text.split("\r") if c.startswith("AT*REF="))
    return int(ref.split(",")[1])


async def test_ardrone_driver_speaks_each_intent_in_at(at_listener: socket.socket) -> None:
    port = at_listener.getsockname()[1]
    settings = parse_settings({"drone": {"host": "127.0.0.1", "command_port": port}})
    wants = Wants()
    driver = ArDroneDriver(settings, wants.hooks(), clock=lambda: 1.0)
    await driver.start()
    try:

        def sent(d: Decision | None) -> str:
            assert driver.apply(d, 1.0) >= 1
            return at_listener.recv(4096).decode("ascii")

        base, takeoff, emergency = 0x11540000, 1 << 9, 1 << 8
        assert _ref_value(sent(decision(intent=Intent.GROUNDED))) == base
        assert _ref_value(sent(decision(intent=Intent.TAKE_OFF))) == base | takeoff
        text = sent(decision(intent=Intent.FLY, motion=(-0.5, 0.0, 0.0, 0.0)))
        assert _ref_value(text) == base | takeoff and "AT*PCMD=" in text and ",1," in text
        assert ",0,0,0,0,0" in sent(decision(intent=Intent.FLY, motion=None))  # hover: flag 0
        assert _ref_value(sent(decision(intent=Intent.LAND))) == base
        assert _ref_value(sent(decision(intent=Intent.EMERGENCY))) == base | emergency
        assert _ref_value(sent(None)) == base  # the pilot failed: land
        # An LED request becomes AT*LED; a withheld keep-alive sends nothing and keeps it queued.
        wants.healthy = False
        led = LedRequest(3, 2.0, 1, "test")
        assert driver.apply(decision(intent=Intent.FLY, leds=(led,)), 1.0) == 0
        wants.healthy = True
        assert "AT*LED=" in sent(decision(intent=Intent.FLY))
        # A shutdown's landing goes out even while the keep-alive is withheld.
        wants.healthy = False
        assert _ref_value(sent(decision(intent=Intent.LAND, shutting_down=True))) == base
    finally:
        await driver.stop()


# ---------------------------------------------------------------- both drivers fly their simulator


async def _fly(driver: Drone, wants: Wants, airborne: Callable[[], bool], landed: Callable[[], bool]) -> None:
    await driver.start()
    core = asyncio.create_task(driver.run())
    video = asyncio.create_task(driver.run_video())
    try:
        await until(lambda: bool(wants.statuses) and len(wants.pictures) >= 3, 20)
        report = driver.report()
        assert report.link_up and report.video_up and report.phase is DronePhase.LANDED
        assert report.battery_pct is not None and "decoder" in wants.beats and wants.published.get("pave")
        wants.decision = decision(intent=Intent.TAKE_OFF)
        await until(airborne, 20)
        wants.decision = decision(intent=Intent.FLY)
        await until(lambda: driver.report().phase is DronePhase.FLYING, 10)
        wants.decision = decision(intent=Intent.LAND)
        await until(landed, 30)
        figures = driver.figures()
        assert figures.frames_decoded >= 3 and figures.ticks > 10 and figures.period.count > 0
    finally:
        driver.stop_video()
        await driver.stop()
        for task in (core, video):
            task.cancel()
        await asyncio.gather(core, video, return_exceptions=True)


async def test_ardrone_driver_flies_the_simulator_by_intents() -> None:
    sim = Simulator(Settings(), None, SimPorts.free())
    await sim.start()
    try:
        p = sim.ports
        settings = parse_settings(
            {
                "drone": {
                    "host": "127.0.0.1",
                    "command_port": p.at,
                    "state_port": p.navdata,
                    "video_port": p.video,
                }
            }
        )
        wants = Wants()
        driver = ArDroneDriver(settings, wants.hooks(), clock=sim.clock)
        await _fly(
            driver,
            wants,
            airborne=lambda: sim.state()["phase"] in ("hovering", "flying"),
            landed=lambda: sim.state()["phase"] == "landed" and driver.report().phase is DronePhase.LANDED,
        )
        assert wants.published.get("navdata") and wants.published.get("navdata_raw")
    finally:
        await sim.stop()


async def test_tello_driver_flies_the_simulator_by_intents() -> None:
    sim, settings = await start_for_daemon(Settings(), None, lockstep=Lockstep(speed=math.inf))
    try:
        wants = Wants()
        driver = TelloDriver(settings, wants.hooks(), clock=sim.clock)
        await _fly(
            driver,
            wants,
            airborne=lambda: sim.state()["phase"] in ("hovering", "flying"),
            landed=lambda: sim.state()["phase"] == "landed" and driver.report().phase is DronePhase.LANDED,
        )
        assert driver.report().velocity_m_s is not None
    finally:
        await sim.stop()
