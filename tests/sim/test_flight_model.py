"""FlightModel physics and phases in virtual time (no sleeping, no sockets)."""

from __future__ import annotations

import itertools
import math

import pytest

from gesture_daemon.sim.flight_model import (
    BATTERY_LOW_PCT,
    VELOCITY_TAU_S,
    FlightInputs,
    FlightModel,
    Limits,
    Pcmd,
    Phase,
)

DT = 1 / 200


def run(model: FlightModel, seconds: float, inputs: FlightInputs) -> list[tuple[Phase, Phase, str]]:
    changes = []
    for _ in range(round(seconds / DT)):
        changes += model.step(DT, inputs)
    return changes


def airborne(distance_m: float = 2.0) -> FlightModel:
    m = FlightModel(start_distance_m=distance_m)
    run(m, 5.0, FlightInputs(takeoff=True))
    assert m.state.phase is Phase.HOVERING
    return m


def test_takeoff_climbs_to_about_one_metre_in_about_four_seconds() -> None:
    m = FlightModel()
    assert m.state.phase is Phase.LANDED
    t = 0.0
    m.step(DT, FlightInputs(takeoff=True))
    assert m.state.phase is Phase.TAKEOFF
    while m.state.phase is Phase.TAKEOFF:
        m.step(DT, FlightInputs(takeoff=True))
        t += DT
        assert t < 10
    assert m.state.phase is Phase.HOVERING
    assert 3.5 <= t <= 4.6
    assert 0.95 <= m.state.z_m <= 1.1


def test_landed_without_takeoff_bit_stays_put() -> None:
    m = FlightModel()
    run(m, 2.0, FlightInputs(takeoff=False, pcmd=Pcmd(True, 0.5, -0.5, 1.0, 0.5)))
    s = m.state
    assert s.phase is Phase.LANDED and s.z_m == 0.0 and (s.x_m, s.y_m) == (0.0, 2.0)


def test_landing_goes_back_to_the_floor() -> None:
    m = airborne()
    changes = run(m, 4.0, FlightInputs(takeoff=False))
    assert [c[1] for c in changes] == [Phase.LANDING, Phase.LANDED]
    assert m.state.z_m == 0.0 and m.state.vz_m_s == 0.0


def test_forward_is_toward_the_operator_and_left_is_minus_x() -> None:
    m = airborne(2.0)
    run(m, 1.0, FlightInputs(takeoff=True, pcmd=Pcmd(True, 0.0, -0.5, 0.0, 0.0)))
    assert m.state.phase is Phase.FLYING
    assert m.operator_distance_m() < 1.8
    assert m.state.theta_rad < 0  # nose down
    fwd, right = m.state.body_velocity_m_s
    assert fwd > 0.3 and abs(right) < 1e-6
    m2 = airborne(2.0)
    run(m2, 1.0, FlightInputs(takeoff=True, pcmd=Pcmd(True, -0.5, 0.0, 0.0, 0.0)))
    assert m2.state.x_m < -0.2 and m2.state.phi_rad < 0
    m3 = airborne(2.0)
    run(m3, 1.0, FlightInputs(takeoff=True, pcmd=Pcmd(True, 0.0, 0.5, 0.0, 0.0)))
    assert m3.operator_distance_m() > 2.2  # backing away


def test_velocity_follows_a_first_order_lag() -> None:
    m = airborne()
    lim = Limits()
    cmd = FlightInputs(takeoff=True, pcmd=Pcmd(True, 0.0, -1.0, 0.0, 0.0), limits=lim)
    run(m, 20.0, cmd)
    steady = m.state.body_velocity_m_s[0]
    m = airborne()
    run(m, VELOCITY_TAU_S, cmd)
    early = m.state.body_velocity_m_s[0]
    # The angle lags too, so after one tau the speed is below 63 % but well on its way.
    assert 0.35 * steady < early < 0.63 * steady


def test_tilt_limit_bounds_the_speed() -> None:
    speeds = []
    for angle in (0.1, 0.3):
        m = airborne()
        run(
            m,
            10.0,
            FlightInputs(
                takeoff=True, pcmd=Pcmd(True, 0.0, -1.0, 0.0, 0.0), limits=Limits(euler_angle_max_rad=angle)
            ),
        )
        speeds.append(m.state.body_velocity_m_s[0])
        assert m.state.theta_rad == pytest.approx(-angle, rel=1e-3)
    assert speeds[1] == pytest.approx(3 * speeds[0], rel=1e-3)


def test_climb_rate_and_altitude_limits() -> None:
    m = airborne()
    lim = Limits(control_vz_max_m_s=0.4, altitude_max_m=2.0)
    run(m, 1.5, FlightInputs(takeoff=True, pcmd=Pcmd(True, 0.0, 0.0, 1.0, 0.0), limits=lim))
    assert m.state.vz_m_s == pytest.approx(0.4, abs=0.02)
    run(m, 10.0, FlightInputs(takeoff=True, pcmd=Pcmd(True, 0.0, 0.0, 1.0, 0.0), limits=lim))
    assert m.state.z_m == pytest.approx(2.0)
    run(m, 20.0, FlightInputs(takeoff=True, pcmd=Pcmd(True, 0.0, 0.0, -1.0, 0.0), limits=lim))
    assert m.state.z_m == pytest.approx(lim.altitude_min_m)
    assert m.state.phase is Phase.FLYING


def test_yaw_rate_and_direction() -> None:
    m = airborne()
    run(
        m,
        1.0,
        FlightInputs(takeoff=True, pcmd=Pcmd(True, 0.0, 0.0, 0.0, 0.5), limits=Limits(control_yaw_rad_s=1.0)),
    )
    assert 0.35 < m.state.psi_rad < 0.5  # clockwise, about 0.5 rad/s after the lag
    assert m.operator_bearing_rad() < 0  # turned right: the operator is now to the left


def test_heading_follows_yaw_and_roll_moves_along_the_new_right() -> None:
    m = airborne()
    lim = Limits(control_yaw_rad_s=1.0)
    run(m, 1.0, FlightInputs(takeoff=True, pcmd=Pcmd(True, 0.0, 0.0, 0.0, 0.5), limits=lim))
    psi = m.state.psi_rad
    x0, y0 = m.state.x_m, m.state.y_m
    run(m, 2.0, FlightInputs(takeoff=True, pcmd=Pcmd(True, 0.3, 0.0, 0.0, 0.0), limits=lim))
    dx, dy = m.state.x_m - x0, m.state.y_m - y0
    assert m.state.psi_rad == pytest.approx(psi, abs=0.01)  # no yaw asked: the heading stays
    assert math.atan2(dy, dx) == pytest.approx(psi, abs=0.05)  # along (cos psi, sin psi): its right


def test_operator_stepping_aside_changes_the_bearing_not_the_drone() -> None:
    m = airborne()
    z = m.state.z_m
    m.operator_steps_aside(0.5)
    assert math.degrees(m.operator_bearing_rad()) == pytest.approx(
        math.degrees(math.atan2(0.5, 2.0)), abs=0.5
    )
    assert m.state.z_m == z
    m.operator_steps_aside(-1.0)
    assert m.operator_bearing_rad() < 0


def test_hover_flag_zero_brakes_to_a_standstill() -> None:
    m = airborne()
    run(m, 2.0, FlightInputs(takeoff=True, pcmd=Pcmd(True, 0.0, -1.0, 0.0, 0.0)))
    assert m.state.body_velocity_m_s[0] > 1.0
    changes = run(m, 5.0, FlightInputs(takeoff=True, pcmd=Pcmd()))
    assert (Phase.FLYING, Phase.HOVERING, "hover_command") in changes
    assert math.hypot(m.state.vx_m_s, m.state.vy_m_s) < 0.01


def test_com_lost_forces_hover_even_with_a_progressive_command() -> None:
    m = airborne()
    changes = run(m, 1.0, FlightInputs(takeoff=True, com_lost=True, pcmd=Pcmd(True, 0.0, -1.0, 0.0, 0.0)))
    assert changes == [] and m.state.phase is Phase.HOVERING


def test_wind_drifts_a_hovering_drone_less_than_a_flying_one() -> None:
    hover = airborne()
    run(hover, 3.0, FlightInputs(takeoff=True, wind_m_s=(1.0, 0.0)))
    fly = airborne()
    run(fly, 3.0, FlightInputs(takeoff=True, wind_m_s=(1.0, 0.0), pcmd=Pcmd(True, 0.0, 0.0, 0.0, 0.0)))
    assert 0.2 < hover.state.x_m < fly.state.x_m
    assert hover.state.vx_m_s > 0.2


def test_emergency_cuts_the_motors_and_the_drone_falls() -> None:
    m = airborne()
    z0 = m.state.z_m
    changes = run(m, 0.2, FlightInputs(takeoff=True, emergency=True))
    assert changes[0][1:] == (Phase.EMERGENCY, "user_emergency")
    assert m.state.vz_m_s < -1.5  # free fall: about -g * 0.2 s
    assert m.state.z_m < z0 - 0.15
    run(m, 1.0, FlightInputs(takeoff=True, emergency=True))
    assert m.state.z_m == 0.0 and m.state.phase is Phase.EMERGENCY
    # Holding the bit does nothing; a new rising edge resets (on the floor).
    run(m, 0.5, FlightInputs(takeoff=True, emergency=False))
    changes = run(m, 0.1, FlightInputs(takeoff=True, emergency=True))
    assert changes == [(Phase.EMERGENCY, Phase.LANDED, "emergency_reset")]
    # The take-off bit still held through the emergency does not relaunch until released once.
    run(m, 1.0, FlightInputs(takeoff=True))
    assert m.state.phase is Phase.LANDED
    run(m, 0.1, FlightInputs(takeoff=False))
    run(m, 0.1, FlightInputs(takeoff=True))
    assert m.state.phase is Phase.TAKEOFF


def test_motor_fault_is_an_emergency_that_cannot_be_reset_while_active() -> None:
    m = airborne()
    run(m, 2.0, FlightInputs(takeoff=True, motor_fault=True))
    assert m.state.phase is Phase.EMERGENCY and m.state.emergency_cause == "motor_fault" and m.state.z_m == 0
    run(m, 0.1, FlightInputs(emergency=True, motor_fault=True))
    assert m.state.phase is Phase.EMERGENCY
    run(m, 0.1, FlightInputs(emergency=False))
    run(m, 0.1, FlightInputs(emergency=True))
    assert m.state.phase is Phase.LANDED


def test_battery_drains_faster_in_flight_and_an_empty_one_lands() -> None:
    landed = FlightModel()
    run(landed, 60.0, FlightInputs())
    flying = airborne()
    b0 = flying.state.battery_pct
    run(flying, 60.0, FlightInputs(takeoff=True))
    assert 100 - landed.state.battery_pct < b0 - flying.state.battery_pct
    flying.set_battery(BATTERY_LOW_PCT - 1)
    assert flying.state.battery_pct < BATTERY_LOW_PCT
    flying.set_battery(1.0)
    changes = run(flying, 5.0, FlightInputs(takeoff=True))
    assert (Phase.HOVERING, Phase.LANDING, "battery_empty") in changes
    assert flying.state.phase is Phase.LANDED
    run(flying, 1.0, FlightInputs(takeoff=True))
    assert flying.state.phase is Phase.LANDED  # refuses to take off on an empty battery


def test_calibration_turns_a_full_circle_in_flight_only() -> None:
    m = FlightModel()
    assert not m.start_calibration()
    m = airborne()
    assert m.start_calibration()
    psi = []
    for _ in range(round(5.0 / DT)):
        m.step(DT, FlightInputs(takeoff=True))
        psi.append(m.state.psi_rad)
    unwrapped = sum(((b - a + math.pi) % (2 * math.pi)) - math.pi for a, b in itertools.pairwise(psi))
    assert unwrapped == pytest.approx(2 * math.pi, abs=0.3)
    assert not m.state.calibrating


def test_operator_walking_changes_the_distance_along_the_line() -> None:
    m = airborne(2.0)
    m.move_operator(1.2)
    assert m.operator_distance_m() == pytest.approx(1.2)
    assert m.operator_bearing_rad() == pytest.approx(0.0, abs=1e-9)


def test_the_operator_walks_round_in_front_of_a_drone_that_turned_away() -> None:
    m = airborne(2.0)
    run(m, 3.0, FlightInputs(takeoff=True, pcmd=Pcmd(progressive=True, yaw=1.0)))
    assert abs(m.operator_bearing_rad()) > math.radians(60)  # turned well away from the operator
    heading, height = m.state.psi_rad, m.state.z_m
    m.operator_in_front(1.5)
    assert m.operator_distance_m() == pytest.approx(1.5)
    assert m.operator_bearing_rad() == pytest.approx(0.0, abs=1e-9)
    assert (m.state.psi_rad, m.state.z_m) == (heading, height)  # the drone keeps its heading and height
    m.operator_in_front()  # no distance: where they stand
    assert m.operator_distance_m() == pytest.approx(1.5)


def test_reboot_puts_the_drone_on_the_floor() -> None:
    m = airborne()
    changes = m.reboot()
    assert changes == [(Phase.HOVERING, Phase.LANDED, "reboot")]
    assert m.state.z_m == 0.0
    run(m, 0.5, FlightInputs(takeoff=True))
    assert m.state.phase is Phase.LANDED  # take-off bit must be released after a reboot
