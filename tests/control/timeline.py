"""Timeline helpers for the control tests: a toy drone that follows the REF bit, and a 30 Hz player.

The toy drone is a test fixture, not a simulator: it reports the major states the SDK documents
(LANDED -> TRANS_TAKEOFF -> HOVERING -> TRANS_LANDING -> LANDED) with fixed transition times, so
that timelines can be played with explicit times and no sleeping.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from gesture_daemon.config import Settings
from gesture_daemon.control import (
    ClassifierResult,
    Decision,
    DroneStatus,
    LogEvent,
    Pilot,
    VideoFrameSeen,
)
from gesture_daemon.control.events import (
    CTRL_DEFAULT,
    CTRL_HOVERING,
    CTRL_INIT,
    CTRL_LANDED,
    CTRL_TRANS_LANDING,
    CTRL_TRANS_TAKEOFF,
)

RATE_HZ = 30


@dataclass
class ToyDrone:
    """Follows the take-off bit with fixed delays; its fields are what navdata would report."""

    ctrl_state: int = CTRL_LANDED
    battery_pct: float = 80.0
    altitude_m: float = 0.0
    takeoff_s: float = 0.5
    landing_s: float = 0.5
    follows_ref: bool = True
    flying_bit: bool | None = None  # forced flying bit, None = derived from the state
    flags: dict[str, bool] = field(default_factory=dict)
    _since: float = 0.0

    def step(self, takeoff_bit: bool, now: float) -> None:
        if not self.follows_ref:
            return
        s = self.ctrl_state
        if s == CTRL_LANDED and takeoff_bit:
            self.ctrl_state, self._since = CTRL_TRANS_TAKEOFF, now
        elif s == CTRL_TRANS_TAKEOFF:
            if not takeoff_bit:
                self.ctrl_state, self._since = CTRL_TRANS_LANDING, now
            elif now - self._since >= self.takeoff_s:
                self.ctrl_state, self.altitude_m = CTRL_HOVERING, 1.0
        elif s == CTRL_HOVERING and not takeoff_bit:
            self.ctrl_state, self._since = CTRL_TRANS_LANDING, now
        elif s == CTRL_TRANS_LANDING and now - self._since >= self.landing_s:
            self.ctrl_state, self.altitude_m = CTRL_LANDED, 0.0

    def status(self) -> DroneStatus:
        return DroneStatus(
            flying=self.ctrl_state not in (CTRL_LANDED, CTRL_DEFAULT, CTRL_INIT)
            if self.flying_bit is None
            else self.flying_bit,
            ctrl_state=self.ctrl_state,
            battery_pct=self.battery_pct,
            altitude_m=self.altitude_m,
            **self.flags,
        )


class Timeline:
    """Plays a pilot against a toy drone at 30 Hz: each tick feeds navdata, a video frame and a
    classifier result (as asked), polls, then lets the drone react to the take-off bit."""

    def __init__(
        self, settings: Settings | None = None, drone: ToyDrone | None = None, start_s: float = 100.0
    ):
        self.settings = settings or Settings()
        self.pilot = Pilot(self.settings)
        self.drone = drone or ToyDrone()
        self.start_s = start_s
        self.tick_no = 0
        self.frame = 0
        self.decisions: list[Decision] = []
        self.logs: list[LogEvent] = []

    @property
    def now(self) -> float:
        return self.start_s + self.tick_no / RATE_HZ

    @property
    def last(self) -> Decision:
        return self.decisions[-1]

    def tick(
        self,
        gesture: str | None = None,
        *,
        navdata: bool = True,
        video: bool = True,
        classify: bool = True,
        distance_m: float | None = 1.2,
        score: float = 1.0,
        age_s: float = 0.05,
    ) -> Decision:
        now = self.now
        if navdata:
            self.pilot.feed(self.drone.status(), now)
        if video:
            self.frame += 1
            self.pilot.feed(VideoFrameSeen(self.frame), now)
        if classify:
            self.pilot.feed(ClassifierResult(self.frame, gesture, score, distance_m, age_s), now)
        d = self.pilot.poll(now)
        self.decisions.append(d)
        self.logs.extend(d.log)
        self.drone.step(d.intent.airborne, now)
        self.tick_no += 1
        return d

    def run(self, duration_s: float, gesture: str | None = None, **kw: object) -> list[Decision]:
        n = round(duration_s * RATE_HZ)
        return [self.tick(gesture, **kw) for _ in range(n)]  # type: ignore[arg-type]

    def run_until(
        self, pred: Callable[[Decision], bool], timeout_s: float, gesture: str | None = None, **kw: object
    ) -> Decision:
        for _ in range(round(timeout_s * RATE_HZ)):
            d = self.tick(gesture, **kw)  # type: ignore[arg-type]
            if pred(d):
                return d
        raise AssertionError(f"condition not reached within {timeout_s} s (phase {self.last.phase})")

    def events(self, name: str, **match: object) -> list[LogEvent]:
        return [
            e for e in self.logs if e.event == name and all(e.fields.get(k) == v for k, v in match.items())
        ]

    def take_off(self) -> None:
        """Palm until flying, then show nothing until the operator is lost (a clean start in the air)."""
        self.run_until(lambda d: d.phase == "flying", 5.0, "palm")
        self.run(0.5, None)

    def arm_and_move(self, gesture: str = "go") -> Decision:
        """Show a fresh gesture until motion starts."""
        return self.run_until(lambda d: d.motion is not None, 1.0, gesture)
