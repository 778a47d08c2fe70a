"""The console's state model and overlay, fed what the daemon publishes."""

from __future__ import annotations

import numpy as np

from gesture_daemon.config import Settings
from gesture_daemon.console.overlay import LANDMARK_BGR, draw_overlay
from gesture_daemon.console.state import ConsoleState
from gesture_daemon.telemetry import Item
from gesture_daemon.vision.detection import Detection
from tests.console.conftest import classified, frame, landed_decision
from tests.control.test_pilot import flying_timeline


def event(t: float, name: str, **fields: object) -> Item:
    return Item("event", t, (name, fields))


def test_hold_progress_toward_take_off_on_the_ground() -> None:
    s = ConsoleState(Settings())
    s.apply(Item("decision", 1.0, landed_decision()))
    assert s.hold(1.0) is None
    s.apply(event(10.0, "gesture_recognized", gesture="palm", episode=1))
    hold = s.hold(10.25)
    assert hold is not None
    assert hold["command"] == "takeoff" and hold["progress"] == 0.25 and hold["remaining_s"] == 0.75
    assert s.hold(11.5)["progress"] == 1.0  # type: ignore[index]
    s.apply(event(11.6, "gesture_released", gesture="palm", held_s=1.6))
    assert s.hold(11.7) is None


def test_hold_in_the_air_uses_the_flying_table() -> None:
    tl = flying_timeline()
    s = ConsoleState(Settings())
    s.apply(Item("decision", 1.0, tl.last))
    s.apply(event(20.0, "gesture_recognized", gesture="palm", episode=3))
    hold = s.hold(21.0)
    assert hold is not None and hold["command"] == "picture" and hold["progress"] == 0.5
    s.apply(event(21.0, "gesture_recognized", gesture="fist", episode=4))
    assert s.hold(21.5)["command"] == "land"  # type: ignore[index]
    s.apply(event(21.6, "operator_lost", gesture="fist", held_s=0.6))
    assert s.hold(21.7) is None


def test_commands_failsafes_and_frames_in_the_snapshot() -> None:
    s = ConsoleState(Settings())
    s.apply(Item("decision", 1.0, landed_decision()))
    s.apply(event(2.0, "command_accepted", command="takeoff", gesture="palm", phase="landed"))
    s.apply(
        event(3.0, "command_rejected", command="land", gesture=None, source="console", reason="not_flying")
    )
    for n in (1, 2, 5):
        s.apply(Item("frame", 3.0 + n / 10, frame(n)))
    s.apply(Item("classified", 3.6, classified(5)))
    snap = s.snapshot(4.0)
    assert snap["phase"] == "landed"
    assert snap["last_accepted"] == {
        "command": "takeoff",
        "gesture": "palm",
        "source": "gesture",
        "phase": "landed",
        "ago_s": 2.0,
    }
    assert snap["last_refused"]["reason"] == "not_flying" and snap["last_refused"]["source"] == "console"
    assert snap["frames"]["decoded"] == 3 and snap["frames"]["missing"] == 2
    assert snap["frames"]["classified"] == 1 and snap["frames"]["not_classified"] == 2
    assert snap["operator_distance_m"] == 1.4 and snap["detection"]["gesture"] == "palm"
    assert snap["video"]["up"] is True and snap["link"]["up"] is False  # no navdata yet
    assert snap["failsafes"] == [] and snap["battery_pct"] is None


def test_landmarks_are_drawn_when_the_backend_has_them() -> None:
    img = np.full((360, 640, 3), 128, np.uint8)
    pts = tuple((300.0 + 5 * i, 200.0 - 4 * i, 0.0) for i in range(21))
    with_marks = draw_overlay(img, Detection("fist", (280, 100, 120, 120), 0.9, 1.0, landmarks=pts))
    without = draw_overlay(img, Detection("fist", (280, 100, 120, 120), 0.9, 1.0))
    x, y = round(pts[10][0]), round(pts[10][1])
    assert tuple(int(v) for v in with_marks[y, x]) == LANDMARK_BGR
    assert tuple(int(v) for v in without[y, x]) == (128, 128, 128)
    assert (draw_overlay(img, None) == img).all() and (img == 128).all()  # the frame itself is untouched
