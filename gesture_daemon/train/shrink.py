"""Real hands at the drone's distances: labelled photographs shrunk onto a drone-sized frame.

Owns: turning a sample (a real photograph with hand boxes) into one whose hand is a chosen height
in a 640x360 (or 1280x720) frame, over a background, through JPEG at the quality a lossy link gives;
and the backgrounds (the renderer's clear and cluttered rooms, and real photographs from other
sessions with their hands painted out). Must not: run a recognizer (``train.evaluate`` does).

A composite is fully described by its ``Composite`` record (scale, offset, frame size, background,
quality), so a sample stays a small picklable value and the same seed gives the same frames.
The scale makes the sample's largest labelled box ``hand_px`` tall; the offset is drawn so that
every labelled box stays inside the frame. ``hand_px=None`` keeps the photograph at 0.75 of its
size (hands 75-225 px in 640x480 photos), the "full size" row.
"""

from __future__ import annotations

import zlib
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

import cv2
import numpy as np

if TYPE_CHECKING:
    from gesture_daemon.train.evaluate import Sample

FULL_SCALE = 0.75
JPEG_QUALITY = 75
PAINT_MARGIN = 0.2
"""Hand boxes of a background photograph are painted out with this margin on each side."""


@dataclass(frozen=True)
class Composite:
    """How one composite frame is made from its source photograph."""

    scale: float
    offset: tuple[int, int]
    frame: tuple[int, int]  # width, height
    background: str  # "synth:clear:SEED", "synth:cluttered:SEED" or "photo:PATH|x,y,w,h;..."
    jpeg_quality: int = JPEG_QUALITY

    def apply(self, photo: np.ndarray) -> np.ndarray:
        """This composite frame made from ``photo`` (``compose``)."""
        return compose(photo, self)


def _seed(*parts: object) -> int:
    return zlib.crc32("|".join(str(p) for p in parts).encode())


def background_image(spec: str, width: int, height: int) -> np.ndarray:
    """The background a ``Composite`` names, ``height x width`` BGR."""
    kind, _, rest = spec.partition(":")
    if kind == "synth":
        from gesture_daemon.synth.scene import background

        style, _, seed = rest.partition(":")
        return background(style, width, height, np.random.default_rng(int(seed)))
    if kind == "photo":
        path, _, boxes = rest.partition("|")
        image = cv2.imread(path, cv2.IMREAD_COLOR)
        if image is None:
            raise FileNotFoundError(path)
        mask = np.zeros(image.shape[:2], np.uint8)
        for b in filter(None, boxes.split(";")):
            x, y, w, h = (int(v) for v in b.split(","))
            mx, my = round(w * PAINT_MARGIN), round(h * PAINT_MARGIN)
            mask[max(0, y - my) : y + h + my, max(0, x - mx) : x + w + mx] = 255
        painted = cv2.inpaint(image, mask, 5, cv2.INPAINT_TELEA)
        # cover the frame: scale to fill, crop the centre
        s = max(width / painted.shape[1], height / painted.shape[0])
        big = cv2.resize(painted, (round(painted.shape[1] * s), round(painted.shape[0] * s)))
        y0 = (big.shape[0] - height) // 2
        x0 = (big.shape[1] - width) // 2
        return np.ascontiguousarray(big[y0 : y0 + height, x0 : x0 + width])
    raise ValueError(f"unknown background {spec!r}")


def compose(photo: np.ndarray, c: Composite) -> np.ndarray:
    """The composite frame: ``photo`` scaled and placed on the background, through JPEG."""
    width, height = c.frame
    frame = background_image(c.background, width, height).copy()
    ph, pw = photo.shape[:2]
    small = cv2.resize(
        photo,
        (max(1, round(pw * c.scale)), max(1, round(ph * c.scale))),
        interpolation=cv2.INTER_AREA if c.scale < 1 else cv2.INTER_LINEAR,
    )
    ox, oy = c.offset
    sh, sw = small.shape[:2]
    x0, y0 = max(0, ox), max(0, oy)
    x1, y1 = min(width, ox + sw), min(height, oy + sh)
    if x1 > x0 and y1 > y0:
        frame[y0:y1, x0:x1] = small[y0 - oy : y1 - oy, x0 - ox : x1 - ox]
    ok, data = cv2.imencode(".jpg", frame, [cv2.IMWRITE_JPEG_QUALITY, c.jpeg_quality])
    if not ok:  # pragma: no cover - OpenCV encodes any BGR frame
        raise RuntimeError("JPEG encoding failed")
    return np.asarray(cv2.imdecode(data, cv2.IMREAD_COLOR))


def photo_backgrounds(samples: Sequence[Sample], exclude_sessions: set[str]) -> list[str]:
    """Background specs from photographs of sessions not in ``exclude_sessions``, hands painted out."""
    out = []
    for s in samples:
        if s.transform or (s.session or "") in exclude_sessions:
            continue
        boxes = ";".join(",".join(str(v) for v in t.box) for t in s.objects)
        out.append(f"photo:{s.path}|{boxes}")
    return sorted(set(out))


def shrink_samples(
    samples: Sequence[Sample],
    hand_px: int | None,
    *,
    frame: tuple[int, int] = (640, 360),
    photos: Sequence[str] = (),
    seed: int = 0,
) -> list[Sample]:
    """Each sample shrunk so its largest box is ``hand_px`` tall (``None``: scaled 0.75) in a
    ``frame``, over a background taken in turn from clear rooms, cluttered rooms and ``photos``."""
    out = []
    width, height = frame
    for i, s in enumerate(samples):
        if not s.objects:
            continue
        tall = max(t.box[3] for t in s.objects)
        scale = FULL_SCALE if hand_px is None else hand_px / max(1, tall)
        rng = np.random.default_rng(_seed(seed, s.path.name, s.transform, hand_px, width))
        kinds = ["synth:clear", "synth:cluttered"] + (["photo"] if photos else [])
        kind = kinds[i % len(kinds)]
        if kind == "photo":
            bg = photos[int(rng.integers(len(photos)))]
        else:
            bg = f"{kind}:{int(rng.integers(1 << 30))}"
        xs = [t.box[0] * scale for t in s.objects]
        ys = [t.box[1] * scale for t in s.objects]
        xe = [(t.box[0] + t.box[2]) * scale for t in s.objects]
        ye = [(t.box[1] + t.box[3]) * scale for t in s.objects]
        # every box inside the frame: offset in [-min start, frame - max end]
        lo_x, hi_x = -min(xs), width - max(xe)
        lo_y, hi_y = -min(ys), height - max(ye)
        ox = round(rng.uniform(lo_x, hi_x)) if hi_x >= lo_x else round((lo_x + hi_x) / 2)
        oy = round(rng.uniform(lo_y, hi_y)) if hi_y >= lo_y else round((lo_y + hi_y) / 2)
        comp = Composite(scale, (ox, oy), frame, bg)
        objects = tuple(
            replace(
                t,
                box=(
                    round(t.box[0] * scale + ox),
                    round(t.box[1] * scale + oy),
                    max(1, round(t.box[2] * scale)),
                    max(1, round(t.box[3] * scale)),
                ),
            )
            for t in s.objects
        )
        out.append(replace(s, objects=objects, composite=comp))
    return out


def parse_frame(text: str) -> tuple[int, int]:
    """``640x360`` → ``(640, 360)``."""
    w, _, h = text.lower().partition("x")
    return int(w), int(h)


def held_out(samples: Sequence[Sample], sessions: Sequence[str]) -> list[Sample]:
    """The samples of the named sessions only."""
    keep = set(sessions)
    return [s for s in samples if (s.session or "") in keep]
