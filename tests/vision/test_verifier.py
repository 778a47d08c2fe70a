"""The verifier network: features, loading, training round trip, labelling and the margin choice."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import pytest

from gesture_daemon.config import GESTURES, VisionConfig
from gesture_daemon.train.verifier import JITTER, choose_margin, collect, label_windows, train_network
from gesture_daemon.vision.cascades.recognizer import PROJECT_ROOT, Candidate, CascadeLoadError, Recognizer
from gesture_daemon.vision.cascades.verifier import (
    CLASSES,
    FEATURES,
    PATCH_PX,
    Network,
    Verifier,
    VerifierLoadError,
    describe,
    patch,
    verdict_from,
)

CASCADES = PROJECT_ROOT / "cascades"


def _frame(seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return cv2.GaussianBlur(rng.integers(0, 256, (120, 160), dtype=np.uint8), (5, 5), 0)


def test_describe_is_a_fixed_length_deterministic_vector_with_the_proposer_one_hot() -> None:
    grey = _frame()
    a = describe(grey, (40, 30, 30, 30), "palm", 0.7, 5)
    b = describe(grey, (40, 30, 30, 30), "palm", 0.7, 5)
    assert a.shape == (FEATURES,) and a.dtype == np.float32
    assert np.array_equal(a, b)
    onehot = a[-len(GESTURES) - 2 : -2]
    assert onehot.tolist() == [float(g == "palm") for g in GESTURES]
    assert a[-2] == pytest.approx(0.7) and a[-1] == pytest.approx(np.log1p(5))
    # a different window of the same frame looks different
    assert not np.allclose(a[:-7], describe(grey, (90, 60, 30, 30), "palm", 0.7, 5)[:-7])


def test_patch_is_the_square_around_the_box_with_context_and_replicated_borders() -> None:
    grey = np.zeros((100, 100), np.uint8)
    grey[40:60, 40:60] = 255  # a 20 px square
    p = patch(grey, (40, 40, 20, 20))
    assert p.shape == (PATCH_PX, PATCH_PX)
    # the square fills 1/1.2 of the patch, centred
    bright = np.argwhere(p > 128)
    side = bright.max(axis=0) - bright.min(axis=0) + 1
    assert abs(int(side[0]) - round(PATCH_PX / 1.2)) <= 1
    # a box hanging over the frame's corner is padded with the edge's own pixels
    edge = patch(grey, (-10, -10, 30, 30))
    assert edge.shape == (PATCH_PX, PATCH_PX) and edge.max() == 0


def test_missing_foreign_and_mismatched_files_are_typed_errors(tmp_path: Path) -> None:
    with pytest.raises(VerifierLoadError, match="does not exist"):
        Verifier(tmp_path / "verifier.xml")
    with pytest.raises(VerifierLoadError, match="not a verifier network"):
        Verifier(CASCADES / "fist.xml")  # a cascade, not a network
    (tmp_path / "garbage.xml").write_text("<opencv_storage><w1>1 2", encoding="utf-8")
    with pytest.raises(VerifierLoadError):
        Verifier(tmp_path / "garbage.xml")
    rng = np.random.default_rng(1)
    small = Network(
        np.zeros(10, np.float32),
        np.ones(10, np.float32),
        rng.normal(size=(10, 4)).astype(np.float32),
        np.zeros(4, np.float32),
        rng.normal(size=(4, len(CLASSES))).astype(np.float32),
        np.zeros(len(CLASSES), np.float32),
    )
    small.save(tmp_path / "small.xml")
    with pytest.raises(VerifierLoadError, match=f"expected {FEATURES} inputs"):
        Verifier(tmp_path / "small.xml")


def test_the_recognizer_names_the_missing_verifier_key(tmp_path: Path) -> None:
    for g in GESTURES:
        (tmp_path / f"{g}.xml").write_bytes((CASCADES / f"{g}.xml").read_bytes())
    with pytest.raises(CascadeLoadError, match=r"vision\.verifier_file"):
        Recognizer(VisionConfig(cascades_dir=tmp_path))
    # without the verifier the cascades alone still work
    assert Recognizer(VisionConfig(cascades_dir=tmp_path, verifier=False)).verifier is None


def _pattern(kind: int, rng: np.random.Generator) -> np.ndarray:
    img = np.full((60, 60), 90, np.uint8)
    if kind == 0:
        cv2.rectangle(img, (15, 10), (45, 50), 230, -1)  # an upright bar
    elif kind == 1:
        cv2.rectangle(img, (5, 22), (55, 38), 230, -1)  # a flat bar
    else:
        img = rng.integers(60, 200, (60, 60), dtype=np.uint8)  # texture: "none"
    return cv2.GaussianBlur(img, (3, 3), 0)


def test_a_trained_network_survives_save_and_load_and_tells_the_patterns_apart(tmp_path: Path) -> None:
    rng = np.random.default_rng(5)
    labels = {0: GESTURES.index("palm"), 1: GESTURES.index("go"), 2: CLASSES.index("none")}
    rows, ys = [], []
    for i in range(150):
        kind = i % 3
        img = _pattern(kind, rng)
        jitter = int(rng.integers(-3, 4))
        rows.append(describe(img, (10 + jitter, 10, 40, 40), "fist", 0.5, 3))
        ys.append(labels[kind])
    x, y = np.vstack(rows), np.asarray(ys, np.int32)
    net = train_network(x, y, seed=3, hidden=8, epochs=30)
    net.save(tmp_path / "verifier.xml")
    verifier = Verifier(tmp_path / "verifier.xml")
    # the file holds exactly the trained network
    probe = x[:5]
    assert np.allclose(verifier.outputs(probe), net.logits(probe), atol=1e-5)
    test = [_pattern(k, rng) for k in (0, 1, 2)]
    verdicts = [verifier.judge(img, [((10, 10, 40, 40), "fist", 0.5, 3)])[0] for img in test]
    assert verdicts[0].gesture == "palm" and verdicts[0].margin > 0
    assert verdicts[1].gesture == "go" and verdicts[1].margin > 0
    assert verdicts[2].margin < 0  # texture is none
    assert verifier.judge(test[0], []) == []


def test_the_shipped_verifier_loads() -> None:
    verifier = Verifier(CASCADES / "verifier.xml")
    assert verifier.network.w1.shape[0] == FEATURES and verifier.network.w2.shape[1] == len(CLASSES)


def test_verdict_is_the_best_gesture_against_none() -> None:
    row = np.zeros(len(CLASSES), np.float32)
    row[GESTURES.index("v_shape")] = 0.9
    row[GESTURES.index("fist")] = 0.4
    row[-1] = 0.1
    v = verdict_from(row)
    assert v.gesture == "v_shape" and v.margin == pytest.approx(0.8)
    row[-1] = 1.2
    assert verdict_from(row).margin == pytest.approx(-0.3)


def _cand(box: tuple[int, int, int, int], gesture: str = "fist") -> Candidate:
    return Candidate(gesture, box, 1.0, 4, 0.6)


def test_windows_are_labelled_by_their_overlap_with_the_truth() -> None:
    grey = _frame(2)
    truth = [("palm", (50, 40, 30, 30))]
    cands = [
        _cand((50, 40, 30, 30), "fist"),  # on the hand: palm, whichever cascade proposed it
        _cand((120, 80, 30, 30)),  # far from it: none
        _cand((65, 40, 40, 40)),  # on the hand but badly framed (IoU ~0.25): left out
    ]
    feats, labels = label_windows(grey, cands, truth, np.random.default_rng(0))
    palm, none = CLASSES.index("palm"), CLASSES.index("none")
    assert labels == [palm, none] + [palm] * JITTER
    assert all(f.shape == (FEATURES,) for f in feats)
    # a hard-negative pose's windows are none, and give no jittered copies
    _, labels = label_windows(grey, cands[:1], [("none", (50, 40, 30, 30))], np.random.default_rng(0))
    assert labels == [none]


def test_the_shipped_margin_balances_right_gesture_frames_against_false_positives() -> None:
    free = [("none", m, False) for m in np.linspace(-2.0, 3.0, 1000)]
    # right frames reach margin 4, wrong ones 1: above 3 no free frame passes, below 4 all right ones do
    gest = [("palm", 4.2, True)] * 60 + [("fist", 1.0, False)] * 40
    out = choose_margin([*free, *gest], fp_per_1000=1.0)
    assert 3.0 < out["verifier_margin"] <= 4.2
    assert out["calibration_accuracy"] == pytest.approx(0.6)
    assert out["calibration_false_positives_per_1000"] == 0.0
    assert out["budget_margin"] <= out["verifier_margin"]
    # when the gesture frames are worth it, false positives are accepted, and reported
    gest = [("palm", 2.0, True)] * 100
    out = choose_margin([*free, *gest], fp_per_1000=1.0)
    assert out["verifier_margin"] <= 2.0 and out["calibration_accuracy"] == 1.0
    assert out["calibration_false_positives_per_1000"] > 100
    assert (
        out["budget_margin"] == 3.0 and out["budget_accuracy"] == 0.0
    )  # one free frame in 1,000 is the budget


def test_collect_labels_real_proposals_of_the_shipped_cascades(tmp_path: Path) -> None:
    # a miniature of make cascades' verifier step: render, propose, label, train, save, load
    x, y, info = collect(CASCADES, None, per_gesture=2, negatives=2, hard=1, workers=1, extra={"go": 1})
    assert info["synthetic_frames"] == 12 and info["real_images"] == 0 and info["extra_frames"] == {"go": 1}
    assert x.shape == (len(y), FEATURES)
    labels = set(np.unique(y).tolist())
    assert CLASSES.index("none") in labels
    assert len(labels - {CLASSES.index("none")}) >= 3  # the hands were proposed and labelled
    assert sum(info["windows"].values()) == len(y)
    net = train_network(x, y, seed=1, hidden=8, epochs=3)
    net.save(tmp_path / "verifier.xml")
    assert Verifier(tmp_path / "verifier.xml").outputs(x[:3]).shape == (3, len(CLASSES))
