"""Gestures and distance from the 21 hand landmarks.

Owns: how extended each finger is (joint angles in the model's 3D points), where the index finger
points, the rules that name the gesture (fist, palm, v_shape, little_finger, go, or none), their
combination with the shape classifier's answer, the score, and the operator's distance from the
palm's size. Must not: run a model or look at pixels.

Landmark numbering (MediaPipe): 0 wrist; thumb 1-4 (CMC, MCP, IP, tip); index 5-8, middle 9-12,
ring 13-16, pinky 17-20 (MCP, PIP, DIP, tip).

Theory of operation
-------------------
- A finger's *bend* is the sum of the angles between its consecutive bones (MCP→PIP, PIP→DIP,
  DIP→tip), in degrees: about 0-40 straight, 120-250 curled. Its *extension* is 1 at or below
  ``straight_deg``, 0 at or above ``curled_deg``, linear between. A finger whose tip is nearer the
  wrist than its PIP joint counts as curled whatever its angles.
- The thumb is out when its tip is far from the little finger's base, in palm sizes: fully at
  ``thumb_reach + 0.2`` or more, not at all at ``thumb_reach - 0.2`` or less (a thumb folded across
  the palm, as in four fingers, lies near that base; its bend does not tell, measured on hands-real).
- Each gesture is a pattern of up (1) and down (0) for thumb, index, middle, ring and pinky, with
  "either" for the thumb where people differ (fist, little finger, go); V wants the thumb folded
  (thumb, index and middle up is three fingers). The gesture's score is the weakest finger's agreement
  with its pattern (``e`` for up, ``1 - e`` for down), so 0.5 means one finger is undecided. The best
  pattern wins when its score reaches ``min_gesture_score``; otherwise ``none``.
- ``go`` is the one-finger pattern with the index pointing sideways (within ``go_max_tilt_deg`` of
  horizontal) towards the configured side of the picture; pointing up, it is ``none``.
- The hand's direction (wrist to the middle finger's base) must be within ``max_hand_tilt_deg`` of
  up for fist, palm, V and little finger (a hand hanging down by the body is no gesture), and
  within ``go_max_tilt_deg`` of the pointing side for go, like the index (an upright one-finger hand
  leaning over is not go).
- With the shape classifier (``vision.landmarks.classifier``; ``decision``): ``both`` keeps the
  rules' gesture only when the classifier gives that gesture's shape (go: ``index``) at least
  ``min_shape_probability``, the score being the lower of the two; ``classifier`` takes the
  classifier's shape (at least ``min_shape_probability``) with the rules' direction checks (go
  sideways towards its side, the others upright); ``rules`` ignores the classifier. Other poses
  (thumbs up, call, OK, ...) have no rule; the classifier's ``none`` is what rejects them.
- Distance: the ratio of the palm's size in pixels (3D, from the landmark model's points) to its
  size in metres (from the model's world points, which assume an average adult hand scaled to
  ``hand_height_m``) gives the scale ``pixels per metre`` at the hand; ``distance = focal / scale``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from gesture_daemon.vision.landmarks.classifier import SHAPE_OF_GESTURE, ShapeReading

FINGERS: Mapping[str, tuple[int, int, int, int]] = {
    "index": (5, 6, 7, 8),
    "middle": (9, 10, 11, 12),
    "ring": (13, 14, 15, 16),
    "pinky": (17, 18, 19, 20),
}
FINGER_ORDER = ("thumb", "index", "middle", "ring", "pinky")
PALM_SEGMENTS = ((0, 5), (0, 9), (0, 13), (0, 17), (5, 17), (5, 9), (9, 13), (13, 17))
"""Bones of the palm, whose lengths do not change with the gesture."""
THUMB_RAMP = 0.2
"""Half-width of the thumb's reach ramp, in palm sizes."""
WORLD_HAND_HEIGHT_M = 0.19
"""The hand size the model's world points assume, wrist to middle fingertip (an average adult)."""

# Patterns: thumb, index, middle, ring, pinky; None = either.
PATTERNS: Mapping[str, tuple[int | None, int, int, int, int]] = {
    "fist": (None, 0, 0, 0, 0),
    "palm": (1, 1, 1, 1, 1),
    "v_shape": (
        0,
        1,
        1,
        0,
        0,
    ),  # thumb folded: never out in hands-real's V, out in a third of its three fingers
    "little_finger": (None, 0, 0, 0, 1),
    "go": (None, 1, 0, 0, 0),
}


@dataclass(frozen=True)
class RuleConfig:
    """The rule thresholds (``vision.landmarks`` in the config)."""

    straight_deg: float = 50.0
    curled_deg: float = 110.0
    thumb_reach: float = 1.2
    min_gesture_score: float = 0.6
    go_max_tilt_deg: float = 45.0
    max_hand_tilt_deg: float = 70.0
    go_points_to: str = "picture_left"
    """``picture_right`` or ``picture_left``: where go's index points in the drone's (unmirrored) picture."""
    decision: str = "rules"
    """``rules``, ``classifier`` (the shape classifier names the shape, the direction rules stay) or
    ``both`` (the rules' gesture counts only when the classifier names the same shape)."""
    min_shape_probability: float = 0.5


@dataclass(frozen=True)
class HandReading:
    """What the rules make of one hand."""

    gesture: str  # one of the five, or "none"
    score: float
    extension: dict[str, float]
    index_angle_deg: float  # direction of the index finger, degrees clockwise from the picture's up
    scores: dict[str, float]
    shape: str | None = None
    """The shape classifier's answer (``None`` when the rules decided alone)."""


def _angle_deg(u: np.ndarray, v: np.ndarray) -> float:
    nu = float(np.linalg.norm(u))
    nv = float(np.linalg.norm(v))
    if nu < 1e-9 or nv < 1e-9:
        return 0.0
    c = float(np.dot(u, v)) / (nu * nv)
    return math.degrees(math.acos(max(-1.0, min(1.0, c))))


def finger_bend_deg(points: np.ndarray, joints: tuple[int, int, int, int]) -> float:
    """Sum of the angles between a finger's consecutive bones, in degrees."""
    a, b, c, d = (points[j] for j in joints)
    return _angle_deg(b - a, c - b) + _angle_deg(c - b, d - c)


def palm_size(points: np.ndarray) -> float:
    """Mean length of the palm's bones (``PALM_SEGMENTS``), in the points' units."""
    return float(np.mean([np.linalg.norm(points[i] - points[j]) for i, j in PALM_SEGMENTS]))


def _ramp(value: float, full: float, zero: float) -> float:
    """1 at or below ``full``, 0 at or above ``zero``, linear between."""
    if value <= full:
        return 1.0
    if value >= zero:
        return 0.0
    return (zero - value) / (zero - full)


def finger_extension(points: np.ndarray, rules: RuleConfig) -> dict[str, float]:
    """Extension in [0, 1] of each finger, thumb first."""
    p = np.asarray(points, dtype=np.float64)
    wrist = p[0]
    out: dict[str, float] = {}
    size = palm_size(p)
    reach = float(np.linalg.norm(p[4] - p[17])) / size if size > 0 else 0.0
    out["thumb"] = _ramp(-reach, -rules.thumb_reach - THUMB_RAMP, -rules.thumb_reach + THUMB_RAMP)
    for name, joints in FINGERS.items():
        e = _ramp(finger_bend_deg(p, joints), rules.straight_deg, rules.curled_deg)
        _mcp, pip, _dip, tip = (p[j] for j in joints)
        if np.linalg.norm(tip - wrist) < np.linalg.norm(pip - wrist):
            e = 0.0
        out[name] = e
    return out


def index_angle_deg(points: np.ndarray) -> float:
    """Direction of the index finger (base to tip) in the picture, degrees clockwise from up."""
    d = points[8, :2] - points[5, :2]
    return math.degrees(math.atan2(float(d[0]), float(-d[1])))


def hand_angle_deg(points: np.ndarray) -> float:
    """Direction of the hand (wrist to the middle finger's base), degrees clockwise from the picture's up."""
    d = points[9, :2] - points[0, :2]
    return math.degrees(math.atan2(float(d[0]), float(-d[1])))


def _off(angle: float, target: float) -> float:
    return abs(((angle - target) + 180.0) % 360.0 - 180.0)


class ShapeReader(Protocol):
    def read(self, points: np.ndarray) -> ShapeReading: ...


def read_hand(points: np.ndarray, rules: RuleConfig, shapes: ShapeReader | None = None) -> HandReading:
    """Name the gesture of one hand from its 21 points (frame pixels, with the model's z); with a
    shape classifier, as ``rules.decision`` says (see the module docstring)."""
    reading = _read_by_rules(points, rules)
    if shapes is None or rules.decision == "rules":
        return reading
    shape = shapes.read(points)
    scores = dict(reading.scores)
    if rules.decision == "classifier":
        # the classifier names the shape; the rules' direction checks (go sideways, the others
        # upright) still apply: a rule score of 0 here is the direction's veto
        for gesture in scores:
            agrees = (
                SHAPE_OF_GESTURE[gesture] == shape.shape and shape.probability >= rules.min_shape_probability
            )
            vetoed = _direction_veto(points, rules, gesture)
            scores[gesture] = round(shape.probability, 4) if agrees and not vetoed else 0.0
    else:
        # the rules name the gesture; it stands if the classifier gives its shape enough probability
        for gesture in scores:
            p = shape.probabilities.get(SHAPE_OF_GESTURE[gesture], 0.0)
            scores[gesture] = min(scores[gesture], p) if p >= rules.min_shape_probability else 0.0
    best = max(scores, key=lambda g: scores[g])
    score = scores[best]
    threshold = rules.min_gesture_score if rules.decision == "both" else rules.min_shape_probability
    gesture = best if score >= threshold and score > 0 else "none"
    return HandReading(
        gesture, round(score, 4), reading.extension, reading.index_angle_deg, scores, shape.shape
    )


def _direction_veto(points: np.ndarray, rules: RuleConfig, gesture: str) -> bool:
    """Whether the hand's direction rules ``gesture`` out (go: not sideways; the others: not upright)."""
    p = np.asarray(points, dtype=np.float64)
    hand = hand_angle_deg(p)
    if gesture == "go":
        side = 90.0 if rules.go_points_to == "picture_right" else -90.0
        return (
            _off(index_angle_deg(p), side) > rules.go_max_tilt_deg or _off(hand, side) > rules.go_max_tilt_deg
        )
    return _off(hand, 0.0) > rules.max_hand_tilt_deg


def _read_by_rules(points: np.ndarray, rules: RuleConfig) -> HandReading:
    ext = finger_extension(points, rules)
    angle = index_angle_deg(np.asarray(points, dtype=np.float64))
    scores: dict[str, float] = {}
    for gesture, pattern in PATTERNS.items():
        agree = []
        for finger, want in zip(FINGER_ORDER, pattern):
            if want is None:
                continue
            e = ext[finger]
            agree.append(e if want else 1.0 - e)
        scores[gesture] = min(agree)
    # go needs the index (and the hand) sideways, towards the configured side; a raised index is not go
    side = 90.0 if rules.go_points_to == "picture_right" else -90.0
    hand = hand_angle_deg(np.asarray(points, dtype=np.float64))
    if _off(angle, side) > rules.go_max_tilt_deg or _off(hand, side) > rules.go_max_tilt_deg:
        scores["go"] = 0.0
    if _off(hand, 0.0) > rules.max_hand_tilt_deg:
        for upright in ("fist", "palm", "v_shape", "little_finger"):
            scores[upright] = 0.0
    best = max(scores, key=lambda g: scores[g])
    score = scores[best]
    gesture = best if score >= rules.min_gesture_score else "none"
    return HandReading(gesture, round(score, 4), ext, round(angle, 1), scores)


def pixels_per_metre(points: np.ndarray, world: np.ndarray, hand_height_m: float) -> float:
    """Scale at the hand: the palm's 3D size in pixels over its size in metres (``world`` scaled from
    the model's average hand to ``hand_height_m``)."""
    metres = palm_size(np.asarray(world, dtype=np.float64)) * (hand_height_m / WORLD_HAND_HEIGHT_M)
    if metres <= 0:
        return 0.0
    return palm_size(np.asarray(points, dtype=np.float64)) / metres


def distance_from_landmarks_m(
    points: np.ndarray, world: np.ndarray, focal_px: float, hand_height_m: float
) -> float:
    """The hand's distance from the camera, in metres (``inf`` when the palm has no size)."""
    scale = pixels_per_metre(points, world, hand_height_m)
    if scale <= 0:
        return math.inf
    return focal_px / scale
