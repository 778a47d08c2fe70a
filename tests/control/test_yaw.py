"""The yaw law (dead band, rate and acceleration limits, sign, smoothing), the orbit pitch, and the
search turn; then the pilot keeping an operator centred, orbiting on left/right, and the
lost-operator timeline (hover, search turn, hover, latched landing), all with time passed in."""

from __future__ import annotations

import itertools
import math

import pytest

from gesture_daemon.config import Settings, parse_settings
from gesture_daemon.control import ClassifierResult, FailsafeAction, VideoFrameSeen
from gesture_daemon.control.events import CTRL_HOVERING
from gesture_daemon.control.yaw import (
    YawLaw,
    YawParams,
    orbit_pitch,
    rate_to_pcmd,
    search_duration_s,
    search_yaw,
)

from .timeline import RATE_HZ, Timeline, ToyDrone

FULL = 100.0  # deg/s at PCMD yaw 1, to read rates off the commands
PARAMS = YawParams(
    dead_band_deg=6.0,
    gain_deg_s_per_deg=2.0,
    rate_max_deg_s=40.0,
    accel_max_deg_s2=120.0,
    smoothing_s=0.0,
    full_scale_deg_s=FULL,
)


def play(law: YawLaw, bearings: list[float | None], dt: float = 1 / 30, t0: float = 10.0) -> list[float]:
    return [law.update(t0 + i * dt, b) for i, b in enumerate(bearings)]


def test_inside_the_dead_band_no_yaw() -> None:
    law = YawLaw(PARAMS)
    assert play(law, [5.9] * 60) == [0.0] * 60
    assert play(YawLaw(PARAMS), [-5.9] * 60) == [0.0] * 60
    assert not law.turning


def test_sign_turns_toward_the_operator() -> None:
    right = play(YawLaw(PARAMS), [20.0] * 30)
    left = play(YawLaw(PARAMS), [-20.0] * 30)
    assert right[-1] > 0 and left[-1] < 0  # operator to the right: clockwise (positive) yaw
    assert right[-1] == pytest.approx(-left[-1])
    assert right[-1] * FULL == pytest.approx(2.0 * 20.0)  # gain x bearing


def test_rate_limit_caps_the_yaw_rate() -> None:
    law = YawLaw(PARAMS)
    out = play(law, [80.0] * 90)
    assert max(out) * FULL == pytest.approx(40.0)
    assert law.rate_deg_s == pytest.approx(40.0)


def test_acceleration_limit_ramps_the_rate_up_but_stops_at_once() -> None:
    law = YawLaw(PARAMS)
    dt = 1 / 30
    out = play(law, [30.0] * 30, dt=dt)
    steps = [b - a for a, b in itertools.pairwise(out)]
    assert max(steps) * FULL <= 120.0 * dt + 1e-9  # never more than accel x dt per tick
    assert out[1] * FULL == pytest.approx(120.0 * dt)
    assert out[-1] * FULL == pytest.approx(40.0)  # reached the limit (2 x 30 = 60, capped at 40)
    # back in the dead band: the turn stops on that tick, no braking ramp
    assert law.update(10.0 + 30 * dt, 0.0) == 0.0


def test_hysteresis_keeps_turning_until_half_the_dead_band() -> None:
    law = YawLaw(PARAMS)
    play(law, [10.0] * 10)
    assert law.turning
    assert law.update(20.0, 4.0) > 0  # inside the dead band, outside half of it: still turning
    assert law.update(20.1, 2.9) == 0.0 and not law.turning
    assert law.update(20.2, 5.0) == 0.0  # must leave the whole dead band to start again


def test_not_seen_stops_at_once_and_forgets() -> None:
    law = YawLaw(PARAMS)
    play(law, [30.0] * 30)
    assert law.update(12.0, None) == 0.0
    assert law.smoothed_bearing_deg is None and law.rate_deg_s == 0.0
    assert law.update(12.1, 30.0) == 0.0  # starts again from rest (acceleration limit)


def test_smoothing_lags_a_step_of_bearing() -> None:
    law = YawLaw(PARAMS.__class__(**{**PARAMS.__dict__, "smoothing_s": 0.3}))
    law.update(0.0, 0.0)
    law.update(0.1, 30.0)
    b = law.smoothed_bearing_deg
    assert b is not None and b == pytest.approx(30.0 * (1 - math.exp(-0.1 / 0.3)))


def test_disabled_law_never_yaws() -> None:
    law = YawLaw(YawParams(enabled=False))
    assert play(law, [30.0] * 30) == [0.0] * 30


def test_rate_to_pcmd_clamps() -> None:
    assert rate_to_pcmd(250.0, FULL) == 1.0 and rate_to_pcmd(-250.0, FULL) == -1.0
    assert rate_to_pcmd(float("nan"), FULL) == 0.0


def test_orbit_pitch_holds_the_distance() -> None:
    assert orbit_pitch(1.5, 1.2, 0.5, 0.15) == pytest.approx(-0.15)  # too far: forward, capped
    assert orbit_pitch(1.1, 1.2, 0.5, 0.15) == pytest.approx(0.05)  # too near: back
    assert orbit_pitch(None, 1.2, 0.5, 0.15) == 0.0
    assert orbit_pitch(1.2, None, 0.5, 0.15) == 0.0


def test_search_turns_toward_the_last_side_for_at_most_one_turn() -> None:
    assert search_yaw(-12.0, 30.0, FULL) == pytest.approx(-0.3)
    assert search_yaw(12.0, 30.0, FULL) == pytest.approx(0.3)
    assert search_yaw(None, 30.0, FULL) == pytest.approx(0.3)
    assert search_duration_s(15.0, 30.0) == pytest.approx(12.0)  # one turn at 30 deg/s
    assert search_duration_s(5.0, 30.0) == pytest.approx(5.0)


# ------------------------------------------------------------------ the pilot


def _settings(**watchdog: float) -> Settings:
    return parse_settings({"watchdog": watchdog})


class Operator(Timeline):
    """A timeline whose classifier also reports the hand's bearing."""

    def seen(self, gesture: str | None, bearing_deg: float | None, distance_m: float = 1.2) -> None:
        now = self.now
        self.pilot.feed(self.drone.status(), now)
        self.frame += 1
        self.pilot.feed(VideoFrameSeen(self.frame), now)
        self.pilot.feed(
            ClassifierResult(self.frame, gesture, 1.0, distance_m, 0.05, bearing_deg=bearing_deg), now
        )
        d = self.pilot.poll(now)
        self.decisions.append(d)
        self.logs.extend(d.log)
        self.drone.step(d.intent.airborne, now)
        self.tick_no += 1

    def hold(self, seconds: float, gesture: str | None, bearing_deg: float | None, **kw: float) -> None:
        for _ in range(round(seconds * RATE_HZ)):
            self.seen(gesture, bearing_deg, **kw)


def test_pilot_yaws_toward_an_off_centre_operator_and_logs_the_bearing() -> None:
    tl = Operator(_settings())
    tl.take_off()
    tl.hold(1.0, "palm", 20.0)  # palm in the air = hover; the operator is 20 deg to the right
    yaws = [d.motion[3] for d in tl.decisions[-15:] if d.motion is not None]
    assert yaws and all(y > 0 for y in yaws)
    assert all(d.motion is None or d.motion[:3] == (0.0, 0.0, 0.0) for d in tl.decisions[-30:])
    recognized = tl.events("gesture_recognized", gesture="palm")
    assert recognized and recognized[-1].fields["bearing_deg"] == pytest.approx(20.0)
    assert tl.events("operator_centring_started")
    tl.hold(0.5, "palm", -20.0)
    assert tl.last.motion is not None and tl.last.motion[3] < 0
    tl.hold(0.5, "palm", 2.0)  # centred: plain hover again
    assert tl.last.motion is None
    assert tl.events("operator_centring_stopped")


def test_pilot_never_yaws_under_a_hover_failsafe() -> None:
    tl = Operator(_settings())
    tl.take_off()
    tl.hold(0.5, "palm", 25.0)
    assert tl.last.motion is not None
    for _ in range(round(0.8 * RATE_HZ)):  # navdata goes silent: hover, no yaw
        now = tl.now
        tl.frame += 1
        tl.pilot.feed(VideoFrameSeen(tl.frame), now)
        tl.pilot.feed(ClassifierResult(tl.frame, "palm", 1.0, 1.2, 0.05, bearing_deg=25.0), now)
        tl.decisions.append(tl.pilot.poll(now))
        tl.tick_no += 1
    assert tl.last.failsafe is FailsafeAction.HOVER and tl.last.motion is None


def test_left_is_an_orbit_that_holds_the_distance() -> None:
    tl = Operator(_settings())
    tl.take_off()
    tl.hold(1.0, None, None)
    tl.hold(0.5, "go", 0.0, distance_m=1.2)  # onset, arming: motion starts at 1.2 m
    assert tl.last.motion is not None and tl.last.motion[0] < 0
    assert tl.events("orbit_started", command="left")[0].fields["distance_m"] == pytest.approx(1.2)
    tl.hold(1.0, "go", 0.0, distance_m=1.6)  # drifted outward: pitch forward (negative)
    assert tl.last.motion is not None and tl.last.motion[1] < 0
    tl.hold(1.0, "go", 0.0, distance_m=1.0)  # too near: pitch back
    assert tl.last.motion is not None and tl.last.motion[1] > 0


def test_lost_operator_hover_search_hover_then_latched_landing() -> None:
    s = _settings(operator_search_s=3.0, operator_search_max_s=5.0, operator_lost_land_s=12.0)
    tl = Operator(s)
    tl.take_off()
    tl.hold(1.0, "palm", -30.0)  # last seen leaving on the left
    lost_at = tl.now - 1 / RATE_HZ
    tl.hold(2.9, None, None)  # gone: hover (no motion), no failsafe yet
    assert tl.last.failsafe is FailsafeAction.NONE and tl.last.motion is None
    tl.hold(0.2, None, None)
    assert tl.last.failsafe is FailsafeAction.SEARCH
    assert tl.last.motion is not None and tl.last.motion[:3] == (0.0, 0.0, 0.0)
    assert tl.last.motion[3] < 0  # toward the left, where they were last seen
    trig = tl.events("failsafe_triggered", rule="operator_search")
    assert len(trig) == 1 and trig[0].fields["side"] == "left"
    assert trig[0].time_s - lost_at == pytest.approx(3.0, abs=0.05)
    assert any("operator_search" in led.reason for d in tl.decisions for led in d.leds)  # blink red
    tl.hold(5.0, None, None)  # the search turn ends after operator_search_max_s: hover again
    assert tl.last.failsafe is FailsafeAction.HOVER and tl.last.motion is None
    changed = tl.events("failsafe_action_changed", rule="operator_search")
    assert changed and changed[0].fields["action"] == "hover"
    assert changed[0].time_s - lost_at == pytest.approx(8.0, abs=0.05)
    tl.hold(3.7, None, None)
    assert tl.last.failsafe is FailsafeAction.HOVER and tl.last.phase == "flying"
    tl.hold(0.4, None, None)
    land = tl.events("failsafe_triggered", rule="operator_lost_land")
    assert land and land[0].fields["action"] == "land"
    assert land[0].time_s - lost_at == pytest.approx(12.0, abs=0.05)
    assert tl.last.phase == "landing" and not tl.last.intent.airborne
    tl.hold(1.0, "palm", 0.0)  # the operator is back: the landing is latched all the same
    assert not tl.last.intent.airborne and tl.last.motion is None
    tl.hold(2.0, None, None)
    assert tl.last.phase == "landed"
    assert tl.events("failsafe_cleared", rule="operator_lost_land")


def test_search_finds_the_operator_and_stops_turning() -> None:
    tl = Operator(_settings())
    tl.take_off()
    tl.hold(0.5, "palm", 30.0)
    tl.hold(4.0, None, None)
    assert tl.last.failsafe is FailsafeAction.SEARCH and tl.last.motion is not None
    assert tl.last.motion[3] > 0
    tl.hold(0.3, "palm", 30.0)  # seen again, at the edge: the search clears, centring takes over
    assert tl.last.failsafe is FailsafeAction.NONE
    assert tl.events("failsafe_cleared", rule="operator_search")
    tl.hold(0.5, "palm", 30.0)
    assert tl.last.motion is not None and tl.last.motion[3] > 0


def test_on_the_ground_nobody_searches_or_lands() -> None:
    tl = Operator(_settings())
    tl.hold(40.0, None, None)
    assert all(d.failsafe is FailsafeAction.NONE for d in tl.decisions)


def test_standoff_keeps_working_with_the_yaw_on_top() -> None:
    tl = Operator(_settings())
    tl.take_off()
    tl.hold(1.0, None, None)
    tl.hold(1.0, "v_shape", 15.0, distance_m=2.0)  # far, and off to the right: forward and turn right
    m = tl.last.motion
    assert m is not None and m[0] == 0.0 and m[1] < 0 and m[3] > 0
    tl.hold(1.0, "v_shape", -15.0, distance_m=0.9)  # near, off to the left: back and turn left
    m = tl.last.motion
    assert m is not None and m[1] > 0 and m[3] < 0


def test_yaw_disabled_keeps_left_a_plain_translation() -> None:
    tl = Operator(parse_settings({"control": {"yaw_enabled": False}}))
    tl.take_off()
    tl.hold(1.0, None, None)
    tl.hold(1.0, "go", 25.0, distance_m=1.6)
    assert tl.last.motion == (-0.15, 0.0, 0.0, 0.0)


def test_a_drone_found_flying_waits_without_searching_then_lands() -> None:
    s = _settings(operator_search_s=3.0, operator_lost_land_s=10.0)
    tl = Operator(s, ToyDrone(ctrl_state=CTRL_HOVERING, altitude_m=1.0))
    tl.hold(9.5, None, None)
    assert tl.last.phase == "flying"
    assert all(d.failsafe is FailsafeAction.NONE and d.motion is None for d in tl.decisions[1:])
    tl.hold(1.0, None, None)
    assert tl.events("failsafe_triggered", rule="operator_lost_land")
    assert not tl.last.intent.airborne


def test_an_operator_last_seen_in_the_middle_is_waited_for_not_searched() -> None:
    tl = Operator(_settings(operator_lost_land_s=10.0))
    tl.take_off()
    tl.hold(1.0, "palm", 8.0)  # centred enough: they dropped their hand in front of the drone
    tl.hold(9.5, None, None)
    assert all(d.failsafe is FailsafeAction.NONE for d in tl.decisions[-280:])
    assert not tl.events("failsafe_triggered", rule="operator_search")
    tl.hold(1.0, None, None)
    assert tl.events("failsafe_triggered", rule="operator_lost_land")
