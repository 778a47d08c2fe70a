"""Model files: checked by their pinned SHA-256, fetched from a wheel, and clear errors when missing or corrupt."""

from __future__ import annotations

import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from gesture_daemon.vision.landmarks.models import (
    MODEL_FILES,
    ModelError,
    default_models_dir,
    fetch_models,
    missing_or_corrupt,
    model_path,
)


def _wheel_from_cache(tmp: Path, corrupt: str | None = None, drop: str | None = None) -> Path:
    """A wheel-shaped zip holding the real model bytes (from the fetched cache) at their wheel paths."""
    cache = default_models_dir()
    wheel = tmp / "mediapipe-0.10.21-cp311-cp311-manylinux_2_28_x86_64.whl"
    with zipfile.ZipFile(wheel, "w") as z:
        for spec in MODEL_FILES.values():
            if spec.name == drop:
                continue
            data = model_path(spec.name, cache).read_bytes()
            if spec.name == corrupt:
                data = data[:-1] + bytes([data[-1] ^ 0xFF])
            z.writestr(spec.wheel_path, data)
    return wheel


def test_fetch_from_a_wheel_writes_checked_files_and_then_does_nothing(tmp_path: Path) -> None:
    target = tmp_path / "models"
    assert sorted(missing_or_corrupt(target)) == sorted(MODEL_FILES)
    written = fetch_models(target, wheel=_wheel_from_cache(tmp_path))
    assert sorted(written) == sorted(MODEL_FILES)
    assert missing_or_corrupt(target) == []
    assert fetch_models(target, wheel=tmp_path / "no-such.whl") == []  # intact: nothing fetched


def test_a_corrupt_file_in_the_wheel_is_refused_and_not_put_in_place(tmp_path: Path) -> None:
    target = tmp_path / "models"
    with pytest.raises(ModelError, match=r"hand_landmark_lite\.tflite has SHA-256"):
        fetch_models(target, wheel=_wheel_from_cache(tmp_path, corrupt="hand_landmark_lite.tflite"))
    assert not (target / "hand_landmark_lite.tflite").exists()


def test_a_wheel_without_the_models_says_so(tmp_path: Path) -> None:
    with pytest.raises(
        ModelError, match=r"has no mediapipe/modules/palm_detection/palm_detection_full\.tflite"
    ):
        fetch_models(tmp_path / "m", wheel=_wheel_from_cache(tmp_path, drop="palm_detection_full.tflite"))
    not_zip = tmp_path / "x.whl"
    not_zip.write_text("nope")
    with pytest.raises(ModelError, match="not a readable wheel"):
        fetch_models(tmp_path / "m", wheel=not_zip)


def test_missing_and_corrupt_files_name_the_command_that_fetches_them(tmp_path: Path) -> None:
    with pytest.raises(ModelError, match="missing: run `gesture-daemon fetch-models`"):
        model_path("palm_detection_full.tflite", tmp_path)
    fetch_models(tmp_path, wheel=_wheel_from_cache(tmp_path))
    f = tmp_path / "palm_detection_full.tflite"
    f.write_bytes(f.read_bytes()[:1000])
    with pytest.raises(ModelError, match=r"corrupt .*fetch-models --force"):
        model_path("palm_detection_full.tflite", tmp_path)
    assert missing_or_corrupt(tmp_path) == ["palm_detection_full.tflite"]
    fetch_models(tmp_path, wheel=_wheel_from_cache(tmp_path))
    assert missing_or_corrupt(tmp_path) == []


def test_detect_with_the_landmark_backend_and_no_models_is_a_clear_user_error(tmp_path: Path) -> None:
    import cv2
    import numpy as np

    cv2.imwrite(str(tmp_path / "x.png"), np.zeros((48, 64, 3), np.uint8))
    cfg = tmp_path / "config.yaml"
    cfg.write_text(f"vision:\n  backend: landmarks\n  landmarks:\n    models_dir: {tmp_path / 'none'}\n")
    done = subprocess.run(
        [sys.executable, "-m", "gesture_daemon.cli", "detect", "--config", str(cfg), str(tmp_path / "x.png")],
        capture_output=True,
        text=True,
        check=False,
        timeout=120,
    )
    assert done.returncode == 2
    assert "fetch-models" in done.stderr
