"""Shared material for the landmark backend's tests: the fetched models (``make models``) and the
repository's few hands-real photographs (``tests/data/hands-real``, Apache-2.0, see its NOTICE.md)."""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np
import pytest

from gesture_daemon.config import VisionConfig
from gesture_daemon.vision.landmarks.recognizer import LandmarkRecognizer

ROOT = Path(__file__).resolve().parents[3]
HANDS_REAL = ROOT / "tests" / "data" / "hands-real"


@dataclass(frozen=True)
class Photo:
    path: Path
    label: str
    box: tuple[int, int, int, int]
    session: str

    def image(self) -> np.ndarray:
        img = cv2.imread(str(self.path))
        assert img is not None, self.path
        return img


def photos() -> list[Photo]:
    """Single-hand photographs of the training sessions (never the held-out ones)."""
    csv_path = HANDS_REAL / "annotations.csv"
    assert csv_path.is_file(), f"{csv_path} is part of the repository"
    rows: dict[str, list[dict[str, str]]] = {}
    with csv_path.open(newline="") as f:
        for row in csv.DictReader(f):
            rows.setdefault(row["file"], []).append(row)
    out = []
    for file, group in rows.items():
        if len(group) != 1 or group[0]["session"] in ("1528664299.56", "16", "26", "96"):
            continue
        r = group[0]
        out.append(
            Photo(
                HANDS_REAL / file,
                r["label"],
                (int(r["x"]), int(r["y"]), int(r["w"]), int(r["h"])),
                r["session"],
            )
        )
    return out


def pick(label: str, n: int) -> list[Photo]:
    """The first ``n`` photographs of ``label`` (the subset is already spread over the full set)."""
    chosen = [p for p in photos() if p.label == label][:n]
    assert len(chosen) == n
    return chosen


@pytest.fixture(scope="session")
def recognizer() -> LandmarkRecognizer:
    return LandmarkRecognizer(VisionConfig(backend="landmarks"))
