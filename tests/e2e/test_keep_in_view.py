"""Keeping the operator in view, end to end: the real daemon and recognizer against the simulator,
whose camera draws the operator at their bearing and whose drone turns with its yaw.

- Ten 3 s `go` holds in a row orbit the drone around the operator, who stays near the picture's
  centre and is recognised to the last hold, then lands on a fist (issue #13; it failed while the
  renderer drew a go hand twice and a fist 1.7 times the open hand's size: the distance read short,
  the orbits drifted out, and at the fist's onset the landmark model read a palm 20 deg aside).
- An operator who steps out of the picture is found again by the search turn; one who then stays
  out is followed by the latched landing.
- SIGTERM during a search lands.
"""

from __future__ import annotations

import asyncio
import itertools
import os
import signal
from datetime import datetime
from pathlib import Path
from typing import Any

from gesture_daemon.control.watchdog import FailsafeAction
from gesture_daemon.daemon import Daemon
from gesture_daemon.sim.simulator import Simulator
from tests.guard import GUARD_S

from .harness import Flight, fly, settings_for

TAKEOFF = [{"at": 1.0, "gesture": "palm", "hold": 2.5}]


def _t(record: dict[str, Any]) -> float:
    return datetime.fromisoformat(str(record["timestamp"]).replace("Z", "+00:00")).timestamp()


def _scenario_t(sample: dict[str, Any]) -> float:
    return float(sample.get("scenario_time_s") or 0.0)


async def _at_scenario_time(sim: Simulator, t_s: float) -> None:
    await sim.wait_for(lambda s: _scenario_t(s) >= t_s, GUARD_S)


async def _walk_aside(sim: Simulator, lateral_m: float, seconds: float = 0.6, steps: int = 18) -> None:
    """The operator walks ``lateral_m`` across the view (positive = to the drone's right) in
    ``seconds`` of scenario time: a quick side step, faster than the drone turns, so they leave the
    picture at its edge. One step per video frame (30 per second), about 0.1 m each, so the
    tracker can follow the hand to the edge."""
    t0 = _scenario_t(sim.state())
    for i in range(1, steps + 1):
        await _at_scenario_time(sim, t0 + seconds * i / steps)
        sim.drone.model.operator_steps_aside(lateral_m / steps)


async def test_ten_go_holds_orbit_with_the_operator_in_view(tmp_path: Path) -> None:
    holds = [{"at": 8.0 + 4.5 * i, "gesture": "go", "hold": 3.0} for i in range(10)]
    scenario = {
        "start_on": "connect",
        "end": 60,
        "operator_distance_m": 1.5,
        "steps": [*TAKEOFF, *holds, {"at": 53.5, "gesture": "fist", "hold": 2.5}],
    }
    flight = await fly(tmp_path, scenario, timeout_s=180.0)
    assert flight.exit_code == 0
    accepted = flight.accepted()
    assert accepted[0] == "takeoff" and accepted.count("left") == 10, accepted
    assert accepted[-1] == "land", accepted
    # every hold was seen: the go episodes are recognised one per hold, the last one too
    go_seen = [e for e in flight.events("gesture_recognized") if e["gesture"] == "go"]
    assert len(go_seen) >= 10 and all(e["bearing_deg"] is not None for e in go_seen)
    # the drone went round the operator (its heading changed) and the operator stayed near the centre
    during = [
        p for p in flight.samples if 8.0 <= _scenario_t(p) <= 53.5 and p["phase"] in ("hovering", "flying")
    ]
    assert during
    worst = max(abs(p["operator_bearing_deg"]) for p in during)
    assert worst <= 20.0, worst
    headings = [p["psi_deg"] for p in during]
    turned = sum(abs((b - a + 180.0) % 360.0 - 180.0) for a, b in itertools.pairwise(headings))
    assert turned > 60.0, turned
    distances = [p["operator_distance_m"] for p in during]
    assert min(distances) > 0.9 and max(distances) < 2.2, (min(distances), max(distances))
    assert flight.events("orbit_started")
    track = flight.summary["simulator"]["track"]
    assert {"heading_deg", "operator_bearing_deg"} <= set(track[-1])
    assert flight.sim_phases()[-1] == "landed"


def _settings(tmp_path: Path) -> Any:
    return settings_for(
        tmp_path,
        watchdog={"operator_search_s": 3.0, "operator_search_max_s": 12.0, "operator_lost_land_s": 14.0},
    )


async def test_search_finds_an_operator_who_stepped_out_and_lands_when_they_stay_out(tmp_path: Path) -> None:
    scenario = {
        "start_on": "connect",
        "end": 50,
        "operator_distance_m": 1.2,
        "steps": [*TAKEOFF, {"at": 8.0, "gesture": "palm"}, {"at": 24.0, "gesture": "none"}],
    }
    seen: dict[str, Any] = {}

    async def during(sim: Simulator, daemon: Daemon) -> None:
        await _at_scenario_time(sim, 11.0)
        await _walk_aside(sim, 1.8)  # to about 56 deg off the axis: out of the picture
        seen["out"] = sim.state()
        await _at_scenario_time(sim, 21.0)
        # out on the other side, at the first walk's pace; from 24 s no longer gesturing
        await _walk_aside(sim, -3.5, seconds=1.2, steps=36)

    flight = await fly(tmp_path, scenario, settings=_settings(tmp_path), during=during, timeout_s=150.0)
    assert flight.exit_code == 0
    assert seen["out"]["operator_bearing_deg"] > 42.0
    searches = [e for e in flight.events("failsafe_triggered") if e["rule"] == "operator_search"]
    assert searches, flight.rules_triggered()
    first = searches[0]
    assert first["side"] == "right"
    # found again: the search cleared and the palm was recognised, with the operator back in view
    cleared = [e for e in flight.events("failsafe_cleared") if e["rule"] == "operator_search"]
    assert cleared and _t(cleared[0]) > _t(first)
    found = [e for e in flight.events("gesture_recognized") if _t(e) > _t(first)]
    assert found and found[0]["gesture"] == "palm"
    back = [p for p in flight.samples if 19.0 <= _scenario_t(p) <= 21.0]
    assert back and all(abs(p["operator_bearing_deg"]) < 20.0 for p in back), back[-1]
    # The second time they leave on the left and nobody is found: the latched landing follows
    # operator_lost_land_s (14 s) after the last sighting (the release comes up to a second after it).
    # Whether a search turn runs first depends on where in the picture the hand was last seen.
    lands = [e for e in flight.events("failsafe_triggered") if e["rule"] == "operator_lost_land"]
    assert lands and lands[0]["action"] == "land"
    # the last release before the landing (the operator, standing far off once the drone has turned
    # back, may be glimpsed again while it lands: the latched landing ignores that)
    released = [e for e in flight.events("gesture_released") if _t(e) < _t(lands[0])][-1]
    unseen = lands[0]["control_time_s"] - released["control_time_s"]
    assert 14.0 - 1.5 < unseen <= 14.0 + 0.1, unseen
    after = [p["phase"] for p in flight.samples if p["unix_s"] >= _t(lands[0])]
    assert "landing" in after and after[-1] == "landed"


async def test_sigterm_during_a_search_lands(tmp_path: Path) -> None:
    scenario = {
        "start_on": "connect",
        "end": 60,
        "operator_distance_m": 1.2,
        "steps": [*TAKEOFF, {"at": 8.0, "gesture": "palm"}],
    }
    seen: dict[str, Any] = {}

    async def during(sim: Simulator, daemon: Daemon) -> None:
        await _at_scenario_time(sim, 10.0)
        await _walk_aside(sim, 1.8)
        async with asyncio.timeout(60.0):  # a failure guard only
            while (
                daemon._last_decision is None or daemon._last_decision.failsafe is not FailsafeAction.SEARCH
            ):
                await asyncio.sleep(0.05)
        seen["turning"] = sim.state()
        psi0 = seen["turning"]["psi_deg"]
        await sim.wait_for(lambda st: abs((st["psi_deg"] - psi0 + 180.0) % 360.0 - 180.0) > 5.0, GUARD_S)
        seen["turned"] = sim.state()
        os.kill(os.getpid(), signal.SIGTERM)

    flight: Flight = await fly(
        tmp_path, scenario, settings=_settings(tmp_path), during=during, timeout_s=120.0
    )
    assert flight.exit_code == 0
    assert seen["turned"]["phase"] in ("hovering", "flying")  # it was turning when the signal came
    requested = flight.events("shutdown_requested")
    assert requested and requested[0]["reason"] == "SIGTERM"
    after = [p["phase"] for p in flight.samples if p["unix_s"] >= _t(requested[0])]
    assert "landing" in after and after[-1] == "landed"
    assert _scenario_t(flight.samples[-1]) < 40.0  # it did not wait for the scenario's end
