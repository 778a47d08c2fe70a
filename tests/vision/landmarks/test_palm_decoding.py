"""Palm-detector decoding: anchors, box and keypoint regression, weighted NMS, letterbox removal."""

from __future__ import annotations

import numpy as np
import pytest

from gesture_daemon.vision.landmarks.palm import (
    ANCHORS,
    INPUT_SIZE,
    Palm,
    decode_palms,
    palms_to_frame,
    view_tensor,
    view_transform,
    weighted_nms,
)


def test_anchor_grid_is_mediapipes_2016_in_layer_order() -> None:
    assert ANCHORS.shape == (2016, 2)
    # stride 8: 24x24 cells, 2 anchors per cell, first cell centre at half a cell
    assert ANCHORS[0] == pytest.approx((0.5 / 24, 0.5 / 24))
    assert ANCHORS[1] == pytest.approx(ANCHORS[0])
    assert ANCHORS[2] == pytest.approx((1.5 / 24, 0.5 / 24))
    assert ANCHORS[1151] == pytest.approx((23.5 / 24, 23.5 / 24))
    # the three stride-16 layers share one 12x12 map: 6 anchors per cell
    assert ANCHORS[1152] == pytest.approx((0.5 / 12, 0.5 / 12))
    assert np.allclose(ANCHORS[1152:1158], ANCHORS[1152])
    assert ANCHORS[1158] == pytest.approx((1.5 / 12, 0.5 / 12))
    assert ANCHORS[-1] == pytest.approx((11.5 / 12, 11.5 / 12))


def _raw(index: int, dx: float, dy: float, w: float, h: float, logit: float) -> tuple[np.ndarray, np.ndarray]:
    boxes = np.zeros((2016, 18), dtype=np.float32)
    scores = np.full((2016, 1), -50.0, dtype=np.float32)
    boxes[index, :4] = (dx, dy, w, h)
    boxes[index, 4:] = np.arange(14, dtype=np.float32)  # keypoint k: (2k, 2k+1) px from the anchor
    scores[index] = logit
    return boxes, scores


def test_decoding_is_relative_to_the_anchor_in_input_pixels() -> None:
    index = 1152 + 6 * (12 * 5 + 7)  # stride-16 cell (x=7, y=5)
    boxes, scores = _raw(index, dx=9.6, dy=-19.2, w=38.4, h=57.6, logit=2.0)
    palms = decode_palms(boxes, scores, min_score=0.5)
    assert len(palms) == 1
    p = palms[0]
    ax, ay = 7.5 / 12, 5.5 / 12
    assert p.cx == pytest.approx(ax + 9.6 / INPUT_SIZE)
    assert p.cy == pytest.approx(ay - 19.2 / INPUT_SIZE)
    assert (p.w, p.h) == pytest.approx((0.2, 0.3))
    assert p.score == pytest.approx(1 / (1 + np.exp(-2.0)))
    assert p.keypoints[3] == pytest.approx((ax + 6 / INPUT_SIZE, ay + 7 / INPUT_SIZE))


def test_scores_below_the_threshold_and_clipped_logits() -> None:
    boxes, scores = _raw(10, 0, 0, 10, 10, logit=-0.1)
    assert decode_palms(boxes, scores, min_score=0.5) == []
    boxes, scores = _raw(10, 0, 0, 10, 10, logit=1e9)  # clipped to 100: no overflow
    assert decode_palms(boxes, scores, min_score=0.5)[0].score == pytest.approx(1.0)
    with pytest.raises(ValueError, match="anchors"):
        decode_palms(boxes[:100], scores[:100], 0.5)


def _palm(score: float, cx: float, cy: float, size: float = 0.2) -> Palm:
    return Palm(score, cx, cy, size, size, np.full((7, 2), (cx, cy), dtype=np.float32))


def test_weighted_nms_merges_overlaps_by_score_and_keeps_the_best_score() -> None:
    a = _palm(0.9, 0.50, 0.50)
    b = _palm(0.6, 0.54, 0.50)  # IoU with a well over 0.3
    c = _palm(0.8, 0.10, 0.10)  # far away: its own palm
    merged = weighted_nms([b, c, a])
    assert [m.score for m in merged] == [0.9, 0.8]
    expected_cx = (0.9 * 0.50 + 0.6 * 0.54) / 1.5
    assert merged[0].cx == pytest.approx(expected_cx)
    assert merged[0].keypoints[0, 0] == pytest.approx(expected_cx)
    assert merged[1].cx == pytest.approx(0.10)


def test_weighted_nms_keeps_boxes_that_overlap_little() -> None:
    a = _palm(0.9, 0.50, 0.50)
    b = _palm(0.8, 0.65, 0.50)  # IoU = 0.05/0.35 < 0.3
    assert len(weighted_nms([a, b])) == 2


def test_letterbox_of_a_wide_view_and_back() -> None:
    view = (100, 40, 320, 180)
    scale, px, py = view_transform(view)
    assert scale == pytest.approx(0.6)
    assert (px, py) == pytest.approx((0.0, (192 - 108) / 2))
    # a palm at the input's centre is at the view's centre
    back = palms_to_frame([_palm(0.9, 0.5, 0.5, 0.1)], view)[0]
    assert (back.cx, back.cy) == pytest.approx((260.0, 130.0))
    assert back.w == pytest.approx(0.1 * 192 / 0.6)
    assert back.keypoints[0] == pytest.approx((260.0, 130.0))


def test_view_tensor_crops_scales_and_pads_with_zeros() -> None:
    frame = np.zeros((360, 640, 3), dtype=np.uint8)
    frame[:, :, 0] = 255  # red everywhere in RGB
    frame[180:, 320:, 1] = 255  # the bottom-right quarter is yellow
    t = view_tensor(frame, (320, 180, 320, 180))
    assert t.shape == (1, 192, 192, 3) and t.dtype == np.float32
    assert t[0, 96, 96].tolist() == pytest.approx([1.0, 1.0, 0.0])
    assert t[0, 5, 96].tolist() == pytest.approx([1.0, 0.0, 0.0])  # above the view: the frame around it
    assert t[0, 186, 96].tolist() == [0.0, 0.0, 0.0]  # below the frame's edge: zeros
    whole = view_tensor(frame, (0, 0, 640, 360))
    assert whole[0, 5, 96].tolist() == [0.0, 0.0, 0.0]  # the whole frame is letterboxed with zeros
    assert whole[0, 96, 50].tolist() == pytest.approx([1.0, 0.0, 0.0])
