"""Reports of an evaluation: the text table, the Markdown report and PNG figures.

Owns: turning ``Evaluation.to_json()`` output into a printable Table 2, a Markdown report and two
PNG figures (heat map of the table, confusion matrix) drawn with OpenCV and numpy only.
Must not: run the recognizer or read datasets (``train.evaluate`` does that).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import cv2
import numpy as np

from gesture_daemon.config import GESTURES

CONDITIONS: tuple[tuple[str, str, str], ...] = tuple(
    (light, bg, band)
    for light in ("dim", "well")
    for bg in ("cluttered", "clear")
    for band in ("lt3ft", "gt3ft")
)
_BAND_TEXT = {"lt3ft": "<3ft", "gt3ft": ">3ft"}


def _fmt(v: float | None, digits: int = 2) -> str:
    return "-" if v is None else f"{v:.{digits}f}"


def condition_name(light: str, bg: str, band: str) -> str:
    return f"{light}/{bg}/{_BAND_TEXT[band]}"


def _cell(data: dict[str, Any], g: str, light: str, bg: str, band: str) -> dict[str, Any] | None:
    for c in data["cells"]:
        if (c["gesture"], c["lighting"], c["background"], c["distance"]) == (g, light, bg, band):
            return c
    return None


def has_conditions(data: dict[str, Any]) -> bool:
    return any(c["n"] for c in data["cells"])


def table2_text(data: dict[str, Any]) -> str:
    """Table 2 as aligned text: our accuracy (n) and the paper's figure per cell."""
    lines = [
        "Table 2: per-frame accuracy per gesture and condition; [paper] is the paper's mean for that "
        "distance band (it gives no per-cell figures)",
    ]
    head = f"{'gesture':<14}" + "".join(f"{condition_name(*c):>24}" for c in CONDITIONS)
    lines.append(head)
    for g in GESTURES:
        row = f"{g:<14}"
        for light, bg, band in CONDITIONS:
            c = _cell(data, g, light, bg, band)
            if c is None or not c["n"]:
                row += f"{'-':>24}"
            else:
                text = f"{_fmt(c['accuracy'])} ({c['n']}) [{_fmt(c['paper'])}]"
                row += f"{text:>24}"
        lines.append(row)
    return "\n".join(lines)


def summary_text(data: dict[str, Any]) -> str:
    """Everything printed by ``gesture-daemon evaluate``."""
    out = [
        f"dataset: {data.get('dataset', '')}  frames: {data['frames']} "
        f"(gesture {data['gesture_frames']}, gesture-free {data['gesture_free_frames']})"
    ]
    if has_conditions(data):
        out.append(table2_text(data))
        bm = data["band_means"]
        out.append(
            f"mean within 3 ft: {_fmt(bm['lt3ft'])} (paper 0.90); beyond 3 ft: {_fmt(bm['gt3ft'])} (paper 0.71)"
        )
    fp = data["false_positives_per_1000"]
    out.append(f"false positives per 1,000 gesture-free frames: {_fmt(fp['all'], 1)} (n={fp['n']})")
    for c in fp["conditions"]:
        out.append(f"  {c['lighting']}/{c['background']}: {_fmt(c['per_1000'], 1)} (n={c['n']})")
    out.append("per gesture:")
    for g, s in data["per_gesture"].items():
        out.append(
            f"  {g:<14} recall {_fmt(s['recall'])}  precision {_fmt(s['precision'])}  (n={s['n']}, "
            f"detections={s['detections']})"
        )
    out.append(confusion_text(data))
    if data.get("other_poses"):
        out.append(other_poses_text(data))
    de = data["distance_error"]
    out.append(
        f"distance error (relative): median {_fmt(de['median_rel'], 3)}, p90 {_fmt(de['p90_rel'], 3)}, "
        f"median signed {_fmt(de['median_signed_rel'], 3)} (n={de['n']})"
    )
    f = data["fps"]
    out.append(
        f"speed: {_fmt(f['fps'], 1)} frames/s, p50 {_fmt(f['p50_ms'], 1)} ms, p95 {_fmt(f['p95_ms'], 1)} ms"
    )
    return "\n".join(out)


def confusion_text(data: dict[str, Any]) -> str:
    conf = data["confusion"]
    labels = conf["labels"]
    lines = [
        "confusion (rows truth, columns predicted):",
        " " * 14 + "".join(f"{lab[:8]:>9}" for lab in labels),
    ]
    for lab, row in zip(labels, conf["matrix"]):
        lines.append(f"{lab:<14}" + "".join(f"{v:>9}" for v in row))
    lines.append(f"right gesture in the wrong place (counted as none): {conf['mislocated']}")
    return "\n".join(lines)


def other_poses_text(data: dict[str, Any]) -> str:
    """The other poses (none of the five) shown on gesture-free frames, and what each was read as."""
    labels = data["confusion"]["labels"]
    lines = [
        "other poses (rows the pose shown, columns read as):",
        " " * 20 + "".join(f"{lab[:8]:>9}" for lab in labels) + "    false",
    ]
    for pose, row in data["other_poses"].items():
        cells = "".join(f"{row['read_as'].get(lab, 0):>9}" for lab in labels)
        lines.append(f"{pose[:20]:<20}{cells}  {100 * row['false_rate']:6.1f} %")
    return "\n".join(lines)


def markdown_report(data: dict[str, Any], figures: dict[str, str]) -> str:
    """The Markdown report, linking the PNG figures by file name."""
    md = [
        "# Recognizer evaluation",
        "",
        f"Dataset: `{data.get('dataset', '')}`; frames: {data['frames']} "
        f"({data['gesture_frames']} with a gesture, {data['gesture_free_frames']} gesture-free).",
        "",
        f"A frame is correct when {data['match_rule']}; a gesture-free frame when nothing is reported.",
        "",
    ]
    if has_conditions(data):
        md += [
            "## Table 2: per-frame accuracy",
            "",
            "Each cell: our accuracy (frames) / the paper's figure. The paper reports only means "
            "(0.90 within 3 ft, 0.71 beyond, 0.95 in its best scene), so the paper column is its mean "
            "for that distance band.",
            "",
        ]
        md.append("| gesture | " + " | ".join(condition_name(*c) for c in CONDITIONS) + " |")
        md.append("|---" * (len(CONDITIONS) + 1) + "|")
        for g in GESTURES:
            cells = []
            for light, bg, band in CONDITIONS:
                c = _cell(data, g, light, bg, band)
                if c is None or not c["n"]:
                    cells.append("-")
                else:
                    cells.append(f"{_fmt(c['accuracy'])} ({c['n']}) / {_fmt(c['paper'])}")
            md.append(f"| {g} | " + " | ".join(cells) + " |")
        bm = data["band_means"]
        md += [
            "",
            f"Mean within 3 ft: **{_fmt(bm['lt3ft'])}** (paper 0.90); beyond 3 ft: "
            f"**{_fmt(bm['gt3ft'])}** (paper 0.71).",
            "",
        ]
        if "table2" in figures:
            md += [f"![Table 2 heat map]({figures['table2']})", ""]
    fp = data["false_positives_per_1000"]
    md += [
        "## False positives",
        "",
        f"Per 1,000 gesture-free frames: **{_fmt(fp['all'], 1)}** (n={fp['n']}).",
        "",
    ]
    if fp["conditions"]:
        md += ["| lighting | background | per 1,000 | frames |", "|---|---|---|---|"]
        md += [
            f"| {c['lighting']} | {c['background']} | {_fmt(c['per_1000'], 1)} | {c['n']} |"
            for c in fp["conditions"]
        ]
        md.append("")
    md += [
        "## Per gesture",
        "",
        "| gesture | frames | recall | precision | detections |",
        "|---|---|---|---|---|",
    ]
    for g, s in data["per_gesture"].items():
        md.append(f"| {g} | {s['n']} | {_fmt(s['recall'])} | {_fmt(s['precision'])} | {s['detections']} |")
    conf = data["confusion"]
    md += [
        "",
        "## Confusion matrix",
        "",
        "Rows: truth; columns: predicted.",
        "",
        "| truth \\ predicted | " + " | ".join(conf["labels"]) + " |",
        "|---" * (len(conf["labels"]) + 1) + "|",
    ]
    for lab, row in zip(conf["labels"], conf["matrix"]):
        md.append(f"| {lab} | " + " | ".join(str(v) for v in row) + " |")
    md += ["", f"Right gesture in the wrong place (counted as none): {conf['mislocated']}.", ""]
    if "confusion" in figures:
        md += [f"![Confusion matrix]({figures['confusion']})", ""]
    if data.get("per_session"):
        md += [
            "## Per recording session",
            "",
            "| session | gesture | accuracy | frames |",
            "|---|---|---|---|",
        ]
        for s, d in data["per_session"].items():
            for g, c in d.items():
                md.append(f"| {s} | {g} | {_fmt(c['accuracy'])} | {c['n']} |")
        md.append("")
    de = data["distance_error"]
    f = data["fps"]
    md += [
        "## Distance estimate",
        "",
        f"Relative error over correct frames with a known distance (n={de['n']}): "
        f"median {_fmt(de['median_rel'], 3)}, p90 {_fmt(de['p90_rel'], 3)}, median signed "
        f"{_fmt(de['median_signed_rel'], 3)}.",
        "",
        "## Speed",
        "",
        f"{_fmt(f['fps'], 1)} frames/s (one frame at a time, full search), p50 {_fmt(f['p50_ms'], 1)} ms, "
        f"p95 {_fmt(f['p95_ms'], 1)} ms over {f['frames']} frames.",
        "",
    ]
    return "\n".join(md)


def _colour(v: float | None) -> tuple[int, int, int]:
    """Red (0) through yellow to green (1), BGR; grey for no data."""
    if v is None:
        return (200, 200, 200)
    v = min(1.0, max(0.0, v))
    if v < 0.5:
        return (40, int(80 + 350 * v), 230)
    return (40, 230, int(230 - 380 * (v - 0.5)))


def _text(
    img: np.ndarray, s: str, x: int, y: int, scale: float = 0.45, colour: tuple[int, int, int] = (0, 0, 0)
) -> None:
    cv2.putText(img, s, (x, y), cv2.FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv2.LINE_AA)


def heatmap_png(data: dict[str, Any]) -> np.ndarray:
    """Table 2 as a heat map: rows gestures, columns the eight conditions; paper figure underneath."""
    cw, ch, left, top = 118, 46, 120, 70
    img = np.full((top + ch * len(GESTURES) + 30, left + cw * len(CONDITIONS) + 10, 3), 255, np.uint8)
    _text(img, "Per-frame accuracy (paper's band mean in brackets)", 10, 20, 0.55)
    for j, (light, bg, band) in enumerate(CONDITIONS):
        _text(img, f"{light}/{bg}", left + j * cw + 4, top - 28, 0.4)
        _text(img, _BAND_TEXT[band], left + j * cw + 4, top - 10, 0.4)
    for i, g in enumerate(GESTURES):
        _text(img, g, 8, top + i * ch + 28, 0.5)
        for j, (light, bg, band) in enumerate(CONDITIONS):
            c = _cell(data, g, light, bg, band)
            acc = None if c is None or not c["n"] else c["accuracy"]
            x0, y0 = left + j * cw, top + i * ch
            cv2.rectangle(img, (x0, y0), (x0 + cw - 2, y0 + ch - 2), _colour(acc), -1)
            _text(img, _fmt(acc), x0 + 8, y0 + 20, 0.55)
            if c is not None:
                _text(img, f"[{_fmt(c['paper'])}] n={c['n']}", x0 + 8, y0 + 38, 0.38)
    return img


def confusion_png(data: dict[str, Any]) -> np.ndarray:
    """The confusion matrix, each row shaded by its fraction."""
    conf = data["confusion"]
    labels = conf["labels"]
    m = np.asarray(conf["matrix"], dtype=np.float64)
    cs, left, top = 70, 120, 70
    n = len(labels)
    img = np.full((top + cs * n + 20, left + cs * n + 10, 3), 255, np.uint8)
    _text(img, "Confusion (rows truth, columns predicted)", 10, 20, 0.55)
    for j, lab in enumerate(labels):
        _text(img, lab[:9], left + j * cs + 4, top - 10, 0.4)
    for i, lab in enumerate(labels):
        _text(img, lab, 8, top + i * cs + 40, 0.5)
        total = m[i].sum()
        for j in range(n):
            frac = m[i, j] / total if total else 0.0
            shade = int(255 - 200 * frac)
            x0, y0 = left + j * cs, top + i * cs
            colour = (shade, shade, 255) if i != j else (shade, 255, shade)
            cv2.rectangle(img, (x0, y0), (x0 + cs - 2, y0 + cs - 2), colour, -1)
            _text(img, str(int(m[i, j])), x0 + 8, y0 + 40, 0.5)
    return img


def write_report(data: dict[str, Any], out_dir: Path) -> dict[str, Path]:
    """Write report.md, table2.png (when conditions are known) and confusion.png into ``out_dir``."""
    out_dir.mkdir(parents=True, exist_ok=True)
    figures: dict[str, str] = {}
    written: dict[str, Path] = {}
    if has_conditions(data):
        p = out_dir / "table2.png"
        if not cv2.imwrite(str(p), heatmap_png(data)):
            raise OSError(f"could not write {p}")
        figures["table2"] = p.name
        written["table2"] = p
    p = out_dir / "confusion.png"
    if not cv2.imwrite(str(p), confusion_png(data)):
        raise OSError(f"could not write {p}")
    figures["confusion"] = p.name
    written["confusion"] = p
    md = out_dir / "report.md"
    md.write_text(markdown_report(data, figures), encoding="utf-8")
    written["markdown"] = md
    return written
