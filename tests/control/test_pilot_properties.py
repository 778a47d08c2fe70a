"""Property test: random event timelines never make the pilot command something the mapping (or a
failsafe) does not allow in that state."""

from __future__ import annotations

from dataclasses import dataclass

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gesture_daemon.config import GESTURES, MOTION_COMMANDS, Binding, Command, ControlConfig, Settings
from gesture_daemon.control import (
    ClassifierResult,
    ConfigReloaded,
    Decision,
    DroneStatus,
    FailsafeAction,
    Intent,
    Pilot,
    ShutdownRequested,
    VideoFrameSeen,
)
from gesture_daemon.control.events import CTRL_HOVERING, CTRL_LANDED, STEADY_FLIGHT_STATES
from tests.control.timeline import ToyDrone


def _custom() -> Settings:
    return Settings(
        control=ControlConfig(
            debounce_k=2,
            debounce_n=3,
            cooldown_s=0.5,
            mapping={
                "landed": {"fist": [Binding(command=Command.TAKEOFF, hold_s=0.3)]},
                "flying": {
                    "go": [Binding(command=Command.FORWARD), Binding(command=Command.LAND, hold_s=1.5)],
                    "palm": [Binding(command=Command.BACK), Binding(command=Command.PICTURE, hold_s=0.5)],
                    "v_shape": [Binding(command=Command.STANDOFF)],
                },
            },
        )
    )


SETTINGS = [Settings(), _custom()]


@dataclass(frozen=True)
class Hold:
    gesture: str | None
    duration_s: float
    distance_m: float | None
    age_s: float
    navdata: bool
    video: bool
    classify: bool
    perturb: tuple[int, bool, dict[str, bool]] | None
    """(ctrl_state, flying bit, flags) the drone reports during this hold instead of following REF."""


@dataclass(frozen=True)
class Other:
    kind: str  # "shutdown" or "reload"
    which: int


flags = st.fixed_dictionaries(
    {},
    optional={
        k: st.booleans()
        for k in ("emergency", "motors_problem", "cutout", "software_fault", "com_lost", "vbat_low")
    },
)
SAME = "same"  # the previous hold's gesture: holds that span failsafes, take-offs and reloads
gestures = st.sampled_from([None, None, *GESTURES, "go", "little_finger", "v_shape", SAME, SAME, SAME])
durations = st.sampled_from([0.1, 0.3, 0.7, 1.2, 1.2, 2.5])
clean_holds = st.builds(
    Hold,
    gesture=gestures,
    duration_s=durations,
    distance_m=st.sampled_from([0.8, 1.2, 2.0]),
    age_s=st.just(0.0),
    navdata=st.just(True),
    video=st.just(True),
    classify=st.just(True),
    perturb=st.none(),
)
any_holds = st.builds(
    Hold,
    gesture=gestures,
    duration_s=durations,
    distance_m=st.sampled_from([None, 0.1, 0.4, 0.8, 1.2, 2.0, 5.0]),
    age_s=st.sampled_from([0.0, 0.1, 0.5]),
    navdata=st.booleans(),
    video=st.booleans(),
    classify=st.booleans(),
    perturb=st.none() | st.tuples(st.integers(0, 9), st.booleans(), flags),
)
holds = st.one_of(clean_holds, clean_holds, clean_holds, any_holds)
others = st.builds(Other, kind=st.sampled_from(["shutdown", "reload"]), which=st.integers(0, 1))
steps = st.lists(st.one_of(holds, holds, holds, holds, holds, others), min_size=1, max_size=16)


def motion_allowed(cmd: Command, motion: tuple[float, float, float, float], speed: float) -> bool:
    """The operator's motion for ``cmd`` (no bearings are fed here, so never a yaw); left and right
    are an orbit: their roll, plus a pitch of at most ``speed`` holding the distance."""
    if cmd in (Command.LEFT, Command.RIGHT):
        roll = -speed if cmd is Command.LEFT else speed
        return motion[0] == roll and abs(motion[1]) <= speed + 1e-9 and motion[2:] == (0.0, 0.0)
    return (
        motion
        in {
            Command.FORWARD: {(0.0, -speed, 0.0, 0.0)},
            Command.BACK: {(0.0, speed, 0.0, 0.0)},
            Command.STANDOFF: {(0.0, -speed, 0.0, 0.0), (0.0, speed, 0.0, 0.0)},
        }[cmd]
    )


class Checker:
    def __init__(self, first: int) -> None:
        self.settings = SETTINGS[first]
        self.pilot = Pilot(self.settings)
        self.status: DroneStatus | None = None
        self.prev: Decision | None = None
        self.done_seen = False

    def check(self, d: Decision) -> None:
        s = self.settings
        speed = s.control.motion_speed
        if not d.ready:
            assert not d.intent.airborne and d.motion is None
        if d.shutting_down:
            assert not d.intent.airborne
        assert d.intent is not Intent.EMERGENCY
        if self.done_seen:
            assert d.done
        self.done_seen = d.done
        if d.motion is not None:
            assert all(-1.0 <= v <= 1.0 for v in d.motion)
            assert d.phase == "flying" and not d.shutting_down
            assert self.status is not None and self.status.airborne
            assert self.status.ctrl_state is None or self.status.ctrl_state in STEADY_FLIGHT_STATES
            if d.failsafe is FailsafeAction.BACK_OFF:
                assert d.motion == (0.0, speed, 0.0, 0.0)
            elif d.failsafe is FailsafeAction.DESCEND:
                assert d.motion == (0.0, 0.0, -speed, 0.0)
            elif d.failsafe is FailsafeAction.SEARCH:
                assert d.motion[:3] == (0.0, 0.0, 0.0) and d.motion[3] != 0.0
            else:
                assert d.failsafe is FailsafeAction.NONE
                assert d.armed and d.gesture is not None and d.active_command in MOTION_COMMANDS
                bound = {b.command for b in s.control.mapping.get("flying", {}).get(d.gesture, [])}
                assert d.active_command in bound
                assert motion_allowed(d.active_command, d.motion, speed), d.motion
        for e in d.log:
            if e.event == "command_accepted" and e.fields["command"] == "takeoff":
                assert e.fields["phase"] == "landed"
                bindings = s.control.mapping.get("landed", {}).get(str(e.fields["gesture"]), [])
                assert any(
                    b.command is Command.TAKEOFF and b.hold_s <= e.fields["held_s"] + 1e-6 for b in bindings
                )
        rising = d.intent.airborne and (self.prev is None or not self.prev.intent.airborne)
        if rising:
            took_off = any(e.event == "command_accepted" and e.fields["command"] == "takeoff" for e in d.log)
            mirrored = self.status is not None and self.status.airborne
            assert took_off or mirrored
        self.prev = d


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(first=st.integers(0, 1), take_off_first=st.sampled_from(["no", "clean", "direct"]), timeline=steps)
def test_random_timelines_only_command_what_the_mapping_allows(
    first: int, take_off_first: str, timeline: list[Hold | Other]
) -> None:
    # Most timelines start with a take-off, to reach the flying table; "direct" goes straight on to
    # the timeline's first gesture, which then spans the end of the take-off.
    takeoff_gesture = "palm" if first == 0 else "fist"
    prefix: list[Hold] = {
        "no": [],
        "clean": [
            Hold(takeoff_gesture, 1.5, 1.2, 0.0, True, True, True, None),
            Hold(None, 0.5, 1.2, 0.0, True, True, True, None),
        ],
        "direct": [Hold(takeoff_gesture, 1.2, 1.2, 0.0, True, True, True, None)],
    }[take_off_first]
    timeline = [*prefix, *timeline]
    c = Checker(first)
    gesture: str | None = None
    drone = ToyDrone(takeoff_s=0.4, landing_s=0.4)
    now = 50.0
    frame = 0
    for step in timeline:
        if isinstance(step, Other):
            if step.kind == "shutdown":
                c.pilot.feed(ShutdownRequested(), now)
            else:
                c.settings = SETTINGS[step.which]
                c.pilot.feed(ConfigReloaded(c.settings), now)
            c.check(c.pilot.poll(now))
            continue
        if step.gesture != SAME:
            gesture = step.gesture
        for _ in range(round(step.duration_s * 30)):
            if step.navdata:
                if step.perturb is None:
                    c.status = drone.status()
                else:
                    ctrl, flying, fl = step.perturb
                    c.status = DroneStatus(flying, ctrl, 50.0, 1.0, **fl)
                c.pilot.feed(c.status, now)
            if step.video:
                frame += 1
                c.pilot.feed(VideoFrameSeen(frame), now)
            if step.classify:
                c.pilot.feed(ClassifierResult(frame, gesture, 1.0, step.distance_m, step.age_s), now)
            d = c.pilot.poll(now)
            c.check(d)
            drone.step(d.intent.airborne, now)
            now += 1 / 30
        if step.perturb is not None:
            # Back to a coherent toy drone, consistent with what was last reported.
            drone.ctrl_state = CTRL_HOVERING if c.status is not None and c.status.airborne else CTRL_LANDED
