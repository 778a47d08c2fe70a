"""The command loop's period with stdout on a pipe nobody reads, against stdout to a file.

Runs ``gesture-daemon run --simulate`` in real time (no lockstep: the loop's period is then real)
on ``scenarios/takeoff_land.yaml`` twice, with the structured log and the narration on stdout:
once into a file, once into a pipe of one page that is never read until the flight is over. Prints
the command loop's period p50 / p99 and tick work p99 from each run's ``--summary-json``, and the log
lines the second run dropped. Before the log had its writer thread the unread pipe stopped the loop.

Run by hand: ``.venv/bin/python benchmarks/bench_log_pipe.py``.
"""

from __future__ import annotations

import fcntl
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
F_SETPIPE_SZ = 1031


def _cmd(summary: Path) -> list[str]:
    return [
        sys.executable,
        "-m",
        "gesture_daemon.cli",
        "run",
        "--simulate",
        "--scenario",
        str(ROOT / "scenarios" / "takeoff_land.yaml"),
        "--config",
        str(ROOT / "config.yaml"),
        "--narrate",
        "--summary-json",
        str(summary),
    ]


def _to_file(tmp: Path) -> dict[str, Any]:
    summary = tmp / "file.json"
    with (tmp / "stdout.txt").open("w") as out:
        subprocess.run(_cmd(summary), stdout=out, stderr=subprocess.DEVNULL, cwd=tmp, check=True)
    return dict(json.loads(summary.read_text()))


def _to_unread_pipe(tmp: Path) -> tuple[dict[str, Any], int]:
    summary = tmp / "pipe.json"
    r, w = os.pipe()
    fcntl.fcntl(w, F_SETPIPE_SZ, 4096)
    proc = subprocess.Popen(_cmd(summary), stdout=w, stderr=subprocess.DEVNULL, cwd=tmp)
    os.close(w)
    while not summary.exists() and proc.poll() is None:
        time.sleep(0.5)
    with os.fdopen(r, "rb") as pipe:
        text = pipe.read().decode()
    proc.wait()
    dropped = sum(
        json.loads(line)["count"]
        for line in text.splitlines()
        if line.startswith("{") and '"log_records_dropped"' in line
    )
    return dict(json.loads(summary.read_text())), dropped


def _show(name: str, s: dict[str, Any]) -> None:
    loop = s["command_loop"]
    print(
        f"{name:<22} period p50 {loop['period_p50_ms']} ms, p99 {loop['period_p99_ms']} ms, "
        f"tick work p99 {loop['tick_work_p99_ms']} ms; commands {s['commands']}; recognizer p95 "
        f"{s['processing_ms']['p95']} ms",
        flush=True,
    )


def main() -> None:
    with tempfile.TemporaryDirectory() as t:
        tmp = Path(t)
        _show("stdout to a file", _to_file(tmp))
        summary, dropped = _to_unread_pipe(tmp)
        _show("stdout to unread pipe", summary)
        print(f"log lines dropped while the pipe was full: {dropped}")


if __name__ == "__main__":
    main()
