"""The one table of measured figures (docs/figures.md): each row says how it was measured, and each
benchmark script it names is in the repository."""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CLOCKS = {"real", "lockstep", "virtual"}


def _rows() -> list[list[str]]:
    text = (ROOT / "docs" / "figures.md").read_text(encoding="utf-8")
    table = text.split("| what | figure | command | commit | machine, load | clock |", 1)[1]
    rows = []
    for line in table.splitlines()[2:]:
        if not line.startswith("|"):
            break
        rows.append([cell.strip() for cell in line.strip().strip("|").split(" | ")])
    return rows


def test_every_row_has_its_command_commit_machine_and_clock() -> None:
    rows = _rows()
    assert len(rows) >= 20
    for row in rows:
        assert len(row) == 6, row
        what, figure, command, commit, machine, clock = row
        assert what and figure and command, row
        assert "benchmarks/" in command or "gesture-daemon" in command, row
        assert re.fullmatch(r"[0-9a-f]{7,40}", commit), row
        assert machine, row
        assert clock in CLOCKS, row


def test_every_benchmark_the_table_names_exists() -> None:
    named = {m for row in _rows() for m in re.findall(r"benchmarks/[\w.]+\.py", row[2])}
    assert named
    missing = sorted(n for n in named if not (ROOT / n).is_file())
    assert not missing, missing


def test_the_readme_and_docs_leave_measuring_to_the_table() -> None:
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    assert "docs/figures.md" in readme
    # a figure comes with the benchmark that measured it: none but the table names one
    for page in [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]:
        if page.name in ("figures.md", "architecture.md"):
            continue
        named = re.findall(r"benchmarks/bench_[\w.]+\.py", page.read_text(encoding="utf-8"))
        for script in named:
            assert script in (ROOT / "docs" / "figures.md").read_text(encoding="utf-8"), (page.name, script)
