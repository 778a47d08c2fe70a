"""The Tello behind the daemon: command, state and video sockets around the ``tello/`` core.

Owns: the command socket (SDK mode with retries, ``streamon``, the pilot's decisions turned into
``takeoff``/``land``/``emergency`` with their replies and time-outs, and ``rc`` at the command
loop's rate), the state socket (lines from the drone's address only, parsed and mapped to
``DroneStatus`` by ``TelloStatusTracker``), and the video socket (datagrams reassembled into access
units, handed on as ``PaveFrame`` so the daemon's decoder path is the AR.Drone's). Must not: decide
what to fly (the pilot's ``Decision`` says it), decode H.264, touch the AR.Drone links.

The daemon sees three parts with the AR.Drone links' shape: ``state`` (``start``/``run``/``close``/
``link_up``), ``commands`` (a ``CommandLoop`` whose tick runs ``TelloLink.tick``) and ``video``
(``run``/``stop``/``frames``/``connected``).

The pilot's ``Decision`` is read in one place, ``TelloLink._intent_from``, into a ``TickIntent``
(ready, keep-alive, fly, emergency, motion; fly and emergency from the pilot's drone-neutral
``Decision.intent``). TickIntent → wire, every tick::

    not in SDK mode              "command" every SDK_RETRY_S (nothing else is taken before it)
    in SDK mode, no stream       "streamon"; a failure is retried after 1, 2, 4, 8, 8 ... s
    emergency (rising)           the queue dropped, "emergency" (urgent: goes out at once)
    fly low, airborne            "rc 0 0 0 0" if the sticks are set, the queue dropped, "land"
                                 (urgent), again every LAND_RETRY_S until the drone shows it is down;
                                 healthy or not
    fly high, landed             "takeoff" once per gesture (the intent released, then held again),
                                 only when no command waits or is queued; a refusal needs a new one
    flying, keep-alive earned    "rc a b c d" from the motion (hover: rc 0 0 0 0)

Keep-alive is earned as on the AR.Drone: while the daemon is not healthy (and not shutting down),
neither ``rc`` nor ``takeoff`` is sent, so a wedged daemon lets the Tello's own rule land it after
15 s without a command; ``land`` still goes. A Tello keeps flying its last ``rc``, so the sticks are
zeroed on every way out of flying (withheld keep-alive, land, state silence, a landing the state
lines show). State lines silent for ``state_silence_s`` (Wi-Fi lost, a reboot): SDK mode and the
stream are entered again, with a fresh video reassembler. The phase is ``TelloStatusTracker``'s:
the state lines win over replies (``link/tello_status.py``).

Sans-IO use (tests, a driver of one's own): pass ``sink`` (each datagram to send) and feed what the
drone sends through ``feed_reply`` / ``feed_state`` / ``feed_video``; no socket is needed.
"""

from __future__ import annotations

import asyncio
import contextlib
import math
import socket
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from gesture_daemon.ardrone.at import AtCommand
from gesture_daemon.ardrone.pave import PAVE_HEADER_SIZE, FrameType, PaveFrame, PaveHeader
from gesture_daemon.config import DroneConfig
from gesture_daemon.control.events import DroneStatus
from gesture_daemon.control.pilot import Intent
from gesture_daemon.errors import UserInputError
from gesture_daemon.link.command_loop import CommandLoop, resolve_ipv4
from gesture_daemon.link.tello_status import Change, TelloPhase, TelloStatusTracker
from gesture_daemon.logs import get_logger
from gesture_daemon.tello import commands as tc
from gesture_daemon.tello.errors import StateError
from gesture_daemon.tello.replies import (
    Answered,
    Discarded,
    Event,
    Rejected,
    ReplyMatcher,
    Sent,
    Superseded,
    TimedOut,
)
from gesture_daemon.tello.state import TelloState, parse_state
from gesture_daemon.tello.video import AccessUnit, VideoReassembler

SDK_RETRY_S = 1.0
LAND_RETRY_S = 3.0
STATE_LINK_TIMEOUT_S = 1.0
#: State lines silent this long (ten 10 Hz lines): SDK mode and the stream are entered again.
STATE_SILENCE_S = 1.0
#: A failed ``streamon`` is sent again after this, doubling up to the maximum.
STREAM_RETRY_S = 1.0
STREAM_RETRY_MAX_S = 8.0
ZERO_RC = "rc 0 0 0 0"
VIDEO_TIMEOUT_S = 2.0
VIDEO_WIDTH, VIDEO_HEIGHT = 960, 720

log = get_logger("link.tello")

Decide = Callable[[float], Any]
"""``decide(now)`` → the pilot's ``Decision`` for this tick (None: no decision, land)."""
OnStatus = Callable[[DroneStatus, float], None]
OnFrame = Callable[[PaveFrame, float], None]


def as_pave_frame(unit: AccessUnit, number: int, arrival_s: float) -> PaveFrame:
    """An access unit dressed as a PaVE frame for the decoder (IDR when it carries an SPS and an IDR)."""
    sync = unit.keyframe and unit.has_parameters
    header = PaveHeader(
        version=2,
        video_codec=4,
        header_size=PAVE_HEADER_SIZE,
        payload_size=len(unit.data),
        encoded_width=VIDEO_WIDTH,
        encoded_height=VIDEO_HEIGHT,
        display_width=VIDEO_WIDTH,
        display_height=VIDEO_HEIGHT,
        frame_number=number,
        timestamp_ms=int(arrival_s * 1000) & 0xFFFFFFFF,
        total_chunks=1,
        chunk_index=0,
        frame_type=FrameType.IDR if sync else FrameType.P,
        control=0,
        stream_byte_position_lw=0,
        stream_byte_position_uw=0,
        stream_id=0,
        total_slices=1,
        slice_index=0,
        header1_size=0,
        header2_size=0,
        reserved2=b"\x00\x00",
        advertised_size=len(unit.data),
        reserved3=bytes(12),
    )
    return PaveFrame(header, unit.data)


@dataclass(frozen=True)
class TickIntent:
    """What the pilot wants of the Tello this tick (``TelloLink._intent_from`` makes it)."""

    ready: bool
    """False until the pilot has a status: nothing but SDK mode and the stream."""
    keepalive: bool
    """The control layer earns the keep-alive (or shuts down); the link also asks ``healthy``."""
    fly: bool
    """Be in the air: held high it takes off once per gesture; low, it lands."""
    emergency: bool
    """Cut the motors."""
    motion: tuple[float, float, float, float] | None
    """Sticks (roll, pitch, gaz, yaw in −1..1), or None to hover."""


LAST_DITCH_ROUNDS = 10
LAST_DITCH_GAP_S = 0.2


async def last_ditch_land(host: str, port: int, *, emergency: bool) -> int:
    """The daemon's core died: from a fresh socket, ``command`` (SDK mode, in case a reboot lost it)
    and ``land`` LAST_DITCH_ROUNDS times LAST_DITCH_GAP_S apart, then ``emergency`` three times only
    when ``emergency`` (``drone.tello_last_ditch_emergency``: the motors stop, it falls). Returns the
    datagrams sent; an ``OSError`` (no route) is logged, not raised."""
    sent = 0
    log.warning("tello_last_ditch_land", host=host, port=port, emergency=emergency)
    try:
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as sock:
            for _ in range(LAST_DITCH_ROUNDS):
                for data in (b"command", b"land"):
                    sock.sendto(data, (host, port))
                    sent += 1
                await asyncio.sleep(LAST_DITCH_GAP_S)
            if emergency:
                for _ in range(3):
                    sock.sendto(b"emergency", (host, port))
                    sent += 1
    except OSError as err:
        log.error("last_ditch_land_failed", error=str(err), sent=sent)
    return sent


class _Datagrams(asyncio.DatagramProtocol):
    def __init__(self, deliver: Callable[[bytes, tuple[str, int]], None]) -> None:
        self._deliver = deliver

    def datagram_received(self, data: bytes, addr: Any) -> None:
        self._deliver(data, (str(addr[0]), int(addr[1])))

    def error_received(self, exc: Exception) -> None:
        log.debug("tello_socket_error", error=str(exc))


class _Part:
    """A socket-less part with the AR.Drone links' run/stop shape (``run`` waits for ``stop``)."""

    def __init__(self) -> None:
        self._stop = asyncio.Event()

    def stop(self) -> None:
        self._stop.set()

    async def run(self) -> None:
        await self._stop.wait()


class TelloStateSide(_Part):
    def __init__(self, owner: TelloLink) -> None:
        super().__init__()
        self._owner = owner

    async def start(self) -> None:
        await self._owner.start()

    def close(self) -> None:
        self._owner.close()

    @property
    def link_up(self) -> bool:
        last = self._owner.last_state_s
        return last is not None and self._owner.clock() - last < STATE_LINK_TIMEOUT_S

    def pending_commands(self) -> list[AtCommand]:
        return []


class TelloVideoSide(_Part):
    def __init__(self, owner: TelloLink) -> None:
        super().__init__()
        self._owner = owner

    @property
    def frames(self) -> int:
        return self._owner.frames

    @property
    def connected(self) -> bool:
        last = self._owner.last_video_s
        return last is not None and self._owner.clock() - last < VIDEO_TIMEOUT_S


class TelloCommandLoop(CommandLoop):
    """The daemon's command loop for a Tello: the schedule and jitter figures are ``CommandLoop``'s,
    each tick is ``TelloLink.tick`` (the socket is the link's)."""

    def __init__(self, owner: TelloLink, rate_hz: float, clock: Callable[[], float]) -> None:
        super().__init__(owner.host, owner.command_port, rate_hz, clock=clock)
        self._owner = owner

    async def start(self) -> None:
        await self._owner.start()

    def close(self) -> None:
        self._owner.close()

    def tick(self, now: float) -> int:
        self._count_tick(now)
        return self._owner.tick(now)


class TelloLink:
    """One Tello: see the module docstring. ``start()`` binds the three sockets."""

    def __init__(
        self,
        host: str,
        command_port: int,
        state_port: int,
        video_port: int,
        *,
        rate_hz: float,
        decide: Decide,
        healthy: Callable[[float], bool],
        on_status: OnStatus,
        on_frame: OnFrame,
        clock: Callable[[], float] = time.monotonic,
        local_host: str = "0.0.0.0",
        state_silence_s: float = STATE_SILENCE_S,
        sink: Callable[[bytes], None] | None = None,
    ) -> None:
        self.host = host
        self.command_port = command_port
        self.state_port = state_port
        self.video_port = video_port
        self.clock = clock
        self._decide = decide
        self._healthy = healthy
        self._on_status = on_status
        self._on_frame = on_frame
        self._local_host = local_host
        self.matcher = ReplyMatcher()
        self.tracker = TelloStatusTracker()
        self.reassembler = VideoReassembler()
        self._transports: list[asyncio.DatagramTransport] = []
        self._cmd: asyncio.DatagramTransport | None = None
        self._drone_ip: str | None = None
        self._starting: asyncio.Lock | None = None
        self.state_silence_s = state_silence_s
        self._sink = sink
        self.sdk_mode = False
        self._sdk_since_s = -math.inf
        self._next_sdk_s = -math.inf
        self.streaming = False
        self._next_stream_s = -math.inf
        self._stream_backoff_s = STREAM_RETRY_S
        self._last_land_s = -math.inf
        self._emergency_sent = False
        self._withheld = False
        self._takeoff_armed = True
        self._sticks_zero = True
        self.last_state: TelloState | None = None
        self.last_state_s: float | None = None
        self.last_video_s: float | None = None
        self.frames = 0
        self.counters = {
            "state_lines": 0,
            "state_errors": 0,
            "foreign": 0,
            "rc_sent": 0,
            "send_errors": 0,
            "sdk_reentries": 0,
        }
        self.state = TelloStateSide(self)
        self.commands = TelloCommandLoop(self, rate_hz, clock)
        self.video = TelloVideoSide(self)

    @classmethod
    def from_config(cls, drone: DroneConfig, **kwargs: Any) -> TelloLink:
        return cls(
            drone.host,
            drone.command_port,
            drone.state_port,
            drone.video_port,
            rate_hz=drone.command_rate_hz,
            **kwargs,
        )

    # ---- sockets ----------------------------------------------------------------------------------

    async def start(self) -> None:
        """Resolve the drone, bind command (any port), state and video sockets (idempotent)."""
        if self._starting is None:
            self._starting = asyncio.Lock()
        async with self._starting:
            if self._cmd is not None:
                return
            loop = asyncio.get_running_loop()
            self._drone_ip = await resolve_ipv4(self.host, self.command_port)
            binds = [
                (0, self._on_reply, "command"),
                (self.state_port, self._on_state_datagram, "state"),
                (self.video_port, self._on_video_datagram, "video"),
            ]
            for port, deliver, what in binds:
                try:
                    transport, _ = await loop.create_datagram_endpoint(
                        lambda d=deliver: _Datagrams(d),  # type: ignore[misc]
                        local_addr=(self._local_host, port),
                        family=socket.AF_INET,
                    )
                except OSError as err:
                    self.close()
                    raise UserInputError(
                        f"cannot bind the Tello {what} socket to {self._local_host}:{port}: {err.strerror}"
                    ) from None
                sock = transport.get_extra_info("socket")
                if what == "video" and sock is not None:
                    with contextlib.suppress(OSError):
                        sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 1 << 20)
                self._transports.append(transport)
                if what == "command":
                    self._cmd = transport
            log.info(
                "tello_link_started",
                host=self.host,
                command_port=self.command_port,
                state_port=self.state_port,
                video_port=self.video_port,
            )

    def close(self) -> None:
        for t in self._transports:
            t.close()
        self._transports.clear()
        self._cmd = None

    def _send(self) -> int:
        sent = 0
        for data in self.matcher.datagrams():
            if self._sink is not None:
                self._sink(data)
                sent += 1
                continue
            if self._cmd is None or self._drone_ip is None:
                self.counters["send_errors"] += 1
                continue
            try:
                self._cmd.sendto(data, (self._drone_ip, self.command_port))
            except OSError:
                self.counters["send_errors"] += 1
                continue
            sent += 1
        return sent

    def send_now(self, command: tc.Command) -> int:
        """Send ``command`` outside the tick (the daemon's last land)."""
        now = self.clock()
        self._handle(self.matcher.submit(command, now), now)
        return self._send()

    # ---- the tick ---------------------------------------------------------------------------------

    @staticmethod
    def _intent_from(decision: Any) -> TickIntent:
        """The one place the pilot's ``Decision`` is read (None: the pilot failed, land)."""
        if decision is None:
            return TickIntent(ready=True, keepalive=True, fly=False, emergency=False, motion=None)
        return TickIntent(
            ready=bool(decision.ready),
            keepalive=bool(decision.shutting_down or decision.keepalive),
            fly=decision.intent.airborne,
            emergency=decision.intent is Intent.EMERGENCY,
            motion=decision.motion,
        )

    def tick(self, now: float) -> int:
        """One command-loop tick: the pilot's decision to the wire. Returns the datagrams sent."""
        return self.apply(self._decide(now), now)

    def apply(self, decision: Any, now: float) -> int:
        """``decision`` (the pilot's; None: land) to the wire at ``now``. Returns the datagrams sent."""
        intent = self._intent_from(decision)
        self._handle(self.matcher.poll(now), now)
        self._watch_state(now)
        if not intent.fly:
            self._takeoff_armed = True  # released: the next hold is a fresh take-off gesture
        if not self.sdk_mode:
            if now >= self._next_sdk_s and self.matcher.waiting is None:
                self._next_sdk_s = now + SDK_RETRY_S
                self._handle(self.matcher.submit(tc.sdk_mode(), now), now)
            return self._send()
        if not self.streaming and now >= self._next_stream_s:
            self._next_stream_s = math.inf  # until it is answered
            self._handle(self.matcher.submit(tc.streamon(), now), now)
        if not intent.ready:
            return self._send()
        phase = self.tracker.phase
        if intent.emergency:
            if not self._emergency_sent:
                self._emergency_sent = True
                self._drop_queue("emergency")
                self._handle(self.matcher.submit(tc.emergency(), now), now)
            return self._send()
        self._emergency_sent = False
        if not intent.fly:
            # Landing needs no health: a wedged daemon still lands (and retries) when asked to.
            if phase in (TelloPhase.TAKING_OFF, TelloPhase.FLYING, TelloPhase.LANDING):
                self._land(now)
            return self._send()
        earned = intent.keepalive and self._healthy(now)
        if not earned:
            if not self._withheld:
                # A Tello keeps its last sticks: zero them once, then silence (its 15 s rule lands).
                self._withheld = True
                log.warning("tello_keepalive_withheld", phase=phase)
                if phase is TelloPhase.FLYING:
                    self._zero_sticks(now, "keepalive_withheld")
            return self._send()
        self._withheld = False
        if phase is TelloPhase.LANDED and self._takeoff_armed and self.matcher.idle():
            self._takeoff_armed = False  # one take-off per gesture, refused or not
            self._handle(self.matcher.submit(tc.takeoff(), now), now)
        elif phase is TelloPhase.FLYING:
            self._rc(intent.motion, now)
        return self._send()

    def _rc(self, motion: tuple[float, float, float, float] | None, now: float) -> None:
        self.tracker.moving = motion is not None
        roll, pitch, gaz, yaw = (0.0, 0.0, 0.0, 0.0) if motion is None else motion
        try:
            cmd = tc.rc(100 * roll, -100 * pitch, 100 * gaz, 100 * yaw)
        except tc.TelloCommandValueError as err:
            log.error("command_invalid", error=str(err), motion=motion)
            cmd = tc.rc(0, 0, 0, 0)
        self.counters["rc_sent"] += 1
        self._sticks_zero = cmd.text == ZERO_RC
        self.matcher.submit(cmd, now)

    def _zero_sticks(self, now: float, reason: str) -> None:
        """``rc 0 0 0 0`` now: a Tello flies its last sticks until told otherwise."""
        self.counters["rc_sent"] += 1
        self._sticks_zero = True
        log.info("tello_sticks_zeroed", reason=reason, phase=self.tracker.phase)
        self.matcher.submit(tc.rc(0, 0, 0, 0), now)

    def _watch_state(self, now: float) -> None:
        """State lines silent for ``state_silence_s`` (Wi-Fi lost, the drone rebooted): enter SDK
        mode and the stream again, with a fresh reassembler."""
        if not self.sdk_mode:
            return
        last = max(self._sdk_since_s, -math.inf if self.last_state_s is None else self.last_state_s)
        if now - last < self.state_silence_s:
            return
        log.warning("tello_state_silent", silent_s=round(now - last, 3), phase=self.tracker.phase)
        if self.tracker.phase is TelloPhase.FLYING:
            self._zero_sticks(now, "state_silent")
        self.sdk_mode = False
        self.streaming = False
        self._next_sdk_s = -math.inf
        self._next_stream_s = -math.inf
        self._stream_backoff_s = STREAM_RETRY_S
        self.reassembler = VideoReassembler()
        self._drop_queue("state_silent")
        self.counters["sdk_reentries"] += 1

    def _busy(self, name: str) -> bool:
        waiting = self.matcher.waiting
        return waiting is not None and waiting.name == name

    def _drop_queue(self, reason: str) -> None:
        dropped = self.matcher.clear()
        if dropped:
            log.info("tello_queue_cleared", reason=reason, dropped=[c.text for c in dropped])
        for command in dropped:
            self._unanswered(command)

    def _unanswered(self, command: tc.Command) -> None:
        """``command`` will never be answered (dropped from the queue, superseded)."""
        if command.name == "streamon" and not self.streaming:
            self._next_stream_s = -math.inf

    def _land(self, now: float) -> None:
        if now - self._last_land_s < LAND_RETRY_S:
            return
        self._last_land_s = now
        if not self._sticks_zero:
            self._zero_sticks(now, "land")
        self._drop_queue("land")
        self._handle(self.matcher.submit(tc.land(), now), now)

    def _handle(self, events: list[Event], now: float) -> None:
        for e in events:
            change = None
            if isinstance(e, Sent):
                if e.command.name != "rc":
                    log.info("tello_command_sent", command=e.command.text)
                change = self.tracker.sent(e.command.name)
            elif isinstance(e, Answered):
                log.info(
                    "tello_reply",
                    command=e.command.text,
                    reply=e.reply.text,
                    ok=e.reply.ok,
                    elapsed_s=round(e.elapsed_s, 3),
                    ambiguous=e.ambiguous,
                )
                self._answered(e.command.name, e.reply.ok, e.reply.text, now)
                change = self.tracker.answered(e.command.name, e.reply.ok)
            elif isinstance(e, TimedOut):
                log.warning("tello_reply_timeout", command=e.command.text, waited_s=round(e.waited_s, 3))
                self._answered(e.command.name, False, None, now)
                change = self.tracker.answered(e.command.name, False)
            elif isinstance(e, Superseded):
                log.info("tello_command_superseded", command=e.command.text, by=e.by.text)
                self._unanswered(e.command)
            elif isinstance(e, Rejected):
                log.warning("tello_command_rejected", command=e.command.text, reason=e.reason)
            elif isinstance(e, Discarded):
                log.warning(
                    "tello_reply_discarded",
                    reason=e.reason,
                    reply=None if e.reply is None else e.reply.text,
                    error=None if e.error is None else str(e.error),
                )
            self._phase_changed(change, now)

    def _answered(self, name: str, ok: bool, text: str | None, now: float) -> None:
        if name == "command" and ok:
            self.sdk_mode = True
            self._sdk_since_s = now
        elif name == "streamon":
            if ok:
                self.streaming = True
                self._stream_backoff_s = STREAM_RETRY_S
            else:
                self._next_stream_s = now + self._stream_backoff_s
                log.warning("tello_streamon_failed", reply=text, retry_in_s=self._stream_backoff_s)
                self._stream_backoff_s = min(STREAM_RETRY_MAX_S, 2 * self._stream_backoff_s)
        elif name == "takeoff" and not ok and self.tracker.phase is TelloPhase.TAKING_OFF:
            log.warning("tello_takeoff_refused", reply=text, needs="a fresh take-off gesture")

    def _phase_changed(self, change: Change | None, now: float, **fields: Any) -> None:
        if change is None:
            return
        log.info("tello_phase_changed", old=change[0], new=change[1], **fields)
        if change[0] is TelloPhase.FLYING and not self._sticks_zero:
            self._zero_sticks(now, f"left_flying_for_{change[1]}")

    # ---- receiving --------------------------------------------------------------------------------

    def _from_drone(self, addr: tuple[str, int]) -> bool:
        if addr[0] == self._drone_ip:
            return True
        self.counters["foreign"] += 1
        return False

    def _on_reply(self, data: bytes, addr: tuple[str, int]) -> None:
        if self._from_drone(addr):
            self.feed_reply(data, self.clock())

    def _on_state_datagram(self, data: bytes, addr: tuple[str, int]) -> None:
        if self._from_drone(addr):
            self.feed_state(data, self.clock())

    def _on_video_datagram(self, data: bytes, addr: tuple[str, int]) -> None:
        if self._from_drone(addr):
            self.feed_video(data, self.clock())

    def feed_reply(self, data: bytes, now: float) -> None:
        """One datagram from the drone's command port (sans-IO entry: the socket calls it)."""
        self._handle(self.matcher.receive(data, now), now)

    def feed_state(self, data: bytes, now: float) -> None:
        """One state datagram from the drone (sans-IO entry: the socket calls it)."""
        try:
            state = parse_state(data)
        except StateError as err:
            self.counters["state_errors"] += 1
            if self.counters["state_errors"] <= 10 or self.counters["state_errors"] % 100 == 0:
                log.warning("tello_state_malformed", error=str(err), count=self.counters["state_errors"])
            return
        self.counters["state_lines"] += 1
        first = self.last_state is None
        self.last_state = state
        self.last_state_s = now
        status, change = self.tracker.status(state)
        if first:
            log.info("tello_state_first", sdk=state.sdk, battery_pct=state.bat, h_cm=state.h)
        self._phase_changed(change, now, h_cm=state.h, tof_cm=state.tof)
        self._on_status(status, now)

    def feed_video(self, data: bytes, now: float) -> None:
        """One video datagram from the drone (sans-IO entry: the socket calls it)."""
        self.last_video_s = now
        for unit in self.reassembler.feed(data):
            frame = as_pave_frame(unit, self.frames, now)
            self.frames += 1
            self._on_frame(frame, now)
