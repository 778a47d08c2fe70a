"""The systemd notification protocol (``sd_notify``), written for this project.

Owns: sending ``READY=1``, ``STATUS=...``, ``WATCHDOG=1``, ``STOPPING=1`` and ``RELOADING=1`` datagrams
to the socket named by ``NOTIFY_SOCKET`` (a filesystem path, or an abstract socket written ``@name``),
reading the watchdog period from ``WATCHDOG_USEC``/``WATCHDOG_PID``, and the asyncio
``WatchdogPinger`` that pings only while the daemon says it is healthy.

Must not: decide what "healthy" means (the daemon passes a ``healthy()`` callable), touch the drone,
or ever crash the daemon: a missing or broken socket is logged once and otherwise ignored.

Theory of operation: the protocol is one ``AF_UNIX``/``SOCK_DGRAM`` datagram per notification, made of
``KEY=value`` lines. Without ``NOTIFY_SOCKET`` (not started by systemd, or a unit without
``Type=notify``) every call is a no-op that returns ``False``. The watchdog keeps systemd from
restarting us only while pings arrive; withholding them when a task is wedged is how a hung daemon
gets restarted (``Restart=on-failure``) instead of hovering forever with nobody at the controls.
"""

from __future__ import annotations

import asyncio
import os
import socket
import time
from collections.abc import Awaitable, Callable, Mapping
from typing import Any

from gesture_daemon.logs import get_logger

__all__ = ["Notifier", "WatchdogPinger", "notify_address", "watchdog_interval_s"]

Sleep = Callable[[float], Awaitable[None]]


def notify_address(value: str | None) -> str | bytes | None:
    """The ``sendto`` address for a ``NOTIFY_SOCKET`` value, or ``None`` if unset or unsupported.

    ``/run/systemd/notify`` is a path socket; ``@name`` is the abstract socket ``\\0name``. Anything
    else (a relative path, ``vsock:`` addresses of newer systemd) is not supported here.
    """
    if not value:
        return None
    if value.startswith("@") and len(value) > 1:
        return b"\0" + value[1:].encode("utf-8")
    if value.startswith("/"):
        return value
    return None


def watchdog_interval_s(environ: Mapping[str, str] | None = None, pid: int | None = None) -> float | None:
    """How often to ping: half of ``WATCHDOG_USEC``, in seconds; ``None`` when no watchdog applies.

    ``WATCHDOG_PID``, when set, must be our pid (``pid`` defaults to ``os.getpid()``): the variable may
    have been inherited from a parent that is the real watched process.
    """
    env = os.environ if environ is None else environ
    raw_usec = env.get("WATCHDOG_USEC", "").strip()
    if not raw_usec:
        return None
    try:
        usec = int(raw_usec)
    except ValueError:
        return None
    if usec <= 0:
        return None
    raw_pid = env.get("WATCHDOG_PID", "").strip()
    if raw_pid:
        try:
            watched = int(raw_pid)
        except ValueError:
            return None
        if watched != (os.getpid() if pid is None else pid):
            return None
    return usec / 2 / 1_000_000


def _clean(text: str) -> str:
    """One line of text: newlines would start a new ``KEY=value`` field."""
    return " ".join(text.splitlines()).strip()


class Notifier:
    """Sends notifications to systemd; every method returns ``True`` if the datagram was sent.

    ``Notifier()`` reads ``NOTIFY_SOCKET`` from the environment; ``Notifier(address)`` takes the
    value explicitly (``"/path"`` or ``"@abstract"``; ``""`` means disabled). A failure to
    send (socket gone, queue full) is logged once as ``sdnotify_send_failed`` per run of failures and
    never raised.
    """

    def __init__(self, address: str | None = None, *, logger: Any = None) -> None:
        raw = os.environ.get("NOTIFY_SOCKET") if address is None else address
        self._raw = raw or ""
        self._address = notify_address(raw)
        self._logger = logger
        self._sock: socket.socket | None = None
        self._failing = False
        self.sent = 0
        """Datagrams sent."""
        self.failures = 0
        """Datagrams that could not be sent."""
        if raw and self._address is None:
            self._log.warning("sdnotify_unsupported_address", notify_socket=raw)

    @property
    def _log(self) -> Any:
        # Looked up at each use, so a logger set up (or re-set up on SIGHUP) after us is the one used.
        return self._logger if self._logger is not None else get_logger("sdnotify")

    @property
    def enabled(self) -> bool:
        """True when there is a socket to notify."""
        return self._address is not None

    def notify(self, *fields: str) -> bool:
        """Send ``KEY=value`` fields in one datagram. No-op (``False``) when disabled."""
        if self._address is None or not fields:
            return False
        payload = "\n".join(fields).encode("utf-8")
        try:
            if self._sock is None:
                self._sock = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM | socket.SOCK_CLOEXEC)
                self._sock.setblocking(False)  # never stall the event loop on a full receiver queue
            self._sock.sendto(payload, self._address)
        except OSError as err:
            self.failures += 1
            if not self._failing:
                self._failing = True
                self._log.warning(
                    "sdnotify_send_failed",
                    notify_socket=self._raw,
                    error=err.strerror or str(err),
                    errno=err.errno,
                    message=fields[0],
                )
            return False
        self.sent += 1
        if self._failing:
            self._failing = False
            self._log.info("sdnotify_send_recovered", notify_socket=self._raw, failures=self.failures)
        return True

    def ready(self, status: str | None = None) -> bool:
        """``READY=1`` (optionally with a ``STATUS=``): start-up is complete."""
        fields = ["READY=1"]
        if status is not None:
            fields.append(f"STATUS={_clean(status)}")
        return self.notify(*fields)

    def status(self, text: str) -> bool:
        """``STATUS=text``: the one-line status ``systemctl status`` shows."""
        return self.notify(f"STATUS={_clean(text)}")

    def watchdog(self) -> bool:
        """``WATCHDOG=1``: one keep-alive ping."""
        return self.notify("WATCHDOG=1")

    def stopping(self, status: str | None = None) -> bool:
        """``STOPPING=1``: shutdown (landing) has begun."""
        fields = ["STOPPING=1"]
        if status is not None:
            fields.append(f"STATUS={_clean(status)}")
        return self.notify(*fields)

    def reloading(self, monotonic_usec: int | None = None) -> bool:
        """``RELOADING=1`` with ``MONOTONIC_USEC`` (systemd 253+ wants it); send ``ready()`` when done."""
        usec = (
            time.clock_gettime_ns(time.CLOCK_MONOTONIC) // 1000 if monotonic_usec is None else monotonic_usec
        )
        return self.notify("RELOADING=1", f"MONOTONIC_USEC={usec}")

    def extend_timeout(self, seconds: float) -> bool:
        """``EXTEND_TIMEOUT_USEC``: ask for more time in the current start/stop phase."""
        return self.notify(f"EXTEND_TIMEOUT_USEC={max(0, round(seconds * 1_000_000))}")

    def close(self) -> None:
        """Close the socket (sending again reopens it)."""
        if self._sock is not None:
            self._sock.close()
            self._sock = None


class WatchdogPinger:
    """Pings ``WATCHDOG=1`` every ``interval_s`` while ``healthy()`` returns True.

    ``interval_s`` defaults to ``watchdog_interval_s()`` (half of ``WATCHDOG_USEC``); with no interval
    or a disabled notifier, ``run()`` returns at once. When ``healthy()`` is False (or raises) the ping
    is withheld and ``watchdog_withheld`` is logged; the first ping after that logs
    ``watchdog_resumed``. ``sleep`` is injectable so tests can drive the loop without a clock.
    """

    def __init__(
        self,
        notifier: Notifier,
        healthy: Callable[[], bool],
        interval_s: float | None = None,
        *,
        sleep: Sleep = asyncio.sleep,
        logger: Any = None,
    ) -> None:
        if interval_s is None:
            interval_s = watchdog_interval_s()
        if interval_s is not None and not interval_s > 0:
            raise ValueError(f"watchdog interval must be positive, got {interval_s!r}")
        self.notifier = notifier
        self.interval_s = interval_s
        self._healthy = healthy
        self._sleep = sleep
        self._logger = logger
        self.pings = 0
        """Pings sent."""
        self.withheld = 0
        """Pings withheld because the daemon was not healthy."""
        self._withholding = False

    @property
    def _log(self) -> Any:
        return self._logger if self._logger is not None else get_logger("sdnotify")

    @property
    def active(self) -> bool:
        """True when ``run()`` will actually ping."""
        return self.interval_s is not None and self.notifier.enabled

    def beat(self) -> bool:
        """One step of the loop: ping if healthy, else withhold and log. True if a ping was sent."""
        reason: str | None = None
        try:
            ok = bool(self._healthy())
        except Exception as err:  # a broken health check must not kill the watchdog task
            ok = False
            reason = f"{type(err).__name__}: {err}"
        if not ok:
            self.withheld += 1
            self._withholding = True
            self._log.warning("watchdog_withheld", withheld=self.withheld, error=reason)
            return False
        if self._withholding:
            self._withholding = False
            self._log.info("watchdog_resumed", withheld=self.withheld)
        sent = self.notifier.watchdog()
        if sent:
            self.pings += 1
        return sent

    async def run(self) -> None:
        """Beat, then sleep ``interval_s``, until cancelled. Returns at once when not ``active``."""
        interval_s = self.interval_s
        if interval_s is None or not self.notifier.enabled:
            return
        self._log.info("watchdog_started", interval_s=interval_s)
        while True:
            self.beat()
            await self._sleep(interval_s)
