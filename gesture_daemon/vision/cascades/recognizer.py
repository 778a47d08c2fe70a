"""The five-gesture recognizer: one frame in, at most one gesture out.

Owns: loading the five cascades (stock ``cv2.CascadeClassifier``) and the verifier, scanning a
frame with them, grouping raw windows into detections, the per-gesture score, resolving frames
where several cascades fire, the tracking window around the last detection, and the distance of the winner.
Must not: know about the drone, the debouncer or the frame queue; it keeps no state except the
last detection (for the tracking window) and is used by one worker at a time.

Theory of operation
-------------------
1. The frame is converted to grey once; every cascade scans that one image.
2. Each cascade runs ``detectMultiScale3(..., minNeighbors=0, outputRejectLevels=True)``, which
   returns every window that passed all stages with its last-stage sum (its "level weight").
   The raw windows are grouped here with OpenCV's own rule (``groupRectangles`` with eps 0.2:
   similar boxes clustered transitively, averaged and rounded, a cluster kept when it has more than ``min_neighbors``
   members, small clusters inside bigger ones dropped), so each group keeps both its member count
   and its best level weight, which OpenCV's grouped outputs never give together.
3. Scores are made comparable across cascades without fitted constants: the level weight is
   turned into a margin over the last stage's threshold, divided by the largest margin that stage
   can produce (from its leaf values), so 0 = barely passed and 1 = the strongest possible window;
   the member count enters as ``n / (n + 4)``. ``score = 0.5 * margin + 0.5 * support``, in [0, 1].
4. Resolution, with the verifier (``vision.cascades.verifier``, the default): the frame's best candidates
   (up to ``MAX_VERIFIED``, by score) go to ``vision.cascades.verifier.Verifier``, which names each window's
   gesture (whichever cascade proposed it) and how much it beats ``none``; the best margin of at
   least ``verifier_margin`` wins, and the detection's score is that margin mapped into (0, 1).
   Without the verifier: candidates below their gesture's ``score_thresholds`` are dropped; the
   highest score wins (ties: more members, then the bigger box).
5. Speed: the recognizer builds the image pyramid itself, once per frame, and every cascade scans
   each level at its native window only (OpenCV would build five pyramids). Levels are
   ``scale_factor`` apart for boxes below ``near_box_px`` and ``near_scale_factor`` apart above
   (a near hand is large, so a coarser step loses little). With ``tracking`` on, the next frame is
   searched first around the last detection at nearby scales only. Otherwise the levels are dealt
   into ``search_slices`` parts of equal cost and consecutive frames take turns, which bounds one
   frame's cost; ``recognize_full`` scans every level at once (used by the evaluator).
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from gesture_daemon.config import GESTURES, VisionConfig
from gesture_daemon.errors import UserInputError
from gesture_daemon.logs import get_logger
from gesture_daemon.vision.cascades.verifier import Verifier, VerifierLoadError
from gesture_daemon.vision.detection import Box, Detection, bearing_deg
from gesture_daemon.vision.distance import estimate_distance_m

GROUP_EPS = 0.2
"""OpenCV's ``detectMultiScale`` grouping tolerance."""

SUPPORT_HALF = 4.0
"""Member count at which the support term of the score is one half."""

TRACK_REFRESH_FRAMES = 8
"""While tracking, every this many frames one slice of the whole frame is swept as well."""

MAX_VERIFIED = 48
"""At most this many of a frame's candidates (the best by cascade score) go to the verifier."""


class CascadeLoadError(UserInputError):
    """A cascade file that is missing or that OpenCV cannot load."""


@dataclass(frozen=True)
class Candidate:
    """One grouped detection of one cascade, before resolution."""

    gesture: str
    box: Box
    level_weight: float
    neighbors: int
    score: float


@dataclass(frozen=True)
class CascadeInfo:
    """What the score needs to know about a cascade file."""

    window: tuple[int, int]
    stages: int
    weak_classifiers: int
    last_threshold: float
    last_max_sum: float


def read_cascade_info(path: Path) -> CascadeInfo:
    """Window size, stage count and the last stage's threshold and largest possible sum."""
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as err:
        raise CascadeLoadError(f"{path}: not a readable cascade XML ({err})") from None
    cascade = root.find("./*")
    if cascade is None:
        raise CascadeLoadError(f"{path}: empty XML")
    width = cascade.findtext("width")
    height = cascade.findtext("height")
    stages = cascade.findall("./stages/_")
    if width is None or height is None or not stages:
        raise CascadeLoadError(f"{path}: not a new-format cascade (width, height and stages needed)")
    weak = 0
    for stage in stages:
        weak += len(stage.findall("./weakClassifiers/_"))
    last = stages[-1]
    max_sum = 0.0
    for tree in last.findall("./weakClassifiers/_"):
        leaves = (tree.findtext("leafValues") or "").split()
        if leaves:
            max_sum += max(float(v) for v in leaves)
    try:
        threshold = float(last.findtext("stageThreshold") or "nan")
        window = (int(width), int(height))
    except ValueError:
        raise CascadeLoadError(f"{path}: malformed numbers in the cascade") from None
    if not math.isfinite(threshold):
        raise CascadeLoadError(f"{path}: last stage has no threshold")
    return CascadeInfo(window, len(stages), weak, threshold, max_sum)


@dataclass
class _Cascade:
    gesture: str
    classifier: cv2.CascadeClassifier
    info: CascadeInfo


PROJECT_ROOT = Path(__file__).resolve().parents[3]
"""The source checkout, whose ``cascades/`` holds the shipped cascades."""


def cascades_folder(config: VisionConfig, base_dir: Path | None = None) -> Path:
    """Where the cascades are: absolute as configured, else the first of ``base_dir`` (the config
    file's folder), the working directory and the project root that has the folder."""
    folder = config.cascades_dir
    if folder.is_absolute():
        return folder
    roots = [r for r in (base_dir, Path.cwd(), PROJECT_ROOT) if r is not None]
    for root in roots:
        if (root / folder).is_dir():
            return root / folder
    return roots[0] / folder


def load_cascades(config: VisionConfig, base_dir: Path | None = None) -> list[_Cascade]:
    """Load the configured cascades, in ``GESTURES`` order; a missing or broken one is a user error."""
    folder = cascades_folder(config, base_dir)
    out = []
    for gesture in GESTURES:
        name = config.cascades.get(gesture)
        if not name:
            continue
        path = folder / name
        if not path.is_file():
            raise CascadeLoadError(f"cascade for {gesture} not found: {path}")
        info = read_cascade_info(path)
        classifier = cv2.CascadeClassifier()
        try:
            loaded = classifier.load(str(path)) and not classifier.empty()
        except cv2.error:
            loaded = False
        if not loaded:
            raise CascadeLoadError(f"{path}: OpenCV could not load this cascade")
        out.append(_Cascade(gesture, classifier, info))
    if not out:
        raise CascadeLoadError("no cascades configured (vision.cascades is empty)")
    return out


def iou(a: Box, b: Box) -> float:
    """Intersection over union of two (x, y, w, h) boxes."""
    ax, ay, aw, ah = a
    bx, by, bw, bh = b
    ix = max(0, min(ax + aw, bx + bw) - max(ax, bx))
    iy = max(0, min(ay + ah, by + bh) - max(ay, by))
    inter = ix * iy
    union = aw * ah + bw * bh - inter
    return inter / union if union > 0 else 0.0


def group_windows(
    rects: np.ndarray, weights: np.ndarray, min_neighbors: int, eps: float = GROUP_EPS
) -> list[tuple[Box, int, float]]:
    """OpenCV's ``groupRectangles`` rule, keeping (box, members, best weight) per kept cluster.

    ``rects`` is an (N, 4) array of raw windows, ``weights`` their last-stage sums. With
    ``min_neighbors`` 0 every raw window is its own detection.
    """
    n = len(rects)
    if n == 0:
        return []
    r = np.asarray(rects, dtype=np.int64).reshape(-1, 4)
    w = np.asarray(weights, dtype=np.float64).reshape(-1)
    if min_neighbors <= 0:
        return [((int(a), int(b), int(c), int(d)), 1, float(s)) for (a, b, c, d), s in zip(r, w)]
    x, y, ww, hh = r[:, 0], r[:, 1], r[:, 2], r[:, 3]
    delta = eps * (np.minimum.outer(ww, ww) + np.minimum.outer(hh, hh)) * 0.5
    similar = (
        (np.abs(x[:, None] - x[None, :]) <= delta)
        & (np.abs(y[:, None] - y[None, :]) <= delta)
        & (np.abs((x + ww)[:, None] - (x + ww)[None, :]) <= delta)
        & (np.abs((y + hh)[:, None] - (y + hh)[None, :]) <= delta)
    )
    parent = list(range(n))

    def find(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    ii, jj = np.nonzero(np.triu(similar, 1))
    for i, j in zip(ii.tolist(), jj.tolist()):
        ri, rj = find(i), find(j)
        if ri != rj:
            parent[rj] = ri
    labels = np.array([find(i) for i in range(n)])
    clusters = []
    for lab in np.unique(labels):
        members = labels == lab
        count = int(members.sum())
        if count <= min_neighbors:
            continue
        mean = np.rint(r[members].sum(axis=0) * (1.0 / count))  # OpenCV's saturate_cast rounds
        box = (int(mean[0]), int(mean[1]), int(mean[2]), int(mean[3]))
        clusters.append((box, count, float(w[members].max())))
    kept = []
    for i, (bi, ni, si) in enumerate(clusters):
        inside = False
        for j, (bj, nj, _) in enumerate(clusters):
            if i == j:
                continue
            dx, dy = int(bj[2] * eps), int(bj[3] * eps)
            if (
                bi[0] >= bj[0] - dx
                and bi[1] >= bj[1] - dy
                and bi[0] + bi[2] <= bj[0] + bj[2] + dx
                and bi[1] + bi[3] <= bj[1] + bj[3] + dy
                and (nj > max(3, ni) or ni < 3)
            ):
                inside = True
                break
        if not inside:
            kept.append((bi, ni, si))
    return kept


def candidate_score(level_weight: float, neighbors: int, info: CascadeInfo) -> float:
    """The comparable score in [0, 1] of a grouped detection (see the module docstring)."""
    span = info.last_max_sum - info.last_threshold
    margin = (level_weight - info.last_threshold) / span if span > 0 else 0.0
    margin = min(1.0, max(0.0, margin))
    support = neighbors / (neighbors + SUPPORT_HALF) if neighbors > 0 else 0.0
    return 0.5 * margin + 0.5 * support


def resolve(
    candidates: Iterable[Candidate], thresholds: Mapping[str, float] | None = None
) -> Candidate | None:
    """Pick at most one candidate: best score over its gesture's threshold (see step 4 above)."""
    thresholds = thresholds or {}
    eligible = [c for c in candidates if c.score >= thresholds.get(c.gesture, 0.0)]
    if not eligible:
        return None
    return max(eligible, key=lambda c: (c.score, c.neighbors, c.box[2] * c.box[3]))


def margin_score(margin: float) -> float:
    """A verifier margin as a score in (0, 1): 0.5 where the gesture and ``none`` tie."""
    return 1.0 / (1.0 + math.exp(-2.0 * margin))


def pyramid_factors(
    window_px: int, lo_px: int, hi_px: int, step: float, near_px: int = 0, near_step: float = 0.0
) -> list[float]:
    """Scale factors of the levels to scan for boxes of ``lo_px``..``hi_px``: ``step`` apart below
    ``near_px`` and ``near_step`` apart from there on (0 = one step everywhere)."""
    out = []
    f = max(1.0, lo_px / window_px)
    while window_px * f <= hi_px + 1e-9:
        out.append(f)
        near = near_px > 0 and near_step > 1.0 and window_px * f >= near_px
        f *= near_step if near else step
    return out


def split_levels(factors: Sequence[float], parts: int) -> list[list[float]]:
    """Cut the levels into ``parts`` runs of neighbouring scales of about equal cost (a level costs
    about 1 / f^2). Runs stay contiguous so a hand's neighbouring scales, whose windows group into
    one detection, are scanned in the same frame."""
    ordered = sorted(factors)
    parts = max(1, min(parts, len(ordered)))
    cost = [1.0 / (f * f) for f in ordered]
    total = sum(cost)
    slices: list[list[float]] = [[]]
    acc = 0.0
    for f, c in zip(ordered, cost):
        if slices[-1] and acc >= total * len(slices) / parts and len(slices) < parts:
            slices.append([])
        slices[-1].append(f)
        acc += c
    return slices


class Recognizer:
    """Five cascades over a frame, resolved to at most one ``Detection``."""

    def __init__(self, config: VisionConfig, base_dir: Path | None = None) -> None:
        self.config = config
        self._log = get_logger("vision")
        if config.opencv_threads > 0:
            cv2.setNumThreads(config.opencv_threads)
        self._cascades = load_cascades(config, base_dir)
        self.verifier: Verifier | None = None
        if config.verifier:
            path = cascades_folder(config, base_dir) / config.verifier_file
            try:
                self.verifier = Verifier(path)
            except VerifierLoadError as err:
                raise CascadeLoadError(
                    f"vision.verifier_file: {err} (or set vision.verifier: false)"
                ) from None
        windows = {c.info.window for c in self._cascades}
        self._window = max(windows, key=lambda wh: wh[0] * wh[1])
        self._last: Detection | None = None
        self._slice = 0
        self._tracked_frames = 0
        self.track_hits = 0
        self.full_searches = 0

    @property
    def gestures(self) -> tuple[str, ...]:
        """The gestures this recognizer can report."""
        return tuple(c.gesture for c in self._cascades)

    @property
    def cascade_infos(self) -> dict[str, CascadeInfo]:
        """Per gesture: window, stages, weak classifiers, last-stage threshold."""
        return {c.gesture: c.info for c in self._cascades}

    @property
    def tracking(self) -> bool:
        """Whether the next frame searches around a last detection (``vision.tracking``)."""
        return self.config.tracking and self._last is not None

    def reset(self) -> None:
        """Forget the last detection and start the next sweep from its first slice."""
        self._last = None
        self._slice = 0
        self._tracked_frames = 0

    # -- scanning -----------------------------------------------------------------------------

    def _size_range(self, width: int, height: int) -> tuple[int, int]:
        lo = max(self.config.min_size_px, self._window[1])
        hi = self.config.max_size_px or min(width, height)
        return lo, min(hi, width, height)

    def full_factors(self, width: int, height: int) -> list[float]:
        """The pyramid of a whole-frame search (distance bands: coarser steps for near hands)."""
        lo, hi = self._size_range(width, height)
        cfg = self.config
        return pyramid_factors(
            self._window[1], lo, hi, cfg.scale_factor, cfg.near_box_px, cfg.near_scale_factor
        )

    def _scan_levels(
        self, grey: np.ndarray, factors: Iterable[float], offset: tuple[int, int] = (0, 0)
    ) -> list[Candidate]:
        """Scan every cascade over the given pyramid levels of ``grey``; each level is resized once
        and shared by all cascades, each of which scans it at its own window size only."""
        h, w = grey.shape[:2]
        rects: dict[str, list[np.ndarray]] = {c.gesture: [] for c in self._cascades}
        weights: dict[str, list[np.ndarray]] = {c.gesture: [] for c in self._cascades}
        for f in factors:
            # OpenCV steps 2 px at factors below 2 and 1 px from 2 on; to keep that density, a
            # level at f >= 2 is handed over at twice its size and scanned at factor 2.
            k = 2.0 if f >= 2.0 else 1.0
            size = (round(w * k / f), round(h * k / f))
            level = grey if f == 1.0 else cv2.resize(grey, size, interpolation=cv2.INTER_LINEAR)
            for c in self._cascades:
                ww, wh = c.info.window
                win = (round(ww * k), round(wh * k))
                if size[0] <= win[0] or size[1] <= win[1]:
                    continue
                found, _levels, lw = c.classifier.detectMultiScale3(
                    level,
                    scaleFactor=2.0,
                    minNeighbors=0,
                    minSize=win,
                    maxSize=win,
                    outputRejectLevels=True,
                )
                if len(found):
                    r = np.asarray(found, dtype=np.float64).reshape(-1, 4) * (f / k)
                    rects[c.gesture].append(np.rint(r).astype(np.int64))
                    weights[c.gesture].append(np.asarray(lw, dtype=np.float64).reshape(-1))
        return self._group(rects, weights, offset)

    def _group(
        self,
        rects: Mapping[str, list[np.ndarray]],
        weights: Mapping[str, list[np.ndarray]],
        offset: tuple[int, int],
    ) -> list[Candidate]:
        out: list[Candidate] = []
        for c in self._cascades:
            if not rects[c.gesture]:
                continue
            groups = group_windows(
                np.vstack(rects[c.gesture]), np.concatenate(weights[c.gesture]), self.config.min_neighbors
            )
            for (x, y, bw, bh), n, lw in groups:
                box = (x + offset[0], y + offset[1], bw, bh)
                out.append(Candidate(c.gesture, box, lw, n, candidate_score(lw, n, c.info)))
        return out

    def candidates(self, frame: np.ndarray) -> list[Candidate]:
        """Every grouped detection of every cascade over the whole frame (no tracking, no thresholds)."""
        grey = prepare_frame(frame, self.config.contrast_stretch)
        h, w = grey.shape[:2]
        return self._scan_levels(grey, self.full_factors(w, h))

    def recognize_full(self, frame: np.ndarray) -> Detection | None:
        """The whole frame in one go (all levels), without tracking: the evaluator's view."""
        grey = prepare_frame(frame, self.config.contrast_stretch)
        h, w = grey.shape[:2]
        winner = self.decide(grey, self._scan_levels(grey, self.full_factors(w, h)))
        return None if winner is None else self._detection(winner, w, h)

    def recognize(self, frame: np.ndarray) -> Detection | None:
        """The frame's gesture, or None.

        With ``tracking``, a window around the last detection is searched first. Otherwise (or
        when that finds nothing) the frame is searched over one slice of the pyramid: the levels
        are dealt into ``search_slices`` parts of equal cost and consecutive frames take turns,
        so one frame's cost stays bounded and a full sweep takes ``search_slices`` frames.
        """
        grey = prepare_frame(frame, self.config.contrast_stretch)
        h, w = grey.shape[:2]
        winner: Candidate | None = None
        tracked: list[Candidate] = []
        if self.config.tracking and self._last is not None:
            tracked = self._track(grey, self._last.box)
            winner = self.decide(grey, tracked)
            if winner is not None:
                self.track_hits += 1
                self._tracked_frames += 1
        refresh = winner is not None and self._tracked_frames % TRACK_REFRESH_FRAMES == 0
        if winner is None or refresh:
            # Nothing tracked: sweep the next slice. While tracking, every TRACK_REFRESH_FRAMES-th
            # frame also sweeps one, so a better candidate elsewhere can take over.
            self.full_searches += 1
            slices = split_levels(self.full_factors(w, h), self.config.search_slices)
            part = slices[self._slice % len(slices)]
            self._slice = (self._slice + 1) % len(slices)
            # the tracked candidates were decided above: decide the slice alone, keep the better
            swept = self.decide(grey, self._scan_levels(grey, part))
            if swept is not None and (winner is None or swept.score > winner.score):
                winner = swept
        if winner is None:
            self._tracked_frames = 0
        detection = None if winner is None else self._detection(winner, w, h)
        self._last = detection
        return detection

    def recognize_naive(self, frame: np.ndarray) -> Detection | None:
        """The baseline: each cascade's own ``detectMultiScale3`` over the whole frame at
        ``scale_factor`` (OpenCV builds five pyramids), no bands, no tracking, no slices."""
        grey = prepare_frame(frame, self.config.contrast_stretch)
        h, w = grey.shape[:2]
        lo, hi = self._size_range(w, h)
        rects: dict[str, list[np.ndarray]] = {c.gesture: [] for c in self._cascades}
        weights: dict[str, list[np.ndarray]] = {c.gesture: [] for c in self._cascades}
        for c in self._cascades:
            ww, wh = c.info.window
            found, _levels, lw = c.classifier.detectMultiScale3(
                grey,
                scaleFactor=self.config.scale_factor,
                minNeighbors=0,
                minSize=(round(lo * ww / wh), lo),
                maxSize=(round(hi * ww / wh), hi),
                outputRejectLevels=True,
            )
            if len(found):
                rects[c.gesture].append(np.asarray(found, dtype=np.int64).reshape(-1, 4))
                weights[c.gesture].append(np.asarray(lw, dtype=np.float64).reshape(-1))
        winner = self.decide(grey, self._group(rects, weights, (0, 0)))
        return None if winner is None else self._detection(winner, w, h)

    def decide(self, grey: np.ndarray, candidates: Sequence[Candidate]) -> Candidate | None:
        """The frame's winner among its candidates: by the verifier when there is one (the best
        margin over ``verifier_margin``; the gesture is the verifier's), else by cascade score
        over ``score_thresholds`` (:func:`resolve`)."""
        if self.verifier is None:
            return resolve(candidates, self.config.score_thresholds)
        top = sorted(candidates, key=lambda c: c.score, reverse=True)[:MAX_VERIFIED]
        verdicts = self.verifier.judge(grey, [(c.box, c.gesture, c.score, c.neighbors) for c in top])
        best: tuple[Candidate, float, str] | None = None
        for c, v in zip(top, verdicts, strict=True):
            if v.margin >= self.config.verifier_margin and (best is None or v.margin > best[1]):
                best = (c, v.margin, v.gesture)
        if best is None:
            return None
        c, margin, gesture = best
        return Candidate(gesture, c.box, c.level_weight, c.neighbors, margin_score(margin))

    def _track(self, grey: np.ndarray, box: Box) -> list[Candidate]:
        x, y, bw, bh = box
        m = self.config.track_margin
        h, w = grey.shape[:2]
        x0, y0 = max(0, int(x - m * bw)), max(0, int(y - m * bh))
        x1, y1 = min(w, int(x + bw + m * bw)), min(h, int(y + bh + m * bh))
        roi = grey[y0:y1, x0:x1]
        lo, hi = self._size_range(w, h)
        t_lo = max(lo, int(bh / 1.4))
        t_hi = min(hi, int(bh * 1.4) + 1, roi.shape[0], roi.shape[1])
        if t_hi < t_lo:
            return []
        factors = pyramid_factors(self._window[1], t_lo, t_hi, self.config.scale_factor)
        return self._scan_levels(roi, factors, offset=(x0, y0))

    def _detection(self, c: Candidate, width: int, height: int) -> Detection:
        ratio = self.config.hand_per_box.get(c.gesture, 1.0)
        distance = estimate_distance_m(c.box[3], self.config.camera, width, height, ratio)
        centre_x = c.box[0] + c.box[2] / 2.0
        bearing = bearing_deg(centre_x, self.config.camera, width, height)
        return Detection(
            c.gesture, c.box, round(c.score, 4), distance, c.neighbors, bearing_deg=round(bearing, 2)
        )


STRETCH_PERCENTILES = (0.5, 99.5)
MAX_STRETCH_GAIN = 4.0


def stretch_contrast(grey: np.ndarray, max_gain: float = MAX_STRETCH_GAIN) -> np.ndarray:
    """Linear stretch of a grey frame so its 0.5..99.5 percentiles span 0..255 (gain at most
    ``max_gain``, never below 1).

    Cascade features are normalised by each window's standard deviation, so a linear change of
    contrast leaves them unchanged; what it changes is OpenCV's variance gate, which rejects every
    window with sigma <= 10 grey levels before stage 0. In a dim room most hands are that flat;
    stretched, they can be found. make_cascades trains on stretched frames for the same reason.
    """
    hist = np.bincount(grey.ravel(), minlength=256).cumsum()
    total = hist[-1]
    lo = int(np.searchsorted(hist, total * STRETCH_PERCENTILES[0] / 100.0))
    hi = int(np.searchsorted(hist, total * STRETCH_PERCENTILES[1] / 100.0))
    gain = min(max_gain, 255.0 / max(1, hi - lo))
    if gain <= 1.0:
        return grey
    centre = 0.5 * (lo + hi)
    lut = np.clip((np.arange(256, dtype=np.float64) - centre) * gain + 127.5, 0, 255).astype(np.uint8)
    return cv2.LUT(grey, lut)


def prepare_frame(frame: np.ndarray, stretch: bool = True) -> np.ndarray:
    """What every cascade sees: the grey frame, contrast-stretched when ``stretch``."""
    grey = to_grey(frame)
    return stretch_contrast(grey) if stretch else grey


def to_grey(frame: np.ndarray) -> np.ndarray:
    """8-bit grey image of a BGR, BGRA or grey frame."""
    if frame.dtype != np.uint8:
        raise ValueError(f"frames must be 8-bit, got {frame.dtype}")
    if frame.ndim == 2:
        return frame
    if frame.ndim == 3 and frame.shape[2] == 3:
        return cv2.cvtColor(frame, cv2.COLOR_BGR2GRAY)
    if frame.ndim == 3 and frame.shape[2] == 4:
        return cv2.cvtColor(frame, cv2.COLOR_BGRA2GRAY)
    raise ValueError(f"unsupported frame shape {frame.shape}")
