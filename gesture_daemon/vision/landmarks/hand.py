"""The hand-landmark model on one region: 21 points, hand presence and handedness.

Owns: cutting the region out of the frame (one affine warp to 224x224, RGB in [0, 1]), running the
model, and putting its outputs in frame terms. Must not: decide the gesture or where to look next
(``region`` and ``recognizer`` do).

Outputs of MediaPipe's ``hand_landmark_{full,lite}.tflite`` (matched by name, then by shape): 63
values (21 points x, y, z in crop pixels; z relative to the wrist, same scale as x), the hand
presence and the handedness (each one value in [0, 1]), and 63 world values (metres, origin at the
hand's centre). Handedness above 0.5 means MediaPipe's "Right" label, which assumes a mirrored
(selfie) picture: for a camera that does not mirror, like the drone's, it is the person's left hand.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from gesture_daemon.vision.landmarks.region import Region
from gesture_daemon.vision.landmarks.runtime import TfliteModel

CROP_PX = 224


@dataclass(frozen=True)
class HandLandmarks:
    """One hand seen in one region."""

    points: np.ndarray  # (21, 3) frame pixels; z in the same pixel scale, relative to the wrist
    world: np.ndarray  # (21, 3) metres
    presence: float
    right_label: float  # MediaPipe's raw handedness: P("Right" in a mirrored picture)
    region: Region

    def person_hand(self, mirrored: bool) -> str:
        """``"left"`` or ``"right"``: the person's own hand, for a picture that is or is not mirrored."""
        right_in_mirror = self.right_label >= 0.5
        return (
            ("right" if right_in_mirror else "left") if mirrored else ("left" if right_in_mirror else "right")
        )


def _sigmoid_if_logit(v: float) -> float:
    # The shipped models end in a sigmoid; stay correct if a build gives the logit.
    if 0.0 <= v <= 1.0:
        return v
    return float(1.0 / (1.0 + np.exp(-v)))


class LandmarkModel:
    """The landmark model run on regions of a frame."""

    def __init__(self, model: TfliteModel) -> None:
        if model.input_shape != (1, CROP_PX, CROP_PX, 3):
            raise ValueError(
                f"{model.path}: input {model.input_shape}, expected a 224x224 hand landmark model"
            )
        self.model = model
        names = model.output_names
        shapes = model.output_shapes()
        by_name = {n: i for i, n in enumerate(names)}
        if {"Identity", "Identity_1", "Identity_2", "Identity_3"} <= set(by_name):
            self._pts, self._presence, self._hand, self._world = (
                by_name["Identity"],
                by_name["Identity_1"],
                by_name["Identity_2"],
                by_name["Identity_3"],
            )
        else:  # by shape, in LiteRT's order
            big = [i for i, s in enumerate(shapes) if s[-1] == 63]
            small = [i for i, s in enumerate(shapes) if s[-1] == 1]
            if len(big) != 2 or len(small) != 2:
                raise ValueError(f"{model.path}: outputs {shapes}, expected two of 63 values and two of 1")
            self._pts, self._world = big
            self._presence, self._hand = small
        self.calls = 0

    def crop(self, frame_rgb: np.ndarray, region: Region) -> np.ndarray:
        """The model's input for ``region``: ``(1, 224, 224, 3)`` float32 in [0, 1]."""
        m = region.affine(CROP_PX)
        k = CROP_PX / region.size
        interp = cv2.INTER_AREA if k < 1.0 else cv2.INTER_LINEAR
        img = cv2.warpAffine(
            frame_rgb, m, (CROP_PX, CROP_PX), flags=interp, borderMode=cv2.BORDER_CONSTANT, borderValue=0
        )
        return (img.astype(np.float32) * (1.0 / 255.0))[None]

    def run(self, frame_rgb: np.ndarray, region: Region) -> HandLandmarks:
        """The hand in ``region`` of the frame (RGB uint8)."""
        outputs = self.model.run(self.crop(frame_rgb, region))
        self.calls += 1
        pts = outputs[self._pts].reshape(21, 3)
        world = outputs[self._world].reshape(21, 3)
        presence = _sigmoid_if_logit(float(outputs[self._presence].reshape(-1)[0]))
        right = _sigmoid_if_logit(float(outputs[self._hand].reshape(-1)[0]))
        return HandLandmarks(region.to_frame(pts, CROP_PX), world.astype(np.float64), presence, right, region)
