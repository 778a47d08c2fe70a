"""The Tello behind the ``Drone`` interface: ``TelloLink`` and the shared decoding step.

Owns: building the ``TelloLink`` from the settings with the daemon's hooks, running its three parts
(state and commands in the core, video beside the decoder), the neutral ``DroneReport`` from its
state lines (speeds from ``vg*``, read as dm/s as the SDK guide says), and the last-ditch landing
(``tello_link.last_ditch_land``, from a fresh socket). Must not: speak the SDK itself (``TelloLink`` and ``tello/`` do: the decision's
intent becomes ``takeoff``/``land``/``emergency``/``rc`` there), decide what to fly.
"""

from __future__ import annotations

import asyncio
from collections.abc import Callable

from gesture_daemon.ardrone.pave import PaveFrame
from gesture_daemon.config import Settings
from gesture_daemon.control.events import DroneStatus
from gesture_daemon.control.pilot import Decision
from gesture_daemon.link.decoding import DecodePath
from gesture_daemon.link.neutral import DroneHooks, DroneReport, LinkFigures
from gesture_daemon.link.tello_link import TelloLink, last_ditch_land
from gesture_daemon.logs import get_logger

log = get_logger("link.tello_driver")


class TelloDriver:
    """One Tello (see the module docstring)."""

    model = "tello"

    def __init__(self, settings: Settings, hooks: DroneHooks, *, clock: Callable[[], float]) -> None:
        self.settings = settings
        self._hooks = hooks
        self._status: DroneStatus | None = None
        self.link = TelloLink.from_config(
            settings.drone,
            decide=hooks.decide,
            healthy=hooks.healthy,
            on_status=self._on_status,
            on_frame=self._on_frame,
            clock=clock,
        )
        self.decoding = DecodePath(
            hooks.on_picture,
            clock=clock,
            beat=lambda now: hooks.beat("decoder", now),
            skip_to_newest_idr=settings.video.skip_to_newest_idr,
        )

    async def start(self) -> None:
        await self.link.start()

    async def run(self) -> None:
        async with asyncio.TaskGroup() as tg:
            tg.create_task(self.link.state.run(), name="tello_state")
            tg.create_task(self.link.commands.run(), name="command_loop")

    async def run_video(self) -> None:
        async with asyncio.TaskGroup() as tg:
            tg.create_task(self.link.video.run(), name="video")
            tg.create_task(self.decoding.run(), name="decoder")

    def stop_video(self) -> None:
        self.link.video.stop()

    async def stop(self) -> None:
        self.link.video.stop()
        self.link.state.stop()
        self.link.commands.stop()
        self.link.close()

    def apply(self, decision: Decision | None, now: float) -> int:
        return self.link.apply(decision, now)

    def report(self) -> DroneReport:
        state = self.link.last_state
        velocity = None if state is None else (state.vgx / 10.0, state.vgy / 10.0, state.vgz / 10.0)
        return DroneReport.from_status(
            self.model,
            self._status,
            velocity_m_s=velocity,
            link_up=self.link.state.link_up,
            video_up=self.link.video.connected,
        )

    def figures(self) -> LinkFigures:
        loop = self.link.commands
        return LinkFigures(
            frames_received=self.link.frames,
            frames_decoded=self.decoding.decoded,
            dropped_backlog=self.decoding.dropped,
            decode_errors=self.decoding.decoder.errors,
            ticks=loop.ticks,
            period=loop.period_stats(),
            work=loop.work_stats(),
        )

    async def last_ditch_land(self) -> None:
        d = self.settings.drone
        await last_ditch_land(d.host, d.command_port, emergency=d.tello_last_ditch_emergency)

    def _on_status(self, status: DroneStatus, arrival_s: float) -> None:
        self._status = status
        self._hooks.on_status(status, arrival_s)

    def _on_frame(self, frame: PaveFrame, arrival_s: float) -> None:
        self._hooks.publish("pave", arrival_s, (frame, arrival_s))
        self.decoding.push(frame, arrival_s)
