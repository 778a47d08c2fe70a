"""The navdata link: UDP socket, trigger, bootstrap and the health of the drone's telemetry.

Owns: the navdata UDP socket (ephemeral or configured local port), the trigger datagram
``01 00 00 00`` to the drone's port 5554, re-triggering after silence, the bootstrap (leaving the
drone's bootstrap mode with ``general:navdata_demo`` and, in demo mode, ``general:navdata_options``
through a ``ConfigSession``, which clears a stale ACK first), re-bootstrapping when the bootstrap bit
comes back (the drone rebooted), ``AT*COMWDG`` when the com-watchdog bit is set, and the filters every
datagram passes before it is believed: sender address, structure, checksum, sequence number.
Must not: send AT commands itself or decide what to fly. Its AT commands (CONFIG, CTRL 5,0, COMWDG)
wait in ``pending_commands()``, which the daemon's ``produce()`` drains every tick, so that all AT
traffic shares the command loop's one sequence counter.

Theory of operation::

    datagram ─▶ from the drone's address?      no  ─▶ foreign_dropped
             ─▶ decode_navdata                 error ─▶ invalid
             ─▶ checksum_ok?                   no  ─▶ bad_checksum (not trusted: no state change)
             ─▶ NavdataSequence.accept         old ─▶ out_of_order
             ─▶ accepted: last_rx_s, link up, ConfigSession.poll(ack bit),
                bit 11 set, or bit 10 (demo) not the mode we want ─▶ bootstrap
                    (first / drone_rebooted / mode_mismatch / retry after the hold)
                bit 11 clear and bit 10 right ─▶ bootstrapped
                bit 30 (com watchdog, not in bootstrap) ─▶ COMWDG queued
                on_navdata(navdata, arrival_s)

    timer (every poll_interval_s):
        silent for retrigger_s ─▶ trigger again, reset the sequence filter, link lost
        ConfigSession.poll (timeouts, retries)
"""

from __future__ import annotations

import asyncio
import contextlib
import ipaddress
import socket
import time
from collections import deque
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from gesture_daemon.ardrone import at
from gesture_daemon.ardrone.at import AtCommand
from gesture_daemon.ardrone.config_session import ConfigSession
from gesture_daemon.ardrone.navdata import Navdata, NavdataSequence, StateFlag, Tag, decode_navdata
from gesture_daemon.errors import DroneDataError, UserInputError
from gesture_daemon.link.command_loop import resolve_ipv4
from gesture_daemon.logs import get_logger

if TYPE_CHECKING:
    from gesture_daemon.config import DroneConfig  # ctl's panic button must not wait for pydantic

TRIGGER = b"\x01\x00\x00\x00"

#: Options asked for in demo mode: demo + vision_detect (the firmware default, 65537), time, altitude, wifi.
DEMO_NAVDATA_OPTIONS = (
    (1 << Tag.DEMO) | (1 << Tag.VISION_DETECT) | (1 << Tag.TIME) | (1 << Tag.ALTITUDE) | (1 << Tag.WIFI)
)

OnNavdata = Callable[[Navdata, float], None]

log = get_logger("link.navdata")


def _ip_literal(host: str) -> str | None:
    try:
        return str(ipaddress.IPv4Address(host))
    except ValueError:
        return None


class _Throttle:
    """Log a repeated event at most once per ``interval_s`` (the counters carry the exact numbers)."""

    def __init__(self, interval_s: float = 1.0) -> None:
        self.interval_s = interval_s
        self._last: dict[str, float] = {}

    def ready(self, event: str, now: float) -> bool:
        last = self._last.get(event)
        if last is not None and now - last < self.interval_s:
            return False
        self._last[event] = now
        return True


class _NavProtocol(asyncio.DatagramProtocol):
    def __init__(self, owner: NavdataLink) -> None:
        self._owner = owner

    def datagram_received(self, data: bytes, addr: Any) -> None:
        self._owner.datagram_received(data, (str(addr[0]), int(addr[1])))

    def error_received(self, exc: Exception) -> None:
        self._owner.send_errors += 1


class NavdataLink:
    """Receive, filter and bootstrap navdata from ``host:port``.

    ``on_navdata(navdata, arrival_s)`` is called for every trusted, in-order packet (from the event
    loop; keep it short). An exception from it ends ``run()`` with that exception. ``latest`` and
    ``last_rx_s`` (``clock()`` time of the last trusted packet, None before one) are for the
    watchdog; ``link_up`` is False until the first trusted packet and after ``retrigger_s`` of silence.

    ``on_bootstrap(reason)`` runs when a bootstrap starts (``first``, ``drone_rebooted``,
    ``mode_mismatch``, ``retry``) right after the link queued its own keys: the daemon re-submits its
    CONFIGs there after a reboot (the reboot abandoned everything in flight).

    ``demo`` selects demo navdata (15 Hz, ``navdata_options`` added) or full navdata (200 Hz).
    With ``check_port`` the sender's port must be ``port`` as well as its address ``host``.
    """

    def __init__(
        self,
        host: str,
        port: int = 5554,
        *,
        on_navdata: OnNavdata | None = None,
        on_bootstrap: Callable[[str], None] | None = None,
        local_host: str = "0.0.0.0",
        local_port: int = 0,
        demo: bool = True,
        navdata_options: int | None = DEMO_NAVDATA_OPTIONS,
        retrigger_s: float = 1.0,
        rebootstrap_hold_s: float = 1.0,
        config_session: ConfigSession | None = None,
        check_port: bool = True,
        poll_interval_s: float = 0.05,
        max_pending: int = 64,
        clock: Callable[[], float] = time.monotonic,
    ) -> None:
        self.host = host
        self.port = port
        self.on_navdata = on_navdata
        self.on_bootstrap = on_bootstrap
        self._local = (local_host, local_port)
        self.demo = demo
        self.navdata_options = navdata_options
        self.retrigger_s = retrigger_s
        self.rebootstrap_hold_s = rebootstrap_hold_s
        self.config = config_session if config_session is not None else ConfigSession()
        self.check_port = check_port
        self.poll_interval_s = poll_interval_s
        self._clock = clock
        self._pending: deque[AtCommand] = deque(maxlen=max_pending)
        self._sequence = NavdataSequence()
        self._transport: asyncio.DatagramTransport | None = None
        self._drone_ip: str | None = _ip_literal(host)
        self._stop = asyncio.Event()
        self._failure: BaseException | None = None
        self._throttle = _Throttle()
        self._ack = False
        self._com_watchdog = False
        self._last_trigger_s: float | None = None
        self._bootstrap_started_s: float | None = None
        self._bootstrapped = False
        self.latest: Navdata | None = None
        self.latest_raw = b""
        """The bytes of ``latest`` as received (the flight recorder keeps them)."""
        self.last_rx_s: float | None = None
        self.link_up = False
        self.received = 0
        self.accepted = 0
        self.out_of_order = 0
        self.invalid = 0
        self.bad_checksum = 0
        self.foreign_dropped = 0
        self.triggers_sent = 0
        self.bootstraps = 0
        self.comwdg_queued = 0
        self.send_errors = 0
        self.pending_dropped = 0

    @classmethod
    def from_config(
        cls, drone: DroneConfig, on_navdata: OnNavdata | None = None, **overrides: Any
    ) -> NavdataLink:
        """A link set up from the ``drone:`` config section (``overrides`` win)."""
        kwargs: dict[str, Any] = {
            "on_navdata": on_navdata,
            "demo": drone.navdata_demo,
            "retrigger_s": drone.navdata_retrigger_s,
            "config_session": ConfigSession(
                drone.session_id,
                drone.profile_id,
                drone.application_id,
                ack_timeout_s=drone.config_ack_timeout_s,
                max_attempts=drone.config_retries + 1,
            ),
            "local_port": drone.navdata_local_port,
        }
        kwargs.update(overrides)
        return cls(drone.host, drone.state_port, **kwargs)

    # -- lifecycle ----------------------------------------------------------------------------

    @property
    def local_address(self) -> tuple[str, int] | None:
        """The (host, port) the navdata socket is bound to, once started."""
        if self._transport is None:
            return None
        addr = self._transport.get_extra_info("sockname")
        return (str(addr[0]), int(addr[1])) if addr else None

    @property
    def bootstrapped(self) -> bool:
        """True once the drone left bootstrap mode after our CONFIG (and has not rebooted since)."""
        return self._bootstrapped

    async def start(self) -> None:
        """Resolve the drone's address and bind the socket (idempotent); ``UserInputError`` if unusable."""
        if self._transport is not None:
            return
        loop = asyncio.get_running_loop()
        self._drone_ip = await resolve_ipv4(self.host, self.port)
        try:
            transport, _ = await loop.create_datagram_endpoint(
                lambda: _NavProtocol(self), local_addr=self._local, family=socket.AF_INET
            )
        except OSError as err:
            raise UserInputError(
                f"cannot bind the navdata socket to {self._local[0]}:{self._local[1]}: {err.strerror}"
            ) from None
        self._transport = transport
        log.info(
            "navdata_link_started",
            host=self.host,
            port=self.port,
            local=self.local_address,
            demo=self.demo,
        )

    def stop(self) -> None:
        """Ask ``run()`` to return."""
        self._stop.set()

    def close(self) -> None:
        if self._transport is not None:
            self._transport.close()
            self._transport = None

    async def run(self) -> None:
        """Trigger, watch for silence and drive config timeouts until ``stop()`` or cancellation."""
        await self.start()
        try:
            while not self._stop.is_set():
                if self._failure is not None:
                    raise self._failure
                self.poll(self._clock())
                with contextlib.suppress(TimeoutError):
                    async with asyncio.timeout(self.poll_interval_s):
                        await self._stop.wait()
            if self._failure is not None:
                raise self._failure
        finally:
            self.close()

    # -- what the daemon uses -----------------------------------------------------------------

    def pending_commands(self) -> list[AtCommand]:
        """Drain the AT commands this link wants sent (CONFIG_IDS+CONFIG pairs stay adjacent)."""
        out = list(self._pending)
        self._pending.clear()
        return out

    def submit_config(self, key: str, value: str | bool | int | float, scoped: bool = False) -> bool:
        """Queue a CONFIG through the link's ``ConfigSession``; results in ``config.done``/``failed``."""
        ok = self.config.submit(key, value, scoped)
        self._queue(self.config.poll(self._clock(), self._ack))
        return ok

    def stats(self) -> dict[str, int]:
        """Counters, for status reports and logs."""
        return {
            "received": self.received,
            "accepted": self.accepted,
            "out_of_order": self.out_of_order,
            "invalid": self.invalid,
            "bad_checksum": self.bad_checksum,
            "foreign_dropped": self.foreign_dropped,
            "triggers_sent": self.triggers_sent,
            "bootstraps": self.bootstraps,
            "comwdg_queued": self.comwdg_queued,
            "send_errors": self.send_errors,
        }

    # -- internals ----------------------------------------------------------------------------

    def _queue(self, commands: list[AtCommand]) -> None:
        for cmd in commands:
            if len(self._pending) == self._pending.maxlen:
                self.pending_dropped += 1
            self._pending.append(cmd)

    def _send_trigger(self, now: float) -> None:
        self._last_trigger_s = now
        self.triggers_sent += 1
        if self._transport is None:
            return
        try:
            self._transport.sendto(TRIGGER, (self._drone_ip or self.host, self.port))
        except OSError:
            self.send_errors += 1
        log.debug("navdata_trigger_sent", triggers=self.triggers_sent)

    def poll(self, now: float) -> None:
        """Timer work: re-trigger after silence, config timeouts. ``run()`` calls it periodically."""
        silent = self.last_rx_s is None or now - self.last_rx_s >= self.retrigger_s
        if silent and (self._last_trigger_s is None or now - self._last_trigger_s >= self.retrigger_s):
            if self.link_up:
                self.link_up = False
                assert self.last_rx_s is not None
                log.warning("navdata_link_lost", silence_s=round(now - self.last_rx_s, 3))
            if self._last_trigger_s is not None:
                self._sequence.reset("silence")
            self._send_trigger(now)
        self._queue(self.config.poll(now, self._ack))

    def _from_drone(self, addr: tuple[str, int]) -> bool:
        if addr[0] != self._drone_ip:
            return False
        return not self.check_port or addr[1] == self.port

    def datagram_received(self, data: bytes, addr: tuple[str, int]) -> None:
        """Filter and handle one datagram (the protocol calls this; tests may too)."""
        now = self._clock()
        self.received += 1
        if not self._from_drone(addr):
            self.foreign_dropped += 1
            if self._throttle.ready("navdata_foreign_dropped", now):
                log.warning(
                    "navdata_foreign_dropped", sender=f"{addr[0]}:{addr[1]}", count=self.foreign_dropped
                )
            return
        try:
            nav = decode_navdata(data)
        except DroneDataError as err:
            self.invalid += 1
            if self._throttle.ready("navdata_invalid", now):
                log.warning("navdata_invalid", error=str(err), size=len(data), count=self.invalid)
            return
        if not nav.checksum_ok:
            self.bad_checksum += 1
            if self._throttle.ready("navdata_bad_checksum", now):
                log.warning("navdata_bad_checksum", sequence=nav.sequence, count=self.bad_checksum)
            return
        com_watchdog = nav.flag(StateFlag.COM_WATCHDOG)
        if not self._sequence.accept(nav.sequence, com_watchdog):
            self.out_of_order += 1
            log.debug("navdata_out_of_order", sequence=nav.sequence, last=self._sequence.last)
            return
        self.latest_raw = bytes(data)
        self._accept(nav, now, com_watchdog)

    def _accept(self, nav: Navdata, now: float, com_watchdog: bool) -> None:
        self.accepted += 1
        self.last_rx_s = now
        self.latest = nav
        if not self.link_up:
            self.link_up = True
            log.info("navdata_link_up", sequence=nav.sequence, state=f"0x{nav.state:08x}")
        self._ack = nav.flag(StateFlag.COMMAND_ACK)
        bootstrap = nav.flag(StateFlag.NAVDATA_BOOTSTRAP)
        if bootstrap or nav.flag(StateFlag.NAVDATA_DEMO) != self.demo:
            self._maybe_bootstrap(now, bootstrap)
        elif (self._bootstrap_started_s is not None and self.config.idle) or (
            self._bootstrap_started_s is None and not self._bootstrapped
        ):
            if self._bootstrap_started_s is not None:
                log.info(
                    "navdata_bootstrap_done",
                    demo=self.demo,
                    duration_s=round(now - self._bootstrap_started_s, 3),
                )
            self._bootstrap_started_s = None
            self._bootstrapped = True
        self._queue(self.config.poll(now, self._ack))
        if com_watchdog and not bootstrap:
            if not self._com_watchdog:
                log.info("navdata_com_watchdog", sequence=nav.sequence)
            if not any(c.name == "COMWDG" for c in self._pending):
                self._queue([at.comwdg()])
                self.comwdg_queued += 1
        self._com_watchdog = com_watchdog
        if self.on_navdata is not None:
            try:
                self.on_navdata(nav, now)
            except Exception as err:
                log.error("navdata_callback_failed", error=repr(err))
                self._failure = err
                self._stop.set()

    def _maybe_bootstrap(self, now: float, bootstrap_bit: bool) -> None:
        if self._bootstrap_started_s is not None:
            # in progress: retry only once the configs finished without effect and the hold passed
            if not self.config.idle or now - self._bootstrap_started_s < self.rebootstrap_hold_s:
                return
            reason = "retry"
        elif not bootstrap_bit:
            reason = "mode_mismatch"
        else:
            reason = "drone_rebooted" if self._bootstrapped else "first"
        self._bootstrapped = False
        self._bootstrap_started_s = now
        self.bootstraps += 1
        log.info("navdata_bootstrap", reason=reason, demo=self.demo, attempt=self.bootstraps)
        if reason == "drone_rebooted":
            self.config.reset()  # whatever was in flight died with the drone's old session
        self.config.submit("general:navdata_demo", self.demo)
        if self.demo and self.navdata_options is not None:
            self.config.submit("general:navdata_options", self.navdata_options)
        if self.on_bootstrap is not None:
            self.on_bootstrap(reason)
