"""Error paths of ``gesture-daemon detect`` and ``evaluate``: one clear line, exit 2."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import pytest

from gesture_daemon.cli import main


def test_detect_missing_image_exits_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["detect", str(tmp_path / "nope.png")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "nope.png: no such image file" in err[0]


def test_detect_unreadable_image_exits_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "bad.png"
    bad.write_bytes(b"not a png at all")
    good = tmp_path / "good.png"
    cv2.imwrite(str(good), np.zeros((20, 20, 3), np.uint8))
    assert main(["detect", str(good), str(bad)]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""  # every file is checked before anything is printed
    assert captured.err.count("\n") == 1 and "bad.png: not a readable image" in captured.err


def test_detect_missing_cascades_exit_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    img = tmp_path / "a.png"
    cv2.imwrite(str(img), np.zeros((20, 20, 3), np.uint8))
    cfg = tmp_path / "c.yaml"
    cfg.write_text(f"vision:\n  backend: cascades\n  cascades_dir: {tmp_path / 'empty'}\n")
    assert main(["detect", "--config", str(cfg), str(img)]) == 2
    assert "cascade for fist not found" in capsys.readouterr().err


def test_detect_bad_config_exits_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    cfg = tmp_path / "c.yaml"
    cfg.write_text("vision:\n  scale_factor: 0.5\n")
    img = tmp_path / "a.png"
    cv2.imwrite(str(img), np.zeros((20, 20, 3), np.uint8))
    assert main(["detect", "--config", str(cfg), str(img)]) == 2
    assert "vision.scale_factor" in capsys.readouterr().err


def test_evaluate_bad_data_exits_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["evaluate", "--data", str(tmp_path / "missing")]) == 2
    assert "not a folder" in capsys.readouterr().err
    assert main(["evaluate", "--data", str(tmp_path)]) == 2
    assert "no annotations.csv" in capsys.readouterr().err
    (tmp_path / "annotations.csv").write_text("file,width,height,label,x,y,w,h\n")
    assert main(["evaluate", "--data", str(tmp_path), "--labels", "fist"]) == 2
    assert "--labels" in capsys.readouterr().err
