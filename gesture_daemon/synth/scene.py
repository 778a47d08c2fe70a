"""Scene backgrounds and lighting: the room behind the operator and the light falling on it.

Owns: clear backgrounds (walls and doors: flat colours, gentle gradients, light texture), cluttered
backgrounds (shelves with books and boxes, posters with text, foliage-like texture, strong vertical
edges), the per-image lighting draw for the two illumination conditions (exposure, tone gamma, sensor
noise that grows in the dark, white-balance cast, light direction, ambient/diffuse split), and the
scene-wide illumination falloff. Must not: draw hands, read files, or use a random source other than
the ``numpy.random.Generator`` it is handed (every image must come out the same for the same seed).

All drawing is OpenCV on ``uint8`` with integer coordinates, which is bit-exact everywhere.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import cv2
import numpy as np

Lighting = Literal["well_lit", "dim"]
Background = Literal["clear", "cluttered"]
LIGHTINGS: tuple[str, ...] = ("well_lit", "dim")
BACKGROUNDS: tuple[str, ...] = ("clear", "cluttered")


@dataclass(frozen=True)
class LightParams:
    """One image's light and exposure, drawn by :func:`draw_lighting`."""

    kind: str
    exposure: float
    """Multiplier of the linear scene signal (well lit ≈ 1, dim ≈ 0.3)."""
    gamma: float
    """Exponent of the tone curve applied after exposure (> 1 darkens the mid-tones)."""
    noise_sigma: float
    """Sensor noise standard deviation at full scale, in 8-bit grey levels (grows in the dark)."""
    white_balance: tuple[float, float, float]
    """Per-channel gains (B, G, R) of the white-balance cast."""
    light_dir: tuple[float, float, float]
    """Unit vector towards the key light, image axes (x right, y down, z towards the camera)."""
    ambient: float
    diffuse: float
    falloff: float
    """Strength of the brightness gradient across the scene along the light's direction."""


def draw_lighting(kind: str, rng: np.random.Generator) -> LightParams:
    """Draw one image's lighting for the condition ``kind`` (``well_lit`` or ``dim``)."""
    az = float(rng.uniform(0.0, 2.0 * math.pi))
    elev = float(rng.uniform(0.25, 0.95))  # how far the light is towards the camera axis
    lx, ly = math.cos(az) * math.cos(elev), math.sin(az) * math.cos(elev)
    lz = math.sin(elev)
    if kind == "well_lit":
        exposure = float(rng.uniform(0.92, 1.15))
        gamma = float(rng.uniform(0.85, 1.05))
        noise = float(rng.uniform(1.2, 3.0))
        cast = float(rng.uniform(-0.04, 0.06))
        tint = float(rng.uniform(-0.03, 0.03))
        ambient = float(rng.uniform(0.35, 0.5))
        falloff = float(rng.uniform(0.0, 0.15))
    elif kind == "dim":
        exposure = float(rng.uniform(0.22, 0.42))
        gamma = float(rng.uniform(1.05, 1.3))
        noise = float(rng.uniform(15.0, 25.0))
        cast = float(rng.uniform(0.04, 0.2))  # dim rooms are mostly warm (tungsten) or dusk-blue
        if rng.uniform() < 0.3:
            cast = -cast
        tint = float(rng.uniform(-0.05, 0.05))
        ambient = float(rng.uniform(0.2, 0.35))
        falloff = float(rng.uniform(0.1, 0.35))
    else:
        raise ValueError(f"unknown lighting {kind!r}; expected one of {', '.join(LIGHTINGS)}")
    wb = (1.0 - cast, 1.0 + tint, 1.0 + cast)
    gamma = round(gamma * 200.0) / 200.0  # steps of 0.005, so tone curves can be cached
    return LightParams(
        kind=kind,
        exposure=exposure,
        gamma=gamma,
        noise_sigma=noise,
        white_balance=wb,
        light_dir=(lx, ly, lz),
        ambient=ambient,
        diffuse=1.0 - ambient + 0.1,
        falloff=falloff,
    )


def illumination_map(width: int, height: int, light: LightParams) -> np.ndarray:
    """Scene-wide brightness factor (H, W) float32: brighter towards the light, a little vignetting."""
    xs = (np.arange(width, dtype=np.float32) - width / 2.0) / float(width)
    ys = (np.arange(height, dtype=np.float32) - height / 2.0) / float(height)
    lx, ly, _ = light.light_dir
    grad = 1.0 + light.falloff * (np.float32(lx) * xs[None, :] + np.float32(ly) * ys[:, None]) * 2.0
    vig = 1.0 - 0.35 * (xs[None, :] ** 2 + ys[:, None] ** 2)
    return (grad * vig).astype(np.float32)


# ---------------------------------------------------------------------------------------------
# Backgrounds


def _color(rng: np.random.Generator, lo: int = 0, hi: int = 256) -> tuple[int, int, int]:
    """A random colour, muted towards its own grey the way painted and printed things in rooms are."""
    c = rng.integers(lo, hi, size=3).astype(np.float64)
    grey = float(c.mean())
    k = float(rng.uniform(0.35, 0.75))
    m = c * (1.0 - k) + grey * k
    return int(m[0]), int(m[1]), int(m[2])


def _wall_color(rng: np.random.Generator) -> np.ndarray:
    palette = np.array(
        [
            (225, 230, 232),  # white (BGR)
            (190, 205, 215),  # beige
            (200, 200, 200),  # grey
            (170, 200, 210),  # cream
            (215, 200, 180),  # pale blue
            (180, 210, 190),  # pale green
            (150, 160, 170),  # dark grey-beige
            (120, 140, 160),  # tan
        ],
        dtype=np.float64,
    )
    base = palette[int(rng.integers(0, len(palette)))]
    return np.clip(base + rng.normal(0.0, 10.0, size=3), 20, 250)


def _gradient(width: int, height: int, rng: np.random.Generator, amount: float) -> np.ndarray:
    gx = float(rng.uniform(-amount, amount))
    gy = float(rng.uniform(-amount, amount))
    xs = np.linspace(-0.5, 0.5, width, dtype=np.float32)
    ys = np.linspace(-0.5, 0.5, height, dtype=np.float32)
    return (1.0 + np.float32(gx) * xs[None, :] + np.float32(gy) * ys[:, None]).astype(np.float32)


def _texture(width: int, height: int, rng: np.random.Generator, amp: float, scale: int) -> np.ndarray:
    """Low-contrast plaster/paint texture: upsampled noise, (H, W) float32 around 0."""
    sw, sh = max(2, width // scale), max(2, height // scale)
    small = np.clip(128.0 + 40.0 * rng.normal(0.0, 1.0, size=(sh, sw)), 0, 255).astype(np.uint8)
    # INTER_LINEAR_EXACT on uint8 is OpenCV's bit-exact resize: identical on every CPU
    big = (
        cv2.resize(small, (width, height), interpolation=cv2.INTER_LINEAR_EXACT).astype(np.float32) - 128.0
    ) / 40.0
    fine = rng.normal(0.0, 0.35, size=(height, width)).astype(np.float32)
    return (big + fine) * np.float32(amp)


def clear_background(width: int, height: int, rng: np.random.Generator) -> np.ndarray:
    """A plain room: painted wall, maybe a door, maybe a corner and a skirting board. BGR uint8."""
    wall = _wall_color(rng)
    img = np.empty((height, width, 3), dtype=np.float32)
    img[:] = wall.astype(np.float32)
    img *= _gradient(width, height, rng, 0.25)[..., None]
    if rng.uniform() < 0.35:  # a wall corner: the other wall a little darker, soft edge
        x = int(rng.integers(width // 6, width * 5 // 6))
        shade = np.float32(rng.uniform(0.8, 0.95))
        ramp = np.clip((np.arange(width, dtype=np.float32) - x) / 6.0 + 0.5, 0.0, 1.0)
        if rng.uniform() < 0.5:
            ramp = 1.0 - ramp
        img *= (1.0 - (1.0 - shade) * ramp)[None, :, None]
    img += _texture(width, height, rng, float(rng.uniform(1.0, 3.0)), int(rng.integers(8, 40)))[..., None]
    out = np.clip(img, 0, 255).astype(np.uint8)
    if rng.uniform() < 0.45:  # a door with its frame
        dw = int(width * rng.uniform(0.2, 0.32))
        x0 = int(rng.integers(0, max(1, width - dw)))
        y0 = int(height * rng.uniform(0.0, 0.12))
        door = np.clip(wall * rng.uniform(0.6, 1.05) + rng.normal(0, 15, size=3), 10, 245)
        frame = np.clip(door * 0.85, 0, 255)
        cv2.rectangle(out, (x0 - 4, y0 - 4), (x0 + dw + 4, height + 5), tuple(float(c) for c in frame), -1)
        cv2.rectangle(out, (x0, y0), (x0 + dw, height + 5), tuple(float(c) for c in door), -1)
        if rng.uniform() < 0.5:  # two soft panels
            pc = tuple(float(c) for c in np.clip(door * 0.93, 0, 255))
            m = max(4, dw // 8)
            mid = y0 + (height - y0) // 2
            cv2.rectangle(out, (x0 + m, y0 + m), (x0 + dw - m, mid - m // 2), pc, 1)
            cv2.rectangle(out, (x0 + m, mid + m // 2), (x0 + dw - m, height - m), pc, 1)
        ky = int(y0 + (height - y0) * 0.55)
        kx = x0 + dw - max(4, dw // 8) if rng.uniform() < 0.5 else x0 + max(4, dw // 8)
        cv2.circle(out, (kx, ky), max(2, dw // 30), (150, 160, 170), -1, cv2.LINE_AA)
    if rng.uniform() < 0.5:  # skirting board / floor line
        fy = int(height * rng.uniform(0.85, 0.97))
        floor = tuple(float(c) for c in np.clip(wall * rng.uniform(0.5, 0.8), 0, 255))
        cv2.rectangle(out, (0, fy), (width, height), floor, -1)
    return out


def _books(img: np.ndarray, x0: int, x1: int, y_base: int, max_h: int, rng: np.random.Generator) -> None:
    x = x0
    while x < x1:
        bw = int(rng.integers(max(2, max_h // 10), max(4, max_h // 4)))
        bh = int(rng.integers(max_h // 2, max_h + 1))
        col = _color(rng, 20, 230)
        if rng.uniform() < 0.15:  # a box or an object instead of a book
            bw = int(bw * rng.uniform(2.0, 4.0))
            bh = int(bh * rng.uniform(0.5, 0.9))
        cv2.rectangle(img, (x, y_base - bh), (min(x1, x + bw), y_base), col, -1)
        if rng.uniform() < 0.5:
            lc = tuple(int(c * 0.6) for c in col)
            cv2.line(img, (x, y_base - bh // 3), (min(x1, x + bw), y_base - bh // 3), lc, 1)
        x += bw + int(rng.integers(0, 3))


def _poster(img: np.ndarray, rng: np.random.Generator) -> None:
    h, w = img.shape[:2]
    pw = int(w * rng.uniform(0.08, 0.2))
    ph = int(pw * rng.uniform(0.9, 1.5))
    x0 = int(rng.integers(0, max(1, w - pw)))
    y0 = int(rng.integers(0, max(1, h - ph)))
    cv2.rectangle(img, (x0, y0), (x0 + pw, y0 + ph), _color(rng, 150, 256), -1)
    for _ in range(int(rng.integers(1, 5))):
        bx = x0 + int(rng.integers(0, max(1, pw // 2)))
        by = y0 + int(rng.integers(0, max(1, ph // 2)))
        bw2 = int(rng.integers(pw // 5, pw // 2 + 2))
        bh2 = int(rng.integers(ph // 6, ph // 2 + 2))
        if rng.uniform() < 0.5:
            cv2.rectangle(img, (bx, by), (min(x0 + pw, bx + bw2), min(y0 + ph, by + bh2)), _color(rng), -1)
        else:
            r = max(3, min(bw2, bh2) // 2)
            cv2.circle(img, (bx + r, by + r), r, _color(rng), -1, cv2.LINE_AA)
    letters = "ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789 "
    lines = int(rng.integers(1, 4))
    for i in range(lines):
        n = int(rng.integers(4, 12))
        text = "".join(letters[int(k)] for k in rng.integers(0, len(letters), size=n))
        scale = float(pw / 260.0 * rng.uniform(0.6, 1.2))
        ty = y0 + ph - 6 - i * int(30 * scale + 6)
        cv2.putText(
            img,
            text,
            (x0 + 4, ty),
            cv2.FONT_HERSHEY_SIMPLEX,
            max(0.25, scale),
            _color(rng, 0, 90),
            1,
            cv2.LINE_AA,
        )
    cv2.rectangle(img, (x0, y0), (x0 + pw, y0 + ph), _color(rng, 0, 60), 1)


def _foliage(img: np.ndarray, rng: np.random.Generator) -> None:
    h, w = img.shape[:2]
    cx = int(rng.integers(0, w))
    cy = int(rng.integers(h // 3, h))
    radius = int(h * rng.uniform(0.15, 0.4))
    pot_w = max(8, radius // 2)
    cv2.rectangle(img, (cx - pot_w // 2, cy), (cx + pot_w // 2, h), _color(rng, 30, 160), -1)
    for _ in range(int(rng.integers(60, 160))):
        ang = float(rng.uniform(0.0, 2.0 * math.pi))
        rr = float(rng.uniform(0.0, 1.0)) ** 0.7 * radius
        x = int(cx + rr * math.cos(ang))
        y = int(cy - abs(rr * math.sin(ang)) * 1.3)
        g = int(rng.integers(70, 200))
        col = (int(rng.integers(10, 80)), g, int(rng.integers(10, g // 2 + 11)))
        axes = (int(rng.integers(3, max(4, radius // 6))), int(rng.integers(2, max(3, radius // 14))))
        cv2.ellipse(img, (x, y), axes, float(rng.uniform(0, 180)), 0, 360, col, -1, cv2.LINE_AA)


def cluttered_background(width: int, height: int, rng: np.random.Generator) -> np.ndarray:
    """A busy room: shelves of books and boxes, posters with text, a plant, cupboards, blinds. BGR uint8."""
    base = clear_background(width, height, rng).astype(np.float32)
    base += _texture(width, height, rng, float(rng.uniform(3.0, 8.0)), int(rng.integers(3, 10)))[..., None]
    img = np.clip(base, 0, 255).astype(np.uint8)
    # strong vertical edges: cupboard doors, window frame or blinds, pipes
    for _ in range(int(rng.integers(2, 6))):
        x = int(rng.integers(0, width))
        ww = int(rng.integers(2, max(3, width // 12)))
        cv2.rectangle(img, (x, 0), (x + ww, height), _color(rng, 20, 240), -1)
    if rng.uniform() < 0.5:  # blinds
        bx0 = int(rng.integers(0, width // 2))
        bw = int(width * rng.uniform(0.2, 0.4))
        step = int(rng.integers(4, 9))
        slat = _color(rng, 150, 250)
        for y in range(int(rng.integers(0, height // 4)), int(height * rng.uniform(0.4, 0.8)), step):
            cv2.rectangle(img, (bx0, y), (bx0 + bw, y + step - 2), slat, -1)
            cv2.line(img, (bx0, y + step - 1), (bx0 + bw, y + step - 1), (60, 60, 60), 1)
    # shelves with books
    shelf_x0 = int(rng.integers(0, width // 2))
    shelf_x1 = int(min(width, shelf_x0 + width * rng.uniform(0.35, 0.8)))
    n_shelves = int(rng.integers(2, 5))
    wood = _color(rng, 40, 180)
    top = int(height * rng.uniform(0.05, 0.3))
    gap = max(20, int((height - top) / (n_shelves + 0.5)))
    for i in range(n_shelves):
        y = top + (i + 1) * gap
        _books(img, shelf_x0 + 3, shelf_x1 - 3, y, int(gap * 0.85), rng)
        cv2.rectangle(img, (shelf_x0, y), (shelf_x1, y + max(3, gap // 10)), wood, -1)
    cv2.rectangle(img, (shelf_x0 - 4, top), (shelf_x0, height), wood, -1)
    cv2.rectangle(img, (shelf_x1, top), (shelf_x1 + 4, height), wood, -1)
    for _ in range(int(rng.integers(0, 3))):
        _poster(img, rng)
    if rng.uniform() < 0.75:
        _foliage(img, rng)
    for _ in range(int(rng.integers(2, 7))):  # small objects: mugs, clocks, boxes
        x = int(rng.integers(0, width))
        y = int(rng.integers(0, height))
        s = int(rng.integers(5, max(6, height // 10)))
        if rng.uniform() < 0.5:
            cv2.circle(img, (x, y), s, _color(rng), -1, cv2.LINE_AA)
            cv2.circle(img, (x, y), s, _color(rng, 0, 80), 1, cv2.LINE_AA)
        else:
            cv2.rectangle(img, (x, y), (x + s, y + int(s * rng.uniform(0.5, 2.0))), _color(rng), -1)
    return img


def background(kind: str, width: int, height: int, rng: np.random.Generator) -> np.ndarray:
    """A background of the given kind (``clear`` or ``cluttered``), BGR uint8 (height, width, 3)."""
    if kind == "clear":
        return clear_background(width, height, rng)
    if kind == "cluttered":
        return cluttered_background(width, height, rng)
    raise ValueError(f"unknown background {kind!r}; expected one of {', '.join(BACKGROUNDS)}")
