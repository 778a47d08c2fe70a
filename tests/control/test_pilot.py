"""Timeline tests of the pilot: events at explicit times, a toy drone following the airborne intent."""

from __future__ import annotations

import pytest

from gesture_daemon.config import Binding, Command, ControlConfig, Settings
from gesture_daemon.control import (
    ClassifierResult,
    ConfigReloaded,
    DroneStatus,
    FailsafeAction,
    Intent,
    NavdataSeen,
    Pilot,
    ShutdownRequested,
    VideoFrameSeen,
)
from gesture_daemon.control.events import (
    CTRL_FLYING,
    CTRL_HOVERING,
    CTRL_LANDED,
    CTRL_TRANS_LANDING,
    CTRL_TRANS_TAKEOFF,
)
from gesture_daemon.control.flight import LANDED_CONFIRM_S, FlightMachine, FlightPhase
from gesture_daemon.control.pilot import ControlInputError
from tests.control.timeline import RATE_HZ, Timeline, ToyDrone

SPEED = ControlConfig().motion_speed


def settings(**control: object) -> Settings:
    return Settings(control=ControlConfig(**control))


def flying_timeline(**kw: object) -> Timeline:
    tl = Timeline(**kw)  # type: ignore[arg-type]
    tl.take_off()
    assert tl.last.phase == "flying"
    return tl


# ---------------------------------------------------------------- start-up


def test_nothing_is_commanded_before_the_first_drone_status() -> None:
    p = Pilot(Settings())
    p.feed(VideoFrameSeen(1), 0.0)
    p.feed(ClassifierResult(1, "palm", 1.0, 1.2, 0.0), 0.0)
    p.feed(NavdataSeen(), 0.1)
    d = p.poll(0.1)
    assert not d.ready and not d.intent.airborne and d.motion is None and not d.keepalive
    assert d.phase == "unknown"
    p.feed(DroneStatus(flying=False, ctrl_state=CTRL_LANDED, battery_pct=90, altitude_m=0), 0.2)
    d = p.poll(0.2)
    assert d.ready and d.keepalive and not d.intent.airborne and d.phase == "landed"


def test_restart_with_drone_flying_hovers_disarmed_without_land_or_takeoff() -> None:
    drone = ToyDrone(ctrl_state=CTRL_HOVERING, altitude_m=1.0)
    tl = Timeline(drone=drone)
    # The operator happens to be showing `go` from the very first frame.
    ds = tl.run(3.0, "go")
    assert all(d.intent.airborne for d in ds)
    assert all(d.motion is None for d in ds)
    assert all(d.phase == "flying" for d in ds)
    assert tl.events("drone_found_flying")
    assert tl.events("command_rejected", command="left", reason="not_armed")
    assert not tl.events("command_accepted")
    assert drone.ctrl_state == CTRL_HOVERING
    # A fresh gesture moves it.
    tl.run(0.5, None)
    assert tl.arm_and_move("go").motion == (-SPEED, 0.0, 0.0, 0.0)


def test_restart_found_landing_lets_it_land() -> None:
    drone = ToyDrone(ctrl_state=CTRL_TRANS_LANDING, altitude_m=0.5)
    drone.step(False, 100.0)
    tl = Timeline(drone=drone)
    ds = tl.run(1.0)
    assert not any(d.intent.airborne for d in ds)
    assert tl.last.phase == "landed"


# ---------------------------------------------------------------- take-off


def test_takeoff_after_one_second_palm_hold_and_not_before() -> None:
    tl = Timeline()
    ds = tl.run(1.5, "palm")
    onset = tl.events("gesture_recognized", gesture="palm")[0].time_s
    first_high = next(d.time_s for d in ds if d.intent.airborne)
    assert all(not d.intent.airborne for d in ds if d.time_s < onset + 1.0 - 1e-9)
    assert onset + 1.0 - 1e-9 <= first_high < onset + 1.0 + 1.5 / RATE_HZ
    accepted = tl.events("command_accepted", command="takeoff")
    assert len(accepted) == 1 and accepted[0].fields["phase"] == "landed"
    assert any(led.anim == Settings().leds.accept_anim for d in ds for led in d.leds)


def test_short_palm_holds_never_take_off() -> None:
    tl = Timeline()
    for _ in range(5):
        tl.run(0.8, "palm")
        tl.run(0.4, None)
    assert not any(d.intent.airborne for d in tl.decisions)


def test_takeoff_fires_once_per_hold_and_does_not_chain_into_a_picture() -> None:
    tl = Timeline()
    tl.run(6.0, "palm")
    assert len(tl.events("command_accepted", command="takeoff")) == 1
    assert not tl.events("command_accepted", command="picture")
    assert all(d.picture is None for d in tl.decisions)
    assert tl.last.phase == "flying" and tl.last.motion is None and tl.last.last_command is Command.HOVER


def test_takeoff_refused_when_drone_not_ready_and_times_out_when_it_never_lifts() -> None:
    drone = ToyDrone(follows_ref=False)
    tl = Timeline(drone=drone)
    tl.run(1.5, "palm")
    assert tl.last.intent.airborne and tl.last.phase == "taking_off"
    tl.run(5.0, None)
    assert tl.last.phase == "landed" and not tl.last.intent.airborne
    assert tl.events("takeoff_failed")


def test_no_takeoff_without_demo_data() -> None:
    p = Pilot(Settings())
    reasons = []
    for i in range(60):
        t = i / 30
        p.feed(DroneStatus(flying=False), t)
        p.feed(VideoFrameSeen(i), t)
        p.feed(ClassifierResult(i, "palm", 1.0, 1.2, 0.0), t)
        d = p.poll(t)
        assert not d.intent.airborne
        reasons += [e.fields["reason"] for e in d.log if e.event == "command_rejected"]
    assert reasons == ["no_drone_state"]
    assert p.phase == "landed"


# ---------------------------------------------------------------- motion


def test_no_motion_on_the_ground_or_during_takeoff() -> None:
    tl = Timeline(drone=ToyDrone(takeoff_s=2.0))
    assert all(d.motion is None for d in tl.run(2.0, "go"))
    tl.run(1.5, "palm")
    assert tl.last.phase == "taking_off"
    tl.run(0.3, None)
    ds = tl.run(1.0, "go")
    assert all(d.motion is None for d in ds)
    assert tl.events("command_rejected", command="left", reason="transition")


def test_arming_after_takeoff_needs_a_fresh_gesture() -> None:
    tl = Timeline(drone=ToyDrone(takeoff_s=1.0))
    tl.run(1.3, "palm")
    assert tl.last.phase == "taking_off"
    tl.run(0.2, None)
    # `go` shown during take-off and held after the drone is flying: not armed.
    ds = tl.run(3.0, "go")
    assert tl.last.phase == "flying"
    assert all(d.motion is None for d in ds)
    assert not tl.last.armed
    tl.run(0.4, None)
    d = tl.arm_and_move("go")
    assert d.motion == (-SPEED, 0.0, 0.0, 0.0) and d.armed


@pytest.mark.parametrize(("gesture", "roll"), [("go", -SPEED), ("little_finger", SPEED)])
def test_left_and_right_use_drone_roll_convention(gesture: str, roll: float) -> None:
    tl = flying_timeline()
    d = tl.arm_and_move(gesture)
    assert d.motion == (roll, 0.0, 0.0, 0.0)
    ds = tl.run(1.0, gesture)
    assert all(x.motion == (roll, 0.0, 0.0, 0.0) for x in ds)


@pytest.mark.parametrize("how", ["released", "out_of_sight", "pipeline_silent"])
def test_motion_stops_within_release_hover_of_release(how: str) -> None:
    tl = flying_timeline()
    tl.arm_and_move("go")
    tl.run(1.0, "go")
    last_seen = tl.last.time_s
    if how == "released":
        ds = tl.run(1.0, None)  # the hand is gone; results keep coming
    elif how == "out_of_sight":
        ds = tl.run(1.0, "palm", distance_m=None)  # implausible detections only
    else:
        ds = tl.run(1.0, classify=False)  # no classifier results at all
    moving = [d for d in ds if d.motion is not None]
    assert all(d.time_s - last_seen < 0.2 for d in moving)
    assert all(d.motion is None for d in ds if d.time_s - last_seen >= 0.2 - 1e-9)


def test_standoff_holds_the_distance() -> None:
    tl = flying_timeline()
    far = tl.run(1.0, "v_shape", distance_m=2.0)
    assert far[-1].motion == (0.0, -SPEED, 0.0, 0.0)  # forward, towards the operator
    near = tl.run(1.0, "v_shape", distance_m=0.8)
    assert near[-1].motion == (0.0, SPEED, 0.0, 0.0)  # back
    band = tl.run(1.0, "v_shape", distance_m=1.25)
    assert band[-1].motion is None
    assert band[-1].active_command is Command.STANDOFF


def test_arming_after_losing_the_operator() -> None:
    tl = flying_timeline()
    tl.arm_and_move("go")
    ds = tl.run(0.5, classify=False)  # operator out of the picture: no results at all
    assert ds[-1].motion is None and tl.events("operator_lost")
    ds = tl.run(1.5, "go")  # back in view, still showing go: not a deliberate new gesture
    assert all(d.motion is None for d in ds)
    tl.run(0.4, None)
    assert tl.arm_and_move("go").motion == (-SPEED, 0.0, 0.0, 0.0)


def test_palm_hovers_at_once_in_flight() -> None:
    tl = flying_timeline()
    tl.arm_and_move("go")
    ds = tl.run(1.0, "palm")
    assert ds[-1].motion is None and ds[-1].active_command is Command.HOVER


# ---------------------------------------------------------------- discrete commands


def test_intents_follow_a_flight_grounded_take_off_fly_land_grounded() -> None:
    tl = Timeline(drone=ToyDrone(takeoff_s=0.5, landing_s=0.5))
    tl.run(0.5, None)
    tl.take_off()
    tl.run(1.0, None)
    tl.run_until(lambda d: d.intent is Intent.LAND, 2.0, "fist")
    tl.run_until(lambda d: d.phase == "landed", 3.0)
    tl.run(0.2, None)
    seen: list[Intent] = []
    for d in tl.decisions:
        if d.ready and (not seen or seen[-1] is not d.intent):
            seen.append(d.intent)
    assert seen == [Intent.GROUNDED, Intent.TAKE_OFF, Intent.FLY, Intent.LAND, Intent.GROUNDED]
    assert all(d.motion is None for d in tl.decisions if d.intent is not Intent.FLY)
    assert not any(d.intent is Intent.EMERGENCY for d in tl.decisions)


def test_shutdown_in_the_air_is_a_land_intent() -> None:
    tl = flying_timeline()
    tl.pilot.feed(ShutdownRequested("test"), tl.now)
    d = tl.tick(None)
    assert d.intent is Intent.LAND and d.shutting_down and d.motion is None


def test_fist_held_one_second_lands_and_land_latches() -> None:
    tl = flying_timeline(drone=ToyDrone(landing_s=2.0))
    ds = tl.run(1.05, "fist")
    assert all(d.intent.airborne for d in ds)
    d = tl.run_until(lambda d: not d.intent.airborne, 0.2, "fist")
    assert d.phase == "landing"
    # Gestures during landing are ignored: no motion, no take-off, no picture.
    tl.run(0.3, None)
    ds = tl.run(1.0, "go") + tl.run(0.5, None) + tl.run(0.6, "palm")
    assert all(not d.intent.airborne and d.motion is None and d.picture is None for d in ds)
    assert tl.events("command_rejected", reason="landing_latched")
    tl.run_until(lambda d: d.phase == "landed", 2.0)
    assert not tl.last.intent.airborne
    # On the ground a new palm hold takes off again.
    tl.run(0.5, None)
    tl.run_until(lambda d: d.intent.airborne, 2.0, "palm")


def test_picture_after_hold_and_countdown_emitted_once() -> None:
    tl = flying_timeline()
    ds = tl.run(2.5, "palm")
    accepted = tl.events("command_accepted", command="picture")
    assert len(accepted) == 1
    countdown_leds = [led for d in ds for led in d.leds if led.reason == "countdown"]
    assert [led.anim for led in countdown_leds] == [Settings().leds.countdown_anim]
    assert all(d.picture is None for d in ds)
    ds = tl.run(2.5, None)
    pictures = [d.picture for d in ds if d.picture is not None]
    assert len(pictures) == 1
    pic = pictures[0]
    assert pic.requested_s - accepted[0].time_s == pytest.approx(2.0, abs=1.5 / RATE_HZ)
    assert pic.gesture == "palm" and pic.frame_number is not None and pic.frame_number > 0


def test_picture_cooldown() -> None:
    tl = flying_timeline(settings=settings(cooldown_s=6.0))
    tl.run(6.0, None)  # the take-off's cooldown
    tl.run(2.2, "palm")
    tl.run(0.4, None)
    tl.run(2.2, "palm")
    assert len(tl.events("command_accepted", command="picture")) == 1
    assert tl.events("command_rejected", command="picture", reason="cooldown")
    tl.run(2.0, None)
    tl.run(2.2, "palm")
    assert len(tl.events("command_accepted", command="picture")) == 2


def test_takeoff_cooldown_after_landing_but_land_never_waits() -> None:
    tl = flying_timeline(settings=settings(cooldown_s=5.0))
    tl.run(5.0, None)
    t_pic = tl.now
    tl.run(2.2, "palm")
    assert tl.events("command_accepted", command="picture")
    tl.run(0.4, None)
    # Land right after a picture: never refused for cooldown.
    tl.run_until(lambda d: not d.intent.airborne, 1.5, "fist")
    assert tl.now - t_pic < 5.0
    tl.run_until(lambda d: d.phase == "landed", 2.0, None)
    tl.run(1.3, "palm")
    assert not tl.last.intent.airborne
    assert tl.events("command_rejected", command="takeoff", reason="cooldown")


# ---------------------------------------------------------------- stale frames


def test_stale_results_are_never_acted_on_and_are_counted() -> None:
    tl = Timeline()
    tl.run(3.0, "palm", age_s=0.31)
    assert not any(d.intent.airborne for d in tl.decisions)
    assert tl.pilot.stale_results == 90
    assert not tl.events("gesture_recognized")
    tl2 = flying_timeline()
    ds = tl2.run(2.0, "go", age_s=0.5)
    assert all(d.motion is None for d in ds)


def test_only_stale_results_in_flight_is_a_pipeline_stall() -> None:
    tl = flying_timeline()
    tl.run(1.5, "go", age_s=0.5)
    assert "pipeline_stall" in tl.last.failsafe_rules


# ---------------------------------------------------------------- failsafes through the pilot


def test_arming_after_failsafe_video_loss() -> None:
    tl = flying_timeline()
    tl.arm_and_move("go")
    ds = tl.run(1.5, "go", video=False)
    assert ds[-1].failsafe is FailsafeAction.HOVER and ds[-1].motion is None
    assert any(led.anim == Settings().leds.failsafe_anim for d in ds for led in d.leds)
    ds = tl.run(1.0, "go")
    assert ds[-1].failsafe is FailsafeAction.NONE
    assert all(d.motion is None for d in ds)  # still holding go: not armed
    tl.run(0.4, None)
    assert tl.arm_and_move("go").motion == (-SPEED, 0.0, 0.0, 0.0)


def test_navdata_loss_hovers_then_lands_and_keeps_landing() -> None:
    tl = flying_timeline()
    tl.arm_and_move("go")
    ds = tl.run(1.0, "go", navdata=False)
    assert ds[-1].failsafe is FailsafeAction.HOVER and ds[-1].intent.airborne and ds[-1].motion is None
    ds = tl.run(4.5, "go", navdata=False)
    assert ds[-1].failsafe is FailsafeAction.LAND and not ds[-1].intent.airborne
    # The drone heard the land command (toy drone follows REF); navdata comes back while landing.
    ds = tl.run(2.0, "go")
    assert all(not d.intent.airborne for d in ds)
    assert tl.last.phase == "landed" and tl.last.failsafe is FailsafeAction.NONE


def test_operator_too_close_backs_off_without_arming_then_hovers() -> None:
    tl = flying_timeline()
    ds = tl.run(0.5, "palm", distance_m=0.5)
    assert ds[-1].failsafe is FailsafeAction.BACK_OFF
    assert ds[-1].motion == (0.0, SPEED, 0.0, 0.0)
    ds = tl.run(0.5, "palm", distance_m=1.1)
    assert ds[-1].failsafe is FailsafeAction.NONE and ds[-1].motion is None


def test_no_failsafe_motion_during_landing() -> None:
    tl = flying_timeline(drone=ToyDrone(landing_s=3.0))
    tl.run_until(lambda d: d.phase == "landing", 2.0, "fist")
    tl.drone.altitude_m = 3.0
    ds = tl.run(1.0, "fist", distance_m=0.4)
    assert {"operator_too_close", "ceiling"} <= set(ds[-1].failsafe_rules)
    assert all(d.motion is None and not d.intent.airborne for d in ds)


def test_ceiling_descends() -> None:
    tl = flying_timeline()
    tl.drone.altitude_m = 2.7
    d = tl.run(0.2, None)[-1]
    assert d.failsafe is FailsafeAction.DESCEND and d.motion == (0.0, 0.0, -SPEED, 0.0)


def test_low_battery_lands_and_refuses_takeoff() -> None:
    tl = flying_timeline()
    tl.drone.battery_pct = 14.0
    tl.run_until(lambda d: d.phase == "landed", 2.0)
    tl.run(0.5, None)
    tl.run(2.0, "palm")
    assert not tl.last.intent.airborne
    assert tl.events("command_rejected", command="takeoff", reason="failsafe")


def test_emergency_in_flight_drops_the_airborne_intent() -> None:
    tl = flying_timeline()
    tl.drone.follows_ref = False
    tl.drone.ctrl_state = 0  # DEFAULT: motors cut
    tl.drone.flags = {"emergency": True}
    ds = tl.run(0.5, None)
    assert all(not d.intent.airborne and d.motion is None for d in ds)
    assert ds[-1].phase == "landed" and "drone_emergency" in ds[-1].failsafe_rules
    # Still in emergency on the ground: a palm hold does not take off.
    ds = tl.run(0.5, None) + tl.run(1.5, "palm")
    assert not any(d.intent.airborne for d in ds)
    assert tl.events("command_rejected", command="takeoff", reason="drone_not_ready")
    # The operator resets the drone (elsewhere): the rule clears and a fresh hold takes off.
    tl.drone.flags, tl.drone.ctrl_state, tl.drone.follows_ref = {}, CTRL_LANDED, True
    tl.run(0.5, None)
    assert tl.last.failsafe_rules == ()
    tl.run_until(lambda d: d.intent.airborne, 1.5, "palm")


# ---------------------------------------------------------------- shutdown


def test_shutdown_on_the_ground_is_done_at_once() -> None:
    tl = Timeline()
    tl.run(0.5)
    tl.pilot.feed(ShutdownRequested(), tl.now)
    d = tl.tick()
    assert d.done and not d.intent.airborne and not d.keepalive


def test_shutdown_before_navdata_is_done_at_once() -> None:
    p = Pilot(Settings())
    p.feed(ShutdownRequested("SIGTERM"), 1.0)
    d = p.poll(1.0)
    assert d.done and not d.intent.airborne
    assert [e.event for e in d.log] == ["shutdown_requested", "shutdown_complete"]


@pytest.mark.parametrize("phase", ["taking_off", "flying", "landing"])
def test_shutdown_in_the_air_lands_and_finishes_when_landed(phase: str) -> None:
    tl = Timeline(drone=ToyDrone(takeoff_s=1.0, landing_s=1.0))
    if phase == "taking_off":
        tl.run_until(lambda d: d.phase == "taking_off", 3.0, "palm")
    elif phase == "flying":
        tl.take_off()
    else:
        tl.take_off()
        tl.run_until(lambda d: d.phase == "landing", 3.0, "fist")
    tl.pilot.feed(ShutdownRequested(), tl.now)
    d = tl.tick()
    assert not d.intent.airborne and d.shutting_down and not d.done
    tl.pilot.feed(ShutdownRequested(), tl.now)  # a second request changes nothing
    ds = tl.run(0.4, "palm")
    assert all(not x.intent.airborne and x.motion is None and not x.done for x in ds)
    d = tl.run_until(lambda d: d.done, 3.0, "palm")
    assert d.phase == "landed" and not d.intent.airborne
    assert tl.pilot.finished_landing
    assert tl.events("shutdown_repeated")
    assert tl.events("shutdown_complete", reason="landed")
    assert sum(1 for x in tl.decisions if x.intent.airborne and x.shutting_down) == 0


def test_shutdown_times_out_if_the_drone_never_lands() -> None:
    tl = flying_timeline()
    tl.drone.follows_ref = False
    tl.pilot.feed(ShutdownRequested(), tl.now)
    t0 = tl.now
    d = tl.run_until(lambda d: d.done, 20.0)
    assert d.time_s - t0 == pytest.approx(Settings().shutdown.land_timeout_s, abs=1.5 / RATE_HZ)
    assert tl.events("shutdown_complete", reason="timeout")
    assert all(not x.intent.airborne for x in tl.decisions if x.shutting_down)


# ---------------------------------------------------------------- SIGHUP


def swapped() -> Settings:
    mapping = ControlConfig().mapping
    flying = dict(mapping["flying"])
    flying["go"], flying["little_finger"] = [Binding(command=Command.RIGHT)], [Binding(command=Command.LEFT)]
    return settings(mapping={"landed": mapping["landed"], "flying": flying}, debounce_k=3, debounce_n=5)


def test_sighup_swaps_the_mapping_without_losing_flight_state() -> None:
    tl = flying_timeline()
    tl.arm_and_move("go")
    tl.pilot.feed(ConfigReloaded(swapped()), tl.now)
    ds = tl.run(1.0, "go")
    assert all(d.motion is None for d in ds)  # the held gesture does not switch meaning mid-air
    assert all(d.phase == "flying" and d.intent.airborne for d in ds)
    assert tl.events("config_reloaded")
    tl.run(0.4, None)
    assert tl.arm_and_move("go").motion == (SPEED, 0.0, 0.0, 0.0)
    assert tl.pilot.debouncer.k == 3 and tl.pilot.debouncer.n == 5


def test_sighup_between_onset_and_poll_does_not_fire_the_new_mapping() -> None:
    tl = Timeline()
    tl.run(0.5)
    quick = settings(mapping={"landed": {"fist": [Binding(command=Command.TAKEOFF, hold_s=0.0)]}})
    # Four fist results make it stable; the reload lands before the next poll.
    for i in range(4):
        tl.pilot.feed(ClassifierResult(1000 + i, "fist", 1.0, 1.2, 0.0), tl.now + i / 100)
    tl.pilot.feed(ConfigReloaded(quick), tl.now + 0.05)
    tl.tick_no += 3
    ds = tl.run(2.0, "fist")
    assert not any(d.intent.airborne for d in ds)
    tl.run(0.5, None)
    tl.run_until(lambda d: d.intent.airborne, 1.0, "fist")


def test_sighup_keeps_the_land_latch_and_shutdown() -> None:
    tl = flying_timeline(drone=ToyDrone(landing_s=3.0))
    tl.run_until(lambda d: not d.intent.airborne, 2.0, "fist")
    tl.pilot.feed(ConfigReloaded(swapped()), tl.now)
    ds = tl.run(1.0, "palm")
    assert all(not d.intent.airborne for d in ds) and tl.last.phase == "landing"


# ---------------------------------------------------------------- inputs


def test_drone_status_from_navdata_bits() -> None:
    state = (1 << 0) | (1 << 12) | (1 << 13) | (1 << 14) | (1 << 15) | (1 << 22) | (1 << 31)
    st = DroneStatus.from_navdata(state, (CTRL_FLYING << 16) | 1, 55, 1234)
    assert st.flying and st.ctrl_state == CTRL_FLYING and st.battery_pct == 55 and st.altitude_m == 1.234
    assert (
        st.motors_problem and st.com_lost and st.software_fault and st.vbat_low and st.cutout and st.emergency
    )
    st = DroneStatus.from_navdata(0, CTRL_TRANS_TAKEOFF, float("nan"), None)
    assert not st.flying and st.ctrl_state == CTRL_TRANS_TAKEOFF and st.battery_pct is None
    assert st.landed and not st.emergency and st.altitude_m is None


def test_bad_inputs_are_typed_errors_and_time_never_runs_backwards() -> None:
    p = Pilot(Settings())
    with pytest.raises(ControlInputError):
        p.poll(float("nan"))
    with pytest.raises(ControlInputError):
        p.feed("palm", 1.0)  # type: ignore[arg-type]
    p.poll(5.0)
    d = p.poll(4.0)
    assert d.time_s == 5.0 and p.time_regressions == 1


def test_a_slow_takeoff_is_not_abandoned_while_the_drone_is_taking_off() -> None:
    drone = ToyDrone(takeoff_s=8.0)
    tl = Timeline(drone=drone)
    tl.run(1.3, "palm")
    # Some firmware reports TRANS_TAKEOFF with the flying bit still clear: keep the bit high.
    assert drone.ctrl_state == CTRL_TRANS_TAKEOFF
    drone.follows_ref, drone.flying_bit = False, False
    ds = tl.run(7.0, None)
    assert all(d.intent.airborne for d in ds) and not tl.events("takeoff_failed")


def test_one_glitchy_landed_report_in_flight_does_not_land_the_drone() -> None:
    fm = FlightMachine(takeoff_timeout_s=5.0)
    fm.on_status(DroneStatus(True, CTRL_HOVERING, 50.0, 1.0), 0.0)  # found flying
    assert fm.phase is FlightPhase.FLYING and fm.wants_airborne
    hovering = DroneStatus(True, CTRL_HOVERING, 50.0, 1.0)
    glitch = DroneStatus(False, CTRL_LANDED, 50.0, 0.0)
    t = 0.0
    for k in range(60):  # a glitch every tenth packet at 15 Hz, for 4 s
        t = k / 15.0
        fm.on_status(glitch if k % 10 == 5 else hovering, t)
        assert fm.phase is FlightPhase.FLYING and fm.wants_airborne, k
    # two glitches in a row (0.07 s) still do not; a lasting landed report does
    fm.on_status(glitch, t + 0.07)
    fm.on_status(glitch, t + 0.14)
    assert fm.phase is FlightPhase.FLYING
    fm.on_status(glitch, t + 0.07 + LANDED_CONFIRM_S)
    assert fm.phase is FlightPhase.LANDED and not fm.wants_airborne


def test_flight_machine_transitions_table() -> None:
    fm = FlightMachine(takeoff_timeout_s=5.0)
    landed = DroneStatus(False, CTRL_LANDED, 50.0, 0.0)
    hovering = DroneStatus(True, CTRL_HOVERING, 50.0, 1.0)
    assert not fm.wants_airborne and fm.phase is FlightPhase.UNKNOWN
    assert fm.request_takeoff(0.0) == [] and fm.request_land(0.0, "x") == []  # nothing before navdata
    fm.on_status(landed, 0.0)
    assert fm.phase is FlightPhase.LANDED and fm.request_land(0.1, "x") == []
    fm.request_takeoff(0.2)
    assert fm.phase is FlightPhase.TAKING_OFF and fm.wants_airborne and not fm.steady
    fm.on_status(DroneStatus(True, CTRL_TRANS_TAKEOFF, 50.0, 0.2), 0.5)
    assert fm.phase is FlightPhase.TAKING_OFF
    fm.on_status(hovering, 1.0)
    assert fm.phase is FlightPhase.FLYING and fm.steady and fm.entered_flying_s == 1.0
    assert fm.request_takeoff(1.1) == []
    fm.request_land(1.2, "operator")
    assert fm.phase is FlightPhase.LANDING and not fm.wants_airborne
    fm.on_status(hovering, 1.3)  # still airborne: the latch holds
    assert fm.phase is FlightPhase.LANDING
    fm.on_status(landed, 2.0)
    assert fm.phase is FlightPhase.LANDED
    fm.on_status(hovering, 3.0)  # someone else flew it: mirror
    assert fm.phase is FlightPhase.FLYING and fm.wants_airborne
    fm.on_status(landed, 4.0)  # it came down by itself: confirmed by the reports that follow
    assert fm.phase is FlightPhase.FLYING and not fm.steady
    fm.on_status(landed, 4.0 + LANDED_CONFIRM_S)
    assert fm.phase is FlightPhase.LANDED and not fm.wants_airborne
    events = [e.fields.get("reason") for e in fm.on_status(landed, 5.0)]
    assert events == []
