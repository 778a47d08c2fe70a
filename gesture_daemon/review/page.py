"""The flight review: one self-contained HTML page of a recorded flight.

Owns: ``build_review`` (a flight folder in, the page's text out) and ``write_review``: the header
(drone, duration, commands, failsafes, the config that flew), the lines saying what is missing,
the timeline with its table of marks, the thumbnails at each command, and the plots. Must not:
reference anything outside the page: every picture is inline (SVG, or JPEG as a ``data:`` URL),
there is no script, and a Content-Security-Policy forbids the browser any fetch.
"""

from __future__ import annotations

import base64
import collections
import html
import json
from pathlib import Path
from typing import Any

from gesture_daemon.errors import UserInputError
from gesture_daemon.review.flight_data import ReviewData, load_review_data
from gesture_daemon.review.plots import Plot, all_plots
from gesture_daemon.review.thumbnails import thumbnails

CSP = "default-src 'none'; img-src data:; style-src 'unsafe-inline'"
STYLE = """
body { font: 14px/1.4 system-ui, sans-serif; margin: 16px 24px; color: #24292f; max-width: 1140px; }
h1 { font-size: 20px; margin: 0 0 6px; } h2 { font-size: 16px; margin: 18px 0 4px; }
dl.header { display: grid; grid-template-columns: max-content 1fr; gap: 2px 14px; margin: 8px 0; }
dl.header dt { color: #57606a; } dl.header dd { margin: 0; }
.missing { background: #fff8c5; border: 1px solid #d4a72c; padding: 6px 10px; margin: 8px 0; }
figure.plot { margin: 6px 0 14px; } figure.plot svg { width: 100%; height: auto; }
figcaption { color: #57606a; font-size: 12px; }
table.marks { border-collapse: collapse; font-size: 12px; }
table.marks td, table.marks th { padding: 1px 8px; border-bottom: 1px solid #eaeef2; text-align: left; }
tr.failsafe td, tr.fault td { background: #fff8c5; } tr.refused td { color: #cf222e; }
.thumbs { display: flex; flex-wrap: wrap; gap: 8px; }
.thumbs figure { margin: 0; font-size: 12px; } .thumbs img { display: block; border: 1px solid #d0d7de; }
details pre { font-size: 11px; background: #f6f8fa; padding: 8px; overflow-x: auto; }
"""


def _e(value: Any) -> str:
    return html.escape(str(value), quote=True)


def _duration(seconds: float) -> str:
    m, s = divmod(round(seconds), 60)
    return f"{m} min {s:02d} s" if m else f"{seconds:.1f} s"


MODEL_NAMES = {"ardrone2": "Parrot AR.Drone 2.0", "tello": "DJI Tello"}


def _drone(drone: dict[str, Any], summary: dict[str, Any]) -> str:
    """The drone by its model, then where it was: ``DJI Tello, simulated (127.0.0.1)``."""
    model = drone.get("model")
    name = MODEL_NAMES.get(str(model), str(model) if model else "unknown model")
    where = str(drone.get("host", "unknown address"))
    if summary.get("simulator") is True:
        return f"{name}, simulated ({where})"
    return f"{name} at {where}"


def _header(data: ReviewData) -> str:
    s = data.summary
    settings = s.get("settings") if isinstance(s.get("settings"), dict) else {}
    drone = settings.get("drone", {}) if isinstance(settings, dict) else {}
    commands = collections.Counter(m.label for m in data.commands)
    refused = sum(1 for m in data.marks if m.lane == "refused")
    failsafes = [m for m in data.marks if m.lane == "failsafe"]
    rows = [
        ("flight", data.folder.name),
        ("drone", _drone(drone if isinstance(drone, dict) else {}, s)),
        ("started", s.get("started_utc", "unknown")),
        ("duration", _duration(data.duration_s)),
        ("commands", ", ".join(f"{k} ×{v}" for k, v in commands.items()) or "none"),
        ("refused", str(refused)),
        ("failsafes", ", ".join(f"{m.label} → {m.detail} at {m.t_s:.1f} s" for m in failsafes) or "none"),
        ("ended", f"{s.get('reason', 'unknown')} (exit code {s.get('exit_code', '?')})"),
        (
            "recorded",
            f"{len(data.frames)} video frames, {data.navdata_packets} navdata packets, "
            f"{len(data.classified)} recognizer results",
        ),
    ]
    items = "".join(f"<dt>{_e(k)}</dt><dd>{_e(v)}</dd>" for k, v in rows)
    return f'<dl class="header" id="header">{items}</dl>'


def _missing(data: ReviewData) -> str:
    if not data.missing:
        return ""
    lines = "".join(f"<li>{_e(line)}</li>" for line in data.missing)
    return f'<div class="missing" id="missing"><b>Partial flight:</b><ul>{lines}</ul></div>'


def _figure(plot: Plot) -> str:
    caption = f"<figcaption>{_e(plot.caption)}</figcaption>" if plot.caption else ""
    return (
        f'<figure class="plot" id="plot-{_e(plot.id)}" data-x-end-s="{plot.x_end_s:.3f}">'
        f"<h2>{_e(plot.title)}</h2>{plot.svg}{caption}</figure>"
    )


def _marks_table(data: ReviewData) -> str:
    rows = []
    for m in data.marks:
        if m.lane == "phase":
            continue
        until = "" if m.end_s is None else f"{m.end_s:.2f}"
        rows.append(
            f'<tr class="{_e(m.lane)}"><td>{m.t_s:.2f}</td><td>{until}</td><td>{_e(m.lane)}</td>'
            f"<td>{_e(m.label)}</td><td>{_e(m.detail)}</td></tr>"
        )
    if not rows:
        return "<p>No commands, failsafes or faults were recorded.</p>"
    head = "<tr><th>s</th><th>until</th><th>what</th><th></th><th>detail</th></tr>"
    return (
        f'<details id="marks"><summary>{len(rows)} marks</summary>'
        f'<table class="marks">{head}{"".join(rows)}</table></details>'
    )


def _thumbs(data: ReviewData) -> str:
    if not data.commands:
        return ""
    if not data.has_video:
        return "<p>No video: no pictures of the commands.</p>"
    shots = thumbnails(
        data.folder / "video.mp4",
        [float(t) for t in data.frames.t],
        [float(p) for p in data.frames.columns["pts_ms"]],
        [m.t_s for m in data.commands],
    )
    by_t = {s.t_s: s for s in shots}
    tiles = []
    for m in data.commands:
        shot = by_t.get(m.t_s)
        if shot is None or not shot.jpeg:
            continue
        src = "data:image/jpeg;base64," + base64.b64encode(shot.jpeg).decode("ascii")
        tiles.append(
            f'<figure class="thumb"><img src="{src}" alt="{_e(m.label)}">'
            f"{m.t_s:.1f} s {_e(m.label)} {_e(m.detail)}</figure>"
        )
    return f'<h2>Video at each command</h2><div class="thumbs" id="thumbnails">{"".join(tiles)}</div>'


def _config(data: ReviewData) -> str:
    settings = data.summary.get("settings")
    if not isinstance(settings, dict):
        return ""
    text = json.dumps(settings, indent=1, default=str)
    return f'<details id="config"><summary>The config that flew</summary><pre>{_e(text)}</pre></details>'


def build_review(folder: Path) -> str:
    """The review page of the flight in ``folder`` (``NotAFlightError`` for a folder that is not one)."""
    data = load_review_data(folder)
    plots = all_plots(data)
    timeline, rest = plots[0], plots[1:]
    body = [
        f"<h1>Flight review: {_e(folder.name)}</h1>",
        _header(data),
        _missing(data),
        _config(data),
        _figure(timeline),
        _marks_table(data),
        _thumbs(data),
        *(_figure(p) for p in rest),
    ]
    return offline_page(f"Flight review {folder.name}", body)


def offline_page(title: str, body: list[str]) -> str:
    """A whole page around ``body``: the shared style, and the policy that forbids any fetch."""
    return (
        '<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
        f'<meta http-equiv="Content-Security-Policy" content="{CSP}">'
        f"<title>{_e(title)}</title><style>{STYLE}</style></head>"
        f"<body>{''.join(body)}</body></html>\n"
    )


def write_review(folder: Path, out: Path) -> Path:
    """Build the review of ``folder`` into ``out``; a path that cannot be written is a ``UserInputError``."""
    text = build_review(folder)
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(text, encoding="utf-8")
    except OSError as err:
        raise UserInputError(f"--out {out}: cannot write ({err.strerror})") from None
    return out
