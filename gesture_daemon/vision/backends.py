"""The one place that turns ``vision.backend`` into a recognizer.

Owns: choosing and building a backend (``make_recognizer``). Must not: hold recognition logic;
each backend lives in its own package (``vision.cascades``, ``vision.landmarks``). The backends are
imported only when chosen, so a command that never recognizes imports neither.
"""

from __future__ import annotations

from pathlib import Path

from gesture_daemon.config import VisionConfig
from gesture_daemon.vision.detection import Recognizer

BACKENDS = ("landmarks", "cascades")


def make_recognizer(
    config: VisionConfig, base_dir: Path | None = None, backend: str | None = None
) -> Recognizer:
    """A recognizer for ``backend`` (default: ``config.backend``); ``base_dir`` resolves relative paths.

    Picklable as ``functools.partial(make_recognizer, config, base_dir)``, for process workers.
    """
    name = backend or config.backend
    if name == "cascades":
        from gesture_daemon.vision.cascades.recognizer import Recognizer as CascadeRecognizer

        return CascadeRecognizer(config, base_dir)
    if name == "landmarks":
        from gesture_daemon.vision.landmarks.recognizer import LandmarkRecognizer

        return LandmarkRecognizer(config, base_dir)
    raise ValueError(f"unknown recognizer backend {name!r}; expected one of {', '.join(BACKENDS)}")
