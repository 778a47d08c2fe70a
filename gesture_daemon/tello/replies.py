"""Tello command replies (UDP 8889): classification and matching to the one command in flight.

Owns: ``classify_reply`` (``ok`` in any case, ``error …`` variants, ``out of range``, ``unknown
command …``, values read, the 32-byte binary packet starting 0xCC some drones send instead of the first
``ok``) and ``ReplyMatcher``: one outstanding command at a time, the rest first in first out, each
with its own deadline, ``rc`` sent at once and never waited for. Must not: open sockets, read clocks
(the caller passes ``now``), decide what to send.

Replies carry no tag, so a late one would land on whatever was sent next (a take-off "answered"
``90``, a ``battery?`` answered ``ok``). Two rules keep that from happening::

    shape     a control waits for ok/error, a read for a value/error: a value to a control or an
              "ok" to a read is discarded as late, never matched
    quiet     after a time-out nothing new is sent for ``late_guard_s``; any reply in that window is
              discarded as late (an urgent land/emergency still goes out at once and ends the window)

An urgent command that supersedes a waiting one cannot tell the next reply from the superseded
command's late one: that reply is ``Answered`` with ``ambiguous`` set, and the caller checks what the
drone shows instead (``link/tello_status.py``).

Theory of operation::

    submit(cmd) ─▶ rc:              datagram now, no wait
                   urgent, busy:    the waiting command is Superseded, cmd sent now
                   otherwise:       queued (bounded: Rejected when full) ─▶ sent when idle
    receive(bytes) ─▶ Answered(cmd, reply) | Discarded(reason)
    poll(now)      ─▶ TimedOut(cmd) once its deadline passed; the next queued command is Sent
    datagrams()    ─▶ what the transport must send now, in order
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass
from enum import Enum

from gesture_daemon.tello.commands import Command, ReplyKind
from gesture_daemon.tello.errors import ReplyError

__all__ = [
    "BINARY_MARK",
    "MAX_REPLY_SIZE",
    "Answered",
    "Discarded",
    "Event",
    "Rejected",
    "Reply",
    "ReplyMatcher",
    "ReplyType",
    "Sent",
    "Superseded",
    "TimedOut",
    "classify_reply",
]

#: First byte of the binary packet some drones answer the first ``command`` with.
BINARY_MARK = 0xCC
#: Longer replies are garbage (real ones are a few bytes; ``sn?`` is 14).
MAX_REPLY_SIZE = 256
_ERROR_PREFIXES = ("error", "out of range", "unknown command")


class ReplyType(Enum):
    OK = "ok"
    ERROR = "error"
    VALUE = "value"
    BINARY = "binary"


@dataclass(frozen=True)
class Reply:
    """One classified reply; ``text`` is stripped ASCII (hex for ``BINARY``)."""

    type: ReplyType
    text: str

    @property
    def ok(self) -> bool:
        return self.type is ReplyType.OK


def classify_reply(data: bytes) -> Reply:
    """Classify one reply datagram; raises ``ReplyError`` when it is not one."""
    if not data:
        raise ReplyError("empty reply")
    if len(data) > MAX_REPLY_SIZE:
        raise ReplyError(f"reply of {len(data)} bytes (at most {MAX_REPLY_SIZE})")
    if data[0] == BINARY_MARK:
        return Reply(ReplyType.BINARY, data[:32].hex())
    try:
        text = data.decode("ascii").strip(" \t\r\n\x00")
    except UnicodeDecodeError as exc:
        raise ReplyError(f"reply is not ASCII: {data[:32]!r}") from exc
    if not text or not text.isprintable():
        raise ReplyError(f"reply holds no printable text: {data[:32]!r}")
    low = text.lower()
    if low == "ok":
        return Reply(ReplyType.OK, text)
    if low.startswith(_ERROR_PREFIXES):
        return Reply(ReplyType.ERROR, text)
    return Reply(ReplyType.VALUE, text)


@dataclass(frozen=True)
class Sent:
    """``command`` went on the wire at ``at`` (rc included)."""

    command: Command
    at: float


@dataclass(frozen=True)
class Answered:
    """The reply to ``command``; ``reply.ok`` or an error text or the value read.

    ``ambiguous``: ``command`` superseded one whose reply never came, so this reply may be that
    one's (a take-off's late ``ok`` after our ``land``); the caller must not take it as proof.
    """

    command: Command
    reply: Reply
    elapsed_s: float
    ambiguous: bool = False


@dataclass(frozen=True)
class TimedOut:
    command: Command
    waited_s: float


@dataclass(frozen=True)
class Superseded:
    """``command`` was still waiting when the urgent ``by`` went out; its reply is no longer awaited."""

    command: Command
    by: Command


@dataclass(frozen=True)
class Rejected:
    """``command`` was not queued: ``reason`` (the queue is full)."""

    command: Command
    reason: str


@dataclass(frozen=True)
class Discarded:
    """A datagram on the command port matched to nothing: ``reason`` says why."""

    reason: str
    reply: Reply | None
    error: ReplyError | None = None


Event = Sent | Answered | TimedOut | Superseded | Rejected | Discarded


def _fits(expected: ReplyKind, reply: Reply) -> bool:
    if reply.type is ReplyType.ERROR:
        return True
    if expected is ReplyKind.ACK:
        return reply.type is ReplyType.OK
    if expected is ReplyKind.VALUE:
        return reply.type is ReplyType.VALUE
    return False


class ReplyMatcher:
    """One command in flight, the rest queued; see the module docstring for the rules."""

    def __init__(self, *, max_queue: int = 8, late_guard_s: float = 1.0) -> None:
        if max_queue < 1 or late_guard_s < 0:
            raise ValueError("max_queue must be >= 1 and late_guard_s >= 0")
        self._max_queue = max_queue
        self._late_guard_s = late_guard_s
        self._queue: deque[Command] = deque()
        self._outbox: list[bytes] = []
        self._waiting: Command | None = None
        self._owed = False  # the waiting command superseded one whose reply may still come
        self._sent_at = 0.0
        self._quiet_until = float("-inf")
        self.counters = {"sent": 0, "answered": 0, "timeouts": 0, "discarded": 0, "rejected": 0}

    @property
    def waiting(self) -> Command | None:
        """The command whose reply is awaited, if any."""
        return self._waiting

    @property
    def queued(self) -> int:
        return len(self._queue)

    def idle(self) -> bool:
        """Nothing awaited and nothing queued."""
        return self._waiting is None and not self._queue

    def datagrams(self) -> list[bytes]:
        """Drain what must be sent now, in order."""
        out, self._outbox = self._outbox, []
        return out

    def _send(self, command: Command, now: float) -> Sent:
        self._outbox.append(command.encode())
        self.counters["sent"] += 1
        if command.reply is not ReplyKind.NONE:
            self._waiting = command
            self._owed = False
            self._sent_at = now
        return Sent(command, now)

    def submit(self, command: Command, now: float) -> list[Event]:
        """Send ``command`` now or queue it (see the module docstring)."""
        if command.reply is ReplyKind.NONE:
            return [self._send(command, now)]
        if command.urgent:
            events: list[Event] = []
            owed = False
            if self._waiting is not None:
                events.append(Superseded(self._waiting, command))
                owed = True
            self._quiet_until = float("-inf")
            events.append(self._send(command, now))
            self._owed = owed
            return events
        if len(self._queue) >= self._max_queue:
            self.counters["rejected"] += 1
            return [Rejected(command, f"queue full ({self._max_queue} commands)")]
        self._queue.append(command)
        return self.poll(now)

    def receive(self, data: bytes, now: float) -> list[Event]:
        """One datagram from the drone's command port."""
        try:
            reply = classify_reply(data)
        except ReplyError as exc:
            return [self._discard("garbage", None, exc)]
        if reply.type is ReplyType.BINARY:
            return [self._discard("binary packet (not an SDK reply)", reply)]
        if now < self._quiet_until:
            return [self._discard("late (after a time-out)", reply)]
        waiting = self._waiting
        if waiting is None:
            return [self._discard("unsolicited (nothing awaited)", reply)]
        if not _fits(waiting.reply, reply):
            return [self._discard(f"late (does not fit {waiting.name!r})", reply)]
        self._waiting = None
        self.counters["answered"] += 1
        events: list[Event] = [Answered(waiting, reply, now - self._sent_at, ambiguous=self._owed)]
        self._owed = False
        events.extend(self.poll(now))
        return events

    def poll(self, now: float) -> list[Event]:
        """Time-outs and the next queued command."""
        events: list[Event] = []
        waiting = self._waiting
        if waiting is not None and now - self._sent_at >= waiting.timeout_s:
            self._waiting = None
            self.counters["timeouts"] += 1
            self._quiet_until = now + self._late_guard_s
            events.append(TimedOut(waiting, now - self._sent_at))
        if self._waiting is None and self._queue and now >= self._quiet_until:
            events.append(self._send(self._queue.popleft(), now))
        return events

    def clear(self) -> list[Command]:
        """Forget the queue (not the command in flight); returns what was dropped."""
        dropped = list(self._queue)
        self._queue.clear()
        return dropped

    def _discard(self, reason: str, reply: Reply | None, error: ReplyError | None = None) -> Discarded:
        self.counters["discarded"] += 1
        return Discarded(reason, reply, error)
