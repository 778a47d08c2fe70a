"""The simulator shows the operator in the look the configured recognizer backend was built for."""

from __future__ import annotations

from gesture_daemon.config import Settings, VisionConfig
from gesture_daemon.sim.simulator import operator_style


def test_cascades_see_the_stylized_operator_landmarks_the_realistic_one() -> None:
    assert operator_style(Settings(vision=VisionConfig(backend="cascades"))) == "stylized"
    assert operator_style(Settings(vision=VisionConfig(backend="landmarks"))) == "realistic"
