"""The palm detector: its anchors, its box and keypoint decoding, weighted non-maximum suppression,
and running it on a view (the whole frame or a crop, letterboxed to 192x192).

Owns: the decoding that MediaPipe's ``palm_detection_cpu`` graph performs (``SsdAnchorsCalculator``,
``TensorsToDetectionsCalculator``, weighted NMS, letterbox removal), written here over numpy.
Must not: decide gestures or track hands.

Numbers (MediaPipe 0.10.21, ``palm_detection_cpu.pbtxt``): input 192x192 RGB in [0, 1], letterboxed
with zeros; 4 anchor layers with strides 8, 16, 16, 16 and 2 anchors per cell, all of fixed size 1
(so 24x24x2 + 12x12x6 = 2016 anchors, centres at ``(i + 0.5) / cells``); 18 regression values per
anchor: box centre offset, width and height, then 7 keypoints (x, y), all in input pixels relative
to the anchor centre; score = sigmoid of the logit clipped to ±100; minimum score 0.5; weighted
NMS with IoU 0.3. Keypoint 0 is the wrist's centre, 2 the middle finger's base.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np

from gesture_daemon.vision.landmarks.runtime import TfliteModel

INPUT_SIZE = 192
STRIDES = (8, 16, 16, 16)
ANCHORS_PER_CELL = 2
NUM_KEYPOINTS = 7
SCORE_CLIP = 100.0
NMS_IOU = 0.3

View = tuple[int, int, int, int]
"""A region of the frame ``(x, y, width, height)`` in frame pixels, searched as one detector input."""


def ssd_anchors(input_size: int = INPUT_SIZE, strides: tuple[int, ...] = STRIDES) -> np.ndarray:
    """Anchor centres, ``(N, 2)`` in [0, 1], in the detector's output order.

    Consecutive layers of the same stride share one feature map (their anchors interleave per
    cell), as ``SsdAnchorsCalculator`` does.
    """
    centres: list[tuple[float, float]] = []
    layer = 0
    while layer < len(strides):
        stride = strides[layer]
        last = layer
        while last < len(strides) and strides[last] == stride:
            last += 1
        per_cell = ANCHORS_PER_CELL * (last - layer)
        cells = math.ceil(input_size / stride)
        for y in range(cells):
            for x in range(cells):
                c = ((x + 0.5) / cells, (y + 0.5) / cells)
                centres.extend([c] * per_cell)
        layer = last
    return np.asarray(centres, dtype=np.float32)


ANCHORS = ssd_anchors()


@dataclass(frozen=True)
class Palm:
    """One detected palm: score, box centre and size, and the 7 keypoints, in one coordinate frame."""

    score: float
    cx: float
    cy: float
    w: float
    h: float
    keypoints: np.ndarray  # (7, 2)

    def iou(self, other: Palm) -> float:
        """Intersection over union of the two axis-aligned boxes."""
        ax0, ay0, ax1, ay1 = (
            self.cx - self.w / 2,
            self.cy - self.h / 2,
            self.cx + self.w / 2,
            self.cy + self.h / 2,
        )
        bx0, by0 = other.cx - other.w / 2, other.cy - other.h / 2
        bx1, by1 = other.cx + other.w / 2, other.cy + other.h / 2
        iw = max(0.0, min(ax1, bx1) - max(ax0, bx0))
        ih = max(0.0, min(ay1, by1) - max(ay0, by0))
        inter = iw * ih
        union = self.w * self.h + other.w * other.h - inter
        return inter / union if union > 0 else 0.0


def sigmoid(x: np.ndarray) -> np.ndarray:
    """The logistic function."""
    return 1.0 / (1.0 + np.exp(-x))


def decode_palms(
    raw_boxes: np.ndarray, raw_scores: np.ndarray, min_score: float, anchors: np.ndarray = ANCHORS
) -> list[Palm]:
    """Decode the detector's raw outputs (``(N, 18)`` and ``(N,)`` or ``(N, 1)``) into palms whose
    coordinates are fractions of the 192x192 input; only those scoring at least ``min_score``."""
    boxes = np.asarray(raw_boxes, dtype=np.float32).reshape(-1, 4 + 2 * NUM_KEYPOINTS)
    logits = np.clip(np.asarray(raw_scores, dtype=np.float32).reshape(-1), -SCORE_CLIP, SCORE_CLIP)
    if boxes.shape[0] != anchors.shape[0] or logits.shape[0] != anchors.shape[0]:
        raise ValueError(
            f"{boxes.shape[0]} boxes and {logits.shape[0]} scores for {anchors.shape[0]} anchors"
        )
    scores = sigmoid(logits)
    keep = np.nonzero(scores >= min_score)[0]
    out = []
    for i in keep:
        r = boxes[i] / INPUT_SIZE
        ax, ay = anchors[i]
        kps = r[4:].reshape(NUM_KEYPOINTS, 2) + np.array([ax, ay], dtype=np.float32)
        out.append(Palm(float(scores[i]), float(r[0] + ax), float(r[1] + ay), float(r[2]), float(r[3]), kps))
    return out


def weighted_nms(palms: list[Palm], iou_threshold: float = NMS_IOU) -> list[Palm]:
    """MediaPipe's weighted NMS: the best palm absorbs every other overlapping it by more than
    ``iou_threshold``; the merged box and keypoints are the score-weighted mean of the group, the
    score the best one's."""
    remaining = sorted(palms, key=lambda p: p.score, reverse=True)
    out = []
    while remaining:
        best = remaining[0]
        group = [p for p in remaining if best.iou(p) > iou_threshold or p is best]
        remaining = [p for p in remaining if not (best.iou(p) > iou_threshold or p is best)]
        weights = np.array([p.score for p in group], dtype=np.float64)
        total = float(weights.sum())

        def mean(values: list[float], w: np.ndarray = weights, t: float = total) -> float:
            return float(np.dot(w, values) / t)

        kps = np.tensordot(weights, np.stack([p.keypoints for p in group]), axes=1) / total
        out.append(
            Palm(
                best.score,
                mean([p.cx for p in group]),
                mean([p.cy for p in group]),
                mean([p.w for p in group]),
                mean([p.h for p in group]),
                kps.astype(np.float32),
            )
        )
    return out


def view_transform(view: View, size: int = INPUT_SIZE) -> tuple[float, float, float]:
    """Scale and padding that letterbox ``view`` into a ``size`` square: input = (frame - view
    origin) * scale + pad. Returns ``(scale, pad_x, pad_y)``."""
    _x, _y, w, h = view
    scale = size / max(w, h)
    return scale, (size - w * scale) / 2.0, (size - h * scale) / 2.0


def view_tensor(frame_rgb: np.ndarray, view: View, size: int = INPUT_SIZE) -> np.ndarray:
    """The detector input for ``view``: the region scaled (up or down) into the square, float32 in
    [0, 1], shape ``(1, size, size, 3)``. Where the square reaches past the view, it shows the frame
    around the view (more context, same geometry), and zeros past the frame's edge."""
    x, y, _w, _h = view
    scale, px, py = view_transform(view, size)
    m = np.array([[scale, 0.0, px - x * scale], [0.0, scale, py - y * scale]], dtype=np.float64)
    interp = cv2.INTER_AREA if scale < 1.0 else cv2.INTER_LINEAR
    img = cv2.warpAffine(
        frame_rgb, m, (size, size), flags=interp, borderMode=cv2.BORDER_CONSTANT, borderValue=0
    )
    return (img.astype(np.float32) * (1.0 / 255.0))[None]


def palms_to_frame(palms: list[Palm], view: View, size: int = INPUT_SIZE) -> list[Palm]:
    """Palms from input fractions into frame pixels (letterbox removed, view origin added)."""
    x, y, _w, _h = view
    scale, px, py = view_transform(view, size)
    out = []
    for p in palms:
        kps = (p.keypoints * size - np.array([px, py], dtype=np.float32)) / scale + np.array(
            [x, y], dtype=np.float32
        )
        out.append(
            Palm(
                p.score,
                (p.cx * size - px) / scale + x,
                (p.cy * size - py) / scale + y,
                p.w * size / scale,
                p.h * size / scale,
                kps,
            )
        )
    return out


class PalmDetector:
    """The palm model run on views of a frame."""

    def __init__(self, model: TfliteModel, min_score: float = 0.5) -> None:
        if model.input_shape != (1, INPUT_SIZE, INPUT_SIZE, 3):
            raise ValueError(f"{model.path}: input {model.input_shape}, expected a 192x192 palm detector")
        self.model = model
        self.min_score = min_score
        shapes = model.output_shapes()
        self._box_out = next(i for i, s in enumerate(shapes) if s[-1] == 4 + 2 * NUM_KEYPOINTS)
        self._score_out = next(i for i, s in enumerate(shapes) if s[-1] == 1)
        self.calls = 0

    def detect_view(self, frame_rgb: np.ndarray, view: View) -> list[Palm]:
        """Palms found in one view, in frame pixels, before NMS across views."""
        outputs = self.model.run(view_tensor(frame_rgb, view))
        self.calls += 1
        palms = decode_palms(outputs[self._box_out][0], outputs[self._score_out][0], self.min_score)
        return palms_to_frame(weighted_nms(palms), view)

    def detect(self, frame_rgb: np.ndarray, views: list[View]) -> list[Palm]:
        """Palms in every view, merged by weighted NMS in frame pixels, best first."""
        found: list[Palm] = []
        for view in views:
            found.extend(self.detect_view(frame_rgb, view))
        return weighted_nms(found)
