"""``gesture-daemon synth`` end to end, through the real CLI dispatcher."""

from __future__ import annotations

from pathlib import Path

import cv2
import pytest

from gesture_daemon.cli import main
from gesture_daemon.config import GESTURES
from gesture_daemon.synth.dataset import read_bg_txt, read_info_dat, read_manifest


def test_synth_writes_a_small_dataset_and_preview(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "ds"
    preview = tmp_path / "sheet.png"
    rc = main(
        [
            "synth",
            "--out",
            str(out),
            "--per-gesture",
            "1",
            "--negatives",
            "2",
            "--workers",
            "1",
            "--size",
            "320x180",
            "--conditions",
            "dim-cluttered-far,well_lit-clear-near",
            "--preview",
            str(preview),
        ]
    )
    assert rc == 0
    assert "wrote 5 positives" in capsys.readouterr().out
    for g in GESTURES:
        entries = read_info_dat(out / g / "info.dat")
        assert len(entries) == 1 and len(entries[0].boxes) == 1
        img = cv2.imread(str(entries[0].resolved))
        assert img is not None and img.shape == (180, 320, 3)
    assert len(read_bg_txt(out / "negatives" / "bg.txt")) == 2
    rows = read_manifest(out / "manifest.csv")
    assert len(rows) == 7
    assert {(r["lighting"], r["background"], r["distance_band"]) for r in rows} <= {
        ("dim", "cluttered", "far"),
        ("well_lit", "clear", "near"),
    }
    sheet = cv2.imread(str(preview))
    assert sheet is not None and sheet.shape[1] > 2 * 200  # two condition columns plus labels
    # a second run into the same folder needs --force
    rc = main(["synth", "--out", str(out), "--per-gesture", "1", "--negatives", "0", "--workers", "1"])
    assert rc == 2
    assert "--force" in capsys.readouterr().err


@pytest.mark.parametrize(
    "args",
    [
        ["--size", "640by360"],
        ["--size", "641x360"],
        ["--conditions", "foggy-clear-near"],
        ["--per-gesture", "-1"],
        ["--jpeg-quality", "5"],
    ],
)
def test_synth_rejects_bad_options(
    tmp_path: Path, args: list[str], capsys: pytest.CaptureFixture[str]
) -> None:
    rc = main(["synth", "--out", str(tmp_path / "x"), *args])
    assert rc == 2
    err = capsys.readouterr().err
    assert err.startswith("gesture-daemon synth:") and err.count("\n") == 1


def test_synth_preview_alone_writes_only_the_sheet(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    preview = tmp_path / "sheet.png"
    rc = main(["synth", "--preview", str(preview), "--conditions", "dim-cluttered-far,well_lit-clear-near"])
    assert rc == 0, capsys.readouterr().err
    assert f"contact sheet: {preview}" in capsys.readouterr().out
    sheet = cv2.imread(str(preview))
    assert sheet is not None and sheet.shape[1] > 2 * 200
    assert sorted(p.name for p in tmp_path.iterdir()) == ["sheet.png"]  # no dataset written anywhere


def test_synth_without_out_or_preview_says_what_to_give(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["synth"]) == 2
    err = capsys.readouterr().err
    assert "--out" in err and "--preview" in err and err.count("\n") == 1
