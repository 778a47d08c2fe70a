"""The yaw law in a closed loop with the simulator's flight model, in virtual time.

The real ``Pilot`` flies the real ``sim.flight_model.FlightModel``: every 1/30 s the pilot gets
the drone's status and what a recognizer would report about the operator (the gesture while they
are inside the picture, their distance and bearing from the model's geometry, 0.1 s late, as
frames are), and its decision drives the model. No video and no sockets (the e2e tests do that):
this checks the control loop itself (gains, limits, the orbit's distance hold, the search) quickly
and deterministically.
"""

from __future__ import annotations

import itertools
import math
from collections import deque
from dataclasses import dataclass, field

from gesture_daemon.config import Settings, parse_settings
from gesture_daemon.control import ClassifierResult, Decision, DroneStatus, Pilot, VideoFrameSeen
from gesture_daemon.control.events import (
    CTRL_FLYING,
    CTRL_HOVERING,
    CTRL_LANDED,
    CTRL_TRANS_LANDING,
    CTRL_TRANS_TAKEOFF,
)
from gesture_daemon.sim.flight_model import FlightInputs, FlightModel, Pcmd, Phase

HALF_FOV_DEG = 42.0
PHYSICS_HZ = 200
PILOT_EVERY = 7  # about 30 Hz
LATENCY_TICKS = 3  # a recognizer result describes the picture of 0.1 s ago

_CTRL = {
    Phase.LANDED: CTRL_LANDED,
    Phase.TAKEOFF: CTRL_TRANS_TAKEOFF,
    Phase.HOVERING: CTRL_HOVERING,
    Phase.FLYING: CTRL_FLYING,
    Phase.LANDING: CTRL_TRANS_LANDING,
}


@dataclass
class Loop:
    settings: Settings
    distance_m: float = 1.5
    model: FlightModel = field(init=False)
    pilot: Pilot = field(init=False)
    t: float = 100.0
    frame: int = 0
    decisions: list[Decision] = field(default_factory=list)
    track: list[tuple[float, str, float, float, float]] = field(default_factory=list)
    _seen: deque[tuple[float, float]] = field(default_factory=deque)
    _pcmd: Pcmd = field(default_factory=Pcmd)
    _takeoff: bool = False

    def __post_init__(self) -> None:
        self.model = FlightModel(start_distance_m=self.distance_m)
        self.pilot = Pilot(self.settings)

    def run(self, seconds: float, gesture: str | None) -> None:
        for i in range(round(seconds * PHYSICS_HZ)):
            self.t += 1.0 / PHYSICS_HZ
            self.model.step(1.0 / PHYSICS_HZ, FlightInputs(takeoff=self._takeoff, pcmd=self._pcmd))
            if i % PILOT_EVERY == 0:
                self._pilot_tick(gesture)

    def _pilot_tick(self, gesture: str | None) -> None:
        s = self.model.state
        now = self.t
        self.pilot.feed(
            DroneStatus(flying=s.airborne, ctrl_state=_CTRL.get(s.phase), battery_pct=80.0, altitude_m=s.z_m),
            now,
        )
        bearing = math.degrees(self.model.operator_bearing_rad())
        self._seen.append((bearing, self.model.operator_distance_m()))
        if len(self._seen) > LATENCY_TICKS:
            b, d = self._seen.popleft()
            self.frame += 1
            self.pilot.feed(VideoFrameSeen(self.frame), now)
            visible = gesture is not None and abs(b) < HALF_FOV_DEG
            self.pilot.feed(
                ClassifierResult(
                    self.frame,
                    gesture if visible else None,
                    1.0,
                    d * math.cos(math.radians(b)) if visible else None,
                    0.1,
                    bearing_deg=b if visible else None,
                ),
                now,
            )
        d = self.pilot.poll(now)
        self.decisions.append(d)
        self._takeoff = d.intent.airborne
        m = d.motion
        self._pcmd = Pcmd() if m is None else Pcmd(True, m[0], m[1], m[2], m[3])
        self.track.append((now, s.phase.value, bearing, self.model.operator_distance_m(), s.psi_rad))

    def events(self, name: str) -> list[dict[str, object]]:
        return [dict(e.fields) for d in self.decisions for e in d.log if e.event == name]

    def take_off(self) -> None:
        self.run(2.5, "palm")
        self.run(5.0, None)
        assert self.model.state.phase is Phase.HOVERING


def test_ten_go_holds_orbit_with_the_operator_near_the_centre() -> None:
    loop = Loop(Settings(), distance_m=1.5)
    loop.take_off()
    start = len(loop.track)
    for _ in range(10):
        loop.run(3.0, "go")
        loop.run(1.5, None)
    accepted = [e["command"] for e in loop.events("command_accepted")]
    assert accepted.count("left") == 10, accepted
    holds = loop.track[start:]
    worst = max(abs(b) for _, _, b, _, _ in holds)
    assert worst <= 20.0, worst
    distances = [d for _, _, _, d, _ in holds]
    assert min(distances) > 1.2 and max(distances) < 1.8, (min(distances), max(distances))
    psis = [psi for _, _, _, _, psi in holds]
    turned = sum((b - a + math.pi) % (2 * math.pi) - math.pi for a, b in itertools.pairwise(psis))
    assert math.degrees(turned) > 180.0  # it went round the operator, not out of the picture


def test_without_the_yaw_law_the_same_holds_lose_the_operator() -> None:
    # no yaw law, and no search either (it would only look for operators seen beyond 45 deg)
    settings = parse_settings(
        {"control": {"yaw_enabled": False}, "watchdog": {"operator_search_edge_deg": 45}}
    )
    loop = Loop(settings, distance_m=1.5)
    loop.take_off()
    for _ in range(10):
        loop.run(3.0, "go")
        loop.run(1.5, None)
    accepted = [e["command"] for e in loop.events("command_accepted")]
    assert accepted.count("left") < 10  # the flight: the operator left the picture
    assert max(abs(b) for _, _, b, _, _ in loop.track) > HALF_FOV_DEG


def test_right_then_left_come_back_and_stand_off_still_closes_in() -> None:
    loop = Loop(Settings(), distance_m=1.5)
    loop.take_off()
    loop.run(3.0, "little_finger")
    loop.run(1.5, None)
    loop.run(3.0, "go")
    loop.run(1.5, None)
    assert abs(loop.track[-1][2]) < 20.0
    loop.run(4.0, "v_shape")  # stand-off: from about 1.5 m to 1.2 m +- 0.15
    assert 1.0 < loop.model.operator_distance_m() < 1.4


def test_an_operator_who_dodges_out_is_found_by_the_search() -> None:
    loop = Loop(Settings(), distance_m=1.2)
    loop.take_off()
    loop.run(1.0, "palm")
    for _ in range(6):  # a quick step to the drone's right, faster than it turns
        loop.model.operator_steps_aside(0.3)
        loop.run(0.05, "palm")
    loop.run(0.5, "palm")
    assert abs(loop.track[-1][2]) > HALF_FOV_DEG
    loop.run(8.0, "palm")
    searches = [e for e in loop.events("failsafe_triggered") if e["rule"] == "operator_search"]
    assert searches and searches[0]["side"] == "right"
    assert any(e["rule"] == "operator_search" for e in loop.events("failsafe_cleared"))
    assert abs(loop.track[-1][2]) < 10.0  # found and centred again
