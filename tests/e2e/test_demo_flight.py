"""`make run`'s flight, end to end: the CLI, the simulator, the real recognizer, with each backend.

Runs what `make run` runs (with pictures and logs sent to a temporary folder, and simulated time let
run faster than real time between frames: `--lockstep-speed inf`, the same flight) and checks the
flight in the simulator's own track: take off, left, right, forward, back, hover, picture, a navdata
blackout that the watchdog answers, and the landing. The paper's cascades take several times longer
per frame than the landmarks, so their flight asks the drone for 15 frames/s (`drone.video_fps`), as
a slow ground station would.
"""

from __future__ import annotations

import json
import subprocess
from pathlib import Path
from typing import Any

import pytest
import yaml

from tests.e2e.harness import ROOT, run_command


def _segment(track: list[dict[str, Any]], t0: float, t1: float) -> list[dict[str, Any]]:
    """The track between two times of the daemon's clock (simulated time: the flight is in lockstep)."""
    return [p for p in track if t0 <= p["clock_s"] <= t1]


@pytest.mark.parametrize("backend", ["landmarks", "cascades"])
def test_make_run_demo_flight(tmp_path: Path, backend: str) -> None:
    """The default backend (landmarks) flies ``make run``'s flight; so does the paper's (cascades)."""
    config = yaml.safe_load((ROOT / "config.yaml").read_text())
    assert config["vision"]["backend"] == "landmarks"  # the shipped default
    config["vision"]["backend"] = backend
    config["pictures"]["dir"] = str(tmp_path / "pictures")
    config["vision"]["cascades_dir"] = str(ROOT / "cascades")
    if backend == "cascades":
        config["drone"]["video_fps"] = 15
    cfg = tmp_path / "config.yaml"
    cfg.write_text(yaml.safe_dump(config))
    summary_file = tmp_path / "summary.json"
    log_file = tmp_path / "log.jsonl"
    proc = subprocess.run(
        run_command(
            ROOT / "scenarios" / "demo.yaml",
            cfg,
            "--log-file",
            str(log_file),
            "--summary-json",
            str(summary_file),
        ),
        capture_output=True,
        text=True,
        timeout=1800,  # a failure guard only: in lockstep a busy machine makes the flight slower, not different
        check=False,
    )
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    assert "== summary ==" in proc.stdout
    assert "Traceback" not in proc.stderr
    summary = json.loads(summary_file.read_text())
    logs = [json.loads(line) for line in log_file.read_text().splitlines()]
    accepted = [e for e in logs if e["event"] == "command_accepted"]
    commands = [e["command"] for e in accepted]

    # The operator's commands, in the scenario's order.
    order = ["takeoff", "left", "right", "standoff", "picture", "land"]
    positions = [commands.index(c) for c in order]
    assert positions == sorted(positions), commands
    assert summary["commands"]["standoff"] >= 2, commands

    # What the simulated drone did.
    track = summary["simulator"]["track"]
    phases = [p["phase"] for p in track]
    assert phases[0] == "landed" and phases[-1] == "landed"
    assert "takeoff" in phases and "landing" in phases
    assert max(p["z_m"] for p in track) > 0.8

    def when(command: str, nth: int = 0) -> float:
        return float([e for e in accepted if e["command"] == command][nth]["control_time_s"])

    left = _segment(track, when("left"), when("left") + 2.0)
    assert left[-1]["x_m"] < left[0]["x_m"] - 0.2, left
    right = _segment(track, when("right"), when("right") + 2.0)
    assert right[-1]["x_m"] > right[0]["x_m"] + 0.2, right
    forward = _segment(track, when("standoff", 0), when("standoff", 0) + 3.0)
    assert min(p["operator_distance_m"] for p in forward) < forward[0]["operator_distance_m"] - 0.2, forward
    stepped_in = next(
        float(e["t_s"]) for e in logs if e["event"] == "sim_operator_moved" and e["distance_m"] < 1
    )
    back_at = min(
        float(e["control_time_s"])
        for e in accepted
        if e["command"] == "standoff" and float(e["control_time_s"]) > stepped_in
    )
    back = _segment(track, back_at, back_at + 3.0)
    assert back[-1]["operator_distance_m"] > back[0]["operator_distance_m"] + 0.1, back

    # The watchdog answered the navdata blackout with a hover and cleared it.
    triggered = [e for e in logs if e["event"] == "failsafe_triggered"]
    assert any(e["rule"].startswith("navdata") and e["action"] == "hover" for e in triggered), triggered
    assert any(e["event"] == "failsafe_cleared" and e["rule"].startswith("navdata") for e in logs)
    assert not any(e["action"] == "land" for e in triggered)

    # The picture and its sidecar.
    assert len(summary["pictures"]) == 1
    picture = Path(summary["pictures"][0])
    assert picture.exists() and picture.stat().st_size > 1000
    meta = json.loads(picture.with_suffix(".json").read_text())
    assert meta["gesture"] == "palm"
    assert isinstance(meta["frame_number"], int)

    assert summary["frames"]["classified"] > 100
    assert summary["latency_ms"]["p95"] is not None
    # Lockstep: the summary says its clock is simulated and gives the recognizer's real time per frame
    # (a recognizer takes milliseconds, never the 0.0 ms simulated time shows).
    assert summary["clock"] == "simulated"
    assert summary["processing_ms"]["p50"] > 0.5 and summary["command_loop"]["tick_work_p99_ms"] > 0
    assert "(real processing time)" in proc.stdout and "frame to decision" not in proc.stdout
