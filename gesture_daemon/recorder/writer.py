"""Writing one flight folder, in its own thread.

Owns: ``FlightWriter`` (the files of one flight: the MP4 remux, ``frames.csv``, ``navdata.bin``,
``events.jsonl``, ``flight.json``) and ``WriterThread`` (a bounded queue and the thread that drains it
into a ``FlightWriter``). Must not: touch the event loop, telemetry, or anything the drone sees.

Every file operation happens in the writer thread. A write that fails (``ENOSPC``, any ``OSError``,
or a PyAV error) or a flight that would pass the byte budget stops the recording for good: the
writer closes what it can and sets ``stopped`` with a reason; the loop side logs one warning.
"""

from __future__ import annotations

import contextlib
import csv
import json
import queue
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from datetime import UTC, datetime
from fractions import Fraction
from pathlib import Path
from typing import Any, TextIO

from gesture_daemon.ardrone.pave import PaveFrame
from gesture_daemon.recorder import layout

FLUSH_EVERY_S = 1.0
"""Text files and the navdata file are flushed to the OS at least this often."""


class BudgetExceeded(OSError):
    """The flight would pass its byte budget (``record.max_total_mb``)."""


@dataclass(frozen=True)
class VideoItem:
    frame: PaveFrame
    arrival_s: float


@dataclass(frozen=True)
class NavdataItem:
    data: bytes
    arrival_s: float


@dataclass(frozen=True)
class EventItem:
    record: dict[str, Any]


class FlightWriter:
    """The files of one flight. Not thread-safe: one thread calls it (``WriterThread``)."""

    def __init__(
        self, folder: Path, budget_bytes: int, clock_t0_s: float, meta: dict[str, Any] | None = None
    ) -> None:
        self.folder = folder
        self.meta = dict(meta or {})
        self.budget_bytes = budget_bytes
        self.written_bytes = 0
        self.started_utc = datetime.now(UTC).isoformat()
        self.clock_t0_s = clock_t0_s
        self.video_frames = 0
        self.video_skipped = 0
        self.navdata_packets = 0
        self.events = 0
        folder.mkdir(parents=True, exist_ok=False)
        self._events: TextIO = (folder / layout.EVENTS).open("w", encoding="utf-8")
        self._navdata = (folder / layout.NAVDATA).open("wb")
        self._navdata.write(layout.NAVDATA_MAGIC)
        self._frames_file: TextIO = (folder / layout.FRAMES).open("w", newline="", encoding="utf-8")
        self._frames = csv.writer(self._frames_file)
        self._frames.writerow(layout.FRAME_COLUMNS)
        self._container: Any = None
        self._stream: Any = None
        self._video_t0: float | None = None
        self._last_pts = -1
        self._last_flush = time.monotonic()
        self.write_summary(None)

    def _count(self, n: int) -> None:
        self.written_bytes += n
        if self.written_bytes > self.budget_bytes:
            raise BudgetExceeded(f"flight passed its budget of {self.budget_bytes} bytes")

    # -- items ----------------------------------------------------------------------------

    def video(self, item: VideoItem) -> None:
        frame, header = item.frame, item.frame.header
        if self._stream is None:
            if not header.keyframe or header.header1_size <= 0:
                self.video_skipped += 1  # an MP4 starts at an IDR with its SPS/PPS
                return
            self._open_video(frame)
            self._video_t0 = item.arrival_s
        assert self._video_t0 is not None
        pts = max(round(1000 * (item.arrival_s - self._video_t0)), self._last_pts + 1)
        self._last_pts = pts
        self._count(len(frame.payload) + 16)
        import av

        packet = av.Packet(frame.payload)
        packet.stream = self._stream
        packet.time_base = Fraction(1, 1000)
        packet.pts = packet.dts = pts
        packet.is_keyframe = header.keyframe
        self._container.mux(packet)
        self._frames.writerow(
            (pts, f"{item.arrival_s:.6f}", header.frame_number, int(header.keyframe), len(frame.payload))
        )
        self.video_frames += 1

    def _open_video(self, first: PaveFrame) -> None:
        import av

        h = first.header
        self._container = av.open(
            str(self.folder / layout.VIDEO),
            "w",
            format="mp4",
            options={"movflags": "frag_keyframe+empty_moov+default_base_moof"},
        )
        stream = self._container.add_stream("h264", rate=30)
        stream.width = h.display_width
        stream.height = h.display_height
        stream.time_base = Fraction(1, 1000)
        stream.codec_context.extradata = first.payload[: h.header1_size + h.header2_size]
        self._stream = stream

    def navdata(self, item: NavdataItem) -> None:
        self._count(len(item.data) + layout.NAVDATA_RECORD.size)
        self._navdata.write(layout.NAVDATA_RECORD.pack(item.arrival_s, len(item.data)))
        self._navdata.write(item.data)
        self.navdata_packets += 1

    def event(self, item: EventItem) -> None:
        line = json.dumps(item.record, default=str, separators=(",", ":")) + "\n"
        self._count(len(line))
        self._events.write(line)
        self.events += 1

    def handle(self, item: VideoItem | NavdataItem | EventItem) -> None:
        if isinstance(item, VideoItem):
            self.video(item)
        elif isinstance(item, NavdataItem):
            self.navdata(item)
        else:
            self.event(item)
        now = time.monotonic()
        if now - self._last_flush >= FLUSH_EVERY_S:
            self._last_flush = now
            self.flush()

    def flush(self) -> None:
        self._events.flush()
        self._navdata.flush()
        self._frames_file.flush()

    # -- the end --------------------------------------------------------------------------

    def write_summary(self, extra: dict[str, Any] | None) -> None:
        data: dict[str, Any] = {
            "started_utc": self.started_utc,
            "clock": "monotonic",
            "clock_t0_s": self.clock_t0_s,
            "video": layout.VIDEO,
            "video_frames": self.video_frames,
            "video_frames_skipped_before_idr": self.video_skipped,
            "navdata_packets": self.navdata_packets,
            "events": self.events,
            "bytes_written": self.written_bytes,
            "budget_bytes": self.budget_bytes,
        }
        data.update(self.meta)
        if extra:
            data.update(extra)
        tmp = self.folder / (layout.SUMMARY + ".tmp")
        tmp.write_text(json.dumps(data, indent=2, default=str) + "\n")
        tmp.replace(self.folder / layout.SUMMARY)

    def close(self, extra: dict[str, Any] | None = None) -> None:
        """Close every file (errors while closing are swallowed: the folder is as good as it gets)."""
        if self._container is not None:
            with contextlib.suppress(Exception):
                self._container.close()
            self._container = None
        for f in (self._events, self._navdata, self._frames_file):
            with contextlib.suppress(OSError):
                f.close()
        with contextlib.suppress(OSError):
            self.write_summary(extra)


STOP = object()


class WriterThread:
    """A bounded queue drained by one thread into a ``FlightWriter``. ``offer`` never blocks.

    ``opener`` makes the ``FlightWriter`` in the thread (pruning old flights, creating the folder),
    so nothing touches the disk on the caller's thread; items offered meanwhile wait in the queue.
    """

    def __init__(self, opener: Callable[[], FlightWriter], maxsize: int) -> None:
        self._opener = opener
        self.writer: FlightWriter | None = None
        self.opened = threading.Event()
        self._queue: queue.Queue[Any] = queue.Queue(maxsize=maxsize)
        self.dropped = 0
        self.stopped: str | None = None
        """Why recording stopped early (None while it runs, or after a clean close)."""
        self.done = threading.Event()
        self._closing = threading.Event()
        self._extra: dict[str, Any] = {}
        self._thread = threading.Thread(target=self._run, name="flight-recorder", daemon=True)
        self._thread.start()

    def offer(self, item: VideoItem | NavdataItem | EventItem) -> bool:
        """Queue ``item``; False (and counted) when the queue is full or recording has stopped."""
        if self.stopped is not None or self._closing.is_set():
            return False
        try:
            self._queue.put_nowait(item)
        except queue.Full:
            self.dropped += 1
            return False
        return True

    def close(self, extra: dict[str, Any] | None = None) -> None:
        """Ask the thread to finish the queue and close the files (does not wait: see ``done``)."""
        self._extra = dict(extra or {})
        self._closing.set()
        with contextlib.suppress(queue.Full):
            self._queue.put_nowait(STOP)  # wakes the thread at once; when full, it sees _closing

    def _run(self) -> None:
        try:
            self.writer = self._opener()
        except Exception as err:  # a read-only or full disk, a bad path: no recording, keep flying
            self.stopped = f"cannot open: {err!r}"
        finally:
            self.opened.set()
        try:
            while True:
                try:
                    item = self._queue.get(timeout=0.2)
                except queue.Empty:
                    if self._closing.is_set():
                        break
                    continue
                if item is STOP:
                    break
                if self.stopped is not None or self.writer is None:
                    continue
                try:
                    self.writer.handle(item)
                except BudgetExceeded as err:
                    self.stopped = f"cap: {err}"
                except Exception as err:  # ENOSPC, EIO, a PyAV muxing error: stop, keep flying
                    self.stopped = f"error: {err!r}"
        finally:
            if self.writer is not None:
                self.writer.close(
                    {**self._extra, "stopped_early": self.stopped, "dropped_items": self.dropped}
                )
            self.done.set()
