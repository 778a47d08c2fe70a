"""The landmark backend's distance on the simulator's camera: the same for every gesture.

The distance comes from the hand's own size (its palm in 3D against the model's world points), so a
renderer that draws one hand whatever it shows gives one distance whatever it shows. Issue #13: the
realistic look used to scale every gesture's *box* to the hand height, which drew a sideways go hand
twice as large as the open one; its distance read 0.56 of the truth (0.84 m at 1.5 m), which
weakened the orbit's distance hold and would have set off the too-close back-off near 1 m.
"""

from __future__ import annotations

import statistics

import pytest

from gesture_daemon.synth.live import OperatorCamera
from gesture_daemon.vision.landmarks.recognizer import LandmarkRecognizer

TRUE_M = 1.5


def _distances(recognizer: LandmarkRecognizer, camera: OperatorCamera, gesture: str) -> list[float]:
    # still images (the whole search, no memory): what the video path's search finds first depends
    # on where the process-wide search schedule stands, which other tests move
    out = []
    for k in range(6):
        d = recognizer.recognize_full(camera.frame(gesture, "well_lit", "clear", TRUE_M, 0.5 + k / 7.0))
        if d is not None and d.gesture == gesture:
            out.append(d.distance_m)
    return out


@pytest.mark.parametrize("seed", [7, 0])  # 7: the simulator's default scene
def test_go_reads_the_distance_the_palm_reads(recognizer: LandmarkRecognizer, seed: int) -> None:
    camera = OperatorCamera(640, 360, seed=seed, style="realistic")
    medians = {}
    for gesture in ("palm", "go", "fist"):
        got = _distances(recognizer, camera, gesture)
        assert len(got) >= 4, (gesture, got)
        medians[gesture] = statistics.median(got)
    for m in medians.values():
        assert 0.8 * TRUE_M < m < 1.4 * TRUE_M, medians
    assert 0.8 < medians["go"] / medians["palm"] < 1.25, medians
    assert 0.8 < medians["fist"] / medians["palm"] < 1.25, medians
