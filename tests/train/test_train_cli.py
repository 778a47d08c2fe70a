"""``gesture-daemon train`` on the command line: one-line errors with exit 2, JSON stage lines."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import cv2
import pytest

from gesture_daemon.cli import main

from .conftest import ShapeData


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (["--info", "MISSING.dat", "--bg", "BG"], "MISSING.dat: no such info file"),
        (["--info", "INFO", "--bg", "MISSING.txt"], "MISSING.txt: no such background list"),
        (["--info", "INFO", "--bg", "BG", "--min-hit-rate", "2"], "--min-hit-rate must be in (0, 1]"),
        (["--info", "INFO", "--bg", "BG", "--stages", "0"], "--stages must be at least 1"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(
    extra: list[str], message: str, shape_data: ShapeData, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    args = [
        str(shape_data.info)
        if a == "INFO"
        else str(shape_data.bg)
        if a == "BG"
        else str(tmp_path / a)
        if "MISSING" in a
        else a
        for a in extra
    ]
    code = main(["train", *args, "--out", str(tmp_path / "c.xml")])
    err = capsys.readouterr().err
    assert code == 2
    assert err.count("\n") == 1 and err.startswith("gesture-daemon train: ") and message in err
    assert not (tmp_path / "c.xml").exists()


def test_a_run_writes_a_cascade_and_one_json_line_per_stage(shape_data: ShapeData, tmp_path: Path) -> None:
    out = tmp_path / "cascades" / "shape.xml"
    cmd = [
        sys.executable, "-m", "gesture_daemon.cli", "train",
        "--info", str(shape_data.info), "--bg", str(shape_data.bg), "--out", str(out),
        "--width", "16", "--height", "16", "--num-pos", "150", "--num-neg", "200", "--stages", "20", "--max-neg-windows", "1500000",
        "--feature-fraction", "0.3", "--workers", "1",
    ]  # fmt: skip
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=300, check=False)
    assert proc.returncode == 0, proc.stderr
    lines = [json.loads(ln) for ln in proc.stdout.splitlines() if ln.startswith("{")]
    done = [e for e in lines if e["event"] == "train_stage_done"]
    assert len(done) >= 2 and [e["stage"] for e in done] == list(range(len(done)))
    assert {"stage", "hit_rate", "false_alarm", "weak_count", "acceptance_ratio", "seconds"} <= set(done[0])
    assert f"wrote {out}: {len(done)} stages" in proc.stderr
    assert "\r" not in proc.stderr  # no progress line when stderr is not a terminal
    assert not cv2.CascadeClassifier(str(out)).empty()
    assert (out.parent / "shape.xml.stages" / "stage_01.xml").is_file()
