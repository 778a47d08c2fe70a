"""``gesture-daemon detect`` and ``evaluate`` end to end on real rendered frames and shipped cascades."""

from __future__ import annotations

import json
from pathlib import Path

import cv2
import numpy as np
import pytest

from gesture_daemon.cli import main
from gesture_daemon.synth.render import SceneSpec, render_scene

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def tiny_dataset(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("synth") / "ds"
    rc = main(
        [
            "synth",
            "--out",
            str(out),
            "--per-gesture",
            "2",
            "--negatives",
            "3",
            "--seed",
            "31",
            "--workers",
            "1",
        ]
    )
    assert rc == 0
    return out


def test_evaluate_writes_json_with_the_documented_keys(
    tiny_dataset: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out_json = tmp_path / "eval.json"
    report = tmp_path / "report"
    assert (
        main(["evaluate", "--data", str(tiny_dataset), "--json", str(out_json), "--report", str(report)]) == 0
    )
    printed = capsys.readouterr().out
    assert "Table 2" in printed and "false positives per 1,000" in printed
    data = json.loads(out_json.read_text())
    for key in ("cells", "false_positives_per_1000", "confusion", "per_gesture", "fps"):
        assert key in data
    assert len(data["cells"]) == 5 * 8
    for cell in data["cells"]:
        assert set(cell) >= {"gesture", "lighting", "background", "distance", "accuracy", "n"}
        assert cell["lighting"] in ("dim", "well") and cell["background"] in ("cluttered", "clear")
        assert cell["distance"] in ("lt3ft", "gt3ft")
        assert cell["accuracy"] is None or 0.0 <= cell["accuracy"] <= 1.0
    assert sum(c["n"] for c in data["cells"]) == 10
    assert data["gesture_free_frames"] == 3 and data["false_positives_per_1000"]["n"] == 3
    m = data["confusion"]["matrix"]
    assert data["confusion"]["labels"][-1] == "none" and sum(map(sum, m)) == 13
    assert all(data["per_gesture"][g]["n"] == 2 for g in data["per_gesture"])
    assert data["fps"]["frames"] == 13 and data["fps"]["fps"] > 0
    md = (report / "report.md").read_text()
    assert "| gesture |" in md and "table2.png" in md and "confusion.png" in md
    for png in ("table2.png", "confusion.png"):
        img = cv2.imread(str(report / png))
        assert img is not None and img.shape[0] > 100 and img.shape[1] > 300
    page = (report / "report.html").read_text()
    assert 'id="recall-by-size"' in page and 'id="recall-by-distance"' in page and "<svg" in page
    assert 'id="confusion"' in page and "none (other poses, no hand)" in page
    misses = page.count('class="thumb"')
    wrong = sum(1 for r in data["per_gesture"].values() for _ in range(r["n"] - r["true_positives"]))
    assert misses >= min(wrong, 24) and "<script" not in page


def test_evaluate_on_annotations_csv_with_labels(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / "images").mkdir()
    rows = ["file,width,height,label,x,y,w,h,session"]
    for i, seed in enumerate((101, 102)):
        scene = render_scene(SceneSpec("v_shape", "well_lit", "clear", 0.6, seed=seed))
        cv2.imwrite(str(tmp_path / "images" / f"v{i}.png"), scene.image)
        x, y, w, h = scene.box or (0, 0, 1, 1)
        rows.append(f"images/v{i}.png,640,360,two_fingers,{x},{y},{w},{h},s{i}")
    empty = render_scene(SceneSpec("none", "well_lit", "clear", 1.0, seed=5))
    cv2.imwrite(str(tmp_path / "images" / "e.png"), empty.image)
    rows.append("images/e.png,640,360,three_fingers,10,10,30,60,s9")
    (tmp_path / "annotations.csv").write_text("\n".join(rows) + "\n")
    out_json = tmp_path / "e.json"
    assert (
        main(
            [
                "evaluate",
                "--data",
                str(tmp_path),
                "--labels",
                "two_fingers=v_shape,three_fingers=none",
                "--json",
                str(out_json),
            ]
        )
        == 0
    )
    data = json.loads(out_json.read_text())
    assert data["per_gesture"]["v_shape"]["n"] == 2
    assert data["gesture_free_frames"] == 1
    assert set(data["per_session"]) == {"s0", "s1"}
    assert all(c["n"] == 0 for c in data["cells"])  # photographs carry no conditions
    assert "Table 2" not in capsys.readouterr().out


def test_detect_prints_and_draws(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    palm = render_scene(SceneSpec("palm", "well_lit", "clear", 0.6, seed=101))
    empty = render_scene(SceneSpec("none", "well_lit", "clear", 1.0, seed=201))
    a, b = tmp_path / "palm.png", tmp_path / "empty.png"
    cv2.imwrite(str(a), palm.image)
    cv2.imwrite(str(b), empty.image)
    assert main(["detect", "--backend", "cascades", str(a), str(b)]) == 0
    lines = capsys.readouterr().out.strip().splitlines()
    assert len(lines) == 2
    assert lines[0].startswith(f"{a}: palm box=") and "distance=" in lines[0] and "score=" in lines[0]
    assert lines[1] == f"{b}: none"
    draw = tmp_path / "drawn"
    assert main(["detect", "--backend", "cascades", "--json", "--draw", str(draw), str(a), str(b)]) == 0
    recs = [json.loads(line) for line in capsys.readouterr().out.strip().splitlines()]
    assert recs[0]["gesture"] == "palm" and len(recs[0]["box"]) == 4 and recs[0]["distance_m"] > 0
    assert recs[1] == {"image": str(b), "gesture": None}
    assert recs[0]["backend"] == "cascades" and recs[0]["landmarks"] is None
    drawn = cv2.imread(str(draw / "palm.png"))
    assert drawn is not None and drawn.shape == palm.image.shape
    assert not np.array_equal(drawn, palm.image)  # the box was drawn
    x, y, w, _h = recs[0]["box"]
    assert tuple(int(v) for v in drawn[y, x + w // 2]) == (0, 255, 0)
    assert (draw / "empty.png").is_file()
