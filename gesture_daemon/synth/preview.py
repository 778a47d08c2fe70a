"""Contact sheets: one rendered example per gesture (and an empty scene) under each of the 8 conditions.

Owns: laying out rendered scenes in a labelled grid with their truth boxes drawn, and writing it as
PNG. Must not: render anything itself beyond calling ``render_scene``, or write datasets.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import cv2
import numpy as np

from gesture_daemon.config import GESTURES
from gesture_daemon.errors import UserInputError
from gesture_daemon.synth.dataset import ALL_CONDITIONS, Condition
from gesture_daemon.synth.render import FAR_RANGE_M, NEAR_RANGE_M, SceneSpec, render_scene

ROWS: tuple[str, ...] = (*GESTURES, "other", "none")


def _label(img: np.ndarray, text: str, org: tuple[int, int], scale: float = 0.4) -> None:
    cv2.putText(img, text, org, cv2.FONT_HERSHEY_SIMPLEX, scale, (255, 255, 255), 1, cv2.LINE_AA)


def contact_sheet(
    seed: int = 0,
    size: tuple[int, int] = (640, 360),
    cell_width: int = 200,
    rows: Sequence[str] = ROWS,
    conditions: Sequence[Condition] = ALL_CONDITIONS,
    near_m: float = 0.6,
    far_m: float = 1.6,
) -> np.ndarray:
    """A BGR grid: a row per gesture (plus ``other`` and ``none``), a column per condition, boxes in green.

    Other scenes draw the subject's box in orange (it is not a positive).
    """
    if not NEAR_RANGE_M[0] <= near_m <= NEAR_RANGE_M[1] or not FAR_RANGE_M[0] <= far_m <= FAR_RANGE_M[1]:
        raise UserInputError("preview distances must lie in the near and far ranges")
    w, h = size
    cw = cell_width
    ch = max(8, round(cell_width * h / w))
    label_w, header_h = 96, 34
    sheet = np.full((header_h + ch * len(rows), label_w + cw * len(conditions), 3), 32, dtype=np.uint8)
    for c, cond in enumerate(conditions):
        x = label_w + c * cw
        _label(sheet, cond.lighting, (x + 4, 12), 0.38)
        _label(sheet, f"{cond.background}, {cond.distance}", (x + 4, 27), 0.38)
    for r, gesture in enumerate(rows):
        y = header_h + r * ch
        _label(sheet, gesture, (4, y + ch // 2 + 4), 0.4)
        for c, cond in enumerate(conditions):
            d = near_m if cond.distance == "near" else far_m
            spec = SceneSpec(
                gesture=gesture,
                lighting=cond.lighting,
                background=cond.background,
                distance_m=d,
                seed=seed * 1000 + r * 16 + c,
                size=size,
            )
            scene = render_scene(spec)
            img = scene.image.copy()
            box = scene.box
            color = (0, 255, 0)
            if box is None and scene.truth.subject_box is not None and gesture == "other":
                box = scene.truth.subject_box
                color = (0, 160, 255)
            if box is not None:
                bx, by, bw, bh = box
                t = max(1, round(w / cw))
                cv2.rectangle(img, (bx, by), (bx + bw - 1, by + bh - 1), color, t)
            cell = cv2.resize(img, (cw, ch), interpolation=cv2.INTER_AREA)
            if gesture == "other" and scene.truth.pose:
                _label(cell, scene.truth.pose, (3, ch - 5), 0.33)
            sheet[y : y + ch, label_w + c * cw : label_w + (c + 1) * cw] = cell
    return sheet


def write_contact_sheet(
    path: Path | str,
    seed: int = 0,
    size: tuple[int, int] = (640, 360),
    cell_width: int = 200,
    conditions: Sequence[Condition] = ALL_CONDITIONS,
) -> Path:
    """Render :func:`contact_sheet` and save it as PNG (maximum compression)."""
    p = Path(path)
    sheet = contact_sheet(seed=seed, size=size, cell_width=cell_width, conditions=conditions)
    if not cv2.imwrite(str(p), sheet, [cv2.IMWRITE_PNG_COMPRESSION, 9]):
        raise UserInputError(f"cannot write the contact sheet to {p}")
    return p
