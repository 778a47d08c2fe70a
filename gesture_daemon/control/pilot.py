"""The pilot: events in, one ``Decision`` per command-loop tick out.

Owns: composing the debouncer, the flight machine and the watchdog; the gesture-to-command mapping
(which binding applies after how long a hold), command acceptance (phase, arming, cooldown, latches),
the picture countdown, shutdown, SIGHUP reloads, LED requests, and the per-tick ``Decision``. Must
not: open sockets, read clocks, touch OpenCV or asyncio; the daemon passes ``now`` (monotonic
seconds) to ``feed`` and ``poll`` and carries out the decision.

Theory of operation
-------------------
``feed(event, now)`` records inputs; ``poll(now)`` decides. Until the first ``DroneStatus`` the
decision has ``ready=False`` and commands nothing. After it, the ``Intent`` mirrors the flight
phase (a drone found flying is kept flying and hovers, disarmed). The pilot decides in intents
(stay grounded, take off, fly, land, emergency) and drone-neutral motion; each drone's driver in
``link/`` turns them into its own wire commands.

Each poll: (1) age the debouncer, (2) time-driven flight transitions, (3) watchdog verdict (a LAND
verdict requests landing), (4) the operator's command from the stable gesture, (5) the picture
countdown and the shutdown deadline, (6) the outputs. Motion is sent only while the flight phase is
FLYING in a steady drone state and nobody is shutting down; a BACK_OFF or DESCEND verdict commands
its own motion, a SEARCH verdict the search turn (``control.yaw.search_yaw``), a HOVER or LAND
verdict commands none, and only a NONE verdict lets the operator move.

Keeping the operator in view (``control.yaw``). Under a NONE or BACK_OFF verdict, in steady flight,
the yaw law turns the drone toward the operator's bearing (the debouncer's median of the steady
gesture's results); its yaw is added to whatever else is commanded, and a yaw alone is sent as a
motion with only yaw (a bearing inside the dead band sends plain hover). Anything else (not seen, a
failsafe, shutting down) stops the turn at once. With the yaw law on, left/right are an *orbit*:
besides the roll, the pitch holds the distance the operator had when the hold began
(``control.yaw.orbit_pitch``), so the drone circles the operator with the camera on them.

Mapping. In phase LANDED the ``landed`` table applies, in TAKING_OFF and FLYING the ``flying`` table;
in LANDING every gesture is refused (land latches). A gesture's bindings are sorted by ``hold_s``; the
one with the longest ``hold_s`` not above the time held applies.

Operator commands (one *episode* = one continuous stable gesture, see ``debouncer``):

| command           | accepted when                                                        | effect |
|-------------------|----------------------------------------------------------------------|--------|
| takeoff           | phase LANDED, drone major state LANDED with battery known, no failsafe above NONE and no latch, cooldown over | intent TAKE_OFF; disarm |
| land              | phase TAKING_OFF or FLYING (never refused for cooldown or failsafe)  | intent LAND, latched until landed |
| picture           | phase FLYING, no failsafe above NONE, no countdown running, cooldown over | LED countdown, then one ``PictureRequest`` |
| hover             | phase TAKING_OFF or FLYING                                           | no motion (hover) |
| left/right/forward/back/standoff | phase FLYING in a steady state, no failsafe above NONE, armed, gesture seen within ``release_hover_s`` | motion at ``motion_speed`` |

Gaps (``control.hold_gap_s``, see ``debouncer``). An episode may go unseen for up to ``hold_gap_s``
without ending, so a take-off, land or picture hold survives a blink of the tracker. Nothing acts on
a hand out of sight, though: every binding but hover needs the gesture seen within
``release_hover_s`` on the tick it applies (a motion hovers, a discrete command whose hold has run
out waits for the hand to be seen again, within the gap). A different gesture ends the episode at once.

A discrete command (takeoff, land, picture) is decided once per episode: accepted or refused, it is
not retried until the gesture is released and shown again. An episode that began under the other
table (palm held from the ground through take-off) fires no discrete binding of the new table. The cooldown (``cooldown_s`` after any
accepted discrete command) applies to takeoff and picture, never to land. A refusal is logged once
per episode and command with its reason.

Arming. Motion needs a gesture that, since the last *disarm*, has been seen absent (a full window
of N fresh results counting it fewer than K times, ``Debouncer.absent_gestures``) and then became
stable again: released and shown again, freshly debounced. Disarm happens when the pilot becomes
ready (so a drone found flying waits for the operator, even one showing a gesture from the first
frame), when take-off is accepted, when the phase becomes FLYING, when the failsafe action changes
(trigger or clear), when the operator is lost (``operator_lost``), and on a config reload.

Motion conventions (the AR.Drone's PCMD ones; every driver maps them to its drone): roll negative =
the drone flies to ITS left (the operator, facing the drone, sees it move to the operator's right);
pitch negative = forward (towards the operator), positive = backward; gaz positive = climb; yaw
positive = clockwise.

Operator requests. ``OperatorRequest`` (the console's Hover and Land buttons) goes through the same
rules: land is accepted in TAKING_OFF or FLYING and latches like a fist; hover is accepted there
too and disarms motion (a held motion gesture must be shown afresh); both are refused on the ground,
while landing and while shutting down; nothing an operator request does can take off.

Shutdown. ``ShutdownRequested`` on the ground (or before navdata) finishes at once; in the air it
latches landing (intent LAND from that tick) until the drone reports landed or
``shutdown.land_timeout_s`` passes, then ``done``. A second request changes nothing.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass
from enum import StrEnum

from gesture_daemon.config import DISCRETE_COMMANDS, MOTION_COMMANDS, Binding, Command, Settings
from gesture_daemon.control.debouncer import TIME_EPS_S, Debouncer, GestureChange, StableGesture
from gesture_daemon.control.events import (
    CTRL_LANDED,
    OPERATOR_COMMANDS,
    ClassifierResult,
    ConfigReloaded,
    DroneStatus,
    Event,
    LogEvent,
    LogLevel,
    NavdataSeen,
    OperatorRequest,
    ShutdownRequested,
    VideoFrameSeen,
)
from gesture_daemon.control.flight import FlightMachine, FlightPhase
from gesture_daemon.control.watchdog import FailsafeAction, Watchdog, WatchdogInputs, WatchdogVerdict
from gesture_daemon.control.yaw import YawLaw, YawParams, orbit_pitch, search_yaw
from gesture_daemon.errors import InternalError

Motion = tuple[float, float, float, float]
"""(roll, pitch, gaz, yaw), each in [-1, 1] of the drone's maximum (the conventions above)."""


class Intent(StrEnum):
    """What the pilot wants the drone to do, in no drone's words (a driver maps it to its wire)."""

    GROUNDED = "grounded"
    """Stay on the ground (nothing flies; before the first status, and after a landing)."""
    TAKE_OFF = "take_off"
    """Take off (and keep taking off until the drone reports flying)."""
    FLY = "fly"
    """Stay in the air: hover when ``motion`` is None, else move with it."""
    LAND = "land"
    """Land now, and keep landing until the drone reports landed."""
    EMERGENCY = "emergency"
    """Cut the motors (the pilot never decides it: the drone falls)."""

    @property
    def airborne(self) -> bool:
        """The drone should be in the air (taking off or flying)."""
        return self in (Intent.TAKE_OFF, Intent.FLY)


MAX_PENDING_LOGS = 512
"""Log events kept between polls; older ones are dropped (and counted) beyond this."""

MAX_PENDING_LEDS = 8
"""LED requests kept between polls."""


class ControlInputError(InternalError):
    """The daemon fed the pilot something it cannot take (an unknown event, a non-finite time)."""


@dataclass(frozen=True)
class LedRequest:
    """Play LED animation ``anim`` at ``freq_hz`` for ``duration_s`` (``leds:leds_anim``)."""

    anim: int
    freq_hz: float
    duration_s: int
    reason: str


@dataclass(frozen=True)
class PictureRequest:
    """Save video frame ``frame_number`` (the newest decodable one; None if none arrived yet)."""

    frame_number: int | None
    gesture: str
    requested_s: float
    countdown_s: float


@dataclass(frozen=True)
class Decision:
    """What the daemon should do on this tick."""

    time_s: float
    ready: bool
    """False until the first DroneStatus: send nothing but the navdata trigger."""
    keepalive: bool
    """The control layer is healthy: keep the drone's link alive (the daemon may still force False)."""
    intent: Intent
    """What the drone should do (sent every tick by the driver in the drone's own words)."""
    motion: Motion | None
    """The velocities and turn while flying, or None for hover."""
    leds: tuple[LedRequest, ...]
    picture: PictureRequest | None
    log: tuple[LogEvent, ...]
    phase: FlightPhase
    failsafe: FailsafeAction
    failsafe_rules: tuple[str, ...]
    gesture: str | None
    """The stable gesture, if any."""
    active_command: Command | None
    """The command the operator's gesture means right now (hover/left/...; discrete ones on their tick)."""
    last_command: Command | None
    """The last accepted command."""
    armed: bool
    shutting_down: bool
    done: bool
    """Shutdown finished: the daemon may exit."""


class Pilot:
    """The control layer's one entry point. ``feed`` events, ``poll`` once per command-loop tick."""

    def __init__(self, settings: Settings) -> None:
        self.settings = settings
        c = settings.control
        self._debouncer = Debouncer(
            k=c.debounce_k,
            n=c.debounce_n,
            min_score=c.min_score,
            min_distance_m=c.min_distance_m,
            max_distance_m=c.max_distance_m,
            lost_after_s=settings.watchdog.operator_lost_s,
            release_k=c.debounce_release_k,
            hold_gap_s=c.hold_gap_s,
        )
        self._watchdog = Watchdog(settings.watchdog, c)
        self._flight = FlightMachine(c.takeoff_timeout_s)
        self._yaw = YawLaw(YawParams.from_settings(settings))
        self._yawing = False
        self._orbit: tuple[int, float | None] | None = None
        self._logs: deque[LogEvent] = deque(maxlen=MAX_PENDING_LOGS)
        self._leds: deque[LedRequest] = deque(maxlen=MAX_PENDING_LEDS)
        self._last_now = -math.inf
        self._ready_s: float | None = None
        self._last_navdata_s: float | None = None
        self._last_video_s: float | None = None
        self._last_result_s: float | None = None
        self._last_frame_number: int | None = None
        self._absent_since_disarm: set[str] = set()
        self._episode: int | None = None
        self._episode_done: set[Command] = set()
        self._episode_said: set[tuple[Command, str]] = set()
        self._episode_table: str | None = None
        self._last_discrete_s: float | None = None
        self._picture_due: tuple[float, str] | None = None
        self._last_action = FailsafeAction.NONE
        self._last_verdict = WatchdogVerdict(FailsafeAction.NONE, (), (), ())
        self._last_command: Command | None = None
        self._shutdown_s: float | None = None
        self._shutdown_deadline_s: float | None = None
        self._done = False
        self.stale_results = 0
        """Classifier results dropped because their frame was too old."""
        self.dropped_logs = 0
        """Log events dropped because more than MAX_PENDING_LOGS piled up between polls."""
        self.time_regressions = 0
        """Calls whose ``now`` was earlier than a previous one (clamped)."""

    # ----------------------------------------------------------------- public state

    @property
    def ready(self) -> bool:
        """A DroneStatus has arrived."""
        return self._ready_s is not None

    @property
    def phase(self) -> FlightPhase:
        """The flight phase."""
        return self._flight.phase

    @property
    def done(self) -> bool:
        """Shutdown has finished (landed, on the ground already, or timed out)."""
        return self._done

    @property
    def finished_landing(self) -> bool:
        """Same as ``done``: the shutdown landing is over."""
        return self._done

    @property
    def shutting_down(self) -> bool:
        """A ShutdownRequested has been fed."""
        return self._shutdown_s is not None

    @property
    def debouncer(self) -> Debouncer:
        """The debouncer (read its counters; do not feed it directly)."""
        return self._debouncer

    @property
    def yaw(self) -> YawLaw:
        """The yaw law (read ``rate_deg_s`` and ``smoothed_bearing_deg``)."""
        return self._yaw

    @property
    def watchdog(self) -> Watchdog:
        """The watchdog (read ``active`` and ``trigger_counts``)."""
        return self._watchdog

    # ----------------------------------------------------------------- helpers

    def _clock(self, now: float) -> float:
        if not math.isfinite(now):
            raise ControlInputError(f"control time must be finite, got {now!r}")
        if now < self._last_now:
            self.time_regressions += 1
            return self._last_now
        self._last_now = now
        return now

    def _log(self, event: str, now: float, level: LogLevel = "info", **fields: object) -> None:
        self._push(LogEvent(event, now, level, fields))

    def _push(self, *events: LogEvent) -> None:
        for e in events:
            if len(self._logs) == self._logs.maxlen:
                self.dropped_logs += 1
            self._logs.append(e)

    def _led(self, anim: int, reason: str) -> None:
        leds = self.settings.leds
        if leds.enabled:
            self._leds.append(LedRequest(anim, leds.freq_hz, leds.duration_s, reason))

    def _disarm(self, now: float, reason: str) -> None:
        self._absent_since_disarm = set()
        self._log("motion_disarmed", now, reason=reason)

    def _flight_logs(self, prev: FlightPhase, logs: list[LogEvent], now: float) -> None:
        self._push(*logs)
        if self._flight.phase is FlightPhase.FLYING and prev is not FlightPhase.FLYING:
            self._disarm(now, "entered_flying")

    def _gesture_logs(self, changes: list[GestureChange]) -> None:
        for ch in changes:
            if ch.kind == "recognized":
                self._log(
                    "gesture_recognized",
                    ch.time_s,
                    gesture=ch.gesture,
                    episode=ch.episode,
                    score=ch.score,
                    distance_m=None if ch.distance_m is None else round(ch.distance_m, 3),
                    bearing_deg=None if ch.bearing_deg is None else round(ch.bearing_deg, 1),
                )
                continue
            if ch.kind in ("gap_started", "gap_bridged"):
                self._log(
                    "gesture_" + ch.kind,
                    ch.time_s,
                    gesture=ch.gesture,
                    episode=ch.episode,
                    held_s=round(ch.held_s, 3),
                    gap_s=ch.gap_s,
                )
                continue
            seen = self._debouncer.last_counted
            bearing = None if seen is None or seen[1] is None else round(seen[1], 1)
            if ch.kind == "released":
                self._log(
                    "gesture_released",
                    ch.time_s,
                    gesture=ch.gesture,
                    held_s=round(ch.held_s, 3),
                    bearing_deg=bearing,
                    reason=ch.reason,
                )
            else:
                self._log(
                    "operator_lost",
                    ch.time_s,
                    gesture=ch.gesture,
                    held_s=round(ch.held_s, 3),
                    bearing_deg=bearing,
                )
                self._disarm(ch.time_s, "operator_lost")

    def _armed(self, stable: StableGesture | None) -> bool:
        # A stable gesture is never added to the absent set (``_on_result``), so G can only be in it if
        # it was seen absent after the disarm and before this episode's onset.
        return stable is not None and stable.gesture in self._absent_since_disarm

    # ----------------------------------------------------------------- feed

    def feed(self, event: Event, now: float) -> None:
        """Record one event that happened at ``now``."""
        now = self._clock(now)
        if isinstance(event, DroneStatus):
            self._on_status(event, now)
        elif isinstance(event, NavdataSeen):
            self._last_navdata_s = now
        elif isinstance(event, VideoFrameSeen):
            self._last_video_s = now
            self._last_frame_number = event.frame_number
        elif isinstance(event, ClassifierResult):
            self._on_result(event, now)
        elif isinstance(event, ShutdownRequested):
            self._on_shutdown(event, now)
        elif isinstance(event, ConfigReloaded):
            self._on_reload(event, now)
        elif isinstance(event, OperatorRequest):
            self._on_operator(event, now)
        else:
            raise ControlInputError(f"Pilot.feed cannot take {type(event).__name__}")

    def _on_status(self, status: DroneStatus, now: float) -> None:
        self._last_navdata_s = now
        if self._ready_s is None:
            self._ready_s = now
            self._log(
                "pilot_ready",
                now,
                drone_state=status.ctrl_state_name,
                flying_bit=status.flying,
                battery_pct=status.battery_pct,
            )
            self._absent_since_disarm = set()
        prev = self._flight.phase
        logs = self._flight.on_status(status, now)
        if prev is FlightPhase.UNKNOWN and self._flight.phase is not FlightPhase.LANDED:
            self._log("drone_found_flying", now, "warning", phase=self._flight.phase.value)
        self._flight_logs(prev, logs, now)

    def _on_result(self, result: ClassifierResult, now: float) -> None:
        age = result.frame_age_s
        if not math.isfinite(age) or age > self.settings.video.max_frame_age_s:
            self.stale_results += 1
            self._log(
                "classifier_result_stale",
                now,
                "debug",
                frame_number=result.frame_number,
                frame_age_s=age if math.isfinite(age) else None,
                stale_results=self.stale_results,
            )
            return
        self._last_result_s = now
        self._gesture_logs(
            self._debouncer.add(result.gesture, result.score, result.distance_m, now, result.bearing_deg)
        )
        absent = self._debouncer.absent_gestures()
        stable = self._debouncer.stable
        if stable is not None:
            # A stable gesture below K (hysteresis, a gap) is not absent: it has not been released,
            # and must not arm itself by dipping.
            absent = absent - {stable.gesture}
        self._absent_since_disarm |= absent

    def _on_operator(self, request: OperatorRequest, now: float) -> None:
        if request.command not in OPERATOR_COMMANDS:
            raise ControlInputError(f"an operator may ask for hover or land only, not {request.command!r}")
        cmd = Command(request.command)
        phase = self._flight.phase
        fields: dict[str, object] = {
            "command": cmd.value,
            "gesture": None,
            "source": request.source,
            "phase": phase.value,
        }
        reason: str | None = None
        if self.shutting_down:
            reason = "shutting_down"
        elif phase is FlightPhase.LANDING:
            reason = "landing_latched"
        elif phase not in (FlightPhase.TAKING_OFF, FlightPhase.FLYING):
            reason = "not_flying"
        if reason is not None:
            self._push(LogEvent("command_rejected", now, "info", {**fields, "reason": reason}))
            return
        self._push(LogEvent("command_accepted", now, "info", fields))
        self._last_command = cmd
        self._led(self.settings.leds.accept_anim, f"{request.source}:{cmd.value}")
        if cmd is Command.LAND:
            self._last_discrete_s = now
            self._flight_logs(phase, self._flight.request_land(now, "operator"), now)
        else:
            # Like a palm in the air: stop. Any motion gesture held now needs showing afresh.
            self._disarm(now, "operator_hover")

    def _on_shutdown(self, event: ShutdownRequested, now: float) -> None:
        if self._shutdown_s is not None:
            self._log("shutdown_repeated", now, reason=event.reason)
            return
        self._shutdown_s = now
        self._picture_due = None
        phase = self._flight.phase
        self._log("shutdown_requested", now, "warning", reason=event.reason, phase=phase.value)
        if phase in (FlightPhase.UNKNOWN, FlightPhase.LANDED):
            self._finish(now, "not_ready" if phase is FlightPhase.UNKNOWN else "on_ground")
            return
        self._shutdown_deadline_s = now + self.settings.shutdown.land_timeout_s
        self._flight_logs(phase, self._flight.request_land(now, "shutdown"), now)

    def _finish(self, now: float, reason: str) -> None:
        self._done = True
        self._log(
            "shutdown_complete",
            now,
            "warning" if reason == "timeout" else "info",
            reason=reason,
            phase=self._flight.phase.value,
        )

    def _on_reload(self, event: ConfigReloaded, now: float) -> None:
        s = event.settings
        self.settings = s
        c = s.control
        self._debouncer.configure(
            k=c.debounce_k,
            n=c.debounce_n,
            min_score=c.min_score,
            min_distance_m=c.min_distance_m,
            max_distance_m=c.max_distance_m,
            lost_after_s=s.watchdog.operator_lost_s,
            release_k=c.debounce_release_k,
            hold_gap_s=c.hold_gap_s,
        )
        self._watchdog.configure(s.watchdog, c)
        self._yaw.configure(YawParams.from_settings(s))
        self._flight.takeoff_timeout_s = c.takeoff_timeout_s
        # A gesture held across the reload must not fire a discrete binding of the new mapping.
        stable = self._debouncer.stable
        if stable is not None:
            self._start_episode(stable)
            self._episode_done |= set(DISCRETE_COMMANDS)
        self._log("config_reloaded", now, phase=self._flight.phase.value)
        self._disarm(now, "config_reloaded")

    # ----------------------------------------------------------------- poll

    def poll(self, now: float) -> Decision:
        """Decide this tick's commands at ``now``."""
        now = self._clock(now)
        self._gesture_logs(self._debouncer.expire(now))
        stable = self._debouncer.stable
        if self._ready_s is None:
            return self._decision(now, None, None, None, stable)

        prev = self._flight.phase
        self._flight_logs(prev, self._flight.tick(now), now)

        seen = self._debouncer.last_counted
        verdict, wlogs = self._watchdog.evaluate(
            WatchdogInputs(
                now_s=now,
                started_s=self._ready_s,
                status=self._flight.status,
                last_navdata_s=self._last_navdata_s,
                last_video_s=self._last_video_s,
                last_result_s=self._last_result_s,
                airborne_since_s=self._flight.airborne_since_s,
                operator_distance_m=self._debouncer.operator_distance_m(now),
                last_operator_s=None if seen is None else seen[0],
                last_operator_bearing_deg=None if seen is None else seen[1],
            )
        )
        self._push(*wlogs)
        self._last_verdict = verdict
        if verdict.triggered:
            self._led(self.settings.leds.failsafe_anim, "failsafe:" + ",".join(verdict.triggered))
        if verdict.action is not self._last_action:
            self._log(
                "failsafe_level_changed",
                now,
                "warning" if verdict.action > self._last_action else "info",
                from_action=self._last_action.label,
                action=verdict.action.label,
                rules=list(verdict.active),
            )
            self._last_action = verdict.action
            self._disarm(now, "failsafe_changed")
        if verdict.action is FailsafeAction.LAND or self.shutting_down:
            reason = "shutdown" if self.shutting_down else "failsafe"
            prev = self._flight.phase
            self._flight_logs(prev, self._flight.request_land(now, reason), now)

        active, operator_motion = self._operate(now, stable, verdict)

        picture: PictureRequest | None = None
        if self._picture_due is not None and now >= self._picture_due[0]:
            picture = PictureRequest(
                self._last_frame_number, self._picture_due[1], now, self.settings.pictures.countdown_s
            )
            self._picture_due = None
            self._log("picture_requested", now, frame_number=picture.frame_number, gesture=picture.gesture)

        if self.shutting_down and not self._done:
            deadline = self._shutdown_deadline_s
            if self._flight.phase is FlightPhase.LANDED:
                self._finish(now, "landed")
            elif deadline is not None and now >= deadline:
                self._finish(now, "timeout")

        motion: Motion | None = None
        bearing: float | None = None
        if self._flight.steady and not self.shutting_down:
            speed = self.settings.control.motion_speed
            if verdict.action is FailsafeAction.BACK_OFF:
                motion = (0.0, speed, 0.0, 0.0)
            elif verdict.action is FailsafeAction.DESCEND:
                motion = (0.0, 0.0, -speed, 0.0)
            elif verdict.action is FailsafeAction.SEARCH:
                w = self.settings.watchdog
                last = None if seen is None else seen[1]
                yaw = search_yaw(last, w.operator_search_rate_deg_s, self._yaw.params.full_scale_deg_s)
                motion = (0.0, 0.0, 0.0, yaw)
            elif verdict.action is FailsafeAction.NONE:
                motion = operator_motion
            if verdict.action in (FailsafeAction.NONE, FailsafeAction.BACK_OFF):
                bearing = self._fresh_bearing(now)
        yaw = self._yaw.update(now, bearing)
        if yaw != 0.0:
            roll, pitch, gaz, _ = motion if motion is not None else (0.0, 0.0, 0.0, 0.0)
            motion = (roll, pitch, gaz, round(yaw, 3))
        self._log_yaw(now, yaw != 0.0)
        return self._decision(now, motion, active, picture, stable)

    def _fresh_bearing(self, now: float) -> float | None:
        """The operator's bearing to steer on: the debouncer's estimate, if its newest sighting is
        younger than ``control.yaw_bearing_max_age_s``."""
        seen = self._debouncer.last_counted
        if seen is None or now - seen[0] > self._yaw.params.bearing_max_age_s:
            return None
        return self._debouncer.operator_bearing_deg(now)

    def _log_yaw(self, now: float, yawing: bool) -> None:
        if yawing == self._yawing:
            return
        self._yawing = yawing
        b = self._yaw.smoothed_bearing_deg
        self._log(
            "operator_centring_started" if yawing else "operator_centring_stopped",
            now,
            bearing_deg=None if b is None else round(b, 1),
            yaw_rate_deg_s=round(self._yaw.rate_deg_s, 1),
        )

    def _decision(
        self,
        now: float,
        motion: Motion | None,
        active: Command | None,
        picture: PictureRequest | None,
        stable: StableGesture | None,
    ) -> Decision:
        logs = tuple(self._logs)
        self._logs.clear()
        leds = tuple(self._leds)
        self._leds.clear()
        ready = self._ready_s is not None
        verdict = self._last_verdict
        return Decision(
            time_s=now,
            ready=ready,
            keepalive=ready and not self._done,
            intent=self._intent(ready),
            motion=motion,
            leds=leds,
            picture=picture,
            log=logs,
            phase=self._flight.phase,
            failsafe=verdict.action,
            failsafe_rules=verdict.active,
            gesture=stable.gesture if stable is not None else None,
            active_command=active,
            last_command=self._last_command,
            armed=self._armed(stable),
            shutting_down=self.shutting_down,
            done=self._done,
        )

    def _intent(self, ready: bool) -> Intent:
        phase = self._flight.phase
        if ready and self._flight.wants_airborne and not self.shutting_down:
            return Intent.TAKE_OFF if phase is FlightPhase.TAKING_OFF else Intent.FLY
        if ready and (phase is FlightPhase.LANDING or (self._flight.wants_airborne and self.shutting_down)):
            return Intent.LAND
        return Intent.GROUNDED

    # ----------------------------------------------------------------- operator commands

    def _binding(self, table: dict[str, list[Binding]] | None, gesture: str, held_s: float) -> Binding | None:
        if table is None:
            return None
        chosen: Binding | None = None
        for b in sorted(table.get(gesture, []), key=lambda b: b.hold_s):
            if b.hold_s <= held_s:
                chosen = b
        return chosen

    def _say_once(
        self, cmd: Command, outcome: str, now: float, stable: StableGesture, **fields: object
    ) -> bool:
        key = (cmd, outcome)
        if key in self._episode_said:
            return False
        self._episode_said.add(key)
        base: dict[str, object] = {
            "command": cmd.value,
            "gesture": stable.gesture,
            "held_s": round(stable.held_s(now), 3),
            "phase": self._flight.phase.value,
        }
        base.update(fields)
        if outcome == "accepted":
            self._push(LogEvent("command_accepted", now, "info", base))
        else:
            base["reason"] = outcome
            self._push(LogEvent("command_rejected", now, "info", base))
        return True

    def _start_episode(self, stable: StableGesture) -> None:
        if stable.episode != self._episode:
            self._episode = stable.episode
            self._episode_done = set()
            self._episode_said = set()
            self._episode_table = None

    def _operate(
        self, now: float, stable: StableGesture | None, verdict: WatchdogVerdict
    ) -> tuple[Command | None, Motion | None]:
        if stable is None:
            self._episode = None
            return None, None
        self._start_episode(stable)
        phase = self._flight.phase
        mapping = self.settings.control.mapping
        table_name: str | None = None
        if phase is FlightPhase.LANDED:
            table_name = "landed"
        elif phase in (FlightPhase.TAKING_OFF, FlightPhase.FLYING, FlightPhase.LANDING):
            table_name = "flying"
        if table_name != self._episode_table:
            if self._episode_table is not None:
                # A hold that began under the other table (palm held through take-off) must not fire
                # this table's discrete bindings: those need a fresh gesture.
                self._episode_done |= set(DISCRETE_COMMANDS)
            self._episode_table = table_name
        table = mapping.get("landed" if table_name == "landed" else "flying") if table_name else None
        binding = self._binding(table, stable.gesture, stable.held_s(now))
        if binding is None:
            return None, None
        cmd = binding.command
        if self.shutting_down:
            self._say_once(cmd, "shutting_down", now, stable)
            return None, None
        if phase is FlightPhase.LANDING:
            self._say_once(cmd, "landing_latched", now, stable)
            return None, None

        unseen = now - stable.last_seen_s >= self.settings.control.release_hover_s - TIME_EPS_S
        if cmd in DISCRETE_COMMANDS:
            if cmd in self._episode_done:
                return None, None
            if unseen:
                return None, None  # in a gap: the hold runs on, but it fires only on a hand in sight
            self._episode_done.add(cmd)
            refusal = self._discrete_refusal(cmd, now, verdict)
            if refusal is not None:
                self._say_once(cmd, refusal, now, stable, rules=list(verdict.active))
                return None, None
            self._execute(cmd, now, stable)
            return cmd, None

        if cmd is Command.HOVER:
            if self._say_once(cmd, "accepted", now, stable):
                self._last_command = cmd
                self._led(self.settings.leds.accept_anim, "hover")
            return cmd, None

        if cmd not in MOTION_COMMANDS:  # every Command is discrete, hover or motion
            raise InternalError(f"unhandled command {cmd!r}")
        if unseen:
            return None, None  # released, out of sight or in a gap: hover
        refusal = self._motion_refusal(verdict, stable)
        if refusal is not None:
            self._say_once(cmd, refusal, now, stable, rules=list(verdict.active))
            return None, None
        if self._say_once(cmd, "accepted", now, stable):
            self._last_command = cmd
            self._led(self.settings.leds.accept_anim, cmd.value)
        return cmd, self._motion_for(cmd, now)

    def _discrete_refusal(self, cmd: Command, now: float, verdict: WatchdogVerdict) -> str | None:
        phase = self._flight.phase
        status = self._flight.status
        cooling = (
            self._last_discrete_s is not None
            and now - self._last_discrete_s < self.settings.control.cooldown_s
        )
        if cmd is Command.TAKEOFF:
            if phase is not FlightPhase.LANDED:
                return "not_landed"
            if status is None or status.ctrl_state is None or status.battery_pct is None:
                return "no_drone_state"
            if status.ctrl_state != CTRL_LANDED:
                return "drone_not_ready"
            if verdict.action > FailsafeAction.NONE or verdict.land_latched:
                return "failsafe"
            if cooling:
                return "cooldown"
            return None
        if cmd is Command.LAND:
            if phase not in (FlightPhase.TAKING_OFF, FlightPhase.FLYING):
                return "not_flying"
            return None
        # picture
        if phase is not FlightPhase.FLYING:
            return "not_flying"
        if verdict.action > FailsafeAction.NONE:
            return "failsafe"
        if self._picture_due is not None:
            return "picture_pending"
        if cooling:
            return "cooldown"
        return None

    def _motion_refusal(self, verdict: WatchdogVerdict, stable: StableGesture) -> str | None:
        if self._flight.phase is FlightPhase.TAKING_OFF:
            return "transition"
        if self._flight.phase is not FlightPhase.FLYING:
            return "not_flying"
        if not self._flight.steady:
            return "transition"
        if verdict.action > FailsafeAction.NONE:
            return "failsafe"
        if not self._armed(stable):
            return "not_armed"
        return None

    def _execute(self, cmd: Command, now: float, stable: StableGesture) -> None:
        self._say_once(cmd, "accepted", now, stable)
        self._last_command = cmd
        self._last_discrete_s = now
        prev = self._flight.phase
        if cmd is Command.TAKEOFF:
            self._led(self.settings.leds.accept_anim, "takeoff")
            self._flight_logs(prev, self._flight.request_takeoff(now), now)
            self._disarm(now, "takeoff")
        elif cmd is Command.LAND:
            self._led(self.settings.leds.accept_anim, "land")
            self._flight_logs(prev, self._flight.request_land(now, "operator"), now)
        else:
            countdown = self.settings.pictures.countdown_s
            self._picture_due = (now + countdown, stable.gesture)
            self._log("picture_countdown_started", now, countdown_s=countdown)
            if countdown > 0:
                leds = self.settings.leds
                if leds.enabled:
                    self._leds.append(
                        LedRequest(
                            leds.countdown_anim, leds.freq_hz, max(1, math.ceil(countdown)), "countdown"
                        )
                    )

    def _motion_for(self, cmd: Command, now: float) -> Motion | None:
        c = self.settings.control
        s = c.motion_speed
        if cmd in (Command.LEFT, Command.RIGHT):
            roll = -s if cmd is Command.LEFT else s
            if not c.yaw_enabled:
                return (roll, 0.0, 0.0, 0.0)
            # An orbit: hold the distance the operator had when this hold began.
            d = self._debouncer.operator_distance_m(now)
            episode = self._episode if self._episode is not None else -1
            if self._orbit is None or self._orbit[0] != episode:
                self._orbit = (episode, None)
            if self._orbit[1] is None and d is not None:
                self._orbit = (episode, d)
                self._log("orbit_started", now, command=cmd.value, distance_m=round(d, 3))
            pitch = orbit_pitch(d, self._orbit[1], c.orbit_gain_per_m, s)
            return (roll, round(pitch, 3), 0.0, 0.0)
        if cmd is Command.FORWARD:
            return (0.0, -s, 0.0, 0.0)
        if cmd is Command.BACK:
            return (0.0, s, 0.0, 0.0)
        d = self._debouncer.operator_distance_m(now)  # standoff
        if d is None:
            return None
        if d > c.standoff_distance_m + c.standoff_tolerance_m:
            return (0.0, -s, 0.0, 0.0)
        if d < c.standoff_distance_m - c.standoff_tolerance_m:
            return (0.0, s, 0.0, 0.0)
        return None
