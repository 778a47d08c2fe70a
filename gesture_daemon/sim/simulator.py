"""The simulated AR.Drone 2.0 as one object: servers, physics tick, scenario and faults.

Owns: binding the four endpoints (AT UDP, navdata UDP, video TCP, control TCP; port 0 picks free
ports), the fixed-step tick (``TICK_HZ``, 200 Hz like the drone's control loop) that steps
``SimDrone``, expires faults, walks the scenario and sends navdata at the drone's rate, applying
injected faults, and the public API used by the CLI and by tests. ``lockstep=True`` runs it on the
virtual clock of ``sim/lockstep.py`` (a daemon in the same process then uses ``sim.clock`` and calls
``sim.frame_classified``). Must not: share state with the
daemon except over the wire; interpret AT commands (``sim/drone.py``) or encode video
(``sim/video_server.py``).

Usage::

    sim = Simulator(settings, scenario, SimPorts.free())
    await sim.start()            # sim.ports now holds the bound ports
    ...                          # a client talks to 127.0.0.1:sim.ports.at / .navdata / .video / .control
    sim.state()                  # snapshot dict: phase, x_m/y_m/z_m, velocities, battery_pct, flags, ...
    sim.inject(Wind(speed_m_s=2.0, duration=3.0))
    await sim.run_scenario()     # until the scenario's end (immediately if there is none)
    await sim.stop()

Scenario time starts, depending on the scenario's ``start_on``, at ``start()`` (``start``), at the first
AT or navdata datagram (``connect``) or when the drone first leaves the floor (``takeoff``).
"""

from __future__ import annotations

import asyncio
import contextlib
import math
import threading
import time
from collections import OrderedDict
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt
from pydantic import TypeAdapter

from gesture_daemon.config import Settings
from gesture_daemon.errors import InternalError, UserInputError
from gesture_daemon.sim import faults as _faults
from gesture_daemon.sim.at_server import AtServer
from gesture_daemon.sim.control_server import ControlServer
from gesture_daemon.sim.drone import SimDrone, SimEvents
from gesture_daemon.sim.faults import (
    ActiveFaults,
    Battery,
    Emergency,
    Fault,
    Reboot,
    TcpDrop,
)
from gesture_daemon.sim.lockstep import Lockstep
from gesture_daemon.sim.navdata_server import NavdataServer
from gesture_daemon.sim.scenario import Scenario, ScenarioClock
from gesture_daemon.sim.video_encoder import VideoMode, mode_for_codec
from gesture_daemon.sim.video_server import FPS, CameraView, FrameSource, VideoServer
from gesture_daemon.synth.live import OperatorCamera

TICK_HZ = 200
MAX_STEPS_PER_TICK = 40  # after a long stall, do not replay more than 0.2 s of physics at once

_FAULT_ADAPTER: TypeAdapter[Any] = TypeAdapter(Fault)


@dataclass(frozen=True)
class SimPorts:
    """The simulator's ports (0 = pick a free one at ``start``)."""

    at: int = 5556
    navdata: int = 5554
    video: int = 5555
    control: int = 5559

    @classmethod
    def free(cls) -> SimPorts:
        return cls(0, 0, 0, 0)

    @classmethod
    def from_settings(cls, settings: Settings) -> SimPorts:
        d = settings.drone
        return cls(d.command_port, d.state_port, d.video_port, d.control_port)

    @classmethod
    def parse(cls, text: str) -> SimPorts:
        """``AT,NAVDATA,VIDEO[,CONTROL]``, e.g. ``5556,5554,5555,5559``; ``UserInputError`` if bad."""
        parts = [p.strip() for p in text.split(",")]
        if len(parts) not in (3, 4):
            raise UserInputError(f"--ports: got {text!r}; expected AT,NAVDATA,VIDEO[,CONTROL]")
        try:
            nums = [int(p, 10) for p in parts]
        except ValueError:
            raise UserInputError(f"--ports: got {text!r}; expected integers") from None
        if any(not 0 <= n <= 65535 for n in nums):
            raise UserInputError(f"--ports: got {text!r}; expected ports in 0..65535")
        if len(nums) == 3:
            nums.append(5559)
        return cls(*nums)


def operator_style(settings: Settings) -> str:
    """The operator's hand style (``synth.hand.STYLES``): the look the configured backend was built
    for. The shipped cascades were trained on the stylized renders and do not see the realistic
    little finger; the landmark backend reads the realistic hands."""
    return "stylized" if settings.vision.backend == "cascades" else "realistic"


class _LockedCamera:
    """An ``OperatorCamera`` one render at a time: a closing stream's last render (in the executor)
    may still run when the next client's first one starts, and the camera's caches are not shared
    across threads otherwise."""

    def __init__(self, camera: OperatorCamera) -> None:
        self.camera = camera
        self._lock = threading.Lock()

    def frame(
        self,
        gesture: str,
        lighting: str,
        background: str,
        distance_m: float,
        t_s: float,
        bearing_deg: float = 0.0,
    ) -> npt.NDArray[np.uint8]:
        with self._lock:
            return self.camera.frame(gesture, lighting, background, distance_m, t_s, bearing_deg)


CAMERAS_KEPT = 2
"""Operator cameras kept for reuse, one per picture size (the AR.Drone's 360p and 720p)."""


def _default_camera_factory(seed: int, style: str = "realistic") -> Callable[[int, int], FrameSource]:
    """One ``OperatorCamera`` per picture size, shared by every video client: a reconnect (a dropped
    TCP stream, a daemon restart) reuses the rendered backdrops and sprites instead of rendering
    them again. At most ``CAMERAS_KEPT`` sizes are kept, the least recently used dropped first."""
    cameras: OrderedDict[tuple[int, int], FrameSource] = OrderedDict()

    def make(width: int, height: int) -> FrameSource:
        key = (width, height)
        camera = cameras.pop(key, None) or _LockedCamera(OperatorCamera(width, height, seed, style=style))
        cameras[key] = camera
        while len(cameras) > CAMERAS_KEPT:
            cameras.popitem(last=False)
        return camera

    return make


class Simulator:
    """A simulated AR.Drone 2.0 on real sockets.

    ``settings``: the ``simulator`` section (bind address, PaVE header size, seed) and, when ``ports``
    is None, the ``drone.*_port`` values. ``scenario``: what the operator shows and which faults
    strike (None: nothing shown, no faults; ``set_gesture`` and ``inject`` still work).
    ``camera_factory(width, height)``: the front camera's picture source (default
    ``synth.live.OperatorCamera`` with ``simulator.seed``). ``com_watchdog_bit_s``: silence after
    which state bit 30 is set (default ``sim.drone.COM_WATCHDOG_BIT_S``).
    """

    def __init__(
        self,
        settings: Settings,
        scenario: Scenario | None = None,
        ports: SimPorts | None = None,
        *,
        camera_factory: Callable[[int, int], FrameSource] | None = None,
        com_watchdog_bit_s: float | None = None,
        lockstep: Lockstep | bool = False,
    ) -> None:
        self.settings = settings
        if lockstep is True:
            lockstep = Lockstep()
        self.lockstep: Lockstep | None = lockstep or None
        self.scenario = scenario
        self._requested_ports = ports if ports is not None else SimPorts.from_settings(settings)
        self._ports: SimPorts | None = None
        self._camera_factory = camera_factory or _default_camera_factory(
            settings.simulator.seed, operator_style(settings)
        )
        self._com_watchdog_bit_s = com_watchdog_bit_s
        self._events = SimEvents()
        self._faults = ActiveFaults(seed=settings.simulator.seed)
        self._drone: SimDrone | None = None
        self._at: AtServer | None = None
        self._navdata: NavdataServer | None = None
        self._video: VideoServer | None = None
        self._control: ControlServer | None = None
        self._transports: list[asyncio.BaseTransport] = []
        self._tick_task: asyncio.Task[None] | None = None
        self._clock: ScenarioClock | None = ScenarioClock(scenario) if scenario is not None else None
        self._scenario_t0: float | None = None
        self._scenario_done = asyncio.Event()
        self._scene: tuple[str, str, str] = (
            "none",
            scenario.lighting if scenario else "well",
            scenario.background if scenario else "clear",
        )
        self._sim_time = 0.0
        self._next_navdata = 0.0
        self._streaming = False
        self._started = False
        self._stopping = False
        self._reboot_pending = False
        self._events.listeners.append(self._on_event)

    # ---- public API -------------------------------------------------------------------------------

    def relay_faults(self, publish: Callable[[str, float, Any], None]) -> None:
        """Hand each fault's start and end (``sim_fault_started`` / ``sim_fault_ended`` with the
        fault's fields) to ``publish(kind, t_s, (event, fields))`` as it happens, on the loop: a
        daemon flying this simulator in process records and shows which faults were injected."""

        def relay(record: dict[str, Any]) -> None:
            if record.get("event") in ("sim_fault_started", "sim_fault_ended"):
                fields = {k: v for k, v in record.items() if k not in ("event", "t_s")}
                publish("event", float(record["t_s"]), (str(record["event"]), fields))

        self._events.listeners.append(relay)

    @property
    def ports(self) -> SimPorts:
        """The bound ports (after ``start``)."""
        if self._ports is None:
            raise InternalError("Simulator.ports read before start()")
        return self._ports

    @property
    def events(self) -> list[dict[str, Any]]:
        """The simulator's state log, oldest first (bounded)."""
        return self._events.as_list()

    @property
    def scenario_done(self) -> asyncio.Event:
        """Set when the scenario reached its end (at once when there is no scenario)."""
        return self._scenario_done

    @property
    def drone(self) -> SimDrone:
        if self._drone is None:
            raise InternalError("Simulator.drone read before start()")
        return self._drone

    def _now(self) -> float:
        return asyncio.get_running_loop().time()

    @property
    def clock(self) -> Callable[[], float]:
        """The clock a daemon flying this simulator in process must use (virtual in lockstep)."""
        return self.lockstep.now if self.lockstep is not None else time.monotonic

    def frame_classified(self, frame_number: int) -> None:
        """The in-process daemon fed this video frame's result to its pilot (lockstep runs on)."""
        if self.lockstep is not None:
            self.lockstep.frame_classified(frame_number)

    async def start(self) -> None:
        """Bind every endpoint and start the tick."""
        if self._started:
            return
        loop = asyncio.get_running_loop()
        if self.lockstep is not None:
            self.lockstep.install(loop)  # from here on loop.time() is the virtual clock
        now = loop.time()
        host = self.settings.simulator.bind
        self._drone = self._make_drone(now)
        try:
            self._ports = await self._bind(loop, host, self._requested_ports)
        except OSError as err:
            await self._close_endpoints()
            raise UserInputError(f"simulator cannot bind on {host}: {err.strerror or err}") from None
        self._sim_time = now
        self._next_navdata = now
        self._started = True
        self._events.emit("sim_started", now, host=host, **self._ports.__dict__)
        if self._clock is None:
            self._scenario_done.set()
        elif self._clock.scenario.start_on == "start":
            self._start_scenario(now)
        self._tick_task = asyncio.create_task(self._tick_loop(), name="sim-tick")

    def _make_drone(self, now: float) -> SimDrone:
        """The firmware and body this simulator runs (the Tello simulator makes its own)."""
        kwargs = self._body_kwargs()
        if self._com_watchdog_bit_s is not None:
            kwargs["com_watchdog_bit_s"] = self._com_watchdog_bit_s
        return SimDrone(self._events, now=now, **kwargs)

    def _body_kwargs(self) -> dict[str, Any]:
        """Where the body starts and its battery, from the scenario."""
        sc = self.scenario
        return {
            "start_distance_m": sc.operator_distance_m if sc else 2.0,
            "battery_pct": sc.battery_pct if sc else 100.0,
        }

    async def _bind(self, loop: asyncio.AbstractEventLoop, host: str, req: SimPorts) -> SimPorts:
        """Bind every endpoint; returns the bound ports (``OSError`` when one cannot bind)."""
        at_t, at_p = await loop.create_datagram_endpoint(
            lambda: AtServer(
                self._on_at,
                drop=self._faults.drop_at,
                delay_s=lambda: self._faults.delay_s("at"),
                offline=self._faults.rebooting,
            ),
            local_addr=(host, req.at),
        )
        self._transports.append(at_t)
        self._at = at_p
        nd_t, nd_p = await loop.create_datagram_endpoint(
            lambda: NavdataServer(
                self._on_trigger,
                drop=self._faults.drop_navdata,
                delay_s=lambda: self._faults.delay_s("navdata"),
            ),
            local_addr=(host, req.navdata),
        )
        self._transports.append(nd_t)
        self._navdata = nd_p
        self._video = VideoServer(
            view=self._camera_view,
            mode=self._video_mode,
            fps=self._video_fps,
            camera_factory=self._camera_factory,
            faults=self._faults,
            offline=self._faults.rebooting,
            boot_s=lambda: self.drone.boot_s,
            emit=self._emit_now,
            header_size=self.settings.simulator.video_header_size,
            gate=self.lockstep,
        )
        video_port = await self._video.start(host, req.video)
        self._control = ControlServer(self._emit_now)
        control_port = await self._control.start(host, req.control)
        return SimPorts(
            at=int(at_t.get_extra_info("sockname")[1]),
            navdata=int(nd_t.get_extra_info("sockname")[1]),
            video=video_port,
            control=control_port,
        )

    async def stop(self) -> None:
        """Close every endpoint and stop the tick."""
        if not self._started or self._stopping:
            return
        self._stopping = True
        if self._tick_task is not None:
            self._tick_task.cancel()
            with contextlib.suppress(asyncio.CancelledError):
                await self._tick_task
        await self._close_endpoints()
        self._events.emit("sim_stopped", self._now(), **self._lockstep_counts())
        if self.lockstep is not None:
            self.lockstep.uninstall()
        self._started = False
        self._stopping = False

    def _lockstep_counts(self) -> dict[str, Any]:
        ls = self.lockstep
        if ls is None:
            return {}
        return {
            "lockstep_frames_gated": ls.frames_gated,
            "lockstep_frames_released": ls.frames_released,
            "lockstep_timeouts": ls.timeouts,
            "lockstep_paused_s": round(ls.paused_s, 3),
        }

    async def _close_endpoints(self) -> None:
        if self._video is not None:
            await self._video.close()
        if self._control is not None:
            await self._control.close()
        for t in self._transports:
            t.close()
        self._transports.clear()

    async def run_scenario(self) -> None:
        """Wait until the scenario has ended (returns at once without a scenario)."""
        await self._scenario_done.wait()

    def state(self) -> dict[str, Any]:
        """A snapshot of the simulated drone and its surroundings."""
        now = self._now()
        wind = self._faults.wind_m_s()
        snap = self.drone.snapshot(now, motor_fault=self._faults.motor_fault(), wind_m_s=math.hypot(*wind))
        v = self._video
        snap.update(
            gesture=self._scene[0],
            lighting=self._scene[1],
            background=self._scene[2],
            wind_m_s=wind,
            faults=[f.model_dump() for f in self._faults.active()],
            rebooting=self._faults.rebooting(),
            navdata_client=self._navdata.client if self._navdata else None,
            navdata_sent=self._navdata.sent if self._navdata else 0,
            navdata_dropped=self._navdata.dropped if self._navdata else 0,
            video_connected=v.connected if v else False,
            video_frames_sent=v.frames_sent if v else 0,
            video_idr_sent=v.idr_sent if v else 0,
            video_frames_dropped=v.frames_dropped if v else 0,
            video_frames_corrupted=v.frames_corrupted if v else 0,
            control_clients=self._control.clients if self._control else 0,
            scenario_time_s=self.scenario_time_s(),
            scenario_done=self._scenario_done.is_set(),
            lockstep=self.lockstep is not None,
            **self._lockstep_counts(),
        )
        return snap

    def scenario_time_s(self) -> float | None:
        if self._scenario_t0 is None:
            return None
        return self._now() - self._scenario_t0

    def set_gesture(self, gesture: str, lighting: str | None = None, background: str | None = None) -> None:
        """Change what the operator shows (for tests and interactive use; scenarios do it by steps)."""
        _g, light, bg = self._scene
        self._scene = (gesture, lighting or light, background or bg)
        self._events.emit(
            "sim_scene_changed",
            self._now(),
            gesture=gesture,
            lighting=self._scene[1],
            background=self._scene[2],
        )

    def inject(self, fault: Any) -> None:
        """Start a fault now (a ``sim.faults`` model or a dict with a ``fault`` key)."""
        if not self._started:
            raise InternalError("Simulator.inject called before start()")
        f: _faults.AnyFault = (
            fault if isinstance(fault, _faults.AnyFault) else _FAULT_ADAPTER.validate_python(fault)
        )
        now = self._now()
        self._events.emit("sim_fault_started", now, level="warning", **f.model_dump())
        drone = self.drone
        if isinstance(f, TcpDrop):
            if f.channel in ("video", "all") and self._video is not None:
                self._video.drop_client("tcp_drop")
            if f.channel in ("control", "all") and self._control is not None:
                self._control.drop_clients()
        elif isinstance(f, Battery):
            drone.model.set_battery(f.level_pct)
        elif isinstance(f, Emergency):
            drone.emergency("fault", now)
        elif isinstance(f, Reboot):
            self._begin_reboot(now)
        self._faults.start(f, now)

    async def wait_for(self, predicate: Callable[[dict[str, Any]], bool], timeout_s: float) -> dict[str, Any]:
        """Poll ``state()`` every tick until ``predicate`` holds; ``TimeoutError`` after ``timeout_s``."""
        loop = asyncio.get_running_loop()
        deadline = loop.time() + timeout_s
        while True:
            snap = self.state()
            if predicate(snap):
                return snap
            if loop.time() >= deadline:
                raise TimeoutError(
                    f"simulator state did not match within {timeout_s} s (phase {snap['phase']})"
                )
            await asyncio.sleep(1.0 / TICK_HZ)

    # ---- wiring -----------------------------------------------------------------------------------

    def _emit_now(self, event: str, fields: dict[str, Any]) -> None:
        self._events.emit(event, self._now(), **fields)

    def _on_event(self, record: dict[str, Any]) -> None:
        if (
            record["event"] == "sim_phase_changed"
            and record.get("new") == "takeoff"
            and self._clock is not None
            and self._scenario_t0 is None
            and self._clock.scenario.start_on == "takeoff"
        ):
            self._start_scenario(float(record["t_s"]))

    def _start_scenario(self, now: float) -> None:
        self._scenario_t0 = now
        self._events.emit(
            "sim_scenario_started", now, start_on=self._clock.scenario.start_on if self._clock else None
        )

    def _maybe_connect_start(self, now: float) -> None:
        if (
            self._clock is not None
            and self._scenario_t0 is None
            and self._clock.scenario.start_on == "connect"
        ):
            self._start_scenario(now)

    def _on_at(self, data: bytes, now: float) -> None:
        self._maybe_connect_start(now)
        drone = self.drone
        drone.handle_datagram(data, now)
        while drone.control_outbox and self._control is not None:
            blob = drone.control_outbox.popleft()
            n = self._control.send(blob)
            self._events.emit("sim_config_dump_sent", now, bytes=len(blob), clients=n)

    def _on_trigger(self, addr: tuple[Any, ...], data: bytes, now: float) -> None:
        if self._faults.rebooting():
            if self._navdata is not None:
                self._navdata.forget_client()
            return
        self._maybe_connect_start(now)
        value = int.from_bytes(data[:4].ljust(4, b"\x00"), "little", signed=True)
        if not self._streaming:
            self._events.emit(
                "sim_navdata_client", now, peer=f"{addr[0]}:{addr[1]}", trigger=data.hex(), value=value
            )
        self._streaming = True

    def _video_mode(self) -> VideoMode:
        return mode_for_codec(self.drone.config.get_int("video:video_codec", 129))

    def _video_fps(self) -> int:
        return self.drone.config.get_int("video:codec_fps", FPS)

    def _camera_view(self) -> CameraView:
        m = self.drone.model
        g, light, bg = self._scene
        return CameraView(g, light, bg, m.operator_distance_m(), math.degrees(m.operator_bearing_rad()))

    def _begin_reboot(self, now: float) -> None:
        self.drone.reboot(now)
        self._reboot_pending = True
        if self._video is not None:
            self._video.drop_client("reboot")
        if self._control is not None:
            self._control.drop_clients()
        if self._navdata is not None:
            self._navdata.forget_client()
        self._streaming = False

    # ---- the tick ---------------------------------------------------------------------------------

    async def _tick_loop(self) -> None:
        loop = asyncio.get_running_loop()
        dt = 1.0 / TICK_HZ
        next_tick = loop.time()
        while True:
            now = loop.time()
            try:
                self._tick(now, dt)
            except InternalError:
                raise
            except Exception as exc:  # a bug in the simulator must be loud, never a silent dead tick
                self._events.emit("sim_tick_failed", now, level="error", error=repr(exc))
                raise
            next_tick += dt
            if next_tick < now:
                next_tick = now + dt
            await asyncio.sleep(max(0.0, next_tick - loop.time()))

    def _tick(self, now: float, dt: float) -> None:
        drone = self.drone
        for ended in self._faults.expire(now):
            self._events.emit("sim_fault_ended", now, fault=getattr(ended, "fault", "?"))
            if isinstance(ended, Reboot) and not self._faults.rebooting():
                drone.reboot(now)
                self._reboot_pending = False
                self._events.emit("sim_rebooted", now)
        self._advance_scenario(now)
        wind = self._faults.wind_m_s()
        motor = self._faults.motor_fault()
        steps = 0
        while self._sim_time + dt <= now and steps < MAX_STEPS_PER_TICK:
            self._sim_time += dt
            steps += 1
            if not self._faults.rebooting():
                drone.step(dt, self._sim_time, wind_m_s=wind, motor_fault=motor)
        if self._sim_time + dt <= now:
            self._sim_time = now  # dropped time after a long stall: the body does not jump
        self._telemetry(now, wind, motor)

    def _telemetry(self, now: float, wind: tuple[float, float], motor: bool) -> None:
        """Send navdata when it is due (the Tello simulator sends its state lines instead)."""
        drone = self.drone
        nd = self._navdata
        if nd is None or self._faults.rebooting():
            return
        if not nd.streaming(now, drone.link.last_command_s):
            if self._streaming:
                self._streaming = False
                nd.forget_client()
                self._events.emit("sim_navdata_stopped", now, reason="client_idle")
            self._next_navdata = now
            return
        if now >= self._next_navdata:
            period = drone.navdata_period_s()
            nd.send(drone.navdata_packet(now, motor_fault=motor, wind_m_s=math.hypot(*wind)))
            self._next_navdata += period
            if self._next_navdata < now - period:
                self._next_navdata = now + period

    def _advance_scenario(self, now: float) -> None:
        clock = self._clock
        if clock is None or self._scenario_t0 is None or self._scenario_done.is_set():
            return
        t = now - self._scenario_t0
        scene, _steps, due = clock.advance(t)
        if (scene.gesture, scene.lighting, scene.background) != self._scene:
            self._scene = (scene.gesture, scene.lighting, scene.background)
            self._events.emit(
                "sim_scene_changed",
                now,
                gesture=scene.gesture,
                lighting=scene.lighting,
                background=scene.background,
                scenario_t_s=round(t, 3),
            )
        if scene.in_front:
            self.drone.model.operator_in_front(scene.operator_distance_m)
            m = self.drone.model
            self._events.emit(
                "sim_operator_moved", now, distance_m=round(m.operator_distance_m(), 3), in_front=True
            )
        elif scene.operator_distance_m is not None:
            self.drone.model.move_operator(scene.operator_distance_m)
            self._events.emit("sim_operator_moved", now, distance_m=scene.operator_distance_m)
        for f in due:
            self.inject(f)
        if clock.finished():
            self._scenario_done.set()
            self._events.emit("sim_scenario_ended", now, scenario_t_s=round(t, 3))
