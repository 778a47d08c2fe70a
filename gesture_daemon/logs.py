"""Structured logging with structlog.

Owns: the log format (JSON lines off a terminal, a readable console on one), UTC ISO timestamps,
the level, the stable event name, bound context, and the journald ``<N>`` priority prefix when stdout
is the journal. Must not: decide what is logged; event names belong to the code that emits them and
are documented in the README.

Use ``get_logger("component")`` everywhere; event names are snake_case nouns-and-verbs such as
``command_sent`` or ``failsafe_triggered``.
"""

from __future__ import annotations

import logging
import os
import sys
from typing import IO, Any, TextIO, cast

import structlog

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


def configure_logging(level: str = "info", fmt: str = "auto", stream: IO[str] | None = None) -> None:
    """Set up structlog for the whole process. Safe to call again (for example after SIGHUP)."""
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
        logger_factory=structlog.PrintLoggerFactory(file=cast(TextIO, stream)),
        cache_logger_on_first_use=False,
    )


def get_logger(component: str, **context: Any) -> structlog.typing.FilteringBoundLogger:
    """A logger bound to a component name (``component`` key in every event).

    Lazy: it follows the configuration current at each call, so module-level loggers created at import
    time honour a later ``configure_logging`` (level, format, stream).
    """
    return cast(structlog.typing.FilteringBoundLogger, structlog.get_logger(component=component, **context))
