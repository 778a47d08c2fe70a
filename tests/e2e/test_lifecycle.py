"""Daemon lifecycle against the simulator: SIGHUP reloads, a crashed task, the start-up rules."""

from __future__ import annotations

import asyncio
import json
import os
import signal
from pathlib import Path
from typing import Any

import pytest
import yaml

from gesture_daemon.daemon import Daemon
from gesture_daemon.sim.simulator import Simulator
from tests.guard import GUARD_S

from .harness import ROOT, fly

TAKEOFF = [{"at": 0.5, "gesture": "palm", "hold": 1.8}]


async def test_sighup_reloads_a_good_file_and_rejects_a_bad_one(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("GESTURE_DAEMON_RUN_DIR", str(tmp_path / "run"))
    marker = tmp_path / "run" / "daemon.json"
    cfg = tmp_path / "config.yaml"
    base = {"vision": {"cascades_dir": str(ROOT / "cascades")}, "pictures": {"dir": str(tmp_path)}}
    cfg.write_text(yaml.safe_dump(base))
    seen: dict[str, Any] = {}

    async def during(sim: Simulator, daemon: Daemon) -> None:
        daemon.config_path = cfg
        await sim.wait_for(lambda s: s["navdata_sent"] > 5, GUARD_S)
        cfg.write_text(yaml.safe_dump({**base, "control": {"cooldown_s": 4.5}}))
        os.kill(os.getpid(), signal.SIGHUP)
        await sim.wait_for(lambda s: daemon.pilot.settings.control.cooldown_s == 4.5, GUARD_S)
        seen["after_good"] = daemon.pilot.settings.control.cooldown_s
        cfg.write_text("control:\n  cooldown_s: -3\n  bogus: 1\n")
        os.kill(os.getpid(), signal.SIGHUP)
        # A refused reload changes nothing to wait for: half a second of simulated flight is the
        # window in which the settings must stay; the log's one config_reload_rejected (asserted
        # below, after the flight) shows that the reload was tried.
        await asyncio.sleep(0.5)
        seen["after_bad"] = daemon.pilot.settings.control.cooldown_s
        seen["link_up"] = daemon.drone.report().link_up
        seen["marker"] = json.loads(marker.read_text())
        seen["sim_at_port"] = sim.ports.at
        os.kill(os.getpid(), signal.SIGTERM)

    flight = await fly(tmp_path, {"end": 60, "steps": []}, during=during)
    assert flight.exit_code == 0
    assert seen["after_good"] == 4.5
    assert seen["after_bad"] == 4.5  # the bad file changed nothing
    assert seen["link_up"] is True
    # while it ran, its marker told ctl which drone it flies; it is gone after a clean exit
    assert seen["marker"]["pid"] == os.getpid() and seen["marker"]["at_port"] == seen["sim_at_port"]
    assert not marker.exists()
    rejected = flight.events("config_reload_rejected")
    assert len(rejected) == 1
    assert any("control.cooldown_s" in p for p in rejected[0]["problems"])
    assert any("control.bogus" in p for p in rejected[0]["problems"])
    assert len(flight.events("config_reload_applied")) == 1
    assert len(flight.events("config_reloaded")) == 1  # the pilot took the new mapping and thresholds


class CrashingDaemon(Daemon):
    """A daemon whose status task dies once the drone is flying (a bug in a product task)."""

    async def _status_task(self) -> None:
        while True:
            await asyncio.sleep(0.25)
            self._beats["status"] = self._clock()
            if self.simulator is not None and self.simulator.state()["phase"] in ("hovering", "flying"):
                raise RuntimeError("boom")


async def test_a_crashed_task_lands_the_drone_and_exits_1(tmp_path: Path) -> None:
    flight = await fly(tmp_path, {"end": 60, "steps": TAKEOFF}, daemon_class=CrashingDaemon)
    assert flight.exit_code == 1
    crashed = flight.events("task_crashed")
    assert crashed and "boom" in crashed[0]["error"]
    assert flight.samples[-1]["phase"] == "landed"
    assert "landing" in flight.sim_phases()


def test_a_missing_cascade_is_a_start_up_error(tmp_path: Path) -> None:
    from gesture_daemon.cli import main

    cfg = tmp_path / "config.yaml"
    cfg.write_text(
        yaml.safe_dump({"vision": {"backend": "cascades", "cascades_dir": str(tmp_path / "nowhere")}})
    )
    assert main(["run", "--simulate", "--config", str(cfg), "--log-file", str(tmp_path / "log")]) == 2


def test_missing_hand_models_are_a_start_up_error(tmp_path: Path, capsys: Any) -> None:
    from gesture_daemon.cli import main

    cfg = tmp_path / "config.yaml"
    cfg.write_text(
        yaml.safe_dump(
            {"vision": {"backend": "landmarks", "landmarks": {"models_dir": str(tmp_path / "none")}}}
        )
    )
    assert main(["run", "--simulate", "--config", str(cfg), "--log-file", str(tmp_path / "log")]) == 2
    assert "fetch-models" in capsys.readouterr().err


def test_run_refuses_a_broken_config(tmp_path: Path, capsys: Any) -> None:
    from gesture_daemon.cli import main

    cfg = tmp_path / "config.yaml"
    cfg.write_text("drone:\n  command_rate_hz: 1000\n")
    assert main(["run", "--config", str(cfg)]) == 2
    err = capsys.readouterr().err
    assert "drone.command_rate_hz" in err and "Traceback" not in err
