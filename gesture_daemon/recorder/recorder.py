"""The daemon's flight recorder: what telemetry publishes, handed to the writer thread.

Owns: ``Recorder``, which (when ``record.dir`` is set) starts the writer thread (which prunes old
flights and opens a new flight folder) and attaches a ``telemetry`` subscription whose ``offer`` turns each published item into a
writer item and queues it without waiting; and ``close``, which finishes the flight. Must not:
write files on the event loop (the writer thread does), decide anything, or stop the flight: a
failure stops only the recording, with one warning (``record_stopped``).

Recorded kinds: ``pave`` (the H.264 as received; after a dropped frame, nothing until the next
IDR), ``navdata_raw`` (every packet's bytes), ``event`` (every pilot event), ``decision`` (a
tick's decision when what it asks of the drone changes: phase, failsafe, REF bits, motion, gesture,
command) and ``classified`` (every recognizer result: gesture, score, distance, bearing, latency).
The subscription lives from ``run`` until ``close``, so the landing after a stop request (which
happens after the daemon's product tasks have ended) is recorded too.
"""

from __future__ import annotations

import asyncio
import contextlib
import os
from collections.abc import Callable
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

from gesture_daemon.config import RecordConfig
from gesture_daemon.logs import get_logger
from gesture_daemon.recorder.retention import prune
from gesture_daemon.recorder.writer import EventItem, FlightWriter, NavdataItem, VideoItem, WriterThread
from gesture_daemon.telemetry import Item, Subscription, Telemetry

KINDS = ("pave", "navdata_raw", "event", "decision", "classified")
CLOSE_WAIT_S = 10.0
"""How long ``close`` waits for the writer thread to finish the files."""


def record_root(config: RecordConfig) -> Path | None:
    """``record.dir``, a relative one under systemd's ``$STATE_DIRECTORY`` (None: not recording)."""
    if config.dir is None or str(config.dir) == "":
        return None
    folder = config.dir
    state = os.environ.get("STATE_DIRECTORY")
    if not folder.is_absolute() and state:
        folder = Path(state.split(":")[0]) / folder
    return folder


SECRET_WORDS = ("token", "secret", "password")
"""Settings whose key holds one of these words are not written into ``flight.json``."""


def scrub(value: Any) -> Any:
    """``value`` (settings as JSON data) without secrets (the console's token, say): such keys are
    left out, so the recorded settings still load (with the secret at its default) for ``replay``."""
    if isinstance(value, dict):
        return {k: scrub(v) for k, v in value.items() if not any(w in str(k).lower() for w in SECRET_WORDS)}
    if isinstance(value, list):
        return [scrub(v) for v in value]
    return value


def decision_record(decision: Any) -> dict[str, Any]:
    """The parts of a ``Decision`` worth keeping (what the drone is asked to do, and why)."""
    motion = decision.motion
    return {
        "ready": decision.ready,
        "phase": str(decision.phase),
        "failsafe": str(decision.failsafe),
        "failsafe_rules": list(decision.failsafe_rules),
        "intent": str(decision.intent),
        "motion": None if motion is None else [round(float(v), 3) for v in motion],
        "gesture": decision.gesture,
        "active_command": None if decision.active_command is None else str(decision.active_command),
        "last_command": None if decision.last_command is None else str(decision.last_command),
        "shutting_down": decision.shutting_down,
    }


def classified_record(result: Any, t_s: float) -> dict[str, Any]:
    """A recognizer result (``vision.pipeline.Classified``) published at ``t_s`` as JSON data: what
    was seen, and ``latency_s``, the frame's age when the pilot got the result (the daemon's clock)."""
    det = result.detection
    return {
        "frame_number": result.frame_number,
        "arrival_s": round(float(result.arrival_s), 6),
        "latency_s": round(t_s - float(result.arrival_s), 4),
        "gesture": None if det is None else det.gesture,
        "score": None if det is None else round(float(det.score), 3),
        "distance_m": None if det is None else round(float(det.distance_m), 3),
        "bearing_deg": None if det is None else round(float(det.bearing_deg), 2),
    }


class _Sink(Subscription):
    """A subscription that queues straight into the writer thread (``offer`` never blocks)."""

    def __init__(self, owner: Recorder) -> None:
        super().__init__(KINDS, 1)
        self._owner = owner

    def offer(self, item: Item) -> None:
        self._owner.offer(item)


class Recorder:
    """Records one flight while the daemon runs (``run`` in the product group, ``close`` at the end)."""

    def __init__(
        self,
        telemetry: Telemetry,
        config: RecordConfig,
        root: Path,
        clock: Callable[[], float],
        settings: dict[str, Any] | None = None,
    ) -> None:
        self.telemetry = telemetry
        self.settings = None if settings is None else scrub(settings)
        self.config = config
        self.root = root
        self._clock = clock
        self.log = get_logger("recorder")
        self.folder: Path | None = None
        self._thread: WriterThread | None = None
        self._sink: _Sink | None = None
        self._need_idr = False  # the writer itself starts the MP4 at the first IDR
        self._last_decision: dict[str, Any] | None = None
        self._warned = False
        self.video_dropped = 0
        self.deleted: list[str] = []

    # -- on the loop: never blocks --------------------------------------------------------

    def offer(self, item: Item) -> None:
        thread = self._thread
        if thread is None:
            return
        if thread.stopped is not None:
            self._warn_stopped(thread.stopped)
            return
        if item.kind == "pave":
            frame, arrival = item.payload
            if self._need_idr and not frame.header.keyframe:
                self.video_dropped += 1
                return
            self._need_idr = not thread.offer(VideoItem(frame, arrival))
            if self._need_idr:
                self.video_dropped += 1
        elif item.kind == "navdata_raw":
            data, arrival = item.payload
            thread.offer(NavdataItem(data, arrival))
        elif item.kind == "event":
            name, fields = item.payload
            thread.offer(EventItem({**fields, "t_s": item.t_s, "kind": "event", "event": name}))
        elif item.kind == "decision":
            record = decision_record(item.payload)
            if record != self._last_decision:
                self._last_decision = record
                thread.offer(EventItem({"t_s": item.t_s, "kind": "decision", **record}))
        elif item.kind == "classified":
            thread.offer(
                EventItem(
                    {"t_s": item.t_s, "kind": "classified", **classified_record(item.payload, item.t_s)}
                )
            )

    def _warn_stopped(self, reason: str) -> None:
        if self._warned:
            return
        self._warned = True
        self.log.warning("record_stopped", reason=reason, folder=str(self.folder or self.root))

    # -- the task -------------------------------------------------------------------------

    async def run(self) -> None:
        """Start the writer thread (it prunes and opens the flight folder) and record until ``close``."""
        cap = int(self.config.max_total_mb * 1024 * 1024)
        started = datetime.now(UTC).strftime("%Y%m%dT%H%M%SZ")
        t0 = self._clock()
        root, keep, settings = self.root, self.config.keep_flights, self.settings

        def open_flight() -> FlightWriter:  # in the writer thread
            root.mkdir(parents=True, exist_ok=True)
            pruned = prune(root, keep, cap)
            folder = root / started
            n = 1
            while folder.exists():
                n += 1
                folder = root / f"{started}-{n}"
            writer = FlightWriter(folder, max(0, cap - pruned.used_bytes), t0, {"settings": settings})
            self.deleted = pruned.deleted
            return writer

        self._thread = thread = WriterThread(open_flight, self.config.queue_items)
        self._sink = _Sink(self)
        self.telemetry.attach(self._sink)  # from now on nothing published is missed
        loop = asyncio.get_running_loop()
        await loop.run_in_executor(None, thread.opened.wait, 30.0)
        if thread.writer is not None:
            self.folder = thread.writer.folder
            self.log.info(
                "record_started",
                folder=str(self.folder),
                budget_mb=round(thread.writer.budget_bytes / 2**20, 1),
                deleted=self.deleted,
            )
        while True:  # only to report a stop that happened while nothing was published
            if thread.stopped is not None:
                self._warn_stopped(thread.stopped)
            await asyncio.sleep(1.0)

    async def close(self, extra: dict[str, Any] | None = None) -> Path | None:
        """Stop recording, let the thread finish the files, and return the flight folder."""
        if self._sink is not None:
            self.telemetry.unsubscribe(self._sink)
        thread = self._thread
        if thread is None:
            return self.folder
        self._thread = None
        thread.close({**(extra or {}), "video_frames_dropped": self.video_dropped})
        with contextlib.suppress(Exception):
            await asyncio.get_running_loop().run_in_executor(None, thread.done.wait, CLOSE_WAIT_S)
        if thread.stopped is not None:
            self._warn_stopped(thread.stopped)
        w = thread.writer
        if w is not None:
            self.folder = w.folder
            self.log.info(
                "record_finished",
                folder=str(w.folder),
                video_frames=w.video_frames,
                navdata_packets=w.navdata_packets,
                events=w.events,
                megabytes=round(w.written_bytes / 2**20, 2),
                dropped_items=thread.dropped,
            )
        return self.folder
