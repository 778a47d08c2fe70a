"""The fixed-rate AT command sender (UDP to the drone's port 5556).

Owns: the one UDP socket AT commands leave from, the one ``AtEncoder`` (so every AT command of the
process shares one sequence counter), the deadline-based tick schedule (tick k is due at
``start + k * period``, so delays never accumulate into drift) and the period-jitter statistics.
Must not: decide what to send. Each tick it calls ``produce(now)`` and sends exactly what comes back;
``produce`` returning ``[]`` sends nothing, which is how the daemon withholds the keep-alive when it
is unhealthy (the drone's 2 s com watchdog then fires, by design). It never awaits anything but its
own timer: sending a datagram does not block.

Theory of operation::

    tick k due at start + k*period
      now = clock()                      record now - previous tick in the jitter ring
      commands = produce(now)            [] -> nothing sent
      datagrams = encoder.encode(...)    <= 1024 bytes each, sequence numbers continue
      transport.sendto(d) for each       OSError counted (send_errors), never raised
      late by more than a period         skip the missed ticks (missed_ticks += n), no burst
"""

from __future__ import annotations

import asyncio
import contextlib
import math
import socket
import time
from collections import deque
from collections.abc import Awaitable, Callable
from dataclasses import dataclass

from gesture_daemon.ardrone.at import AtCommand, AtEncoder
from gesture_daemon.errors import UserInputError
from gesture_daemon.logs import get_logger
from gesture_daemon.stats import percentile

Produce = Callable[[float], list[AtCommand]]

log = get_logger("link.command_loop")


@dataclass(frozen=True)
class PeriodStats:
    """Observed tick periods, in seconds, over the last ``count`` ticks."""

    count: int
    nominal_s: float
    p50_s: float
    p99_s: float
    max_s: float


class _AtProtocol(asyncio.DatagramProtocol):
    def __init__(self, owner: CommandLoop) -> None:
        self._owner = owner

    def error_received(self, exc: Exception) -> None:
        # ICMP port unreachable and friends: nobody listening (yet). Counted, never fatal.
        self._owner.send_errors += 1


def _percentile(values: list[float], q: float) -> float:
    """``stats.percentile`` with NaN for no values (a ``PeriodStats`` holds floats)."""
    value = percentile(values, 100.0 * q)
    return math.nan if value is None else value


async def resolve_ipv4(host: str, port: int) -> str:
    """The IPv4 address of ``host`` (a name or a literal); ``UserInputError`` if it cannot be resolved."""
    loop = asyncio.get_running_loop()
    try:
        infos = await loop.getaddrinfo(host, port, family=socket.AF_INET, type=socket.SOCK_DGRAM)
    except OSError as err:
        raise UserInputError(f"cannot resolve drone host {host!r}: {err}") from None
    return str(infos[0][4][0])


class CommandLoop:
    """Send ``produce(now)`` to ``host:port`` every ``1/rate_hz`` seconds.

    ``run()`` opens the socket (if ``start()`` was not awaited already), ticks until ``stop()`` is
    called or the task is cancelled, then closes the socket. Counters: ``ticks``, ``datagrams_sent``,
    ``commands_sent``, ``send_errors``, ``missed_ticks``. ``period_stats()`` gives p50/p99 of the
    measured periods over the last ``jitter_window`` ticks.
    """

    def __init__(
        self,
        host: str,
        port: int,
        rate_hz: float = 30.0,
        produce: Produce | None = None,
        *,
        encoder: AtEncoder | None = None,
        clock: Callable[[], float] = time.monotonic,
        jitter_window: int = 1024,
        local_host: str | None = None,
        local_port: int = 0,
        sleep: Callable[[float], Awaitable[None]] | None = None,
    ) -> None:
        if not rate_hz > 0:
            raise ValueError(f"rate_hz must be positive, got {rate_hz}")
        self.host = host
        self.port = port
        self.rate_hz = rate_hz
        self.period_s = 1.0 / rate_hz
        self._produce: Produce = produce if produce is not None else (lambda now: [])
        self.encoder = encoder if encoder is not None else AtEncoder()
        self._clock = clock
        self._sleep = sleep if sleep is not None else self._wait_stop
        self._periods: deque[float] = deque(maxlen=max(2, jitter_window))
        self._work_s: deque[float] = deque(maxlen=max(2, jitter_window))  # real time, whatever the clock
        self._local = (local_host, local_port) if local_host is not None else None
        self._transport: asyncio.DatagramTransport | None = None
        self._target: tuple[str, int] = (host, port)
        self._stop = asyncio.Event()
        self._last_tick: float | None = None
        self.ticks = 0
        self.datagrams_sent = 0
        self.commands_sent = 0
        self.send_errors = 0
        self.missed_ticks = 0

    @property
    def local_address(self) -> tuple[str, int] | None:
        """The (host, port) the AT socket is bound to, once started."""
        if self._transport is None:
            return None
        addr = self._transport.get_extra_info("sockname")
        return (str(addr[0]), int(addr[1])) if addr else None

    async def start(self) -> None:
        """Resolve the drone's address and open the UDP socket (idempotent).

        The socket is not connected, so a network that is not up yet (no route to the drone) only
        makes sends fail (counted in ``send_errors``) instead of failing the start. An unresolvable
        host or an unusable local address is a ``UserInputError``.
        """
        if self._transport is not None:
            return
        loop = asyncio.get_running_loop()
        self._target = (await resolve_ipv4(self.host, self.port), self.port)
        local = self._local if self._local is not None else ("0.0.0.0", 0)
        try:
            transport, _ = await loop.create_datagram_endpoint(
                lambda: _AtProtocol(self), local_addr=local, family=socket.AF_INET
            )
        except OSError as err:
            raise UserInputError(
                f"cannot bind the AT socket to {local[0]}:{local[1]}: {err.strerror}"
            ) from None
        self._transport = transport
        log.info("command_loop_started", host=self.host, port=self.port, rate_hz=self.rate_hz)

    def stop(self) -> None:
        """Ask ``run()`` to return after the current tick."""
        self._stop.set()

    def close(self) -> None:
        """Close the socket now."""
        if self._transport is not None:
            self._transport.close()
            self._transport = None

    def send_now(self, commands: list[AtCommand]) -> int:
        """Send ``commands`` immediately through the shared encoder; returns datagrams sent.

        For one-off sends outside the schedule (a last land on shutdown); the regular traffic goes
        through ``produce``.
        """
        return self._send(commands, self._clock())

    def _send(self, commands: list[AtCommand], now: float) -> int:
        if not commands or self._transport is None:
            return 0
        datagrams = self.encoder.encode(commands, now)
        for datagram in datagrams:
            try:
                self._transport.sendto(datagram, self._target)
            except OSError:
                self.send_errors += 1
                continue
            self.datagrams_sent += 1
            log.debug("at_sent", data=datagram.decode("ascii", "replace"))
        self.commands_sent += len(commands)
        return len(datagrams)

    def tick(self, now: float) -> int:
        """Run one tick at ``now``: produce, encode, send. Returns the number of datagrams sent."""
        self._count_tick(now)
        return self._send(self._produce(now), now)

    def _count_tick(self, now: float) -> None:
        if self._last_tick is not None:
            self._periods.append(now - self._last_tick)
        self._last_tick = now
        self.ticks += 1

    async def run(self) -> None:
        """Tick on schedule until ``stop()`` or cancellation; closes the socket on the way out."""
        await self.start()
        start = self._clock()
        k = 0
        try:
            while not self._stop.is_set():
                began = time.perf_counter()
                self.tick(self._clock())
                self._work_s.append(time.perf_counter() - began)
                k += 1
                now = self._clock()
                due = start + k * self.period_s
                if now - due > self.period_s:
                    behind = int((now - due) / self.period_s)
                    self.missed_ticks += behind
                    k += behind
                    due = start + k * self.period_s
                    log.warning("command_loop_late", missed_ticks=behind, total_missed=self.missed_ticks)
                await self._sleep(max(0.0, due - now))
        finally:
            self.close()
            stats = self.period_stats()
            log.info(
                "command_loop_stopped",
                ticks=self.ticks,
                datagrams_sent=self.datagrams_sent,
                send_errors=self.send_errors,
                missed_ticks=self.missed_ticks,
                period_p50_s=None if math.isnan(stats.p50_s) else round(stats.p50_s, 5),
                period_p99_s=None if math.isnan(stats.p99_s) else round(stats.p99_s, 5),
            )

    async def _wait_stop(self, delay: float) -> None:
        if delay <= 0:
            await asyncio.sleep(0)
            return
        with contextlib.suppress(TimeoutError):
            async with asyncio.timeout(delay):
                await self._stop.wait()

    def work_stats(self) -> PeriodStats:
        """p50, p99 and max of the real (wall-clock) time one tick took to produce, encode and send,
        over the same window: honest in lockstep too, where the periods are simulated time."""
        values = sorted(self._work_s)
        return PeriodStats(
            count=len(values),
            nominal_s=self.period_s,
            p50_s=_percentile(values, 0.50),
            p99_s=_percentile(values, 0.99),
            max_s=values[-1] if values else math.nan,
        )

    def period_stats(self) -> PeriodStats:
        """p50, p99 and max of the measured tick periods (NaN before two ticks)."""
        values = sorted(self._periods)
        return PeriodStats(
            count=len(values),
            nominal_s=self.period_s,
            p50_s=_percentile(values, 0.50),
            p99_s=_percentile(values, 0.99),
            max_s=values[-1] if values else math.nan,
        )
