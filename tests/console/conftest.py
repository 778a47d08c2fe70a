"""A real console on a loopback socket, fed by a real ``Telemetry`` with real frames and decisions."""

from __future__ import annotations

import asyncio
import time
from collections.abc import AsyncIterator, Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pytest

from gesture_daemon.config import Settings, parse_settings
from gesture_daemon.console import Console
from gesture_daemon.control import DroneStatus, OperatorRequest, Pilot
from gesture_daemon.control.events import CTRL_LANDED
from gesture_daemon.link.h264 import DecodedFrame
from gesture_daemon.telemetry import Telemetry
from gesture_daemon.vision.detection import Detection
from gesture_daemon.vision.pipeline import Classified
from tests.guard import GUARD_S

BOX = (200, 100, 80, 90)


def frame(n: int) -> DecodedFrame:
    """A grey 640x360 frame with a darker square where the 'hand' is."""
    img = np.full((360, 640, 3), 128, np.uint8)
    x, y, w, h = BOX
    img[y + 10 : y + h - 10, x + 10 : x + w - 10] = 60
    return DecodedFrame(img, n, n * 33, time.monotonic(), n % 15 == 0)


def classified(n: int, landmarks: Any = None) -> Classified:
    det = Detection("palm", BOX, 0.87, 1.4, landmarks=landmarks)
    now = time.monotonic()
    return Classified(n, now, now, now, det)


def landed_decision(pilot: Pilot | None = None) -> Any:
    pilot = pilot or Pilot(Settings())
    pilot.feed(DroneStatus(flying=False, ctrl_state=CTRL_LANDED, battery_pct=77.0, altitude_m=0.0), 1.0)
    return pilot.poll(1.0)


@dataclass
class Running:
    console: Console
    telemetry: Telemetry
    requests: list[OperatorRequest]
    url: str
    origin: str
    frames_published: int = 0
    tasks: list[asyncio.Task[Any]] = field(default_factory=list)

    def publish_frames(self, period_s: float = 0.02, landmarks: Any = None) -> None:
        """Keep publishing frames and their detections, like the daemon does, until the test ends."""

        async def loop() -> None:
            while True:
                self.frames_published += 1
                n = self.frames_published
                self.telemetry.publish("frame", time.monotonic(), frame(n))
                self.telemetry.publish("classified", time.monotonic(), classified(n, landmarks))
                await asyncio.sleep(period_s)  # the frame source's pace, not a wait for a result

        self.tasks.append(asyncio.create_task(loop()))


async def until(pred: Callable[[], bool], timeout_s: float = GUARD_S) -> None:
    """Wait for ``pred`` (checked every loop turn); fail after ``timeout_s``."""
    async with asyncio.timeout(timeout_s):
        while not pred():
            await asyncio.sleep(0.01)


StartConsole = Callable[..., Any]


@pytest.fixture
async def start_console() -> AsyncIterator[StartConsole]:
    running: list[tuple[asyncio.Task[None], Running]] = []

    async def start(record: dict[str, Any] | None = None, **console: Any) -> Running:
        settings = parse_settings(
            {"console": {"enabled": True, "bind": "127.0.0.1:0", **console}, "record": record or {}}
        )
        tel = Telemetry()
        requests: list[OperatorRequest] = []
        c = Console(settings, tel, requests.append)
        task = asyncio.create_task(c.run())
        await until(lambda: c.started.is_set() or task.done())
        assert c.url is not None, "console did not start"
        port = int(c.url.rstrip("/").rsplit(":", 1)[1])
        r = Running(c, tel, requests, f"http://127.0.0.1:{port}", f"http://127.0.0.1:{port}")
        running.append((task, r))
        return r

    yield start
    for task, r in running:
        for t in [*r.tasks, task]:
            t.cancel()
        await asyncio.gather(*r.tasks, task, return_exceptions=True)
