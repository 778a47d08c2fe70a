"""Dataset files: OpenCV's info.dat and bg.txt, our manifest, and the synthetic dataset writer.

Owns: reading and writing the two OpenCV training lists, the manifest (one CSV row of full truth
per image), planning a dataset over the 2x2x2 condition grid, and writing it with worker processes.
Must not: train anything or depend on the daemon.

Layout written by :func:`write_dataset` (and expected of a hand-made dataset)::

    DIR/<gesture>/info.dat        positives of that gesture (paths relative to DIR/<gesture>/)
    DIR/<gesture>/img/*.jpg
    DIR/negatives/bg.txt          images with none of the five gestures (relative to DIR/negatives/)
    DIR/negatives/img/*.jpg
    DIR/manifest.csv              every image, its role and its full truth (paths relative to DIR)

**info.dat** (``opencv_createsamples -info``): one image per line, ``path count x y w h [x y w h ...]``,
whitespace-separated integers, no spaces in paths, paths relative to the directory of the info file.
OpenCV reads it as a stream of tokens (``fscanf("%s %d")`` then four integers per box), and so does
:func:`read_info_dat`.

**bg.txt** (``opencv_traincascade -bg``): one image path per line; lines starting with ``#`` are
skipped, trailing whitespace is stripped, and the first empty line ends the list. OpenCV 4 opens each
path as given, relative to the current directory, so run ``opencv_traincascade`` from the directory
that holds bg.txt (or write absolute paths); :func:`read_bg_txt` resolves relative paths against
bg.txt's own directory, which is the same thing for that layout.

Making a dataset from your own photos
-------------------------------------
1. Put the photos of one gesture in ``mydata/palm/img/`` (JPEG or PNG, any size; the drone sees 640x360).
2. ``cd mydata/palm && opencv_annotation --annotations=info.dat --images=img``. For each image, drag
   a box from the wrist crease to the top of the hand (the forearm below the wrist stays outside the
   box, as in the synthetic data), press ``c`` to accept it, ``d`` to undo, ``n`` for the next image,
   ``Esc`` to finish. opencv_annotation writes ``info.dat`` with the paths it was given, here
   ``img/...``, which are relative to ``mydata/palm/`` as they should be. If you ran it from
   elsewhere, edit the paths so they are relative to the info file's folder.
3. Put photos with none of the five gestures (rooms, faces, other hand shapes) in
   ``mydata/negatives/img/`` and list them: ``cd mydata/negatives && ls img/* > bg.txt``.
4. Check both files with ``read_info_dat`` / ``read_bg_txt`` (or just train: the trainer uses them).
A manifest is optional for hand-made datasets.
"""

from __future__ import annotations

import csv
import json
import multiprocessing
import os
import sys
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import IO, Any

import cv2
import numpy as np

from gesture_daemon.config import GESTURES
from gesture_daemon.errors import UserInputError
from gesture_daemon.logs import get_logger
from gesture_daemon.synth.render import FAR_RANGE_M, NEAR_RANGE_M, SceneSpec, render_scene
from gesture_daemon.synth.scene import BACKGROUNDS, LIGHTINGS

Box = tuple[int, int, int, int]

# Table 1 of the paper: 1,390-1,570 positives per gesture and 900 negatives, 8,302 images in all.
# The per-gesture split below is ours, inside that range; the 900 negatives are shared by all five.
DEFAULT_POSITIVES: dict[str, int] = {
    "fist": 1390,
    "palm": 1570,
    "go": 1480,
    "v_shape": 1482,
    "little_finger": 1480,
}
DEFAULT_NEGATIVES = 900
NEGATIVES_DIR = "negatives"
MANIFEST_NAME = "manifest.csv"


class DatasetFormatError(UserInputError):
    """An info.dat, bg.txt or manifest that does not follow its format; the message names file and line."""


# ---------------------------------------------------------------------------------------------
# info.dat


@dataclass(frozen=True)
class InfoEntry:
    """One info.dat line: the image path as written, the resolved path, and its boxes."""

    path: str
    resolved: Path
    boxes: tuple[Box, ...]


def parse_info_dat(text: str, base_dir: Path, source: str = "info.dat") -> list[InfoEntry]:
    """Parse info.dat text the way OpenCV does (a token stream); paths resolve against ``base_dir``."""
    tokens: list[tuple[str, int]] = []
    for lineno, line in enumerate(text.splitlines(), start=1):
        tokens += [(tok, lineno) for tok in line.split()]
    out: list[InfoEntry] = []
    i = 0

    def integer(k: int, what: str) -> int:
        if k >= len(tokens):
            raise DatasetFormatError(f"{source}: file ends where {what} was expected")
        tok, ln = tokens[k]
        try:
            value = int(tok, 10)
        except ValueError:
            raise DatasetFormatError(f"{source}:{ln}: {what} must be an integer, got {tok!r}") from None
        return value

    while i < len(tokens):
        path, ln = tokens[i]
        count = integer(i + 1, f"the box count of {path!r}")
        if count < 0 or count > 10000:
            raise DatasetFormatError(f"{source}:{ln}: box count of {path!r} must be 0..10000, got {count}")
        boxes = []
        for b in range(count):
            vals = [integer(i + 2 + 4 * b + k, f"box {b + 1} of {path!r}") for k in range(4)]
            x, y, w, h = vals
            if x < 0 or y < 0 or w <= 0 or h <= 0:
                raise DatasetFormatError(
                    f"{source}:{ln}: box {b + 1} of {path!r} needs x, y >= 0 and w, h > 0, got {vals}"
                )
            boxes.append((x, y, w, h))
        i += 2 + 4 * count
        resolved = Path(path) if os.path.isabs(path) else base_dir / path
        out.append(InfoEntry(path=path, resolved=resolved, boxes=tuple(boxes)))
    return out


def read_info_dat(path: Path | str) -> list[InfoEntry]:
    """Read an OpenCV info.dat; raises :class:`DatasetFormatError` on a malformed file."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as err:
        raise DatasetFormatError(f"{p}: cannot read ({err})") from None
    return parse_info_dat(text, p.parent, str(p))


def format_info_line(path: str, boxes: Sequence[Box]) -> str:
    """One info.dat line as opencv_annotation writes it: ``path count x y w h ...`` with single spaces."""
    if not path or any(c.isspace() for c in path):
        raise DatasetFormatError(f"info.dat paths must be non-empty and have no whitespace: {path!r}")
    parts = [path, str(len(boxes))]
    for x, y, w, h in boxes:
        parts += [str(int(x)), str(int(y)), str(int(w)), str(int(h))]
    return " ".join(parts)


def _relative(image: Path | str, base_dir: Path) -> str:
    p = Path(image)
    if not p.is_absolute():
        return p.as_posix()
    return Path(os.path.relpath(p, base_dir)).as_posix()


def write_info_dat(path: Path | str, entries: Iterable[tuple[Path | str, Sequence[Box]]]) -> None:
    """Write info.dat; absolute image paths are made relative to the info file's directory."""
    p = Path(path)
    lines = [format_info_line(_relative(img, p.parent.resolve()), boxes) for img, boxes in entries]
    p.write_text("".join(line + "\n" for line in lines), encoding="utf-8")


# ---------------------------------------------------------------------------------------------
# bg.txt


def parse_bg_txt(text: str, base_dir: Path) -> list[Path]:
    """Parse bg.txt like OpenCV: skip ``#`` lines, strip trailing whitespace, stop at the first empty line."""
    out: list[Path] = []
    for line in text.splitlines():
        line = line.rstrip()
        if not line:
            break
        if line.startswith("#"):
            continue
        out.append(Path(line) if os.path.isabs(line) else base_dir / line)
    return out


def read_bg_txt(path: Path | str) -> list[Path]:
    """Read a bg.txt; relative paths resolve against its own directory."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as err:
        raise DatasetFormatError(f"{p}: cannot read ({err})") from None
    return parse_bg_txt(text, p.parent)


def write_bg_txt(path: Path | str, images: Iterable[Path | str]) -> None:
    """Write bg.txt, one path per line, relative to its own directory when given absolute."""
    p = Path(path)
    lines = []
    for img in images:
        rel = _relative(img, p.parent.resolve())
        if not rel or rel != rel.strip() or rel.startswith("#") or "\n" in rel:
            raise DatasetFormatError(f"bg.txt cannot hold the path {rel!r}")
        lines.append(rel)
    p.write_text("".join(line + "\n" for line in lines), encoding="utf-8")


# ---------------------------------------------------------------------------------------------
# manifest

MANIFEST_FIELDS: tuple[str, ...] = (
    "path",
    "role",
    "gesture",
    "pose",
    "handedness",
    "box_x",
    "box_y",
    "box_w",
    "box_h",
    "distance_m",
    "distance_band",
    "lighting",
    "background",
    "seed",
    "width",
    "height",
    "hand_height_px",
    "subject_box",
    "truth_json",
)


def manifest_row(path: str, role: str, truth: dict[str, Any]) -> dict[str, str]:
    """One manifest row: the common columns plus the whole truth as JSON."""
    box = truth.get("box")
    sb = truth.get("subject_box")
    hh = truth.get("hand_height_px")
    return {
        "path": path,
        "role": role,
        "gesture": str(truth["gesture"]),
        "pose": truth.get("pose") or "",
        "handedness": truth.get("handedness") or "",
        "box_x": str(box[0]) if box else "",
        "box_y": str(box[1]) if box else "",
        "box_w": str(box[2]) if box else "",
        "box_h": str(box[3]) if box else "",
        "distance_m": f"{truth['distance_m']:.4f}",
        "distance_band": str(truth["distance_band"]),
        "lighting": str(truth["lighting"]),
        "background": str(truth["background"]),
        "seed": str(truth["seed"]),
        "width": str(truth["width"]),
        "height": str(truth["height"]),
        "hand_height_px": f"{hh:.2f}" if hh is not None else "",
        "subject_box": " ".join(str(v) for v in sb) if sb else "",
        "truth_json": json.dumps(truth, sort_keys=True),
    }


def write_manifest(path: Path | str, rows: Iterable[dict[str, str]]) -> None:
    """Write manifest.csv with :data:`MANIFEST_FIELDS` as the header."""
    with open(path, "w", newline="", encoding="utf-8") as fh:
        w = csv.DictWriter(fh, fieldnames=list(MANIFEST_FIELDS))
        w.writeheader()
        for row in rows:
            w.writerow(row)


def read_manifest(path: Path | str) -> list[dict[str, str]]:
    """Read manifest.csv back into dicts (strings, as written)."""
    p = Path(path)
    try:
        with open(p, newline="", encoding="utf-8") as fh:
            reader = csv.DictReader(fh)
            missing = [f for f in ("path", "role", "gesture") if f not in (reader.fieldnames or [])]
            if missing:
                raise DatasetFormatError(f"{p}: manifest lacks the column(s) {', '.join(missing)}")
            return list(reader)
    except (OSError, UnicodeDecodeError, csv.Error) as err:
        raise DatasetFormatError(f"{p}: cannot read ({err})") from None


# ---------------------------------------------------------------------------------------------
# planning and writing


@dataclass(frozen=True)
class Condition:
    """One cell of the paper's 2x2x2 grid."""

    lighting: str
    background: str
    distance: str  # "near" (within 3 ft) or "far"

    @property
    def name(self) -> str:
        return f"{self.lighting}-{self.background}-{self.distance}"


ALL_CONDITIONS: tuple[Condition, ...] = tuple(
    Condition(lt, bg, d) for lt in LIGHTINGS for bg in BACKGROUNDS for d in ("near", "far")
)


def parse_conditions(text: str) -> tuple[Condition, ...]:
    """``all`` or a comma-separated list of ``LIGHTING-BACKGROUND-DISTANCE`` (e.g. ``dim-cluttered-far``)."""
    if text.strip() == "all":
        return ALL_CONDITIONS
    by_name = {c.name: c for c in ALL_CONDITIONS}
    out = []
    for part in text.split(","):
        name = part.strip()
        if name not in by_name:
            raise UserInputError(
                f"unknown condition {name!r}; expected 'all' or a list of {', '.join(by_name)}"
            )
        out.append(by_name[name])
    return tuple(out)


@dataclass(frozen=True)
class Job:
    """One image to render and where it goes (``relpath`` is relative to the dataset directory)."""

    relpath: str
    role: str  # "positive" or "negative"
    spec: SceneSpec


def _draw(seed: int, *key: int) -> tuple[int, float]:
    ss = np.random.SeedSequence([seed, *key])
    rng = np.random.Generator(np.random.PCG64(ss))
    image_seed = int(ss.generate_state(2, dtype=np.uint64)[1] >> np.uint64(1))
    return image_seed, float(rng.uniform())


def plan_dataset(
    positives: dict[str, int] | None = None,
    negatives: int = DEFAULT_NEGATIVES,
    conditions: Sequence[Condition] = ALL_CONDITIONS,
    size: tuple[int, int] = (640, 360),
    seed: int = 0,
    image_ext: str = "jpg",
    near_m: tuple[float, float] = NEAR_RANGE_M,
    far_m: tuple[float, float] = FAR_RANGE_M,
) -> list[Job]:
    """Every image of a dataset, conditions cycling evenly over ``conditions``.

    Negatives: 7 in 10 are ``other`` (a hard-negative hand pose or a distractor), 3 in 10 empty scenes.
    """
    counts = dict(DEFAULT_POSITIVES if positives is None else positives)
    if not conditions:
        raise UserInputError("at least one condition is needed")
    jobs: list[Job] = []

    def spec_for(gesture: str, k: int, i: int) -> SceneSpec:
        cond = conditions[i % len(conditions)]
        image_seed, u = _draw(seed, k, i)
        lo, hi = near_m if cond.distance == "near" else far_m
        return SceneSpec(
            gesture=gesture,
            lighting=cond.lighting,
            background=cond.background,
            distance_m=round(lo + (hi - lo) * u, 4),
            seed=image_seed,
            size=size,
        )

    for k, gesture in enumerate(GESTURES):
        for i in range(counts.get(gesture, 0)):
            jobs.append(
                Job(f"{gesture}/img/{gesture}_{i:05d}.{image_ext}", "positive", spec_for(gesture, k, i))
            )
    for i in range(negatives):
        kind = "other" if i % 10 < 7 else "none"
        jobs.append(Job(f"{NEGATIVES_DIR}/img/neg_{i:05d}.{image_ext}", "negative", spec_for(kind, 99, i)))
    return jobs


def _init_worker() -> None:
    cv2.setNumThreads(1)  # one process per core already; no nested thread pools


def _render_job(job: tuple[str, str, SceneSpec, int]) -> tuple[str, str, dict[str, Any]]:
    out_dir, relpath, spec, jpeg_quality = job
    scene = render_scene(spec)
    path = Path(out_dir) / relpath
    params = [cv2.IMWRITE_JPEG_QUALITY, jpeg_quality] if path.suffix.lower() in (".jpg", ".jpeg") else []
    if not cv2.imwrite(str(path), scene.image, params):
        raise OSError(f"cannot write {path}")
    return relpath, spec.gesture, scene.truth.to_dict()


class Progress:
    """A one-line progress bar on a terminal (silent elsewhere)."""

    def __init__(self, total: int, stream: IO[str] | None = None) -> None:
        self.total = total
        self.stream = stream or sys.stderr
        self.enabled = bool(getattr(self.stream, "isatty", lambda: False)())
        self.done = 0

    def update(self, n: int = 1) -> None:
        self.done += n
        if self.enabled and (self.done == self.total or self.done % 10 == 0):
            width = 40
            fill = int(width * self.done / max(1, self.total))
            self.stream.write(f"\r[{'#' * fill}{'.' * (width - fill)}] {self.done}/{self.total}")
            if self.done == self.total:
                self.stream.write("\n")
            self.stream.flush()


@dataclass(frozen=True)
class DatasetSummary:
    """What :func:`write_dataset` wrote."""

    out_dir: Path
    positives: dict[str, int]
    negatives: int
    info_files: dict[str, Path]
    bg_file: Path
    manifest: Path


def _results(
    tasks: list[tuple[str, str, SceneSpec, int]], workers: int
) -> Iterator[tuple[str, str, dict[str, Any]]]:
    if workers <= 1 or len(tasks) < 4:
        for t in tasks:
            yield _render_job(t)
        return
    # spawn, not fork: a forked OpenCV or libx264 thread pool can hang in the child
    ctx = multiprocessing.get_context("spawn")
    with ctx.Pool(workers, initializer=_init_worker) as pool:
        chunk = max(1, min(16, len(tasks) // (workers * 8)))
        yield from pool.imap(_render_job, tasks, chunksize=chunk)


def _collect(
    tasks: list[tuple[str, str, SceneSpec, int]], workers: int, progress: Callable[[int], None] | None
) -> Iterator[tuple[str, str, dict[str, Any]]]:
    for result in _results(tasks, workers):
        if progress is not None:
            progress(1)
        yield result


def write_dataset(
    out_dir: Path | str,
    jobs: Sequence[Job],
    workers: int = 0,
    jpeg_quality: int = 95,
    progress: Callable[[int], None] | None = None,
) -> DatasetSummary:
    """Render ``jobs`` into ``out_dir`` and write every info.dat, bg.txt and manifest.csv.

    ``workers`` 0 means one per CPU core. Files come out identical whatever the worker count.
    Workers are spawned processes, so a script calling this must do so under
    ``if __name__ == "__main__":``. Raises :class:`UserInputError` when the folder cannot be written.
    """
    log = get_logger("synth")
    out = Path(out_dir)
    n_workers = workers if workers > 0 else (os.cpu_count() or 1)
    gestures_used = sorted({j.spec.gesture for j in jobs if j.role == "positive"}, key=GESTURES.index)
    try:
        for g in gestures_used:
            (out / g / "img").mkdir(parents=True, exist_ok=True)
        (out / NEGATIVES_DIR / "img").mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise UserInputError(f"cannot create the dataset folders under {out}: {err}") from None
    log.info("synth_dataset_started", out_dir=str(out), images=len(jobs), workers=n_workers)
    tasks = [(str(out), j.relpath, j.spec, jpeg_quality) for j in jobs]
    by_gesture: dict[str, list[tuple[Path | str, Sequence[Box]]]] = {g: [] for g in gestures_used}
    negatives: list[str] = []
    rows = []
    try:
        results = list(_collect(tasks, n_workers, progress))
    except OSError as err:
        raise UserInputError(f"cannot write the dataset under {out}: {err}") from None
    for relpath, gesture, truth in results:
        if gesture in GESTURES:
            box = truth["box"]
            rel_in_gesture = relpath.split("/", 1)[1]
            boxes: list[Box] = [(int(box[0]), int(box[1]), int(box[2]), int(box[3]))] if box else []
            by_gesture[gesture].append((rel_in_gesture, boxes))
            role = "positive"
        else:
            negatives.append(relpath.split("/", 1)[1])
            role = "negative"
        rows.append(manifest_row(relpath, role, truth))
    info_files = {}
    for g, entries in by_gesture.items():
        info = out / g / "info.dat"
        write_info_dat(info, entries)
        info_files[g] = info
    bg = out / NEGATIVES_DIR / "bg.txt"
    write_bg_txt(bg, negatives)
    manifest = out / MANIFEST_NAME
    write_manifest(manifest, rows)
    summary = DatasetSummary(
        out_dir=out,
        positives={g: len(v) for g, v in by_gesture.items()},
        negatives=len(negatives),
        info_files=info_files,
        bg_file=bg,
        manifest=manifest,
    )
    log.info(
        "synth_dataset_written",
        out_dir=str(out),
        positives=summary.positives,
        negatives=summary.negatives,
        manifest=str(manifest),
    )
    return summary


def expected_total(positives: dict[str, int], negatives: int) -> int:
    """Images a plan with these counts holds."""
    return sum(positives.values()) + negatives


__all__ = [
    "ALL_CONDITIONS",
    "DEFAULT_NEGATIVES",
    "DEFAULT_POSITIVES",
    "MANIFEST_FIELDS",
    "Condition",
    "DatasetFormatError",
    "DatasetSummary",
    "InfoEntry",
    "Job",
    "Progress",
    "expected_total",
    "format_info_line",
    "manifest_row",
    "parse_bg_txt",
    "parse_conditions",
    "parse_info_dat",
    "plan_dataset",
    "read_bg_txt",
    "read_info_dat",
    "read_manifest",
    "write_bg_txt",
    "write_dataset",
    "write_info_dat",
    "write_manifest",
]
