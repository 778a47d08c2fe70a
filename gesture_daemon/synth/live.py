"""The operator as the simulated drone's front camera sees them, fast enough for 30 frames/s.

Owns: :class:`OperatorCamera`, which caches one toned background per (lighting, background) and one
hand sprite per (gesture, lighting, background, distance bucket), both bounded (``MAX_BACKDROPS``,
``MAX_SPRITES`` and ``MAX_SPRITE_BYTES``, least recently used out first), then per frame scales the sprite
to the exact distance, sways it a little with time, pastes it where the operator's bearing puts
them (``focal * tan(bearing)`` off the centre, so an operator off to the side leaves the picture at
its edge) and adds sensor noise from a small precomputed bank. Must not: open sockets, read clocks (time is the ``t_s`` argument), or encode video
(the simulator's video server does that).

Each frame is a pure function of its arguments and the camera's seed.
"""

from __future__ import annotations

import math
from collections import OrderedDict
from dataclasses import dataclass

import cv2
import numpy as np

from gesture_daemon.config import GESTURES
from gesture_daemon.logs import get_logger
from gesture_daemon.synth.camera import focal_px
from gesture_daemon.synth.render import (
    OTHER_POSES,
    STANDING,
    SceneSpec,
    SceneSpecError,
    compose_scene,
    expose,
    tone_lut,
)
from gesture_daemon.synth.scene import BACKGROUNDS, LIGHTINGS, illumination_map

BUCKET_RATIO = 1.5
"""Sprites are cached at distances ``BUCKET_RATIO ** k`` metres and rescaled in between (±22 %)."""
MAX_SPRITES = 64
MAX_SPRITE_BYTES = 128 * 2**20
"""The sprite cache holds at most this many sprites and this many bytes of pixels (a 640x360
sprite is 0.2-3 MB, all a random flight uses at one lighting and background about 30 MB; 720p
sprites are four times that), so a long flight's memory levels off."""
MAX_BACKDROPS = 4
"""Toned backgrounds kept (one per lighting and background: all there are; about 12 MB each at
640x360 with its noise bank)."""
MIN_DISTANCE_M = 0.2
MAX_DISTANCE_M = 8.0
NOISE_BANK = 8
STANDING_VARIANTS = 3
STANDING_VARIANT_S = 20.0
"""Between gestures the operator stands with their hands down in one of ``STANDING_VARIANTS`` ways
(at their sides, one or both in front of them), changing every ``STANDING_VARIANT_S`` seconds."""
ABSENT = "absent"
"""No operator at all: an empty picture (they walked off, or stand behind the camera)."""
MAX_BEARING_DEG = 80.0
"""Bearings are clamped to this for the offset (far outside the picture either way)."""
PAD_FRACTION = 0.3
"""Where a sprite touches the frame edge it is extended by this fraction of the frame (edge pixels
repeated: the arm and torso simply continue), so rescaling and sway never open a gap."""


@dataclass(frozen=True)
class LiveFrame:
    """One live frame and the truth box of the hand in it (None when no gesture is shown)."""

    image: np.ndarray
    box: tuple[int, int, int, int] | None


@dataclass
class _Backdrop:
    image: np.ndarray  # toned background, uint8
    noise: list[np.ndarray]  # int16 noise frames
    lut: np.ndarray


@dataclass
class _Sprite:
    color: np.ndarray  # toned colour (h, w, 3) float32, not premultiplied
    alpha: np.ndarray  # (h, w, 1) float32
    box: tuple[float, float, float, float] | None  # hand box in sprite coordinates
    anchor: tuple[float, float]  # point of the sprite that sits at the frame anchor
    origin: tuple[int, int]  # where the sprite's top-left was in the rendered frame


def _nbytes(sprite: _Sprite | None) -> int:
    return 0 if sprite is None else sprite.color.nbytes + sprite.alpha.nbytes


class OperatorCamera:
    """Frames of an operator showing a gesture, for the simulator's video stream.

    ``frame(gesture, lighting, background, distance_m, t_s)`` returns BGR uint8 (height, width, 3).
    ``gesture`` is one of ``config.GESTURES``, ``"none"`` (or None: the operator stands with their
    hands down), ``"absent"`` (nobody in the picture), ``"other"`` or an ``OTHER_POSES`` name. The first frame of a new gesture/lighting/background/distance bucket
    renders a sprite (0.1-0.3 s); later frames only rescale and paste it (about 1-5 ms). Buckets are
    50 % apart, so a drone flying from 0.5 m to 3 m crosses about five; :meth:`warm` renders them ahead.
    """

    def __init__(
        self,
        width: int = 640,
        height: int = 360,
        seed: int = 0,
        anchor: tuple[float, float] = (0.5, 0.45),
        max_sprites: int = MAX_SPRITES,
        body: bool = True,
        style: str = "realistic",
        max_sprite_bytes: int = MAX_SPRITE_BYTES,
        max_backdrops: int = MAX_BACKDROPS,
    ) -> None:
        if width % 2 or height % 2 or width < 32 or height < 32:
            raise SceneSpecError(f"camera size must be even and at least 32x32, got {width}x{height}")
        self.width = width
        self.height = height
        self.seed = seed
        self.anchor = anchor
        self.max_sprites = max(1, max_sprites)
        self.max_sprite_bytes = max_sprite_bytes
        self.max_backdrops = max(1, max_backdrops)
        self.body = body
        self.style = style  # synth.hand.STYLES
        self._backdrops: OrderedDict[tuple[str, str], _Backdrop] = OrderedDict()
        self._sprites: OrderedDict[tuple[str, str, str, int, int], _Sprite | None] = OrderedDict()
        self._sprite_bytes = 0

    # -- caches ------------------------------------------------------------------------------

    def _backdrop(self, lighting: str, background: str) -> _Backdrop:
        key = (lighting, background)
        bd = self._backdrops.get(key)
        if bd is not None:
            self._backdrops.move_to_end(key)
            return bd
        spec = SceneSpec(
            "none", lighting, background, 1.0, seed=self.seed, size=(self.width, self.height), degrade=False
        )
        comp = compose_scene(spec)
        lut = tone_lut(comp.light.gamma)
        sig = expose(comp.background, comp.light)
        idx = np.rint(np.clip(sig, 0.0, 1.0) * np.float32(len(lut) - 1)).astype(np.int32)
        image = lut[idx]
        rng = np.random.Generator(np.random.PCG64(np.random.SeedSequence([self.seed, 7, len(lighting)])))
        sigma = comp.light.noise_sigma * 0.8
        noise = [
            np.rint(rng.normal(0.0, sigma, size=(self.height, self.width, 3))).astype(np.int16)
            for _ in range(NOISE_BANK)
        ]
        bd = _Backdrop(image=image, noise=noise, lut=lut)
        self._backdrops[key] = bd
        while len(self._backdrops) > self.max_backdrops:
            self._backdrops.popitem(last=False)
        return bd

    @staticmethod
    def _bucket(distance_m: float) -> int:
        return round(math.log(distance_m) / math.log(BUCKET_RATIO))

    def _scene_gesture(self, gesture: str | None) -> tuple[str, str | None]:
        if gesture == ABSENT:
            return "none", None
        if gesture is None or gesture == "none":
            return "other", STANDING
        if gesture in GESTURES or gesture == "other":
            return gesture, None
        if gesture in OTHER_POSES:
            return "other", gesture
        raise SceneSpecError(f"unknown gesture {gesture!r}")

    def _sprite(
        self, gesture: str, lighting: str, background: str, bucket: int, variant: int = 0
    ) -> _Sprite | None:
        key = (gesture, lighting, background, bucket, variant)
        if key in self._sprites:
            self._sprites.move_to_end(key)
            return self._sprites[key]
        scene_gesture, other = self._scene_gesture(gesture)
        sprite: _Sprite | None = None
        if scene_gesture != "none":
            d = BUCKET_RATIO**bucket
            spec = SceneSpec(
                scene_gesture,
                lighting,
                background,
                d,
                seed=self.seed + 7919 * variant,
                size=(self.width, self.height),
                other=other if other is not None else ("relaxed" if scene_gesture == "other" else None),
                rotation_deg=0.0,
                hand_scale=1.0,
                degrade=False,
                anchor=self.anchor,
                body=self.body,
                style=self.style,
            )
            sprite = self._make_sprite(spec)
        self._sprites[key] = sprite
        self._sprite_bytes += _nbytes(sprite)
        get_logger("synth").debug(
            "synth_sprite_rendered", gesture=gesture, lighting=lighting, background=background, bucket=bucket
        )
        # least recently used out first; the sprite just made always stays
        while len(self._sprites) > 1 and (
            len(self._sprites) > self.max_sprites or self._sprite_bytes > self.max_sprite_bytes
        ):
            _, old = self._sprites.popitem(last=False)
            self._sprite_bytes -= _nbytes(old)
        return sprite

    @property
    def cache_sizes(self) -> dict[str, int]:
        """What the caches hold now: sprites, their bytes, backdrops."""
        return {
            "sprites": len(self._sprites),
            "sprite_bytes": self._sprite_bytes,
            "backdrops": len(self._backdrops),
        }

    def _make_sprite(self, spec: SceneSpec) -> _Sprite | None:
        comp = compose_scene(spec)
        if comp.layer is None:
            return None
        col, cov, handcov, x0, y0 = comp.layer
        h, w = cov.shape
        light = comp.light
        unpremult = col / np.maximum(cov, 1e-6)[..., None]
        illum = illumination_map(self.width, self.height, light)[y0 : y0 + h, x0 : x0 + w]
        wb = np.array(light.white_balance, dtype=np.float32)
        sig = unpremult.astype(np.float32) * illum[..., None] * (np.float32(light.exposure) * wb)
        lut = tone_lut(light.gamma)
        idx = np.rint(np.clip(sig, 0.0, 1.0) * np.float32(len(lut) - 1)).astype(np.int32)
        color_raw = lut[idx].astype(np.float32)
        alpha_raw = cov.astype(np.float32)
        # extend the sprite where it touches the frame edge, so sway and rescaling leave no gap
        pad = round(PAD_FRACTION * max(self.width, self.height))
        pads = (
            pad if y0 == 0 else 0,
            pad if y0 + h >= self.height else 0,
            pad if x0 == 0 else 0,
            pad if x0 + w >= self.width else 0,
        )
        color = np.asarray(cv2.copyMakeBorder(color_raw, *pads, cv2.BORDER_REPLICATE), dtype=np.float32)
        alpha = np.asarray(cv2.copyMakeBorder(alpha_raw, *pads, cv2.BORDER_REPLICATE), dtype=np.float32)[
            ..., None
        ]
        hand = handcov >= 0.5
        box: tuple[float, float, float, float] | None = None
        if hand.any() and spec.gesture in GESTURES:
            ys = np.flatnonzero(hand.any(axis=1))
            xs = np.flatnonzero(hand.any(axis=0))
            box = (
                float(xs[0] + pads[2]),
                float(ys[0] + pads[0]),
                float(xs[-1] - xs[0] + 1),
                float(ys[-1] - ys[0] + 1),
            )
        ax = self.anchor[0] * self.width - x0 + pads[2]
        ay = self.anchor[1] * self.height - y0 + pads[0]
        return _Sprite(color=color, alpha=alpha, box=box, anchor=(ax, ay), origin=(x0, y0))

    def warm(self, gestures: list[str], lighting: str, background: str, distances_m: list[float]) -> None:
        """Render the sprites these frames will need, ahead of time."""
        self._backdrop(lighting, background)
        for g in gestures:
            for d in distances_m:
                self._sprite(g, lighting, background, self._bucket(self._clamp(d)))

    @staticmethod
    def _clamp(distance_m: float) -> float:
        if not math.isfinite(distance_m):
            return MAX_DISTANCE_M
        return min(MAX_DISTANCE_M, max(MIN_DISTANCE_M, distance_m))

    # -- frames ------------------------------------------------------------------------------

    def render(
        self,
        gesture: str | None,
        lighting: str,
        background: str,
        distance_m: float,
        t_s: float,
        bearing_deg: float = 0.0,
    ) -> LiveFrame:
        """One frame and its hand box. ``bearing_deg`` is where the operator stands seen from the
        camera (positive = right of the picture); at 0 the hand is centred."""
        if lighting not in LIGHTINGS:
            raise SceneSpecError(f"unknown lighting {lighting!r}; expected one of {', '.join(LIGHTINGS)}")
        if background not in BACKGROUNDS:
            raise SceneSpecError(
                f"unknown background {background!r}; expected one of {', '.join(BACKGROUNDS)}"
            )
        g = "none" if gesture is None else gesture
        self._scene_gesture(g)
        bd = self._backdrop(lighting, background)
        img = bd.image.copy()
        box: tuple[int, int, int, int] | None = None
        d = self._clamp(distance_m)
        if g != ABSENT:
            bucket = self._bucket(d)
            variant = 0
            if g == "none" and math.isfinite(t_s):
                variant = math.floor(t_s / STANDING_VARIANT_S) % STANDING_VARIANTS
            sprite = self._sprite(g, lighting, background, bucket, variant)
            if sprite is not None:
                box = self._paste(img, sprite, BUCKET_RATIO**bucket / d, t_s, self._offset_px(bearing_deg))
        k = math.floor(t_s * 30.0) % NOISE_BANK if math.isfinite(t_s) else 0
        out = img.astype(np.int16)
        out += bd.noise[k]
        np.clip(out, 0, 255, out=out)
        return LiveFrame(out.astype(np.uint8), box)

    def frame(
        self,
        gesture: str | None,
        lighting: str,
        background: str,
        distance_m: float,
        t_s: float,
        bearing_deg: float = 0.0,
    ) -> np.ndarray:
        """BGR uint8 (height, width, 3): the operator showing ``gesture`` at ``distance_m`` and
        ``bearing_deg``, at time ``t_s``."""
        return self.render(gesture, lighting, background, distance_m, t_s, bearing_deg).image

    def _offset_px(self, bearing_deg: float) -> float:
        """Horizontal offset of the operator from the picture's centre at this bearing, in pixels."""
        if not math.isfinite(bearing_deg):
            return 0.0
        b = max(-MAX_BEARING_DEG, min(MAX_BEARING_DEG, bearing_deg))
        return focal_px(self.width, self.height) * math.tan(math.radians(b))

    def _paste(
        self, img: np.ndarray, sp: _Sprite, scale: float, t_s: float, offset_px: float = 0.0
    ) -> tuple[int, int, int, int] | None:
        t = t_s if math.isfinite(t_s) else 0.0
        size = sp.box[3] if sp.box is not None else 40.0
        sway_x = 0.05 * size * math.sin(2 * math.pi * 0.37 * t) + 0.01 * size * math.sin(
            2 * math.pi * 3.1 * t
        )
        sway_y = 0.03 * size * math.sin(2 * math.pi * 0.23 * t + 1.0)
        # affine map sprite → frame: scale about the sprite anchor, which lands on the frame anchor + sway
        fx = self.anchor[0] * self.width + sway_x + offset_px
        fy = self.anchor[1] * self.height + sway_y
        m = np.array([[scale, 0.0, fx - scale * sp.anchor[0]], [0.0, scale, fy - scale * sp.anchor[1]]])
        sh, sw = sp.alpha.shape[:2]
        x0 = max(0, math.floor(m[0, 2]))
        y0 = max(0, math.floor(m[1, 2]))
        x1 = min(self.width, math.ceil(m[0, 2] + scale * sw))
        y1 = min(self.height, math.ceil(m[1, 2] + scale * sh))
        if x1 <= x0 or y1 <= y0:
            return None
        local = m.copy()
        local[0, 2] -= x0
        local[1, 2] -= y0
        rw, rh = x1 - x0, y1 - y0
        col = cv2.warpAffine(
            sp.color, local, (rw, rh), flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT
        )
        a = cv2.warpAffine(sp.alpha, local, (rw, rh), flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT)
        a = a[..., None]
        region = img[y0:y1, x0:x1].astype(np.float32)
        img[y0:y1, x0:x1] = np.rint(region + (col - region) * a).astype(np.uint8)
        if sp.box is None:
            return None
        bx, by, bw, bh = sp.box
        nx0 = m[0, 2] + scale * bx
        ny0 = m[1, 2] + scale * by
        ix0, iy0 = max(0, round(nx0)), max(0, round(ny0))
        ix1 = min(self.width, round(nx0 + scale * bw))
        iy1 = min(self.height, round(ny0 + scale * bh))
        if ix1 <= ix0 or iy1 <= iy0:
            return None
        return ix0, iy0, ix1 - ix0, iy1 - iy0
