"""The CONFIG/ACK exchange of the AR.Drone 2.0 as a sans-IO state machine.

Owns: sending one ``AT*CONFIG`` at a time and waiting for the drone's acknowledgement (navdata state
bit 6, COMMAND_ACK), acknowledging it with ``AT*CTRL=seq,5,0`` and waiting for the bit to clear before
the next key (SDK ``ardrone_control_ack.c``), clearing a stale ACK first, ``AT*CONFIG_IDS`` right before
every session-scoped key, timeouts with bounded retries, and the done/failed results. Must not: open
sockets, read clocks (``now`` is an argument), import asyncio, number commands (``AtEncoder`` does).

Theory of operation (``poll(now, ack_bit)`` returns the commands to send now)::

    state        condition                  action                                  next state
    IDLE         queue empty                -                                       IDLE
    IDLE         next key, ack_bit set      CTRL 5,0 (stale ACK)                    CLEARING_STALE
    IDLE         next key, ack_bit clear    [CONFIG_IDS] + CONFIG                   WAIT_ACK
    CLEARING_..  ack_bit clear              (start the key, as from IDLE)           WAIT_ACK
    CLEARING_..  timeout, attempts left     CTRL 5,0 again                          CLEARING_STALE
    CLEARING_..  timeout, no attempts left  key failed "ack_stuck"                  IDLE
    WAIT_ACK     ack_bit set                key done; CTRL 5,0                      WAIT_CLEAR
    WAIT_ACK     timeout, attempts left     [CONFIG_IDS] + CONFIG again             WAIT_ACK
    WAIT_ACK     timeout, no attempts left  key failed "no_ack"                     IDLE
    WAIT_CLEAR   ack_bit clear              (start the next key, as from IDLE)      IDLE / ...
    WAIT_CLEAR   timeout, attempts left     CTRL 5,0 again                          WAIT_CLEAR
    WAIT_CLEAR   timeout, no attempts left  give up waiting (next key clears first) IDLE

A CONFIG_IDS + CONFIG pair is returned in one list, in that order: the caller must send them
adjacently so they take consecutive sequence numbers.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass
from enum import Enum
from typing import NamedTuple

from gesture_daemon.ardrone import at
from gesture_daemon.ardrone.at import AtCommand
from gesture_daemon.ardrone.errors import CommandValueError
from gesture_daemon.logs import get_logger

__all__ = ["ConfigFailure", "ConfigPhase", "ConfigSession"]

_log = get_logger("ardrone.config_session")


class ConfigPhase(Enum):
    IDLE = "idle"
    CLEARING_STALE = "clearing_stale"
    WAIT_ACK = "wait_ack"
    WAIT_CLEAR = "wait_clear"


class ConfigFailure(NamedTuple):
    """A key that was not acknowledged, with the reason (``no_ack``, ``ack_stuck``, ``queue_full``, ``reset``)."""

    key: str
    reason: str


@dataclass(frozen=True, slots=True)
class _Item:
    key: str
    value: str
    scoped: bool


class ConfigSession:
    """Serialises CONFIG commands through the drone's ACK handshake.

    ``session_id``/``profile_id``/``application_id`` are the multiconfig ids sent in ``CONFIG_IDS``
    before every key submitted with ``scoped=True``. Each wait lasts ``ack_timeout_s`` and is retried
    up to ``max_attempts`` times in all. At most ``max_pending`` keys wait in the queue; results keep
    the last ``max_results`` entries.
    """

    def __init__(
        self,
        session_id: str = "00000000",
        profile_id: str = "00000000",
        application_id: str = "00000000",
        *,
        ack_timeout_s: float = 0.5,
        max_attempts: int = 4,
        max_pending: int = 64,
        max_results: int = 256,
    ) -> None:
        if ack_timeout_s <= 0 or max_attempts < 1 or max_pending < 1 or max_results < 1:
            raise CommandValueError("ConfigSession limits must be positive")
        self._ids = at.config_ids(session_id, profile_id, application_id)
        self.ack_timeout_s = ack_timeout_s
        self.max_attempts = max_attempts
        self.max_pending = max_pending
        self._queue: deque[_Item] = deque()
        self._current: _Item | None = None
        self._phase = ConfigPhase.IDLE
        self._deadline = 0.0
        self._attempts = 0
        self._done: deque[str] = deque(maxlen=max_results)
        self._failed: deque[ConfigFailure] = deque(maxlen=max_results)

    # -- inputs -------------------------------------------------------------------------------

    def submit(self, key: str, value: str | bool | int | float, scoped: bool = False) -> bool:
        """Queue ``key = value``; False (and a ``queue_full`` failure) when ``max_pending`` keys wait.

        The key and value are validated now: an unusable one raises ``CommandValueError``.
        """
        at.config(key, value)  # validation only
        item = _Item(key, at.config_value(value), scoped)
        if len(self._queue) >= self.max_pending:
            self._fail(item, "queue_full")
            return False
        self._queue.append(item)
        _log.debug("config_queued", key=key, value=item.value, scoped=scoped, pending=len(self._queue))
        return True

    def reset(self) -> None:
        """Abandon the key in flight and every queued key (each recorded as failed, reason ``reset``)."""
        items = ([self._current] if self._current else []) + list(self._queue)
        self._queue.clear()
        for item in items:
            self._fail(item, "reset")
        self._current = None
        self._set_phase(ConfigPhase.IDLE)

    def poll(self, now: float, ack_bit: bool) -> list[AtCommand]:
        """Advance with the latest COMMAND_ACK bit seen in navdata; return the commands to send now."""
        phase = self._phase
        if phase is ConfigPhase.WAIT_ACK:
            assert self._current is not None
            if ack_bit:
                self._done.append(self._current.key)
                _log.info("config_acked", key=self._current.key, attempts=self._attempts)
                self._current = None
                return self._send_clear(now, ConfigPhase.WAIT_CLEAR, first=True)
            if now < self._deadline:
                return []
            if self._attempts < self.max_attempts:
                _log.info("config_retry", key=self._current.key, attempt=self._attempts + 1)
                return self._send_config(now)
            self._fail(self._current, "no_ack")
            self._current = None
            self._set_phase(ConfigPhase.IDLE)
            return self._start_next(now, ack_bit)
        if phase is ConfigPhase.WAIT_CLEAR:
            if not ack_bit:
                _log.debug("config_ack_cleared")
                self._set_phase(ConfigPhase.IDLE)
                return self._start_next(now, ack_bit)
            if now < self._deadline:
                return []
            if self._attempts < self.max_attempts:
                return self._send_clear(now, ConfigPhase.WAIT_CLEAR, first=False)
            _log.warning("config_ack_not_cleared", attempts=self._attempts)
            self._set_phase(ConfigPhase.IDLE)
            return self._start_next(now, ack_bit)
        if phase is ConfigPhase.CLEARING_STALE:
            assert self._current is not None
            if not ack_bit:
                self._attempts = 0
                return self._send_config(now)
            if now < self._deadline:
                return []
            if self._attempts < self.max_attempts:
                return self._send_clear(now, ConfigPhase.CLEARING_STALE, first=False)
            self._fail(self._current, "ack_stuck")
            self._current = None
            self._set_phase(ConfigPhase.IDLE)
            return []  # the next key starts on a later poll, with its own clearing attempts
        return self._start_next(now, ack_bit)

    # -- results ------------------------------------------------------------------------------

    @property
    def phase(self) -> ConfigPhase:
        return self._phase

    @property
    def in_flight(self) -> str | None:
        """The key being sent or awaiting its ACK, if any."""
        return self._current.key if self._current else None

    @property
    def pending(self) -> int:
        """Keys queued behind the one in flight."""
        return len(self._queue)

    @property
    def idle(self) -> bool:
        """True when nothing is queued or in flight and no ACK clear is awaited."""
        return self._phase is ConfigPhase.IDLE and not self._queue

    @property
    def done(self) -> list[str]:
        """Keys acknowledged by the drone, oldest first."""
        return list(self._done)

    @property
    def failed(self) -> list[ConfigFailure]:
        """Keys given up on, with the reason, oldest first."""
        return list(self._failed)

    # -- internals ----------------------------------------------------------------------------

    def _set_phase(self, phase: ConfigPhase) -> None:
        if phase is not self._phase:
            _log.debug("config_phase_changed", old=self._phase.value, new=phase.value)
            self._phase = phase

    def _fail(self, item: _Item, reason: str) -> None:
        self._failed.append(ConfigFailure(item.key, reason))
        _log.warning("config_failed", key=item.key, reason=reason)

    def _start_next(self, now: float, ack_bit: bool) -> list[AtCommand]:
        if not self._queue:
            return []
        self._current = self._queue.popleft()
        self._attempts = 0
        if ack_bit:
            _log.info("config_stale_ack_clearing", key=self._current.key)
            return self._send_clear(now, ConfigPhase.CLEARING_STALE, first=True)
        return self._send_config(now)

    def _send_config(self, now: float) -> list[AtCommand]:
        item = self._current
        assert item is not None
        self._attempts += 1
        self._deadline = now + self.ack_timeout_s
        self._set_phase(ConfigPhase.WAIT_ACK)
        cmd = AtCommand("CONFIG", (item.key, item.value))
        _log.info("config_sent", key=item.key, value=item.value, scoped=item.scoped, attempt=self._attempts)
        return [self._ids, cmd] if item.scoped else [cmd]

    def _send_clear(self, now: float, phase: ConfigPhase, *, first: bool) -> list[AtCommand]:
        self._attempts = 1 if first else self._attempts + 1
        self._deadline = now + self.ack_timeout_s
        self._set_phase(phase)
        _log.debug("config_ack_reset_sent", attempt=self._attempts, phase=phase.value)
        return [at.ctrl(at.CTRL_ACK)]
