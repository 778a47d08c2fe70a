"""Hand geometry and poses: a small 3-D kinematic hand made of capsules and a palm slab.

Owns: the hand's proportions, the finger chains (metacarpal knuckle, proximal, middle and distal
phalanges), the thumb, forearm and sleeve, the pose table (the paper's five gestures and the "other"
hard negatives), and their per-image jitter. Must not: rasterize, touch images, or read files.

Coordinates of the hand frame, in units of the hand length ``L`` (wrist crease to the tip of the
extended middle finger): the wrist crease centre is the origin, ``+y`` runs up the fingers, ``+x``
towards the thumb of a RIGHT hand seen palm-on, ``+z`` out of the palm (towards the camera in a
palm view). Fingers flex towards ``+z``. A left hand is the mirror image in ``x``; a back view is
the hand turned 180° about ``y``. :func:`build_hand` returns the geometry already posed
(mirrored, turned, rotated by the pose's base roll/yaw/tilt), still in ``L`` units.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Literal

import numpy as np

Handedness = Literal["right", "left"]
View = Literal["palm", "back"]
Style = Literal["realistic", "stylized"]
STYLES: tuple[str, ...] = ("realistic", "stylized")
"""Pose styles: ``realistic`` (the default: poses as people hold them, which MediaPipe's landmark
model reads) and ``stylized`` (the poses the shipped cascades were trained on: the thumb laid
across the curled fingers in fist and little finger, go seen edge-on, relaxed from open to closed)."""

FINGERS: tuple[str, ...] = ("index", "middle", "ring", "little")

# Hand pose names that are not one of the five gestures (hard negatives with a hand in view).
OTHER_HAND_POSES: tuple[str, ...] = (
    "thumbs_up",
    "one_finger",
    "three_fingers",
    "ok_sign",
    "relaxed",
    "back_of_hand",
    "call",
    "rock",
    "thumbs_down",
    "four_fingers",
    "pinch",
    "half_closed",
)


@dataclass
class Capsule:
    """A tapered capsule (cone with spherical ends) from ``a`` to ``b``; radii ``ra`` and ``rb``.

    ``cap_a=False`` cuts the capsule flat at ``a`` (a sleeve cuff, the forearm at the wrist).
    ``dorsal`` is the unit direction of the back of the finger (where the nail is).
    """

    a: np.ndarray
    b: np.ndarray
    ra: float
    rb: float
    material: str = "skin"
    hand: bool = True
    cap_a: bool = True
    nail: bool = False
    crease: bool = False
    dorsal: np.ndarray = field(default_factory=lambda: np.array([0.0, 0.0, -1.0]))
    color: tuple[float, float, float] | None = None
    """Albedo (B, G, R in 0..1) overriding the material, for props."""


@dataclass
class Slab:
    """A flat rounded slab (the palm): polygon ``points`` on its middle plane, ``normal`` out of the palm.

    Only the part on the positive side of the plane through ``cut_origin`` with normal
    ``cut_normal`` is drawn (the wrist crease); the polygon runs past the cut so that no rim shows.
    ``lines`` are palm creases (polylines on the palm surface), drawn when the palm faces the camera.
    """

    points: np.ndarray
    normal: np.ndarray
    thickness: float
    cut_origin: np.ndarray
    cut_normal: np.ndarray
    material: str = "skin"
    hand: bool = True
    lines: list[np.ndarray] = field(default_factory=list)
    color: tuple[float, float, float] | None = None


@dataclass
class HandGeometry:
    """Everything to draw for one hand: capsules, the palm slab, and the hand's own extent."""

    capsules: list[Capsule]
    slabs: list[Slab]

    def transformed(self, rot: np.ndarray, offset: np.ndarray | None = None) -> HandGeometry:
        """The same geometry rotated by ``rot`` (3x3) about the origin, then shifted by ``offset``."""
        off = np.zeros(3) if offset is None else offset
        caps = [
            Capsule(
                a=mat_vec(rot, c.a) + off,
                b=mat_vec(rot, c.b) + off,
                ra=c.ra,
                rb=c.rb,
                material=c.material,
                hand=c.hand,
                cap_a=c.cap_a,
                nail=c.nail,
                crease=c.crease,
                dorsal=mat_vec(rot, c.dorsal),
                color=c.color,
            )
            for c in self.capsules
        ]
        slabs = [
            Slab(
                points=mat_points(rot, s.points) + off,
                normal=mat_vec(rot, s.normal),
                thickness=s.thickness,
                cut_origin=mat_vec(rot, s.cut_origin) + off,
                cut_normal=mat_vec(rot, s.cut_normal),
                material=s.material,
                hand=s.hand,
                lines=[mat_points(rot, ln) + off for ln in s.lines],
                color=s.color,
            )
            for s in self.slabs
        ]
        return HandGeometry(caps, slabs)

    def hand_extent(self) -> tuple[float, float, float, float]:
        """Conservative (xmin, ymin, xmax, ymax) of the hand parts (forearm and sleeve excluded)."""
        xs: list[float] = []
        ys: list[float] = []
        for c in self.capsules:
            if not c.hand:
                continue
            for p, r in ((c.a, c.ra), (c.b, c.rb)):
                xs += [p[0] - r, p[0] + r]
                ys += [p[1] - r, p[1] + r]
        for s in self.slabs:
            if not s.hand:
                continue
            half = s.normal * (s.thickness / 4.0)  # as drawn: a rounded rim shows half the thickness
            for pts in (s.points + half, s.points - half):
                rel = pts - s.cut_origin
                keep = (
                    rel[:, 0] * s.cut_normal[0] + rel[:, 1] * s.cut_normal[1] + rel[:, 2] * s.cut_normal[2]
                    >= -1e-9
                )
                pts_kept = pts[keep]
                xs += list(pts_kept[:, 0])
                ys += list(pts_kept[:, 1])
        return min(xs), min(ys), max(xs), max(ys)


@dataclass(frozen=True)
class FingerPose:
    """One finger: in-plane splay (towards the thumb is positive) and flexion at its three joints."""

    splay_deg: float
    mcp_deg: float
    pip_deg: float
    dip_deg: float


@dataclass(frozen=True)
class HandPose:
    """A full hand pose in the right-hand palm-view frame, plus how the hand is presented."""

    name: str
    handedness: Handedness
    view: View
    fingers: tuple[FingerPose, FingerPose, FingerPose, FingerPose]
    thumb: tuple[tuple[float, float, float], ...]
    thumb_dorsal: tuple[float, float, float]
    roll_deg: float = 0.0
    yaw_deg: float = 0.0
    tilt_deg: float = 0.0
    forearm_bend_deg: float = 0.0


@dataclass(frozen=True)
class HandShape:
    """Per-person proportions: finger length scales, finger width scale, palm width scale."""

    finger_length: tuple[float, float, float, float] = (1.0, 1.0, 1.0, 1.0)
    thumb_length: float = 1.0
    width: float = 1.0
    palm_width: float = 1.0
    forearm_width: float = 1.0


# Proportions of the average adult hand, in hand lengths (L = wrist crease to middle fingertip).
_MCP = {  # knuckle centres (x, y) of a right hand, palm view
    "index": (0.150, 0.505),
    "middle": (0.048, 0.520),
    "ring": (-0.054, 0.505),
    "little": (-0.150, 0.468),
}
_PHALANGES = {  # proximal, middle, distal lengths
    "index": (0.215, 0.125, 0.100),
    "middle": (0.235, 0.140, 0.105),
    "ring": (0.220, 0.132, 0.100),
    "little": (0.172, 0.100, 0.090),
}
_RADIUS = {"index": 0.052, "middle": 0.054, "ring": 0.050, "little": 0.043}
_PALM = np.array(  # palm outline of a right hand (palm view), runs past the wrist crease at y = 0
    [
        (-0.135, -0.25),
        (0.125, -0.25),
        (0.140, 0.0),
        (0.155, 0.050),
        (0.188, 0.130),
        (0.212, 0.220),
        (0.220, 0.300),
        (0.210, 0.400),
        (0.196, 0.478),
        (0.170, 0.525),
        (0.100, 0.545),
        (0.048, 0.552),
        (-0.010, 0.545),
        (-0.060, 0.535),
        (-0.120, 0.510),
        (-0.170, 0.478),
        (-0.196, 0.430),
        (-0.210, 0.300),
        (-0.200, 0.180),
        (-0.180, 0.110),
        (-0.160, 0.050),
        (-0.145, 0.0),
    ]
)
_PALM_LINES = [  # heart, head and life lines (x, y)
    [(-0.19, 0.40), (-0.08, 0.42), (0.03, 0.43), (0.12, 0.47)],
    [(-0.18, 0.32), (-0.05, 0.33), (0.08, 0.34), (0.18, 0.37)],
    [(0.18, 0.36), (0.10, 0.30), (0.06, 0.20), (0.05, 0.08), (0.05, 0.02)],
]
_THUMB_CMC = np.array([0.105, 0.125, 0.015])
_THUMB_LEN = (0.200, 0.155, 0.125)
_THUMB_R = (0.075, 0.058, 0.053, 0.047)
_PALM_THICKNESS = 0.15


def mat_vec(m: np.ndarray, v: np.ndarray) -> np.ndarray:
    """``m @ v`` for a 3x3 matrix, written out so that no BLAS kernel (CPU-dependent rounding) is used."""
    return np.array(
        [
            m[0, 0] * v[0] + m[0, 1] * v[1] + m[0, 2] * v[2],
            m[1, 0] * v[0] + m[1, 1] * v[1] + m[1, 2] * v[2],
            m[2, 0] * v[0] + m[2, 1] * v[1] + m[2, 2] * v[2],
        ]
    )


def mat_points(m: np.ndarray, pts: np.ndarray) -> np.ndarray:
    """``pts @ m.T`` for (N, 3) points, without BLAS."""
    x, y, z = pts[:, 0], pts[:, 1], pts[:, 2]
    return np.column_stack(
        [
            m[0, 0] * x + m[0, 1] * y + m[0, 2] * z,
            m[1, 0] * x + m[1, 1] * y + m[1, 2] * z,
            m[2, 0] * x + m[2, 1] * y + m[2, 2] * z,
        ]
    )


def _unit(v: np.ndarray | tuple[float, float, float]) -> np.ndarray:
    arr = np.asarray(v, dtype=np.float64)
    n = math.sqrt(float(arr[0] * arr[0] + arr[1] * arr[1] + arr[2] * arr[2]))
    return arr / n if n > 0 else arr


def rotation(roll_deg: float = 0.0, yaw_deg: float = 0.0, tilt_deg: float = 0.0) -> np.ndarray:
    """Rotation ``Rz(roll) @ Ry(yaw) @ Rx(tilt)``: roll is in the image plane, counter-clockwise."""
    r, y, t = (math.radians(v) for v in (roll_deg, yaw_deg, tilt_deg))
    rz = np.array([[math.cos(r), -math.sin(r), 0.0], [math.sin(r), math.cos(r), 0.0], [0.0, 0.0, 1.0]])
    ry = np.array([[math.cos(y), 0.0, math.sin(y)], [0.0, 1.0, 0.0], [-math.sin(y), 0.0, math.cos(y)]])
    rx = np.array([[1.0, 0.0, 0.0], [0.0, math.cos(t), -math.sin(t)], [0.0, math.sin(t), math.cos(t)]])
    return _mm(_mm(rz, ry), rx)


def _mm(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.array([[sum(a[i, k] * b[k, j] for k in range(3)) for j in range(3)] for i in range(3)])


def _finger(name: str, pose: FingerPose, shape: HandShape, k: int) -> list[Capsule]:
    mx, my = _MCP[name]
    base = np.array([mx * shape.palm_width, my, 0.0])
    s = math.radians(pose.splay_deg)
    u = np.array([math.sin(s), math.cos(s), 0.0])
    z = np.array([0.0, 0.0, 1.0])
    lengths = [v * shape.finger_length[k] for v in _PHALANGES[name]]
    r0 = _RADIUS[name] * shape.width
    radii = [r0, r0 * 0.95, r0 * 0.9, r0 * 0.84]
    caps: list[Capsule] = []
    theta = 0.0
    joint = base
    for seg, (flex, length) in enumerate(zip((pose.mcp_deg, pose.pip_deg, pose.dip_deg), lengths)):
        theta += math.radians(flex)
        d = u * math.cos(theta) + z * math.sin(theta)
        dorsal = u * math.sin(theta) - z * math.cos(theta)
        end = joint + d * length
        caps.append(
            Capsule(
                a=joint,
                b=end,
                ra=radii[seg],
                rb=radii[seg + 1],
                nail=seg == 2,
                crease=seg > 0,
                dorsal=dorsal,
            )
        )
        if seg > 0:  # knuckle bump: a slightly fatter joint, pushed to the back of the finger
            caps.append(
                Capsule(
                    a=joint + dorsal * radii[seg] * 0.12,
                    b=joint + dorsal * radii[seg] * 0.12,
                    ra=radii[seg] * 1.02,
                    rb=radii[seg] * 1.02,
                    dorsal=dorsal,
                )
            )
        joint = end
    # metacarpal knuckle, seen as a bump on the back of the hand
    caps.append(
        Capsule(
            a=base + np.array([0.0, -0.01, -0.045]),
            b=base + np.array([0.0, -0.01, -0.045]),
            ra=r0 * 1.05,
            rb=r0 * 1.05,
        )
    )
    return caps


def _thumb(pose: HandPose, shape: HandShape) -> list[Capsule]:
    caps: list[Capsule] = []
    joint = _THUMB_CMC * np.array([shape.palm_width, 1.0, 1.0])
    dorsal = _unit(pose.thumb_dorsal)
    for seg, (direction, length) in enumerate(zip(pose.thumb, _THUMB_LEN)):
        d = _unit(direction)
        end = joint + d * length * shape.thumb_length
        # keep the nail side perpendicular to the segment
        dors = _unit(dorsal - d * float(dorsal[0] * d[0] + dorsal[1] * d[1] + dorsal[2] * d[2]))
        caps.append(
            Capsule(
                a=joint,
                b=end,
                ra=_THUMB_R[seg] * shape.width,
                rb=_THUMB_R[seg + 1] * shape.width,
                nail=seg == 2,
                crease=seg == 2,
                dorsal=dors,
            )
        )
        joint = end
    return caps


def _chaikin(pts: np.ndarray, iterations: int = 2) -> np.ndarray:
    """Corner-cutting of a closed polygon: a rounder outline with the same overall shape."""
    out = pts
    for _ in range(iterations):
        nxt = np.roll(out, -1, axis=0)
        out = np.stack([0.75 * out + 0.25 * nxt, 0.25 * out + 0.75 * nxt], axis=1).reshape(-1, out.shape[1])
    return out


_PALM_SMOOTH = _chaikin(_PALM)


def _palm(shape: HandShape) -> Slab:
    pts = np.column_stack(
        [_PALM_SMOOTH[:, 0] * shape.palm_width, _PALM_SMOOTH[:, 1], np.zeros(len(_PALM_SMOOTH))]
    )
    lines = [
        np.array([(x * shape.palm_width, y, _PALM_THICKNESS / 2) for x, y in ln], dtype=np.float64)
        for ln in _PALM_LINES
    ]
    return Slab(
        points=pts,
        normal=np.array([0.0, 0.0, 1.0]),
        thickness=_PALM_THICKNESS,
        cut_origin=np.zeros(3),
        cut_normal=np.array([0.0, 1.0, 0.0]),
        lines=lines,
    )


def forearm(
    shape: HandShape,
    bend_deg: float,
    sleeve_start: float,
    length: float = 1.7,
    sleeve_extra: float = 6.0,
    z: float = -0.08,
) -> list[Capsule]:
    """Forearm from the wrist crease down (flat-cut at the wrist), and a sleeve from ``sleeve_start``."""
    b = math.radians(bend_deg)
    d = np.array([math.sin(b), -math.cos(b), 0.0])
    r0, r1 = 0.145 * shape.forearm_width, 0.19 * shape.forearm_width
    a = np.array([0.0, 0.0, z])  # behind the visible face: its rounded top hides under the palm heel
    caps = [Capsule(a=a, b=a + d * length, ra=r0, rb=r1, hand=False)]
    if sleeve_start < length:
        frac = sleeve_start / length
        rs = r0 + (r1 - r0) * frac + 0.045
        caps.append(
            Capsule(
                a=a + d * sleeve_start,
                b=a + d * (length + sleeve_extra),
                ra=rs,
                rb=rs + 0.04,
                material="sleeve",
                hand=False,
                cap_a=False,
            )
        )
    return caps


def build_hand(
    pose: HandPose,
    shape: HandShape,
    sleeve_start: float = 0.6,
    forearm_length: float = 1.7,
    sleeve_extra: float = 6.0,
) -> HandGeometry:
    """The posed hand with forearm and sleeve, in hand-length units, wrist at the origin."""
    caps: list[Capsule] = []
    for k, name in enumerate(FINGERS):
        caps += _finger(name, pose.fingers[k], shape, k)
    caps += _thumb(pose, shape)
    # the back view turns z around: keep the forearm behind whichever face the camera sees
    fz = -0.08 if pose.view == "palm" else 0.08
    caps += forearm(shape, pose.forearm_bend_deg, sleeve_start, forearm_length, sleeve_extra, fz)
    geom = HandGeometry(caps, [_palm(shape)])
    frame = np.eye(3)
    if pose.handedness == "left":
        frame = np.diag([-1.0, 1.0, 1.0]) @ frame
    if pose.view == "back":
        frame = np.diag([-1.0, 1.0, -1.0]) @ frame
    geom = geom.transformed(frame)
    return geom.transformed(rotation(pose.roll_deg, pose.yaw_deg, pose.tilt_deg))


# ---------------------------------------------------------------------------------------------
# Pose table


def _ext(splay: float, flex: float = 4.0) -> FingerPose:
    return FingerPose(splay, flex, flex * 1.5, flex)


def _curl(splay: float = 0.0, tight: float = 1.0) -> FingerPose:
    return FingerPose(splay, 84.0 * tight, 102.0 * tight, 62.0 * tight)


_THUMB_OPEN = ((0.55, 0.72, 0.42), (0.72, 0.68, 0.12), (0.70, 0.71, -0.02))
_THUMB_OPEN_DORSAL = (0.55, -0.1, -0.8)
_THUMB_ACROSS = ((-0.10, 0.55, 0.83), (-0.86, 0.30, 0.42), (-0.97, 0.02, 0.22))
_THUMB_ACROSS_DORSAL = (0.0, 0.45, 0.9)
_THUMB_RESTING = ((0.30, 0.72, 0.55), (0.02, 0.90, 0.42), (-0.15, 0.93, 0.30))
_THUMB_UP = ((0.70, 0.50, 0.50), (0.95, 0.30, 0.10), (1.0, 0.12, -0.02))
_THUMB_UP_DORSAL = (0.0, 0.3, -1.0)


def base_pose(name: str, style: str = "realistic") -> HandPose:
    """The noiseless pose called ``name`` (a gesture of ``config.GESTURES`` or an ``OTHER_HAND_POSES``)."""
    if style not in STYLES:
        raise ValueError(f"unknown hand style {style!r}; expected one of {', '.join(STYLES)}")
    stylized = style == "stylized"
    if name == "fist":
        return HandPose(
            "fist",
            "right",
            "palm",
            (_curl(3), _curl(0), _curl(-3), _curl(-6)),
            # the thumb along the curled index (the fist people show a camera); laid across the
            # fingers it hides them, and the landmark model loses the hand
            _THUMB_ACROSS if stylized else _THUMB_RESTING,
            _THUMB_ACROSS_DORSAL,
        )
    if name == "palm":
        return HandPose(
            "palm",
            "right",
            "palm",
            (_ext(9), _ext(1), _ext(-7), _ext(-17)),
            _THUMB_OPEN,
            _THUMB_OPEN_DORSAL,
        )
    if name == "go":
        # left hand, back to the camera, turned so the index points to image left; thumb on top
        return HandPose(
            "go",
            "left",
            "back",
            (_ext(0, 3), _curl(0), _curl(-2), _curl(-5)),
            _THUMB_RESTING,
            _THUMB_ACROSS_DORSAL,
            roll_deg=90.0,
            # turned about the index so the curled fingers' backs face the camera a little, as a
            # pointing hand is held; seen exactly edge-on the landmark model does not find it
            yaw_deg=0.0 if stylized else -25.0,
        )
    if name == "v_shape":
        return HandPose(
            "v_shape",
            "left",
            "palm",
            (_ext(13), _ext(-11), _curl(-2), _curl(-5)),
            _THUMB_ACROSS,
            _THUMB_ACROSS_DORSAL,
        )
    if name == "little_finger":
        return HandPose(
            "little_finger",
            "left",
            "palm",
            (_curl(3), _curl(0), _curl(-3), _ext(-10, 5)),
            # the thumb rests along the curled index, as people hold it: a thumb laid across the
            # curled fingers hides them and the hand reads as a raised index seen from the back
            _THUMB_ACROSS if stylized else _THUMB_RESTING,
            _THUMB_ACROSS_DORSAL,
        )
    if name == "thumbs_up":
        return HandPose(
            "thumbs_up",
            "right",
            "palm",
            (_curl(3), _curl(0), _curl(-3), _curl(-6)),
            _THUMB_UP,
            _THUMB_UP_DORSAL,
            roll_deg=90.0,
        )
    if name == "one_finger":
        return HandPose(
            "one_finger",
            "right",
            "palm",
            (_ext(3), _curl(0), _curl(-3), _curl(-6)),
            _THUMB_ACROSS,
            _THUMB_ACROSS_DORSAL,
        )
    if name == "three_fingers":
        return HandPose(
            "three_fingers",
            "right",
            "palm",
            (_ext(10), _ext(0), _ext(-9), _curl(-6)),
            _THUMB_ACROSS,
            _THUMB_ACROSS_DORSAL,
        )
    if name == "ok_sign":
        return HandPose(
            "ok_sign",
            "right",
            "palm",
            (FingerPose(-4, 50, 75, 40), _ext(0, 6), _ext(-8, 6), _ext(-18, 6)),
            ((0.30, 0.75, 0.45), (0.0, 0.80, 0.60), (-0.20, 0.75, 0.60)),
            (1.0, 0.0, -0.3),
            yaw_deg=-55.0,
        )
    if name == "relaxed":
        return HandPose(
            "relaxed",
            "right",
            "palm",
            (
                FingerPose(6, 25, 35, 18),
                FingerPose(0, 30, 40, 20),
                FingerPose(-6, 35, 45, 22),
                FingerPose(-13, 40, 48, 25),
            ),
            ((0.45, 0.70, 0.55), (0.50, 0.75, 0.40), (0.50, 0.80, 0.30)),
            _THUMB_OPEN_DORSAL,
        )
    if name == "back_of_hand":
        return HandPose(
            "back_of_hand",
            "right",
            "back",
            (_ext(7), _ext(0), _ext(-6), _ext(-14)),
            _THUMB_OPEN,
            _THUMB_OPEN_DORSAL,
        )
    if name == "call":  # "call me": thumb and little finger out, the others curled
        return HandPose(
            "call",
            "right",
            "palm",
            (_curl(3), _curl(0), _curl(-3), _ext(-18, 5)),
            _THUMB_OPEN,
            _THUMB_OPEN_DORSAL,
        )
    if name == "rock":  # index and little finger up, thumb over the curled middle and ring
        return HandPose(
            "rock",
            "right",
            "palm",
            (_ext(8), _curl(0), _curl(-3), _ext(-14)),
            _THUMB_ACROSS,
            _THUMB_ACROSS_DORSAL,
        )
    if name == "thumbs_down":
        return HandPose(
            "thumbs_down",
            "right",
            "palm",
            (_curl(3), _curl(0), _curl(-3), _curl(-6)),
            _THUMB_UP,
            _THUMB_UP_DORSAL,
            roll_deg=-90.0,
        )
    if name == "four_fingers":  # four fingers up, the thumb folded across the palm
        return HandPose(
            "four_fingers",
            "right",
            "palm",
            (_ext(9), _ext(1), _ext(-7), _ext(-17)),
            _THUMB_ACROSS,
            _THUMB_ACROSS_DORSAL,
        )
    if name == "pinch":  # thumb and index tips together, the other fingers curled
        return HandPose(
            "pinch",
            "right",
            "palm",
            (FingerPose(-4, 50, 75, 40), _curl(0), _curl(-3), _curl(-6)),
            ((0.30, 0.75, 0.45), (0.0, 0.80, 0.60), (-0.20, 0.75, 0.60)),
            (1.0, 0.0, -0.3),
            yaw_deg=-40.0,
        )
    if name == "half_closed":  # every finger half way between open and a fist
        return HandPose(
            "half_closed",
            "right",
            "palm",
            (
                FingerPose(4, 50, 60, 35),
                FingerPose(0, 52, 62, 36),
                FingerPose(-4, 54, 64, 38),
                FingerPose(-8, 56, 66, 40),
            ),
            _THUMB_RESTING,
            _THUMB_ACROSS_DORSAL,
        )
    raise ValueError(f"unknown hand pose {name!r}")


def jittered_pose(
    name: str, rng: np.random.Generator, spread: float = 1.0, style: str = "realistic"
) -> HandPose:
    """``base_pose(name, style)`` with per-image jitter of splay, curl, thumb, yaw, tilt and wrist bend."""
    p = base_pose(name, style)
    fingers = []
    for f in p.fingers:
        curled = f.mcp_deg > 45
        if curled:  # curled fingers press against each other
            spl = f.splay_deg * float(rng.uniform(0.3, 1.0)) + float(rng.normal(0.0, 0.8 * spread))
        else:
            spl = f.splay_deg * float(rng.uniform(0.6, 1.35)) + float(rng.normal(0.0, 2.0 * spread))
        j = 7.0 if curled else 5.0
        fingers.append(
            FingerPose(
                spl,
                f.mcp_deg + float(rng.normal(0.0, j * spread)),
                max(0.0, f.pip_deg + float(rng.normal(0.0, j * spread))),
                max(0.0, f.dip_deg + float(rng.normal(0.0, j * spread))),
            )
        )
    thumb = tuple(
        (
            d[0] + float(rng.normal(0.0, 0.07 * spread)),
            d[1] + float(rng.normal(0.0, 0.07 * spread)),
            d[2] + float(rng.normal(0.0, 0.07 * spread)),
        )
        for d in p.thumb
    )
    if name == "relaxed":  # a relaxed hand: fingers half curled, neither open nor a fist
        k = float(rng.uniform(0.4, 1.6)) if style == "stylized" else float(rng.uniform(0.75, 1.3))
        fingers = [FingerPose(f.splay_deg, f.mcp_deg * k, f.pip_deg * k, f.dip_deg * k) for f in fingers]
    return HandPose(
        name=p.name,
        handedness=p.handedness,
        view=p.view,
        fingers=(fingers[0], fingers[1], fingers[2], fingers[3]),
        thumb=thumb,
        thumb_dorsal=p.thumb_dorsal,
        roll_deg=p.roll_deg,
        yaw_deg=p.yaw_deg + float(rng.uniform(-22.0, 22.0)),
        tilt_deg=p.tilt_deg + float(rng.uniform(-18.0, 18.0)),
        forearm_bend_deg=float(rng.uniform(-15.0, 15.0)),
    )


def random_shape(rng: np.random.Generator) -> HandShape:
    """Per-person proportions drawn from ``rng``."""
    base = float(rng.uniform(0.94, 1.06))
    lengths = tuple(base * float(rng.uniform(0.96, 1.04)) for _ in range(4))
    return HandShape(
        finger_length=(lengths[0], lengths[1], lengths[2], lengths[3]),
        thumb_length=float(rng.uniform(0.92, 1.08)),
        width=float(rng.uniform(0.88, 1.12)),
        palm_width=float(rng.uniform(0.95, 1.05)),
        forearm_width=float(rng.uniform(0.96, 1.08)),
    )
