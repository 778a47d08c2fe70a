"""The stream the daemon asks for, end to end: `drone.video_codec` and `drone.video_fps` go to the
drone as `video:video_codec` and `video:codec_fps` in the daemon's config session, the simulated
drone streams that, and the default recognizer flies on it (1280x720 frames at 15 frames/s here).
"""

from __future__ import annotations

import threading
from pathlib import Path
from typing import Any, ClassVar

import numpy as np

from gesture_daemon.vision.backends import make_recognizer
from gesture_daemon.vision.detection import Detection
from tests.guard import GUARD_S

from .harness import fly, settings_for


class ShapeSeen:
    """The real recognizer, remembering the shapes of the frames it was given (worker threads)."""

    shapes: ClassVar[set[tuple[int, ...]]] = set()
    lock: ClassVar[threading.Lock] = threading.Lock()

    def __init__(self, settings: Any) -> None:
        self._inner = make_recognizer(settings.vision)

    def recognize(self, frame: np.ndarray) -> Detection | None:
        with self.lock:
            self.shapes.add(frame.shape)
        return self._inner.recognize(frame)

    def __getattr__(self, name: str) -> Any:
        return getattr(self._inner, name)


async def test_720p_at_15_fps_is_requested_streamed_and_flown(tmp_path: Path) -> None:
    settings = settings_for(tmp_path, drone={"video_codec": "h264_720p", "video_fps": 15})
    scenario = {
        "start_on": "connect",
        "end": 16,
        "operator_distance_m": 1.5,
        # held until the drone is up: at 15 frames/s the 720p search's 95 views take up to 6 s
        "steps": [{"at": 1.0, "gesture": "palm", "hold": 7.0}, {"at": 10.0, "gesture": "fist", "hold": 3.0}],
    }
    ShapeSeen.shapes = set()
    seen: dict[str, Any] = {}

    async def during(sim: Any, daemon: Any) -> None:
        await sim.wait_for(lambda s: float(s.get("scenario_time_s") or 0.0) >= 5.0, GUARD_S)
        seen["codec"] = sim.drone.config.get("video:video_codec")
        seen["fps"] = sim.drone.config.get("video:codec_fps")
        seen["frames_at_5s"] = daemon.frames_decoded

    flight = await fly(
        tmp_path, scenario, settings=settings, recognizer_factory=lambda: ShapeSeen(settings), during=during
    )
    assert flight.exit_code == 0
    assert (seen["codec"], seen["fps"]) == ("131", "15")
    assert (720, 1280, 3) in ShapeSeen.shapes
    # 15 frames per simulated second (the first ones at 30 before the session's config lands)
    assert seen["frames_at_5s"] <= 6 * 15 + 15, seen
    accepted = flight.accepted()
    assert accepted[0] == "takeoff" and "land" in accepted, accepted
    assert flight.sim_phases()[-1] == "landed"
