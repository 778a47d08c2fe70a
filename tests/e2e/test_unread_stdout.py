"""A reader that stops reading stdout cannot stop the flight.

``gesture-daemon run`` writes its JSON log lines and its narration to a pipe that nobody reads (the
pipe is shrunk to one page and the log's queue to 64 lines, so both are full within seconds). The daemon must still take off
and land the simulated drone, end by itself, and once somebody reads the pipe again, say how many
lines it had to drop (``log_records_dropped``). Before the log had its own writer thread, the event
loop sat in the pipe write and the flight never ended.
"""

from __future__ import annotations

import fcntl
import json
import os
import subprocess
import time
from pathlib import Path

import yaml

from tests.e2e.harness import ROOT, run_command

F_SETPIPE_SZ = 1031  # Linux fcntl: set a pipe's capacity
GUARD_S = 600.0
"""Failure guard for the flight (it takes well under a minute on an idle machine)."""


def test_flight_lands_with_stdout_on_a_pipe_nobody_reads(tmp_path: Path) -> None:
    config = yaml.safe_load((ROOT / "config.yaml").read_text())
    config["drone"]["video_fps"] = 15
    config.setdefault("logging", {})["queue_lines"] = 64  # a short queue, so that lines must be dropped
    config["pictures"]["dir"] = str(tmp_path / "pictures")
    cfg = tmp_path / "config.yaml"
    cfg.write_text(yaml.safe_dump(config))
    summary_file = tmp_path / "summary.json"
    read_end, write_end = os.pipe()
    fcntl.fcntl(write_end, F_SETPIPE_SZ, 4096)
    cmd = run_command(ROOT / "scenarios" / "takeoff_land.yaml", cfg, "--summary-json", str(summary_file))
    proc = subprocess.Popen(cmd, stdout=write_end, stderr=subprocess.DEVNULL, cwd=tmp_path)
    os.close(write_end)
    try:
        # The flight ends (the summary is written) while nobody has read a byte of stdout.
        deadline = time.monotonic() + GUARD_S
        while not summary_file.exists() and proc.poll() is None:
            assert time.monotonic() < deadline, "the flight did not end: the daemon is stuck on stdout"
            time.sleep(0.2)
        assert summary_file.exists(), f"the daemon exited ({proc.returncode}) without a summary"
        # Now read: the writer catches up, reports what it dropped, and the process exits.
        chunks = []
        with os.fdopen(read_end, "rb") as pipe:
            while chunk := pipe.read(65536):
                chunks.append(chunk)
        assert proc.wait(timeout=GUARD_S) == 0  # a failure guard only
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    summary = json.loads(summary_file.read_text())
    assert summary["commands"].get("takeoff") == 1 and summary["commands"].get("land") == 1, summary
    track = summary["simulator"]["track"]
    assert max(p["z_m"] for p in track) > 0.5 and track[-1]["phase"] == "landed"
    # What reached the pipe is whole lines; the log's own report says lines were dropped.
    lines = b"".join(chunks).decode().splitlines()
    records = [json.loads(line) for line in lines if line.startswith("{")]
    dropped = [r for r in records if r["event"] == "log_records_dropped"]
    assert dropped and sum(r["count"] for r in dropped) > 0, lines[-5:]
