"""Each failsafe rule triggers at its threshold, the most severe action wins, and each clears only
as the rule table in ``control/watchdog.py`` says."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import pytest

from gesture_daemon.config import ControlConfig, WatchdogConfig
from gesture_daemon.control.events import CTRL_HOVERING, CTRL_LANDED, DroneStatus
from gesture_daemon.control.watchdog import RULES, FailsafeAction, Watchdog, WatchdogInputs, WatchdogVerdict

AIR = DroneStatus(flying=True, ctrl_state=CTRL_HOVERING, battery_pct=80.0, altitude_m=1.0)
GROUND = DroneStatus(flying=False, ctrl_state=CTRL_LANDED, battery_pct=80.0, altitude_m=0.0)


def healthy(now: float, status: DroneStatus = AIR, **kw: object) -> WatchdogInputs:
    base = WatchdogInputs(
        now_s=now,
        started_s=0.0,
        status=status,
        last_navdata_s=now,
        last_video_s=now,
        last_result_s=now,
        airborne_since_s=0.0 if status.airborne else None,
        operator_distance_m=1.2,
        last_operator_s=now,
        last_operator_bearing_deg=0.0,
    )
    return replace(base, **kw)  # type: ignore[arg-type]


def run(wd: Watchdog, inp: WatchdogInputs) -> WatchdogVerdict:
    verdict, _ = wd.evaluate(inp)
    return verdict


@pytest.fixture
def wd() -> Watchdog:
    return Watchdog(WatchdogConfig(), ControlConfig())


def test_healthy_inputs_trigger_nothing(wd: Watchdog) -> None:
    for t in (1.0, 2.0, 30.0):
        v = run(wd, healthy(t))
        assert v.action is FailsafeAction.NONE and v.active == ()


def test_action_order() -> None:
    order = [FailsafeAction.NONE, FailsafeAction.SEARCH, FailsafeAction.BACK_OFF, FailsafeAction.HOVER]
    order += [FailsafeAction.DESCEND, FailsafeAction.LAND]
    assert sorted(order) == order


def test_navdata_silent_hovers_then_clears_on_navdata(wd: Watchdog) -> None:
    assert run(wd, healthy(10.4, last_navdata_s=10.0)).active == ()
    v = run(wd, healthy(10.6, last_navdata_s=10.0))
    assert v.active == ("navdata_silent",) and v.action is FailsafeAction.HOVER
    v = run(wd, healthy(10.7))
    assert v.active == () and v.cleared == ("navdata_silent",)


def test_navdata_lost_lands_latched_until_navdata_and_landed(wd: Watchdog) -> None:
    v = run(wd, healthy(15.1, last_navdata_s=10.0))
    assert v.action is FailsafeAction.LAND and "navdata_lost" in v.active and v.land_latched
    # Navdata back but the drone still reports flying: stays latched.
    v = run(wd, healthy(15.2))
    assert v.active == ("navdata_lost",) and v.action is FailsafeAction.LAND
    # Landed but navdata silent again: stays.
    v = run(wd, healthy(16.0, status=GROUND, last_navdata_s=15.2))
    assert "navdata_lost" in v.active
    v = run(wd, healthy(16.1, status=GROUND))
    assert v.active == () and "navdata_lost" in v.cleared


def test_navdata_timer_starts_at_ready_not_at_zero(wd: Watchdog) -> None:
    # Nothing since start, but start was just now: no failsafe.
    assert run(wd, healthy(50.3, started_s=50.0, last_navdata_s=None)).active == ()


def test_video_silent_hovers_and_video_lost_lands(wd: Watchdog) -> None:
    assert run(wd, healthy(10.9, last_video_s=10.0)).active == ()
    v = run(wd, healthy(11.1, last_video_s=10.0))
    assert v.active == ("video_silent",) and v.action is FailsafeAction.HOVER
    v = run(wd, healthy(20.1, last_video_s=10.0))
    assert set(v.active) == {"video_silent", "video_lost"} and v.action is FailsafeAction.LAND
    # Video back while flying: the hover rule clears, the land latch does not.
    v = run(wd, healthy(20.2))
    assert v.active == ("video_lost",)
    v = run(wd, healthy(25.0, status=GROUND))
    assert v.active == ()


def test_video_silent_on_the_ground_also_counts(wd: Watchdog) -> None:
    v = run(wd, healthy(12.0, status=GROUND, last_video_s=10.0))
    assert v.active == ("video_silent",)


def test_operator_too_close_backs_off_to_standoff_then_clears(wd: Watchdog) -> None:
    assert run(wd, healthy(1.0, operator_distance_m=0.61)).active == ()
    v = run(wd, healthy(1.1, operator_distance_m=0.5))
    assert v.active == ("operator_too_close",) and v.action is FailsafeAction.BACK_OFF
    # Farther than the safe distance but not yet at the stand-off band: keep backing off.
    v = run(wd, healthy(1.5, operator_distance_m=0.9))
    assert v.action is FailsafeAction.BACK_OFF
    # Distance unknown (operator out of sight): hover, still active.
    v = run(wd, healthy(1.6, operator_distance_m=None))
    assert v.active == ("operator_too_close",) and v.action is FailsafeAction.HOVER
    v = run(wd, healthy(1.7, operator_distance_m=1.05))  # standoff 1.2 - tolerance 0.15
    assert v.active == () and v.cleared == ("operator_too_close",)


def test_operator_too_close_ignored_on_the_ground(wd: Watchdog) -> None:
    assert run(wd, healthy(1.0, status=GROUND, operator_distance_m=0.3)).active == ()


def test_battery_warning_is_log_only_with_hysteresis(wd: Watchdog) -> None:
    v = run(wd, healthy(1.0, status=replace(AIR, battery_pct=24.0)))
    assert v.active == ("battery_warning",) and v.action is FailsafeAction.NONE
    assert run(wd, healthy(1.1, status=replace(AIR, battery_pct=26.0))).active == ("battery_warning",)
    assert run(wd, healthy(1.2, status=replace(AIR, battery_pct=27.0))).active == ()


def test_battery_critical_lands_and_stays_latched_on_the_ground(wd: Watchdog) -> None:
    v = run(wd, healthy(1.0, status=replace(AIR, battery_pct=14.0)))
    assert "battery_critical" in v.active and v.action is FailsafeAction.LAND
    # Reading recovers in the air: still latched.
    assert "battery_critical" in run(wd, healthy(2.0, status=replace(AIR, battery_pct=30.0))).active
    # Landed but only 20 %: still latched (take-off stays refused).
    assert "battery_critical" in run(wd, healthy(3.0, status=replace(GROUND, battery_pct=20.0))).active
    # Landed with a fresh battery: clears.
    assert run(wd, healthy(4.0, status=replace(GROUND, battery_pct=95.0))).active == ()


def test_vbat_low_bit_triggers_battery_critical(wd: Watchdog) -> None:
    v = run(wd, healthy(1.0, status=replace(AIR, vbat_low=True)))
    assert "battery_critical" in v.active


def test_ceiling_descends_with_hysteresis(wd: Watchdog) -> None:
    assert run(wd, healthy(1.0, status=replace(AIR, altitude_m=2.5))).active == ()
    v = run(wd, healthy(1.1, status=replace(AIR, altitude_m=2.6)))
    assert v.active == ("ceiling",) and v.action is FailsafeAction.DESCEND
    assert run(wd, healthy(1.2, status=replace(AIR, altitude_m=2.45))).active == ("ceiling",)
    assert run(wd, healthy(1.3, status=replace(AIR, altitude_m=2.39))).active == ()


@pytest.mark.parametrize(
    ("flag", "rule"),
    [
        ("emergency", "drone_emergency"),
        ("cutout", "drone_emergency"),
        ("motors_problem", "drone_fault"),
        ("software_fault", "drone_fault"),
    ],
)
def test_emergencies_and_faults_land_latched_until_landed_and_clear(
    wd: Watchdog, flag: str, rule: str
) -> None:
    v = run(wd, healthy(1.0, status=replace(AIR, **{flag: True})))
    assert v.active == (rule,) and v.action is FailsafeAction.LAND and v.land_latched
    assert run(wd, healthy(1.1)).active == (rule,)  # bit clear but still flying
    assert run(wd, healthy(1.2, status=replace(GROUND, **{flag: True}))).active == (rule,)
    assert run(wd, healthy(1.3, status=GROUND)).active == ()


def test_com_lost_hovers_until_the_bit_clears(wd: Watchdog) -> None:
    v = run(wd, healthy(1.0, status=replace(AIR, com_lost=True)))
    assert v.active == ("drone_com_lost",) and v.action is FailsafeAction.HOVER
    assert run(wd, healthy(1.1)).active == ()


def test_pipeline_stall_hovers_in_the_air_only(wd: Watchdog) -> None:
    assert run(wd, healthy(10.9, last_result_s=10.0)).active == ()
    v = run(wd, healthy(11.0, last_result_s=10.0))
    assert v.active == ("pipeline_stall",) and v.action is FailsafeAction.HOVER
    assert run(wd, healthy(11.1)).active == ()
    assert run(wd, healthy(20.0, status=GROUND, last_result_s=10.0)).active == ()


def test_pipeline_stall_counts_from_take_off(wd: Watchdog) -> None:
    # Results stopped long ago on the ground; the drone just became airborne.
    assert run(wd, healthy(30.5, last_result_s=10.0, airborne_since_s=30.0)).active == ()
    assert run(wd, healthy(31.0, last_result_s=10.0, airborne_since_s=30.0)).active == ("pipeline_stall",)


@pytest.mark.parametrize(
    ("kw", "expected"),
    [
        ({"operator_distance_m": 0.4, "last_result_s": 0.0}, FailsafeAction.HOVER),  # stall beats back-off
        ({"operator_distance_m": 0.4, "status": replace(AIR, altitude_m=3.0)}, FailsafeAction.DESCEND),
        ({"last_video_s": 8.0, "status": replace(AIR, altitude_m=3.0)}, FailsafeAction.DESCEND),
        ({"status": replace(AIR, altitude_m=3.0, software_fault=True)}, FailsafeAction.LAND),
        ({"operator_distance_m": 0.4, "status": replace(AIR, battery_pct=20.0)}, FailsafeAction.BACK_OFF),
    ],
)
def test_most_severe_action_wins(wd: Watchdog, kw: dict[str, Any], expected: FailsafeAction) -> None:
    v = run(wd, healthy(10.0, **kw))
    assert len(v.active) >= 2
    assert v.action is expected


def test_every_rule_logs_its_trigger_and_its_clear(wd: Watchdog) -> None:
    _, logs = wd.evaluate(healthy(11.1, last_video_s=10.0))
    assert [(e.event, e.fields["rule"], e.fields["action"]) for e in logs] == [
        ("failsafe_triggered", "video_silent", "hover")
    ]
    _, logs = wd.evaluate(healthy(11.2))
    assert [(e.event, e.fields["rule"]) for e in logs] == [("failsafe_cleared", "video_silent")]
    assert wd.trigger_counts["video_silent"] == 1
    assert set(wd.trigger_counts) == set(RULES)


def test_tello_state_lines_late_by_a_few_do_not_hover() -> None:
    """The Tello's state is 10 Hz: five lines missing (0.5 s, the AR.Drone's hover) is no failsafe,
    ten (its ``navdata_hover_s``) hovers, fifty lands."""
    from gesture_daemon.config import parse_settings

    s = parse_settings({"drone": {"model": "tello"}})
    wd = Watchdog(s.watchdog, s.control)
    assert run(wd, healthy(10.6, last_navdata_s=10.0)).active == ()
    v = run(wd, healthy(11.05, last_navdata_s=10.0))
    assert v.active == ("navdata_silent",) and v.action is FailsafeAction.HOVER
    v = run(wd, healthy(15.05, last_navdata_s=10.0))
    assert v.action is FailsafeAction.LAND and "navdata_lost" in v.active
