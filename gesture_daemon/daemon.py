"""The daemon: one asyncio process that flies the drone by the operator's gestures.

Owns: wiring the parts together (the drone's driver from ``link.drone.open_drone``, the frame path,
the pilot, the console, the recorder), the two task groups, SIGHUP reloads, the keep-alive health
rule, sd_notify status lines. Must not: decide what to fly (``control.Pilot`` does), know which
drone flies or speak its protocol (the driver in ``link/`` does), look at pixels (``vision``),
sequence start-up, signals and the landing wait (``lifecycle``), save pictures (``pictures``), count
the summary (``summary``) or narrate (``narrator``).

Theory of operation
-------------------
Two nested task groups. The *core* group holds what lands the drone: the driver's ``run()`` (its
state stream and its command loop, which each tick asks ``_decide(now)`` for the pilot's decision and
applies it). The *product* group, run inside the core by ``_supervise``, holds everything else: the
driver's video and decoder, the classifier pool, status and sd_notify, the scenario (when
simulating), and the stop waiter.

- SIGTERM/SIGINT set an event. ``_supervise`` ends the product group, feeds ``ShutdownRequested``
  to the pilot, and waits (at most ``shutdown.land_timeout_s`` plus a margin) until the pilot says
  it is done; then the core group ends and the process exits 0. A second signal changes nothing.
- A product task that crashes is logged (``task_crashed``); the pilot lands exactly as for SIGTERM;
  the exit code is 1. A crash of a core task ends the process at once with exit code 1, after the
  driver's last-ditch landing on a fresh socket.
- Keep-alive is earned: the driver sends nothing (so the drone's own watchdog takes over) when
  ``healthy(now)`` is false: a heartbeat older than ``HEALTH_STALE_S``, or a classifier call running
  longer. A shutdown's landing is always sent.
"""

from __future__ import annotations

import asyncio
import functools
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any, TextIO

from gesture_daemon.config import ConfigError, Settings, load_settings
from gesture_daemon.control.events import ConfigReloaded, DroneStatus, OperatorRequest, ShutdownRequested
from gesture_daemon.control.pilot import Decision, LedRequest, Pilot
from gesture_daemon.errors import InternalError
from gesture_daemon.frame_path import FramePath
from gesture_daemon.lifecycle import Signals, start_up, wait_for_pilot
from gesture_daemon.link.drone import Drone, DroneHooks, open_drone
from gesture_daemon.logs import get_logger
from gesture_daemon.narrator import Narrator, SimTrack
from gesture_daemon.pictures import PictureTaker
from gesture_daemon.recorder.recorder import Recorder, record_root
from gesture_daemon.runmarker import own_marker_path, run_marker
from gesture_daemon.sdnotify import Notifier, WatchdogPinger
from gesture_daemon.summary import RunSummary
from gesture_daemon.telemetry import Telemetry
from gesture_daemon.vision.backends import make_recognizer

HEALTH_STALE_S = 3.0
"""A task whose heartbeat is older than this is wedged: the keep-alive and sd_notify stop."""

GIL_SWITCH_INTERVAL_S = 0.001
"""How often CPython hands the GIL to another thread (its default is 5 ms)."""


class _Stop(Exception):
    """Ends a task group on purpose."""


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
        self._sim_track = None if simulator is None else SimTrack(simulator, self._narrator, clock())
        if simulator is not None:  # the injected faults join the recording and the console
            simulator.relay_faults(self.telemetry.publish)
        self.pilot = Pilot(settings)
        self.frames = FramePath(
            settings,
            recognizer_factory or self._default_recognizer_factory(settings),
            self.pilot.feed,
            self.telemetry,
            clock=clock,
            on_classified=getattr(simulator, "frame_classified", None),
        )
        self._pictures = PictureTaker(lambda: self.settings, self._picture_saved)
        # one clock for the driver, the pilot and the age gate (a simulator's virtual one in lockstep)
        self.drone: Drone = open_drone(
            settings,
            DroneHooks(
                decide=self._decide,
                healthy=self.healthy,
                on_status=self._on_status,
                on_picture=self.frames.on_picture,
                beat=self._beat,
                publish=self.telemetry.publish,
            ),
            clock=clock,
        )
        self._latest_status: DroneStatus | None = None
        self._stop_event = asyncio.Event()
        self._stop_reason = ""
        self._reload_event = asyncio.Event()
        self._signals = Signals(self.request_stop, self._reload_event.set)
        self._beats: dict[str, float] = {}
        self._last_decision: Decision | None = None
        self._decision_error: BaseException | None = None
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

    @staticmethod
    def _default_recognizer_factory(settings: Settings) -> Callable[[], Any]:
        # a partial of a class and a pydantic model pickles, so process workers can use it too
        return functools.partial(make_recognizer, settings.vision)

    @property
    def frames_decoded(self) -> int:
        """Pictures the driver decoded so far."""
        return self.drone.figures().frames_decoded

    # ------------------------------------------------------------------------------ callbacks

    def _on_status(self, status: DroneStatus, arrival_s: float) -> None:
        """A drone status from the driver: to the pilot."""
        if self._latest_status is None:
            self.log.info(
                "drone_found",
                model=self.settings.drone.model,
                flying=status.flying,
                ctrl_state=status.ctrl_state_name,
                battery_pct=status.battery_pct,
            )
        self._latest_status = status
        self.pilot.feed(status, arrival_s)

    def _beat(self, name: str, now: float) -> None:
        self._beats[name] = now

    def operator_request(self, request: OperatorRequest) -> None:
        """A person's hover or land from outside gestures (the console): to the pilot like any event."""
        self.pilot.feed(request, self._clock())

    def _announce_console(self, url: str) -> None:
        if self._narrator is not None:
            self._narrator.say(self._clock(), "console", url)

    def _picture_saved(self, path: str) -> None:
        self.summary.pictures.append(path)
        if self._narrator is not None:
            self._narrator.event(self._clock(), "picture_saved", {"path": path})

    # ------------------------------------------------------------------------------ the tick

    def _decide(self, now: float) -> Decision | None:
        """The pilot's decision for this tick, with its logs, LEDs and pictures (None: the pilot
        failed; the driver lands and the daemon ends)."""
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
            self._log_led(led)  # logged on either drone; the driver shows it if the drone can
        if decision.picture is not None:
            self._pictures.take(decision.picture, self.frames.last_picture, self.drone.report())
        return decision

    def _log_led(self, led: LedRequest) -> None:
        self.log.info(
            "led_signal", anim=led.anim, freq_hz=led.freq_hz, duration_s=led.duration_s, reason=led.reason
        )

    def _emit_logs(self, decision: Decision, now: float) -> None:
        for event in decision.log:
            event.emit(self.log)
            fields = dict(event.fields)
            self.summary.count(event.event, fields)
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
        oldest = self.frames.oldest_in_flight_s()
        if oldest is not None and now - oldest > HEALTH_STALE_S:
            return False
        return self._decision_error is None

    def _loop_healthy(self) -> bool:
        now = self._clock()
        beat = self._beats.get("command_loop")
        return beat is not None and now - beat < HEALTH_STALE_S and self.healthy(now)

    # ------------------------------------------------------------------------------ tasks

    async def _status_task(self) -> None:
        last_text = ""
        while True:
            now = self._clock()
            self._beats["status"] = now
            text = self.status_text()
            if text != last_text:
                self.notifier.status(text)
                last_text = text
            if self._sim_track is not None:
                self._sim_track.sample(now)
            await asyncio.sleep(0.25)

    def status_text(self) -> str:
        """The one-line STATUS= text for systemd."""
        d = self._last_decision
        r = self.drone.report()
        link = "up" if r.link_up else "down"
        battery = "?" if r.battery_pct is None else f"{r.battery_pct:.0f}%"
        phase = "starting" if d is None else str(d.phase)
        last = "-" if d is None or d.last_command is None else str(d.last_command)
        video = "up" if r.video_up else "down"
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
        # Stop the video by its own flag as well as by cancellation: a cancellation that lands just
        # as a read completes can be lost, and a lost one must not keep the daemon alive.
        self.drone.stop_video()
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

    # ------------------------------------------------------------------------------ running

    async def run(self) -> int:
        """Fly until stopped. Returns the process exit code."""
        self.summary.started_s = self._clock()
        if self._sim_track is not None:
            self._sim_track.started_s = self.summary.started_s
        # The classifier and decoder threads hold the GIL between OpenCV calls; a shorter switch
        # interval than CPython's 5 ms lets the command loop's tick in sooner (lower jitter).
        sys.setswitchinterval(GIL_SWITCH_INTERVAL_S)
        await start_up(self.frames, self.drone, self._signals, self.notifier, self.status_text)
        drone = self.settings.drone
        self.log.info(
            "daemon_started",
            drone=drone.host,
            model=drone.model,
            command_port=drone.command_port,
            state_port=drone.state_port,
            video_port=drone.video_port,
            workers=self.settings.vision.workers,
            worker_kind=self.settings.vision.worker_kind,
        )
        with run_marker(drone.host, drone.command_port) as marker:
            if marker is None:
                self.log.warning("run_marker_unwritable", path=str(own_marker_path()))
            else:
                self.log.debug("run_marker_written", path=str(marker))
            try:
                async with asyncio.TaskGroup() as core:
                    core.create_task(self.drone.run(), name="drone")
                    core.create_task(self._supervise(), name="supervisor")
            except* _Stop:
                pass
            except* Exception as group:
                for err in group.exceptions:
                    self.log.error("task_crashed", group="core", error=repr(err))
                self._exit_code = 1
                await self.drone.last_ditch_land()
            finally:
                self._signals.remove()
                await self.drone.stop()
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
        pinger = WatchdogPinger(self.notifier, self._loop_healthy)
        try:
            async with asyncio.TaskGroup() as tg:
                tg.create_task(self.drone.run_video(), name="video")
                tg.create_task(self.frames.run(), name="classifiers")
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
        await wait_for_pilot(
            self.pilot,
            lambda: self._last_decision,
            clock=self._clock,
            land_timeout_s=self.settings.shutdown.land_timeout_s,
        )
        landed = self._latest_status is None or self._latest_status.landed
        if self._sim_track is not None:
            self._sim_track.sample(self._clock())  # the track ends with the drone as we leave it
        self.log.info("shutdown_finished", landed=landed, reason=self._stop_reason)

    def summary_dict(self) -> dict[str, Any]:
        """The run summary (counters, latencies, pictures; the simulated drone's track when simulating)."""
        simulated = self.simulator is not None and self.simulator.lockstep is not None
        pool = self.frames.pool
        out = self.summary.as_dict(
            self.drone.figures(),
            None if pool is None else pool.stats,
            dropped_queue=self.frames.queue.dropped,
            simulated=simulated,
        )
        if self._sim_track is not None:
            out["simulator"] = {"track": list(self._sim_track.points)}
        return out
