"""The daemon flies the Tello simulator: take-off, left, right, landing; SIGTERM lands.

The Tello films 960x720: the landmark search over a picture that size can hold the lockstep clock
longer than its default 10 s of real time on a busy machine, so these flights allow a minute
(``lockstep_max_pause_s``) rather than letting simulated time run on without the recognizer.
"""

from __future__ import annotations

import asyncio
import os
import signal
from pathlib import Path

from gesture_daemon.config import Settings
from gesture_daemon.daemon import Daemon
from gesture_daemon.sim.simulator import Simulator
from gesture_daemon.sim.tello_server import LOCKSTEP_MAX_PAUSE_S

from .harness import fly, settings_for

TAKEOFF_LEFT_LAND = {
    "start_on": "start",
    "operator_distance_m": 1.7,
    "end": 30,
    "steps": [
        {"at": 0, "gesture": "none"},
        {"at": 2, "gesture": "palm", "hold": 1.8},
        {"at": 10, "gesture": "go", "hold": 2.0},
        {"at": 13.5, "gesture": "little_finger", "hold": 2.0},
        {"at": 18, "gesture": "fist", "hold": 1.8},
    ],
}


def tello(tmp_path: Path) -> Settings:
    return settings_for(tmp_path, drone={"model": "tello"})


async def test_tello_takes_off_flies_left_and_lands(tmp_path: Path) -> None:
    flight = await fly(
        tmp_path,
        TAKEOFF_LEFT_LAND,
        settings=tello(tmp_path),
        timeout_s=120,
        lockstep_max_pause_s=LOCKSTEP_MAX_PAUSE_S,
    )
    assert flight.exit_code == 0
    accepted = flight.accepted()
    assert accepted[:1] == ["takeoff"] and accepted[-1] == "land", accepted
    assert accepted.index("left") < accepted.index("right"), accepted
    phases = flight.sim_phases()
    assert phases[0] == "landed" and "hovering" in phases and phases[-1] == "landed", phases
    replies = [e for e in flight.logs if e.get("event") == "tello_reply"]
    assert any(e["command"] == "takeoff" and e["ok"] for e in replies)
    assert any(e["command"] == "land" and e["ok"] for e in replies)
    assert min(s["x_m"] for s in flight.samples) < -0.2  # "go" flew it left
    sent = [e["command"] for e in flight.logs if e.get("event") == "tello_command_sent"]
    assert sent[:2] == ["command", "streamon"]
    assert flight.summary["frames"]["classified"] > 50


async def test_sigterm_lands_the_tello(tmp_path: Path) -> None:
    async def during(sim: Simulator, daemon: Daemon) -> None:
        await sim.wait_for(lambda s: s["phase"] == "hovering", 60)
        await asyncio.sleep(1.0)
        os.kill(os.getpid(), signal.SIGTERM)

    scenario = {"end": 90, "steps": [{"at": 0.5, "gesture": "palm", "hold": 1.8}]}
    flight = await fly(
        tmp_path,
        scenario,
        settings=tello(tmp_path),
        during=during,
        timeout_s=90,
        lockstep_max_pause_s=LOCKSTEP_MAX_PAUSE_S,
    )
    assert flight.exit_code == 0
    assert flight.samples[-1]["phase"] == "landed"
    assert any(e.get("event") == "tello_reply" and e["command"] == "land" for e in flight.logs)
