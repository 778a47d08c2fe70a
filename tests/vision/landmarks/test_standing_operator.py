"""The operator standing between gestures, hands down, as the simulator draws them: no gesture.

The commonest frame a drone sees is its operator with the hands down. The landmark models read the
small face on its neck as an open hand (presence above 0.9) at some distances and the rules call it
a palm; the face veto drops such a find (and the shape classifier rejects it too), so the video
path reports nothing.
"""

from __future__ import annotations

import pytest

from gesture_daemon.config import LandmarksConfig, VisionConfig
from gesture_daemon.synth.live import OperatorCamera
from gesture_daemon.vision.landmarks.recognizer import LandmarkRecognizer

FRAMES = 200  # more than one pass of the search schedule (its position is shared by the process)


def _reported(veto: bool, distance_m: float, decision: str = "both") -> list[str]:
    cam = OperatorCamera(640, 360, seed=7)
    landmarks = LandmarksConfig(face_veto=veto, decision=decision)
    rec = LandmarkRecognizer(VisionConfig(backend="landmarks", landmarks=landmarks))
    out = []
    for i in range(FRAMES):
        d = rec.recognize(cam.frame("none", "well_lit", "clear", distance_m, i / 30))
        if d is not None:
            out.append(d.gesture)
    return out


@pytest.mark.parametrize("distance_m", [1.5, 2.5])
def test_an_operator_with_the_hands_down_is_no_gesture(distance_m: float) -> None:
    assert _reported(True, distance_m) == []


def test_without_the_face_veto_the_rules_read_the_face_as_a_palm() -> None:
    """What the veto is for (and that the standing operator really shows a face to the models): the
    rules alone take the face for a palm; the face veto drops it before any decision."""
    assert "palm" in _reported(False, 2.5, decision="rules")
    assert _reported(True, 2.5, decision="rules") == []


def test_the_camera_can_still_show_an_empty_picture() -> None:
    cam = OperatorCamera(640, 360, seed=7)
    standing = cam.frame("none", "well_lit", "clear", 1.5, 0.0)
    absent = cam.frame("absent", "well_lit", "clear", 1.5, 0.0)
    empty_room = cam.frame("absent", "well_lit", "clear", 3.0, 0.0)
    assert abs(absent.astype(int) - empty_room.astype(int)).mean() < 3.0  # nobody: distance is moot
    assert abs(standing.astype(int) - absent.astype(int)).mean() > 5.0  # somebody is standing there
