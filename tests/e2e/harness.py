"""End-to-end harness: the real daemon against the real simulator over loopback.

A flight is a ``Simulator`` (free ports, a scenario) and a ``Daemon`` wired to it, both in this
event loop, with the real recognizer and the shipped cascades unless a test says otherwise. While
they run, the harness samples the simulator's state so tests can assert on the trajectory.
"""

from __future__ import annotations

import asyncio
import io
import json
import math
import sys
import time
from collections.abc import Awaitable, Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from gesture_daemon.commands.run import _with_sim_ports
from gesture_daemon.config import Settings, parse_settings
from gesture_daemon.daemon import Daemon
from gesture_daemon.logs import configure_logging
from gesture_daemon.sim.lockstep import DEFAULT_MAX_PAUSE_S, Lockstep
from gesture_daemon.sim.scenario import parse_scenario
from gesture_daemon.sim.simulator import SimPorts, Simulator
from gesture_daemon.sim.tello_server import start_for_daemon

ROOT = Path(__file__).resolve().parents[2]


def run_command(scenario: Path, config: Path, *more: str) -> list[str]:
    """``gesture-daemon run`` on the built-in simulator in lockstep at full speed, as a child
    process's argument list: the command the README's ``make run`` gives, for a test's own files."""
    return [
        sys.executable,
        "-m",
        "gesture_daemon.cli",
        "run",
        "--simulate",
        "--lockstep",
        "--lockstep-speed",
        "inf",
        "--scenario",
        str(scenario),
        "--config",
        str(config),
        "--narrate",
        *more,
    ]


def settings_for(tmp_path: Path, **sections: dict[str, Any]) -> Settings:
    """Settings for a test flight: the shipped cascades, pictures under ``tmp_path``."""
    data: dict[str, Any] = {
        "vision": {"cascades_dir": str(ROOT / "cascades")},
        "pictures": {"dir": str(tmp_path / "pictures"), "countdown_s": 1.0},
    }
    for name, values in sections.items():
        data.setdefault(name, {}).update(values)
    return parse_settings(data)


@dataclass
class Flight:
    """What a test flight produced."""

    exit_code: int
    samples: list[dict[str, Any]]
    sim_events: list[dict[str, Any]]
    logs: list[dict[str, Any]]
    summary: dict[str, Any]
    daemon: Daemon
    extra: dict[str, Any] = field(default_factory=dict)

    def events(self, name: str) -> list[dict[str, Any]]:
        """Daemon log records with this event name."""
        return [e for e in self.logs if e.get("event") == name]

    def sim_phases(self) -> list[str]:
        """The simulated drone's phases in order, starting with the first one."""
        phases = [self.samples[0]["phase"]] if self.samples else []
        for e in self.sim_events:
            if e.get("event") == "sim_phase_changed":
                phases.append(str(e["new"]))
        return phases

    def accepted(self) -> list[str]:
        """Commands the pilot accepted, in order."""
        return [str(e["command"]) for e in self.events("command_accepted")]

    def rules_triggered(self) -> list[str]:
        """Failsafe rules that triggered, in order."""
        return [str(e["rule"]) for e in self.events("failsafe_triggered")]


async def fly(
    tmp_path: Path,
    scenario: dict[str, Any],
    *,
    settings: Settings | None = None,
    recognizer_factory: Callable[[], Any] | None = None,
    during: Callable[[Simulator, Daemon], Awaitable[None]] | None = None,
    timeout_s: float = 120.0,
    daemon_class: type[Daemon] = Daemon,
    camera_factory: Callable[[int, int], Any] | None = None,
    lockstep: bool = True,
    lockstep_max_pause_s: float = DEFAULT_MAX_PAUSE_S,
) -> Flight:
    """Fly ``scenario`` with the daemon; return when the daemon exits (or fail after ``timeout_s``).

    ``lockstep`` (the default): simulated time waits for the recognizer (``sim/lockstep.py``), so
    what the daemon commands does not depend on how fast or busy this machine is; ``timeout_s`` and
    every wait in ``during`` are then in simulated seconds. The clock may run faster than real time
    between frames (``speed`` infinite): the frames still hold it, so the flight is the same, only
    shorter to wait for. ``lockstep=False`` flies in real time, for the tests that assert only what
    must hold at any speed. ``lockstep_max_pause_s``: real seconds a frame may hold the clock (a
    test that wedges the classifiers on purpose waits less).
    """
    settings = settings or settings_for(tmp_path)
    stream = io.StringIO()
    configure_logging("info", "json", stream=stream)
    sim_kwargs: dict[str, Any] = {
        "camera_factory": camera_factory,
        "lockstep": Lockstep(lockstep_max_pause_s, speed=math.inf) if lockstep else False,
    }
    sim: Simulator
    if settings.drone.model == "tello":
        sim, settings = await start_for_daemon(settings, parse_scenario(scenario), **sim_kwargs)
    else:
        sim = Simulator(settings, parse_scenario(scenario), SimPorts.free(), **sim_kwargs)
        await sim.start()
        settings = _with_sim_ports(settings, sim.ports)
    samples: list[dict[str, Any]] = []
    try:
        daemon = daemon_class(
            settings,
            simulator=sim,
            recognizer_factory=recognizer_factory,
            clock=sim.clock,
        )

        async def sample() -> None:
            while True:
                samples.append({**sim.state(), "unix_s": time.time()})
                await asyncio.sleep(0.1)

        sampler = asyncio.create_task(sample())
        helper = asyncio.create_task(during(sim, daemon)) if during is not None else None
        try:
            code = await asyncio.wait_for(daemon.run(), timeout_s)
        finally:
            sampler.cancel()
            if helper is not None:
                helper.cancel()
            await asyncio.gather(sampler, *([helper] if helper else []), return_exceptions=True)
        samples.append({**sim.state(), "unix_s": time.time()})
        sim_events = list(sim.events)
    finally:
        await sim.stop()
    logs = [json.loads(line) for line in stream.getvalue().splitlines() if line.startswith("{")]
    return Flight(code, samples, sim_events, logs, daemon.summary_dict(), daemon)
