"""The daemon: one asyncio process that flies the drone by the operator's gestures.

Owns: wiring the layers together (links, decoder, frame queue, classifier pool, pilot), the task
structure, signals, SIGHUP reloads, the keep-alive health rule, sd_notify, saving pictures, status
lines, and the run summary. Must not: decide what to fly (``control.Pilot`` does), speak the wire
protocol (``ardrone``/``link``) or look at pixels (``vision``).

Theory of operation
-------------------
Two nested task groups. The *core* group holds what lands the drone: the navdata link and the 30 Hz
command loop, whose ``produce(now)`` polls the pilot and turns its ``Decision`` into AT commands.
The *product* group, run inside the core by ``_supervise``, holds everything else: video, decoding,
the classifier pool, status and sd_notify, the scenario (when simulating), and the stop waiter.

- SIGTERM/SIGINT set an event. ``_supervise`` ends the product group, feeds ``ShutdownRequested``
  to the pilot, and waits (at most ``shutdown.land_timeout_s`` plus a margin) until the pilot says
  it is done; then the core group ends and the process exits 0. A second signal changes nothing.
- A product task that crashes is logged (``task_crashed``); the pilot lands exactly as for SIGTERM;
  the exit code is 1. A crash of a core task ends the process at once with exit code 1, after a
  last burst of land commands on a fresh socket.
- Keep-alive is earned: ``produce`` sends nothing (so the drone's own 2 s watchdog takes over) when
  a task is wedged: a heartbeat older than ``HEALTH_STALE_S``, or a classifier call running longer.
  A landing in progress is always sent.
"""

from __future__ import annotations

import asyncio
import contextlib
import functools
import json
import math
import os
import signal
import socket
import sys
import time
from collections import Counter, deque
from collections.abc import Callable
from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path
from typing import Any, ClassVar, TextIO

import cv2

from gesture_daemon.ardrone import at
from gesture_daemon.ardrone.at import AtCommand, AtEncoder
from gesture_daemon.ardrone.navdata import Navdata
from gesture_daemon.ardrone.pave import PaveFrame
from gesture_daemon.config import ConfigError, Settings, load_settings
from gesture_daemon.control.events import (
    ClassifierResult,
    ConfigReloaded,
    DroneStatus,
    OperatorRequest,
    ShutdownRequested,
    VideoFrameSeen,
)
from gesture_daemon.control.pilot import Decision, LedRequest, PictureRequest, Pilot
from gesture_daemon.errors import InternalError
from gesture_daemon.kept_list import KeptList
from gesture_daemon.link.command_loop import CommandLoop
from gesture_daemon.link.h264 import DecodedFrame, H264Decoder
from gesture_daemon.link.navdata_link import NavdataLink
from gesture_daemon.link.tello_link import TelloLink, TelloStateSide, TelloVideoSide
from gesture_daemon.link.tello_link import last_ditch_land as tello_last_ditch_land
from gesture_daemon.link.video_link import VideoLink
from gesture_daemon.logs import get_logger
from gesture_daemon.recorder.recorder import Recorder, record_root
from gesture_daemon.runmarker import own_marker_path, run_marker
from gesture_daemon.sdnotify import Notifier, WatchdogPinger
from gesture_daemon.stats import percentile
from gesture_daemon.telemetry import Telemetry
from gesture_daemon.vision.backends import make_recognizer
from gesture_daemon.vision.pipeline import Classified, ClassifierPool, FrameQueue

HEALTH_STALE_S = 3.0
"""A task whose heartbeat is older than this is wedged: the keep-alive and sd_notify stop."""

MAX_PAVE_BACKLOG = 90
"""PaVE frames waiting for the decoder; beyond this the oldest are dropped (3 s of video)."""

GIL_SWITCH_INTERVAL_S = 0.001
"""How often CPython hands the GIL to another thread (its default is 5 ms)."""

LAND_MARGIN_S = 2.0
"""Extra time past ``shutdown.land_timeout_s`` before the daemon gives up waiting for the pilot."""

_VIDEO_CODECS = {"h264_360p": 129, "h264_720p": 131}


class _Stop(Exception):
    """Ends a task group on purpose."""


@dataclass
class RunSummary:
    """What happened, printed at the end of a run."""

    started_s: float = 0.0
    ended_s: float = 0.0
    exit_code: int = 0
    reason: str = ""
    commands: Counter[str] = field(default_factory=Counter)
    refused: Counter[str] = field(default_factory=Counter)
    failsafes: KeptList = field(default_factory=KeptList)
    pictures: KeptList = field(default_factory=KeptList)
    phases: KeptList = field(default_factory=KeptList)

    def as_dict(self, daemon: Daemon) -> dict[str, Any]:
        """A JSON-able summary with the pipeline's counters and latencies."""
        lat = sorted(daemon.pool.stats.latencies_s) if daemon.pool else []
        work = sorted(daemon.pool.stats.process_s) if daemon.pool else []
        jitter = daemon.command_loop.period_stats()
        tick_work = daemon.command_loop.work_stats()
        simulated = daemon.simulator is not None and daemon.simulator.lockstep is not None

        def pct(q: float, values: list[float] = lat) -> float | None:
            value = percentile(values, 100.0 * q)
            return None if value is None else round(1000 * value, 1)

        def ms(value: float, count: int) -> float | None:
            return round(1000 * value, 2) if count else None

        return {
            "exit_code": self.exit_code,
            "reason": self.reason,
            "duration_s": round(self.ended_s - self.started_s, 1),
            "commands": dict(self.commands),
            "refused": dict(self.refused),
            "failsafes": self.failsafes.as_list(),
            "flight_phases": self.phases.as_list(),
            "frames": {
                "received": daemon.video.frames,
                "decoded": daemon.frames_decoded,
                "classified": daemon.pool.stats.classified if daemon.pool else 0,
                "dropped_queue": daemon.frame_queue.dropped,
                "dropped_stale": daemon.pool.stats.stale_dropped if daemon.pool else 0,
                "dropped_backlog": daemon.pave_dropped,
                "decode_errors": daemon.decoder.errors,
            },
            # "simulated": lockstep, where the periods and latencies are on the simulator's clock
            # (which stands while a frame is classified); "processing_ms" and "tick_work" are real.
            "clock": "simulated" if simulated else "real",
            "latency_ms": {"p50": pct(0.50), "p95": pct(0.95), "p99": pct(0.99)},
            "processing_ms": {"p50": pct(0.50, work), "p95": pct(0.95, work), "p99": pct(0.99, work)},
            "command_loop": {
                "ticks": daemon.command_loop.ticks,
                "period_p50_ms": ms(jitter.p50_s, jitter.count),
                "period_p99_ms": ms(jitter.p99_s, jitter.count),
                "tick_work_p50_ms": ms(tick_work.p50_s, tick_work.count),
                "tick_work_p99_ms": ms(tick_work.p99_s, tick_work.count),
            },
            "pictures": self.pictures.as_list(),
        }


class Narrator:
    """Readable progress lines for a person watching (``run --narrate``, used by ``make run``)."""

    _EVENTS: ClassVar[dict[str, str]] = {
        "gesture_recognized": "seen",
        "gesture_released": "released",
        "operator_lost": "operator lost",
        "command_accepted": "command",
        "command_rejected": "rejected",
        "flight_state_changed": "daemon phase",
        "failsafe_triggered": "FAILSAFE",
        "failsafe_cleared": "failsafe cleared",
        "picture_countdown_started": "countdown",
        "picture_saved": "picture",
        "shutdown_started": "shutdown",
    }

    def __init__(self, out: TextIO, t0: float) -> None:
        self._out = out
        self._t0 = t0

    def say(self, now: float, what: str, text: str) -> None:
        """Print one line: time since start, a tag, the text."""
        self._out.write(f"{now - self._t0:7.1f}s  {what:<16} {text}\n")
        self._out.flush()

    def event(self, now: float, name: str, fields: dict[str, Any]) -> None:
        """Narrate a structured event if it is one a person cares about."""
        tag = self._EVENTS.get(name)
        if tag is None or fields.get("reason") == "landing_latched":
            return  # the fist still held while the drone lands says nothing new
        keys = (
            "gesture",
            "command",
            "score",
            "distance_m",
            "held_s",
            "from_phase",
            "to_phase",
            "rule",
            "action",
            "reason",
            "countdown_s",
            "path",
        )
        parts = [f"{k}={fields[k]}" for k in keys if k in fields and fields[k] is not None]
        self.say(now, tag, " ".join(parts))


class Daemon:
    """The gesture daemon. ``await Daemon(settings).run()`` flies until stopped; returns the exit code."""

    def __init__(
        self,
        settings: Settings,
        *,
        config_path: Path | None = None,
        simulator: Any = None,
        narrate: TextIO | None = None,
        recognizer_factory: Callable[[], Any] | None = None,
        clock: Callable[[], float] = time.monotonic,
        notifier: Notifier | None = None,
    ) -> None:
        self.settings = settings
        self.config_path = config_path
        self.simulator = simulator
        self._clock = clock
        self.log = get_logger("daemon")
        self.notifier = notifier if notifier is not None else Notifier()
        self.summary = RunSummary()
        self.telemetry = Telemetry()
        self._narrator = Narrator(narrate, clock()) if narrate is not None else None
        self._recognizer_factory = recognizer_factory or self._default_recognizer_factory(settings)
        drone = settings.drone
        self.pilot = Pilot(settings)
        self.encoder = AtEncoder()
        # one clock for the links, the pilot and the age gate (a simulator's virtual one in lockstep)
        self.tello: TelloLink | None = None
        if drone.model == "tello":
            # The Tello's three parts have the AR.Drone links' shape (link/tello_link.py).
            self.tello = TelloLink.from_config(
                drone,
                decide=self._decide,
                healthy=self.healthy,
                on_status=self._on_status,
                on_frame=self._on_pave,
                clock=clock,
            )
            self.navdata: NavdataLink | TelloStateSide = self.tello.state
            self.command_loop: CommandLoop = self.tello.commands
            self.video: VideoLink | TelloVideoSide = self.tello.video
        else:
            self.navdata = NavdataLink.from_config(
                drone, on_navdata=self._on_navdata, on_bootstrap=self._on_bootstrap, clock=clock
            )
            self.command_loop = CommandLoop(
                drone.host,
                drone.at_port,
                drone.command_rate_hz,
                produce=self._produce,
                encoder=self.encoder,
                clock=clock,
            )
            self.video = VideoLink.from_config(drone, on_frame=self._on_pave, clock=clock)
        self.decoder = H264Decoder()
        self.frame_queue = FrameQueue(settings.video.frame_queue_size)
        self.pool: ClassifierPool | None = None
        self._pave_backlog: deque[tuple[PaveFrame, float]] = deque(maxlen=MAX_PAVE_BACKLOG)
        self._pave_event = asyncio.Event()
        self.pave_dropped = 0
        self.frames_decoded = 0
        self._last_frame: DecodedFrame | None = None
        self._latest_status: DroneStatus | None = None
        self._latest_nav: Navdata | None = None
        self._stop_event = asyncio.Event()
        self._stop_reason = ""
        self._reload_event = asyncio.Event()
        self._beats: dict[str, float] = {}
        self._oneshots: deque[AtCommand] = deque(maxlen=32)
        self._last_wire: tuple[bool, bool, tuple[float, ...] | None] | None = None
        self._last_decision: Decision | None = None
        self._decision_error: BaseException | None = None
        self._sim_last_event_t = -math.inf
        self.sim_track: deque[dict[str, Any]] = deque(maxlen=4000)
        if simulator is not None:  # the injected faults join the recording and the console
            simulator.relay_faults(self.telemetry.publish)
        self._sim_last_told: tuple[float, float, float] | None = None
        self._exit_code = 0
        self.console: Any = None
        if settings.console.enabled:
            from gesture_daemon.console import Console

            self.console = Console(
                settings, self.telemetry, self.operator_request, clock=clock, announce=self._announce_console
            )
        root = record_root(settings.record)
        self.recorder = (
            None
            if root is None
            else Recorder(self.telemetry, settings.record, root, clock, settings.model_dump(mode="json"))
        )

    # ------------------------------------------------------------------------------ set-up

    @staticmethod
    def _default_recognizer_factory(settings: Settings) -> Callable[[], Any]:
        # a partial of a class and a pydantic model pickles, so process workers can use it too
        return functools.partial(make_recognizer, settings.vision)

    def _pictures_dir(self) -> Path:
        folder = self.settings.pictures.dir
        state = os.environ.get("STATE_DIRECTORY")
        if not folder.is_absolute() and state:
            folder = Path(state.split(":")[0]) / folder
        return folder

    def _submit_drone_config(self) -> None:
        if not isinstance(self.navdata, NavdataLink):
            return  # a Tello has no CONFIG keys
        d = self.settings.drone
        keys: list[tuple[str, str, bool]] = [
            ("control:altitude_max", str(d.altitude_max_mm), False),
            ("control:outdoor", "TRUE" if d.outdoor else "FALSE", False),
            ("custom:session_id", d.session_id, False),
            ("custom:profile_id", d.profile_id, True),
            ("custom:application_id", d.application_id, True),
            ("control:euler_angle_max", f"{d.euler_angle_max_rad:f}", True),
            ("control:control_vz_max", f"{d.control_vz_max_mm_s:f}", True),
            ("control:control_yaw", f"{d.control_yaw_rad_s:f}", True),
            ("video:video_codec", str(_VIDEO_CODECS[d.video_codec]), True),
            ("video:codec_fps", str(d.video_fps), True),
        ]
        if self.navdata.demo and self.navdata.navdata_options is not None:
            # APPLI-category: the link's own bootstrap sends it before the session exists, where
            # the drone ignores it; inside the session, after CONFIG_IDS, it takes effect.
            keys.append(("general:navdata_options", str(self.navdata.navdata_options), True))
        for key, value, scoped in keys:
            self.navdata.submit_config(key, value, scoped=scoped)

    # ------------------------------------------------------------------------------ callbacks

    def _on_bootstrap(self, reason: str) -> None:
        self.log.info("drone_bootstrap", reason=reason)
        self._submit_drone_config()

    def _on_navdata(self, nav: Navdata, arrival_s: float) -> None:
        self._latest_nav = nav
        self.telemetry.publish("navdata", arrival_s, (nav, arrival_s))
        if isinstance(self.navdata, NavdataLink):
            self.telemetry.publish("navdata_raw", arrival_s, (self.navdata.latest_raw, arrival_s))
        demo = nav.demo
        if demo is None:
            status = DroneStatus.from_navdata(nav.state)
        else:
            status = DroneStatus.from_navdata(
                nav.state, demo.ctrl_state, float(demo.battery_pct), float(demo.altitude_mm)
            )
        self._on_status(status, arrival_s)

    def _on_status(self, status: DroneStatus, arrival_s: float) -> None:
        """A drone status from either drone's state stream: to the pilot."""
        if self._latest_status is None:
            self.log.info(
                "drone_found",
                flying=status.flying,
                ctrl_state=status.ctrl_state_name,
                battery_pct=status.battery_pct,
            )
        self._latest_status = status
        self.pilot.feed(status, arrival_s)

    def _on_pave(self, frame: PaveFrame, arrival_s: float) -> None:
        self.telemetry.publish("pave", arrival_s, (frame, arrival_s))
        if len(self._pave_backlog) == self._pave_backlog.maxlen:
            self.pave_dropped += 1
        self._pave_backlog.append((frame, arrival_s))
        self._pave_event.set()

    async def _on_classified(self, result: Classified) -> None:
        now = self._clock()
        det = result.detection
        self.telemetry.publish("classified", now, result)
        self.pilot.feed(
            ClassifierResult(
                frame_number=result.frame_number,
                gesture=None if det is None else det.gesture,
                score=0.0 if det is None else float(det.score),
                distance_m=None if det is None else float(det.distance_m),
                frame_age_s=now - result.arrival_s,
                bearing_deg=None if det is None else float(det.bearing_deg),
            ),
            now,
        )
        classified = getattr(self.simulator, "frame_classified", None)
        if classified is not None:  # lockstep: the in-process simulator's clock may run on
            classified(result.frame_number)

    def operator_request(self, request: OperatorRequest) -> None:
        """A person's hover or land from outside gestures (the console): to the pilot like any event."""
        self.pilot.feed(request, self._clock())

    def _announce_console(self, url: str) -> None:
        if self._narrator is not None:
            self._narrator.say(self._clock(), "console", url)

    # ------------------------------------------------------------------------------ the tick

    def _decide(self, now: float) -> Decision | None:
        """The pilot's decision for this tick, with its logs, LEDs and pictures (None: the pilot
        failed; the caller lands and the daemon ends)."""
        try:
            decision = self.pilot.poll(now)
        except Exception as err:  # a pilot bug: land with what we have, and end the daemon
            self._decision_error = err
            self._stop_event.set()
            return None
        self._last_decision = decision
        self._beats["command_loop"] = now
        self.telemetry.publish("decision", now, decision)
        self._emit_logs(decision, now)
        for led in decision.leds:
            led_command = self._led_command(led)  # logged on either drone (a Tello has no LEDs)
            if self.tello is None:
                self._oneshots.append(led_command)
        if decision.picture is not None:
            self._save_picture_soon(decision.picture, now)
        return decision

    def _produce(self, now: float) -> list[AtCommand]:
        """Called by the AR.Drone command loop every tick: what goes to the drone now."""
        decision = self._decide(now)
        if decision is None:
            return [at.ref(takeoff=False), at.hover()]
        if decision.ready and not decision.shutting_down and not (decision.keepalive and self.healthy(now)):
            return []  # withhold the keep-alive; queued CONFIGs stay queued for a healthy tick
        commands = self.navdata.pending_commands()
        if not decision.ready:
            return commands
        while self._oneshots:
            commands.append(self._oneshots.popleft())
        motion = decision.motion
        try:
            pcmd = at.hover() if motion is None else at.pcmd(*motion)
        except InternalError as err:
            self.log.error("command_invalid", error=str(err), motion=motion)
            pcmd = at.hover()
            motion = None
        commands.append(at.ref(takeoff=decision.takeoff_bit, emergency=decision.emergency_bit))
        commands.append(pcmd)
        # Logged when a bit or an axis changes by a step of 0.1: the centring yaw varies every tick.
        coarse = None if motion is None else tuple(round(v, 1) for v in motion)
        wire = (decision.takeoff_bit, decision.emergency_bit, coarse)
        if wire != self._last_wire:
            self._last_wire = wire
            self.log.info(
                "drone_command",
                takeoff_bit=decision.takeoff_bit,
                emergency_bit=decision.emergency_bit,
                pcmd="hover" if motion is None else [round(v, 3) for v in motion],
                phase=str(decision.phase),
                failsafe=str(decision.failsafe),
            )
        return commands

    def _led_command(self, led: LedRequest) -> AtCommand:
        self.log.info(
            "led_signal", anim=led.anim, freq_hz=led.freq_hz, duration_s=led.duration_s, reason=led.reason
        )
        return at.led(led.anim, led.freq_hz, led.duration_s)

    def _emit_logs(self, decision: Decision, now: float) -> None:
        for event in decision.log:
            event.emit(self.log)
            fields = dict(event.fields)
            if event.event == "command_accepted":
                self.summary.commands[str(fields.get("command"))] += 1
            elif event.event == "command_rejected":
                self.summary.refused[str(fields.get("command"))] += 1
            elif event.event == "failsafe_triggered":
                self.summary.failsafes.append(f"{fields.get('rule')}: {fields.get('action')}")
            elif event.event == "flight_state_changed":
                self.summary.phases.append(str(fields.get("to_phase")))
            self.telemetry.publish("event", now, (event.event, fields))
            if self._narrator is not None:
                self._narrator.event(now, event.event, fields)

    # ------------------------------------------------------------------------------ health

    def healthy(self, now: float | None = None) -> bool:
        """Every task made progress recently and no classifier call is stuck."""
        now = self._clock() if now is None else now
        for name, beat in self._beats.items():
            if name == "command_loop":
                continue
            if now - beat > HEALTH_STALE_S:
                return False
        if self.pool is not None:
            oldest = self.pool.oldest_in_flight_s()
            if oldest is not None and now - oldest > HEALTH_STALE_S:
                return False
        return self._decision_error is None

    def _loop_healthy(self) -> bool:
        now = self._clock()
        beat = self._beats.get("command_loop")
        return beat is not None and now - beat < HEALTH_STALE_S and self.healthy(now)

    # ------------------------------------------------------------------------------ tasks

    async def _decode_task(self) -> None:
        loop = asyncio.get_running_loop()
        skip = self.settings.video.skip_to_newest_idr
        while True:
            self._beats["decoder"] = self._clock()
            if not self._pave_backlog:
                self._pave_event.clear()
                with contextlib.suppress(TimeoutError):
                    async with asyncio.timeout(0.5):
                        await self._pave_event.wait()
                continue
            batch = list(self._pave_backlog)
            self._pave_backlog.clear()
            if skip and len(batch) > 1:
                frames = await loop.run_in_executor(None, self.decoder.decode_backlog, batch)
            else:
                frames = []
                for frame, arrival in batch:
                    frames.extend(await loop.run_in_executor(None, self.decoder.decode, frame, arrival))
            now = self._clock()
            for decoded in frames:
                self.frames_decoded += 1
                self._last_frame = decoded
                self.telemetry.publish("frame", now, decoded)
                self.frame_queue.put(decoded)
                self.pilot.feed(VideoFrameSeen(decoded.frame_number), now)

    async def _status_task(self) -> None:
        last_text = ""
        while True:
            now = self._clock()
            self._beats["status"] = now
            text = self.status_text()
            if text != last_text:
                self.notifier.status(text)
                last_text = text
            self._narrate_simulator(now)
            await asyncio.sleep(0.25)

    def _narrate_simulator(self, now: float) -> None:
        if self.simulator is None:
            return
        state = self.simulator.state()
        point = {
            "t_s": round(now - self.summary.started_s, 2),
            "clock_s": round(now, 3),  # the daemon's clock, as in the pilot's control_time_s
            "unix_s": round(time.time(), 3),
            "phase": state["phase"],
            "x_m": round(state["x_m"], 3),
            "y_m": round(state["y_m"], 3),
            "z_m": round(state["z_m"], 3),
            "operator_distance_m": round(state["operator_distance_m"], 3),
            "heading_deg": round(state.get("psi_deg", 0.0), 1),
            "operator_bearing_deg": round(state.get("operator_bearing_deg", 0.0), 1),
        }
        self.sim_track.append(point)
        if self._narrator is None:
            return
        where = (point["x_m"], point["operator_distance_m"], point["z_m"])
        if self._sim_last_told is None or max(abs(a - b) for a, b in zip(where, self._sim_last_told)) > 0.25:
            self._sim_last_told = where
            self._narrator.say(
                now,
                "drone at",
                f"x={where[0]:+.2f} m (right +), {where[1]:.2f} m from the operator, altitude {where[2]:.2f} m",
            )
        events = self.simulator.events
        fresh = [r for r in events if float(r.get("t_s", 0.0)) > self._sim_last_event_t]
        if fresh:
            self._sim_last_event_t = max(float(r.get("t_s", 0.0)) for r in fresh)
        for record in fresh:
            if record.get("event") == "sim_phase_changed":
                self._narrator.say(
                    now, "drone", f"{record.get('old')} -> {record.get('new')} ({record.get('reason')})"
                )
            elif record.get("event") == "sim_fault_started":
                self._narrator.say(now, "fault", str(record.get("fault")))
            elif record.get("event") == "sim_fault_ended":
                self._narrator.say(now, "fault over", str(record.get("fault")))

    def status_text(self) -> str:
        """The one-line STATUS= text for systemd."""
        d = self._last_decision
        s = self._latest_status
        link = "up" if self.navdata.link_up else "down"
        battery = "?" if s is None or s.battery_pct is None else f"{s.battery_pct:.0f}%"
        phase = "starting" if d is None else str(d.phase)
        last = "-" if d is None or d.last_command is None else str(d.last_command)
        video = "up" if self.video.connected else "down"
        return f"link={link} video={video} battery={battery} flight={phase} last={last}"

    async def _reload_task(self) -> None:
        while True:
            await self._reload_event.wait()
            self._reload_event.clear()
            self.reload()

    def reload(self) -> bool:
        """Re-read the config file (SIGHUP). A bad file is rejected and the old config kept."""
        if self.config_path is None:
            self.log.warning("config_reload_rejected", reason="started without a config file")
            return False
        self.notifier.reloading()
        try:
            new = load_settings(self.config_path)
        except ConfigError as err:
            self.log.error("config_reload_rejected", problems=[str(p) for p in err.problems])
            self.notifier.ready(self.status_text())
            return False
        restart_needed = [
            name
            for name in ("drone", "vision", "video", "simulator", "console")
            if getattr(new, name) != getattr(self.settings, name)
        ]
        self.settings = new
        self.pilot.feed(ConfigReloaded(new), self._clock())
        self.log.info("config_reload_applied", path=str(self.config_path), needs_restart=restart_needed)
        self.notifier.ready(self.status_text())
        return True

    async def _wait_stop(self) -> None:
        await self._stop_event.wait()
        # Stop the links by their own flags as well as by cancellation: a cancellation that lands
        # just as a read completes can be lost, and a lost one must not keep the daemon alive.
        self.video.stop()
        raise _Stop(self._stop_reason or "stop")

    async def _scenario_task(self) -> None:
        if self.simulator is None or getattr(self.simulator, "scenario", None) is None:
            return  # no scenario: the simulated operator shows nothing and the daemon runs until stopped
        await self.simulator.scenario_done.wait()
        self.log.info("scenario_ended")
        if self._narrator is not None:
            self._narrator.say(self._clock(), "scenario", "ended")
        self.request_stop("scenario_ended")

    def request_stop(self, reason: str) -> None:
        """Ask the daemon to land (if flying) and exit; repeated calls change nothing."""
        if self._stop_event.is_set():
            self.log.info("stop_repeated", reason=reason)
            return
        self._stop_reason = reason
        self._stop_event.set()

    # ------------------------------------------------------------------------------ pictures

    def _save_picture_soon(self, request: PictureRequest, now: float) -> None:
        frame = self._last_frame
        if frame is None:
            self.log.warning("picture_failed", reason="no video frame yet", gesture=request.gesture)
            return
        nav = self._latest_status
        meta = {
            "taken_utc": datetime.now(UTC).isoformat(),
            "frame_number": frame.frame_number,
            "drone_timestamp_ms": frame.drone_timestamp_ms,
            "gesture": request.gesture,
            "battery_pct": None if nav is None else nav.battery_pct,
            "altitude_m": None if nav is None else nav.altitude_m,
            "ctrl_state": None if nav is None else nav.ctrl_state_name,
        }
        task = asyncio.get_running_loop().run_in_executor(None, self._write_picture, frame, meta)
        task.add_done_callback(self._picture_written)

    def _write_picture(self, frame: DecodedFrame, meta: dict[str, Any]) -> str:
        folder = self._pictures_dir()
        folder.mkdir(parents=True, exist_ok=True)
        stamp = datetime.now(UTC).strftime("%Y%m%dT%H%M%S_%fZ")
        name = f"{stamp}_f{frame.frame_number:06d}_{meta['gesture']}"
        ok, data = cv2.imencode(
            ".jpg", frame.image, [cv2.IMWRITE_JPEG_QUALITY, self.settings.pictures.jpeg_quality]
        )
        if not ok:
            raise OSError("JPEG encoding failed")
        (folder / f"{name}.jpg").write_bytes(data.tobytes())
        (folder / f"{name}.json").write_text(json.dumps(meta, indent=2) + "\n")
        return str(folder / f"{name}.jpg")

    def _picture_written(self, fut: asyncio.Future[str]) -> None:
        try:
            path = fut.result()
        except Exception as err:
            self.log.error("picture_failed", reason=repr(err))
            return
        self.summary.pictures.append(path)
        self.log.info("picture_saved", path=path)
        if self._narrator is not None:
            self._narrator.event(self._clock(), "picture_saved", {"path": path})

    # ------------------------------------------------------------------------------ running

    def _install_signals(self) -> None:
        loop = asyncio.get_running_loop()
        for sig in (signal.SIGTERM, signal.SIGINT):
            loop.add_signal_handler(sig, self.request_stop, sig.name)
        loop.add_signal_handler(signal.SIGHUP, self._reload_event.set)
        loop.add_signal_handler(signal.SIGUSR1, self.dump_tasks)

    def dump_tasks(self) -> None:
        """SIGUSR1: log every asyncio task with where it is waiting (for a daemon that seems stuck)."""
        for task in asyncio.all_tasks():
            frames = task.get_stack(limit=8)
            where = [
                f"{f.f_code.co_filename.rsplit('/', 1)[-1]}:{f.f_lineno} {f.f_code.co_name}" for f in frames
            ]
            self.log.warning("task_dump", task=task.get_name(), done=task.done(), stack=where)

    def _remove_signals(self) -> None:
        loop = asyncio.get_running_loop()
        for sig in (signal.SIGTERM, signal.SIGINT, signal.SIGHUP, signal.SIGUSR1):
            loop.remove_signal_handler(sig)

    async def run(self) -> int:
        """Fly until stopped. Returns the process exit code."""
        self.summary.started_s = self._clock()
        # The classifier and decoder threads hold the GIL between OpenCV calls; a shorter switch
        # interval than CPython's 5 ms lets the command loop's tick in sooner (lower jitter).
        sys.setswitchinterval(GIL_SWITCH_INTERVAL_S)
        self.pool = ClassifierPool(
            self.frame_queue,
            self._recognizer_factory,
            self._on_classified,
            workers=self.settings.vision.workers,
            kind=self.settings.vision.worker_kind,
            max_age_s=self.settings.video.max_frame_age_s,
            clock=self._clock,
            fan_out=self.settings.vision.search_fan_out,
        )
        # Load the cascades once up front so a bad cascade is a start-up error, not a worker crash.
        self._recognizer_factory()
        await self.navdata.start()
        await self.command_loop.start()
        self._install_signals()
        self.notifier.ready(self.status_text())
        self.log.info(
            "daemon_started",
            drone=self.settings.drone.host,
            at_port=self.settings.drone.at_port,
            navdata_port=self.settings.drone.navdata_port,
            video_port=self.settings.drone.video_port,
            workers=self.settings.vision.workers,
            worker_kind=self.settings.vision.worker_kind,
        )
        drone = self.settings.drone
        with run_marker(drone.host, drone.at_port) as marker:
            if marker is None:
                self.log.warning("run_marker_unwritable", path=str(own_marker_path()))
            else:
                self.log.debug("run_marker_written", path=str(marker))
            try:
                async with asyncio.TaskGroup() as core:
                    core.create_task(self.navdata.run(), name="navdata")
                    core.create_task(self.command_loop.run(), name="command_loop")
                    core.create_task(self._supervise(), name="supervisor")
            except* _Stop:
                pass
            except* Exception as group:
                for err in group.exceptions:
                    self.log.error("task_crashed", group="core", error=repr(err))
                self._exit_code = 1
                await self._last_ditch_land()
            finally:
                self._remove_signals()
                self.navdata.close()
                self.command_loop.close()
        self.summary.ended_s = self._clock()
        self.summary.exit_code = self._exit_code
        self.summary.reason = self._stop_reason
        if self.recorder is not None:
            sim = self.simulator
            await self.recorder.close(
                {
                    "exit_code": self._exit_code,
                    "reason": self._stop_reason,
                    "simulator": sim is not None,
                    "lockstep": sim is not None and sim.lockstep is not None,
                }
            )
        self.log.info("daemon_stopped", exit_code=self._exit_code, reason=self._stop_reason)
        return self._exit_code

    async def _supervise(self) -> None:
        assert self.pool is not None
        pinger = WatchdogPinger(self.notifier, self._loop_healthy)
        try:
            async with asyncio.TaskGroup() as tg:
                tg.create_task(self.video.run(), name="video")
                tg.create_task(self._decode_task(), name="decoder")
                tg.create_task(self.pool.run(), name="classifiers")
                tg.create_task(self._status_task(), name="status")
                tg.create_task(self._reload_task(), name="reload")
                tg.create_task(pinger.run(), name="sd_watchdog")
                tg.create_task(self._scenario_task(), name="scenario")
                tg.create_task(self._wait_stop(), name="stop")
                if self.console is not None:
                    tg.create_task(self.console.run(), name="console")
                if self.recorder is not None:
                    tg.create_task(self.recorder.run(), name="recorder")
        except* _Stop:
            pass
        except* Exception as group:
            for err in group.exceptions:
                self.log.error("task_crashed", group="product", error=repr(err))
            self._exit_code = 1
            self._stop_reason = self._stop_reason or "task_crashed"
        if self._decision_error is not None:
            self.log.error("task_crashed", group="pilot", error=repr(self._decision_error))
            self._exit_code = 1
            self._stop_reason = "pilot_crashed"
            raise InternalError(f"pilot failed: {self._decision_error!r}")
        await self._land_and_finish()
        raise _Stop(self._stop_reason)

    async def _land_and_finish(self) -> None:
        now = self._clock()
        flying = self._latest_status is not None and self._latest_status.airborne
        self.notifier.stopping(
            f"landing ({self._stop_reason})" if flying else f"stopping ({self._stop_reason})"
        )
        self.log.info("shutdown_started", reason=self._stop_reason, flying=flying)
        if self._narrator is not None:
            self._narrator.event(now, "shutdown_started", {"reason": self._stop_reason})
        self.pilot.feed(ShutdownRequested(self._stop_reason), now)
        deadline = now + self.settings.shutdown.land_timeout_s + LAND_MARGIN_S
        while self._clock() < deadline:
            d = self._last_decision
            if d is not None and d.done:
                break
            if d is None and not self.pilot.ready:
                break
            await asyncio.sleep(0.05)
        landed = self._latest_status is None or self._latest_status.landed
        self._narrate_simulator(self._clock())  # the track ends with the drone as we leave it
        self.log.info("shutdown_finished", landed=landed, reason=self._stop_reason)

    async def _last_ditch_land(self) -> None:
        """The core died: blast land commands from a fresh socket for a moment."""
        d = self.settings.drone
        if self.tello is not None:
            await self._last_ditch_land_tello()
            return
        encoder = AtEncoder()
        try:
            with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as sock:
                for _ in range(int(2.0 * d.command_rate_hz)):
                    for dgram in encoder.encode([at.ref(takeoff=False), at.hover()], self._clock()):
                        sock.sendto(dgram, (d.host, d.at_port))
                    await asyncio.sleep(1.0 / d.command_rate_hz)
        except OSError as err:
            self.log.error("last_ditch_land_failed", error=str(err))

    async def _last_ditch_land_tello(self) -> None:
        d = self.settings.drone
        await tello_last_ditch_land(d.host, d.at_port, emergency=d.tello_last_ditch_emergency)

    def summary_dict(self) -> dict[str, Any]:
        """The run summary (counters, latencies, pictures; the simulated drone's track when simulating)."""
        out = self.summary.as_dict(self)
        if self.simulator is not None:
            out["simulator"] = {"track": list(self.sim_track)}
        return out
