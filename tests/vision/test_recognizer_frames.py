"""The recognizer with the shipped cascades on real rendered synthetic frames."""

from __future__ import annotations

from functools import cache

import numpy as np
import pytest

from gesture_daemon.config import GESTURES, VisionConfig
from gesture_daemon.synth.render import SceneSpec, render_scene
from gesture_daemon.train.evaluate import box_matches
from gesture_daemon.vision.cascades.recognizer import PROJECT_ROOT, Recognizer, resolve

CASCADES = PROJECT_ROOT / "cascades"

# Easy frames: well lit, clear background, near, at seeds outside make_cascades' training and
# calibration ranges. The figures asserted are what the shipped cascades reach (see
# cascades/README.md).
EASY_SEEDS = tuple(range(101, 107))


@cache
def _recognizer() -> Recognizer:
    return Recognizer(VisionConfig(cascades_dir=CASCADES))


@cache
def _scene(
    gesture: str, seed: int, distance_m: float = 0.6, lighting: str = "well_lit", background: str = "clear"
):  # type: ignore[no-untyped-def]
    # the stylized look: the hands the shipped cascades were trained on
    return render_scene(SceneSpec(gesture, lighting, background, distance_m, seed=seed, style="stylized"))


def test_easy_near_frames_are_recognized() -> None:
    rec = _recognizer()
    right: dict[str, int] = dict.fromkeys(GESTURES, 0)
    for gesture in GESTURES:
        for seed in EASY_SEEDS:
            scene = _scene(gesture, seed)
            d = rec.recognize_full(scene.image)
            assert scene.box is not None
            if d is not None and d.gesture == gesture and box_matches(d.box, scene.box):
                right[gesture] += 1
    assert sum(right.values()) >= 21, right
    assert min(right.values()) >= 3, right


def test_empty_clear_scenes_mostly_give_none() -> None:
    rec = _recognizer()
    nones = sum(rec.recognize_full(_scene("none", seed, 1.0).image) is None for seed in range(201, 211))
    assert nones >= 9
    # a flat frame never passes the variance gate
    assert rec.recognize_full(np.full((360, 640, 3), 128, np.uint8)) is None


def test_distance_estimate_on_rendered_frames() -> None:
    rec = _recognizer()
    errors = []
    for gesture in GESTURES:
        for seed, distance in ((101, 0.5), (102, 0.8), (103, 1.2)):
            scene = _scene(gesture, seed, distance)
            d = rec.recognize_full(scene.image)
            if d is not None and d.gesture == gesture:
                errors.append(abs(d.distance_m - distance) / distance)
    assert len(errors) >= 8
    assert float(np.median(errors)) < 0.25


def test_tracking_follows_the_hand_and_lets_go() -> None:
    rec = Recognizer(VisionConfig(cascades_dir=CASCADES, search_slices=1))
    scene = _scene("palm", 101)
    first = rec.recognize(scene.image)
    assert first is not None and first.gesture == "palm"
    again = rec.recognize(scene.image)
    assert again is not None and rec.track_hits == 1 and box_matches(again.box, first.box)
    assert rec.recognize(_scene("none", 202, 1.0).image) is None
    assert rec.full_searches == 2


def test_sliced_sweep_covers_every_level_once() -> None:
    rec = Recognizer(VisionConfig(cascades_dir=CASCADES, search_slices=3, tracking=False))
    scene = _scene("palm", 101)
    seen = [rec.recognize(scene.image) for _ in range(3)]
    assert any(d is not None and d.gesture == "palm" for d in seen)
    assert rec.full_searches == 3


def test_when_two_cascades_fire_the_resolver_picks_one() -> None:
    rec = Recognizer(
        VisionConfig(cascades_dir=CASCADES, score_thresholds=dict.fromkeys(GESTURES, 0.0), verifier=False)
    )
    # Find a real frame where two cascades fire on the same hand, from real detections.
    for gesture in GESTURES:
        for seed in EASY_SEEDS:
            scene = _scene(gesture, seed, 0.7, "dim", "cluttered")
            cands = rec.candidates(scene.image)
            kinds = {c.gesture for c in cands}
            if len(kinds) >= 2:
                winner = resolve(cands)
                assert winner is not None
                assert winner.score == max(c.score for c in cands)
                d = rec.recognize_full(scene.image)
                assert d is not None and d.gesture == winner.gesture and d.box == winner.box
                # raising the winner's threshold hands the frame to the runner-up
                runner = max((c for c in cands if c.gesture != winner.gesture), key=lambda c: c.score)
                assert resolve(cands, {winner.gesture: 1.01}) == runner
                return
    pytest.fail("no frame with two cascades firing among the probes")
