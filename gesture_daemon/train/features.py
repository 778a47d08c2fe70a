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
from typing import Any

import numpy as np
from numpy.typing import NDArray

from gesture_daemon.vision.cascades.model import VARIANCE_GATE, HaarFeature, HaarRect, window_integrals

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


def _template_arrays(
    tid: int,
    x: NDArray[np.int64],
    y: NDArray[np.int64],
    dx: NDArray[np.int64],
    dy: NDArray[np.int64],
    w: int,
    h: int,
) -> tuple[NDArray[np.bool_], NDArray[np.int64]]:
    """Which anchors template ``tid`` fits at, and its rects (N, 3, 5) there (unused rects all zero)."""
    z = np.zeros_like(x)
    rs: list[tuple[Any, ...]]
    if tid < 8:
        rects, sw, sh = _upright_rects(tid, dx, dy)  # type: ignore[arg-type]  # works on arrays too
        ok = (x + sw <= w) & (y + sh <= h)
        rs = [(x + rx, y + ry, rw, rh, wt) for rx, ry, rw, rh, wt in rects]
    elif tid == 8:
        ok = (x + 2 * dx <= w) & (y + 2 * dx + dy <= h) & (x - dy >= 0)
        rs = [(x, y, 2 * dx, dy, -1), (x, y, dx, dy, 2)]
    elif tid == 9:
        ok = (x + dx <= w) & (y + dx + 2 * dy <= h) & (x - 2 * dy >= 0)
        rs = [(x, y, dx, 2 * dy, -1), (x, y, dx, dy, 2)]
    elif tid == 10:
        ok = (x + 3 * dx <= w) & (y + 3 * dx + dy <= h) & (x - dy >= 0)
        rs = [(x, y, 3 * dx, dy, -1), (x + dx, y + dx, dx, dy, 3)]
    elif tid == 11:
        ok = (x + dx <= w) & (y + dx + 3 * dy <= h) & (x - 3 * dy >= 0)
        rs = [(x, y, dx, 3 * dy, -1), (x - dy, y + dy, dx, dy, 3)]
    elif tid == 12:
        ok = (x + 4 * dx <= w) & (y + 4 * dx + dy <= h) & (x - dy >= 0)
        rs = [(x, y, 4 * dx, dy, -1), (x + dx, y + dx, 2 * dx, dy, 2)]
    elif tid == 13:
        ok = (x + dx <= w) & (y + dx + 4 * dy <= h) & (x - 4 * dy >= 0)
        rs = [(x, y, dx, 4 * dy, -1), (x - dy, y + dy, dx, 2 * dy, 2)]
    else:
        raise ValueError(f"no template {tid}")
    out = np.zeros((x.size, 3, 5), dtype=np.int64)
    for k, rect in enumerate(rs):
        for f, val in enumerate(rect):
            out[:, k, f] = val + z
    return np.asarray(ok), out


def _unit_sizes(
    tids: NDArray[np.int64], rects: NDArray[np.int64]
) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    """(dx, dy) of upright features from their second rect (which is always one unit cell wide/high,
    except the double-width/height middle of haar_x4/y4)."""
    w1, h1 = rects[:, 1, 2], rects[:, 1, 3]
    dx = np.where(tids == 4, w1 // 2, w1)
    dy = np.where(tids == 5, h1 // 2, h1)
    return dx, dy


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
    gate_ok: NDArray[np.bool_]  # the detector's variance gate, in its own arithmetic (sigma > 10)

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
    gate_ok = pos & (area * vnf.astype(np.float64) < VARIANCE_GATE)
    return SampleIntegrals(rows, vnf, sigma, gate_ok)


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
        grid_axes = np.meshgrid(
            np.arange(width),
            np.arange(height),
            np.arange(1, width + 1),
            np.arange(1, height + 1),
            indexing="ij",
        )
        x, y, dx, dy = (a.ravel().astype(np.int64) for a in grid_axes)  # x-major, like traincascade's loops
        upright = _UPRIGHT_BASIC if self.mode == FeatureMode.BASIC else _UPRIGHT_CORE
        order = list(upright) + ([8, 9, 10, 11, 12, 13] if self.mode == FeatureMode.ALL else [])
        keys, rect_parts, tids = [], [], []
        for rank, tid in enumerate(order):
            ok, rects = _template_arrays(tid, x, y, dx, dy, width, height)
            sel = np.flatnonzero(ok)
            keys.append(sel * len(order) + rank)
            rect_parts.append(rects[sel])
            tids.append(np.full(sel.size, tid, dtype=np.int64))
        perm = np.argsort(np.concatenate(keys), kind="stable")
        self.rect_arr = np.concatenate(rect_parts)[perm]  # (F, 3, 5): x y w h weight, weight 0 = unused
        self.template = np.concatenate(tids)[perm]
        self.tilted = self.template >= 8
        fx = self.rect_arr[:, 0, 0].copy()
        fy = self.rect_arr[:, 0, 1].copy()
        # upright features of one (template, dx, dy) cover a full grid of anchors: evaluated by slicing
        self._groups: list[tuple[int, int, int, NDArray[np.intp]]] = []
        up = np.flatnonzero(~self.tilted)
        unit_dx, unit_dy = _unit_sizes(self.template[up], self.rect_arr[up])
        gkey = (self.template[up] * (width + 1) + unit_dx) * (height + 1) + unit_dy
        gorder = np.argsort(gkey, kind="stable")
        bounds = np.flatnonzero(np.diff(gkey[gorder])) + 1
        for members in np.split(up[gorder], bounds):
            tid = int(self.template[members[0]])
            udx1, udy1 = (
                int(v[0]) for v in _unit_sizes(self.template[members[:1]], self.rect_arr[members[:1]])
            )
            _, sw, sh = _upright_rects(tid, udx1, udy1)
            ny, nx = height - sh + 1, width - sw + 1
            grid = np.full((ny, nx), -1, dtype=np.intp)
            grid[fy[members], fx[members]] = members
            if (grid < 0).any() or members.size != ny * nx:
                raise AssertionError("feature grid with holes")
            self._groups.append((tid, udx1, udy1, grid))
        self._groups.sort(key=lambda g: int(g[3].flat[0]))
        # corners for gathers: 4 per rect, tilted corners read the tilted rows (offset P)
        p = (height + 1) * (width + 1)
        stride = width + 1
        r = self.rect_arr
        rx, ry, rw, rh, wt = (r[:, :, k] for k in range(5))
        t = self.tilted[:, None]
        cx = np.stack(
            [rx, np.where(t, rx - rh, rx + rw), np.where(t, rx + rw, rx), np.where(t, rx + rw - rh, rx + rw)],
            -1,
        )
        cy = np.stack(
            [ry, np.where(t, ry + rh, ry), np.where(t, ry + rw, ry + rh), np.where(t, ry + rw + rh, ry + rh)],
            -1,
        )
        sign = np.array([1, -1, -1, 1])
        pos = cy * stride + cx + np.where(t, p, 0)[:, :, None]
        coef = wt[:, :, None] * sign[None, None, :]
        pos = np.where(coef != 0, pos, 0)
        self.pos = pos.reshape(len(r), 12).astype(np.intp)
        self.coef = coef.reshape(len(r), 12).astype(np.int32)
        self._lookup: dict[tuple[bool, tuple[Rect, ...]], int] | None = None

    def __len__(self) -> int:
        return int(self.rect_arr.shape[0])

    def _rects(self, i: int) -> tuple[Rect, ...]:
        return tuple((int(a), int(b), int(c), int(d), int(e)) for a, b, c, d, e in self.rect_arr[i] if e != 0)

    def haar_feature(self, i: int) -> HaarFeature:
        """Feature ``i`` as the cascade model stores it."""
        return HaarFeature(
            tuple(HaarRect(x, y, w, h, float(wt)) for x, y, w, h, wt in self._rects(i)), bool(self.tilted[i])
        )

    def index_of(self, feature: HaarFeature) -> int | None:
        """The pool index of a cascade feature, or None if it is not one of this pool's features."""
        if self._lookup is None:
            self._lookup = {(bool(self.tilted[i]), self._rects(i)): i for i in range(len(self))}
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
        pos = self.pos[features]
        coef = self.coef[features]
        acc = np.zeros((features.size, si.n), dtype=np.int32)
        for j in np.flatnonzero((coef != 0).any(axis=0)):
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
