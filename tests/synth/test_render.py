"""The scene renderer, on real rendered images."""

from __future__ import annotations

import hashlib
import itertools

import cv2
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gesture_daemon.config import GESTURES
from gesture_daemon.synth import camera
from gesture_daemon.synth.render import (
    OTHER_POSES,
    SceneSpec,
    SceneSpecError,
    h264_roundtrip,
    render_scene,
)


def _digest(img: np.ndarray) -> str:
    return hashlib.sha256(img.tobytes()).hexdigest()


def _changed(a: np.ndarray, b: np.ndarray, thr: int = 6) -> np.ndarray:
    return np.abs(a.astype(np.int16) - b.astype(np.int16)).max(axis=2) > thr


def test_same_seed_same_bytes_and_truth() -> None:
    spec = SceneSpec("v_shape", "dim", "cluttered", 1.3, seed=12345)
    a = render_scene(spec)
    b = render_scene(spec)
    assert a.image.dtype == np.uint8 and a.image.shape == (360, 640, 3)
    assert _digest(a.image) == _digest(b.image)
    assert a.truth == b.truth
    assert (a.mask == b.mask).all()
    c = render_scene(SceneSpec("v_shape", "dim", "cluttered", 1.3, seed=12346))
    assert _digest(a.image) != _digest(c.image)


def test_truth_records_the_spec() -> None:
    spec = SceneSpec("go", "well_lit", "clear", 0.5, seed=9)
    t = render_scene(spec).truth
    assert (t.gesture, t.pose, t.handedness) == ("go", "go", "left")
    assert (t.lighting, t.background, t.distance_band, t.seed) == ("well_lit", "clear", "near", 9)
    assert t.distance_m == 0.5 and t.h264_crf is not None
    assert render_scene(SceneSpec("palm", distance_m=1.2, seed=1)).truth.handedness == "right"
    assert render_scene(SceneSpec("palm", distance_m=1.2, seed=1)).truth.distance_band == "far"


@pytest.mark.parametrize("gesture", GESTURES)
def test_box_is_tight_around_the_drawn_hand(gesture: str) -> None:
    spec = SceneSpec(gesture, "well_lit", "clear", 0.55, seed=41, rotation_deg=0.0, degrade=False, body=False)
    scene = render_scene(spec)
    empty = render_scene(SceneSpec("none", "well_lit", "clear", 0.55, seed=41, degrade=False))
    assert scene.box is not None and scene.truth.box == scene.box
    x, y, w, h = scene.box
    ys, xs = np.nonzero(scene.mask)
    assert (xs.min(), ys.min(), xs.max() - xs.min() + 1, ys.max() - ys.min() + 1) == scene.box
    changed = _changed(scene.image, empty.image)
    # the mask is where the picture changed: a hand really was drawn there
    assert changed[scene.mask].mean() > 0.9
    # above the wrist the only thing drawn is the hand: the drawn region's edges are the box's edges
    if gesture == "go":  # pointing left, forearm leaving to the right
        region = changed[:, : x + w - 2]
        cy, cx = np.nonzero(region)
        assert abs(cy.min() - y) <= 2 and abs(cx.min() - x) <= 2 and abs(cy.max() - (y + h - 1)) <= 3
    else:
        region = changed[: y + h - 2]
        cy, cx = np.nonzero(region)
        assert abs(cy.min() - y) <= 2
        assert abs(cx.min() - x) <= 3 and abs(cx.max() - (x + w - 1)) <= 3


@pytest.mark.parametrize("gesture", GESTURES)
def test_box_is_the_hand_not_the_body_behind_it(gesture: str) -> None:
    spec = SceneSpec(gesture, "well_lit", "clear", 1.2, seed=43, rotation_deg=0.0, degrade=False, body=True)
    scene = render_scene(spec)
    alone = render_scene(
        SceneSpec(gesture, "well_lit", "clear", 1.2, seed=43, rotation_deg=0.0, degrade=False, body=False)
    )
    assert scene.box == alone.box  # the body is behind the hand and never part of its box
    assert scene.truth.subject_box is not None and scene.box is not None
    _, _, sw, sh = scene.truth.subject_box
    assert sw * sh > 2 * scene.box[2] * scene.box[3]


# Box height over the camera model's hand height, per gesture, for one hand of the realistic look:
# the open hand's box is the hand's height; a fist, a little finger and a sideways go are shorter.
REALISTIC_BOX_PER_HAND = {"palm": 1.0, "v_shape": 1.0, "little_finger": 0.85, "fist": 0.62, "go": 0.52}


@pytest.mark.parametrize("distance", [0.35, 0.6, 0.9, 1.5, 2.4])
def test_hand_height_follows_the_camera_model(distance: float) -> None:
    expected = camera.hand_height_px(distance)
    for style in ("stylized", "realistic"):
        for k, gesture in enumerate(GESTURES):
            spec = SceneSpec(
                gesture,
                "well_lit",
                "clear",
                distance,
                seed=100 + k,
                rotation_deg=0.0,
                hand_scale=1.0,
                style=style,
            )
            scene = render_scene(spec)
            assert scene.box is not None
            # stylized (the cascades' look): every gesture's box is the hand height; realistic: the
            # same hand whatever it shows, so the box is the pose's own height of that hand
            ratio = 1.0 if style == "stylized" else REALISTIC_BOX_PER_HAND[gesture]
            assert scene.box[3] == pytest.approx(expected * ratio, rel=0.10), (style, gesture)
            assert scene.truth.hand_height_px == pytest.approx(expected, rel=1e-9)


def test_realistic_hands_are_one_size_whatever_they_show() -> None:
    """A sideways go hand is not drawn larger than the open palm (its box is about half the palm's,
    as a real hand's is): the landmark backend's distance, which reads the hand's size, is the same
    for every gesture."""
    for seed in range(4):
        boxes = {
            g: render_scene(
                SceneSpec(g, "well_lit", "clear", 1.0, seed=seed, rotation_deg=0.0, hand_scale=1.0)
            ).box
            for g in ("palm", "go", "fist")
        }
        assert all(b is not None for b in boxes.values())
        palm_h = boxes["palm"][3]  # type: ignore[index]
        assert 0.42 < boxes["go"][3] / palm_h < 0.62, boxes  # type: ignore[index]
        assert 0.52 < boxes["fist"][3] / palm_h < 0.72, boxes  # type: ignore[index]


def test_hand_size_is_drawn_per_image_but_stays_near_the_model() -> None:
    heights = []
    for s in range(6):
        scene = render_scene(SceneSpec("palm", "well_lit", "clear", 1.0, seed=s, degrade=False))
        assert scene.box is not None
        heights.append(scene.truth.hand_height_px)
    assert len(set(heights)) == 6
    assert all(abs(h / camera.hand_height_px(1.0) - 1) < 0.07 for h in heights if h is not None)


def _noise(img: np.ndarray) -> float:
    g = cv2.cvtColor(img, cv2.COLOR_BGR2GRAY).astype(np.float64)
    return float(np.std(g - cv2.GaussianBlur(g, (0, 0), 2.0)))


def test_dim_is_darker_and_noisier() -> None:
    lit, dim, lit_raw, dim_raw = [], [], [], []
    for s in range(5):
        a = render_scene(SceneSpec("none", "well_lit", "clear", 1.0, seed=s)).image
        b = render_scene(SceneSpec("none", "dim", "clear", 1.0, seed=s)).image
        lit.append((a.mean(), _noise(a)))
        dim.append((b.mean(), _noise(b)))
        a2 = render_scene(SceneSpec("none", "well_lit", "clear", 1.0, seed=s, compress=False)).image
        b2 = render_scene(SceneSpec("none", "dim", "clear", 1.0, seed=s, compress=False)).image
        lit_raw.append(_noise(a2))
        dim_raw.append(_noise(b2))
    lit_mean = np.mean([m for m, _ in lit])
    dim_mean = np.mean([m for m, _ in dim])
    assert dim_mean < 0.5 * lit_mean
    # at the sensor: more noise in absolute grey levels; after H.264: still more relative to the signal
    assert np.mean(dim_raw) > 1.5 * np.mean(lit_raw)
    assert np.mean([n / m for m, n in dim]) > 2.0 * np.mean([n / m for m, n in lit])


def _edge_density(img: np.ndarray) -> float:
    return float((cv2.Canny(cv2.cvtColor(img, cv2.COLOR_BGR2GRAY), 50, 150) > 0).mean())


def test_cluttered_has_more_edges_than_clear() -> None:
    clear = [
        _edge_density(render_scene(SceneSpec("none", "well_lit", "clear", 1.0, seed=s)).image)
        for s in range(5)
    ]
    busy = [
        _edge_density(render_scene(SceneSpec("none", "well_lit", "cluttered", 1.0, seed=s)).image)
        for s in range(5)
    ]
    assert min(busy) > max(clear)
    assert np.mean(busy) > 5 * np.mean(clear)


def test_gesture_masks_differ_from_each_other() -> None:
    masks = {}
    for g in GESTURES:
        scene = render_scene(SceneSpec(g, "well_lit", "clear", 0.5, seed=3, rotation_deg=0.0, degrade=False))
        assert scene.box is not None
        x, y, w, h = scene.box
        crop = scene.mask[y : y + h, x : x + w].astype(np.uint8) * 255
        masks[g] = cv2.resize(crop, (32, 32), interpolation=cv2.INTER_AREA) > 127
    for a, b in itertools.combinations(GESTURES, 2):
        iou = (masks[a] & masks[b]).sum() / (masks[a] | masks[b]).sum()
        assert iou < 0.8, (a, b, iou)


def test_none_and_other_have_no_box() -> None:
    none = render_scene(SceneSpec("none", seed=2))
    assert none.box is None and not none.mask.any() and none.truth.pose is None
    drawn = set()
    for s in range(12):
        other = render_scene(SceneSpec("other", seed=s))
        assert other.box is None and other.truth.box is None
        assert other.truth.pose in OTHER_POSES
        drawn.add(other.truth.pose)
    assert len(drawn) >= 4  # the seed picks among the poses and distractors


@pytest.mark.parametrize("pose", OTHER_POSES)
def test_every_other_pose_draws_something(pose: str) -> None:
    scene = render_scene(SceneSpec("other", "well_lit", "clear", 0.8, seed=5, other=pose, degrade=False))
    empty = render_scene(SceneSpec("none", "well_lit", "clear", 0.8, seed=5, degrade=False))
    assert scene.truth.pose == pose and scene.box is None
    assert _changed(scene.image, empty.image).mean() > 0.005
    assert scene.mask.any() == (pose not in ("face", "skin_object", "arm"))


def test_same_seed_same_background_across_gestures() -> None:
    a = render_scene(SceneSpec("fist", seed=77, degrade=False))
    b = render_scene(SceneSpec("little_finger", seed=77, degrade=False))
    assert a.box is not None and b.box is not None
    far = np.ones(a.mask.shape, dtype=bool)
    for x, y, w, h in (a.truth.subject_box, b.truth.subject_box):  # type: ignore[misc]
        far[max(0, y - 2) : y + h + 2, max(0, x - 2) : x + w + 2] = False
    assert (a.image[far] == b.image[far]).all()


@pytest.mark.parametrize(
    "spec",
    [
        SceneSpec("wave"),
        SceneSpec("palm", lighting="dark"),
        SceneSpec("palm", background="busy"),
        SceneSpec("palm", size=(641, 360)),
        SceneSpec("palm", distance_m=0.0),
        SceneSpec("palm", distance_m=float("nan")),
        SceneSpec("other", other="cat"),
        SceneSpec("palm", seed=-1),
    ],
)
def test_bad_specs_are_refused(spec: SceneSpec) -> None:
    with pytest.raises(SceneSpecError):
        render_scene(spec)


def test_h264_roundtrip_is_lossy_and_deterministic() -> None:
    img = render_scene(SceneSpec("palm", "well_lit", "cluttered", 0.6, seed=8, compress=False)).image
    a = h264_roundtrip(img, 30)
    b = h264_roundtrip(img, 30)
    assert a.shape == img.shape and a.dtype == np.uint8
    assert _digest(a) == _digest(b)
    diff = np.abs(a.astype(np.int16) - img.astype(np.int16))
    assert 0.5 < diff.mean() < 12.0  # changed, but still the same picture
    assert np.abs(h264_roundtrip(img, 18).astype(np.int16) - img).mean() < diff.mean()


def test_same_bytes_in_a_fresh_process() -> None:
    import subprocess
    import sys

    code = (
        "import hashlib; from gesture_daemon.synth.render import SceneSpec, render_scene; "
        "print(hashlib.sha256(render_scene(SceneSpec('go', 'dim', 'cluttered', 2.0, seed=31337)).image.tobytes())"
        ".hexdigest())"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, timeout=120
    )
    here = _digest(render_scene(SceneSpec("go", "dim", "cluttered", 2.0, seed=31337)).image)
    assert out.stdout.strip() == here


# Golden digests: the promise is "same seed, same bytes on any machine". If one of these fails after a
# deliberate change to the renderer, update it in the same commit; if it fails on another machine with
# the same code, something in the pipeline is CPU- or build-dependent and that is a bug.
GOLDEN = {
    False: "090c00e327e8a1f9fb530f38cad0be5582a553d0155f35994ec2841ddb66badb",
    True: "8f8c4b6976ca9b9b3d002a1c94ef21f20724d478160cf3c1d563ffdecfa2a738",
}


@pytest.mark.parametrize("compress", [False, True])
def test_golden_digest(compress: bool) -> None:
    scene = render_scene(SceneSpec("v_shape", "dim", "cluttered", 1.1, seed=2024, compress=compress))
    assert _digest(scene.image) == GOLDEN[compress]


@settings(max_examples=15, deadline=None)
@given(
    gesture=st.sampled_from((*GESTURES, "other", "none")),
    lighting=st.sampled_from(("well_lit", "dim")),
    background=st.sampled_from(("clear", "cluttered")),
    distance=st.floats(0.3, 2.5),
    seed=st.integers(0, 2**63 - 1),
)
def test_any_valid_spec_renders_a_consistent_scene(
    gesture: str, lighting: str, background: str, distance: float, seed: int
) -> None:
    spec = SceneSpec(gesture, lighting, background, distance, seed=seed, size=(320, 180), compress=False)
    scene = render_scene(spec)
    assert scene.image.shape == (180, 320, 3) and scene.mask.shape == (180, 320)
    if gesture in GESTURES:
        assert scene.box is not None
        x, y, w, h = scene.box
        assert x >= 0 and y >= 0 and x + w <= 320 and y + h <= 180
        assert scene.mask[y : y + h, x : x + w].sum() == scene.mask.sum() > 0
        assert scene.truth.hand_height_px == pytest.approx(
            camera.hand_height_px(distance, 0.19 * scene.truth.hand_scale, 320, 180), rel=1e-9
        )
    else:
        assert scene.box is None


def test_styles_differ_only_where_the_cascades_look_was_kept() -> None:
    def img(gesture: str, style: str) -> np.ndarray:
        spec = SceneSpec(
            gesture, "well_lit", "clear", 0.6, seed=21, size=(320, 180), degrade=False, style=style
        )
        return render_scene(spec).image

    # palm is the same in both looks; fist and little finger hold the thumb differently
    assert _digest(img("palm", "realistic")) == _digest(img("palm", "stylized"))
    assert _digest(img("fist", "realistic")) != _digest(img("fist", "stylized"))
    assert _digest(img("little_finger", "realistic")) != _digest(img("little_finger", "stylized"))
    with pytest.raises(SceneSpecError, match="style"):
        render_scene(SceneSpec("palm", style="cartoon"))
