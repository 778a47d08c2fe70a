"""The scene renderer: one synthetic frame of the drone's front camera, with its ground truth.

Owns: :class:`SceneSpec` (what to draw), :func:`render_scene` (draw it), the capsule/slab
rasterizer with a depth buffer and analytic normals (shading, nails, creases, contact shadows),
skin tones, the "other" subjects (hard-negative hand poses and non-hand distractors), and the camera
pipeline (illumination, exposure, white balance, defocus, motion blur, sensor noise, tone curve and
an H.264 intra-frame round trip through PyAV's libx264). Must not: write files, read clocks, or
depend on the daemon.

Determinism: every random draw comes from ``numpy.random.Generator(PCG64)`` streams spawned from
``SceneSpec.seed``; geometry avoids BLAS; blurs run on ``uint8`` with OpenCV's bit-exact kernels or
in plain numpy; the RGB↔YUV conversions around libx264 are integer numpy code and x264 runs on one
thread with fixed options. The same spec gives the same bytes.

Truth: ``RenderedScene.mask`` is the hand's own pixels (wrist crease upwards; forearm and sleeve are
not hand) and ``box`` is the tight ``(x, y, w, h)`` around that mask, for the five gestures only.
"""

from __future__ import annotations

import functools
import math
from dataclasses import asdict, dataclass
from typing import Any

import av
import cv2
import numpy as np

from gesture_daemon.config import GESTURES
from gesture_daemon.errors import UserInputError
from gesture_daemon.synth import camera
from gesture_daemon.synth.hand import (
    OTHER_HAND_POSES,
    STYLES,
    Capsule,
    HandGeometry,
    HandShape,
    Slab,
    base_pose,
    build_hand,
    forearm,
    jittered_pose,
    random_shape,
    rotation,
)
from gesture_daemon.synth.scene import (
    BACKGROUNDS,
    LIGHTINGS,
    LightParams,
    background,
    draw_lighting,
    illumination_map,
)

DISTRACTORS: tuple[str, ...] = ("face", "skin_object", "arm")
OTHER_POSES: tuple[str, ...] = OTHER_HAND_POSES + DISTRACTORS
"""Everything ``gesture="other"`` may draw: hard-negative hand poses, then non-hand distractors."""
STANDING = "standing"
"""``other="standing"``: the operator with their hands down (at their sides or held in front of the
body), what the drone sees between gestures. Never drawn at random, so datasets are unchanged."""
SCENE_GESTURES: tuple[str, ...] = (*GESTURES, "other", "none")
NEAR_RANGE_M: tuple[float, float] = (0.3, camera.THREE_FEET_M)
FAR_RANGE_M: tuple[float, float] = (camera.THREE_FEET_M, 2.5)


class SceneSpecError(UserInputError, ValueError):
    """A scene specification that cannot be rendered (unknown gesture, bad size, bad distance)."""


def distance_band(distance_m: float) -> str:
    """``near`` within 3 ft (0.9144 m) of the camera, ``far`` beyond."""
    return "near" if distance_m <= camera.THREE_FEET_M else "far"


@dataclass(frozen=True)
class SceneSpec:
    """What to render. Fields left ``None`` are drawn from ``seed``.

    ``gesture`` is one of ``config.GESTURES``, ``"other"`` (a pose or distractor that is none of the
    five; ``other`` names which, else one is drawn) or ``"none"`` (an empty scene).
    ``size`` is ``(width, height)``. ``degrade=False`` skips blur, noise and compression (clean
    images for mask tests); ``compress=False`` skips only the H.264 round trip.
    """

    gesture: str
    lighting: str = "well_lit"
    background: str = "clear"
    distance_m: float = 1.0
    seed: int = 0
    size: tuple[int, int] = (640, 360)
    other: str | None = None
    rotation_deg: float | None = None
    hand_scale: float | None = None
    degrade: bool = True
    compress: bool = True
    diagonal_fov_deg: float = camera.DEFAULT_DIAGONAL_FOV_DEG
    hand_height_m: float = camera.DEFAULT_HAND_HEIGHT_M
    anchor: tuple[float, float] | None = None
    """Centre of the subject's box as fractions of the frame (x, y); None = drawn from the seed."""
    body: bool | None = None
    """Draw the operator's head, torso and upper arm behind a hand (None = drawn: 70% of images)."""
    style: str = "realistic"
    """Hand pose style (``synth.hand.STYLES``): ``realistic`` or ``stylized`` (the cascades' training look)."""

    def validate(self) -> None:
        """Raise :class:`SceneSpecError` naming the first bad field."""
        if self.gesture not in SCENE_GESTURES:
            raise SceneSpecError(
                f"unknown gesture {self.gesture!r}; expected one of {', '.join(SCENE_GESTURES)}"
            )
        if self.lighting not in LIGHTINGS:
            raise SceneSpecError(
                f"unknown lighting {self.lighting!r}; expected one of {', '.join(LIGHTINGS)}"
            )
        if self.background not in BACKGROUNDS:
            raise SceneSpecError(
                f"unknown background {self.background!r}; expected one of {', '.join(BACKGROUNDS)}"
            )
        if self.other is not None and self.other not in (*OTHER_POSES, STANDING):
            raise SceneSpecError(
                f"unknown other pose {self.other!r}; expected one of {', '.join((*OTHER_POSES, STANDING))}"
            )
        w, h = self.size
        if not (32 <= w <= 4096 and 32 <= h <= 4096) or w % 2 or h % 2:
            raise SceneSpecError(f"size must be even and within 32..4096 pixels, got {w}x{h}")
        if not (0.1 <= self.distance_m <= 20.0) or not math.isfinite(self.distance_m):
            raise SceneSpecError(f"distance must be within 0.1..20 m, got {self.distance_m}")
        if self.seed < 0:
            raise SceneSpecError(f"seed must not be negative, got {self.seed}")
        if self.style not in STYLES:
            raise SceneSpecError(f"unknown style {self.style!r}; expected one of {', '.join(STYLES)}")
        if self.anchor is not None and not all(0.0 <= v <= 1.0 for v in self.anchor):
            raise SceneSpecError(f"anchor must be fractions of the frame in 0..1, got {self.anchor}")


@dataclass(frozen=True)
class SceneTruth:
    """Everything known about a rendered image (one manifest row)."""

    gesture: str
    pose: str | None
    """What was drawn: the gesture's name, an ``OTHER_POSES`` name, or None for an empty scene."""
    handedness: str | None
    box: tuple[int, int, int, int] | None
    """Tight box of the hand mask for the five gestures; None for negatives."""
    subject_box: tuple[int, int, int, int] | None
    """Tight box of whatever subject was drawn (also for "other"), clipped to the frame."""
    distance_m: float
    distance_band: str
    lighting: str
    background: str
    seed: int
    width: int
    height: int
    hand_height_px: float | None
    """Upright open hand height the camera model asks for at this distance (the palm's box height at
    zero tilt; every gesture's in the stylized look)."""
    rotation_deg: float
    hand_scale: float
    skin_bgr: tuple[float, float, float]
    exposure: float
    gamma: float
    noise_sigma: float
    white_balance: tuple[float, float, float]
    light_dir: tuple[float, float, float]
    motion_blur_px: float
    defocus_sigma_px: float
    h264_crf: int | None

    def to_dict(self) -> dict[str, Any]:
        """Plain JSON-able dict."""
        return asdict(self)


@dataclass
class RenderedScene:
    """One rendered image: BGR uint8 (height, width, 3), the hand mask, the box and the truth."""

    image: np.ndarray
    mask: np.ndarray
    box: tuple[int, int, int, int] | None
    truth: SceneTruth


# ---------------------------------------------------------------------------------------------
# Colours

_SKIN_RGB = np.array(
    [
        (238, 203, 182),
        (226, 188, 163),
        (205, 156, 124),
        (182, 133, 97),
        (150, 101, 70),
        (112, 72, 49),
        (78, 52, 37),
    ],
    dtype=np.float64,
)


@dataclass(frozen=True)
class Palette:
    """Albedos (B, G, R in 0..1) of one subject."""

    skin: tuple[float, float, float]
    palm: tuple[float, float, float]
    nail: tuple[float, float, float]
    sleeve: tuple[float, float, float]


def _c3(v: Any) -> tuple[float, float, float]:
    return float(v[0]), float(v[1]), float(v[2])


def _bgr(rgb: np.ndarray) -> tuple[float, float, float]:
    c = np.clip(rgb / 255.0, 0.0, 1.0)
    return float(c[2]), float(c[1]), float(c[0])


def skin_palette(rng: np.random.Generator) -> Palette:
    """A skin tone over a broad range (very light to very dark), with palm, nail and sleeve colours."""
    t = float(rng.uniform(0.0, 1.0)) * (len(_SKIN_RGB) - 1)
    i = min(int(t), len(_SKIN_RGB) - 2)
    f = t - i
    rgb = _SKIN_RGB[i] * (1 - f) + _SKIN_RGB[i + 1] * f
    redness = float(rng.uniform(-0.06, 0.06))
    rgb = rgb * np.array([1.0 + redness, 1.0, 1.0 - redness]) * float(rng.uniform(0.93, 1.05))
    darkness = t / (len(_SKIN_RGB) - 1)
    palm = rgb * (1 - (0.15 + 0.4 * darkness)) + np.array([232.0, 185.0, 165.0]) * (0.15 + 0.4 * darkness)
    nail = rgb * 0.45 + np.array([238.0, 212.0, 203.0]) * 0.55
    hsv = np.array(
        [[[int(rng.integers(0, 180)), int(rng.integers(30, 230)), int(rng.integers(30, 230))]]], np.uint8
    )
    sleeve = cv2.cvtColor(hsv, cv2.COLOR_HSV2RGB)[0, 0].astype(np.float64)
    return Palette(_bgr(rgb), _bgr(palm), _bgr(nail), _bgr(sleeve))


# ---------------------------------------------------------------------------------------------
# Rasterizer


def _box_blur(img: np.ndarray, r: int) -> np.ndarray:
    """Mean over a (2r+1)² window via cumulative sums (plain numpy: identical on every CPU)."""
    if r <= 0:
        return img
    pad = np.pad(img, r, mode="edge")
    c = np.cumsum(pad, axis=0)
    c = np.concatenate([np.zeros((1, c.shape[1])), c], axis=0)
    v = (c[2 * r + 1 :] - c[: -2 * r - 1]) / (2 * r + 1)
    c = np.cumsum(v, axis=1)
    c = np.concatenate([np.zeros((c.shape[0], 1)), c], axis=1)
    return (c[:, 2 * r + 1 :] - c[:, : -2 * r - 1]) / (2 * r + 1)


class _Raster:
    """A supersampled region of the image with a depth buffer, normals, albedo and a hand flag."""

    def __init__(self, x0: int, y0: int, w: int, h: int, ss: int, unit_px: float) -> None:
        self.x0, self.y0, self.w, self.h, self.ss = x0, y0, w, h, ss
        self.unit = unit_px
        self.z = np.full((h * ss, w * ss), -np.inf)
        self.n = np.zeros((h * ss, w * ss, 3))
        self.alb = np.zeros((h * ss, w * ss, 3))
        self.hand = np.zeros((h * ss, w * ss), dtype=bool)

    def _grid(
        self, xmin: float, ymin: float, xmax: float, ymax: float
    ) -> tuple[tuple[slice, slice], np.ndarray, np.ndarray] | None:
        ss = self.ss
        j0 = max(0, math.floor((xmin - self.x0) * ss))
        j1 = min(self.w * ss, math.ceil((xmax - self.x0) * ss) + 1)
        i0 = max(0, math.floor((ymin - self.y0) * ss))
        i1 = min(self.h * ss, math.ceil((ymax - self.y0) * ss) + 1)
        if j1 <= j0 or i1 <= i0:
            return None
        xs = self.x0 + (np.arange(j0, j1) + 0.5) / ss
        ys = self.y0 + (np.arange(i0, i1) + 0.5) / ss
        px, py = np.meshgrid(xs, ys)
        return (slice(i0, i1), slice(j0, j1)), px, py

    def _write(
        self,
        sl: tuple[slice, slice],
        win: np.ndarray,
        z: np.ndarray,
        n: np.ndarray,
        alb: np.ndarray,
        hand: bool,
    ) -> None:
        np.copyto(self.z[sl], z, where=win)
        w3 = win[..., None]
        np.copyto(self.n[sl], n, where=w3)
        np.copyto(self.alb[sl], alb, where=w3)
        np.copyto(self.hand[sl], hand, where=win)

    def capsule(self, c: Capsule, pal: Palette) -> None:
        ax, ay, az = (float(v) for v in c.a)
        bx, by, bz = (float(v) for v in c.b)
        r = max(c.ra, c.rb)
        g = self._grid(min(ax, bx) - r - 1, min(ay, by) - r - 1, max(ax, bx) + r + 1, max(ay, by) + r + 1)
        if g is None:
            return
        sl, px, py = g
        vx, vy = bx - ax, by - ay
        l2 = vx * vx + vy * vy
        traw = ((px - ax) * vx + (py - ay) * vy) / l2 if l2 > 1e-9 else np.zeros_like(px)
        t = np.clip(traw, 0.0, 1.0)
        dx = px - (ax + t * vx)
        dy = py - (ay + t * vy)
        rr = c.ra + t * (c.rb - c.ra)
        d2 = dx * dx + dy * dy
        inside = d2 < rr * rr
        if not c.cap_a:
            inside &= traw >= 0.0
        hh = np.sqrt(np.maximum(rr * rr - d2, 0.0))
        z = np.where(inside, az + t * (bz - az) + hh, -np.inf)
        nx, ny, nz = dx / rr, dy / rr, hh / rr
        # end spheres: they win where a segment points at (or away from) the camera
        ends = [(bx, by, bz, c.rb)] + ([(ax, ay, az, c.ra)] if c.cap_a else [])
        for ex, ey, ez, er in ends:
            ddx, ddy = px - ex, py - ey
            e2 = ddx * ddx + ddy * ddy
            ein = e2 < er * er
            eh = np.sqrt(np.maximum(er * er - e2, 0.0))
            ez_ = np.where(ein, ez + eh, -np.inf)
            better = ez_ > z
            if better.any():
                z = np.where(better, ez_, z)
                nx = np.where(better, ddx / er, nx)
                ny = np.where(better, ddy / er, ny)
                nz = np.where(better, eh / er, nz)
        win = np.isfinite(z) & (z > self.z[sl])
        if not win.any():
            return
        n = np.stack([nx, ny, nz], axis=-1)
        alb = np.empty((*px.shape, 3))
        if c.color is not None:
            alb[:] = c.color
        elif c.material == "sleeve":
            alb[:] = pal.sleeve
            # a little weave so sleeves are not flat plastic
            alb *= (1.0 + 0.04 * np.abs((px * 1.3) % 2.0 - 1.0) * np.abs((py * 0.9) % 2.0 - 1.0))[..., None]
        else:
            d = c.dorsal
            dl = math.sqrt(float(d[0] * d[0] + d[1] * d[1] + d[2] * d[2])) or 1.0
            nd = (nx * d[0] + ny * d[1] + nz * d[2]) / dl
            w = np.clip(0.5 - 0.9 * nd, 0.0, 1.0)[..., None]
            alb[:] = np.array(pal.skin) * (1.0 - w) + np.array(pal.palm) * w
            seg_len = math.sqrt(l2)
            if c.nail:
                nail = (t > 0.32) & (nd > 0.42)
                rim = nail & ((nd < 0.52) | (t < 0.4))
                alb[nail] = pal.nail
                alb[rim] = np.array(pal.skin) * 0.8
                tip = nail & (t > 0.93)
                alb[tip] = np.array(pal.nail) * 1.08
            if c.crease:
                cw = max(0.6, 0.010 * self.unit)
                near = (t * seg_len < cw) & (traw >= -0.05)
                alb[near & (nd < -0.15)] *= 0.74
                alb[near & (nd > 0.3)] *= 0.9
        self._write(sl, win, z, n, alb, c.hand)

    def slab(self, s: Slab, pal: Palette) -> None:
        nrm = s.normal / max(1e-9, math.sqrt(float(s.normal[0] ** 2 + s.normal[1] ** 2 + s.normal[2] ** 2)))
        # the rim is rounded, so seen obliquely the slab shows about half its thickness beyond the outline
        half = nrm * (s.thickness / 4.0)
        pts2 = np.vstack([(s.points + half)[:, :2], (s.points - half)[:, :2]])
        hull = cv2.convexHull(pts2.astype(np.float32)).reshape(-1, 2).astype(np.float64)
        g = self._grid(hull[:, 0].min() - 1, hull[:, 1].min() - 1, hull[:, 0].max() + 1, hull[:, 1].max() + 1)
        if g is None:
            return
        sl, px, py = g
        ss = self.ss
        j0, i0 = sl[1].start, sl[0].start
        local = (hull - np.array([self.x0, self.y0])) * ss - 0.5 - np.array([j0, i0])
        mask = np.zeros(px.shape, dtype=np.uint8)
        cv2.fillPoly(mask, [np.round(local * 16).astype(np.int32)], 1, lineType=cv2.LINE_8, shift=4)
        if not mask.any():
            return
        dt = cv2.distanceTransform(mask, cv2.DIST_L2, cv2.DIST_MASK_PRECISE).astype(np.float64) / ss
        keep = mask.astype(bool)
        cn = s.cut_normal
        cnl = math.hypot(float(cn[0]), float(cn[1]))
        if cnl > 0.05:
            keep &= (px - s.cut_origin[0]) * cn[0] + (py - s.cut_origin[1]) * cn[1] >= 0.0
        rr = s.thickness / 2.0
        u = np.clip(dt / max(rr, 1e-6), 0.0, 1.0)
        hh = _box_blur(rr * np.sqrt(1.0 - (1.0 - u) ** 2), max(1, ss))
        palm_visible = nrm[2] >= 0.0
        nv = nrm if palm_visible else -nrm
        cx, cy, cz = (float(v) for v in s.points.mean(axis=0))
        nzc = max(float(nv[2]), 0.3)
        zplane = cz - (nv[0] * (px - cx) + nv[1] * (py - cy)) / nzc
        z = np.where(keep, zplane + hh, -np.inf)
        win = keep & (z > self.z[sl])
        if not win.any():
            return
        gy, gx = np.gradient(hh)
        n = np.stack([nv[0] - gx * ss, nv[1] - gy * ss, np.full_like(hh, max(float(nv[2]), 0.05))], axis=-1)
        n /= np.sqrt((n * n).sum(axis=-1, keepdims=True))
        alb = np.empty((*px.shape, 3))
        if s.color is not None:
            alb[:] = s.color
        else:
            alb[:] = pal.palm if palm_visible else pal.skin
            if s.lines:
                lines = np.zeros(px.shape, dtype=np.uint8)
                th = max(1, round(0.011 * self.unit * ss))
                for ln in s.lines:
                    pts = (ln[:, :2] - np.array([self.x0, self.y0])) * ss - 0.5 - np.array([j0, i0])
                    cv2.polylines(
                        lines, [np.round(pts * 16).astype(np.int32)], False, 255, th, cv2.LINE_AA, 4
                    )
                if palm_visible:
                    alb *= (1.0 - 0.13 * lines.astype(np.float64) / 255.0)[..., None]
                else:  # tendons and veins show faintly on the back of the hand
                    alb *= (1.0 - 0.04 * lines.astype(np.float64) / 255.0)[..., None]
        self._write(sl, win, z, n, alb, s.hand)

    def shade(
        self, light: LightParams, rng: np.random.Generator, occlusion: bool = True
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Shade and downsample: premultiplied colour (h, w, 3), coverage (h, w), hand coverage (h, w)."""
        cov = np.isfinite(self.z)
        gh, gw = cov.shape
        col = np.zeros((gh, gw, 3))
        if cov.any():
            idx = np.nonzero(cov)
            # skin blotches and pores: low-frequency and fine albedo variation
            cell = max(2.0, 0.06 * self.unit * self.ss)
            sh, sw = max(2, int(gh / cell) + 2), max(2, int(gw / cell) + 2)
            small = np.clip(128.0 + 50.0 * rng.normal(0.0, 1.0, size=(sh, sw)), 0, 255).astype(np.uint8)
            low = cv2.resize(small, (gw, gh), interpolation=cv2.INTER_LINEAR_EXACT)[idx].astype(np.float64)
            fine = rng.normal(0.0, 1.0, size=len(idx[0]))
            alb = self.alb[idx] * (1.0 + 0.045 * (low - 128.0) / 50.0 + 0.018 * fine)[:, None]
            lx, ly, lz = light.light_dir
            n = self.n[idx]
            lam = np.clip(n[:, 0] * lx + n[:, 1] * ly + n[:, 2] * lz, 0.0, 1.0)
            hx, hy, hz = lx, ly, lz + 1.0
            hl = math.sqrt(hx * hx + hy * hy + hz * hz)
            nh = np.clip((n[:, 0] * hx + n[:, 1] * hy + n[:, 2] * hz) / hl, 0.0, 1.0)
            shade = light.ambient + light.diffuse * lam
            if occlusion:  # contact shadows where a part lies below its neighbours
                zmin = float(self.z[idx].min())
                zf = np.where(cov, self.z, zmin - 0.05 * self.unit)
                rad = max(1, round(0.035 * self.unit * self.ss))
                zb = _box_blur(_box_blur(zf, rad), rad)
                ao = np.clip((zb[idx] - zf[idx]) / max(0.03 * self.unit, 0.5), 0.0, 1.0)
                shade = shade * (1.0 - 0.55 * ao)
            c = alb * shade[:, None]
            # subsurface: skin in shadow turns warmer instead of grey
            c += alb * ((1.0 - lam) * 0.1)[:, None] * np.array([0.5, 0.8, 1.35])
            nh2 = nh * nh
            nh4 = nh2 * nh2
            nh8 = nh4 * nh4
            c += (0.05 * (nh8 * nh8 * nh8 * nh4))[:, None]
            col[idx] = c
        ss = self.ss
        h, w = self.h, self.w

        def down(a: np.ndarray) -> np.ndarray:
            if ss == 1:
                return a
            acc = np.zeros((h, w, *a.shape[2:]))
            for i in range(ss):  # fixed summation order: identical on every CPU
                for j in range(ss):
                    acc += a[i::ss, j::ss]
            return acc / (ss * ss)

        return down(col), down(cov.astype(np.float64)), down((cov & self.hand).astype(np.float64))


def _to_screen(geom: HandGeometry, unit_px: float, cx: float, cy: float) -> HandGeometry:
    """Hand-frame geometry (y up, L units) to image pixels (y down), wrist at ``(cx, cy)``."""
    flip = np.diag([unit_px, -unit_px, unit_px])
    g = geom.transformed(flip, np.array([cx, cy, 0.0]))
    for c in g.capsules:
        c.ra *= unit_px
        c.rb *= unit_px
    for s in g.slabs:
        s.thickness *= unit_px
    return g


@dataclass
class _Subject:
    geom: HandGeometry
    unit_px: float
    palette: Palette
    rng: np.random.Generator


def _bounds(geom: HandGeometry, hand_only: bool) -> tuple[float, float, float, float] | None:
    xs: list[float] = []
    ys: list[float] = []
    for c in geom.capsules:
        if hand_only and not c.hand:
            continue
        for p, r in ((c.a, c.ra), (c.b, c.rb)):
            xs += [float(p[0] - r), float(p[0] + r)]
            ys += [float(p[1] - r), float(p[1] + r)]
    for s in geom.slabs:
        if hand_only and not s.hand:
            continue
        nl = math.sqrt(float(s.normal[0] ** 2 + s.normal[1] ** 2 + s.normal[2] ** 2)) or 1.0
        half = s.normal * (s.thickness / 4.0 / nl)
        for pts in (s.points + half, s.points - half):
            rel = pts - s.cut_origin
            cn = s.cut_normal
            keep = rel[:, 0] * cn[0] + rel[:, 1] * cn[1] + rel[:, 2] * cn[2] >= 0.0
            xs += [float(v) for v in pts[keep, 0]]
            ys += [float(v) for v in pts[keep, 1]]
    if not xs:
        return None
    return min(xs), min(ys), max(xs), max(ys)


Layer = tuple[np.ndarray, np.ndarray, np.ndarray, int, int]
"""Premultiplied colour (h, w, 3), coverage (h, w), hand coverage (h, w), top-left x0, y0."""


def _raster_layer(
    geom: HandGeometry,
    subject: _Subject,
    width: int,
    height: int,
    light: LightParams,
    ss: int,
    occlusion: bool,
) -> Layer | None:
    b = _bounds(geom, hand_only=False)
    if b is None:
        return None
    x0 = max(0, math.floor(b[0]) - 1)
    y0 = max(0, math.floor(b[1]) - 1)
    x1 = min(width, math.ceil(b[2]) + 2)
    y1 = min(height, math.ceil(b[3]) + 2)
    if x1 <= x0 or y1 <= y0:
        return None
    r = _Raster(x0, y0, x1 - x0, y1 - y0, ss, subject.unit_px)
    for s in geom.slabs:
        r.slab(s, subject.palette)
    for c in geom.capsules:
        r.capsule(c, subject.palette)
    col, cov, hand = r.shade(light, subject.rng, occlusion)
    return col, cov, hand, x0, y0


def _rasterize(subject: _Subject, width: int, height: int, light: LightParams) -> list[Layer]:
    """The subject as layers, back to front: arm, body and props at 1x, the hand supersampled.

    The hand is always in front of its own forearm and of the body behind it, so painting the
    layers in order is the same as one depth test, and the front layer's coverage is the hand mask.
    """
    g = subject.geom
    hand = HandGeometry([c for c in g.capsules if c.hand], [s for s in g.slabs if s.hand])
    rest = HandGeometry([c for c in g.capsules if not c.hand], [s for s in g.slabs if not s.hand])
    layers: list[Layer] = []
    if rest.capsules or rest.slabs:
        back = _raster_layer(rest, subject, width, height, light, 1, occlusion=False)
        if back is not None:
            layers.append(back)
    if hand.capsules or hand.slabs:
        hb = _bounds(hand, hand_only=True)
        size = hb[3] - hb[1] if hb is not None else 0.0
        front = _raster_layer(hand, subject, width, height, light, 3 if size < 60 else 2, occlusion=True)
        if front is not None:
            layers.append(front)
    return layers


def _merge_layers(layers: list[Layer]) -> Layer | None:
    """Layers painted in order into one layer over their common bounding box."""
    if not layers:
        return None
    x0 = min(lay[3] for lay in layers)
    y0 = min(lay[4] for lay in layers)
    x1 = max(lay[3] + lay[1].shape[1] for lay in layers)
    y1 = max(lay[4] + lay[1].shape[0] for lay in layers)
    col = np.zeros((y1 - y0, x1 - x0, 3))
    cov = np.zeros((y1 - y0, x1 - x0))
    hand = np.zeros((y1 - y0, x1 - x0))
    for c, a, hnd, lx, ly in layers:
        h, w = a.shape
        sl = (slice(ly - y0, ly - y0 + h), slice(lx - x0, lx - x0 + w))
        col[sl] = col[sl] * (1.0 - a)[..., None] + c
        hand[sl] = hand[sl] * (1.0 - a) + hnd
        cov[sl] = cov[sl] * (1.0 - a) + a
    return col, cov, hand, x0, y0


# ---------------------------------------------------------------------------------------------
# Subjects


def _place(
    bounds: tuple[float, float, float, float],
    width: int,
    height: int,
    rng: np.random.Generator,
    anchor: tuple[float, float] | None = None,
) -> tuple[float, float]:
    """Offset that puts a box of these bounds (relative to the origin) fully inside the frame.

    With ``anchor``, the box centre goes to that fraction of the frame instead.
    """
    bw, bh = bounds[2] - bounds[0], bounds[3] - bounds[1]
    if anchor is not None:
        return anchor[0] * width - bw / 2.0 - bounds[0], anchor[1] * height - bh / 2.0 - bounds[1]
    m = 3.0
    left = float(rng.uniform(m, width - bw - m)) if width - bw - 2 * m > 0 else (width - bw) / 2.0
    top = float(rng.uniform(m, height - bh - m)) if height - bh - 2 * m > 0 else (height - bh) / 2.0
    return left - bounds[0], top - bounds[1]


_HAND_LENGTH_M = 0.19  # one hand-length unit L of the hand model, in metres (wrist to middle fingertip)


def _person(
    head: tuple[float, float],
    px_m: float,
    z0: float,
    palette: Palette,
    rng: np.random.Generator,
    arms_down: bool,
) -> tuple[list[Capsule], list[Slab]]:
    """Head (with hair, eyes, brows, nose, mouth, ears), neck and torso, in image pixels (y down)."""
    hx, hy = head

    def p(x: float, y: float, z: float) -> np.ndarray:
        return np.array([hx + x * px_m, hy + y * px_m, z0 + z * px_m])

    hair_tone = float(rng.uniform(0.03, 0.45))
    hair = _c3(np.clip(hair_tone * np.array([rng.uniform(0.5, 0.8), rng.uniform(0.7, 0.9), 1.0]), 0, 1))
    dark = _c3(np.array(palette.skin) * 0.18)
    lip = _c3(np.array(palette.skin) * np.array([0.7, 0.62, 0.85]))
    skin_front = np.array([0.0, 0.0, 1.0])

    def skin(a: np.ndarray, b: np.ndarray, ra: float, rb: float) -> Capsule:
        return Capsule(a, b, ra * px_m, rb * px_m, hand=False, dorsal=skin_front)

    def prop(a: np.ndarray, b: np.ndarray, r: float, color: tuple[float, float, float]) -> Capsule:
        return Capsule(a, b, r * px_m, r * px_m, hand=False, color=color)

    caps = [
        skin(p(0, -0.045, 0), p(0, 0.03, 0), 0.08, 0.066),
        Capsule(p(0, -0.07, -0.03), p(0, 0.0, -0.05), 0.088 * px_m, 0.082 * px_m, hand=False, color=hair),
        skin(p(0, 0.07, -0.03), p(0, 0.17, -0.03), 0.052, 0.056),
        skin(p(0.0, 0.0, 0.07), p(0.0, 0.025, 0.078), 0.012, 0.016),
        Capsule(
            p(-0.022, 0.052, 0.06), p(0.022, 0.052, 0.06), 0.005 * px_m, 0.005 * px_m, hand=False, color=lip
        ),
    ]
    for side in (-1.0, 1.0):
        caps.append(skin(p(side * 0.077, 0.0, -0.01), p(side * 0.077, 0.012, -0.01), 0.017, 0.015))
        caps.append(prop(p(side * 0.03, -0.01, 0.062), p(side * 0.03, -0.01, 0.062), 0.011, dark))
        caps.append(prop(p(side * 0.014, -0.033, 0.066), p(side * 0.046, -0.036, 0.064), 0.0045, hair))
        if arms_down:
            caps.append(
                Capsule(
                    p(side * 0.2, 0.24, -0.06),
                    p(side * 0.24, 0.8, -0.06),
                    0.055 * px_m,
                    0.05 * px_m,
                    hand=False,
                    material="sleeve",
                )
            )
    torso = np.array(
        [
            p(-0.16, 0.16, -0.08),
            p(0.16, 0.16, -0.08),
            p(0.225, 0.22, -0.08),
            p(0.235, 0.35, -0.08),
            p(0.22, 1.7, -0.08),
            p(-0.22, 1.7, -0.08),
            p(-0.235, 0.35, -0.08),
            p(-0.225, 0.22, -0.08),
        ]
    )
    slab = Slab(
        points=torso,
        normal=np.array([0.0, 0.0, 1.0]),
        thickness=0.2 * px_m,
        cut_origin=np.zeros(3),
        cut_normal=np.zeros(3),
        hand=False,
        color=palette.sleeve,
    )
    return caps, [slab]


def _sizing_height(pose_name: str, shape: HandShape, posed: HandGeometry, style: str) -> float:
    """The height of the hand, in hand-length units, that is drawn ``hand_height_m`` tall.

    ``stylized`` (the cascades' training look): the gesture's own box, so every gesture's box is
    ``hand_height_m`` tall at the distance (the shipped ``hand_per_box`` were fitted so), which draws
    a fist 1.7 and a sideways go hand 2 times as large as the open hand. ``realistic``: one hand
    whatever it shows, as a real one is: the open palm's box is ``hand_height_m`` tall (as in both
    looks), and any other pose is drawn at the scale of this person's open hand held upright (the
    palm pose without jitter), so its box is shorter than the palm's (a fist's about 0.6, go's 0.5).
    """
    if style == "stylized" or pose_name == "palm":
        _x0, y0, _x1, y1 = posed.hand_extent()
    else:
        _x0, y0, _x1, y1 = build_hand(base_pose("palm", style), shape).hand_extent()
    return float(y1 - y0)


def _hand_subject(
    pose_name: str,
    spec: SceneSpec,
    rng: np.random.Generator,
    palette: Palette,
    roll_deg: float,
    scale: float,
) -> tuple[_Subject, float]:
    w, h = spec.size
    pose = jittered_pose(pose_name, rng, style=spec.style)
    shape = random_shape(rng)
    drawn_body = bool(rng.uniform() < 0.7)
    with_body = drawn_body if spec.body is None else spec.body
    sleeve_start = float(rng.uniform(0.35, 1.0))
    upper_arm_deg = float(rng.uniform(5.0, 45.0))
    geom = build_hand(
        pose,
        shape,
        sleeve_start,
        forearm_length=0.26 / _HAND_LENGTH_M if with_body else 1.7,
        sleeve_extra=0.05 if with_body else 6.0,
    )
    target = camera.hand_height_px(spec.distance_m, spec.hand_height_m * scale, w, h, spec.diagonal_fov_deg)
    unit = target / _sizing_height(pose_name, shape, geom, spec.style)
    geom = geom.transformed(rotation(roll_deg))
    placed = _to_screen(geom, unit, 0.0, 0.0)
    hb = _bounds(placed, hand_only=True)
    assert hb is not None
    dx, dy = _place(hb, w, h, rng, spec.anchor)
    screen = _to_screen(geom, unit, dx, dy)
    if with_body:
        # the person behind the hand, scaled like the hand (stylized: a go hand drawn larger brings
        # its body closer)
        px_m = unit / _HAND_LENGTH_M
        d_app = camera.focal_px(w, h, spec.diagonal_fov_deg) / px_m
        px_body = px_m * d_app / (d_app + 0.25)
        fore = next(c for c in screen.capsules if not c.hand and c.material == "skin")
        elbow = fore.b
        side = 1.0 if pose.handedness == "right" else -1.0
        a = math.radians(upper_arm_deg)
        shoulder = elbow + np.array([side * math.sin(a), -math.cos(a), 0.0]) * 0.29 * px_body
        shoulder[2] = -0.25 * px_m
        head = (float(shoulder[0]) + side * 0.19 * px_body, float(shoulder[1]) - 0.2 * px_body)
        caps, slabs = _person(head, px_body, -0.3 * px_m, palette, rng, arms_down=False)
        r_arm = 0.05 * px_body
        caps.append(Capsule(elbow, shoulder, r_arm, r_arm * 1.1, hand=False, material="sleeve"))
        screen = HandGeometry(screen.capsules + caps, screen.slabs + slabs)
    return _Subject(screen, unit, palette, rng), target


def _face_subject(spec: SceneSpec, rng: np.random.Generator, palette: Palette) -> _Subject:
    """A person facing the camera with their arms down: a face, not a hand."""
    w, h = spec.size
    px_m = camera.focal_px(w, h, spec.diagonal_fov_deg) * float(rng.uniform(0.9, 1.1)) / spec.distance_m
    head_b = (-0.09 * px_m, -0.14 * px_m, 0.09 * px_m, 0.12 * px_m)
    dx, dy = _place(head_b, w, h, rng, spec.anchor)
    caps, slabs = _person((dx, dy), px_m, 0.0, palette, rng, arms_down=True)
    return _Subject(HandGeometry(caps, slabs), px_m, palette, rng)


def _standing_subject(spec: SceneSpec, rng: np.random.Generator, palette: Palette) -> _Subject:
    """The operator standing with their hands down: at their sides, or one or both held in front of
    the body, with the arms a little apart or close (drawn from ``rng``). The head goes where
    ``spec.anchor`` says, about where it is when a gesture is raised."""
    w, h = spec.size
    px_m = camera.focal_px(w, h, spec.diagonal_fov_deg) / spec.distance_m
    head_b = (-0.09 * px_m, -0.14 * px_m, 0.09 * px_m, 0.12 * px_m)
    hx, hy = _place(head_b, w, h, rng, spec.anchor)
    caps, slabs = _person((hx, hy), px_m, 0.0, palette, rng, arms_down=False)

    def p(x: float, y: float, z: float) -> np.ndarray:
        return np.array([hx + x * px_m, hy + y * px_m, z * px_m])

    front = {-1.0: bool(rng.uniform() < 0.35), 1.0: bool(rng.uniform() < 0.35)}
    for side in (-1.0, 1.0):
        shoulder = p(side * 0.2, 0.24, -0.06)
        if front[side]:
            # forearm across the belly: elbow at the waist, hand near the middle of the body
            elbow = p(side * float(rng.uniform(0.22, 0.26)), float(rng.uniform(0.52, 0.58)), -0.02)
            wrist = p(side * float(rng.uniform(0.02, 0.1)), float(rng.uniform(0.66, 0.76)), 0.08)
            tip = wrist + np.array([-side * 0.1, 0.04, 0.0]) * px_m
        else:
            elbow = p(side * float(rng.uniform(0.23, 0.27)), 0.52, -0.06)
            wrist = p(side * float(rng.uniform(0.24, 0.3)), float(rng.uniform(0.78, 0.82)), -0.05)
            tip = wrist + np.array([side * 0.01, 0.17, 0.0]) * px_m
        for a, b, ra, rb in ((shoulder, elbow, 0.055, 0.05), (elbow, wrist, 0.048, 0.04)):
            caps.append(Capsule(a, b, ra * px_m, rb * px_m, hand=False, material="sleeve"))
        # the relaxed hand, seen from the side or the back: a tapered skin shape, fingers together
        caps.append(
            Capsule(wrist, tip, 0.034 * px_m, 0.026 * px_m, hand=False, dorsal=np.array([0.0, 0.0, 1.0]))
        )
    return _Subject(HandGeometry(caps, slabs), px_m, palette, rng)


def _object_subject(spec: SceneSpec, rng: np.random.Generator, palette: Palette) -> _Subject:
    w, h = spec.size
    f = camera.focal_px(w, h, spec.diagonal_fov_deg)
    size_m = float(rng.uniform(0.08, 0.25))
    px = f * size_m / spec.distance_m
    col = _c3(np.clip(np.array(palette.skin) * rng.uniform(0.85, 1.15, 3), 0, 1))
    kind = int(rng.integers(0, 3))
    caps: list[Capsule] = []
    slabs: list[Slab] = []
    if kind == 0:  # ball
        caps.append(Capsule(np.zeros(3), np.zeros(3), 0.5, 0.5, hand=False, color=col))
    elif kind == 1:  # bottle / roll
        ang = float(rng.uniform(-0.6, 0.6))
        d = np.array([math.sin(ang), math.cos(ang), 0.0]) * 0.5
        caps.append(Capsule(-d, d, 0.2, 0.2 * float(rng.uniform(0.7, 1.1)), hand=False, color=col))
    else:  # box
        bw, bh = float(rng.uniform(0.5, 1.0)), float(rng.uniform(0.5, 1.0))
        pts = np.array(
            [(-bw / 2, -bh / 2, 0.0), (bw / 2, -bh / 2, 0.0), (bw / 2, bh / 2, 0.0), (-bw / 2, bh / 2, 0.0)]
        )
        rot = rotation(float(rng.uniform(-30, 30)), float(rng.uniform(-30, 30)), float(rng.uniform(-20, 20)))
        sl = Slab(pts, np.array([0.0, 0.0, 1.0]), 0.35, np.zeros(3), np.zeros(3), hand=False, color=col)
        slabs.append(HandGeometry([], [sl]).transformed(rot).slabs[0])
    g = HandGeometry(caps, slabs).transformed(np.diag([px, px, px]))
    for c in g.capsules:
        c.ra *= px
        c.rb *= px
    for s in g.slabs:
        s.thickness *= px
    b = _bounds(g, hand_only=False)
    assert b is not None
    dx, dy = _place(b, w, h, rng, spec.anchor)
    return _Subject(g.transformed(np.eye(3), np.array([dx, dy, 0.0])), px, palette, rng)


def _arm_subject(spec: SceneSpec, rng: np.random.Generator, palette: Palette) -> _Subject:
    """A forearm and sleeve crossing the frame with the hand outside it."""
    w, h = spec.size
    shape = random_shape(rng)
    unit = camera.hand_height_px(spec.distance_m, spec.hand_height_m, w, h, spec.diagonal_fov_deg) / 0.9
    caps = forearm(shape, 0.0, float(rng.uniform(0.3, 1.0)))
    ang = float(rng.uniform(-60.0, 60.0))  # forearm direction from the wrist, 0 = straight down
    geom = HandGeometry(caps, []).transformed(rotation(ang))
    # wrist just outside the top (or a side) edge; the arm comes into the frame from there
    side = int(rng.integers(0, 3))
    if side == 0:
        cx, cy = float(rng.uniform(0.15, 0.85)) * w, -0.15 * unit
    elif side == 1:
        cx, cy = -0.15 * unit, float(rng.uniform(0.1, 0.6)) * h
        geom = geom.transformed(rotation(90.0))
    else:
        cx, cy = w + 0.15 * unit, float(rng.uniform(0.1, 0.6)) * h
        geom = geom.transformed(rotation(-90.0))
    return _Subject(_to_screen(geom, unit, cx, cy), unit, palette, rng)


# ---------------------------------------------------------------------------------------------
# Camera pipeline


def _rgb_to_yuv420(img: np.ndarray) -> np.ndarray:
    """BGR uint8 → planar I420 (BT.601 limited range), integer arithmetic."""
    b = img[..., 0].astype(np.int32)
    g = img[..., 1].astype(np.int32)
    r = img[..., 2].astype(np.int32)
    y = ((66 * r + 129 * g + 25 * b + 128) >> 8) + 16
    u = ((-38 * r - 74 * g + 112 * b + 128) >> 8) + 128
    v = ((112 * r - 94 * g - 18 * b + 128) >> 8) + 128
    h, w = y.shape
    u2 = (u[0::2, 0::2] + u[1::2, 0::2] + u[0::2, 1::2] + u[1::2, 1::2] + 2) >> 2
    v2 = (v[0::2, 0::2] + v[1::2, 0::2] + v[0::2, 1::2] + v[1::2, 1::2] + 2) >> 2
    out = np.empty((h * 3 // 2, w), dtype=np.uint8)
    out[:h] = np.clip(y, 0, 255)
    out[h : h + h // 4] = np.clip(u2, 0, 255).reshape(h // 4, w)
    out[h + h // 4 :] = np.clip(v2, 0, 255).reshape(h // 4, w)
    return out


def _yuv420_to_rgb(yuv: np.ndarray, w: int, h: int) -> np.ndarray:
    y = yuv[:h].astype(np.int32) - 16
    u = yuv[h : h + h // 4].reshape(h // 2, w // 2).astype(np.int32) - 128
    v = yuv[h + h // 4 : h + h // 2].reshape(h // 2, w // 2).astype(np.int32) - 128
    u = np.repeat(np.repeat(u, 2, axis=0), 2, axis=1)
    v = np.repeat(np.repeat(v, 2, axis=0), 2, axis=1)
    c = 298 * y + 128
    r = (c + 409 * v) >> 8
    g = (c - 100 * u - 208 * v) >> 8
    b = (c + 516 * u) >> 8
    return np.clip(np.stack([b, g, r], axis=-1), 0, 255).astype(np.uint8)


def h264_roundtrip(img: np.ndarray, crf: int) -> np.ndarray:
    """Encode ``img`` (BGR uint8, even size) as one H.264 IDR frame with libx264 and decode it again.

    One thread and fixed options make the result deterministic; this is the blocking and
    ringing the drone's 360p stream puts on every frame.
    """
    h, w = img.shape[:2]
    enc = av.CodecContext.create("libx264", "w")
    enc.width = w
    enc.height = h
    enc.pix_fmt = "yuv420p"
    enc.thread_count = 1
    enc.options = {"crf": str(crf), "preset": "veryfast", "tune": "zerolatency", "threads": "1"}
    frame = av.VideoFrame.from_ndarray(_rgb_to_yuv420(img), format="yuv420p")
    packets = list(enc.encode(frame)) + list(enc.encode(None))
    dec = av.CodecContext.create("h264", "r")
    dec.thread_count = 1
    out: list[Any] = []
    for p in packets:
        out += dec.decode(p)
    out += dec.decode(None)
    if not out:
        return img
    yuv = out[-1].to_ndarray(format="yuv420p")
    return _yuv420_to_rgb(np.ascontiguousarray(yuv), w, h)


def _motion_blur(img: np.ndarray, length: float, angle: float) -> np.ndarray:
    """Average of shifted copies along a line (integer shifts, uint16 sums: exact everywhere)."""
    n = max(1, round(length))
    if n <= 1:
        return img
    h, w = img.shape[:2]
    pad = n + 1
    big = np.pad(img, ((pad, pad), (pad, pad), (0, 0)), mode="edge").astype(np.uint16)
    acc = np.zeros(img.shape, dtype=np.uint16)
    for k in range(n):
        s = k - (n - 1) / 2.0
        ox = round(s * math.cos(angle))
        oy = round(s * math.sin(angle))
        acc += big[pad + oy : pad + oy + h, pad + ox : pad + ox + w]
    return ((acc + n // 2) // n).astype(np.uint8)


@dataclass(frozen=True)
class _CamParams:
    motion_px: float
    motion_angle: float
    defocus_sigma: float
    crf: int


_LUT_SIZE = 16384


@functools.lru_cache(maxsize=128)
def tone_lut(gamma: float) -> np.ndarray:
    """Tone curve ``x ** gamma`` sampled at ``_LUT_SIZE`` levels, to uint8 (scalar libm: same everywhere).

    Cached: lighting draws gamma in steps of 0.005. Do not modify the returned array.
    """
    step = 1.0 / (_LUT_SIZE - 1)
    pw = math.pow
    vals = np.array([pw(i * step, gamma) for i in range(_LUT_SIZE)])
    return np.clip(np.rint(vals * 255.0), 0, 255).astype(np.uint8)


def tone(sig: np.ndarray, gamma: float, lut: np.ndarray | None = None) -> np.ndarray:
    """Exposed linear signal (float, 0..1) → 8-bit pixel values through the tone curve."""
    table = tone_lut(gamma) if lut is None else lut
    idx = np.rint(np.clip(sig, 0.0, 1.0) * np.float32(_LUT_SIZE - 1)).astype(np.int32)
    return table[idx]


def expose(linear: np.ndarray, light: LightParams) -> np.ndarray:
    """Scene radiance → sensor signal: illumination falloff, exposure and white balance (float32)."""
    h, w = linear.shape[:2]
    wb = np.array(light.white_balance, dtype=np.float32)
    sig = linear.astype(np.float32) * illumination_map(w, h, light)[..., None]
    return sig * (np.float32(light.exposure) * wb)


def _camera(
    linear: np.ndarray, light: LightParams, rng: np.random.Generator, spec: SceneSpec
) -> tuple[np.ndarray, _CamParams]:
    """Scene radiance (float, 0..1ish) → what the drone's decoder hands over (BGR uint8)."""
    h, w = linear.shape[:2]
    motion = float(rng.uniform(0.0, 6.0)) if rng.uniform() < 0.45 else 0.0
    angle = float(rng.uniform(0.0, math.pi))
    defocus = float(rng.uniform(0.0, 1.3)) if rng.uniform() < 0.5 else 0.0
    crf = int(rng.integers(22, 33))
    sig = expose(linear, light)
    noise = rng.standard_normal((h, w, 3), dtype=np.float32)
    blotch = rng.standard_normal((h // 2, w // 2, 3), dtype=np.float32)
    if not spec.degrade:
        return tone(sig, light.gamma), _CamParams(0.0, 0.0, 0.0, 0)
    # sensor noise: read noise plus shot noise, in the linear domain before the tone curve; the
    # half-resolution part stands for demosaicing and denoising blotches, which survive H.264
    sd = np.float32(light.noise_sigma / 255.0) * np.sqrt(np.float32(0.35) + np.clip(sig, 0.0, 1.0) * 0.65)
    blotch_up = np.repeat(np.repeat(blotch, 2, axis=0), 2, axis=1)
    sig = sig + sd * (noise * np.float32(0.6) + blotch_up * np.float32(0.6))
    img = tone(sig, light.gamma)
    img = _motion_blur(img, motion, angle)
    if defocus > 0.05:
        img = cv2.GaussianBlur(img, (0, 0), defocus)  # 8-bit Gaussian blur is bit-exact in OpenCV 4
    if spec.compress:
        img = h264_roundtrip(img, crf)
    else:
        crf = 0
    return img, _CamParams(motion, angle, defocus, crf)


# ---------------------------------------------------------------------------------------------


def _box_of(mask: np.ndarray) -> tuple[int, int, int, int] | None:
    ys = np.flatnonzero(mask.any(axis=1))
    if len(ys) == 0:
        return None
    xs = np.flatnonzero(mask.any(axis=0))
    return int(xs[0]), int(ys[0]), int(xs[-1] - xs[0] + 1), int(ys[-1] - ys[0] + 1)


@dataclass
class Composition:
    """A scene before the camera: linear radiance plus the pieces the live camera reuses."""

    spec: SceneSpec
    background: np.ndarray
    """Background radiance (h, w, 3) float64, 0..1."""
    linear: np.ndarray
    """Background with the subject composited, (h, w, 3) float64."""
    layer: Layer | None
    """The subject alone: premultiplied colour, coverage, hand coverage, and its top-left (x0, y0)."""
    mask: np.ndarray
    subject_mask: np.ndarray
    light: LightParams
    palette: Palette
    pose: str | None
    handedness: str | None
    hand_height_px: float | None
    rotation_deg: float
    hand_scale: float
    rng_cam: np.random.Generator


def compose_scene(spec: SceneSpec) -> Composition:
    """Draw ``spec``'s background and subject in linear radiance (no camera effects yet)."""
    spec.validate()
    w, h = spec.size
    seeds = np.random.SeedSequence(spec.seed).spawn(6)
    rng_bg, rng_light, rng_subject, rng_pose, rng_cam, rng_other = (
        np.random.Generator(np.random.PCG64(s)) for s in seeds
    )
    bg = background(spec.background, w, h, rng_bg)
    light = draw_lighting(spec.lighting, rng_light)
    palette = skin_palette(rng_subject)
    roll = spec.rotation_deg if spec.rotation_deg is not None else float(rng_subject.uniform(-20.0, 20.0))
    scale = spec.hand_scale if spec.hand_scale is not None else float(rng_subject.uniform(0.94, 1.06))
    bg_linear = bg.astype(np.float64) / 255.0
    linear = bg_linear.copy()
    mask = np.zeros((h, w), dtype=bool)
    subject_mask = np.zeros((h, w), dtype=bool)
    pose_name: str | None = None
    handedness: str | None = None
    target: float | None = None
    subject: _Subject | None = None
    layer = None
    if spec.gesture in GESTURES:
        pose_name = spec.gesture
    elif spec.gesture == "other":
        pose_name = spec.other or OTHER_POSES[int(rng_other.integers(0, len(OTHER_POSES)))]
    if pose_name is not None:
        if pose_name == "face":
            subject = _face_subject(spec, rng_pose, palette)
        elif pose_name == STANDING:
            subject = _standing_subject(spec, rng_pose, palette)
        elif pose_name == "skin_object":
            subject = _object_subject(spec, rng_pose, palette)
        elif pose_name == "arm":
            subject = _arm_subject(spec, rng_pose, palette)
        else:
            subject, target = _hand_subject(pose_name, spec, rng_pose, palette, roll, scale)
            handedness = "left" if pose_name in ("go", "v_shape", "little_finger") else "right"
    if subject is not None:
        layers = _rasterize(subject, w, h, light)
        for col, cov, handcov, x0, y0 in layers:
            ph, pw = cov.shape
            region = linear[y0 : y0 + ph, x0 : x0 + pw]
            region *= (1.0 - cov)[..., None]
            region += col
            subject_mask[y0 : y0 + ph, x0 : x0 + pw] |= cov >= 0.5
            mask[y0 : y0 + ph, x0 : x0 + pw] |= handcov >= 0.5
        layer = _merge_layers(layers)
    return Composition(
        spec=spec,
        background=bg_linear,
        linear=linear,
        layer=layer,
        mask=mask,
        subject_mask=subject_mask,
        light=light,
        palette=palette,
        pose=pose_name,
        handedness=handedness,
        hand_height_px=target,
        rotation_deg=roll,
        hand_scale=scale,
        rng_cam=rng_cam,
    )


def render_scene(spec: SceneSpec) -> RenderedScene:
    """Render ``spec``: image, hand mask, tight box (five gestures only) and full truth."""
    comp = compose_scene(spec)
    w, h = spec.size
    light = comp.light
    img, cam = _camera(comp.linear, light, comp.rng_cam, spec)
    box = _box_of(comp.mask) if spec.gesture in GESTURES else None
    truth = SceneTruth(
        gesture=spec.gesture,
        pose=comp.pose,
        handedness=comp.handedness,
        box=box,
        subject_box=_box_of(comp.subject_mask),
        distance_m=spec.distance_m,
        distance_band=distance_band(spec.distance_m),
        lighting=spec.lighting,
        background=spec.background,
        seed=spec.seed,
        width=w,
        height=h,
        hand_height_px=comp.hand_height_px,
        rotation_deg=comp.rotation_deg,
        hand_scale=comp.hand_scale,
        skin_bgr=comp.palette.skin,
        exposure=light.exposure,
        gamma=light.gamma,
        noise_sigma=light.noise_sigma,
        white_balance=light.white_balance,
        light_dir=light.light_dir,
        motion_blur_px=cam.motion_px,
        defocus_sigma_px=cam.defocus_sigma,
        h264_crf=cam.crf or None,
    )
    return RenderedScene(image=img, mask=comp.mask, box=box, truth=truth)
