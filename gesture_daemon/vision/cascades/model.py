"""The Haar cascade model: XML in and out, and a numpy evaluator that decides exactly like OpenCV.

Owns: the ``Cascade`` dataclass (window size, stages of boosted trees, Haar features with up to three
rectangles and a tilted flag, the informational ``stageParams``/``featureParams``), reading the
new-style XML that ``opencv_traincascade`` writes (old-style files go through
``cv2.CascadeClassifier.convert``), writing the new style so stock ``cv2.CascadeClassifier`` loads it,
and ``CascadeEvaluator``, a vectorised re-implementation of OpenCV's HAAR ``runAt`` (variance gate on
the normrect (1, 1, W-2, H-2), float32 feature values, ``value < threshold`` goes left, double stage
sums compared with ``stageThreshold - 1e-5``).

Must not: know about gestures, the drone, or how cascades are trained (``gesture_daemon.train``), and
must not scan images for detections (that is the recognizer's job, done by OpenCV itself).

Numbers: the model keeps every value as the Python float parsed from the file, so load -> save -> load
is an identity; the evaluator rounds them to float32 exactly as OpenCV's loader does.
"""

from __future__ import annotations

import math
import os
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, NamedTuple

import cv2
import numpy as np
from numpy.typing import NDArray

from gesture_daemon.errors import UserInputError

__all__ = [
    "THRESHOLD_EPS",
    "Cascade",
    "CascadeError",
    "CascadeEvaluator",
    "CascadeResult",
    "HaarFeature",
    "HaarRect",
    "IntegralImages",
    "Stage",
    "TreeNode",
    "WeakClassifier",
    "integral_images",
    "load_cascade",
    "save_cascade",
    "window_integrals",
]

THRESHOLD_EPS = np.float32(1e-5)
"""OpenCV's loader subtracts this (as a float) from every stage threshold."""

VARIANCE_GATE = 0.1
"""A window passes the variance gate iff ``area * varianceNormFactor < 0.1`` (sigma > 10 grey levels)."""


class CascadeError(UserInputError):
    """A cascade file that cannot be read or does not describe a usable HAAR cascade."""


@dataclass(frozen=True)
class HaarRect:
    """One weighted rectangle of a Haar feature (for tilted features, a 45-degree rectangle)."""

    x: int
    y: int
    w: int
    h: int
    weight: float


@dataclass(frozen=True)
class HaarFeature:
    """A Haar feature: the weighted sum of up to three rectangle sums."""

    rects: tuple[HaarRect, ...]
    tilted: bool = False


@dataclass(frozen=True)
class TreeNode:
    """An internal node. ``left``/``right`` > 0 index another node; <= 0 means leaf number ``-value``."""

    left: int
    right: int
    feature: int
    threshold: float


@dataclass(frozen=True)
class WeakClassifier:
    """A regression tree: a stump has one node and two leaves."""

    nodes: tuple[TreeNode, ...]
    leaves: tuple[float, ...]

    @property
    def depth(self) -> int:
        """Depth of the tree (1 for a stump)."""

        def walk(child: int) -> int:
            if child <= 0:
                return 0
            node = self.nodes[child]
            return 1 + max(walk(node.left), walk(node.right))

        root = self.nodes[0]
        return 1 + max(walk(root.left), walk(root.right))


@dataclass(frozen=True)
class Stage:
    """One boosted stage: reject when the sum of its trees' leaves is below ``threshold - 1e-5``."""

    threshold: float
    weak: tuple[WeakClassifier, ...]


@dataclass
class Cascade:
    """A HAAR cascade as OpenCV's new-style XML describes it."""

    width: int
    height: int
    stages: list[Stage]
    features: list[HaarFeature]
    stage_params: dict[str, str] = field(default_factory=dict)
    feature_params: dict[str, str] = field(default_factory=lambda: {"maxCatCount": "0"})

    @property
    def has_tilted(self) -> bool:
        return any(f.tilted for f in self.features)

    def truncated(self, n_stages: int) -> Cascade:
        """The first ``n_stages`` stages, with the feature list renumbered to the ones still used."""
        return Cascade(
            self.width,
            self.height,
            list(self.stages[:n_stages]),
            list(self.features),
            dict(self.stage_params),
            dict(self.feature_params),
        ).compacted()

    def compacted(self) -> Cascade:
        """The same cascade with only the features it uses, kept in their original order."""
        used = sorted({n.feature for s in self.stages for w in s.weak for n in w.nodes})
        remap = {old: new for new, old in enumerate(used)}
        stages = [
            Stage(
                s.threshold,
                tuple(
                    WeakClassifier(
                        tuple(TreeNode(n.left, n.right, remap[n.feature], n.threshold) for n in w.nodes),
                        w.leaves,
                    )
                    for w in s.weak
                ),
            )
            for s in self.stages
        ]
        return Cascade(
            self.width,
            self.height,
            stages,
            [self.features[i] for i in used],
            dict(self.stage_params),
            dict(self.feature_params),
        )

    def validate(self) -> None:
        """Raise ``CascadeError`` unless every index in the cascade points at something real."""
        if self.width < 3 or self.height < 3:
            raise CascadeError(f"window {self.width}x{self.height} is too small (need at least 3x3)")
        if not self.stages:
            raise CascadeError("cascade has no stages")
        for si, stage in enumerate(self.stages):
            if not stage.weak:
                raise CascadeError(f"stage {si} has no weak classifiers")
            for wi, weak in enumerate(stage.weak):
                if not weak.nodes:
                    raise CascadeError(f"stage {si} tree {wi} has no nodes")
                for node in weak.nodes:
                    if not 0 <= node.feature < len(self.features):
                        raise CascadeError(f"stage {si} tree {wi}: feature index {node.feature} out of range")
                    for child in (node.left, node.right):
                        if child > 0 and child >= len(weak.nodes):
                            raise CascadeError(f"stage {si} tree {wi}: node index {child} out of range")
                        if child <= 0 and -child >= len(weak.leaves):
                            raise CascadeError(f"stage {si} tree {wi}: leaf index {-child} out of range")
                if weak.depth > 64:
                    raise CascadeError(f"stage {si} tree {wi} is too deep")
        for fi, feat in enumerate(self.features):
            if not 1 <= len(feat.rects) <= 3:
                raise CascadeError(f"feature {fi} has {len(feat.rects)} rectangles (1 to 3 allowed)")


# ----------------------------------------------------------------------------------------------
# XML


def _text(node: ET.Element | None, what: str) -> str:
    if node is None or node.text is None:
        raise CascadeError(f"missing <{what}>")
    return node.text.strip()


def _numbers(text: str, what: str) -> list[float]:
    try:
        return [float(tok) for tok in text.split()]
    except ValueError as err:
        raise CascadeError(f"bad number in <{what}>: {err}") from None


def _as_int(value: float, what: str) -> int:
    if not math.isfinite(value) or value != int(value):
        raise CascadeError(f"<{what}> holds {value!r} where an integer is needed")
    return int(value)


def _parse_new(root: ET.Element) -> Cascade:
    stage_type = _text(root.find("stageType"), "stageType")
    if stage_type != "BOOST":
        raise CascadeError(f"stageType {stage_type!r} is not supported (only BOOST)")
    feature_type = _text(root.find("featureType"), "featureType")
    if feature_type != "HAAR":
        raise CascadeError(f"featureType {feature_type!r} is not supported (only HAAR)")
    try:
        width = int(_text(root.find("width"), "width"))
        height = int(_text(root.find("height"), "height"))
    except ValueError:
        raise CascadeError("width/height are not integers") from None
    fparams_node = root.find("featureParams")
    if fparams_node is None or fparams_node.find("maxCatCount") is None:
        raise CascadeError("missing <featureParams><maxCatCount>")
    feature_params = {child.tag: (child.text or "").strip() for child in fparams_node}
    if feature_params["maxCatCount"] not in ("0", "0.", "0.0"):
        raise CascadeError("maxCatCount must be 0 for HAAR cascades")
    sparams_node = root.find("stageParams")
    stage_params = {} if sparams_node is None else {c.tag: (c.text or "").strip() for c in sparams_node}

    stages: list[Stage] = []
    stages_node = root.find("stages")
    if stages_node is None:
        raise CascadeError("missing <stages>")
    for si, snode in enumerate(stages_node):
        thr = _numbers(_text(snode.find("stageThreshold"), "stageThreshold"), "stageThreshold")
        if len(thr) != 1:
            raise CascadeError(f"stage {si}: stageThreshold must be one number")
        weak_node = snode.find("weakClassifiers")
        if weak_node is None:
            raise CascadeError(f"stage {si}: missing <weakClassifiers>")
        weak: list[WeakClassifier] = []
        for wnode in weak_node:
            raw = _numbers(_text(wnode.find("internalNodes"), "internalNodes"), "internalNodes")
            leaves = _numbers(_text(wnode.find("leafValues"), "leafValues"), "leafValues")
            if not raw or len(raw) % 4:
                raise CascadeError(f"stage {si}: internalNodes must hold groups of 4 numbers")
            nodes = tuple(
                TreeNode(
                    _as_int(raw[i], "internalNodes"),
                    _as_int(raw[i + 1], "internalNodes"),
                    _as_int(raw[i + 2], "internalNodes"),
                    raw[i + 3],
                )
                for i in range(0, len(raw), 4)
            )
            weak.append(WeakClassifier(nodes, tuple(leaves)))
        stages.append(Stage(thr[0], tuple(weak)))

    features: list[HaarFeature] = []
    feats_node = root.find("features")
    if feats_node is None:
        raise CascadeError("missing <features>")
    for fi, fnode in enumerate(feats_node):
        rects_node = fnode.find("rects")
        if rects_node is None:
            raise CascadeError(f"feature {fi}: missing <rects>")
        rects: list[HaarRect] = []
        for rnode in rects_node:
            vals = _numbers(_text(rnode, "rects"), "rects")
            if len(vals) != 5:
                raise CascadeError(f"feature {fi}: a rect needs 5 numbers (x y w h weight)")
            x, y, w, h = (_as_int(v, "rects") for v in vals[:4])
            rects.append(HaarRect(x, y, w, h, vals[4]))
        tilted_node = fnode.find("tilted")
        tilted = False
        if tilted_node is not None and tilted_node.text is not None:
            tilted = _as_int(_numbers(tilted_node.text, "tilted")[0], "tilted") != 0
        features.append(HaarFeature(tuple(rects), tilted))

    cascade = Cascade(width, height, stages, features, stage_params, feature_params)
    cascade.validate()
    return cascade


def _find_cascade_root(path: Path) -> tuple[ET.Element, bool]:
    try:
        tree = ET.parse(path)
    except ET.ParseError as err:
        raise CascadeError(f"{path}: not a cascade XML file ({err})") from None
    except OSError as err:
        raise CascadeError(f"{path}: cannot read ({err.strerror or err})") from None
    top = tree.getroot()
    children = list(top)
    if not children:
        raise CascadeError(f"{path}: empty XML document")
    root = children[0]
    is_new = root.find("stageType") is not None
    return root, is_new


def load_cascade(path: str | os.PathLike[str]) -> Cascade:
    """Read a HAAR cascade XML file (new style, or old style via ``cv2.CascadeClassifier.convert``)."""
    p = Path(path)
    if not p.is_file():
        raise CascadeError(f"{p}: no such cascade file")
    root, is_new = _find_cascade_root(p)
    if is_new:
        try:
            return _parse_new(root)
        except CascadeError as err:
            raise CascadeError(f"{p}: {err}") from None
    with tempfile.TemporaryDirectory(prefix="cascade-convert-") as tmp:
        out = Path(tmp) / "converted.xml"
        try:
            ok = cv2.CascadeClassifier.convert(str(p), str(out))
        except cv2.error as err:
            raise CascadeError(f"{p}: OpenCV cannot convert this old-style cascade ({err})") from None
        if not ok or not out.is_file():
            raise CascadeError(f"{p}: neither a new-style nor a convertible old-style cascade")
        new_root, new_ok = _find_cascade_root(out)
        if not new_ok:
            raise CascadeError(f"{p}: conversion produced no new-style cascade")
        try:
            return _parse_new(new_root)
        except CascadeError as err:
            raise CascadeError(f"{p}: {err}") from None


def _num(value: float) -> str:
    """A float in a form that parses back to the same double (and so to the same float32)."""
    if not math.isfinite(value):
        raise CascadeError(f"cannot write non-finite value {value!r}")
    text = repr(float(value))
    return text if ("e" in text or "." in text) else text + "."


def _weight(value: float) -> str:
    if value == int(value) and abs(value) < 1e6:
        return f"{int(value)}."
    return _num(value)


def cascade_to_xml(cascade: Cascade) -> str:
    """The new-style XML text of ``cascade`` (the layout ``opencv_traincascade`` writes)."""
    cascade.validate()
    out: list[str] = [
        '<?xml version="1.0"?>',
        "<opencv_storage>",
        '<cascade type_id="opencv-cascade-classifier">',
    ]
    out.append("  <stageType>BOOST</stageType>")
    out.append("  <featureType>HAAR</featureType>")
    out.append(f"  <height>{cascade.height}</height>")
    out.append(f"  <width>{cascade.width}</width>")
    if cascade.stage_params:
        out.append("  <stageParams>")
        out.extend(f"    <{k}>{v}</{k}>" for k, v in cascade.stage_params.items())
        out.append("  </stageParams>")
    fparams = dict(cascade.feature_params)
    fparams.setdefault("maxCatCount", "0")
    out.append("  <featureParams>")
    out.extend(f"    <{k}>{v}</{k}>" for k, v in fparams.items())
    out.append("  </featureParams>")
    out.append(f"  <stageNum>{len(cascade.stages)}</stageNum>")
    out.append("  <stages>")
    for si, stage in enumerate(cascade.stages):
        out.append(f"    <!-- stage {si} -->")
        out.append("    <_>")
        out.append(f"      <maxWeakCount>{len(stage.weak)}</maxWeakCount>")
        out.append(f"      <stageThreshold>{_num(stage.threshold)}</stageThreshold>")
        out.append("      <weakClassifiers>")
        for weak in stage.weak:
            nodes = " ".join(f"{n.left} {n.right} {n.feature} {_num(n.threshold)}" for n in weak.nodes)
            leaves = " ".join(_num(v) for v in weak.leaves)
            out.append("        <_>")
            out.append(f"          <internalNodes>{nodes}</internalNodes>")
            out.append(f"          <leafValues>{leaves}</leafValues>")
            out.append("        </_>")
        out.append("      </weakClassifiers>")
        out.append("    </_>")
    out.append("  </stages>")
    out.append("  <features>")
    for feat in cascade.features:
        out.append("    <_>")
        out.append("      <rects>")
        out.extend(f"        <_>{r.x} {r.y} {r.w} {r.h} {_weight(r.weight)}</_>" for r in feat.rects)
        out.append("      </rects>")
        out.append(f"      <tilted>{int(feat.tilted)}</tilted>")
        out.append("    </_>")
    out.append("  </features>")
    out.append("</cascade>")
    out.append("</opencv_storage>")
    return "\n".join(out) + "\n"


def save_cascade(cascade: Cascade, path: str | os.PathLike[str]) -> None:
    """Write ``cascade`` as new-style XML, atomically (a temp file in the same folder, then rename)."""
    p = Path(path)
    text = cascade_to_xml(cascade)
    p.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{p.name}.", suffix=".tmp", dir=p.parent)
    try:
        with os.fdopen(fd, "w", encoding="ascii") as fh:
            fh.write(text)
        os.replace(tmp, p)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


# ----------------------------------------------------------------------------------------------
# Integral images


@dataclass(frozen=True)
class IntegralImages:
    """Integral images laid out flat, with windows addressed by the flat index of their top-left corner.

    ``sum``/``tilted`` are int32 (as OpenCV keeps them: rectangle sums are exact even where the totals
    wrap around) or int64, and ``sqsum`` float64 (exact for any 8-bit image OpenCV would scan);
    index ``y * stride + x`` is S(x, y) in OpenCV's (h+1) x (w+1) layout. ``tilted`` is None when no
    tilted feature needs it.
    """

    sum: NDArray[np.int32] | NDArray[np.int64]
    sqsum: NDArray[np.float64]
    tilted: NDArray[np.int32] | NDArray[np.int64] | None
    stride: int


def integral_images(gray: NDArray[np.uint8], tilted: bool = False) -> IntegralImages:
    """OpenCV's integral images of one 8-bit grey image (computed by ``cv2.integral``)."""
    if gray.dtype != np.uint8 or gray.ndim != 2:
        raise ValueError("integral_images needs a 2-D uint8 image")
    if tilted:
        s, q, t = cv2.integral3(gray, sdepth=cv2.CV_32S, sqdepth=cv2.CV_64F)
        t_flat: NDArray[np.int32] | None = np.asarray(t, dtype=np.int32).ravel()
    else:
        s, q = cv2.integral2(gray, sdepth=cv2.CV_32S, sqdepth=cv2.CV_64F)
        t_flat = None
    return IntegralImages(
        np.asarray(s, dtype=np.int32).ravel(),
        np.asarray(q, dtype=np.float64).ravel(),
        t_flat,
        gray.shape[1] + 1,
    )


def _tilted_batch(img: NDArray[np.int64]) -> NDArray[np.int64]:
    """Tilted integrals of a batch (N, H, W): T(X, Y) = sum over y < Y, |x - X + 1| <= Y - 1 - y."""
    n, h, w = img.shape
    row = np.zeros((n, h, w + 1), dtype=np.int64)
    row[:, :, 1:] = np.cumsum(img, axis=2)
    out = np.zeros((n, h + 1, w + 1), dtype=np.int64)
    cols = np.arange(w + 1)
    for y_big in range(1, h + 1):
        acc = np.zeros((n, w + 1), dtype=np.int64)
        for y in range(y_big):
            d = y_big - 1 - y
            hi = np.clip(cols + d, 0, w)
            lo = np.clip(cols - 1 - d, 0, w)
            acc += row[:, y, hi] - row[:, y, lo]
        out[:, y_big, :] = acc
    return out


def window_integrals(
    windows: NDArray[np.uint8], tilted: bool = False
) -> tuple[IntegralImages, NDArray[np.intp]]:
    """Integral images of a batch of windows (N, H, W), laid end to end, and each window's origin."""
    if windows.ndim != 3 or windows.dtype != np.uint8:
        raise ValueError("windows must be a uint8 array of shape (N, H, W)")
    n, h, w = windows.shape
    img = windows.astype(np.int64)
    s = np.zeros((n, h + 1, w + 1), dtype=np.int64)
    s[:, 1:, 1:] = img.cumsum(axis=1).cumsum(axis=2)
    q = np.zeros((n, h + 1, w + 1), dtype=np.float64)
    q[:, 1:, 1:] = (img * img).cumsum(axis=1).cumsum(axis=2)
    t = _tilted_batch(img).ravel() if tilted else None
    origins = (np.arange(n, dtype=np.intp) * ((h + 1) * (w + 1))).astype(np.intp)
    return IntegralImages(s.ravel(), q.ravel(), t, w + 1), origins


# ----------------------------------------------------------------------------------------------
# Evaluator


class _Grid(NamedTuple):
    """Window origins ``first + (j * step) * stride + i * step`` for j < rows, i < cols (row-major)."""

    first: int
    step: int
    stride: int
    rows: int
    cols: int


def _corner_values(
    src: NDArray[Any], offsets: NDArray[np.intp], origins: NDArray[np.intp], grid: _Grid | None
) -> NDArray[Any]:
    """``src[offset + origin]`` for every offset (rows) and window (columns)."""
    if grid is None:
        return src[offsets[:, None] + origins[None, :]]
    item = src.itemsize
    if offsets.size:
        lo = grid.first + int(offsets.min())
        hi = (
            grid.first
            + int(offsets.max())
            + (grid.rows - 1) * grid.step * grid.stride
            + (grid.cols - 1) * grid.step
        )
        if lo < 0 or hi >= src.size:
            raise ValueError("grid windows reach outside the integral image")
    out = np.empty((offsets.size, grid.rows * grid.cols), dtype=src.dtype)
    for k, off in enumerate(offsets):
        view = np.lib.stride_tricks.as_strided(
            src[grid.first + int(off) :],
            shape=(grid.rows, grid.cols),
            strides=(grid.step * grid.stride * item, grid.step * item),
            writeable=False,
        )
        out[k] = view.reshape(-1)
    return out


class CascadeResult(NamedTuple):
    """Per-window outcome. ``stage_sums[i, s]`` is NaN for stages window ``i`` never reached."""

    accepted: NDArray[np.bool_]
    stages_passed: NDArray[np.intp]
    variance_ok: NDArray[np.bool_]
    stage_sums: NDArray[np.float64]


@dataclass(frozen=True)
class _StagePlan:
    features: NDArray[np.intp]  # cascade feature indices used by this stage
    threshold: np.float64  # float32(thr) - 1e-5f, widened
    # per tree: (left, right, local feature, threshold float32, leaves float32), one row per node
    trees: tuple[
        tuple[NDArray[np.intp], NDArray[np.intp], NDArray[np.intp], NDArray[np.float32], NDArray[np.float32]],
        ...,
    ]


class CascadeEvaluator:
    """Vectorised HAAR cascade evaluation with OpenCV's arithmetic and decisions.

    ``evaluate(windows)`` takes (N, H, W) uint8 windows of exactly the cascade's size and returns
    ``(accepted, stage_sums)``; ``evaluate_full`` adds the number of stages passed and the variance
    gate; ``evaluate_integral`` works on windows of precomputed integral images (for scanning), and
    ``scan`` evaluates every window of a grey image at one scale. Windows are pushed stage by stage;
    only survivors reach the next stage.
    """

    def __init__(self, cascade: Cascade) -> None:
        cascade.validate()
        self.cascade = cascade
        self.width = cascade.width
        self.height = cascade.height
        self.needs_tilted = cascade.has_tilted
        nf = len(cascade.features)
        self._rects = np.zeros((nf, 3, 4), dtype=np.intp)
        self._weights = np.zeros((nf, 3), dtype=np.float32)
        self._tilted = np.zeros(nf, dtype=bool)
        for i, feat in enumerate(cascade.features):
            self._tilted[i] = feat.tilted
            for k, r in enumerate(feat.rects):
                self._rects[i, k] = (r.x, r.y, r.w, r.h)
                self._weights[i, k] = np.float32(r.weight)
        self._plans: list[_StagePlan] = []
        for stage in cascade.stages:
            used = sorted({n.feature for w in stage.weak for n in w.nodes})
            local = {f: i for i, f in enumerate(used)}
            trees = []
            for weak in stage.weak:
                trees.append(
                    (
                        np.array([n.left for n in weak.nodes], dtype=np.intp),
                        np.array([n.right for n in weak.nodes], dtype=np.intp),
                        np.array([local[n.feature] for n in weak.nodes], dtype=np.intp),
                        np.array([n.threshold for n in weak.nodes], dtype=np.float32),
                        np.array(weak.leaves, dtype=np.float32),
                    )
                )
            thr = np.float32(np.float32(stage.threshold) - THRESHOLD_EPS)
            self._plans.append(_StagePlan(np.array(used, dtype=np.intp), np.float64(thr), tuple(trees)))
        self._offset_cache: dict[int, NDArray[np.intp]] = {}

    @property
    def n_stages(self) -> int:
        return len(self._plans)

    def _offsets(self, stride: int) -> NDArray[np.intp]:
        """(F, 3, 4) flat corner offsets of every rect for an integral image with this row stride."""
        cached = self._offset_cache.get(stride)
        if cached is not None:
            return cached
        x, y, w, h = (self._rects[..., k] for k in range(4))
        up = np.stack(
            [y * stride + x, y * stride + x + w, (y + h) * stride + x, (y + h) * stride + x + w], axis=-1
        )
        tl = np.stack(
            [
                y * stride + x,
                (y + h) * stride + (x - h),
                (y + w) * stride + (x + w),
                (y + w + h) * stride + (x + w - h),
            ],
            axis=-1,
        )
        offs = np.where(self._tilted[:, None, None], tl, up).astype(np.intp)
        self._offset_cache[stride] = offs
        return offs

    def _norm_factors(
        self, ii: IntegralImages, origins: NDArray[np.intp], grid: _Grid | None = None
    ) -> tuple[NDArray[np.float32], NDArray[np.bool_]]:
        st = ii.stride
        w, h = self.width - 2, self.height - 2
        corners = np.array([st + 1, st + 1 + w, (h + 1) * st + 1, (h + 1) * st + 1 + w], dtype=np.intp)
        s4 = _corner_values(ii.sum, corners, origins, grid)
        q4 = _corner_values(ii.sqsum, corners, origins, grid)
        valsum = s4[0] - s4[1] - s4[2] + s4[3]
        valsq = q4[0] - q4[1] - q4[2] + q4[3]
        area = float(w * h)
        vs = valsum.astype(np.float64)
        nf = area * valsq - vs * vs
        positive = nf > 0.0
        with np.errstate(divide="ignore", invalid="ignore"):
            vnf = np.where(positive, 1.0 / np.sqrt(np.where(positive, nf, 1.0)), 1.0).astype(np.float32)
        ok = positive & (area * vnf.astype(np.float64) < VARIANCE_GATE)
        return vnf, ok

    def feature_values(
        self,
        ii: IntegralImages,
        origins: NDArray[np.intp],
        features: NDArray[np.intp],
        vnf: NDArray[np.float32],
        grid: _Grid | None = None,
    ) -> NDArray[np.float32]:
        """Normalised values (len(features), len(origins)) in OpenCV's float32 arithmetic.

        raw = w0*s0 + w1*s1 (+ w2*s2), each product and sum rounded to float32 in that order, then
        raw * varianceNormFactor. All corners of all features come from one gather per integral image.
        """
        features = np.asarray(features, dtype=np.intp)
        offs = self._offsets(ii.stride)
        out = np.empty((features.size, origins.size), dtype=np.float32)
        for tilted_group in (False, True):
            rows = np.flatnonzero(self._tilted[features] == tilted_group)
            if rows.size == 0:
                continue
            src = ii.tilted if tilted_group else ii.sum
            if src is None:
                raise ValueError("tilted feature evaluated without a tilted integral image")
            f = features[rows]
            corner = offs[f].reshape(-1)  # (k*12,): rect-major, 4 corners each
            g = _corner_values(src, corner, origins, grid).reshape(f.size, 3, 4, origins.size)
            sums = (g[:, :, 0] - g[:, :, 1] - g[:, :, 2] + g[:, :, 3]).astype(np.float32)
            w = self._weights[f]
            raw = w[:, 0, None] * sums[:, 0] + w[:, 1, None] * sums[:, 1]
            third = w[:, 2] != 0
            if third.any():
                raw[third] += w[third, 2, None] * sums[third, 2]
            raw *= vnf[None, :]
            out[rows] = raw
        return out

    def evaluate_integral(
        self,
        ii: IntegralImages,
        origins: NDArray[np.intp],
        n_stages: int | None = None,
        grid: _Grid | None = None,
    ) -> CascadeResult:
        """Evaluate the windows whose top-left corners are ``origins`` (flat indices into ``ii``).

        ``grid`` (from ``scan``) says the origins form a regular grid; the variance gate and the first
        stage then read the integral images through strided views instead of gathers.
        """
        if self.needs_tilted and ii.tilted is None:
            raise ValueError("this cascade has tilted features: pass integral images with tilted sums")
        origins = np.asarray(origins, dtype=np.intp)
        plans = self._plans if n_stages is None else self._plans[:n_stages]
        n = len(origins)
        sums = np.full((n, len(plans)), np.nan, dtype=np.float64)
        passed = np.zeros(n, dtype=np.intp)
        vnf, ok = self._norm_factors(ii, origins, grid)
        alive = np.flatnonzero(ok)
        for si, plan in enumerate(plans):
            if alive.size == 0:
                break
            if si == 0 and grid is not None and alive.size > 0.9 * n:
                # (nearly) every grid window passed the gate: strided reads beat gathers
                vals = self.feature_values(ii, origins, plan.features, vnf, grid)[:, alive]
            else:
                vals = self.feature_values(ii, origins[alive], plan.features, vnf[alive])
            total = np.zeros(alive.size, dtype=np.float64)
            cols = np.arange(alive.size)
            for left, right, feat, thr, leaves in plan.trees:
                if left.size == 1:
                    v = vals[feat[0]]
                    total += np.where(v < thr[0], leaves[-left[0]], leaves[-right[0]]).astype(np.float64)
                    continue
                idx = np.zeros(alive.size, dtype=np.intp)
                leaf = np.zeros(alive.size, dtype=np.intp)
                active = np.ones(alive.size, dtype=bool)
                for _ in range(left.size):
                    if not active.any():
                        break
                    a = np.flatnonzero(active)
                    node = idx[a]
                    v = vals[feat[node], cols[a]]
                    nxt = np.where(v < thr[node], left[node], right[node])
                    done = nxt <= 0
                    leaf[a[done]] = -nxt[done]
                    active[a[done]] = False
                    idx[a[~done]] = nxt[~done]
                total += leaves[leaf].astype(np.float64)
            sums[alive, si] = total
            keep = total >= plan.threshold
            alive = alive[keep]
            passed[alive] += 1
        accepted = np.zeros(n, dtype=bool)
        accepted[alive] = True
        if not plans:
            accepted = ok.copy()
        return CascadeResult(accepted, passed, ok, sums)

    def evaluate_full(self, windows: NDArray[np.uint8], n_stages: int | None = None) -> CascadeResult:
        """Evaluate (N, H, W) uint8 windows of exactly the cascade's size."""
        windows = np.asarray(windows)
        if windows.ndim == 2:
            windows = windows[None]
        if windows.ndim != 3 or windows.shape[1:] != (self.height, self.width):
            raise ValueError(f"windows must have shape (N, {self.height}, {self.width})")
        ii, origins = window_integrals(windows.astype(np.uint8, copy=False), tilted=self.needs_tilted)
        return self.evaluate_integral(ii, origins, n_stages)

    def evaluate(
        self, windows: NDArray[np.uint8], n_stages: int | None = None
    ) -> tuple[NDArray[np.bool_], NDArray[np.float64]]:
        """``(accepted, stage_sums)`` for (N, H, W) windows; see ``evaluate_full`` for more."""
        res = self.evaluate_full(windows, n_stages)
        return res.accepted, res.stage_sums

    def scan(
        self,
        gray: NDArray[np.uint8],
        step: int = 1,
        offset: tuple[int, int] = (0, 0),
        n_stages: int | None = None,
        ii: IntegralImages | None = None,
    ) -> tuple[NDArray[np.intp], NDArray[np.intp], CascadeResult]:
        """Evaluate every window of ``gray`` at its own scale on a grid (``step`` pixels, from ``offset``).

        Returns the windows' x, y and results. Positions follow OpenCV's validity rule
        (``x + W < cols + 1``), i.e. every window that fits.
        """
        rows, cols = gray.shape
        if ii is None:
            ii = integral_images(gray, tilted=self.needs_tilted)
        xs = np.arange(offset[0], cols - self.width + 1, step, dtype=np.intp)
        ys = np.arange(offset[1], rows - self.height + 1, step, dtype=np.intp)
        mx, my = np.meshgrid(xs, ys)
        gx, gy = mx.ravel(), my.ravel()
        grid: _Grid | None = None
        if xs.size and ys.size:
            grid = _Grid(int(offset[1]) * ii.stride + int(offset[0]), step, ii.stride, ys.size, xs.size)
        return gx, gy, self.evaluate_integral(ii, gy * ii.stride + gx, n_stages, grid)


def cascade_from_parts(
    width: int,
    height: int,
    stages: Sequence[Stage],
    features: Sequence[HaarFeature],
    stage_params: Mapping[str, str] | None = None,
    feature_params: Mapping[str, str] | None = None,
) -> Cascade:
    """Build and validate a cascade (a convenience for the trainer and tests)."""
    c = Cascade(
        width,
        height,
        list(stages),
        list(features),
        dict(stage_params or {}),
        dict(feature_params or {"maxCatCount": "0"}),
    )
    c.validate()
    return c
