"""Where the palm detector looks while no hand is tracked: the small-hand search.

Owns: the views of a frame (the whole frame, then square tiles at finer scales, overlapping) and the
order in which consecutive frames take turns through them. Must not: run a model.

Why: the palm detector sees its input at 192x192. Letterboxed, a whole 640x360 frame shrinks a
hand by 0.3, so a 45 px hand (an operator at 1.5 m) becomes 14 px and is not found. A square tile
whose side is a fraction ``t`` of the frame height is scaled by ``192 / (t * height)`` instead (a
45 px hand is 40 px in a 0.6 tile, 60 px in a 0.4 tile of a 360-row frame). The tiles of one scale
overlap by ``overlap`` of their side, so a hand cut by one tile's edge is whole in its neighbour.
A still image (``recognize_full``) tries the levels coarse to fine and stops at the first that
finds a hand; the video path looks at one view per frame, cycling (``SearchCursor``) through the
levels interleaved (``schedule``: the whole frame every few frames, the tiles in their turns), so
the search costs one detector call per frame and hands off to tracking as soon as a hand is found.
"""

from __future__ import annotations

import itertools
import math
import threading
from collections.abc import Sequence

from gesture_daemon.vision.landmarks.palm import View


def tile_views(width: int, height: int, side_fraction: float, overlap: float) -> list[View]:
    """Square tiles of side ``side_fraction * height`` covering the frame, overlapping by
    ``overlap`` of a side (the last row and column flush with the frame's edges), centre-out."""
    side = max(16, min(width, height, round(side_fraction * height)))
    step = max(1.0, side * (1.0 - overlap))

    def starts(extent: int) -> list[int]:
        if extent <= side:
            return [0]
        n = math.ceil((extent - side) / step) + 1
        return [round(i * (extent - side) / (n - 1)) for i in range(n)]

    views = [(x, y, side, side) for y in starts(height) for x in starts(width)]
    cx, cy = width / 2.0, height / 2.0
    # the operator is most often near the middle of the picture: look there first
    views.sort(key=lambda v: math.hypot(v[0] + v[2] / 2 - cx, v[1] + v[3] / 2 - cy))
    return views


def search_levels(width: int, height: int, tiles: Sequence[float], overlap: float) -> list[list[View]]:
    """The whole frame, then one list of tiles per configured side fraction (coarse to fine)."""
    levels: list[list[View]] = [[(0, 0, width, height)]]
    for t in tiles:
        levels.append(tile_views(width, height, t, overlap))
    return levels


def schedule(levels: Sequence[Sequence[View]]) -> list[View]:
    """One detector call per frame: the levels interleaved, weighted by their number of tiles.

    The whole frame (which finds every hand of an operator up to about 1.7 m in 640x360) has weight
    1, the coarsest level of tiles 1, and every finer level as many times its share as it has times
    the coarsest level's tiles (rounded up), so each level takes its turn through the cycle (a smooth
    weighted round robin) and the whole frame comes every few frames instead of once per level. One
    cycle visits every tile of every level at least once.
    """
    whole = levels[0][0]
    tiles = [list(level) for level in levels[1:] if level]
    if not tiles:
        return [whole]
    base = len(tiles[0])
    lanes: list[list[View]] = [[whole], *tiles]
    weights = [1, 1, *(max(1, math.ceil(len(t) / base)) for t in tiles[1:])]
    # long enough for every level to go round all its views
    rounds = max(math.ceil(len(views) / w) for views, w in zip(lanes, weights, strict=True))
    out: list[View] = []
    cursor = [0] * len(lanes)
    credit = [0] * len(lanes)
    total = sum(weights)
    for _ in range(total * rounds):
        for i, w in enumerate(weights):
            credit[i] += w
        pick = max(range(len(lanes)), key=lambda i: credit[i])
        credit[pick] -= total
        out.append(lanes[pick][cursor[pick] % len(lanes[pick])])
        cursor[pick] += 1
    return out


class SearchCursor:
    """The position in the schedule, shared by every recognizer of a process so that thread workers
    classifying consecutive frames search different views."""

    _shared = itertools.count()
    _lock = threading.Lock()

    @classmethod
    def next_index(cls) -> int:
        """A fresh position (monotonic across the process's recognizers)."""
        with cls._lock:
            return next(cls._shared)
