"""The simulated drone's body: flight phases, motion, battery; sans-IO, stepped in virtual time.

Owns: the physics and the flight state machine of the simulated AR.Drone 2.0. ``FlightModel.step(dt,
inputs)`` advances it by ``dt`` seconds; nothing here reads a clock, opens a socket or logs. Must not:
parse AT commands or build navdata (``sim/drone.py`` does that) or know about the daemon.

Theory of operation
-------------------
Frame of reference: the operator stands at the origin; ``x_m`` is lateral (positive = the drone's right
while it faces the operator), ``y_m`` is the axis from the operator to the drone's start position,
``z_m`` is the altitude above the floor. At ``psi_rad = 0`` the drone faces the operator (its front
camera films them), so *forward* (PCMD pitch < 0) moves it toward the operator and shrinks the
distance; *right* (roll > 0) moves it along +x. Yaw > 0 turns clockwise seen from above.

Phases and transitions (the one table of this machine)::

    LANDED    --takeoff bit set (battery ok, no motor fault, not latched)--> TAKEOFF
    TAKEOFF   --spin-up then climb reaches TAKEOFF_ALTITUDE_M-------------> HOVERING
    TAKEOFF   --takeoff bit cleared-------------------------------------> LANDING
    HOVERING  --progressive PCMD (flag bit 0) and link ok----------------> FLYING
    FLYING    --PCMD flag 0, or communication lost-----------------------> HOVERING
    HOVERING/FLYING --takeoff bit cleared, or battery empty--------------> LANDING
    LANDING   --touches the floor---------------------------------------> LANDED
    any       --emergency (REF bit 8 rising edge, motor fault, NaN PCMD)--> EMERGENCY (motors cut, falls)
    EMERGENCY --REF bit 8 rising edge, on the floor, cause gone----------> LANDED

After an emergency the take-off bit must be seen low once before the drone takes off again, so a
client that keeps sending "take off" through an emergency does not relaunch by surprise.

Motion: the commanded tilt (``roll``/``pitch`` × ``euler_angle_max``) sets a target ground speed of
``SPEED_PER_RAD_M_S`` per radian of tilt; the velocity follows it through a first-order lag
(``VELOCITY_TAU_S``), as do the tilt angles (``ANGLE_TAU_S``). ``gaz`` × ``control_vz_max`` and
``yaw`` × ``control_yaw`` set the climb and yaw rates. Hover (flag 0) targets zero ground speed; wind
pushes the drone by its full speed when it is flying progressively and by ``HOVER_WIND_FRACTION``
when it holds position (the real drone's optical-flow hover fights the drift but not perfectly).
Altitude is kept between ``altitude_min`` and ``altitude_max``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from enum import StrEnum

GRAVITY_M_S2 = 9.81
TAKEOFF_ALTITUDE_M = 1.0
TAKEOFF_SPINUP_S = 1.0
TAKEOFF_CLIMB_M_S = 1.0 / 3.0  # spin-up 1 s + climb 3 s: about 1 m in about 4 s, like the real drone
LANDING_DESCENT_M_S = 0.5
SPEED_PER_RAD_M_S = 10.0  # 12° of tilt (0.209 rad) gives about 2 m/s
VELOCITY_TAU_S = 0.5
VERTICAL_TAU_S = 0.2
ANGLE_TAU_S = 0.15
YAW_TAU_S = 0.15
HOVER_WIND_FRACTION = 0.3
CALIB_DURATION_S = 4.0
BATTERY_DRAIN_FLYING_PCT_S = 100.0 / (12 * 60)  # a full battery lasts about 12 minutes of flight
BATTERY_DRAIN_LANDED_PCT_S = 100.0 / (90 * 60)
BATTERY_LOW_PCT = 20.0
BATTERY_EMPTY_PCT = 2.0


class Phase(StrEnum):
    """The simulated drone's flight phase (mapped onto the SDK's control states by ``sim/drone.py``)."""

    LANDED = "landed"
    TAKEOFF = "takeoff"
    HOVERING = "hovering"
    FLYING = "flying"
    LANDING = "landing"
    EMERGENCY = "emergency"


AIRBORNE: frozenset[Phase] = frozenset({Phase.TAKEOFF, Phase.HOVERING, Phase.FLYING, Phase.LANDING})


@dataclass(frozen=True)
class Limits:
    """The drone-side limits, from the CONFIG values (SDK units converted to SI)."""

    euler_angle_max_rad: float = 0.2094
    control_vz_max_m_s: float = 0.7
    control_yaw_rad_s: float = 1.745
    altitude_max_m: float = 3.0
    altitude_min_m: float = 0.05


@dataclass(frozen=True)
class Pcmd:
    """One progressive command; values already clamped to [-1, 1]. ``progressive`` is flag bit 0."""

    progressive: bool = False
    roll: float = 0.0
    pitch: float = 0.0
    gaz: float = 0.0
    yaw: float = 0.0


HOVER = Pcmd()


@dataclass(frozen=True)
class FlightInputs:
    """What the drone's firmware hands the body for one step.

    ``takeoff`` is REF bit 9 (a level), ``emergency`` REF bit 8 (a level; the model reacts to its rising
    edge), ``com_lost`` the firmware's 2 s communication watchdog verdict, ``wind_m_s`` the wind's
    (x, y) velocity in the room frame, ``motor_fault`` a motor problem being active.
    """

    takeoff: bool = False
    emergency: bool = False
    pcmd: Pcmd = HOVER
    com_lost: bool = False
    wind_m_s: tuple[float, float] = (0.0, 0.0)
    motor_fault: bool = False
    limits: Limits = field(default_factory=Limits)


@dataclass(frozen=True)
class FlightState:
    """A snapshot of the body. Angles in radians, positions in metres, speeds in m/s."""

    phase: Phase
    x_m: float
    y_m: float
    z_m: float
    vx_m_s: float
    vy_m_s: float
    vz_m_s: float
    theta_rad: float
    phi_rad: float
    psi_rad: float
    battery_pct: float
    phase_time_s: float
    emergency_cause: str | None
    takeoff_latched: bool
    calibrating: bool

    @property
    def airborne(self) -> bool:
        return self.phase in AIRBORNE

    @property
    def body_velocity_m_s(self) -> tuple[float, float]:
        """(forward, right) speed in the drone's own frame."""
        fx, fy = math.sin(self.psi_rad), -math.cos(self.psi_rad)
        rx, ry = math.cos(self.psi_rad), math.sin(self.psi_rad)
        return (self.vx_m_s * fx + self.vy_m_s * fy, self.vx_m_s * rx + self.vy_m_s * ry)


def _lag(current: float, target: float, tau_s: float, dt: float) -> float:
    if tau_s <= 0:
        return target
    return current + (target - current) * (1.0 - math.exp(-dt / tau_s))


def _clamp(v: float, lo: float, hi: float) -> float:
    return lo if v < lo else hi if v > hi else v


def _wrap(angle: float) -> float:
    return (angle + math.pi) % (2 * math.pi) - math.pi


class FlightModel:
    """The body of the simulated drone. Not thread-safe; one owner steps it.

    ``step(dt, inputs)`` returns the list of phase transitions it made as ``(old, new, reason)``
    so the caller can log them.
    """

    def __init__(self, *, start_distance_m: float = 2.0, battery_pct: float = 100.0) -> None:
        self._start_distance_m = start_distance_m
        self._state = FlightState(
            phase=Phase.LANDED,
            x_m=0.0,
            y_m=start_distance_m,
            z_m=0.0,
            vx_m_s=0.0,
            vy_m_s=0.0,
            vz_m_s=0.0,
            theta_rad=0.0,
            phi_rad=0.0,
            psi_rad=0.0,
            battery_pct=_clamp(battery_pct, 0.0, 100.0),
            phase_time_s=0.0,
            emergency_cause=None,
            takeoff_latched=False,
            calibrating=False,
        )
        self._last_emergency_level = False
        self._calib_left_s = 0.0

    @property
    def state(self) -> FlightState:
        return self._state

    # ---- discrete actions from the firmware -------------------------------------------------------

    def set_battery(self, pct: float) -> None:
        """Force the battery level (a fault); draining continues from there."""
        self._state = replace(self._state, battery_pct=_clamp(pct, 0.0, 100.0))

    def emergency(self, cause: str) -> list[tuple[Phase, Phase, str]]:
        """Cut the motors now; the drone falls."""
        return self._to(Phase.EMERGENCY, cause, emergency_cause=cause)

    def start_calibration(self) -> bool:
        """AT*CALIB: the drone turns 360° in flight. Refused (False) on the ground."""
        if self._state.phase not in (Phase.HOVERING, Phase.FLYING):
            return False
        self._calib_left_s = CALIB_DURATION_S
        self._state = replace(self._state, calibrating=True)
        return True

    def reboot(self) -> list[tuple[Phase, Phase, str]]:
        """Power cycle: whatever was flying is on the floor, motors off, no emergency."""
        s = self._state
        changes: list[tuple[Phase, Phase, str]] = []
        if s.phase is not Phase.LANDED:
            changes.append((s.phase, Phase.LANDED, "reboot"))
        self._state = replace(
            s,
            phase=Phase.LANDED,
            z_m=0.0,
            vx_m_s=0.0,
            vy_m_s=0.0,
            vz_m_s=0.0,
            theta_rad=0.0,
            phi_rad=0.0,
            phase_time_s=0.0,
            emergency_cause=None,
            takeoff_latched=True,
            calibrating=False,
        )
        self._calib_left_s = 0.0
        return changes

    def move_operator(self, distance_m: float) -> None:
        """The operator walks along the line to the drone until they stand ``distance_m`` away."""
        s = self._state
        horizontal = math.hypot(s.x_m, s.y_m)
        if horizontal < 1e-6:
            self._state = replace(s, y_m=distance_m)
            return
        k = distance_m / horizontal
        self._state = replace(s, x_m=s.x_m * k, y_m=s.y_m * k)

    def operator_in_front(self, distance_m: float | None = None) -> None:
        """The operator walks round to stand on the camera's axis, ``distance_m`` away (default: as
        far as they stand now); the drone stays where it is and keeps its heading."""
        s = self._state
        d = self.operator_distance_m() if distance_m is None else distance_m
        d = max(d, 0.3)
        fx, fy = math.sin(s.psi_rad), -math.cos(s.psi_rad)
        # The operator stays at the origin: the drone's position is what moves in this frame.
        self._state = replace(s, x_m=-fx * d, y_m=-fy * d)

    def operator_steps_aside(self, lateral_m: float) -> None:
        """The operator takes a step of ``lateral_m`` across the drone's view (positive = to the
        drone's right); the drone itself stays where it is, so the operator's bearing changes."""
        s = self._state
        rx, ry = math.cos(s.psi_rad), math.sin(s.psi_rad)
        self._state = replace(s, x_m=s.x_m - lateral_m * rx, y_m=s.y_m - lateral_m * ry)

    def _to(self, phase: Phase, reason: str, **changes: object) -> list[tuple[Phase, Phase, str]]:
        old = self._state.phase
        if old is phase:
            return []
        self._state = replace(self._state, phase=phase, phase_time_s=0.0, **changes)  # type: ignore[arg-type]
        if phase is Phase.EMERGENCY:
            self._calib_left_s = 0.0
            self._state = replace(self._state, calibrating=False)
        return [(old, phase, reason)]

    # ---- the fixed step ---------------------------------------------------------------------------

    def step(self, dt: float, inputs: FlightInputs) -> list[tuple[Phase, Phase, str]]:
        """Advance by ``dt`` seconds (a small fixed step, e.g. 1/200 s) under ``inputs``."""
        if dt <= 0:
            return []
        changes = self._transitions(inputs)
        self._integrate(dt, inputs)
        changes += self._after_motion()
        self._drain(dt)
        return changes

    def _transitions(self, inputs: FlightInputs) -> list[tuple[Phase, Phase, str]]:
        s = self._state
        changes: list[tuple[Phase, Phase, str]] = []
        rising_emergency = inputs.emergency and not self._last_emergency_level
        self._last_emergency_level = inputs.emergency
        if not inputs.takeoff and s.takeoff_latched:
            self._state = s = replace(s, takeoff_latched=False)

        if s.phase is Phase.EMERGENCY:
            if rising_emergency and s.z_m <= 0.0 and not inputs.motor_fault:
                changes += self._to(
                    Phase.LANDED, "emergency_reset", emergency_cause=None, takeoff_latched=True
                )
            return changes
        if inputs.motor_fault:
            return self._to(Phase.EMERGENCY, "motor_fault", emergency_cause="motor_fault")
        if rising_emergency:
            return self._to(Phase.EMERGENCY, "user_emergency", emergency_cause="user")

        battery_empty = s.battery_pct <= BATTERY_EMPTY_PCT
        if s.phase is Phase.LANDED:
            if inputs.takeoff and not s.takeoff_latched and not battery_empty:
                changes += self._to(Phase.TAKEOFF, "takeoff_requested")
        elif s.phase is Phase.TAKEOFF:
            if not inputs.takeoff:
                changes += self._to(Phase.LANDING, "land_requested")
            elif battery_empty:
                changes += self._to(Phase.LANDING, "battery_empty")
        elif s.phase in (Phase.HOVERING, Phase.FLYING):
            if not inputs.takeoff:
                changes += self._to(Phase.LANDING, "land_requested")
            elif battery_empty:
                changes += self._to(Phase.LANDING, "battery_empty")
            elif inputs.pcmd.progressive and not inputs.com_lost and not s.calibrating:
                changes += self._to(Phase.FLYING, "progressive_command")
            else:
                reason = "com_lost" if inputs.com_lost else "hover_command"
                changes += self._to(Phase.HOVERING, reason)
        elif s.phase is Phase.LANDING and inputs.takeoff and not battery_empty and s.z_m > 0.0:
            # The take-off bit set again while landing: the drone climbs back to hover.
            changes += self._to(Phase.HOVERING, "takeoff_requested")
        return changes

    def _integrate(self, dt: float, inputs: FlightInputs) -> None:
        s = self._state
        lim = inputs.limits
        phase_time = s.phase_time_s + dt
        theta_t = phi_t = 0.0
        yaw_rate_t = 0.0
        vz_t = 0.0
        fwd_t = right_t = 0.0
        wind_k = 0.0
        vx, vy, vz = s.vx_m_s, s.vy_m_s, s.vz_m_s
        z = s.z_m

        if s.phase is Phase.EMERGENCY:
            # Motors cut: free fall, no horizontal control, stops dead on the floor.
            if z > 0.0:
                vz -= GRAVITY_M_S2 * dt
                z = z + vz * dt
                vx = _lag(vx, 0.0, 2.0, dt)
                vy = _lag(vy, 0.0, 2.0, dt)
            if z <= 0.0:
                z, vx, vy, vz = 0.0, 0.0, 0.0, 0.0
            self._state = replace(
                s,
                x_m=s.x_m + vx * dt,
                y_m=s.y_m + vy * dt,
                z_m=z,
                vx_m_s=vx,
                vy_m_s=vy,
                vz_m_s=vz,
                theta_rad=_lag(s.theta_rad, 0.0, ANGLE_TAU_S, dt),
                phi_rad=_lag(s.phi_rad, 0.0, ANGLE_TAU_S, dt),
                phase_time_s=phase_time,
            )
            return

        if s.phase is Phase.LANDED:
            self._state = replace(
                s,
                vx_m_s=0.0,
                vy_m_s=0.0,
                vz_m_s=0.0,
                theta_rad=0.0,
                phi_rad=0.0,
                z_m=0.0,
                phase_time_s=phase_time,
            )
            return

        if s.phase is Phase.TAKEOFF:
            vz_t = 0.0 if phase_time < TAKEOFF_SPINUP_S else TAKEOFF_CLIMB_M_S
            wind_k = 0.0 if z <= 0.0 else HOVER_WIND_FRACTION
        elif s.phase is Phase.LANDING:
            vz_t = -LANDING_DESCENT_M_S
            wind_k = HOVER_WIND_FRACTION
        elif s.phase is Phase.FLYING:
            p = inputs.pcmd
            theta_t = p.pitch * lim.euler_angle_max_rad
            phi_t = p.roll * lim.euler_angle_max_rad
            vz_t = p.gaz * lim.control_vz_max_m_s
            yaw_rate_t = p.yaw * lim.control_yaw_rad_s
            wind_k = 1.0
        else:  # HOVERING
            wind_k = HOVER_WIND_FRACTION

        if self._calib_left_s > 0.0:
            yaw_rate_t = 2 * math.pi / CALIB_DURATION_S
            self._calib_left_s -= dt

        theta = _lag(s.theta_rad, theta_t, ANGLE_TAU_S, dt)
        phi = _lag(s.phi_rad, phi_t, ANGLE_TAU_S, dt)
        if s.phase is Phase.FLYING:
            # The ground speed follows the tilt the drone actually has, not the one asked for.
            fwd_t = -theta * SPEED_PER_RAD_M_S
            right_t = phi * SPEED_PER_RAD_M_S
        fx, fy = math.sin(s.psi_rad), -math.cos(s.psi_rad)
        rx, ry = math.cos(s.psi_rad), math.sin(s.psi_rad)
        tx = fwd_t * fx + right_t * rx + wind_k * inputs.wind_m_s[0]
        ty = fwd_t * fy + right_t * ry + wind_k * inputs.wind_m_s[1]
        vx = _lag(vx, tx, VELOCITY_TAU_S, dt)
        vy = _lag(vy, ty, VELOCITY_TAU_S, dt)
        vz = _lag(vz, vz_t, VERTICAL_TAU_S, dt)
        if s.phase is Phase.LANDING:
            vz = min(vz, -0.05)  # a landing always makes progress
        z = z + vz * dt
        if s.phase in (Phase.HOVERING, Phase.FLYING):
            if z > lim.altitude_max_m:
                z, vz = lim.altitude_max_m, min(vz, 0.0)
            if z < lim.altitude_min_m:
                z, vz = lim.altitude_min_m, max(vz, 0.0)
        z = max(z, 0.0)
        psi = _wrap(s.psi_rad + yaw_rate_t * dt) if s.z_m > 0.0 else s.psi_rad
        self._state = replace(
            s,
            x_m=s.x_m + (vx * dt if z > 0.0 else 0.0),
            y_m=s.y_m + (vy * dt if z > 0.0 else 0.0),
            z_m=z,
            vx_m_s=vx if z > 0.0 else 0.0,
            vy_m_s=vy if z > 0.0 else 0.0,
            vz_m_s=vz,
            theta_rad=theta,
            phi_rad=phi,
            psi_rad=psi,
            phase_time_s=phase_time,
            calibrating=self._calib_left_s > 0.0,
        )

    def _after_motion(self) -> list[tuple[Phase, Phase, str]]:
        s = self._state
        if s.phase is Phase.TAKEOFF and s.z_m >= TAKEOFF_ALTITUDE_M:
            return self._to(Phase.HOVERING, "takeoff_complete")
        if s.phase is Phase.LANDING and s.z_m <= 0.0:
            self._state = replace(s, vz_m_s=0.0, vx_m_s=0.0, vy_m_s=0.0, theta_rad=0.0, phi_rad=0.0)
            return self._to(Phase.LANDED, "touchdown")
        return []

    def _drain(self, dt: float) -> None:
        s = self._state
        rate = BATTERY_DRAIN_FLYING_PCT_S if s.phase in AIRBORNE else BATTERY_DRAIN_LANDED_PCT_S
        if s.battery_pct > 0.0:
            self._state = replace(s, battery_pct=max(0.0, s.battery_pct - rate * dt))

    # ---- derived quantities -----------------------------------------------------------------------

    def operator_distance_m(self) -> float:
        """Horizontal distance from the drone's camera to the operator (at the origin)."""
        return math.hypot(self._state.x_m, self._state.y_m)

    def operator_bearing_rad(self) -> float:
        """Angle from the camera axis to the operator (at the origin): 0 dead ahead, > 0 to the right."""
        s = self._state
        fx, fy = math.sin(s.psi_rad), -math.cos(s.psi_rad)
        rx, ry = math.cos(s.psi_rad), math.sin(s.psi_rad)
        ox, oy = -s.x_m, -s.y_m
        if math.hypot(ox, oy) < 1e-9:
            return 0.0
        return math.atan2(ox * rx + oy * ry, ox * fx + oy * fy)
