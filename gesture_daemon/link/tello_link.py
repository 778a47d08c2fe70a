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

Decision → wire, every tick::

    not in SDK mode yet          "command" every SDK_RETRY_S (nothing else is taken before it)
    emergency bit (rising)       "emergency" (urgent: goes out at once)
    take-off bit low, airborne   "land" (urgent), again every LAND_RETRY_S until the drone is down
    take-off bit high, landed    "takeoff" (its reply, up to 20 s, says it hovers)
    flying, keep-alive earned    "rc a b c d" from the motion (hover: rc 0 0 0 0)

Keep-alive is earned as on the AR.Drone: while the daemon is not healthy (and not landing) nothing
is sent, so a wedged daemon lets the Tello's own rule land it after 15 s without a command. A Tello
keeps flying its last ``rc`` until then, so the first withheld tick sends ``rc 0 0 0 0`` once.
"""

from __future__ import annotations

import asyncio
import contextlib
import math
import socket
import time
from collections.abc import Callable
from typing import Any

from gesture_daemon.ardrone.at import AtCommand
from gesture_daemon.ardrone.pave import PAVE_HEADER_SIZE, FrameType, PaveFrame, PaveHeader
from gesture_daemon.config import DroneConfig
from gesture_daemon.control.events import DroneStatus
from gesture_daemon.control.pilot import Intent
from gesture_daemon.errors import UserInputError
from gesture_daemon.link.command_loop import CommandLoop, resolve_ipv4
from gesture_daemon.link.tello_status import TelloPhase, TelloStatusTracker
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
        self.sdk_mode = False
        self._next_sdk_s = -math.inf
        self._stream_requested = False
        self._last_land_s = -math.inf
        self._emergency_sent = False
        self._withheld = False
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
        self._handle(self.matcher.submit(command, self.clock()))
        return self._send()

    # ---- the tick ---------------------------------------------------------------------------------

    def tick(self, now: float) -> int:
        """One command-loop tick: the pilot's decision to the wire. Returns the datagrams sent."""
        return self.apply(self._decide(now), now)

    def apply(self, decision: Any, now: float) -> int:
        """``decision`` (the pilot's; None: land) to the wire at ``now``. Returns the datagrams sent."""
        self._handle(self.matcher.poll(now))
        if not self.sdk_mode:
            if now >= self._next_sdk_s and self.matcher.waiting is None:
                self._next_sdk_s = now + SDK_RETRY_S
                self._handle(self.matcher.submit(tc.sdk_mode(), now))
            return self._send()
        if not self._stream_requested:
            self._stream_requested = True
            self._handle(self.matcher.submit(tc.streamon(), now))
        if decision is None:
            self._land(now)
            return self._send()
        if not decision.ready:
            return self._send()
        shutting = bool(decision.shutting_down)
        if not shutting and not (decision.keepalive and self._healthy(now)):
            if not self._withheld:
                # A Tello keeps its last sticks: zero them once, then silence (its 15 s rule lands).
                self._withheld = True
                log.warning("tello_keepalive_withheld", phase=self.tracker.phase)
                if self.tracker.phase is TelloPhase.FLYING:
                    self.matcher.submit(tc.rc(0, 0, 0, 0), now)
            return self._send()
        self._withheld = False
        phase = self.tracker.phase
        airborne = decision.intent.airborne
        if decision.intent is Intent.EMERGENCY:
            if not self._emergency_sent:
                self._emergency_sent = True
                self._handle(self.matcher.submit(tc.emergency(), now))
        else:
            self._emergency_sent = False
        if not airborne:
            if phase in (TelloPhase.TAKING_OFF, TelloPhase.FLYING, TelloPhase.LANDING):
                self._land(now)
        elif phase is TelloPhase.LANDED and not self._busy("takeoff"):
            self._handle(self.matcher.submit(tc.takeoff(), now))
        if phase is TelloPhase.FLYING and airborne:
            motion = decision.motion
            self.tracker.moving = motion is not None
            roll, pitch, gaz, yaw = (0.0, 0.0, 0.0, 0.0) if motion is None else motion
            try:
                cmd = tc.rc(100 * roll, -100 * pitch, 100 * gaz, 100 * yaw)
            except tc.TelloCommandValueError as err:
                log.error("command_invalid", error=str(err), motion=motion)
                cmd = tc.rc(0, 0, 0, 0)
            self.counters["rc_sent"] += 1
            self.matcher.submit(cmd, now)
        return self._send()

    def _busy(self, name: str) -> bool:
        waiting = self.matcher.waiting
        return waiting is not None and waiting.name == name

    def _land(self, now: float) -> None:
        if now - self._last_land_s < LAND_RETRY_S:
            return
        self._last_land_s = now
        self._handle(self.matcher.submit(tc.land(), now))

    def _handle(self, events: list[Event]) -> None:
        h = self.last_state.h if self.last_state is not None else None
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
                )
                if e.command.name == "command" and e.reply.ok:
                    self.sdk_mode = True
                change = self.tracker.answered(e.command.name, e.reply.ok, h)
            elif isinstance(e, TimedOut):
                log.warning("tello_reply_timeout", command=e.command.text, waited_s=round(e.waited_s, 3))
                change = self.tracker.answered(e.command.name, False, h)
            elif isinstance(e, Superseded):
                log.info("tello_command_superseded", command=e.command.text, by=e.by.text)
            elif isinstance(e, Rejected):
                log.warning("tello_command_rejected", command=e.command.text, reason=e.reason)
            elif isinstance(e, Discarded):
                log.warning(
                    "tello_reply_discarded",
                    reason=e.reason,
                    reply=None if e.reply is None else e.reply.text,
                    error=None if e.error is None else str(e.error),
                )
            if change is not None:
                log.info("tello_phase_changed", old=change[0], new=change[1])

    # ---- receiving --------------------------------------------------------------------------------

    def _from_drone(self, addr: tuple[str, int]) -> bool:
        if addr[0] == self._drone_ip:
            return True
        self.counters["foreign"] += 1
        return False

    def _on_reply(self, data: bytes, addr: tuple[str, int]) -> None:
        if self._from_drone(addr):
            self._handle(self.matcher.receive(data, self.clock()))

    def _on_state_datagram(self, data: bytes, addr: tuple[str, int]) -> None:
        if not self._from_drone(addr):
            return
        now = self.clock()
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
        if change is not None:
            log.info("tello_phase_changed", old=change[0], new=change[1], h_cm=state.h)
        self._on_status(status, now)

    def _on_video_datagram(self, data: bytes, addr: tuple[str, int]) -> None:
        if not self._from_drone(addr):
            return
        now = self.clock()
        self.last_video_s = now
        for unit in self.reassembler.feed(data):
            frame = as_pave_frame(unit, self.frames, now)
            self.frames += 1
            self._on_frame(frame, now)
