"""Dataset readers of the evaluator: annotations.csv with label mapping and turns, matching rules."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import pytest

from gesture_daemon.errors import UserInputError
from gesture_daemon.train.evaluate import (
    HANDS_REAL_LABELS,
    Evaluation,
    Sample,
    Truth,
    apply_transform,
    box_matches,
    judge,
    load_dataset,
    parse_labels,
    transform_box,
)
from gesture_daemon.vision.cascades.recognizer import Detection


@pytest.mark.parametrize("transform", ["", "ccw", "cw", "mirror", "cw+mirror", "ccw+mirror"])
def test_box_follows_the_image_under_every_transform(transform: str) -> None:
    img = np.zeros((48, 64, 3), np.uint8)
    box = (5, 7, 20, 11)
    img[7:18, 5:25] = 255
    out = apply_transform(img, transform)
    ys, xs = np.nonzero(out[:, :, 0])
    found = (int(xs.min()), int(ys.min()), int(xs.max() - xs.min() + 1), int(ys.max() - ys.min() + 1))
    assert transform_box(box, 64, 48, transform) == found


def test_parse_labels() -> None:
    rules = parse_labels("two_fingers=v_shape, one_finger=go@ccw,three_fingers=none")
    assert [(r.source, r.target, r.transform) for r in rules] == [
        ("two_fingers", "v_shape", ""),
        ("one_finger", "go", "ccw"),
        ("three_fingers", "none", ""),
    ]
    for bad in ["two_fingers", "a=b", "a=go@sideways", "=fist"]:
        with pytest.raises(UserInputError):
            parse_labels(bad)


def _write_csv(root: Path) -> None:
    (root / "images").mkdir()
    rows = ["file,width,height,label,x,y,w,h,session"]
    specs = [
        ("a.jpg", [("two_fingers", 10, 20, 30, 60)], "s1"),
        ("b.jpg", [("one_finger", 100, 40, 20, 70)], "s1"),
        ("c.jpg", [("fist", 5, 5, 40, 40), ("three_fingers", 200, 100, 40, 80)], "s2"),
        ("d.jpg", [("four_fingers", 50, 50, 60, 120)], "s2"),
        ("e.jpg", [("mystery", 1, 1, 10, 10)], "s3"),
    ]
    for name, objs, session in specs:
        cv2.imwrite(str(root / "images" / name), np.full((240, 320, 3), 100, np.uint8))
        rows += [f"images/{name},320,240,{lab},{x},{y},{w},{h},{session}" for lab, x, y, w, h in objs]
    (root / "annotations.csv").write_text("\n".join(rows) + "\n")


def test_annotations_csv_with_the_default_hands_real_mapping(tmp_path: Path) -> None:
    _write_csv(tmp_path)
    samples = load_dataset(tmp_path)
    by = {(s.path.name, s.transform): s for s in samples}
    # e.jpg has no mapped label; b.jpg is used twice: upright (none) and turned (go)
    assert sorted(by) == [
        ("a.jpg", ""),
        ("b.jpg", ""),
        ("b.jpg", "ccw"),
        ("c.jpg", ""),
        ("d.jpg", ""),
    ]
    assert by[("a.jpg", "")].gesture == "v_shape" and by[("a.jpg", "")].session == "s1"
    assert by[("b.jpg", "")].gesture == "none"
    turned = by[("b.jpg", "ccw")]
    assert turned.gesture == "go"
    assert turned.objects == (Truth("go", (40, 320 - 120, 70, 20)),)
    assert turned.load().shape == (320, 240, 3)
    c = by[("c.jpg", "")]
    assert c.gesture == "fist" and {t.gesture for t in c.objects} == {"fist", "none"}
    assert by[("d.jpg", "")].gesture == "none"
    assert HANDS_REAL_LABELS.count("one_finger") == 2


def test_annotations_csv_with_an_explicit_mapping(tmp_path: Path) -> None:
    _write_csv(tmp_path)
    samples = load_dataset(tmp_path, "mystery=palm,fist=none")
    assert sorted((s.path.name, s.gesture) for s in samples) == [("c.jpg", "none"), ("e.jpg", "palm")]
    with pytest.raises(UserInputError, match="no rows"):
        load_dataset(tmp_path, "nothing=palm")


def test_bad_datasets_are_user_errors(tmp_path: Path) -> None:
    with pytest.raises(UserInputError):
        load_dataset(tmp_path / "missing")
    with pytest.raises(UserInputError, match=r"no annotations\.csv"):
        load_dataset(tmp_path)
    (tmp_path / "annotations.csv").write_text("file,label\nx.jpg,fist\n")
    with pytest.raises(UserInputError, match="header"):
        load_dataset(tmp_path)


def test_matching_rule_iou_or_centre_inside() -> None:
    truth = (100, 100, 40, 100)  # a tall hand box
    assert box_matches((95, 120, 50, 50), truth)  # square box, centre inside, IoU < 0.3
    assert not box_matches((150, 100, 40, 40), truth)
    assert box_matches((90, 90, 60, 60), (100, 100, 40, 40))


def _det(g: str, box: tuple[int, int, int, int]) -> Detection:
    return Detection(g, box, 0.5, 1.0, 5)


def test_judge_and_the_figures() -> None:
    p = Path("x.png")
    fist = Sample(p, (Truth("fist", (100, 100, 50, 50)),), "well", "clear", 0.5)
    far_fist = Sample(p, (Truth("fist", (300, 100, 20, 20)),), "dim", "clear", 2.0)
    free = Sample(p, (), "well", "clear")
    rs = [
        judge(fist, _det("fist", (105, 102, 48, 48)), 0.01),  # correct
        judge(fist, _det("palm", (105, 102, 48, 48)), 0.01),  # wrong gesture
        judge(fist, _det("fist", (400, 10, 48, 48)), 0.01),  # right gesture, wrong place
        judge(far_fist, None, 0.01),  # missed
        judge(free, None, 0.01),  # correct reject
        judge(free, _det("go", (0, 0, 30, 30)), 0.01),  # false positive
    ]
    assert [r.correct for r in rs] == [True, False, False, False, True, False]
    ev = Evaluation(rs)
    cells = {(c["gesture"], c["lighting"], c["background"], c["distance"]): c for c in ev.cells()}
    assert len(cells) == 40
    assert cells[("fist", "well", "clear", "lt3ft")]["accuracy"] == pytest.approx(1 / 3)
    assert cells[("fist", "well", "clear", "lt3ft")]["n"] == 3
    assert cells[("fist", "dim", "clear", "gt3ft")]["accuracy"] == 0.0
    assert cells[("palm", "well", "clear", "lt3ft")]["n"] == 0
    assert ev.false_positives_per_1000()["all"] == 500.0
    conf = ev.confusion()
    labels = conf["labels"]
    m = conf["matrix"]
    assert m[labels.index("fist")][labels.index("fist")] == 1
    assert m[labels.index("fist")][labels.index("palm")] == 1
    assert m[labels.index("fist")][labels.index("none")] == 2
    assert m[labels.index("none")][labels.index("go")] == 1
    assert conf["mislocated"] == 1
    pg = ev.per_gesture()
    assert pg["fist"]["recall"] == pytest.approx(0.25)
    assert pg["fist"]["precision"] == pytest.approx(0.5)  # the mislocated fist costs precision
    assert pg["go"]["precision"] == 0.0
    assert ev.distance_error()["n"] == 1
    assert ev.distance_error()["median_rel"] == pytest.approx(1.0)  # estimated 1.0 m, truth 0.5 m


def test_other_poses_are_tabled_by_what_they_were_read_as(tmp_path: Path) -> None:
    from gesture_daemon.train.report import summary_text

    p = Path("x.png")
    thumbs = Sample(p, (), "well", "clear", pose="thumbs_up")
    call = Sample(p, (), "well", "clear", pose="call")
    rs = [
        judge(thumbs, _det("fist", (0, 0, 30, 30)), 0.01),
        judge(thumbs, None, 0.01),
        judge(call, _det("little_finger", (0, 0, 30, 30)), 0.01),
        judge(Sample(p, (), "well", "clear"), None, 0.01),  # an empty scene names no pose
    ]
    ev = Evaluation(rs)
    other = ev.other_poses()
    assert list(other) == ["call", "thumbs_up"]
    assert other["thumbs_up"]["n"] == 2 and other["thumbs_up"]["read_as"]["fist"] == 1
    assert other["thumbs_up"]["false_rate"] == 0.5
    assert other["call"]["read_as"]["little_finger"] == 1
    text = summary_text(ev.to_json())
    assert "other poses" in text and "thumbs_up" in text
    # hands-real: a gesture-free photograph names its largest hand's label
    _write_csv(tmp_path)
    by = {(s.path.name, s.transform): s for s in load_dataset(tmp_path)}
    assert by[("b.jpg", "")].pose == "one_finger"
    assert by[("b.jpg", "ccw")].pose == "one_finger@ccw"
