"""The live operator camera used by the simulator."""

from __future__ import annotations

import math

import numpy as np
import pytest

from gesture_daemon.synth import camera
from gesture_daemon.synth.live import OperatorCamera
from gesture_daemon.synth.render import SceneSpecError


def test_frames_are_deterministic_and_move_with_time() -> None:
    a = OperatorCamera(seed=4)
    b = OperatorCamera(seed=4)
    f1 = a.frame("palm", "well_lit", "clear", 1.0, 0.5)
    assert f1.shape == (360, 640, 3) and f1.dtype == np.uint8
    assert (f1 == b.frame("palm", "well_lit", "clear", 1.0, 0.5)).all()
    f2 = a.frame("palm", "well_lit", "clear", 1.0, 1.3)
    assert not (f1 == f2).all()


def test_box_follows_the_camera_model_and_gesture() -> None:
    cam = OperatorCamera(seed=1)
    heights = {}
    for d in (0.5, 1.0, 2.0):
        lf = cam.render("v_shape", "well_lit", "clear", d, 0.0)
        assert lf.box is not None
        heights[d] = lf.box[3]
        assert lf.box[3] == pytest.approx(camera.hand_height_px(d), rel=0.12)
    assert heights[0.5] > heights[1.0] > heights[2.0]
    assert cam.render("none", "well_lit", "clear", 1.0, 0.0).box is None
    assert cam.render(None, "well_lit", "clear", 1.0, 0.0).box is None
    assert cam.render("thumbs_up", "well_lit", "clear", 1.0, 0.0).box is None


def test_hand_is_drawn_where_the_box_says() -> None:
    cam = OperatorCamera(seed=2, anchor=(0.4, 0.5))
    empty = cam.frame("none", "well_lit", "clear", 0.7, 0.0).astype(np.int16)
    for t in (0.0, 0.8, 1.9):
        lf = cam.render("fist", "well_lit", "clear", 0.7, t)
        assert lf.box is not None
        x, y, w, h = lf.box
        diff = np.abs(lf.image.astype(np.int16) - empty).max(axis=2) > 25
        assert diff[y : y + h, x : x + w].mean() > 0.5
        # the hand sways a little around the anchor, no more
        assert abs(x + w / 2 - 0.4 * 640) < 0.1 * h + 4
        assert abs(y + h / 2 - 0.5 * 360) < 0.1 * h + 4


def test_dim_frames_are_darker() -> None:
    cam = OperatorCamera(seed=3)
    lit = cam.frame("palm", "well_lit", "cluttered", 1.0, 0.0)
    dim = cam.frame("palm", "dim", "cluttered", 1.0, 0.0)
    assert dim.mean() < 0.6 * lit.mean()


def test_bad_arguments() -> None:
    cam = OperatorCamera()
    with pytest.raises(SceneSpecError):
        cam.frame("wave", "well_lit", "clear", 1.0, 0.0)
    with pytest.raises(SceneSpecError):
        cam.frame("palm", "sunny", "clear", 1.0, 0.0)
    with pytest.raises(SceneSpecError):
        OperatorCamera(width=641)
    # distances outside the plausible range are clamped, never an error
    assert cam.frame("palm", "well_lit", "clear", float("inf"), 0.0).shape == (360, 640, 3)
    assert cam.frame("palm", "well_lit", "clear", 0.01, float("nan")).shape == (360, 640, 3)


def test_operator_drawn_at_their_bearing_and_leaving_at_the_edge() -> None:
    cam = OperatorCamera(640, 360, seed=3)
    focal = camera.focal_px(640, 360)
    centres = {}
    for b in (-30.0, -10.0, 0.0, 10.0, 30.0):
        box = cam.render("palm", "well_lit", "clear", 1.2, 0.0, bearing_deg=b).box
        assert box is not None
        centres[b] = box[0] + box[2] / 2.0
    for b, x in centres.items():
        assert x - 320.0 == pytest.approx(focal * math.tan(math.radians(b)), abs=6.0), (b, x)
    assert cam.render("palm", "well_lit", "clear", 1.2, 0.0, bearing_deg=55.0).box is None
    assert cam.render("palm", "well_lit", "clear", 1.2, 0.0, bearing_deg=-55.0).box is None


def _cached_bytes(cam: OperatorCamera) -> int:
    return sum(0 if s is None else s.color.nbytes + s.alpha.nbytes for s in cam._sprites.values())


def test_the_sprite_cache_keeps_its_bounds_and_evicts_the_least_recently_used() -> None:
    budget = 2 * 2**20
    cam = OperatorCamera(seed=5, max_sprites=3, max_sprite_bytes=budget)
    fresh = OperatorCamera(seed=5)
    shown = [("palm", 0.6), ("palm", 1.5), ("fist", 1.5), ("fist", 3.3), ("go", 2.2), ("palm", 1.5)]
    for gesture, d in shown:
        frame = cam.frame(gesture, "well_lit", "clear", d, 0.4)
        sizes = cam.cache_sizes
        assert sizes["sprite_bytes"] == _cached_bytes(cam)  # the running count is right
        assert sizes["sprites"] <= 3
        assert sizes["sprite_bytes"] <= budget or sizes["sprites"] == 1
        newest = next(reversed(cam._sprites))
        assert newest == (gesture, "well_lit", "clear", cam._bucket(d), 0)
        # an evicted sprite drawn again is the same picture
        assert (frame == fresh.frame(gesture, "well_lit", "clear", d, 0.4)).all()
    assert ("palm", "well_lit", "clear", cam._bucket(0.6), 0) not in cam._sprites  # the oldest went first
    assert len(fresh._sprites) == 5  # the default bounds hold them all


def test_the_backdrop_cache_keeps_its_bound() -> None:
    cam = OperatorCamera(seed=6, max_backdrops=2)
    fresh = OperatorCamera(seed=6)
    for lighting, background in (
        ("well_lit", "clear"),
        ("dim", "clear"),
        ("dim", "cluttered"),
        ("well_lit", "clear"),
    ):
        frame = cam.frame("none", lighting, background, 1.0, 0.0)
        assert cam.cache_sizes["backdrops"] <= 2
        assert (frame == fresh.frame("none", lighting, background, 1.0, 0.0)).all()
    assert list(cam._backdrops) == [("dim", "cluttered"), ("well_lit", "clear")]
