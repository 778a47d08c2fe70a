"""The AR.Drone 2.0 behind the ``Drone`` interface: navdata, video and the 30 Hz AT command loop.

Owns: the three links (``NavdataLink``, ``VideoLink``, ``CommandLoop``) wired together, the pilot's
decisions turned into AT commands (``AT*REF`` from the intent, ``AT*PCMD`` from the motion, the LED
requests as ``AT*LED``, the queued CONFIGs of the navdata link), the drone's CONFIG keys sent at
every bootstrap, navdata turned into the pilot's ``DroneStatus`` and the neutral ``DroneReport``,
and the last-ditch landing from a fresh socket. The only place above ``ardrone/`` where AT commands
are built. Must not: decide what to fly (the ``Decision`` says it), look at pictures.

Decision → AT, every tick::

    None (the pilot failed)          REF land + hover
    keep-alive not earned            nothing (the drone's own 2 s watchdog hovers and lands it);
                                     a shutdown's landing is always sent
    not ready (no navdata yet)       the navdata link's queued commands only
    otherwise                        queued CONFIGs, LEDs, REF(take-off = intent airborne,
                                     emergency = intent EMERGENCY), PCMD(motion) or hover

A change of a bit or of an axis by a step of 0.1 is logged (``drone_command``).
"""

from __future__ import annotations

import asyncio
import socket
from collections import deque
from collections.abc import Callable

from gesture_daemon.ardrone import at
from gesture_daemon.ardrone.at import AtCommand, AtEncoder
from gesture_daemon.ardrone.navdata import Navdata
from gesture_daemon.ardrone.pave import PaveFrame
from gesture_daemon.config import Settings
from gesture_daemon.control.events import DroneStatus
from gesture_daemon.control.pilot import Decision, Intent
from gesture_daemon.errors import InternalError
from gesture_daemon.link.command_loop import CommandLoop
from gesture_daemon.link.decoding import DecodePath
from gesture_daemon.link.navdata_link import NavdataLink
from gesture_daemon.link.neutral import DroneHooks, DroneReport, LinkFigures
from gesture_daemon.link.video_link import VideoLink
from gesture_daemon.logs import get_logger

VIDEO_CODECS = {"h264_360p": 129, "h264_720p": 131}
"""``video:video_codec`` values for the configured codec names."""

LAST_LAND_S = 2.0
"""How long the last-ditch landing keeps sending."""

log = get_logger("link.ardrone")


class ArDroneDriver:
    """One AR.Drone 2.0 (see the module docstring)."""

    model = "ardrone2"

    def __init__(self, settings: Settings, hooks: DroneHooks, *, clock: Callable[[], float]) -> None:
        self.settings = settings
        self._hooks = hooks
        self._clock = clock
        drone = settings.drone
        self.encoder = AtEncoder()
        self.navdata = NavdataLink.from_config(
            drone, on_navdata=self._on_navdata, on_bootstrap=self._on_bootstrap, clock=clock
        )
        self.command_loop = CommandLoop(
            drone.host,
            drone.command_port,
            drone.command_rate_hz,
            produce=self._produce,
            encoder=self.encoder,
            clock=clock,
        )
        self.video = VideoLink.from_config(drone, on_frame=self._on_frame, clock=clock)
        self.decoding = DecodePath(
            hooks.on_picture,
            clock=clock,
            beat=lambda now: hooks.beat("decoder", now),
            skip_to_newest_idr=settings.video.skip_to_newest_idr,
        )
        self._oneshots: deque[AtCommand] = deque(maxlen=32)
        self._last_wire: tuple[bool, bool, tuple[float, ...] | None] | None = None
        self._status: DroneStatus | None = None
        self._velocity: tuple[float, float, float] | None = None

    # ---- the Drone interface ----------------------------------------------------------------------

    async def start(self) -> None:
        await self.navdata.start()
        await self.command_loop.start()

    async def run(self) -> None:
        async with asyncio.TaskGroup() as tg:
            tg.create_task(self.navdata.run(), name="navdata")
            tg.create_task(self.command_loop.run(), name="command_loop")

    async def run_video(self) -> None:
        async with asyncio.TaskGroup() as tg:
            tg.create_task(self.video.run(), name="video")
            tg.create_task(self.decoding.run(), name="decoder")

    def stop_video(self) -> None:
        self.video.stop()

    async def stop(self) -> None:
        self.video.stop()
        self.navdata.stop()
        self.command_loop.stop()
        self.navdata.close()
        self.command_loop.close()

    def apply(self, decision: Decision | None, now: float) -> int:
        return self.command_loop.send_now(self._commands(decision, now))

    def report(self) -> DroneReport:
        return DroneReport.from_status(
            self.model,
            self._status,
            velocity_m_s=self._velocity,
            link_up=self.navdata.link_up,
            video_up=self.video.connected,
        )

    def figures(self) -> LinkFigures:
        return LinkFigures(
            frames_received=self.video.frames,
            frames_decoded=self.decoding.decoded,
            dropped_backlog=self.decoding.dropped,
            decode_errors=self.decoding.decoder.errors,
            ticks=self.command_loop.ticks,
            period=self.command_loop.period_stats(),
            work=self.command_loop.work_stats(),
        )

    async def last_ditch_land(self) -> None:
        d = self.settings.drone
        encoder = AtEncoder()
        try:
            with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as sock:
                for _ in range(int(LAST_LAND_S * d.command_rate_hz)):
                    for dgram in encoder.encode([at.ref(takeoff=False), at.hover()], self._clock()):
                        sock.sendto(dgram, (d.host, d.command_port))
                    await asyncio.sleep(1.0 / d.command_rate_hz)
        except OSError as err:
            log.error("last_ditch_land_failed", error=str(err))

    # ---- decisions to AT --------------------------------------------------------------------------

    def _produce(self, now: float) -> list[AtCommand]:
        return self._commands(self._hooks.decide(now), now)

    def _commands(self, decision: Decision | None, now: float) -> list[AtCommand]:
        if decision is None:
            return [at.ref(takeoff=False), at.hover()]
        for led in decision.leds:
            self._oneshots.append(at.led(led.anim, led.freq_hz, led.duration_s))
        if (
            decision.ready
            and not decision.shutting_down
            and not (decision.keepalive and self._hooks.healthy(now))
        ):
            return []  # withhold the keep-alive; queued CONFIGs and LEDs stay queued for a healthy tick
        commands = self.navdata.pending_commands()
        if not decision.ready:
            return commands
        while self._oneshots:
            commands.append(self._oneshots.popleft())
        motion = decision.motion
        try:
            pcmd = at.hover() if motion is None else at.pcmd(*motion)
        except InternalError as err:
            log.error("command_invalid", error=str(err), motion=motion)
            pcmd = at.hover()
            motion = None
        takeoff, emergency = decision.intent.airborne, decision.intent is Intent.EMERGENCY
        commands.append(at.ref(takeoff=takeoff, emergency=emergency))
        commands.append(pcmd)
        coarse = None if motion is None else tuple(round(v, 1) for v in motion)
        wire = (takeoff, emergency, coarse)
        if wire != self._last_wire:
            self._last_wire = wire
            log.info(
                "drone_command",
                intent=str(decision.intent),
                takeoff_bit=takeoff,
                emergency_bit=emergency,
                pcmd="hover" if motion is None else [round(v, 3) for v in motion],
                phase=str(decision.phase),
                failsafe=str(decision.failsafe),
            )
        return commands

    # ---- what the drone says ----------------------------------------------------------------------

    def _on_bootstrap(self, reason: str) -> None:
        log.info("drone_bootstrap", reason=reason)
        self._submit_drone_config()

    def _submit_drone_config(self) -> None:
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
            ("video:video_codec", str(VIDEO_CODECS[d.video_codec]), True),
            ("video:codec_fps", str(d.video_fps), True),
        ]
        if self.navdata.demo and self.navdata.navdata_options is not None:
            # APPLI-category: the link's own bootstrap sends it before the session exists, where
            # the drone ignores it; inside the session, after CONFIG_IDS, it takes effect.
            keys.append(("general:navdata_options", str(self.navdata.navdata_options), True))
        for key, value, scoped in keys:
            self.navdata.submit_config(key, value, scoped=scoped)

    def _on_navdata(self, nav: Navdata, arrival_s: float) -> None:
        self._hooks.publish("navdata", arrival_s, (nav, arrival_s))
        self._hooks.publish("navdata_raw", arrival_s, (self.navdata.latest_raw, arrival_s))
        demo = nav.demo
        if demo is None:
            status = DroneStatus.from_navdata(nav.state)
        else:
            status = DroneStatus.from_navdata(
                nav.state, demo.ctrl_state, float(demo.battery_pct), float(demo.altitude_mm)
            )
            self._velocity = (demo.vx_mm_s / 1000.0, demo.vy_mm_s / 1000.0, demo.vz_mm_s / 1000.0)
        self._status = status
        self._hooks.on_status(status, arrival_s)

    def _on_frame(self, frame: PaveFrame, arrival_s: float) -> None:
        self._hooks.publish("pave", arrival_s, (frame, arrival_s))
        self.decoding.push(frame, arrival_s)
