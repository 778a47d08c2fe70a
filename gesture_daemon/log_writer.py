"""Output that can never stall the event loop: a bounded line queue written by one thread.

Owns: ``LineWriter``, a text sink whose ``write`` only enqueues (never blocks, never raises), the one
daemon thread that writes the queue to the real stream, the count of lines dropped while the queue
was full or the stream failed, and the report of that count once the writer has caught up.
Must not: format records (``logs`` renders them in the caller's thread, so their order and
timestamps are the caller's) or decide what is logged.

Why: stdout may be a pipe that nobody drains (``run | less`` left paused, a harness that reads at
the end, a stalled journal). A plain ``write`` then blocks the event loop, and with it the command
loop and the watchdog. Here the caller's ``write`` costs a ``put_nowait``; a full queue drops the
line and counts it. Under normal load the queue never fills, so journald and files keep every line.

A stream with a file descriptor is written with ``os.write`` on that descriptor, past Python's own
buffer: a writer stuck in a stalled pipe then holds no lock that the main thread needs at exit.
"""

from __future__ import annotations

import atexit
import contextlib
import os
import queue
import threading
import time
from collections.abc import Callable
from typing import IO

DEFAULT_MAX_LINES = 10_000
"""Lines waiting for the writer thread; past this new lines are dropped (about 3 MB of JSON)."""

DRAIN_AT_EXIT_S = 2.0
"""At interpreter exit, how long to wait for queued lines to reach a stream that may be stalled."""

_STOP = object()


class LineWriter:
    """A write-only text sink for whole lines; ``write`` never blocks (``drain`` may, with a timeout).

    ``on_dropped(n)`` is called from the writer thread once the queue has emptied after ``n`` lines
    were lost; it returns the line reporting it (or ``None``), which is written next.
    """

    def __init__(
        self,
        stream: IO[str],
        *,
        max_lines: int = DEFAULT_MAX_LINES,
        on_dropped: Callable[[int], str | None] | None = None,
        name: str = "log-writer",
    ) -> None:
        if max_lines < 1:
            raise ValueError("max_lines must be at least 1")
        self.stream = stream
        self.max_lines = max_lines
        self._queue: queue.Queue[object] = queue.Queue(maxsize=max_lines)
        self._on_dropped = on_dropped
        self._lock = threading.Lock()
        self._dropped_pending = 0
        self.dropped = 0
        """Lines lost since the writer started (queue full, or the stream failed)."""
        self.written = 0
        self._fd = _fileno(stream)
        self._closed = False
        self._thread = threading.Thread(target=self._run, name=name, daemon=True)
        self._thread.start()
        atexit.register(self.close, DRAIN_AT_EXIT_S)

    # -- the caller's side ------------------------------------------------------------------------
    def write(self, text: str) -> int:
        """Queue ``text`` (whole lines); drop and count it when the queue is full."""
        if not text:
            return 0
        try:
            self._queue.put_nowait(text)
        except queue.Full:
            self._lost(1)
        return len(text)

    def flush(self) -> None:
        """Nothing to do here: the writer thread flushes whenever its queue runs empty."""

    def isatty(self) -> bool:
        try:
            return self.stream.isatty()
        except (AttributeError, ValueError):
            return False

    def fileno(self) -> int:
        if self._fd is None:
            raise OSError("this writer's stream has no file descriptor")
        return self._fd

    @property
    def queued(self) -> int:
        return self._queue.qsize()

    def drain(self, timeout_s: float) -> bool:
        """Wait until every queued line is written (True) or ``timeout_s`` passes (False)."""
        deadline = time.monotonic() + timeout_s
        while self._queue.unfinished_tasks:
            if time.monotonic() >= deadline or not self._thread.is_alive():
                return False
            time.sleep(0.005)
        return True

    def close(self, timeout_s: float = DRAIN_AT_EXIT_S) -> None:
        """Write what is queued (waiting at most ``timeout_s``) and stop the thread."""
        if self._closed:
            return
        self._closed = True
        atexit.unregister(self.close)
        if self.drain(timeout_s):
            with contextlib.suppress(queue.Full):
                self._queue.put_nowait(_STOP)
            self._thread.join(timeout_s)

    # -- the writer thread ------------------------------------------------------------------------
    def _lost(self, n: int) -> None:
        with self._lock:
            self._dropped_pending += n
            self.dropped += n

    def _run(self) -> None:
        while True:
            item = self._queue.get()
            try:
                if item is _STOP:
                    return
                assert isinstance(item, str)
                self._emit(item)
                if self._queue.empty():
                    self._flush_stream()
                    self._report_drops()
            finally:
                self._queue.task_done()

    def _report_drops(self) -> None:
        with self._lock:
            n, self._dropped_pending = self._dropped_pending, 0
        if n and self._on_dropped is not None:
            line = self._on_dropped(n)
            if line:
                self._emit(line if line.endswith("\n") else line + "\n")
                self._flush_stream()

    def _emit(self, text: str) -> None:
        try:
            if self._fd is not None:
                data = text.encode("utf-8", "replace")
                while data:
                    data = data[os.write(self._fd, data) :]
            else:
                self.stream.write(text)
            self.written += 1
        except (OSError, ValueError):
            self._lost(1)  # a closed or broken stream: the line is gone, and counted

    def _flush_stream(self) -> None:
        if self._fd is None:
            with contextlib.suppress(OSError, ValueError):
                self.stream.flush()


def _fileno(stream: IO[str]) -> int | None:
    """The stream's descriptor, after flushing what Python had buffered for it; None for in-memory."""
    try:
        fd = stream.fileno()
    except (AttributeError, OSError, ValueError):
        return None
    with contextlib.suppress(OSError, ValueError):
        stream.flush()
    return fd
