"""Tello state lines and replies as the drone status the pilot and the watchdog use."""

from __future__ import annotations

from dataclasses import replace

from gesture_daemon.control.events import (
    CTRL_DEFAULT,
    CTRL_FLYING,
    CTRL_HOVERING,
    CTRL_LANDED,
    CTRL_TRANS_LANDING,
    CTRL_TRANS_TAKEOFF,
)
from gesture_daemon.link.tello_status import (
    LANDED_LINES,
    SETTLED_LINES,
    STEADY_LINES,
    TelloPhase,
    TelloStatusTracker,
)
from gesture_daemon.tello.state import parse_state

GROUND = parse_state(
    b"mid:-1;x:0;y:0;z:0;mpry:0,0,0;pitch:0;roll:0;yaw:0;vgx:0;vgy:0;vgz:0;templ:44;temph:47;"
    b"tof:10;h:0;bat:87;baro:17.84;time:0;agx:10.00;agy:-98.00;agz:-988.00;\r\n"
)
UP = replace(GROUND, tof=110, h=100)


def test_found_landed_then_a_full_flight() -> None:
    t = TelloStatusTracker()
    status, change = t.status(GROUND)
    assert change == (None, TelloPhase.LANDED)
    assert status.landed and status.ctrl_state == CTRL_LANDED and status.battery_pct == 87
    assert status.altitude_m == 0.0
    assert t.sent("takeoff") == (TelloPhase.LANDED, TelloPhase.TAKING_OFF)
    status, _ = t.status(GROUND)
    assert status.ctrl_state == CTRL_TRANS_TAKEOFF and status.flying
    assert t.answered("takeoff", True) == (TelloPhase.TAKING_OFF, TelloPhase.FLYING)
    status, _ = t.status(UP)
    assert status.airborne and status.ctrl_state == CTRL_HOVERING and status.altitude_m == 1.0
    t.moving = True
    assert t.status(UP)[0].ctrl_state == CTRL_FLYING
    t.sent("land")
    assert t.status(UP)[0].ctrl_state == CTRL_TRANS_LANDING
    assert t.answered("land", True) is None  # the last line says 100 cm: not proof
    assert t.status(GROUND)[0].ctrl_state == CTRL_TRANS_LANDING
    assert t.answered("land", True) == (TelloPhase.LANDING, TelloPhase.LANDED)
    assert t.status(GROUND)[0].landed


def test_failed_takeoff_on_the_ground_is_landed() -> None:
    t = TelloStatusTracker()
    t.status(GROUND)
    t.sent("takeoff")
    assert t.answered("takeoff", False) == (TelloPhase.TAKING_OFF, TelloPhase.LANDED)


def test_timed_out_takeoff_in_the_air_is_flying() -> None:
    t = TelloStatusTracker()
    t.status(GROUND)
    t.sent("takeoff")
    t.status(replace(UP, h=95))
    assert t.answered("takeoff", False) == (TelloPhase.TAKING_OFF, TelloPhase.FLYING)


def test_landing_by_itself_is_noticed() -> None:
    """The 15 s rule or a flat battery: the drone is down without our land."""
    t = TelloStatusTracker()
    t.status(UP)
    assert t.phase is TelloPhase.FLYING  # found flying
    for _ in range(LANDED_LINES - 1):
        assert t.status(GROUND)[1] is None
    assert t.status(GROUND)[1] == (TelloPhase.FLYING, TelloPhase.LANDED)


def test_altitude_from_h_when_tof_is_out_of_range() -> None:
    t = TelloStatusTracker()
    status, _ = t.status(replace(UP, tof=6553, h=420))
    assert status.altitude_m == 4.2


def test_emergency_is_not_landed_until_down() -> None:
    t = TelloStatusTracker()
    t.status(UP)
    t.sent("emergency")
    status, _ = t.status(UP)
    assert status.emergency and not status.landed and status.ctrl_state == CTRL_DEFAULT
    for _ in range(LANDED_LINES):
        status, _ = t.status(GROUND)
    assert status.landed and not status.emergency


def test_high_temperature_is_a_drone_fault() -> None:
    t = TelloStatusTracker()
    assert not t.status(UP)[0].software_fault
    assert t.status(replace(UP, temph=86))[0].software_fault


def test_h_at_zero_with_tof_up_is_not_landed() -> None:
    """Below the take-off point (a table or hand launch): ``h`` alone is no landing."""
    t = TelloStatusTracker()
    t.status(UP)
    for _ in range(3 * LANDED_LINES):
        assert t.status(replace(UP, h=-2, tof=60))[1] is None
    assert t.phase is TelloPhase.FLYING


def test_up_again_after_landed_is_flying() -> None:
    t = TelloStatusTracker()
    t.status(GROUND)
    assert t.status(UP)[1] is None  # one line is not enough
    t.status(UP)
    assert t.status(UP)[1] == (TelloPhase.LANDED, TelloPhase.FLYING)


def test_steady_lines_end_a_take_off_without_its_reply() -> None:
    t = TelloStatusTracker()
    t.status(GROUND)
    t.sent("takeoff")
    for _ in range(5):
        assert t.status(replace(UP, h=50, vgz=-5))[1] is None  # still climbing
    for _ in range(STEADY_LINES - 1):
        assert t.status(UP)[1] is None
    assert t.status(UP)[1] == (TelloPhase.TAKING_OFF, TelloPhase.FLYING)


def test_ground_lines_during_take_off_are_not_landed() -> None:
    t = TelloStatusTracker()
    t.status(GROUND)
    t.sent("takeoff")
    for _ in range(3 * LANDED_LINES):
        assert t.status(GROUND)[1] is None
    assert t.phase is TelloPhase.TAKING_OFF


def test_land_during_a_takeoff_still_on_the_floor_needs_settled_lines() -> None:
    """Motors spinning up on the floor: the land may be ignored and the drone lift any moment."""
    t = TelloStatusTracker()
    t.status(GROUND)
    t.sent("takeoff")
    t.sent("land")
    for _ in range(SETTLED_LINES - 1):
        assert t.status(GROUND)[1] is None
    assert t.status(GROUND)[1] == (TelloPhase.LANDING, TelloPhase.LANDED)
