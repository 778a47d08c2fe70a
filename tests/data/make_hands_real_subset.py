"""Rebuild ``tests/data/hands-real/`` from the full hands-real set (a maintainer's tool, not a test).

The tests read only this small subset, which the repository holds with its licence and a notice. The
full set (1,189 photographs, Apache-2.0; see ``NOTICE.md``) is for tuning and benchmarks, which take it
with ``--hands DIR``. The photographs are chosen from the annotations alone (label, single hand, box
size, session), never by asking a recognizer which ones it gets right:

- per label, the first few single-hand photographs of the training sessions, every seventh
  (``tests/vision/landmarks``);
- two fists and two three-finger photographs of session 2 (``evaluate`` on a folder);
- five palms and five fists whose hand is 110-250 px tall once fitted to 640x360, one session after
  another (the camera rehearsal flight).

Usage: ``python tests/data/make_hands_real_subset.py --hands DIR``, DIR being the full hands-real set
(the project keeps it beside the checkout for tuning; it is never a test's input).
"""

from __future__ import annotations

import argparse
import collections
import csv
import shutil
from pathlib import Path

OUT = Path(__file__).resolve().parent / "hands-real"
HELD_OUT = ("1528664299.56", "16", "26", "96")
PER_LABEL = {"fist": 4, "palm": 4, "two_fingers": 4, "three_fingers": 3, "four_fingers": 3}
REHEARSAL = {"palm": 5, "fist": 5}


def _single(rows: list[dict[str, str]]) -> list[dict[str, str]]:
    count = collections.Counter(r["file"] for r in rows)
    return [r for r in rows if count[r["file"]] == 1]


def _spread(rows: list[dict[str, str]], label: str, n: int) -> list[dict[str, str]]:
    chosen = [r for r in rows if r["label"] == label and r["session"] not in HELD_OUT][::7][:n]
    assert len(chosen) == n, label
    return chosen


def _rehearsal(rows: list[dict[str, str]], label: str, n: int) -> list[dict[str, str]]:
    by_session: dict[str, list[dict[str, str]]] = collections.defaultdict(list)
    for r in rows:
        if r["label"] == label and 110 <= float(r["h"]) * 360 / 480 <= 250:
            by_session[r["session"]].append(r)
    sessions = sorted(by_session)
    picked: list[dict[str, str]] = []
    i = 0
    while len(picked) < n and any(by_session.values()):
        left = by_session[sessions[i % len(sessions)]]
        if left:
            picked.append(left.pop(len(left) // 2))
        i += 1
    assert len(picked) == n, label
    return picked


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--hands", type=Path, required=True, help="the full hands-real folder")
    args = ap.parse_args()
    with (args.hands / "annotations.csv").open(newline="") as f:
        rows = list(csv.DictReader(f))
    single = _single(rows)
    chosen: list[dict[str, str]] = []
    for label, n in PER_LABEL.items():
        chosen += _spread(single, label, n)
    session2 = [r for r in rows if r["session"] == "2"][:400]
    chosen += [r for r in session2 if r["label"] == "fist"][:2]
    chosen += [r for r in session2 if r["label"] == "three_fingers"][:2]
    for label, n in REHEARSAL.items():
        chosen += _rehearsal(single, label, n)
    files = sorted({r["file"] for r in chosen})
    keep = [r for r in rows if r["file"] in files]  # every box of a chosen photograph
    (OUT / "images").mkdir(parents=True, exist_ok=True)
    for old in (OUT / "images").glob("*.jpg"):
        old.unlink()
    for file in files:
        shutil.copy(args.hands / file, OUT / file)
    with (OUT / "annotations.csv").open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(keep)
    shutil.copy(args.hands / "LICENSE", OUT / "LICENSE")
    print(f"{len(files)} photographs, {len(keep)} boxes -> {OUT}")


if __name__ == "__main__":
    main()
