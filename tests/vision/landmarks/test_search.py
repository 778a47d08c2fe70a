"""The search schedule: the levels interleaved so that the whole frame comes every few frames."""

from __future__ import annotations

import pytest

from gesture_daemon.config import VisionConfig
from gesture_daemon.vision.landmarks.search import schedule, search_levels


@pytest.mark.parametrize(("width", "height", "hd"), [(640, 360, False), (1280, 720, True)])
def test_one_cycle_visits_every_view_and_the_whole_frame_often(width: int, height: int, hd: bool) -> None:
    lm = VisionConfig().landmarks
    levels = search_levels(width, height, lm.search_tiles_hd if hd else lm.search_tiles, lm.tile_overlap)
    views = schedule(levels)
    assert {v for level in levels for v in level} == set(views)
    whole = [i for i, v in enumerate(views) if v == levels[0][0]]
    gaps = [b - a for a, b in zip(whole, [*whole[1:], whole[0] + len(views)], strict=True)]
    weights = 2 + sum(-(-len(level) // len(levels[1])) for level in levels[2:])
    assert max(gaps) == weights  # the whole frame once per round of every level's turn
    if not hd:
        assert max(gaps) <= 5  # a hand the whole frame finds (up to ~1.7 m) is looked for every 5 frames
    for level in levels[1:]:  # each level keeps its centre-out order
        order = [v for v in views if v in level]
        assert order[: len(level)] == list(level)


def test_a_frame_without_tiles_is_searched_whole() -> None:
    assert schedule([[(0, 0, 64, 36)]]) == [(0, 0, 64, 36)]
