"""The landmark recognizer: find a hand, track it, read its gesture.

Owns: the per-frame flow of the landmark backend (search views or the tracked region, the landmark
model on each candidate, the choice among hands, the ``Detection``), and the one tracked region it
remembers between frames. Must not: know about the drone or the frame queue; one instance is used
by one worker at a time.

Theory of operation
-------------------
- Tracking: when the last frame gave a hand, this frame runs only the landmark model on the region
  predicted from the last landmarks (``region_from_landmarks``). If the hand's presence stays at
  least ``track_presence`` the hand is kept; otherwise the tracker is dropped and the search resumes
  on the same frame.
- Search: one view of the search schedule per frame (``search``), the palm detector on it, the
  landmark model on the best ``max_hands`` palms (regions from ``region_from_palm``), then once more
  on the region from those landmarks (the refinement MediaPipe's graph gets from the next frame).
  A hand counts when its presence reaches ``presence`` and it is not a face (``face_veto``: a small
  face on its neck reads as an open hand to both models).
- Re-acquiring: an operator drops the hand between gestures and raises it where it was, so for
  ``REACQUIRE_FRAMES`` search steps after a hand is lost every other step looks at a square view
  around the lost hand's region instead of the next view of the schedule, and after that every
  ``REACQUIRE_LATER_EVERY``-th step a wider one there (the coarsest tile: the operator stands where
  the hand was, and the next gesture may be the other hand's), until a hand is found.
- ``recognize_full`` (still images): no memory; the levels of the search coarse to fine, stopping at
  the first level that yields a hand.
- The answer: among the frame's hands, the best gesture score that is one of the five (and allowed
  for that hand by ``vision.landmarks.hands``), else ``None``. Score = gesture score x presence.
"""

from __future__ import annotations

import math
from pathlib import Path

import cv2
import numpy as np

from gesture_daemon.config import ConfigError, ConfigProblem, VisionConfig
from gesture_daemon.vision.detection import Detection, bearing_deg
from gesture_daemon.vision.distance import focal_for_frame
from gesture_daemon.vision.landmarks.classifier import DEFAULT_WEIGHTS, ShapeClassifier
from gesture_daemon.vision.landmarks.face_veto import FaceVeto
from gesture_daemon.vision.landmarks.gestures import RuleConfig, distance_from_landmarks_m, read_hand
from gesture_daemon.vision.landmarks.hand import HandLandmarks, LandmarkModel
from gesture_daemon.vision.landmarks.models import default_models_dir, model_path
from gesture_daemon.vision.landmarks.palm import Palm, PalmDetector, View
from gesture_daemon.vision.landmarks.region import Region, region_from_landmarks, region_from_palm
from gesture_daemon.vision.landmarks.runtime import TfliteModel
from gesture_daemon.vision.landmarks.search import SearchCursor, schedule, search_levels

MIN_REGION_PX = 12.0
"""A region smaller than this is not a hand worth the landmark model."""

REACQUIRE_FRAMES = 45
"""After a hand is lost, this many search steps look again where it was, every other step."""

REACQUIRE_LATER_EVERY = 4
"""After those, every this many search steps look around where it was (until a hand is found)."""

REACQUIRE_SCALE = 2.0
"""The re-acquire view is this many times the lost hand's region, square (at least a 0.4 tile)."""

HD_ROWS = 720
"""Frames this tall or taller (the 720p stream) are searched with ``search_tiles_hd``."""


def models_folder(config: VisionConfig, base_dir: Path | None = None) -> Path:
    """The configured models folder (relative to ``base_dir``), or the default cache."""
    raw = config.landmarks.models_dir
    if not raw:
        return default_models_dir()
    folder = Path(raw).expanduser()
    if not folder.is_absolute() and base_dir is not None:
        folder = base_dir / folder
    return folder


def rule_config(config: VisionConfig) -> RuleConfig:
    """The gesture rules' thresholds from ``vision.landmarks``."""
    lm = config.landmarks
    return RuleConfig(
        straight_deg=lm.straight_deg,
        curled_deg=lm.curled_deg,
        thumb_reach=lm.thumb_reach,
        min_gesture_score=lm.min_gesture_score,
        go_max_tilt_deg=lm.go_max_tilt_deg,
        max_hand_tilt_deg=lm.max_hand_tilt_deg,
        go_points_to=lm.go_points_to,
        decision=lm.decision,
        min_shape_probability=lm.min_shape_probability,
    )


def shape_classifier(config: VisionConfig, base_dir: Path | None = None) -> ShapeClassifier | None:
    """The configured shape classifier (``None`` when the rules decide alone)."""
    lm = config.landmarks
    if lm.decision == "rules":
        return None
    path = Path(lm.shape_classifier).expanduser() if lm.shape_classifier else DEFAULT_WEIGHTS
    if not path.is_absolute() and base_dir is not None and lm.shape_classifier:
        path = base_dir / path
    try:
        return ShapeClassifier.load(path)
    except ValueError as err:
        problem = ConfigProblem(
            "vision.landmarks.shape_classifier", repr(str(path)), f"a readable weights file ({err})"
        )
        raise ConfigError("config", [problem]) from None


class LandmarkRecognizer:
    """The default backend (``vision.backend: landmarks``)."""

    backend = "landmarks"

    def __init__(self, config: VisionConfig, base_dir: Path | None = None) -> None:
        self.config = config
        lm = config.landmarks
        folder = models_folder(config, base_dir)
        palm_file = model_path(f"palm_detection_{lm.palm_model}.tflite", folder)
        hand_file = model_path(f"hand_landmark_{lm.landmark_model}.tflite", folder)
        self.palms = PalmDetector(TfliteModel(palm_file, lm.threads), lm.palm_score)
        self.hands = LandmarkModel(TfliteModel(hand_file, lm.threads))
        if lm.tracking_model == lm.landmark_model:
            self.tracker = self.hands
        else:
            track_file = model_path(f"hand_landmark_{lm.tracking_model}.tflite", folder)
            self.tracker = LandmarkModel(TfliteModel(track_file, lm.threads))
        self.rules = rule_config(config)
        self.faces = FaceVeto() if lm.face_veto else None
        self.shapes = shape_classifier(config, base_dir)
        self._tracked: Region | None = None
        self._lost: Region | None = None
        self._lost_steps = 0
        self._schedule: list[View] = []
        self._levels: list[list[View]] = []
        self._tiles: list[float] = lm.search_tiles
        self._size: tuple[int, int] = (0, 0)
        self.last_hands: list[HandLandmarks] = []
        self.last_view: View | None = None

    @property
    def tracking(self) -> bool:
        """Whether a hand is being tracked."""
        return self._tracked is not None

    def reset(self) -> None:
        """Forget the tracked hand (and where it was)."""
        self._tracked = None
        self._lost = None

    # ------------------------------------------------------------------------ frames

    def _prepare(self, frame: np.ndarray) -> np.ndarray:
        if frame.ndim != 3 or frame.shape[2] != 3:
            raise ValueError(f"expected a BGR frame, got shape {frame.shape}")
        h, w = frame.shape[:2]
        if (w, h) != self._size:
            self._size = (w, h)
            lm = self.config.landmarks
            self._tiles = lm.search_tiles_hd if h >= HD_ROWS else lm.search_tiles
            self._levels = search_levels(w, h, self._tiles, lm.tile_overlap)
            self._schedule = schedule(self._levels)
            self._tracked = self._lost = None
        return cv2.cvtColor(frame, cv2.COLOR_BGR2RGB)

    def _hands_from_palms(self, rgb: np.ndarray, palms: list[Palm]) -> list[HandLandmarks]:
        out = []
        for p in palms[: self.config.landmarks.max_hands]:
            region = region_from_palm(p.cx, p.cy, p.w, p.h, p.keypoints)
            if region.size < MIN_REGION_PX:
                continue
            first = self.hands.run(rgb, region)
            if first.presence < self.config.landmarks.presence:
                continue
            refined = self.hands.run(rgb, region_from_landmarks(first.points))
            hand = refined if refined.presence >= first.presence else first
            if self.faces is not None and self.faces.vetoes(_gray(rgb), _box(hand.points)):
                continue
            out.append(hand)
        return _distinct(out)

    def _search(self, rgb: np.ndarray, views: list[View]) -> list[HandLandmarks]:
        palms = self.palms.detect(rgb, views)
        return self._hands_from_palms(rgb, palms)

    def recognize(self, frame: np.ndarray) -> Detection | None:
        """The video path: track the last hand, else take one step of the search."""
        rgb = self._prepare(frame)
        hands: list[HandLandmarks] = []
        if self._tracked is not None:
            hand = self.tracker.run(rgb, self._tracked)
            if hand.presence >= self.config.landmarks.track_presence:
                hands = [hand]
            else:
                self._lost, self._lost_steps = self._tracked, 0
                self._tracked = None
        if not hands:
            view = self._next_view(frame.shape[1], frame.shape[0])
            self.last_view = view
            hands = self._search(rgb, [view])
        self.last_hands = hands
        detection, chosen = self._decide(hands, frame.shape[1], frame.shape[0])
        if chosen is not None:
            self._tracked, self._lost = region_from_landmarks(chosen.points), None
        elif hands:
            self._tracked, self._lost = region_from_landmarks(hands[0].points), None
        return detection

    def _next_view(self, width: int, height: int) -> View:
        """The re-acquire view every other step shortly after a loss, then every
        ``REACQUIRE_LATER_EVERY`` steps a wider one (the coarsest tile, centred there: the next
        gesture may be the other hand), else the schedule's next."""
        if self._lost is not None:
            self._lost_steps += 1
            if self._lost_steps <= REACQUIRE_FRAMES:
                if self._lost_steps % 2 == 1:
                    return reacquire_view(self._lost, width, height, self._tiles)
            elif self._lost_steps % REACQUIRE_LATER_EVERY == 1:
                return reacquire_view(self._lost, width, height, self._tiles, wide=True)
        return self._schedule[SearchCursor.next_index() % len(self._schedule)]

    def recognize_full(self, frame: np.ndarray) -> Detection | None:
        """A still image: every level of the search until one finds a hand; no tracking."""
        rgb = self._prepare(frame)
        hands: list[HandLandmarks] = []
        for level in self._levels:
            hands = self._search(rgb, level)
            if hands:
                break
        self.last_hands = hands
        detection, _chosen = self._decide(hands, frame.shape[1], frame.shape[0])
        return detection

    # ------------------------------------------------------------------------ the answer

    def _decide(
        self, hands: list[HandLandmarks], width: int, height: int
    ) -> tuple[Detection | None, HandLandmarks | None]:
        best: tuple[float, Detection, HandLandmarks] | None = None
        mirrored = self.config.landmarks.mirrored
        allowed = self.config.landmarks.hands
        for hand in hands:
            reading = read_hand(hand.points, self.rules, self.shapes)
            if reading.gesture == "none":
                continue
            person = hand.person_hand(mirrored)
            if allowed.get(reading.gesture, "any") not in ("any", person):
                continue
            score = reading.score * hand.presence
            if best is None or score > best[0]:
                best = (score, self._detection(hand, reading.gesture, score, person, width, height), hand)
        if best is None:
            return None, None
        return best[1], best[2]

    def _detection(
        self, hand: HandLandmarks, gesture: str, score: float, person: str, width: int, height: int
    ) -> Detection:
        pts = hand.points
        x0, y0 = float(pts[:, 0].min()), float(pts[:, 1].min())
        x1, y1 = float(pts[:, 0].max()), float(pts[:, 1].max())
        box = (round(x0), round(y0), max(1, round(x1 - x0)), max(1, round(y1 - y0)))
        camera = self.config.camera
        focal = focal_for_frame(camera, width, height)
        distance = distance_from_landmarks_m(pts, hand.world, focal, camera.hand_height_m)
        bearing = bearing_deg(float(pts[0, 0]), camera, width, height)
        return Detection(
            gesture=gesture,
            box=box,
            score=round(score, 4),
            distance_m=distance if math.isfinite(distance) else math.inf,
            neighbors=0,
            bearing_deg=round(bearing, 2),
            landmarks=tuple((round(float(x), 1), round(float(y), 1), round(float(z), 1)) for x, y, z in pts),
            handedness=person,
            presence=round(hand.presence, 4),
            backend="landmarks",
        )


def _gray(rgb: np.ndarray) -> np.ndarray:
    return np.asarray(cv2.cvtColor(rgb, cv2.COLOR_RGB2GRAY))


def _box(points: np.ndarray) -> tuple[float, float, float, float]:
    x0, y0 = float(points[:, 0].min()), float(points[:, 1].min())
    return x0, y0, float(points[:, 0].max()) - x0, float(points[:, 1].max()) - y0


def reacquire_view(lost: Region, width: int, height: int, tiles: list[float], wide: bool = False) -> View:
    """A square view centred on a lost hand's region, ``REACQUIRE_SCALE`` times its size but at least
    the finest search tile (``wide``: the coarsest), inside the frame."""
    tile = (max(tiles) if wide else min(tiles)) if tiles else 0.4
    side = round(max(lost.size * REACQUIRE_SCALE, tile * height))
    side = max(16, min(side, width, height))
    x = round(min(max(lost.cx - side / 2, 0), width - side))
    y = round(min(max(lost.cy - side / 2, 0), height - side))
    return (x, y, side, side)


def _distinct(hands: list[HandLandmarks]) -> list[HandLandmarks]:
    """Drop a hand whose wrist and middle base lie on another, more present one's (one hand found twice)."""
    out: list[HandLandmarks] = []
    for h in sorted(hands, key=lambda h: h.presence, reverse=True):
        size = max(1.0, float(np.ptp(h.points[:, 1])))
        if any(
            float(np.linalg.norm(h.points[[0, 9], :2] - o.points[[0, 9], :2], axis=1).max()) < 0.25 * size
            for o in out
        ):
            continue
        out.append(h)
    return out
