"""The review's plots, drawn by matplotlib as SVG text to inline in the page.

Owns: one function per plot (the timeline, altitude, battery, operator, motion, gestures, latency,
link), each returning a ``Plot`` (an id, a title, the SVG, a caption), all on the same time axis.
Must not: read files or write them (``review.flight_data`` reads, ``review.page`` writes).

The SVG keeps its text as text (``svg.fonttype: none``) and gives the timeline's marks ids
(``failsafe-0``, ``command-3``...) so a browser, or a test, finds them. Long series are thinned to
a few thousand points per line (min and max per bucket, so spikes stay).
"""

from __future__ import annotations

import io
import itertools
import math
import re
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.text import Text
from matplotlib.transforms import Affine2D

from gesture_daemon.review.flight_data import ReviewData

WIDTH_IN = 11.0
MAX_POINTS = 3000
"""Points kept per drawn line (a 10-minute flight at 30 frames/s has 18,000 frames)."""
MAX_LABELS = 40
"""Timeline marks labelled in the plot; with more, the table under it names them."""
_METADATA = re.compile(r"<metadata>.*?</metadata>\s*", re.DOTALL)
LANES = ("phase", "command", "refused", "failsafe", "fault", "picture")
LANE_COLOURS = {
    "command": "#1a7f37",
    "refused": "#cf222e",
    "failsafe": "#d4a72c",
    "fault": "#8250df",
    "picture": "#0969da",
}
PHASE_COLOURS = {
    "landed": "#d0d7de",
    "taking_off": "#a5d6ff",
    "flying": "#54aeff",
    "landing": "#ffb77c",
    "emergency": "#ff8182",
}


@dataclass(frozen=True)
class Plot:
    """One drawn plot, ready to inline."""

    id: str
    title: str
    svg: str
    caption: str = ""
    x_end_s: float = 0.0
    """The time axis runs from 0 to this."""


def _thin(t: np.ndarray, y: np.ndarray, n: int = MAX_POINTS) -> tuple[np.ndarray, np.ndarray]:
    """At most about ``n`` points: each bucket's minimum and maximum, in time order."""
    if len(t) <= n:
        return t, y
    buckets = max(1, n // 2)
    edges = np.linspace(0, len(t), buckets + 1).astype(int)
    keep: list[int] = []
    for a, b in itertools.pairwise(edges):
        if b <= a:
            continue
        seg = y[a:b]
        if np.all(np.isnan(seg)):
            keep.append(a)
            continue
        i, j = a + int(np.nanargmin(seg)), a + int(np.nanargmax(seg))
        keep.extend(sorted({i, j}))
    idx = np.array(keep, dtype=int)
    return t[idx], y[idx]


def _figure(height_in: float) -> tuple[Figure, Axes]:
    fig, ax = plt.subplots(figsize=(WIDTH_IN, height_in), dpi=100)
    return fig, ax


def _x_end(data: ReviewData) -> float:
    return max(1.0, data.duration_s)


def _finish(fig: Figure, ax: Axes, data: ReviewData, ylabel: str) -> None:
    ax.set_xlim(0, _x_end(data))
    ax.set_ylabel(ylabel)
    ax.grid(True, alpha=0.3)
    ax.set_xlabel("seconds since the recording started")
    # the same margins on every plot, so their time axes line up on the page
    fig.subplots_adjust(left=0.08, right=0.92, bottom=0.2, top=0.95)


def to_svg(fig: Figure, salt: str) -> str:
    """``fig`` as SVG text to inline in a page (ids made unique by ``salt``); the figure is closed."""
    buf = io.StringIO()
    with plt.rc_context({"svg.fonttype": "none", "svg.hashsalt": salt}):
        fig.savefig(buf, format="svg", metadata={"Date": None, "Creator": None})
    plt.close(fig)
    text = buf.getvalue()
    text = text[text.index("<svg") :]  # the XML prolog and DOCTYPE do not belong inside HTML
    return _METADATA.sub("", text, count=1)  # the RDF block names URLs, and says nothing here


def _nothing(ax: Axes, why: str) -> None:
    ax.text(0.5, 0.5, why, transform=ax.transAxes, ha="center", va="center", color="#57606a")


LABEL_NUDGES_PX = (0, 11, -11, 22)
"""Vertical nudges (pixels) a timeline label may take to clear the labels already placed; a label
that clears none of them is left out of the plot (the table under it names every mark)."""


def _ink(lane: str) -> tuple[float, float, float]:
    """A label's colour: its lane's, darkened to read as text, so a nudged label still says its lane."""
    r, g, b = matplotlib.colors.to_rgb(LANE_COLOURS[lane])
    return (r * 0.7, g * 0.7, b * 0.7)


def _place_labels(fig: Figure, ax: Axes, fixed: list[Text], labels: list[Text]) -> None:
    """Keep ``labels`` from overlapping each other, ``fixed`` text (the phase names) and the plot's
    right edge: each in time order takes the first nudge that clears what is placed, else hides."""
    renderer = fig.canvas.get_renderer()  # type: ignore[attr-defined]
    right = ax.get_window_extent(renderer).x1
    placed = [t.get_window_extent(renderer) for t in fixed if t.get_visible()]
    for text in sorted(labels, key=lambda t: float(t.get_position()[0])):
        base = text.get_transform()
        for dy in LABEL_NUDGES_PX:
            text.set_transform(base + Affine2D().translate(0, dy))
            box = text.get_window_extent(renderer).padded(1.5)
            if box.x1 <= right and not any(box.overlaps(other) for other in placed):
                placed.append(box)
                break
        else:
            text.set_transform(base)
            text.set_visible(False)


def timeline_figure(data: ReviewData) -> tuple[Figure, list[Text]]:
    """The timeline drawn, with its mark labels (the hidden ones too: ``get_visible`` says)."""
    fig, ax = _figure(2.8)
    rows = {lane: len(LANES) - 1 - i for i, lane in enumerate(LANES)}
    counts: dict[str, int] = {}
    labelled = sum(1 for m in data.marks if m.lane != "phase") <= MAX_LABELS
    names: list[Text] = []
    labels: list[Text] = []
    for m in data.marks:
        y = rows[m.lane]
        n = counts.get(m.lane, 0)
        counts[m.lane] = n + 1
        gid = f"{m.lane}-{n}"
        if m.lane == "phase":
            width = max(0.05, (m.end_s or m.t_s) - m.t_s)
            bar = ax.broken_barh(
                [(m.t_s, width)], (y - 0.4, 0.8), color=PHASE_COLOURS.get(m.label, "#eaeef2")
            )
            bar.set_gid(gid)
            if width > data.duration_s / 25:
                names.append(ax.text(m.t_s + width / 2, y, m.label, ha="center", va="center", fontsize=7))
        elif m.end_s is not None:
            # see-through with an edge, so that two spans of one lane that overlap both show
            bar = ax.broken_barh(
                [(m.t_s, max(0.2, m.end_s - m.t_s))],
                (y - 0.35, 0.7),
                facecolor=LANE_COLOURS[m.lane],
                edgecolor=LANE_COLOURS[m.lane],
                alpha=0.6,
            )
            bar.set_gid(gid)
            if labelled:
                text = f"{m.label}: {m.detail}" if m.detail else m.label
                labels.append(
                    ax.text(
                        m.t_s, y + 0.38, text, fontsize=7, va="bottom", color=_ink(m.lane), gid=f"label-{gid}"
                    )
                )
        else:
            marker = "x" if m.lane in ("refused", "fault") else "v"
            (line,) = ax.plot([m.t_s], [y], marker, color=LANE_COLOURS[m.lane], markersize=8)
            line.set_gid(gid)
            if labelled:
                labels.append(
                    ax.text(
                        m.t_s,
                        y + 0.3,
                        m.label,
                        fontsize=7,
                        va="bottom",
                        color=_ink(m.lane),
                        gid=f"label-{gid}",
                    )
                )
    ax.set_yticks(list(rows.values()), list(rows.keys()))
    ax.set_ylim(-0.7, len(LANES) - 0.1)
    ax.patch.set_gid("timeline-axes")  # its rectangle is the time axis, from 0 to x_end_s
    _finish(fig, ax, data, "")
    _place_labels(fig, ax, names, labels)
    return fig, labels


def timeline(data: ReviewData) -> Plot:
    fig, _labels = timeline_figure(data)
    caption = (
        "flight phases, accepted and refused commands, failsafes (from trigger to clear), faults, pictures"
        "; a label that would cover another is left out (the table below names every mark)"
    )
    return Plot("timeline", "Timeline", to_svg(fig, "timeline"), caption, _x_end(data))


def _lines(
    data: ReviewData,
    pid: str,
    title: str,
    ylabel: str,
    t: np.ndarray,
    columns: dict[str, np.ndarray],
    empty: str,
    caption: str = "",
) -> Plot:
    fig, ax = _figure(2.2)
    if len(t) == 0:
        _nothing(ax, empty)
    for name, y in columns.items():
        tt, yy = _thin(t, y)
        ax.plot(tt, yy, linewidth=1.0, label=name)
    if len(columns) > 1 and len(t):
        ax.legend(loc="upper right", fontsize=8)
    _finish(fig, ax, data, ylabel)
    return Plot(pid, title, to_svg(fig, pid), caption)


def _line(ax: Axes, t: np.ndarray, y: np.ndarray, label: str, empty: str, colour: str | None = None) -> bool:
    """``y`` against ``t`` on the left axis with a legend; ``empty`` said instead when there is none.
    Each value holds since the sample before (a gap is as long as the wait that ends at ``t``)."""
    if not len(t):
        _nothing(ax, empty)
        return False
    tt, yy = _thin(t, y)
    ax.plot(tt, yy, linewidth=0.8, color=colour, label=label, drawstyle="steps-pre")
    ax.legend(loc="upper left", fontsize=8)
    return True


def _right(ax: Axes, ylabel: str, draw: Callable[[Axes], object], from_zero: bool = True) -> None:
    """A second series on a right-hand axis, with its legend."""
    other = ax.twinx()
    draw(other)
    other.set_ylabel(ylabel)
    if from_zero:
        other.set_ylim(bottom=0)
    other.legend(loc="upper right", fontsize=8)


def altitude(data: ReviewData) -> Plot:
    n = data.navdata
    cols = {"altitude": n.columns["altitude_m"]} if len(n) else {}
    return _lines(data, "altitude", "Altitude", "m", n.t, cols, "no navdata")


def battery(data: ReviewData) -> Plot:
    n = data.navdata
    cols = {"battery": n.columns["battery_pct"]} if len(n) else {}
    return _lines(data, "battery", "Battery", "%", n.t, cols, "no navdata")


def motion(data: ReviewData) -> Plot:
    n = data.navdata
    fig, ax = _figure(2.4)
    if not len(n):
        _nothing(ax, "no navdata")
    else:
        for key in ("vx_m_s", "vy_m_s", "vz_m_s"):
            tt, yy = _thin(n.t, n.columns[key])
            ax.plot(tt, yy, linewidth=1.0, label=key.removesuffix("_m_s"))
        ax.legend(loc="upper left", fontsize=8)
        tt, yy = _thin(n.t, n.columns["yaw_rate_deg_s"])
        yaw: dict[str, Any] = {"linewidth": 0.8, "color": "#8250df", "alpha": 0.7, "label": "yaw rate"}
        _right(ax, "yaw rate, °/s", lambda a: a.plot(tt, yy, **yaw), from_zero=False)
    _finish(fig, ax, data, "velocity, m/s")
    return Plot("motion", "Velocities and yaw rate", to_svg(fig, "motion"), "from the drone's navdata")


def operator(data: ReviewData) -> Plot:
    c = data.classified
    fig, ax = _figure(2.2)
    if not len(c) or np.all(np.isnan(c.columns["distance_m"])):
        _nothing(ax, "no hand seen" if len(c) else "no recognizer results")
    else:
        # lines broken where no hand was seen (NaN), thinned: dots would cost a mark per frame
        distance, bearing = c.columns["distance_m"], c.columns["bearing_deg"]
        ax.plot(*_thin(c.t, distance), linewidth=1.2, color="#0969da", label="distance")
        ax.legend(loc="upper left", fontsize=8)
        style: dict[str, Any] = {"linewidth": 1.0, "color": "#bc4c00", "label": "bearing"}
        _right(ax, "bearing, ° (right +)", lambda a: a.plot(*_thin(c.t, bearing), **style), from_zero=False)
    _finish(fig, ax, data, "distance, m")
    caption = "estimated from the hand the recognizer found in each frame"
    return Plot("operator", "Operator distance and bearing", to_svg(fig, "operator"), caption)


def _runs(t: np.ndarray, values: list[str | None], end: float) -> dict[str, list[tuple[float, float]]]:
    """Contiguous stretches of the same gesture, as ``(start, width)`` per gesture."""
    out: dict[str, list[tuple[float, float]]] = {}
    start = 0
    for i in range(1, len(values) + 1):
        if i < len(values) and values[i] == values[start]:
            continue
        g = values[start]
        if g is not None:
            stop = t[i] if i < len(t) else min(end, t[-1] + 0.1)
            out.setdefault(g, []).append((float(t[start]), max(0.03, float(stop - t[start]))))
        start = i
    return out


def gestures(data: ReviewData) -> Plot:
    c = data.classified
    fig, ax = _figure(2.2)
    if not len(c):
        _nothing(ax, "no recognizer results")
    else:
        runs = _runs(c.t, data.gestures, data.duration_s)
        cmap = plt.get_cmap("tab10")
        for i, (g, spans) in enumerate(sorted(runs.items())):
            ax.broken_barh(spans, (1.05, 0.2), color=cmap(i % 10), label=g)
        tt, yy = _thin(c.t, np.nan_to_num(c.columns["score"], nan=0.0))
        ax.plot(tt, yy, linewidth=0.8, color="#24292f", label="score")
        ax.set_ylim(0, 1.75)  # the legend's row above the strip
        ax.set_yticks([0, 0.5, 1.0])
        ax.legend(loc="upper left", fontsize=7, ncol=min(9, len(runs) + 1))
    _finish(fig, ax, data, "score")
    caption = "the gesture recognized in each frame (coloured strip) and its score (0 where no hand)"
    return Plot("gestures", "Recognized gesture per frame", to_svg(fig, "gestures"), caption)


def latency(data: ReviewData) -> Plot:
    c, f = data.classified, data.frames
    fig, ax = _figure(2.2)
    latency_ms = c.columns["latency_s"] * 1000.0 if len(c) else c.t
    if data.summary.get("lockstep") is True:
        # The simulator's clock stood still while each frame was recognized: no real latency.
        _nothing(
            ax,
            "a lockstep flight: the clock stood while each frame was recognized, so there is no real latency to show",
        )
    elif _line(ax, c.t, latency_ms, "frame to result, ms", "no recognizer results"):
        ax.set_ylim(bottom=0)
    if len(f) > 1:
        lost = np.maximum(0.0, np.diff(f.columns["frame_number"]) - 1)
        at, n = f.t[1:][lost > 0], lost[lost > 0]
        _right(ax, "frames lost", lambda a: a.bar(at, n, width=0.3, color="#cf222e", label="frames lost"))
    _finish(fig, ax, data, "ms")
    caption = "a frame's arrival to its recognizer result (when the pilot gets it); gaps in frame numbers"
    return Plot("latency", "Frame-to-decision latency and dropped frames", to_svg(fig, "latency"), caption)


def link(data: ReviewData) -> Plot:
    g, f = data.navdata_gaps, data.frames
    fig, ax = _figure(2.2)
    gaps_ms = g.columns["gap_s"] * 1000.0 if len(g) else g.t
    if _line(ax, g.t, gaps_ms, "navdata gap, ms", "no navdata", "#0969da"):
        ax.set_yscale("log")
    if len(f):
        bins = np.arange(0.0, math.ceil(_x_end(data)) + 1.0)
        counts, edges = np.histogram(f.t, bins=bins)
        _right(
            ax,
            "frames/s",
            lambda a: a.step(
                edges[:-1], counts, where="post", color="#1a7f37", linewidth=0.8, label="video frames/s"
            ),
        )
    _finish(fig, ax, data, "ms")
    caption = "time between navdata packets; video frames per second"
    return Plot("link", "Link health", to_svg(fig, "link"), caption)


PLOTS: tuple[Callable[[ReviewData], Plot], ...] = (
    timeline,
    altitude,
    battery,
    operator,
    motion,
    gestures,
    latency,
    link,
)


def all_plots(data: ReviewData) -> list[Plot]:
    return [draw(data) for draw in PLOTS]
