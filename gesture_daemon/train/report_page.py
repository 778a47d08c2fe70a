"""An evaluation as one self-contained HTML page: recall against hand size, confusion, example tiles.

Owns: ``write_report_page``: recall per gesture against the hand's size in the frame (and against
the operator's distance when the dataset knows it) drawn by matplotlib as inline SVG, the confusion
table (other poses counted as ``none``), and tiles of missed gestures and false gestures (the frame
with the truth box in green and the recognizer's in red). Must not: run the recognizer or read a
dataset beyond loading the few frames it shows (``train.evaluate`` does the rest).
"""

from __future__ import annotations

import base64
import html
import itertools
from collections.abc import Callable
from pathlib import Path

import cv2
import numpy as np

from gesture_daemon.config import GESTURES
from gesture_daemon.review.page import offline_page
from gesture_daemon.review.plots import WIDTH_IN, to_svg
from gesture_daemon.train.evaluate import NONE, DatasetError, Evaluation, FrameResult

SIZE_EDGES_PX: tuple[float, ...] = (0, 20, 30, 45, 67, 100, 135, 200, 10_000)
"""Bins of the hand's height in pixels (67 px is a hand at about 1 m in 640x360, 27 px at 2.5 m)."""
DISTANCE_EDGES_M: tuple[float, ...] = (0.0, 0.5, 0.9144, 1.5, 2.0, 2.5, 3.5, 100.0)
MAX_TILES = 24
"""Frames shown per kind (misses, false gestures)."""
TILE_PX = 220


def _hand_px(r: FrameResult) -> float | None:
    boxes = [t.box for t in r.sample.objects if t.gesture == r.sample.gesture]
    return float(max(b[3] for b in boxes)) if boxes else None


def _distance(r: FrameResult) -> float | None:
    return r.sample.distance_m


def _recall_plot(ev: Evaluation, key: str) -> str | None:
    import matplotlib.pyplot as plt

    value: Callable[[FrameResult], float | None] = _hand_px
    edges, label = SIZE_EDGES_PX, "hand height in the frame, px"
    if key == "distance":
        value, edges, label = _distance, DISTANCE_EDGES_M, "operator distance, m"
    fig, ax = plt.subplots(figsize=(WIDTH_IN * 0.8, 3.2), dpi=100)
    drawn = False
    for g in GESTURES:
        rows = [(value(r), r.correct) for r in ev.gesture_results if r.sample.gesture == g]
        xs, ys, ns = [], [], []
        for lo, hi in itertools.pairwise(edges):
            hits = [c for v, c in rows if v is not None and lo <= v < hi]
            if hits:
                known = [v for v, _ in rows if v is not None and lo <= v < hi]
                xs.append(float(np.median(known)))
                ys.append(sum(hits) / len(hits))
                ns.append(len(hits))
        if xs:
            drawn = True
            ax.plot(xs, ys, "o-", label=f"{g} ({sum(ns)} frames)")
    if not drawn:
        plt.close(fig)
        return None
    ax.set_xlim(left=0)
    ax.set_ylim(-0.02, 1.02)
    ax.set_xlabel(label)
    ax.set_ylabel("recall")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, loc="lower right" if key == "size" else "lower left")
    fig.subplots_adjust(left=0.08, right=0.97, bottom=0.16, top=0.96)
    return to_svg(fig, f"recall-{key}")


def _confusion_table(ev: Evaluation) -> str:
    conf = ev.confusion()
    labels = conf["labels"]
    head = "".join(f"<th>{html.escape(lab)}</th>" for lab in labels)
    rows = []
    for i, (lab, row) in enumerate(zip(labels, conf["matrix"], strict=True)):
        total = sum(row) or 1
        cells = []
        for j, v in enumerate(row):
            rgb = "26,127,55" if i == j else "207,34,46"  # right in green, wrong in red
            cells.append(f'<td style="background: rgba({rgb},{v / total * 0.6:.2f})">{v}</td>')
        name = "none (other poses, no hand)" if lab == NONE else lab
        rows.append(f"<tr><th>{html.escape(name)}</th>{''.join(cells)}</tr>")
    return (
        f'<table class="marks" id="confusion"><tr><th>truth \\ predicted</th>{head}</tr>{"".join(rows)}</table>'
        f"<p>{conf['mislocated']} detections of a gesture frame were not on its hand (counted as none).</p>"
    )


def _tile(r: FrameResult) -> str:
    try:
        image = r.sample.load()
    except DatasetError:
        return ""
    for t in r.sample.objects:
        x, y, w, h = (int(v) for v in t.box)
        cv2.rectangle(image, (x, y), (x + w, y + h), (0, 200, 0), 2)
    if r.box is not None:
        x, y, w, h = (int(v) for v in r.box)
        cv2.rectangle(image, (x, y), (x + w, y + h), (0, 0, 230), 2)
    scale = TILE_PX / image.shape[1]
    small = cv2.resize(image, (TILE_PX, max(1, round(image.shape[0] * scale))), interpolation=cv2.INTER_AREA)
    ok, buf = cv2.imencode(".jpg", small, [cv2.IMWRITE_JPEG_QUALITY, 75])
    if not ok:
        return ""
    src = "data:image/jpeg;base64," + base64.b64encode(bytes(buf)).decode("ascii")
    said = r.output or "nothing"
    score = "" if r.score is None else f" {r.score:.2f}"
    caption = f"{r.sample.gesture} → {said}{score}: {r.sample.path.name}"
    return (
        f'<figure class="thumb"><img src="{src}" alt="{html.escape(caption)}">{html.escape(caption)}</figure>'
    )


def _tiles(results: list[FrameResult], element_id: str) -> str:
    tiles = "".join(_tile(r) for r in results[:MAX_TILES])
    more = f" (the first {MAX_TILES} of {len(results)})" if len(results) > MAX_TILES else ""
    return f'<p>{len(results)} frames{more}</p><div class="thumbs" id="{element_id}">{tiles}</div>'


def report_page(ev: Evaluation) -> str:
    """The page's text."""
    misses = [r for r in ev.gesture_results if not r.correct]
    false = [r for r in ev.results if r.output is not None and not r.correct]  # elsewhere, or another
    body = [f"<h1>Recognizer evaluation: {html.escape(ev.dataset or 'dataset')}</h1>"]
    body.append(
        f"<p>{len(ev.results)} frames: {len(ev.gesture_results)} with a gesture, {len(ev.free_results)} without.</p>"
    )
    for key, title in (("size", "Recall against hand size"), ("distance", "Recall against distance")):
        svg = _recall_plot(ev, key)
        if svg is not None:
            body.append(f'<figure class="plot" id="recall-by-{key}"><h2>{title}</h2>{svg}</figure>')
    body.append("<h2>Confusion (rows: truth, columns: what the recognizer said)</h2>" + _confusion_table(ev))
    body.append(
        "<h2>Missed gestures (green: truth, red: the recognizer's box)</h2>" + _tiles(misses, "misses")
    )
    body.append(
        "<h2>False gestures (a gesture said where there was none, off the hand, or another)</h2>"
        + _tiles(false, "false")
    )
    return offline_page("Recognizer evaluation", body)


def write_report_page(ev: Evaluation, out_dir: Path) -> Path:
    """Write ``report.html`` into ``out_dir``."""
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / "report.html"
    path.write_text(report_page(ev), encoding="utf-8")
    return path
