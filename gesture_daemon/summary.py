"""The run summary: what happened in one run of the daemon, printed (as JSON) when it ends.

Owns: ``RunSummary``, the counters taken from the pilot's log events (commands accepted and refused,
failsafes, flight phases), the pictures saved, and ``as_dict``, which adds the figures the pipeline
hands it (the drone link's ``LinkFigures``, the classifier pool's stats). Must not: reach into the
daemon or a driver (it is handed plain figures), decide anything.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from gesture_daemon.kept_list import KeptList
from gesture_daemon.link.drone import LinkFigures
from gesture_daemon.stats import percentile
from gesture_daemon.vision.pipeline import PoolStats


@dataclass
class RunSummary:
    """What happened, printed at the end of a run."""

    started_s: float = 0.0
    ended_s: float = 0.0
    exit_code: int = 0
    reason: str = ""
    commands: Counter[str] = field(default_factory=Counter)
    refused: Counter[str] = field(default_factory=Counter)
    failsafes: KeptList = field(default_factory=KeptList)
    pictures: KeptList = field(default_factory=KeptList)
    phases: KeptList = field(default_factory=KeptList)

    def count(self, event: str, fields: Mapping[str, Any]) -> None:
        """Take one of the pilot's log events into the counters (the others change nothing)."""
        if event == "command_accepted":
            self.commands[str(fields.get("command"))] += 1
        elif event == "command_rejected":
            self.refused[str(fields.get("command"))] += 1
        elif event == "failsafe_triggered":
            self.failsafes.append(f"{fields.get('rule')}: {fields.get('action')}")
        elif event == "flight_state_changed":
            self.phases.append(str(fields.get("to_phase")))

    def as_dict(
        self, link: LinkFigures, pool: PoolStats | None, *, dropped_queue: int, simulated: bool
    ) -> dict[str, Any]:
        """A JSON-able summary with the pipeline's counters and latencies."""
        lat = sorted(pool.latencies_s) if pool else []
        work = sorted(pool.process_s) if pool else []

        def pct(q: float, values: list[float] = lat) -> float | None:
            value = percentile(values, 100.0 * q)
            return None if value is None else round(1000 * value, 1)

        def ms(value: float, count: int) -> float | None:
            return round(1000 * value, 2) if count else None

        return {
            "exit_code": self.exit_code,
            "reason": self.reason,
            "duration_s": round(self.ended_s - self.started_s, 1),
            "commands": dict(self.commands),
            "refused": dict(self.refused),
            "failsafes": self.failsafes.as_list(),
            "flight_phases": self.phases.as_list(),
            "frames": {
                "received": link.frames_received,
                "decoded": link.frames_decoded,
                "classified": pool.classified if pool else 0,
                "dropped_queue": dropped_queue,
                "dropped_stale": pool.stale_dropped if pool else 0,
                "dropped_backlog": link.dropped_backlog,
                "decode_errors": link.decode_errors,
            },
            # "simulated": lockstep, where the periods and latencies are on the simulator's clock
            # (which stands while a frame is classified); "processing_ms" and "tick_work" are real.
            "clock": "simulated" if simulated else "real",
            "latency_ms": {"p50": pct(0.50), "p95": pct(0.95), "p99": pct(0.99)},
            "processing_ms": {"p50": pct(0.50, work), "p95": pct(0.95, work), "p99": pct(0.99, work)},
            "command_loop": {
                "ticks": link.ticks,
                "period_p50_ms": ms(link.period.p50_s, link.period.count),
                "period_p99_ms": ms(link.period.p99_s, link.period.count),
                "tick_work_p50_ms": ms(link.work.p50_s, link.work.count),
                "tick_work_p99_ms": ms(link.work.p99_s, link.work.count),
            },
            "pictures": self.pictures.as_list(),
        }
