"""SIGTERM lands before exit in every flight state; a restart with the drone in the air does not land it.

The signal tests send real signals: to a ``gesture-daemon run --simulate --lockstep`` subprocess, and
to this process while the daemon runs in its event loop (it installs its handlers on the loop). The
flights that must take off first run in lockstep (``sim/lockstep.py``), so a busy machine does not
keep the drone on the ground; SIGTERM on the ground runs in real time.
"""

from __future__ import annotations

import asyncio
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import pytest
import yaml

from gesture_daemon.ardrone.at import REF_BASE, REF_TAKEOFF_BIT
from gesture_daemon.commands.run import _with_sim_ports
from gesture_daemon.daemon import Daemon
from gesture_daemon.link.navdata_link import DEMO_NAVDATA_OPTIONS
from gesture_daemon.sim.scenario import parse_scenario
from gesture_daemon.sim.simulator import SimPorts, Simulator
from tests.guard import GUARD_S

from .harness import ROOT, fly, settings_for

TAKEOFF = [{"at": 0.5, "gesture": "palm", "hold": 1.8}]


def _wait_for_line(path: Path, needle: str, proc: subprocess.Popen[str], timeout_s: float) -> None:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if path.exists() and needle in path.read_text():
            return
        if proc.poll() is not None:
            raise AssertionError(f"daemon exited early: {proc.stdout.read() if proc.stdout else ''}")
        time.sleep(0.05)
    raise AssertionError(f"{needle!r} never appeared in {path}")


def test_sigterm_in_flight_lands_then_exits_zero(tmp_path: Path) -> None:
    config = {
        "pictures": {"dir": str(tmp_path / "pictures")},
        "vision": {"cascades_dir": str(ROOT / "cascades")},
    }
    cfg = tmp_path / "config.yaml"
    cfg.write_text(yaml.safe_dump(config))
    scenario = tmp_path / "scenario.yaml"
    scenario.write_text(yaml.safe_dump({"end": 120, "steps": TAKEOFF}))
    log = tmp_path / "log.jsonl"
    summary = tmp_path / "summary.json"
    proc = subprocess.Popen(
        [
            *(sys.executable, "-m", "gesture_daemon.cli", "run", "--simulate", "--lockstep"),
            *("--scenario", str(scenario)),
            *("--config", str(cfg), "--log-file", str(log), "--summary-json", str(summary)),
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )
    try:
        _wait_for_line(log, '"new": "hovering"', proc, 900)  # a failure guard: lockstep runs slower when busy
        proc.send_signal(signal.SIGTERM)
        time.sleep(0.3)
        proc.send_signal(signal.SIGTERM)  # a second signal does not abort the landing
        out, _ = proc.communicate(timeout=600)  # a failure guard; the landing is in simulated time
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 0, out
    records = [json.loads(line) for line in log.read_text().splitlines()]
    names = [r["event"] for r in records]
    assert "shutdown_started" in names
    landed_at = max(
        i for i, r in enumerate(records) if r["event"] == "sim_phase_changed" and r["new"] == "landed"
    )
    stopped_at = names.index("daemon_stopped")
    assert landed_at < stopped_at, "the daemon exited before the drone was on the ground"
    track = json.loads(summary.read_text())["simulator"]["track"]
    assert track[-1]["phase"] == "landed"


async def _flight_with_signal(
    tmp_path: Path, scenario: dict[str, Any], phase: str, *, lockstep: bool
) -> dict[str, Any]:
    seen: dict[str, Any] = {}

    async def during(sim: Simulator, daemon: Daemon) -> None:
        while not daemon.pilot.ready:  # its signal handlers are in place before navdata arrives
            await asyncio.sleep(0.05)
        await sim.wait_for(lambda s: s["phase"] == phase, GUARD_S)
        seen["phase_at_signal"] = sim.state()["phase"]
        os.kill(os.getpid(), signal.SIGTERM)

    flight = await fly(tmp_path, scenario, during=during, timeout_s=90, lockstep=lockstep)
    seen["flight"] = flight
    return seen


@pytest.mark.parametrize("phase", ["landed", "takeoff", "flying", "landing"])
async def test_sigterm_in_each_state_lands_before_exit(tmp_path: Path, phase: str) -> None:
    steps: list[dict[str, Any]] = [*TAKEOFF]
    if phase == "flying":
        steps.append({"at": 8.0, "gesture": "go", "hold": 6.0})
    if phase == "landing":
        steps.append({"at": 8.0, "gesture": "fist", "hold": 3.0})
    if phase == "landed":
        steps = []
    # The operator stands at 1.5 m, well inside the shipped cascades' reliable range, so that the
    # test is about the signal and not about recognition at the edge of the range.
    scenario = {"end": 60, "operator_distance_m": 1.5, "steps": steps}
    # In flight the take-off must happen, so those run in lockstep (simulated time waits for the
    # recognizer); on the ground nothing depends on recognition: that one runs in real time.
    seen = await _flight_with_signal(tmp_path, scenario, phase, lockstep=phase != "landed")
    flight = seen["flight"]
    assert seen.get("phase_at_signal") == phase, f"no signal in {phase}: phases {flight.sim_phases()}"
    assert flight.exit_code == 0
    assert flight.samples[-1]["phase"] == "landed"
    assert flight.events("shutdown_started")
    if phase != "landed":
        assert "landing" in flight.sim_phases()[flight.sim_phases().index(phase) :]


async def test_restart_with_drone_in_the_air_hovers_and_waits(tmp_path: Path) -> None:
    settings = settings_for(tmp_path)
    sim = Simulator(settings, parse_scenario({"end": 300, "steps": TAKEOFF}), SimPorts.free(), lockstep=True)
    await sim.start()
    try:
        wired = _with_sim_ports(settings, sim.ports)
        first = Daemon(wired, simulator=sim, clock=sim.clock)
        task = asyncio.create_task(first.run())
        await sim.wait_for(lambda s: s["phase"] in ("hovering", "flying"), GUARD_S)
        task.cancel()  # the daemon dies without landing (a crash, SIGKILL, a watchdog kill)
        with pytest.raises(asyncio.CancelledError):
            await task
        assert sim.state()["phase"] in ("hovering", "flying")
        events_before = len(sim.events)

        second = Daemon(wired, simulator=sim, clock=sim.clock)
        task = asyncio.create_task(second.run())
        await asyncio.sleep(6.0)  # longer than the drone's 2 s com watchdog: the new daemon keeps the link
        state = sim.state()
        new_events = sim.events[events_before:]
        assert state["phase"] in ("hovering", "flying")
        assert state["last_ref"] == REF_BASE | REF_TAKEOFF_BIT  # keeps it airborne
        assert state["last_pcmd"][0] == 0  # hover
        # navdata_options is APPLI-scoped: it reached the drone inside the daemon's session
        assert sim.drone.config.get("general:navdata_options") == str(DEMO_NAVDATA_OPTIONS)
        assert sim.drone.config.ids[2] == settings.drone.application_id
        assert not any(
            e["event"] == "sim_phase_changed" and e["new"] in ("landing", "landed") for e in new_events
        )
        second.request_stop("test")
        assert await asyncio.wait_for(task, GUARD_S) == 0
        assert sim.state()["phase"] == "landed"
    finally:
        await sim.stop()
