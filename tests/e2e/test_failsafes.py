"""Every watchdog rule, triggered by a fault the simulator injects, acting on the real drone link.

Each flight takes off on the operator's palm (the real recognizer on the simulator's video), then
the faults strike. Assertions read the daemon's own log and the simulated drone's track. The daemon
asks for 15 frames/s (`drone.video_fps`): the rules watch links and time, not the frame rate, and
the flights cost half as much to wait for.
"""

from __future__ import annotations

import asyncio
import threading
from pathlib import Path
from typing import Any

import numpy as np

from gesture_daemon.sim.simulator import Simulator
from gesture_daemon.vision.cascades.recognizer import Recognizer
from tests.guard import GUARD_S

from .harness import Flight, fly, settings_for

TAKEOFF = [{"at": 0.5, "gesture": "palm", "hold": 2.5}]
VIDEO = {"video_fps": 15}


def _settings(tmp_path: Path, **sections: dict[str, Any]) -> Any:
    return settings_for(tmp_path, drone=VIDEO, **sections)


def _phase_after(flight: Flight, rule: str) -> list[str]:
    """Simulated phases after the daemon's log says ``rule`` triggered."""
    t = next(e for e in flight.events("failsafe_triggered") if e["rule"] == rule)["timestamp"]
    from datetime import datetime

    t_s = datetime.fromisoformat(t.replace("Z", "+00:00")).timestamp()
    return [p["phase"] for p in flight.samples if p.get("unix_s", 0) >= t_s]


async def test_link_faults_hover_then_clear_and_low_battery_lands(tmp_path: Path) -> None:
    settings = _settings(tmp_path, watchdog={"video_land_s": 30.0})
    scenario = {
        "end": 24,
        "steps": TAKEOFF,
        "faults": [
            {"at": 8, "fault": "navdata_blackout", "duration": 1.5},
            {"at": 12, "fault": "video_stall", "duration": 2.5},
            {"at": 18, "fault": "battery", "level_pct": 10},
        ],
    }
    flight = await fly(tmp_path, scenario, settings=settings)
    assert flight.exit_code == 0
    assert flight.accepted()[0] == "takeoff"
    triggered = {e["rule"]: e["action"] for e in flight.events("failsafe_triggered")}
    cleared = {e["rule"] for e in flight.events("failsafe_cleared")}
    navdata_rule = next(r for r in triggered if r.startswith("navdata"))
    video_rule = next(r for r in triggered if r.startswith("video"))
    assert triggered[navdata_rule] == "hover" and navdata_rule in cleared
    assert triggered[video_rule] == "hover" and video_rule in cleared
    assert triggered.get("battery_critical") == "land", triggered
    assert "battery_warning" in triggered
    phases = flight.sim_phases()
    assert phases[-1] == "landed"
    assert "landing" in _phase_after(flight, "battery_critical")


async def test_long_navdata_blackout_lands_and_ceiling_descends(tmp_path: Path) -> None:
    settings = _settings(tmp_path, watchdog={"ceiling_m": 0.7})
    scenario = {
        "end": 26,
        "steps": TAKEOFF,
        "faults": [{"at": 12, "fault": "navdata_blackout", "duration": 8}],
    }
    flight = await fly(tmp_path, scenario, settings=settings)
    assert flight.exit_code == 0
    rules = flight.rules_triggered()
    assert any(r.startswith("altitude") or r.startswith("ceiling") for r in rules), rules
    # the drone climbed to about 1 m on take-off and was brought below the 0.7 m ceiling
    flying = [p for p in flight.samples if p["phase"] in ("hovering", "flying")]
    assert max(p["z_m"] for p in flying) > 0.75
    before_blackout = [p for p in flying if (p["scenario_time_s"] or 0) < 11.5]
    assert before_blackout[-1]["z_m"] < 0.75, before_blackout[-5:]
    actions = [(e["rule"], e["action"]) for e in flight.events("failsafe_triggered")]
    actions += [(e["rule"], e["action"]) for e in flight.events("failsafe_action_changed")]
    assert any(rule.startswith("navdata") and action == "land" for rule, action in actions), actions
    assert flight.sim_phases()[-1] == "landed"


async def test_operator_too_close_backs_off_and_lost_video_lands(tmp_path: Path) -> None:
    settings = _settings(tmp_path, watchdog={"video_land_s": 3.0})
    scenario = {
        "end": 24,
        "operator_distance_m": 1.6,
        "steps": [*TAKEOFF, {"at": 9, "gesture": "palm", "hold": 4, "operator_distance_m": 0.45}],
        "faults": [{"at": 16, "fault": "video_stall", "duration": 5}],
    }
    flight = await fly(tmp_path, scenario, settings=settings)
    assert flight.exit_code == 0
    assert "operator_too_close" in flight.rules_triggered()
    window = [p for p in flight.samples if 9.5 < (p["scenario_time_s"] or 0) < 15.5]
    assert min(p["operator_distance_m"] for p in window) < 0.6
    assert window[-1]["operator_distance_m"] > 0.9, window[-3:]
    actions = [(e["rule"], e["action"]) for e in flight.events("failsafe_triggered")]
    actions += [(e["rule"], e["action"]) for e in flight.events("failsafe_action_changed")]
    assert ("video_lost", "land") in actions or ("video_silent", "land") in actions, actions
    assert "landing" in _phase_after(flight, "video_silent")
    assert flight.sim_phases()[-1] == "landed"


async def test_motor_fault_stops_motion_and_lands(tmp_path: Path) -> None:
    scenario = {"end": 16, "steps": TAKEOFF, "faults": [{"at": 9, "fault": "motors", "duration": 3}]}
    flight = await fly(tmp_path, scenario, settings=_settings(tmp_path))
    assert flight.exit_code == 0
    actions = {e["rule"]: e["action"] for e in flight.events("failsafe_triggered")}
    fault_rules = [r for r in actions if "motor" in r or "fault" in r or "emergency" in r]
    assert fault_rules, actions
    assert "land" in {actions[r] for r in fault_rules}
    last = flight.samples[-1]
    assert last["takeoff_bit"] is False
    assert last["last_pcmd"][0] == 0  # hover, not motion


class PausableRecognizer:
    """The real recognizer, which a test can make hang (a wedged classifier thread)."""

    gate = threading.Event()

    def __init__(self, inner: Recognizer) -> None:
        self.inner = inner

    def recognize(self, frame: np.ndarray) -> Any:
        self.gate.wait()
        return self.inner.recognize(frame)


async def test_pipeline_stall_hovers_and_wedged_daemon_stops_keepalive(tmp_path: Path) -> None:
    settings = _settings(tmp_path)
    PausableRecognizer.gate.set()

    def factory() -> PausableRecognizer:
        return PausableRecognizer(Recognizer(settings.vision))

    seen: dict[str, Any] = {}

    async def during(sim: Simulator, daemon: Any) -> None:
        await sim.wait_for(lambda s: s["phase"] in ("hovering", "flying"), GUARD_S)
        await asyncio.sleep(1.0)
        PausableRecognizer.gate.clear()  # the classifiers hang
        await asyncio.sleep(7.0)
        seen["healthy_while_wedged"] = daemon.healthy()
        seen["state_while_wedged"] = sim.state()
        PausableRecognizer.gate.set()

    scenario = {"end": 24, "steps": TAKEOFF}
    flight = await fly(
        tmp_path,
        scenario,
        settings=settings,
        recognizer_factory=factory,
        during=during,
        lockstep_max_pause_s=2.0,  # the wedged frame holds the clock this long, then it runs on
    )
    assert flight.exit_code == 0
    assert any(r.startswith("pipeline") for r in flight.rules_triggered()), flight.rules_triggered()
    assert seen["healthy_while_wedged"] is False
    # with the keep-alive withheld the drone's own watchdog took over: com lost, and it hovers
    assert seen["state_while_wedged"]["com_lost"] is True
    assert seen["state_while_wedged"]["phase"] in ("hovering", "flying")
    assert flight.sim_phases()[-1] == "landed"
