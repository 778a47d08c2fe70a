"""info.dat/bg.txt reading, positive cropping like opencv_createsamples, negative mining."""

from __future__ import annotations

import contextlib
from pathlib import Path

import cv2
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gesture_daemon.errors import UserInputError
from gesture_daemon.train.samples import (
    NegativeSampler,
    crop_positive,
    load_positives,
    read_bg_list,
    read_info_file,
)
from gesture_daemon.vision.cascades.model import CascadeEvaluator, load_cascade

from .conftest import ShapeData


def test_info_file_paths_are_relative_to_its_folder(tmp_path: Path) -> None:
    (tmp_path / "sub").mkdir()
    info = tmp_path / "sub" / "info.dat"
    info.write_text("img/a.png 2 1 2 30 40  5 6 7 8\n\n# note\n/abs/b.png 0\n")
    entries = read_info_file(info)
    assert entries[0].image == tmp_path / "sub" / "img" / "a.png"
    assert entries[0].boxes == ((1, 2, 30, 40), (5, 6, 7, 8))
    assert entries[1].image == Path("/abs/b.png") and entries[1].boxes == ()


@pytest.mark.parametrize(
    ("line", "message"),
    [
        ("a.png", "expected"),
        ("a.png 2 1 2 3 4", "does not match"),
        ("a.png x 1 2 3 4", "integers"),
        ("a.png -1", "match"),
    ],
)
def test_bad_info_lines_name_file_and_line(line: str, message: str, tmp_path: Path) -> None:
    info = tmp_path / "info.dat"
    info.write_text(f"ok.png 1 0 0 5 5\n{line}\n")
    with pytest.raises(UserInputError, match=message) as err:
        read_info_file(info)
    assert f"{info}:2:" in str(err.value)


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(text=st.text(max_size=200))
def test_info_reader_only_raises_its_own_error(text: str, tmp_path: Path) -> None:
    info = tmp_path / "fuzz.dat"
    info.write_text(text, encoding="utf-8", errors="replace")
    with contextlib.suppress(UserInputError):
        read_info_file(info)


def test_bg_list_skips_comments_and_stops_at_the_first_empty_line(tmp_path: Path) -> None:
    (tmp_path / "img").mkdir()
    (tmp_path / "img" / "a.jpg").write_bytes(b"")
    bg = tmp_path / "bg.txt"
    bg.write_text("# header\nimg/a.jpg   \n/abs/c.jpg\nelsewhere/d.jpg\n\nimg/after.jpg\n")
    assert read_bg_list(bg) == [tmp_path / "img" / "a.jpg", Path("/abs/c.jpg"), Path("elsewhere/d.jpg")]


def test_crops_use_area_when_shrinking_and_linear_exact_when_enlarging() -> None:
    rng = np.random.default_rng(3)
    img = rng.integers(0, 256, (80, 90)).astype(np.uint8)
    big = crop_positive(img, (5, 6, 40, 30), 20, 20)
    assert big is not None
    np.testing.assert_array_equal(big, cv2.resize(img[6:36, 5:45], (20, 20), interpolation=cv2.INTER_AREA))
    assert not np.array_equal(big, cv2.resize(img[6:36, 5:45], (20, 20), interpolation=cv2.INTER_LINEAR))
    small = crop_positive(img, (5, 6, 40, 12), 20, 20)  # shorter than the window: enlarge
    assert small is not None
    np.testing.assert_array_equal(
        small, cv2.resize(img[6:18, 5:45], (20, 20), interpolation=cv2.INTER_LINEAR_EXACT)
    )
    assert crop_positive(img, (60, 60, 40, 40), 20, 20) is None
    assert crop_positive(img, (-1, 0, 10, 10), 20, 20) is None


def test_positives_load_in_order_and_unreadable_images_are_user_errors(tmp_path: Path) -> None:
    img = np.tile(np.arange(64, dtype=np.uint8) * 4, (48, 1))
    cv2.imwrite(str(tmp_path / "a.png"), img)
    (tmp_path / "info.dat").write_text("a.png 2 0 0 20 20 10 10 40 30\n")
    pos = load_positives([tmp_path / "info.dat"], 20, 20)
    assert pos.windows.shape == (2, 20, 20)
    np.testing.assert_array_equal(pos.windows[0], img[:20, :20])
    (tmp_path / "bad.dat").write_text("missing.png 1 0 0 5 5\n")
    with pytest.raises(UserInputError, match="cannot read image"):
        load_positives([tmp_path / "bad.dat"], 20, 20)


def test_stage_zero_mining_keeps_only_windows_past_the_variance_gate(shape_data: ShapeData) -> None:
    sampler = NegativeSampler(read_bg_list(shape_data.bg), 16, 16)
    batch = sampler.sample(None, 200, np.random.default_rng(0))
    assert batch.windows.shape == (200, 16, 16) and not batch.exhausted
    inner = batch.windows[:, 1:-1, 1:-1].reshape(200, -1).astype(np.float64)
    assert (inner.std(axis=1) > 10).all()
    assert 0 < batch.acceptance_ratio <= 1 and batch.consumed > batch.accepted >= 200
    again = sampler.sample(None, 200, np.random.default_rng(0))
    np.testing.assert_array_equal(again.windows, batch.windows)


def test_mined_windows_are_ones_the_cascade_and_opencv_accept(shape_data: ShapeData, tmp_path: Path) -> None:
    src = Path(cv2.data.haarcascades) / "haarcascade_frontalface_default.xml"
    from gesture_daemon.vision.cascades.model import save_cascade

    part = load_cascade(src).truncated(2)
    save_cascade(part, tmp_path / "two.xml")
    ev = CascadeEvaluator(part)
    sampler = NegativeSampler(read_bg_list(shape_data.bg), 24, 24)
    batch = sampler.sample(ev, 60, np.random.default_rng(1))
    assert len(batch.windows) == 60 and batch.acceptance_ratio < 1
    assert ev.evaluate(batch.windows)[0].all()
    clf = cv2.CascadeClassifier(str(tmp_path / "two.xml"))
    assert all(len(clf.detectMultiScale3(w, 1.5, 0, outputRejectLevels=True)[0]) == 1 for w in batch.windows)


def test_mining_stops_at_the_window_budget(shape_data: ShapeData) -> None:
    sampler = NegativeSampler(read_bg_list(shape_data.bg), 16, 16)
    batch = sampler.sample(None, 10_000, np.random.default_rng(2), max_windows=20_000)
    assert batch.exhausted and len(batch.windows) < 10_000
    assert 20_000 <= batch.consumed < 20_000 + 200 * 160


def test_empty_or_tiny_backgrounds_are_user_errors(tmp_path: Path) -> None:
    with pytest.raises(UserInputError, match="empty"):
        NegativeSampler([], 20, 20)
    cv2.imwrite(str(tmp_path / "t.png"), np.zeros((10, 10), np.uint8))
    with pytest.raises(UserInputError, match="at least 20x20"):
        NegativeSampler([tmp_path / "t.png"], 20, 20)
