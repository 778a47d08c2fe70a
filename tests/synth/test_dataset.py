"""info.dat, bg.txt, the manifest and the dataset writer."""

from __future__ import annotations

import re
from collections import Counter
from pathlib import Path

import cv2
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gesture_daemon.config import GESTURES
from gesture_daemon.errors import UserInputError
from gesture_daemon.synth.dataset import (
    ALL_CONDITIONS,
    DEFAULT_NEGATIVES,
    DEFAULT_POSITIVES,
    DatasetFormatError,
    parse_bg_txt,
    parse_conditions,
    parse_info_dat,
    plan_dataset,
    read_bg_txt,
    read_info_dat,
    read_manifest,
    write_bg_txt,
    write_dataset,
    write_info_dat,
)
from gesture_daemon.synth.render import FAR_RANGE_M, NEAR_RANGE_M

INFO_LINE = re.compile(r"^\S+ (\d+)((?: \d+ \d+ \d+ \d+)*)$")


def test_info_dat_round_trip_in_opencv_format(tmp_path: Path) -> None:
    (tmp_path / "img").mkdir()
    entries: list[tuple[Path | str, list[tuple[int, int, int, int]]]] = [
        (tmp_path / "img" / "a.jpg", [(10, 20, 30, 40)]),
        ("img/b.png", [(1, 2, 3, 4), (50, 60, 70, 80)]),
        ("img/c.jpg", []),
    ]
    info = tmp_path / "info.dat"
    write_info_dat(info, entries)
    lines = info.read_text().splitlines()
    assert lines[0] == "img/a.jpg 1 10 20 30 40"  # absolute path made relative to the info file
    assert lines[1] == "img/b.png 2 1 2 3 4 50 60 70 80"
    for line in lines:
        m = INFO_LINE.match(line)
        assert m and len(m.group(2).split()) == 4 * int(m.group(1))
    back = read_info_dat(info)
    assert [e.path for e in back] == ["img/a.jpg", "img/b.png", "img/c.jpg"]
    assert back[0].resolved == tmp_path / "img" / "a.jpg"
    assert back[1].boxes == ((1, 2, 3, 4), (50, 60, 70, 80))
    assert back[2].boxes == ()


def test_info_dat_reads_the_opencv_tutorial_layout() -> None:
    text = "img/img1.jpg  1  140 100 45 45\nimg/img2.jpg  2  100 200 50 50   50 30 25 25\r\n"
    entries = parse_info_dat(text, Path("/data/pos"))
    assert [e.boxes for e in entries] == [((140, 100, 45, 45),), ((100, 200, 50, 50), (50, 30, 25, 25))]
    assert entries[1].resolved == Path("/data/pos/img/img2.jpg")
    # OpenCV reads a token stream: a record may be split over lines
    split = parse_info_dat("a.jpg 2 1 2 3 4\n5 6 7 8\n/abs/b.jpg 0\n", Path("/x"))
    assert split[0].boxes == ((1, 2, 3, 4), (5, 6, 7, 8))
    assert split[1].resolved == Path("/abs/b.jpg")


@pytest.mark.parametrize(
    "text",
    [
        "a.jpg one 1 2 3 4\n",
        "a.jpg 1 1 2 3\n",
        "a.jpg 1 1 2 3 x\n",
        "a.jpg -1\n",
        "a.jpg 1 -1 2 3 4\n",
        "a.jpg 1 1 2 0 4\n",
        "a.jpg\n",
    ],
)
def test_info_dat_errors_name_the_file_and_line(text: str) -> None:
    with pytest.raises(DatasetFormatError, match=r"info\.dat:\d+:|info\.dat: file ends"):
        parse_info_dat(text, Path("."), "info.dat")


def test_bg_txt_rules_match_opencv(tmp_path: Path) -> None:
    bg = tmp_path / "bg.txt"
    bg.write_text("# negatives\nimg/n1.jpg  \r\n#img/skipped.jpg\n/abs/n2.png\n\nimg/after_blank.jpg\n")
    assert read_bg_txt(bg) == [tmp_path / "img" / "n1.jpg", Path("/abs/n2.png")]
    write_bg_txt(bg, [tmp_path / "img" / "x.jpg", "img/y.jpg"])
    assert bg.read_text() == "img/x.jpg\nimg/y.jpg\n"
    assert read_bg_txt(bg) == [tmp_path / "img" / "x.jpg", tmp_path / "img" / "y.jpg"]
    with pytest.raises(DatasetFormatError):
        write_bg_txt(bg, ["#comment.jpg"])
    with pytest.raises(DatasetFormatError):
        read_bg_txt(tmp_path / "missing.txt")


@settings(max_examples=200, deadline=None)
@given(st.text(alphabet=st.sampled_from("ab./ 0123456789-\n\r\t#x"), max_size=80))
def test_info_dat_parser_only_raises_its_own_error(text: str) -> None:
    try:
        entries = parse_info_dat(text, Path("/base"))
    except DatasetFormatError:
        return
    for e in entries:
        assert all(w > 0 and h > 0 and x >= 0 and y >= 0 for x, y, w, h in e.boxes)


@settings(max_examples=200, deadline=None)
@given(st.text(max_size=120))
def test_bg_txt_parser_never_fails(text: str) -> None:
    paths = parse_bg_txt(text, Path("/base"))
    assert all(str(p).strip() for p in paths)
    assert all(not p.name.startswith("#") or p.parent != Path("/base") for p in paths)


def test_default_plan_is_the_papers_table_1() -> None:
    jobs = plan_dataset()
    assert len(jobs) == 8302 == sum(DEFAULT_POSITIVES.values()) + DEFAULT_NEGATIVES
    per = Counter(j.spec.gesture for j in jobs if j.role == "positive")
    assert set(per) == set(GESTURES)
    assert all(1390 <= n <= 1570 for n in per.values())
    assert sum(1 for j in jobs if j.role == "negative") == 900
    for g in GESTURES:  # conditions spread evenly over the 2x2x2 grid
        cells = Counter(
            (j.spec.lighting, j.spec.background, j.spec.distance_m <= NEAR_RANGE_M[1])
            for j in jobs
            if j.spec.gesture == g
        )
        assert len(cells) == 8 and max(cells.values()) - min(cells.values()) <= 1
    for j in jobs:
        lo, hi = NEAR_RANGE_M[0], FAR_RANGE_M[1]
        assert lo <= j.spec.distance_m <= hi
    assert len({j.spec.seed for j in jobs}) == len(jobs)
    assert plan_dataset() == jobs


def test_conditions_parse() -> None:
    assert parse_conditions("all") == ALL_CONDITIONS
    picked = parse_conditions("dim-cluttered-far, well_lit-clear-near")
    assert [c.name for c in picked] == ["dim-cluttered-far", "well_lit-clear-near"]
    with pytest.raises(UserInputError):
        parse_conditions("dark-clear-near")


def test_write_dataset_files_and_worker_independence(tmp_path: Path) -> None:
    jobs = plan_dataset(dict.fromkeys(GESTURES, 2), 4, seed=3)
    one = write_dataset(tmp_path / "one", jobs, workers=1)
    two = write_dataset(tmp_path / "two", jobs, workers=2)
    for rel in ["manifest.csv", "negatives/bg.txt", *[f"{g}/info.dat" for g in GESTURES]]:
        assert (tmp_path / "one" / rel).read_bytes() == (tmp_path / "two" / rel).read_bytes(), rel
    for j in jobs:
        assert (tmp_path / "one" / j.relpath).read_bytes() == (tmp_path / "two" / j.relpath).read_bytes()
    assert one.positives == dict.fromkeys(GESTURES, 2) and one.negatives == 4 == two.negatives
    rows = read_manifest(one.manifest)
    assert len(rows) == len(jobs)
    for g in GESTURES:
        entries = read_info_dat(one.info_files[g])
        assert len(entries) == 2
        for e in entries:
            img = cv2.imread(str(e.resolved))
            assert img is not None and img.shape == (360, 640, 3)
            (x, y, w, h) = e.boxes[0]
            assert x + w <= 640 and y + h <= 360
            row = next(r for r in rows if r["path"] == f"{g}/{e.path}")
            assert (row["role"], row["gesture"]) == ("positive", g)
            assert (int(row["box_x"]), int(row["box_y"]), int(row["box_w"]), int(row["box_h"])) == (
                x,
                y,
                w,
                h,
            )
    negs = read_bg_txt(one.bg_file)
    assert len(negs) == 4 and all(p.exists() for p in negs)
    neg_rows = [r for r in rows if r["role"] == "negative"]
    assert {r["gesture"] for r in neg_rows} <= {"other", "none"} and all(r["box_x"] == "" for r in neg_rows)


def test_write_dataset_into_a_file_is_a_user_error(tmp_path: Path) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    with pytest.raises(UserInputError, match="cannot create"):
        write_dataset(blocker, plan_dataset(dict.fromkeys(GESTURES, 1), 0), workers=1)
