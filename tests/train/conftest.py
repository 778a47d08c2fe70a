"""Synthetic data for the trainer tests: a drawn 'lollipop' object on textured backgrounds.

The object (a bright disc with a dark hole and a stem) is simple enough for a few stages to learn;
backgrounds are blurred noise with random rectangles and lines, textured enough to pass the
detector's variance gate in most places.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np
import pytest


def background(rng: np.random.Generator, h: int, w: int) -> np.ndarray:
    img = rng.normal(128, 40, (h // 4 + 1, w // 4 + 1)).clip(0, 255).astype(np.uint8)
    img = cv2.resize(img, (w, h), interpolation=cv2.INTER_LINEAR)
    for _ in range(14):
        c = int(rng.integers(0, 256))
        x, y = int(rng.integers(0, w)), int(rng.integers(0, h))
        if rng.random() < 0.3:  # distractors: discs and rings without the object's hole and stem
            r = int(rng.integers(4, 20))
            cv2.circle(img, (x, y), r, c, -1 if rng.random() < 0.5 else max(1, r // 3))
        elif rng.random() < 0.5:
            cv2.rectangle(img, (x, y), (x + int(rng.integers(5, 60)), y + int(rng.integers(5, 60))), c, -1)
        else:
            end = (int(rng.integers(0, w)), int(rng.integers(0, h)))
            cv2.line(img, (x, y), end, c, int(rng.integers(1, 5)))
    return img


def draw_object(rng: np.random.Generator, img: np.ndarray, x: int, y: int, s: int) -> None:
    c = int(rng.integers(190, 256))
    d = int(rng.integers(0, 60))
    cx, cy = x + s // 2, y + s * 2 // 5
    cv2.circle(img, (cx, cy), int(s * 0.35), c, -1)
    cv2.circle(img, (cx, cy), int(s * 0.15), d, -1)
    half = max(1, s // 12)
    cv2.rectangle(img, (cx - half, cy + int(s * 0.3)), (cx + half, y + s - 1), c, -1)


def draw_other(rng: np.random.Generator, img: np.ndarray, x: int, y: int, s: int) -> None:
    """A different object: a bright cross."""
    c = int(rng.integers(190, 256))
    t = max(2, s // 6)
    cv2.rectangle(img, (x, y + s // 2 - t), (x + s - 1, y + s // 2 + t), c, -1)
    cv2.rectangle(img, (x + s // 2 - t, y), (x + s // 2 + t, y + s - 1), c, -1)


@dataclass(frozen=True)
class ShapeData:
    root: Path
    info: Path
    bg: Path
    test_images: list[tuple[np.ndarray, tuple[int, int, int, int]]]  # object scenes and boxes
    other_images: list[np.ndarray]  # scenes with the other object only


def make_dataset(root: Path, n_pos: int, n_bg: int, seed: int = 1) -> ShapeData:
    rng = np.random.default_rng(seed)
    (root / "pos").mkdir(parents=True, exist_ok=True)
    (root / "bg").mkdir(exist_ok=True)
    lines = []
    for i in range(n_pos):
        img = background(rng, 96, 128)
        s = int(rng.integers(20, 48))
        x, y = int(rng.integers(0, 128 - s)), int(rng.integers(0, 96 - s))
        draw_object(rng, img, x, y, s)
        img = cv2.GaussianBlur(img, (3, 3), 0)
        cv2.imwrite(str(root / "pos" / f"p{i}.png"), img)
        lines.append(f"pos/p{i}.png 1 {x} {y} {s} {s}")
    (root / "info.dat").write_text("\n".join(lines) + "\n")
    bg_lines = []
    for i in range(n_bg):
        img = cv2.GaussianBlur(background(rng, 160, 200), (3, 3), 0)
        cv2.imwrite(str(root / "bg" / f"b{i}.png"), img)
        bg_lines.append(f"bg/b{i}.png")
    (root / "bg.txt").write_text("# backgrounds\n" + "\n".join(bg_lines) + "\n")
    tests = []
    for _ in range(12):
        img = background(rng, 120, 160)
        s = int(rng.integers(28, 48))
        x, y = int(rng.integers(0, 160 - s)), int(rng.integers(0, 120 - s))
        draw_object(rng, img, x, y, s)
        tests.append((cv2.GaussianBlur(img, (3, 3), 0), (x, y, s, s)))
    others = []
    for _ in range(12):
        img = background(rng, 120, 160)
        s = int(rng.integers(28, 48))
        draw_other(rng, img, int(rng.integers(0, 160 - s)), int(rng.integers(0, 120 - s)), s)
        others.append(cv2.GaussianBlur(img, (3, 3), 0))
    return ShapeData(root, root / "info.dat", root / "bg.txt", tests, others)


@pytest.fixture(scope="session")
def shape_data(tmp_path_factory: pytest.TempPathFactory) -> ShapeData:
    return make_dataset(tmp_path_factory.mktemp("shapes"), n_pos=220, n_bg=40)
