"""Keeping the operator in view: the yaw law, the left/right orbit and the search turn; sans-IO.

Owns: turning the operator's bearing (degrees from the camera's axis, positive to the drone's right)
into a PCMD yaw that brings it to zero, with smoothing, a dead band, a rate limit and an
acceleration limit (``YawLaw``); the pitch that holds the distance during a left/right orbit
(``orbit_pitch``); the PCMD yaw of the lost-operator search turn (``search_yaw``). Must not: decide
when any of these applies (``control.pilot`` and ``control.watchdog`` do), read a clock (time is
passed in) or touch sockets.

Theory of operation
-------------------
Each tick the pilot hands ``YawLaw.update(now, bearing_deg)`` the debouncer's bearing estimate (the
median of the steady gesture's recent results), or ``None`` when the operator is not seen or yawing
is not allowed (a failsafe, not flying). ``None`` stops the turn at once and forgets the smoothing:
in doubt, hover. A bearing is smoothed by a first-order lag (``yaw_smoothing_s``); the drone starts
turning when the smoothed bearing leaves the dead band (``yaw_dead_band_deg``) and keeps turning
until it is back within half of it (hysteresis, so the drone does not flick between hover and a
turn); the asked rate is ``yaw_gain_deg_s_per_deg`` times the bearing, at most
``yaw_rate_max_deg_s``, and it grows by at most ``yaw_accel_max_deg_s2`` per second (slowing down
is never limited). Sign: a positive bearing (operator to the drone's right) gives a positive
(clockwise) yaw, which turns the camera toward them.

PCMD yaw is a fraction of the drone's ``control:control_yaw`` (``drone.control_yaw_rad_s``), so a
rate in deg/s becomes ``rate / degrees(control_yaw_rad_s)``, clamped to [-1, 1].
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from gesture_daemon.config import Settings

TURN_STOP_FRACTION = 0.5
"""A turn, once started, goes on until the bearing is within this fraction of the dead band."""


@dataclass(frozen=True)
class YawParams:
    """The yaw law's settings (``control.yaw_*``) and the drone's full-scale yaw rate."""

    enabled: bool = True
    dead_band_deg: float = 6.0
    gain_deg_s_per_deg: float = 2.0
    rate_max_deg_s: float = 40.0
    accel_max_deg_s2: float = 120.0
    smoothing_s: float = 0.15
    bearing_max_age_s: float = 0.3
    full_scale_deg_s: float = math.degrees(1.745)

    @classmethod
    def from_settings(cls, settings: Settings) -> YawParams:
        c = settings.control
        return cls(
            enabled=c.yaw_enabled,
            dead_band_deg=c.yaw_dead_band_deg,
            gain_deg_s_per_deg=c.yaw_gain_deg_s_per_deg,
            rate_max_deg_s=c.yaw_rate_max_deg_s,
            accel_max_deg_s2=c.yaw_accel_max_deg_s2,
            smoothing_s=c.yaw_smoothing_s,
            bearing_max_age_s=c.yaw_bearing_max_age_s,
            full_scale_deg_s=math.degrees(settings.drone.control_yaw_rad_s),
        )


def rate_to_pcmd(rate_deg_s: float, full_scale_deg_s: float) -> float:
    """A yaw rate in deg/s as a PCMD yaw value in [-1, 1]."""
    if full_scale_deg_s <= 0 or not math.isfinite(rate_deg_s):
        return 0.0
    return max(-1.0, min(1.0, rate_deg_s / full_scale_deg_s))


class YawLaw:
    """Bearing in, PCMD yaw out. One instance per pilot; ``update`` once per tick."""

    def __init__(self, params: YawParams) -> None:
        self.params = params
        self._smoothed_deg: float | None = None
        self._rate_deg_s = 0.0
        self._turning = False
        self._last_s: float | None = None

    def configure(self, params: YawParams) -> None:
        """New settings (SIGHUP); the current turn carries on under them."""
        self.params = params

    @property
    def rate_deg_s(self) -> float:
        """The yaw rate asked on the last update, in deg/s."""
        return self._rate_deg_s

    @property
    def smoothed_bearing_deg(self) -> float | None:
        """The smoothed bearing, or None while nothing is steered on."""
        return self._smoothed_deg

    @property
    def turning(self) -> bool:
        """The law is turning the drone (the bearing left the dead band and is not back yet)."""
        return self._turning

    def reset(self) -> None:
        """Stop turning now and forget the smoothed bearing."""
        self._smoothed_deg = None
        self._rate_deg_s = 0.0
        self._turning = False
        self._last_s = None

    def update(self, now: float, bearing_deg: float | None) -> float:
        """The PCMD yaw for this tick at ``now``, given the bearing estimate (None = not seen)."""
        p = self.params
        if not p.enabled or bearing_deg is None or not math.isfinite(bearing_deg):
            self.reset()
            return 0.0
        dt = 0.0 if self._last_s is None else max(0.0, now - self._last_s)
        self._last_s = now
        if self._smoothed_deg is None or p.smoothing_s <= 0:
            self._smoothed_deg = bearing_deg
        else:
            k = 1.0 - math.exp(-dt / p.smoothing_s)
            self._smoothed_deg += (bearing_deg - self._smoothed_deg) * k
        b = self._smoothed_deg
        if self._turning:
            self._turning = abs(b) > p.dead_band_deg * TURN_STOP_FRACTION
        else:
            self._turning = abs(b) > p.dead_band_deg
        target = 0.0
        if self._turning:
            target = max(-p.rate_max_deg_s, min(p.rate_max_deg_s, p.gain_deg_s_per_deg * b))
        self._rate_deg_s = _slew(self._rate_deg_s, target, p.accel_max_deg_s2 * dt)
        return rate_to_pcmd(self._rate_deg_s, p.full_scale_deg_s)


def _slew(current: float, target: float, max_step: float) -> float:
    """Move toward ``target``: growing in magnitude by at most ``max_step``, shrinking at once."""
    if target == 0.0 or (current != 0.0 and (target > 0) != (current > 0)):
        current = 0.0  # stopping or reversing: drop to zero first, no braking limit
    if abs(target) <= abs(current):
        return target
    step = min(abs(target) - abs(current), max_step)
    return current + math.copysign(step, target)


def orbit_pitch(distance_m: float | None, target_m: float | None, gain_per_m: float, limit: float) -> float:
    """The PCMD pitch that holds ``target_m`` from the operator during a left/right orbit.

    Farther than the target: negative pitch (forward, toward the operator); nearer: positive (back).
    Unknown distance or target: 0. Clamped to ``[-limit, limit]``.
    """
    if distance_m is None or target_m is None or not math.isfinite(distance_m):
        return 0.0
    pitch = -gain_per_m * (distance_m - target_m)
    return max(-limit, min(limit, pitch))


def search_yaw(last_bearing_deg: float | None, rate_deg_s: float, full_scale_deg_s: float) -> float:
    """The PCMD yaw of the search turn: toward the side the operator was last seen on (right when
    they were dead ahead or never seen)."""
    side = -1.0 if last_bearing_deg is not None and last_bearing_deg < 0 else 1.0
    return rate_to_pcmd(side * rate_deg_s, full_scale_deg_s)


def search_duration_s(search_max_s: float, rate_deg_s: float) -> float:
    """How long a search turn lasts: ``search_max_s``, but never more than one whole turn."""
    return min(search_max_s, 360.0 / rate_deg_s) if rate_deg_s > 0 else 0.0
