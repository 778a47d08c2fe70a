"""The failsafe watchdog: ordered rules, the most severe active action wins, land latches.

Owns: every failsafe rule, its trigger threshold (``WatchdogConfig``), its action, its clear
condition and the ``failsafe_triggered`` / ``failsafe_cleared`` log events. Must not: decide
operator commands, talk to sockets or read a clock (``evaluate`` gets the time in its inputs).

Theory of operation
-------------------
Actions are ordered ``NONE < SEARCH < BACK_OFF < HOVER < DESCEND < LAND``. SEARCH (a slow turn
looking for a lost operator, decided by ``control.yaw.search_yaw``) is the mildest motion and only
happens when nothing else is wrong. Backing off needs a fresh view of
the operator, so anything that blinds us (hover) beats it; descending only moves away from the
ceiling and stays bounded by the drone's own ground sensing, so it beats hover; landing beats all.
Each rule is evaluated every tick from the inputs; the verdict is the most severe action among the
active rules. ``LAND`` rules are latched: once triggered they stay active until their clear
condition, which always includes "the drone reports landed", so the take-off bit stays low until
the drone is down and take-off is refused while the latch holds.

"airborne" is the last ``DroneStatus.airborne``; rules marked *air* are inactive (and clear) while
the drone is on the ground. Timers start at the first ``DroneStatus`` (the pilot becoming ready).

| rule               | trigger                                               | action   | clears when |
|--------------------|-------------------------------------------------------|----------|-------------|
| navdata_silent     | no navdata for more than ``navdata_hover_s``          | HOVER    | navdata arrives |
| navdata_lost       | no navdata for more than ``navdata_land_s``           | LAND (latched) | navdata arrives and the drone reports landed |
| video_silent       | no decodable frame for more than ``video_hover_s``    | HOVER    | a frame arrives |
| video_lost         | no decodable frame for more than ``video_land_s``     | LAND (latched) | a frame arrived within ``video_hover_s`` and the drone reports landed |
| operator_too_close | *air*: operator distance below ``min_safe_distance_m`` | BACK_OFF while the distance is known, else HOVER | distance at least ``control.standoff_distance_m - standoff_tolerance_m``, or on the ground |
| battery_warning    | battery below ``battery_warn_pct``                    | NONE (LED + log) | battery at least ``battery_warn_pct + 2`` |
| battery_critical   | battery below ``battery_land_pct`` or the VBAT_LOW bit | LAND (latched) | drone landed, battery at least ``battery_warn_pct`` and VBAT_LOW clear |
| ceiling            | *air*: altitude above ``ceiling_m``                    | DESCEND  | altitude at most ``ceiling_m - 0.1``, or on the ground |
| drone_emergency    | EMERGENCY or CUTOUT bit (the firmware cut the motors) | LAND (latched: no motion, take-off bit low so it cannot relaunch) | drone landed and both bits clear |
| drone_fault        | MOTORS or SOFTWARE_FAULT bit                          | LAND (latched) | drone landed and both bits clear |
| drone_com_lost     | COM_LOST bit                                          | HOVER    | bit clear |
| pipeline_stall     | *air*: no fresh classifier result for ``pipeline_stall_s`` | HOVER | a fresh result arrives, or on the ground |
| operator_search    | *air*: operator last seen at least ``operator_search_edge_deg`` off the centre, not seen since for ``operator_search_s`` | SEARCH for ``min(operator_search_max_s, one turn)``, then HOVER | the operator is seen, or on the ground |
| operator_lost_land | *air*: operator not seen for ``operator_lost_land_s`` | LAND (latched) | drone landed |

"Seen" is the newest classifier result that counted for a gesture (``last_operator_s``); the
operator's silence is measured from the latest of that, the take-off (``airborne_since_s``) and the
start, so a drone found flying gives its operator the full time.

Battery and altitude rules ignore statuses without those fields (no demo option). Status rules use
the last status received, even while navdata is silent (the navdata rules cover that).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from enum import IntEnum

from gesture_daemon.config import ControlConfig, WatchdogConfig
from gesture_daemon.control.debouncer import TIME_EPS_S
from gesture_daemon.control.events import DroneStatus, LogEvent
from gesture_daemon.control.yaw import search_duration_s

BATTERY_WARN_HYSTERESIS_PCT = 2.0
"""The battery warning clears this many percentage points above ``battery_warn_pct``."""

CEILING_HYSTERESIS_M = 0.1
"""The ceiling rule clears this far below ``ceiling_m``."""


class FailsafeAction(IntEnum):
    """Failsafe actions, least to most severe."""

    NONE = 0
    SEARCH = 1
    BACK_OFF = 2
    HOVER = 3
    DESCEND = 4
    LAND = 5

    @property
    def label(self) -> str:
        """Lower-case name for logs."""
        return self.name.lower()

    def __str__(self) -> str:
        return self.label


RULES: tuple[str, ...] = (
    "navdata_silent",
    "navdata_lost",
    "video_silent",
    "video_lost",
    "operator_too_close",
    "battery_warning",
    "battery_critical",
    "ceiling",
    "drone_emergency",
    "drone_fault",
    "drone_com_lost",
    "pipeline_stall",
    "operator_search",
    "operator_lost_land",
)
"""Every rule name, in table order."""

LATCHED_RULES: frozenset[str] = frozenset(
    {"navdata_lost", "video_lost", "battery_critical", "drone_emergency", "drone_fault", "operator_lost_land"}
)


@dataclass(frozen=True)
class WatchdogInputs:
    """What the watchdog looks at on one tick. Times are control seconds; ``None`` = never."""

    now_s: float
    started_s: float
    status: DroneStatus | None
    last_navdata_s: float | None
    last_video_s: float | None
    last_result_s: float | None
    airborne_since_s: float | None
    operator_distance_m: float | None
    last_operator_s: float | None = None
    """The newest result that counted for a gesture (the operator seen), None = never."""
    last_operator_bearing_deg: float | None = None
    """Where the operator was then (degrees, positive = the drone's right), None = unknown."""


@dataclass(frozen=True)
class WatchdogVerdict:
    """The outcome of one evaluation."""

    action: FailsafeAction
    active: tuple[str, ...]
    """Active rules, in table order."""
    triggered: tuple[str, ...]
    """Rules that became active on this evaluation."""
    cleared: tuple[str, ...]
    """Rules that cleared on this evaluation."""

    @property
    def land_latched(self) -> bool:
        """A latched LAND rule is active."""
        return any(r in LATCHED_RULES for r in self.active)


class Watchdog:
    """Evaluates the failsafe rules; keeps which are active (and latched) between ticks."""

    def __init__(self, config: WatchdogConfig, control: ControlConfig) -> None:
        self.config = config
        self.control = control
        self._active: dict[str, FailsafeAction] = {}
        self.trigger_counts: dict[str, int] = dict.fromkeys(RULES, 0)
        """How often each rule triggered."""

    def configure(self, config: WatchdogConfig, control: ControlConfig) -> None:
        """Replace the thresholds (SIGHUP). Active rules stay active until their clear condition."""
        self.config = config
        self.control = control

    @property
    def active(self) -> dict[str, FailsafeAction]:
        """Active rules and their current actions."""
        return dict(self._active)

    def evaluate(self, inp: WatchdogInputs) -> tuple[WatchdogVerdict, list[LogEvent]]:
        """Run every rule once; return the verdict and the log events of rules that changed."""
        logs: list[LogEvent] = []
        triggered: list[str] = []
        cleared: list[str] = []
        for name in RULES:
            rule = _RULE_FUNCS[name]
            was = self._active.get(name)
            now_action, detail = rule(self, inp, was is not None)
            if now_action is None:
                if was is not None:
                    del self._active[name]
                    cleared.append(name)
                    logs.append(LogEvent("failsafe_cleared", inp.now_s, "info", {"rule": name, **detail}))
                continue
            self._active[name] = now_action
            if was is None:
                triggered.append(name)
                self.trigger_counts[name] += 1
                logs.append(
                    LogEvent(
                        "failsafe_triggered",
                        inp.now_s,
                        "warning",
                        {"rule": name, "action": now_action.label, **detail},
                    )
                )
            elif was is not now_action:
                logs.append(
                    LogEvent(
                        "failsafe_action_changed",
                        inp.now_s,
                        "warning",
                        {"rule": name, "from_action": was.label, "action": now_action.label, **detail},
                    )
                )
        active = tuple(r for r in RULES if r in self._active)
        action = max((self._active[r] for r in active), default=FailsafeAction.NONE)
        return WatchdogVerdict(action, active, tuple(triggered), tuple(cleared)), logs

    # Each rule: (self, inputs, active_before) -> (action or None when inactive, detail fields).

    def _silence(self, last: float | None, inp: WatchdogInputs) -> float:
        ref = inp.started_s if last is None else max(last, inp.started_s)
        return inp.now_s - ref

    def _navdata_silent(
        self, inp: WatchdogInputs, was: bool
    ) -> tuple[FailsafeAction | None, dict[str, object]]:
        silent = self._silence(inp.last_navdata_s, inp)
        if silent > self.config.navdata_hover_s:
            return FailsafeAction.HOVER, {"silent_s": round(silent, 3)}
        return None, {}

    def _navdata_lost(
        self, inp: WatchdogInputs, was: bool
    ) -> tuple[FailsafeAction | None, dict[str, object]]:
        silent = self._silence(inp.last_navdata_s, inp)
        if silent > self.config.navdata_land_s:
            return FailsafeAction.LAND, {"silent_s": round(silent, 3)}
        if was and not (silent <= self.config.navdata_hover_s and _landed(inp)):
            return FailsafeAction.LAND, {}
        return None, {}

    def _video_silent(
        self, inp: WatchdogInputs, was: bool
    ) -> tuple[FailsafeAction | None, dict[str, object]]:
        silent = self._silence(inp.last_video_s, inp)
        if silent > self.config.video_hover_s:
            return FailsafeAction.HOVER, {"silent_s": round(silent, 3)}
        return None, {}

    def _video_lost(self, inp: WatchdogInputs, was: bool) -> tuple[FailsafeAction | None, dict[str, object]]:
        silent = self._silence(inp.last_video_s, inp)
        if silent > self.config.video_land_s:
            return FailsafeAction.LAND, {"silent_s": round(silent, 3)}
        if was and not (silent <= self.config.video_hover_s and _landed(inp)):
            return FailsafeAction.LAND, {}
        return None, {}

    def _operator_too_close(
        self, inp: WatchdogInputs, was: bool
    ) -> tuple[FailsafeAction | None, dict[str, object]]:
        if not _airborne(inp):
            return None, {}
        d = inp.operator_distance_m
        if not was:
            if d is not None and d < self.config.min_safe_distance_m:
                return FailsafeAction.BACK_OFF, {"distance_m": round(d, 3)}
            return None, {}
        if d is None:
            return FailsafeAction.HOVER, {}
        if d >= self.control.standoff_distance_m - self.control.standoff_tolerance_m:
            return None, {"distance_m": round(d, 3)}
        return FailsafeAction.BACK_OFF, {"distance_m": round(d, 3)}

    def _battery_warning(
        self, inp: WatchdogInputs, was: bool
    ) -> tuple[FailsafeAction | None, dict[str, object]]:
        b = inp.status.battery_pct if inp.status is not None else None
        if b is None:
            return (FailsafeAction.NONE, {}) if was else (None, {})
        limit = self.config.battery_warn_pct + (BATTERY_WARN_HYSTERESIS_PCT if was else 0.0)
        if b < limit:
            return FailsafeAction.NONE, {"battery_pct": b}
        return None, {"battery_pct": b}

    def _battery_critical(
        self, inp: WatchdogInputs, was: bool
    ) -> tuple[FailsafeAction | None, dict[str, object]]:
        st = inp.status
        if st is None:
            return (FailsafeAction.LAND, {}) if was else (None, {})
        b = st.battery_pct
        if st.vbat_low or (b is not None and b < self.config.battery_land_pct):
            return FailsafeAction.LAND, {"battery_pct": b, "vbat_low": st.vbat_low}
        if was and not (st.landed and b is not None and b >= self.config.battery_warn_pct):
            return FailsafeAction.LAND, {}
        return None, {"battery_pct": b}

    def _ceiling(self, inp: WatchdogInputs, was: bool) -> tuple[FailsafeAction | None, dict[str, object]]:
        if not _airborne(inp) or inp.status is None or inp.status.altitude_m is None:
            return None, {}
        alt = inp.status.altitude_m
        limit = self.config.ceiling_m - (CEILING_HYSTERESIS_M if was else 0.0)
        if alt > limit:
            return FailsafeAction.DESCEND, {"altitude_m": round(alt, 3)}
        return None, {"altitude_m": round(alt, 3)}

    def _drone_emergency(
        self, inp: WatchdogInputs, was: bool
    ) -> tuple[FailsafeAction | None, dict[str, object]]:
        st = inp.status
        if st is None:
            return (FailsafeAction.LAND, {}) if was else (None, {})
        if st.emergency or st.cutout:
            return FailsafeAction.LAND, {"emergency": st.emergency, "cutout": st.cutout}
        if was and not st.landed:
            return FailsafeAction.LAND, {}
        return None, {}

    def _drone_fault(self, inp: WatchdogInputs, was: bool) -> tuple[FailsafeAction | None, dict[str, object]]:
        st = inp.status
        if st is None:
            return (FailsafeAction.LAND, {}) if was else (None, {})
        if st.motors_problem or st.software_fault:
            return FailsafeAction.LAND, {
                "motors_problem": st.motors_problem,
                "software_fault": st.software_fault,
            }
        if was and not st.landed:
            return FailsafeAction.LAND, {}
        return None, {}

    def _drone_com_lost(
        self, inp: WatchdogInputs, was: bool
    ) -> tuple[FailsafeAction | None, dict[str, object]]:
        if inp.status is not None and inp.status.com_lost:
            return FailsafeAction.HOVER, {}
        return None, {}

    def _pipeline_stall(
        self, inp: WatchdogInputs, was: bool
    ) -> tuple[FailsafeAction | None, dict[str, object]]:
        if not _airborne(inp):
            return None, {}
        refs = [t for t in (inp.last_result_s, inp.airborne_since_s, inp.started_s) if t is not None]
        stalled = inp.now_s - max(refs)
        if stalled >= self.config.pipeline_stall_s:
            return FailsafeAction.HOVER, {"stalled_s": round(stalled, 3)}
        return None, {}

    def _operator_unseen_s(self, inp: WatchdogInputs) -> float:
        refs = [t for t in (inp.last_operator_s, inp.airborne_since_s, inp.started_s) if t is not None]
        return inp.now_s - max(refs)

    def _operator_search(
        self, inp: WatchdogInputs, was: bool
    ) -> tuple[FailsafeAction | None, dict[str, object]]:
        c = self.config
        b = inp.last_operator_bearing_deg
        if not _airborne(inp) or inp.last_operator_s is None or b is None:
            return None, {}  # never seen (a drone found flying): nowhere to look, it hovers and waits
        if abs(b) < c.operator_search_edge_deg and not was:
            return None, {}  # last seen in the middle of the picture: still there, hand down
        unseen = self._operator_unseen_s(inp)
        if unseen < c.operator_search_s - TIME_EPS_S:
            return None, ({"unseen_s": round(unseen, 3)} if was else {})
        detail: dict[str, object] = {
            "unseen_s": round(unseen, 3),
            "side": "left" if b is not None and b < 0 else "right",
            "last_bearing_deg": None if b is None else round(b, 1),
        }
        turn_s = search_duration_s(c.operator_search_max_s, c.operator_search_rate_deg_s)
        if unseen < c.operator_search_s + turn_s:
            return FailsafeAction.SEARCH, detail
        return FailsafeAction.HOVER, detail

    def _operator_lost_land(
        self, inp: WatchdogInputs, was: bool
    ) -> tuple[FailsafeAction | None, dict[str, object]]:
        if was:
            return (None, {}) if _landed(inp) else (FailsafeAction.LAND, {})
        if not _airborne(inp):
            return None, {}
        unseen = self._operator_unseen_s(inp)
        if unseen >= self.config.operator_lost_land_s - TIME_EPS_S:
            return FailsafeAction.LAND, {"unseen_s": round(unseen, 3)}
        return None, {}


def _airborne(inp: WatchdogInputs) -> bool:
    return inp.status is not None and inp.status.airborne


def _landed(inp: WatchdogInputs) -> bool:
    return inp.status is not None and inp.status.landed


_RuleFunc = Callable[[Watchdog, WatchdogInputs, bool], tuple[FailsafeAction | None, dict[str, object]]]

_RULE_FUNCS: dict[str, _RuleFunc] = {
    "navdata_silent": Watchdog._navdata_silent,
    "navdata_lost": Watchdog._navdata_lost,
    "video_silent": Watchdog._video_silent,
    "video_lost": Watchdog._video_lost,
    "operator_too_close": Watchdog._operator_too_close,
    "battery_warning": Watchdog._battery_warning,
    "battery_critical": Watchdog._battery_critical,
    "ceiling": Watchdog._ceiling,
    "drone_emergency": Watchdog._drone_emergency,
    "drone_fault": Watchdog._drone_fault,
    "drone_com_lost": Watchdog._drone_com_lost,
    "pipeline_stall": Watchdog._pipeline_stall,
    "operator_search": Watchdog._operator_search,
    "operator_lost_land": Watchdog._operator_lost_land,
}
