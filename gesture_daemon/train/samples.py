"""Training samples: positives cropped from info.dat boxes, negative windows mined from bg.txt images.

Owns: reading OpenCV's info.dat (``path count x y w h ...``, paths relative to the info file's folder)
and bg.txt (one path per line, ``#`` comments, the first empty line ends the list) formats, cropping
positives the way opencv_createsamples does (INTER_AREA when the box is at least the window in both
dimensions, INTER_LINEAR_EXACT otherwise, greyscale), and ``NegativeSampler``, which scans background
images like the detector does (bilinear pyramid, scale factor 1.1-1.2, stride 2-4 px, randomised) and
keeps only windows the cascade trained so far still accepts. Must not: boost or write cascades.
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import cv2
import numpy as np
from numpy.typing import NDArray

from gesture_daemon.errors import UserInputError
from gesture_daemon.vision.cascades.model import (
    VARIANCE_GATE,
    CascadeEvaluator,
    IntegralImages,
    integral_images,
)

__all__ = [
    "InfoEntry",
    "NegativeBatch",
    "NegativeSampler",
    "PositiveSet",
    "crop_positive",
    "load_positives",
    "read_bg_list",
    "read_gray",
    "read_info_file",
]


class DatasetError(UserInputError):
    """An info.dat or bg.txt file (or an image it names) that cannot be used."""


@dataclass(frozen=True)
class InfoEntry:
    """One info.dat line: an image and its object boxes (x, y, w, h)."""

    image: Path
    boxes: tuple[tuple[int, int, int, int], ...]
    line: int


def read_info_file(path: str | os.PathLike[str]) -> list[InfoEntry]:
    """Parse an info.dat file; image paths are resolved against the file's folder."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8", errors="replace")
    except OSError as err:
        raise DatasetError(f"{p}: cannot read info file ({err.strerror or err})") from None
    entries: list[InfoEntry] = []
    for lineno, line in enumerate(text.splitlines(), start=1):
        toks = line.split()
        if not toks or toks[0].startswith("#"):
            continue
        if len(toks) < 2:
            raise DatasetError(f"{p}:{lineno}: expected 'path count x y w h ...'")
        try:
            count = int(toks[1])
            nums = [int(t) for t in toks[2:]]
        except ValueError:
            raise DatasetError(f"{p}:{lineno}: count and box values must be integers") from None
        if count < 0 or len(nums) != 4 * count:
            raise DatasetError(f"{p}:{lineno}: count {count} does not match {len(nums)} box numbers")
        boxes = tuple((nums[4 * i], nums[4 * i + 1], nums[4 * i + 2], nums[4 * i + 3]) for i in range(count))
        image = Path(toks[0])
        if not image.is_absolute():
            image = p.parent / image
        entries.append(InfoEntry(image, boxes, lineno))
    return entries


def read_bg_list(path: str | os.PathLike[str]) -> list[Path]:
    """Parse a bg.txt file. Relative paths are taken against the file's folder when that exists there,
    otherwise against the working directory (traincascade's later behaviour)."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8", errors="replace")
    except OSError as err:
        raise DatasetError(f"{p}: cannot read background list ({err.strerror or err})") from None
    out: list[Path] = []
    for line in text.splitlines():
        entry = line.strip()
        if not entry:
            break
        if entry.startswith("#"):
            continue
        img = Path(entry)
        if not img.is_absolute() and (p.parent / img).exists():
            img = p.parent / img
        out.append(img)
    return out


def read_gray(path: Path) -> NDArray[np.uint8]:
    """Read an image as 8-bit greyscale, or raise ``DatasetError``."""
    img = cv2.imread(str(path), cv2.IMREAD_GRAYSCALE)
    if img is None:
        raise DatasetError(f"{path}: cannot read image")
    return np.asarray(img, dtype=np.uint8)


def crop_positive(
    gray: NDArray[np.uint8], box: tuple[int, int, int, int], width: int, height: int
) -> NDArray[np.uint8] | None:
    """The box resized to width x height like opencv_createsamples, or None if it leaves the image."""
    x, y, w, h = box
    rows, cols = gray.shape
    if w <= 0 or h <= 0 or x < 0 or y < 0 or x + w > cols or y + h > rows:
        return None
    roi = gray[y : y + h, x : x + w]
    interp = cv2.INTER_AREA if (w >= width and h >= height) else cv2.INTER_LINEAR_EXACT
    return np.asarray(cv2.resize(roi, (width, height), interpolation=interp), dtype=np.uint8)


@dataclass
class PositiveSet:
    """Positive windows in info-file order, and what was left out."""

    windows: NDArray[np.uint8]
    sources: list[str]
    skipped_boxes: list[str] = field(default_factory=list)


def load_positives(info_paths: Sequence[str | os.PathLike[str]], width: int, height: int) -> PositiveSet:
    """Crop every box of every info file (several files are concatenated in order)."""
    wins: list[NDArray[np.uint8]] = []
    sources: list[str] = []
    skipped: list[str] = []
    for info in info_paths:
        for entry in read_info_file(info):
            gray = read_gray(entry.image)
            for bi, box in enumerate(entry.boxes):
                crop = crop_positive(gray, box, width, height)
                label = f"{info}:{entry.line}#{bi}"
                if crop is None:
                    skipped.append(label)
                    continue
                wins.append(crop)
                sources.append(label)
    arr = np.stack(wins) if wins else np.zeros((0, height, width), dtype=np.uint8)
    return PositiveSet(arr, sources, skipped)


@dataclass(frozen=True)
class NegativeBatch:
    """Mined negative windows and the statistics of the scan that found them."""

    windows: NDArray[np.uint8]
    consumed: int  # windows evaluated
    accepted: int  # of those, windows the cascade so far accepted
    exhausted: bool  # the window budget ran out before enough were found

    @property
    def acceptance_ratio(self) -> float:
        return self.accepted / self.consumed if self.consumed else 1.0


class NegativeSampler:
    """Hard-negative mining over background images, scanned like ``detectMultiScale`` scans.

    Each visit to an image (images are visited in a random order, cyclically) picks a random scale
    factor in ``scale_range``, a random stride in ``step_range``, one level of the detector's bilinear
    pyramid (each level as likely as its share of the windows, which is how the detector's windows
    are spread) and a random grid offset, and evaluates every grid window of that level through the
    cascade so far. The variance gate applies, so windows with sigma <= 10 are never kept. At most
    ``per_visit`` accepted windows (default 2% of the request) are kept from one visit, at random, so
    negatives come from many images.
    The acceptance ratio is accepted / evaluated windows, the false-alarm rate per scanned window.
    """

    def __init__(
        self,
        backgrounds: Iterable[Path],
        width: int,
        height: int,
        *,
        scale_range: tuple[float, float] = (1.1, 1.2),
        step_range: tuple[int, int] = (2, 4),
        cache_bytes: int = 1 << 30,
    ) -> None:
        self.paths = list(backgrounds)
        if not self.paths:
            raise DatasetError("the background list is empty")
        self.width = width
        self.height = height
        self.scale_range = scale_range
        self.step_range = step_range
        self._cache: dict[int, NDArray[np.uint8]] = {}
        self._cache_bytes = cache_bytes
        self._cached = 0
        usable = [i for i in range(len(self.paths)) if self._shape_ok(i)]
        if not usable:
            raise DatasetError(f"no background image is at least {width}x{height}")
        self._usable = usable

    def _image(self, i: int) -> NDArray[np.uint8]:
        img = self._cache.get(i)
        if img is None:
            img = read_gray(self.paths[i])
            if self._cached + img.nbytes <= self._cache_bytes:
                self._cache[i] = img
                self._cached += img.nbytes
        return img

    def _shape_ok(self, i: int) -> bool:
        img = self._image(i)
        return img.shape[0] >= self.height + 1 and img.shape[1] >= self.width + 1

    @property
    def n_images(self) -> int:
        return len(self._usable)

    def _level_sizes(self, rows: int, cols: int, factor: float) -> list[tuple[int, int]]:
        """The detector's pyramid: (round(cols / f^k), round(rows / f^k)) while a window fits."""
        out: list[tuple[int, int]] = []
        k = 0
        while True:
            f = factor**k
            w, h = round(cols / f), round(rows / f)
            if w < self.width + 1 or h < self.height + 1:
                return out
            out.append((w, h))
            k += 1

    def sample(
        self,
        evaluator: CascadeEvaluator | None,
        count: int,
        rng: np.random.Generator,
        *,
        max_windows: int = 50_000_000,
        per_visit: int | None = None,
    ) -> NegativeBatch:
        """Mine ``count`` windows the cascade accepts (or stop when ``max_windows`` were evaluated)."""
        if per_visit is None:
            per_visit = max(4, count // 50)
        kept: list[NDArray[np.uint8]] = []
        n_kept = consumed = accepted = 0
        tilted = evaluator.needs_tilted if evaluator is not None else False
        order = rng.permutation(self._usable)
        pos = visits = 0
        max_visits = 1000 * len(order) + count  # bound even if no level ever yields a window
        while n_kept < count and consumed < max_windows and visits < max_visits:
            visits += 1
            if pos == len(order):
                order = rng.permutation(self._usable)
                pos = 0
            img = self._image(int(order[pos]))
            pos += 1
            factor = float(rng.uniform(*self.scale_range))
            step = int(rng.integers(self.step_range[0], self.step_range[1] + 1))
            sizes = self._level_sizes(img.shape[0], img.shape[1], factor)
            counts = np.array(
                [((w - self.width) // step + 1) * ((h - self.height) // step + 1) for w, h in sizes],
                dtype=np.float64,
            )
            k = int(rng.choice(len(sizes), p=counts / counts.sum()))
            w_k, h_k = sizes[k]
            level: NDArray[np.uint8] = (
                img
                if k == 0
                else np.asarray(cv2.resize(img, (w_k, h_k), interpolation=cv2.INTER_LINEAR), dtype=np.uint8)
            )
            off = (int(rng.integers(0, step)), int(rng.integers(0, step)))
            ii = integral_images(level, tilted=tilted)
            if evaluator is None:
                xs = np.arange(off[0], w_k - self.width + 1, step, dtype=np.intp)
                ys = np.arange(off[1], h_k - self.height + 1, step, dtype=np.intp)
                gx, gy = (a.ravel() for a in np.meshgrid(xs, ys))
                ok = _variance_ok(ii, gy * ii.stride + gx, self.width, self.height)
            else:
                gx, gy, res = evaluator.scan(level, step=step, offset=off, ii=ii)
                ok = res.accepted
            if gx.size == 0:
                continue
            consumed += int(gx.size)
            hits = np.flatnonzero(ok)
            accepted += int(hits.size)
            if hits.size > per_visit:
                hits = np.sort(rng.choice(hits, size=per_visit, replace=False))
            found = [
                level[int(gy[h]) : int(gy[h]) + self.height, int(gx[h]) : int(gx[h]) + self.width].copy()
                for h in hits
            ]
            take = found[: count - n_kept]
            kept.extend(take)
            n_kept += len(take)
        arr = np.stack(kept) if kept else np.zeros((0, self.height, self.width), dtype=np.uint8)
        return NegativeBatch(arr, consumed, accepted, exhausted=n_kept < count)


def _variance_ok(ii: IntegralImages, origins: NDArray[np.intp], width: int, height: int) -> NDArray[np.bool_]:
    """The detector's variance gate alone (sigma > 10 over the normrect), for the first stage."""
    st = ii.stride
    w, h = width - 2, height - 2
    p0 = origins + (st + 1)
    c = (p0, p0 + w, p0 + h * st, p0 + h * st + w)
    s = (ii.sum[c[0]] - ii.sum[c[1]] - ii.sum[c[2]] + ii.sum[c[3]]).astype(np.float64)
    q = ii.sqsum[c[0]] - ii.sqsum[c[1]] - ii.sqsum[c[2]] + ii.sqsum[c[3]]
    area = float(w * h)
    nf = area * q - s * s
    pos = nf > 0
    vnf = np.where(pos, 1.0 / np.sqrt(np.where(pos, nf, 1.0)), 1.0).astype(np.float32)
    return np.asarray(pos & (area * vnf.astype(np.float64) < VARIANCE_GATE))
