"""``detect`` and ``evaluate`` with the landmark backend, end to end on real photographs."""

from __future__ import annotations

import csv
import json
import shutil
from pathlib import Path

import cv2
import numpy as np
import pytest

from gesture_daemon.cli import main

from .conftest import HANDS_REAL, pick


def test_detect_json_and_draw_with_landmarks(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    photos = [pick("palm", 1)[0], pick("two_fingers", 1)[0]]
    paths = []
    for p in photos:
        paths.append(tmp_path / p.path.name)
        shutil.copy(p.path, paths[-1])
    draw = tmp_path / "drawn"
    assert main(["detect", "--backend", "landmarks", "--json", "--draw", str(draw), *map(str, paths)]) == 0
    records = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert [r["gesture"] for r in records] == ["palm", "v_shape"]
    for r, path in zip(records, paths):
        assert r["backend"] == "landmarks" and len(r["landmarks"]) == 21
        drawn = cv2.imread(str(draw / (path.stem + ".png")))
        original = cv2.imread(str(path))
        assert drawn.shape == original.shape and np.abs(drawn.astype(int) - original).sum() > 0
    # the same photographs with the paper's backend still go through the same command
    assert main(["detect", "--backend", "cascades", "--json", *map(str, paths)]) == 0
    assert all(json.loads(line)["image"] for line in capsys.readouterr().out.splitlines())


def test_evaluate_shrinks_real_photographs_for_both_backends(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    data = tmp_path / "real"
    (data / "images").mkdir(parents=True)
    rows = []
    with (HANDS_REAL / "annotations.csv").open(newline="") as f:
        for row in csv.DictReader(f):
            if row["session"] == "2" and len(rows) < 400:
                rows.append(row)
    chosen = [r for r in rows if r["label"] == "fist"][:2] + [
        r for r in rows if r["label"] == "three_fingers"
    ][:2]
    for r in chosen:
        shutil.copy(HANDS_REAL / r["file"], data / r["file"])
    with (data / "annotations.csv").open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(chosen[0]))
        w.writeheader()
        w.writerows(chosen)
    for backend in ("landmarks", "cascades"):
        out = tmp_path / f"{backend}.json"
        rc = main(
            [
                "evaluate",
                "--data",
                str(data),
                "--backend",
                backend,
                "--hand-px",
                "67",
                "--sessions",
                "2",
                "--json",
                str(out),
            ]
        )
        assert rc == 0
        result = json.loads(out.read_text())
        assert result["frames"] == 4 and result["gesture_free_frames"] == 2
        assert result["per_gesture"]["fist"]["n"] == 2
    assert "false positives per 1,000" in capsys.readouterr().out
    assert main(["evaluate", "--data", str(data), "--hand-px", "2000"]) == 2
    assert main(["evaluate", "--data", str(data), "--sessions", "nope"]) == 2
