"""Cascade XML: new-style read/write round trips, old-style conversion, and typed errors."""

from __future__ import annotations

import contextlib
from pathlib import Path

import cv2
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gesture_daemon.errors import UserInputError
from gesture_daemon.vision.cascades.model import (
    Cascade,
    CascadeError,
    CascadeEvaluator,
    HaarFeature,
    HaarRect,
    Stage,
    TreeNode,
    WeakClassifier,
    cascade_to_xml,
    load_cascade,
    save_cascade,
)

DATA = Path(cv2.data.haarcascades)
NEW_STYLE = [
    "haarcascade_frontalface_default.xml",
    "haarcascade_russian_plate_number.xml",
    "haarcascade_eye_tree_eyeglasses.xml",
    "haarcascade_lefteye_2splits.xml",
    "haarcascade_smile.xml",
]


@pytest.mark.parametrize("name", NEW_STYLE)
def test_load_save_load_is_the_identity(name: str, tmp_path: Path) -> None:
    first = load_cascade(DATA / name)
    save_cascade(first, tmp_path / "copy.xml")
    second = load_cascade(tmp_path / "copy.xml")
    assert second == first
    save_cascade(second, tmp_path / "copy2.xml")
    assert (tmp_path / "copy.xml").read_text() == (tmp_path / "copy2.xml").read_text()


def test_bundled_facts_are_read_correctly() -> None:
    face = load_cascade(DATA / "haarcascade_frontalface_default.xml")
    assert (face.width, face.height, len(face.stages), len(face.features)) == (24, 24, 25, 2913)
    assert all(len(w.nodes) == 1 and len(w.leaves) == 2 for s in face.stages for w in s.weak)
    assert not face.has_tilted
    plate = load_cascade(DATA / "haarcascade_russian_plate_number.xml")
    assert (plate.width, plate.height) == (60, 20) and plate.has_tilted
    assert plate.feature_params["mode"] == "ALL" and plate.stage_params["boostType"] == "GAB"
    eye = load_cascade(DATA / "haarcascade_lefteye_2splits.xml")
    assert max(w.depth for s in eye.stages for w in s.weak) == 2


def test_cv2_gives_the_same_decisions_on_our_copy_as_on_the_original(tmp_path: Path) -> None:
    src = DATA / "haarcascade_eye_tree_eyeglasses.xml"
    save_cascade(load_cascade(src), tmp_path / "copy.xml")
    a = cv2.CascadeClassifier(str(src))
    b = cv2.CascadeClassifier(str(tmp_path / "copy.xml"))
    rng = np.random.default_rng(4)
    img = cv2.resize(
        rng.integers(0, 256, (40, 60)).astype(np.uint8), (240, 160), interpolation=cv2.INTER_CUBIC
    )
    ra, _la, wa = a.detectMultiScale3(img, 1.05, 0, outputRejectLevels=True)
    rb, _lb, wb = b.detectMultiScale3(img, 1.05, 0, outputRejectLevels=True)
    assert len(ra) > 0

    def rows(rects: np.ndarray, weights: np.ndarray) -> list[tuple[float, ...]]:
        # OpenCV's worker threads report raw windows in any order
        return sorted((*map(float, r), float(w)) for r, w in zip(rects, np.ravel(weights), strict=True))

    assert rows(ra, wa) == rows(rb, wb)


def test_old_style_cascades_load_through_opencvs_converter() -> None:
    old = load_cascade(DATA / "haarcascade_license_plate_rus_16stages.xml")
    assert (old.width, old.height, len(old.stages)) == (64, 16, 16)
    ev = CascadeEvaluator(old)
    acc, _ = ev.evaluate(np.zeros((2, 16, 64), np.uint8))
    assert not acc.any()


def _tiny() -> Cascade:
    feat = HaarFeature((HaarRect(0, 0, 4, 2, -1.0), HaarRect(0, 1, 4, 1, 2.0)))
    stump = WeakClassifier((TreeNode(0, -1, 0, 0.25),), (-0.5, 0.75))
    tree = WeakClassifier((TreeNode(1, 0, 1, -0.1), TreeNode(-1, -2, 0, 0.3)), (0.2, -0.4, 0.9))
    feat2 = HaarFeature((HaarRect(3, 0, 2, 1, -1.0), HaarRect(3, 0, 1, 1, 2.0)), tilted=True)
    stages = [Stage(-0.3, (stump, tree)), Stage(0.1, (stump,))]
    return Cascade(6, 5, stages, [feat, feat2], {"boostType": "GAB"}, {"maxCatCount": "0", "mode": "ALL"})


def test_written_tree_layout_follows_traincascade(tmp_path: Path) -> None:
    text = cascade_to_xml(_tiny())
    assert "<internalNodes>1 0 1 -0.1 -1 -2 0 0.3</internalNodes>" in text
    assert "<leafValues>0.2 -0.4 0.9</leafValues>" in text
    assert "<_>0 0 4 2 -1.</_>" in text and "<tilted>1</tilted>" in text
    assert "<maxCatCount>0</maxCatCount>" in text and "<stageNum>2</stageNum>" in text
    save_cascade(_tiny(), tmp_path / "tiny.xml")
    assert load_cascade(tmp_path / "tiny.xml") == _tiny()
    assert not cv2.CascadeClassifier(str(tmp_path / "tiny.xml")).empty()


def test_truncation_renumbers_features_to_those_used() -> None:
    one = _tiny().truncated(1)
    assert len(one.stages) == 1 and len(one.features) == 2
    only_stump = Cascade(6, 5, [_tiny().stages[1]], _tiny().features).compacted()
    assert only_stump.features == [_tiny().features[0]]


@pytest.mark.parametrize(
    ("mutate", "message"),
    [
        (lambda s: s.replace("<featureType>HAAR</featureType>", "<featureType>LBP</featureType>"), "HAAR"),
        (lambda s: s.replace("<stageType>BOOST</stageType>", "<stageType>X</stageType>"), "BOOST"),
        (lambda s: s.replace("<internalNodes>0 -1 0 0.25", "<internalNodes>0 -1 7 0.25"), "out of range"),
        (lambda s: s.replace("<internalNodes>0 -1 0 0.25", "<internalNodes>0 -5 0 0.25"), "leaf index"),
        (lambda s: s.replace("<leafValues>-0.5 0.75", "<leafValues>-0.5 zz"), "bad number"),
        (
            lambda s: s.replace("<featureParams>", "<featureParamz>").replace(
                "</featureParams>", "</featureParamz>"
            ),
            "maxCatCount",
        ),
        (lambda s: s.replace("<_>0 0 4 2 -1.</_>", "<_>0 0 4 -1.</_>"), "5 numbers"),
        (lambda s: s[: len(s) // 2], "not a cascade"),
    ],
)
def test_broken_files_raise_one_typed_error(mutate: object, message: str, tmp_path: Path) -> None:
    path = tmp_path / "bad.xml"
    path.write_text(mutate(cascade_to_xml(_tiny())))  # type: ignore[operator]
    with pytest.raises(CascadeError, match=message) as info:
        load_cascade(path)
    assert isinstance(info.value, UserInputError)
    assert str(path) in str(info.value)


def test_missing_file_is_a_user_error(tmp_path: Path) -> None:
    with pytest.raises(UserInputError, match="no such cascade file"):
        load_cascade(tmp_path / "none.xml")


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=st.binary(max_size=400))
def test_arbitrary_bytes_never_escape_as_untyped_errors(data: bytes, tmp_path: Path) -> None:
    path = tmp_path / "fuzz.xml"
    path.write_bytes(b'<?xml version="1.0"?><opencv_storage><cascade><stageType>BOOST</stageType>' + data)
    with contextlib.suppress(CascadeError):
        load_cascade(path)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(cut=st.integers(min_value=0, max_value=2000), junk=st.text(max_size=20))
def test_damaged_cascades_raise_cascade_error(cut: int, junk: str, tmp_path: Path) -> None:
    text = cascade_to_xml(_tiny())
    cut = min(cut, len(text))
    path = tmp_path / "damaged.xml"
    path.write_text(text[:cut] + junk + text[cut + len(junk) :])
    try:
        c = load_cascade(path)
    except CascadeError:
        return
    CascadeEvaluator(c).evaluate(np.zeros((1, c.height, c.width), np.uint8))
