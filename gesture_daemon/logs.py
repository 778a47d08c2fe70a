"""Structured logging with structlog.

Owns: the log format (JSON lines off a terminal, a readable console on one), UTC ISO timestamps,
the level, the stable event name, bound context, and the journald ``<N>`` priority prefix when stdout
is the journal, and that no log line can block the event loop: a stream with a file descriptor (a
terminal, a pipe, the journal, a file) is written by one thread through a bounded queue
(``log_writer.LineWriter``); lines dropped while it is full are counted and reported as one
``log_records_dropped`` event once the writer catches up. Must not: decide what is logged; event
names belong to the code that emits them and are documented in the README.

Use ``get_logger("component")`` everywhere; event names are snake_case nouns-and-verbs such as
``command_sent`` or ``failsafe_triggered``.
"""

from __future__ import annotations

import logging
import os
import sys
from typing import IO, Any, TextIO, cast

import structlog

from gesture_daemon.log_writer import DEFAULT_MAX_LINES, LineWriter

_LEVELS = {"debug": logging.DEBUG, "info": logging.INFO, "warning": logging.WARNING, "error": logging.ERROR}

# syslog priorities for journald's SyslogLevelPrefix: <3> err, <4> warning, <6> info, <7> debug.
_PRIORITY = {"critical": 2, "error": 3, "warning": 4, "info": 6, "debug": 7}


class _PrefixedJSONRenderer:
    """JSON renderer that prefixes ``<N>`` so journald records the right priority."""

    def __init__(self, prefix: bool) -> None:
        self._json = structlog.processors.JSONRenderer(sort_keys=False)
        self._prefix = prefix

    def __call__(self, logger: Any, name: str, event_dict: structlog.typing.EventDict) -> str:
        level = str(event_dict.get("level", "info"))
        text = str(self._json(logger, name, event_dict))
        if self._prefix:
            return f"<{_PRIORITY.get(level, 6)}>{text}"
        return text


def stdout_is_journal(stream: IO[str] | None = None) -> bool:
    """True when stdout is connected to journald (systemd sets JOURNAL_STREAM to its dev:inode)."""
    stream = stream or sys.stdout
    value = os.environ.get("JOURNAL_STREAM", "")
    if not value or ":" not in value:
        return False
    try:
        st = os.fstat(stream.fileno())
    except (OSError, ValueError, AttributeError):
        return False
    dev, _, ino = value.partition(":")
    return f"{st.st_dev}:{st.st_ino}" == f"{dev}:{ino}"


_writers: dict[int, LineWriter] = {}
"""One queued writer per file descriptor, shared by the log and the narration on the same stream."""


def output_for(stream: IO[str], max_lines: int = DEFAULT_MAX_LINES) -> IO[str]:
    """A non-blocking sink for ``stream``: its queued writer, or the stream itself when it is in memory
    (a ``StringIO`` never blocks, and tests read it at once)."""
    try:
        fd = stream.fileno()
    except (AttributeError, OSError, ValueError):
        return stream
    writer = _writers.get(fd)
    if writer is None or writer.stream is not stream or writer.max_lines != max_lines:
        if writer is not None:
            writer.close()
        writer = LineWriter(stream, max_lines=max_lines, on_dropped=_dropped_line)
        _writers[fd] = writer
    return cast(IO[str], writer)


def flush_outputs(timeout_s: float = 5.0) -> bool:
    """Wait until the queued writers have written every line (True), or ``timeout_s`` passes."""
    return all(w.drain(timeout_s) for w in list(_writers.values()))


def close_outputs(timeout_s: float = 2.0) -> None:
    """Write out what the queued writers hold (each waits at most ``timeout_s``) and stop them.

    Call before closing a stream that was given to ``configure_logging`` or ``output_for``."""
    while _writers:
        _fd, writer = _writers.popitem()
        writer.close(timeout_s)


def dropped_lines() -> int:
    """Lines lost by the queued writers since they started (full queue or a broken stream)."""
    return sum(w.dropped for w in _writers.values())


def _dropped_line(n: int) -> str | None:
    """The ``log_records_dropped`` event, logged through the current configuration (it is queued like
    any other line: the writer thread calls this once its queue is empty)."""
    get_logger("logs").warning("log_records_dropped", count=n)
    return None


def configure_logging(
    level: str = "info",
    fmt: str = "auto",
    stream: IO[str] | None = None,
    queue_lines: int = DEFAULT_MAX_LINES,
) -> None:
    """Set up structlog for the whole process. Safe to call again (for example after SIGHUP).

    ``queue_lines`` bounds the lines waiting for the writer thread of a stream with a descriptor."""
    stream = stream or sys.stdout
    if fmt == "auto":
        try:
            fmt = "console" if stream.isatty() else "json"
        except (AttributeError, ValueError):
            fmt = "json"
    shared: list[Any] = [
        structlog.contextvars.merge_contextvars,
        structlog.processors.add_log_level,
        structlog.processors.TimeStamper(fmt="iso", utc=True, key="timestamp"),
        structlog.processors.format_exc_info,
    ]
    renderer: Any
    if fmt == "console":
        renderer = structlog.dev.ConsoleRenderer(colors=False)
    else:
        renderer = _PrefixedJSONRenderer(prefix=stdout_is_journal(stream))
    structlog.configure(
        processors=[*shared, renderer],
        wrapper_class=structlog.make_filtering_bound_logger(_LEVELS.get(level, logging.INFO)),
        logger_factory=structlog.WriteLoggerFactory(file=cast(TextIO, output_for(stream, queue_lines))),
        cache_logger_on_first_use=False,
    )


def get_logger(component: str, **context: Any) -> structlog.typing.FilteringBoundLogger:
    """A logger bound to a component name (``component`` key in every event).

    Lazy: it follows the configuration current at each call, so module-level loggers created at import
    time honour a later ``configure_logging`` (level, format, stream).
    """
    return cast(structlog.typing.FilteringBoundLogger, structlog.get_logger(component=component, **context))
