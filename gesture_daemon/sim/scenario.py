"""Scenario files: what the operator shows the drone and which faults strike when; sans-IO.

Owns: the YAML schema of a scenario (pydantic), loading it with one readable problem per bad key
(``gesture_daemon.config.ConfigError``), and ``ScenarioClock``, which answers "what is the operator
showing at scenario time t?" and "which faults start by t?". Must not: touch sockets, the flight
model or the clock.

A scenario file::

    start_on: start          # start (at Simulator.start), connect (first AT or navdata datagram),
                             # takeoff (first time the drone leaves the floor)
    operator_distance_m: 2.0 # where the drone starts, in metres from the operator
    lighting: well           # dim | well
    background: clear        # clear | cluttered
    battery_pct: 100         # the battery level at power-on
    end: 30                  # scenario end, seconds after its start
    steps:                   # the operator's timeline, in order of `at`
      - {at: 2, gesture: palm, hold: 1.5}   # show palm for 1.5 s, then no gesture
      - {at: 8, gesture: go}                # show go until the next step
      - {at: 12, gesture: none, lighting: dim, operator_distance_m: 1.5}
      - {at: 20, gesture: palm, hold: 1.8, in_front: true}  # walk round in front of the camera
    faults:
      - {at: 10, fault: navdata_loss, percent: 30, duration: 5}

A step's ``lighting``, ``background`` and ``operator_distance_m`` persist until changed;
``operator_distance_m`` in a step means the operator walks to that distance from the drone;
``in_front: true`` means they walk round to stand on the camera's axis (at that distance, or at the
distance they stand at), as an operator does when the drone has landed facing away from them.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from gesture_daemon.config import (
    GESTURES,
    ConfigError,
    ConfigProblem,
    read_yaml_file,
    short_repr,
    validation_problems,
)
from gesture_daemon.sim.faults import Fault

ScenarioGesture = Literal["palm", "fist", "go", "v_shape", "little_finger", "none", "absent", "other"]
Lighting = Literal["dim", "well"]
Background = Literal["clear", "cluttered"]
StartOn = Literal["start", "connect", "takeoff"]

assert set(GESTURES) <= set(ScenarioGesture.__args__)  # type: ignore[attr-defined]


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class Step(_Model):
    """One moment of the operator's timeline."""

    at: float = Field(ge=0.0, description="When, in seconds after the scenario start.")
    gesture: ScenarioGesture = Field(
        "none",
        description=(
            "What the operator's hand shows: a gesture, `none` (standing with the hands down), `other`"
            " (a hand pose that is none of the five) or `absent` (nobody in the picture)."
        ),
    )
    hold: float | None = Field(None, gt=0.0, description="Show it this long, then no gesture (s).")
    lighting: Lighting | None = Field(None, description="Change the lighting from here on.")
    background: Background | None = Field(None, description="Change the background from here on.")
    operator_distance_m: float | None = Field(
        None, gt=0.2, le=20.0, description="The operator walks to this distance from the drone (m)."
    )
    in_front: bool = Field(
        False, description="The operator walks round to stand in front of the drone's camera."
    )


class Scenario(_Model):
    """A whole scenario file."""

    start_on: StartOn = Field("start", description="What starts the scenario clock.")
    operator_distance_m: float = Field(2.0, gt=0.2, le=20.0, description="Initial distance (m).")
    lighting: Lighting = Field("well", description="Initial lighting.")
    background: Background = Field("clear", description="Initial background.")
    battery_pct: float = Field(100.0, ge=0.0, le=100.0, description="Initial battery level (%).")
    end: float | None = Field(None, gt=0.0, description="Scenario end, seconds after its start.")
    steps: list[Step] = Field(default_factory=list, description="The operator's timeline.")
    faults: list[Fault] = Field(default_factory=list, description="Faults and when they strike.")

    @model_validator(mode="after")
    def _ordered(self) -> Scenario:
        ats = [s.at for s in self.steps]
        if ats != sorted(ats):
            raise ValueError("steps must be in order of `at`")
        if self.end is not None:
            late = [s.at for s in self.steps if s.at > self.end] + [
                f.at for f in self.faults if f.at > self.end
            ]
            if late:
                raise ValueError(f"an event at {late[0]} s comes after `end` ({self.end} s)")
        return self

    @property
    def end_s(self) -> float:
        """The end time: ``end``, or the last step/fault time plus its hold/duration."""
        if self.end is not None:
            return self.end
        last = 0.0
        for s in self.steps:
            last = max(last, s.at + (s.hold or 0.0))
        for f in self.faults:
            last = max(last, f.at + (f.duration or 0.0))
        return last


def _relabel(error: dict[str, Any]) -> tuple[list[str], str] | None:
    # Drop pydantic's union-branch tags (e.g. `faults.0.at_loss.percent` -> `faults.0.percent`).
    loc = [str(p) for p in error["loc"]]
    msg = str(error["msg"])
    changed = False
    if len(loc) >= 3 and loc[0] == "faults" and not loc[2].isdigit():
        loc = [loc[0], loc[1], *loc[3:]] if len(loc) > 3 else [*loc[:2], loc[2]]
        changed = True
    if error["type"] == "extra_forbidden":
        msg, changed = "no such key (check its spelling)", True
    elif error["type"] == "union_tag_invalid":
        msg, changed = "a known fault type: " + str(error.get("ctx", {}).get("expected_tags", "")), True
    elif error["type"] == "union_tag_not_found":
        msg, changed = "a `fault:` key naming the fault type", True
    elif msg.startswith("Value error, "):
        msg, changed = msg[len("Value error, ") :], True
    return (loc, msg) if changed else None


def parse_scenario(data: Any, source: str = "<scenario>") -> Scenario:
    """Validate parsed YAML into a ``Scenario`` or raise ``ConfigError`` naming each bad key."""
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise ConfigError(source, [ConfigProblem("(top level)", short_repr(data), "a mapping")])
    try:
        return Scenario.model_validate(data)
    except ValidationError as err:
        raise ConfigError(source, validation_problems(err, _relabel)) from None


def load_scenario(path: Path | str) -> Scenario:
    """Read and validate a scenario YAML file."""
    return parse_scenario(read_yaml_file(path), str(path))


@dataclass(frozen=True)
class Scene:
    """What the front camera should show at one moment."""

    gesture: str
    lighting: str
    background: str
    operator_distance_m: float | None  # set only at the moment a step moves the operator
    in_front: bool = False  # set only at the moment a step walks the operator onto the camera's axis


class ScenarioClock:
    """Walks a scenario's timeline. ``advance(t)`` with t in scenario seconds, never going back."""

    def __init__(self, scenario: Scenario) -> None:
        self.scenario = scenario
        self._step_i = 0
        self._fault_i = 0
        self._faults = sorted(scenario.faults, key=lambda f: f.at)
        self._gesture = "none"
        self._gesture_until: float | None = None
        self._lighting: str = scenario.lighting
        self._background: str = scenario.background
        self._t = 0.0

    @property
    def time_s(self) -> float:
        return self._t

    def advance(self, t: float) -> tuple[Scene, list[Step], list[Any]]:
        """Move to scenario time ``t``; returns the scene, the steps reached and the faults due."""
        self._t = max(self._t, t)
        reached: list[Step] = []
        move_to: float | None = None
        in_front = False
        steps = self.scenario.steps
        while self._step_i < len(steps) and steps[self._step_i].at <= self._t:
            s = steps[self._step_i]
            self._step_i += 1
            reached.append(s)
            self._gesture = s.gesture
            self._gesture_until = None if s.hold is None else s.at + s.hold
            if s.lighting is not None:
                self._lighting = s.lighting
            if s.background is not None:
                self._background = s.background
            if s.operator_distance_m is not None:
                move_to = s.operator_distance_m
            in_front = in_front or s.in_front
        if self._gesture_until is not None and self._t >= self._gesture_until:
            self._gesture = "none"
            self._gesture_until = None
        due = []
        while self._fault_i < len(self._faults) and self._faults[self._fault_i].at <= self._t:
            due.append(self._faults[self._fault_i])
            self._fault_i += 1
        return Scene(self._gesture, self._lighting, self._background, move_to, in_front), reached, due

    def finished(self) -> bool:
        return self._t >= self.scenario.end_s
