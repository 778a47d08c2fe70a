"""Scoring a gesture decision on landmark records: recall per gesture, false gestures per other pose.

Owns: running ``vision.landmarks.gestures.read_hand`` (rules, classifier or both) over recorded
hands and the per-pose table (what each pose was read as). Must not: run the landmark model or
train. A record without points (the backend found no hand) is read as no gesture.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any

from gesture_daemon.config import GESTURES
from gesture_daemon.train.gesture_data import HandRecord
from gesture_daemon.vision.landmarks.gestures import RuleConfig, ShapeReader, read_hand

COLUMNS: tuple[str, ...] = (*GESTURES, "none")


@dataclass(frozen=True)
class PoseTable:
    """Per pose: how many records, and how often each gesture (or none) was read."""

    rows: dict[str, Counter[str]]

    def recall(self) -> dict[str, float]:
        """Per gesture: the share of its poses' records read as it (poses that are none excluded)."""
        from gesture_daemon.train.gesture_data import gesture_of

        hit: Counter[str] = Counter()
        n: Counter[str] = Counter()
        for pose, row in self.rows.items():
            g = gesture_of(pose)
            if g == "none":
                continue
            n[g] += sum(row.values())
            hit[g] += row[g]
        return {g: round(hit[g] / n[g], 4) for g in GESTURES if n[g]}

    def false_rates(self) -> dict[str, float]:
        """Per other pose: the share of its records read as any gesture; ``all`` over them all."""
        from gesture_daemon.train.gesture_data import gesture_of

        out: dict[str, float] = {}
        fired = total = 0
        for pose, row in sorted(self.rows.items()):
            if gesture_of(pose) != "none":
                continue
            k = sum(row.values())
            f = k - row["none"]
            out[pose] = round(f / k, 4) if k else 0.0
            fired += f
            total += k
        out["all"] = round(fired / total, 4) if total else 0.0
        return out

    def to_json(self) -> dict[str, Any]:
        return {
            "poses": {p: dict(r) for p, r in sorted(self.rows.items())},
            "recall": self.recall(),
            "false_gesture_rate": self.false_rates(),
        }

    def markdown(self) -> str:
        from gesture_daemon.train.gesture_data import gesture_of

        lines = [
            "| pose | n | " + " | ".join(COLUMNS) + " | right |",
            "|---|---|" + "---|" * len(COLUMNS) + "---|",
        ]
        for pose, row in sorted(self.rows.items(), key=lambda kv: (gesture_of(kv[0]) == "none", kv[0])):
            k = sum(row.values())
            right = row[gesture_of(pose)] / k if k else 0.0
            cells = " | ".join(str(row[c]) for c in COLUMNS)
            lines.append(f"| {pose} | {k} | {cells} | {100 * right:.1f} % |")
        return "\n".join(lines)


def score_records(records: Sequence[HandRecord], rules: RuleConfig, shapes: ShapeReader | None) -> PoseTable:
    """What the decision reads each record's pose as."""
    rows: dict[str, Counter[str]] = {}
    for r in records:
        row = rows.setdefault(r.pose, Counter())
        if r.points is None:
            row["none"] += 1
            continue
        row[read_hand(r.points, rules, shapes).gesture] += 1
    return PoseTable(rows)


def score_decisions(
    records: Sequence[HandRecord], rules: RuleConfig, shapes: ShapeReader | None
) -> dict[str, PoseTable]:
    """The table for each decision (``rules``, and with a classifier ``classifier`` and ``both``)."""
    out = {"rules": score_records(records, replace(rules, decision="rules"), None)}
    if shapes is not None:
        for decision in ("classifier", "both"):
            out[decision] = score_records(records, replace(rules, decision=decision), shapes)
    return out
