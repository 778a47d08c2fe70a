"""Haar feature enumeration (opencv_traincascade's order and templates) and fast feature values.

Owns: the BASIC/CORE/ALL feature pools for a W x H window, each feature as integral-image corners
with integer coefficients, the per-sample integral images the trainer gathers from, and the
variance normalisation (normrect (1, 1, W-2, H-2), ``1/sqrt(A*sum(x^2) - sum(x)^2)`` as a float32,
the detector's own arithmetic). Must not: boost, sample, or read files.

Exactness: every weight is an integer (-1, 2, 3, 9), so the raw feature value is an exact int32
that fits a float32 without rounding; multiplied by the float32 norm factor it equals, bit for bit,
what ``cv2.CascadeClassifier`` computes for the same window.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from enum import StrEnum

import numpy as np
from numpy.typing import NDArray

from gesture_daemon.vision.cascade import HaarFeature, HaarRect, window_integrals

__all__ = ["FeatureMode", "FeaturePool", "SampleIntegrals", "enumerate_features", "sample_integrals"]


class FeatureMode(StrEnum):
    """traincascade's ``-mode``: BASIC = Viola-Jones upright set, CORE adds more, ALL adds tilted."""

    BASIC = "BASIC"
    CORE = "CORE"
    ALL = "ALL"


Rect = tuple[int, int, int, int, int]  # x, y, w, h, integer weight


def _upright_rects(t: int, dx: int, dy: int) -> tuple[list[Rect], int, int]:
    """Upright template ``t`` (0..7) anchored at (0, 0): its rects and its total width and height."""
    if t == 0:
        return [(0, 0, 2 * dx, dy, -1), (dx, 0, dx, dy, 2)], 2 * dx, dy
    if t == 1:
        return [(0, 0, dx, 2 * dy, -1), (0, dy, dx, dy, 2)], dx, 2 * dy
    if t == 2:
        return [(0, 0, 3 * dx, dy, -1), (dx, 0, dx, dy, 3)], 3 * dx, dy
    if t == 3:
        return [(0, 0, dx, 3 * dy, -1), (0, dy, dx, dy, 3)], dx, 3 * dy
    if t == 4:
        return [(0, 0, 4 * dx, dy, -1), (dx, 0, 2 * dx, dy, 2)], 4 * dx, dy
    if t == 5:
        return [(0, 0, dx, 4 * dy, -1), (0, dy, dx, 2 * dy, 2)], dx, 4 * dy
    if t == 6:
        return [(0, 0, 2 * dx, 2 * dy, -1), (0, 0, dx, dy, 2), (dx, dy, dx, dy, 2)], 2 * dx, 2 * dy
    if t == 7:
        return [(0, 0, 3 * dx, 3 * dy, -1), (dx, dy, dx, dy, 9)], 3 * dx, 3 * dy
    raise ValueError(f"no upright template {t}")


_UPRIGHT_BASIC = (0, 1, 2, 3, 6)
_UPRIGHT_CORE = (0, 1, 2, 3, 4, 5, 6, 7)


def _templates(
    x: int, y: int, dx: int, dy: int, w: int, h: int, mode: FeatureMode
) -> Iterator[tuple[int, bool, list[Rect]]]:
    """The features anchored at (x, y) with unit size (dx, dy), in traincascade's order."""
    upright = _UPRIGHT_BASIC if mode == FeatureMode.BASIC else _UPRIGHT_CORE
    for t in upright:
        rects, sw, sh = _upright_rects(t, dx, dy)
        if x + sw <= w and y + sh <= h:
            yield t, False, [(x + rx, y + ry, rw, rh, wt) for rx, ry, rw, rh, wt in rects]
    if mode == FeatureMode.ALL:
        if x + 2 * dx <= w and y + 2 * dx + dy <= h and x - dy >= 0:
            yield 8, True, [(x, y, 2 * dx, dy, -1), (x, y, dx, dy, 2)]
        if x + dx <= w and y + dx + 2 * dy <= h and x - 2 * dy >= 0:
            yield 9, True, [(x, y, dx, 2 * dy, -1), (x, y, dx, dy, 2)]
        if x + 3 * dx <= w and y + 3 * dx + dy <= h and x - dy >= 0:
            yield 10, True, [(x, y, 3 * dx, dy, -1), (x + dx, y + dx, dx, dy, 3)]
        if x + dx <= w and y + dx + 3 * dy <= h and x - 3 * dy >= 0:
            yield 11, True, [(x, y, dx, 3 * dy, -1), (x - dy, y + dy, dx, dy, 3)]
        if x + 4 * dx <= w and y + 4 * dx + dy <= h and x - dy >= 0:
            yield 12, True, [(x, y, 4 * dx, dy, -1), (x + dx, y + dx, 2 * dx, dy, 2)]
        if x + dx <= w and y + dx + 4 * dy <= h and x - 4 * dy >= 0:
            yield 13, True, [(x, y, dx, 4 * dy, -1), (x - dy, y + dy, dx, 2 * dy, 2)]


@dataclass(frozen=True)
class SampleIntegrals:
    """Integral images of N training windows, transposed: row p holds corner p of every sample.

    Rows ``0 .. P-1`` are the upright sums S, rows ``P .. 2P-1`` the tilted sums T (when present),
    with P = (H+1)(W+1) and corner (X, Y) at row ``Y*(W+1) + X``. ``vnf`` is the float32 norm factor
    and ``sigma`` the population standard deviation over the normrect.
    """

    rows: NDArray[np.int32]
    vnf: NDArray[np.float32]
    sigma: NDArray[np.float64]

    @property
    def n(self) -> int:
        return int(self.rows.shape[1])


def sample_integrals(windows: NDArray[np.uint8], tilted: bool) -> SampleIntegrals:
    """Integral images and norm factors of (N, H, W) windows, exactly as the detector computes them."""
    n, h, w = windows.shape
    ii, _ = window_integrals(windows, tilted=tilted)
    p = (h + 1) * (w + 1)
    s = ii.sum.reshape(n, p)
    q = ii.sqsum.reshape(n, p)
    parts = [s]
    if tilted:
        assert ii.tilted is not None
        parts.append(ii.tilted.reshape(n, p))
    rows = np.ascontiguousarray(np.concatenate(parts, axis=1).T.astype(np.int32))
    st = w + 1
    a, b, c, d = st + 1, st + 1 + (w - 2), (h - 1) * st + 1, (h - 1) * st + 1 + (w - 2)
    valsum = (s[:, a] - s[:, b] - s[:, c] + s[:, d]).astype(np.float64)
    valsq = q[:, a] - q[:, b] - q[:, c] + q[:, d]
    area = float((w - 2) * (h - 2))
    nf = area * valsq - valsum * valsum
    pos = nf > 0
    vnf = np.where(pos, 1.0 / np.sqrt(np.where(pos, nf, 1.0)), 1.0).astype(np.float32)
    sigma = np.sqrt(np.maximum(nf, 0.0)) / area
    return SampleIntegrals(rows, vnf, sigma)


class FeaturePool:
    """Every Haar feature of one window size and mode, in traincascade's enumeration order.

    Features are stored as corner lists grouped by corner count (6, 8 or 9) so that values of many
    features for many samples come from row gathers and integer multiply-adds.
    """

    def __init__(self, width: int, height: int, mode: FeatureMode = FeatureMode.BASIC) -> None:
        if width < 3 or height < 3:
            raise ValueError("window must be at least 3x3")
        self.width = width
        self.height = height
        self.mode = FeatureMode(mode)
        self.tilted_needed = self.mode == FeatureMode.ALL
        p = (height + 1) * (width + 1)
        stride = width + 1
        rects: list[list[Rect]] = []
        tilted: list[bool] = []
        groups: dict[tuple[int, int, int], dict[tuple[int, int], int]] = {}
        for x in range(width):
            for y in range(height):
                for dx in range(1, width + 1):
                    for dy in range(1, height + 1):
                        for tid, t, rs in _templates(x, y, dx, dy, width, height, self.mode):
                            if not t:
                                groups.setdefault((tid, dx, dy), {})[(y, x)] = len(rects)
                            rects.append(rs)
                            tilted.append(t)
        # upright features of one (template, dx, dy) cover a full grid of anchors: evaluated by slicing
        self._groups: list[tuple[int, int, int, NDArray[np.intp]]] = []
        for (tid, dx, dy), cells in groups.items():
            _, sw, sh = _upright_rects(tid, dx, dy)
            ny, nx = height - sh + 1, width - sw + 1
            grid = np.full((ny, nx), -1, dtype=np.intp)
            for (yy, xx), idx in cells.items():
                grid[yy, xx] = idx
            if (grid < 0).any():
                raise AssertionError("feature grid with holes")
            self._groups.append((tid, dx, dy, grid))
        self.rects = rects
        self.tilted = np.array(tilted, dtype=bool)
        corners: list[dict[int, int]] = []
        for rs, t in zip(rects, tilted, strict=True):
            acc: dict[int, int] = {}
            for x, y, w, h, wt in rs:
                if t:
                    pts = (
                        (x, y, 1),
                        (x - h, y + h, -1),
                        (x + w, y + w, -1),
                        (x + w - h, y + w + h, 1),
                    )
                    base = p
                else:
                    pts = ((x, y, 1), (x + w, y, -1), (x, y + h, -1), (x + w, y + h, 1))
                    base = 0
                for cx, cy, sign in pts:
                    key = base + cy * stride + cx
                    acc[key] = acc.get(key, 0) + sign * wt
            corners.append({k: v for k, v in acc.items() if v != 0})
        self._kmax = max(len(c) for c in corners)
        self.pos = np.zeros((len(corners), self._kmax), dtype=np.intp)
        self.coef = np.zeros((len(corners), self._kmax), dtype=np.int32)
        self.ncorners = np.zeros(len(corners), dtype=np.intp)
        for i, c in enumerate(corners):
            items = sorted(c.items())
            self.ncorners[i] = len(items)
            for k, (key, val) in enumerate(items):
                self.pos[i, k] = key
                self.coef[i, k] = val
        # groups of consecutive features with the same corner count, for unpadded evaluation
        self._lookup = {self._key(i): i for i in range(len(rects))}

    def __len__(self) -> int:
        return len(self.rects)

    def _key(self, i: int) -> tuple[bool, tuple[Rect, ...]]:
        return bool(self.tilted[i]), tuple(self.rects[i])

    def haar_feature(self, i: int) -> HaarFeature:
        """Feature ``i`` as the cascade model stores it."""
        return HaarFeature(
            tuple(HaarRect(x, y, w, h, float(wt)) for x, y, w, h, wt in self.rects[i]), bool(self.tilted[i])
        )

    def index_of(self, feature: HaarFeature) -> int | None:
        """The pool index of a cascade feature, or None if it is not one of this pool's features."""
        rects: list[Rect] = []
        for r in feature.rects:
            if r.weight != int(r.weight):
                return None
            rects.append((r.x, r.y, r.w, r.h, int(r.weight)))
        return self._lookup.get((feature.tilted, tuple(rects)))

    def values(self, si: SampleIntegrals, features: NDArray[np.intp]) -> NDArray[np.float32]:
        """Normalised values of ``features`` for every sample: (len(features), N) float32."""
        out = self.raw_values(si, features).astype(np.float32)
        out *= si.vnf[None, :]
        return out

    def raw_values(self, si: SampleIntegrals, features: NDArray[np.intp]) -> NDArray[np.int32]:
        """Raw integer values of ``features`` for every sample: (len(features), N) int32."""
        features = np.asarray(features, dtype=np.intp)
        k = int(self.ncorners[features].max()) if features.size else 0
        pos = self.pos[features, :k]
        coef = self.coef[features, :k]
        acc = np.zeros((features.size, si.n), dtype=np.int32)
        for j in range(k):
            acc += coef[:, j, None] * si.rows[pos[:, j]]
        return acc

    def value_blocks(self, si: SampleIntegrals) -> Iterator[tuple[NDArray[np.intp], NDArray[np.float32]]]:
        """Every feature's normalised values, in blocks ``(pool indices, values (k, N) float32)``."""
        for idx, raw in self.raw_blocks(si):
            out = raw.astype(np.float32)
            out *= si.vnf[None, :]
            yield idx, out

    def raw_blocks(self, si: SampleIntegrals) -> Iterator[tuple[NDArray[np.intp], NDArray[np.int32]]]:
        """Every feature's raw (unnormalised, exact int32) values, in blocks ``(pool indices, (k, N))``.

        Upright features come from slices of per-height row differences D_h[y] = S[y + h] - S[y],
        so a rectangle sum is D_h[y][x + w] - D_h[y][x] for a whole grid of anchors at once; tilted
        features come from corner gathers. Both give the same exact integers as ``values``.
        """
        h1, w1 = self.height + 1, self.width + 1
        s = si.rows[: h1 * w1].reshape(h1, w1, si.n)
        diffs: dict[int, NDArray[np.int32]] = {}

        def d(hh: int) -> NDArray[np.int32]:
            arr = diffs.get(hh)
            if arr is None:
                arr = s[hh:] - s[:-hh]
                diffs[hh] = arr
            return arr

        for tid, dx, dy, grid in self._groups:
            rects, _, _ = _upright_rects(tid, dx, dy)
            ny, nx = grid.shape
            acc = np.empty((ny, nx, si.n), dtype=np.int32)
            tmp = np.empty_like(acc)
            for k, (rx, ry, rw, rh, wt) in enumerate(rects):
                dh = d(rh)
                target = acc if k == 0 else tmp
                np.subtract(
                    dh[ry : ry + ny, rx + rw : rx + rw + nx], dh[ry : ry + ny, rx : rx + nx], out=target
                )
                if k == 0:
                    if wt != 1:
                        acc *= wt
                elif wt == 1:
                    acc += tmp
                elif wt == -1:
                    acc -= tmp
                else:
                    tmp *= wt
                    acc += tmp
            yield grid.ravel(), acc.reshape(ny * nx, si.n)
        tilted = np.flatnonzero(self.tilted)
        for start in range(0, tilted.size, 64):
            idx = tilted[start : start + 64]
            yield idx, self.raw_values(si, idx)

    def value(self, si: SampleIntegrals, feature: int) -> NDArray[np.float32]:
        """Normalised values of one feature for every sample."""
        return self.values(si, np.array([feature], dtype=np.intp))[0]


def enumerate_features(width: int, height: int, mode: FeatureMode = FeatureMode.BASIC) -> list[HaarFeature]:
    """All features of a window as cascade-model features (slow for large pools; for tests)."""
    pool = FeaturePool(width, height, mode)
    return [pool.haar_feature(i) for i in range(len(pool))]
