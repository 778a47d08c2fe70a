"""The simulated Tello on loopback: command, state and video endpoints around ``TelloFirmware``.

Owns: the UDP command endpoint (the drone's 8889; replies go back to the sender's address and
port), the state lines sent at ``STATE_PERIOD_S`` to the commanding host's state port (8890) once
``command`` was accepted, the video (the shared operator renderer and H.264 encoder, 960x720 at 30
frames/s, an IDR every ``GOP`` frames) cut into 1460-byte datagrams to the host's video port (11111)
after ``streamon``, and the Tello view of the fault injection (see ``sim/faults.py``). Everything else
(the 200 Hz physics tick, the scenario, the faults' bookkeeping, ``state()``, ``inject``, lockstep)
is ``Simulator``'s. Must not: interpret commands (``sim/tello_drone.py`` does) or know the daemon.

Every datagram (replies, state, video) leaves from the command socket; clients tell drones apart by
source address, not by source port. The empty datagram that ends a frame whose size divides 1460
leaves through a duplicate of that socket: asyncio's ``DatagramTransport.sendto`` (Python 3.11)
silently drops empty data, and without it the receiver joins two frames into one.
"""

from __future__ import annotations

import asyncio
import contextlib
import functools
import socket
from dataclasses import dataclass
from typing import Any

from gesture_daemon.config import Settings
from gesture_daemon.errors import UserInputError
from gesture_daemon.sim.at_server import AtServer
from gesture_daemon.sim.drone import SimDrone
from gesture_daemon.sim.scenario import Scenario
from gesture_daemon.sim.simulator import SimPorts, Simulator
from gesture_daemon.sim.tello_drone import STATE_PERIOD_S, TelloFirmware
from gesture_daemon.sim.video_encoder import EncodedFrame, H264Encoder, VideoMode
from gesture_daemon.sim.video_server import BEHIND_DEG, FPS, FrameSource, _render_and_encode
from gesture_daemon.synth.camera import DEFAULT_DIAGONAL_FOV_DEG
from gesture_daemon.tello.video import packetize

GOP = 30
TELLO_VIDEO = VideoMode(
    codec=0, display_width=960, display_height=720, encoded_width=960, encoded_height=720, stream_id=0
)
MAX_DELAYED = 256
#: Real seconds a 960x720 frame may hold the lockstep clock: the landmark search over a picture that
#: size can take longer than ``sim.lockstep.DEFAULT_MAX_PAUSE_S`` on a busy machine.
LOCKSTEP_MAX_PAUSE_S = 60.0


@dataclass(frozen=True)
class TelloPorts:
    """The drone's command port and the host's state and video ports the drone sends to."""

    command: int = 8889
    state: int = 8890
    video: int = 11111

    @classmethod
    def parse(cls, text: str) -> TelloPorts:
        """``COMMAND,STATE,VIDEO``, e.g. ``8889,8890,11111``; ``UserInputError`` if bad."""
        parts = [p.strip() for p in text.split(",")]
        try:
            nums = [int(p, 10) for p in parts]
        except ValueError:
            nums = []
        if len(nums) != 3 or any(not 0 <= n <= 65535 for n in nums):
            raise UserInputError(f"--ports: got {text!r}; expected COMMAND,STATE,VIDEO ports in 0..65535")
        return cls(*nums)

    @classmethod
    def from_settings(cls, settings: Settings) -> TelloPorts:
        """The config's Tello ports (``drone.model: tello`` sets their defaults), else the SDK's."""
        d = settings.drone
        if d.model != "tello":
            return cls()
        return cls(d.command_port, d.state_port, d.video_port)

    def as_sim_ports(self) -> SimPorts:
        return SimPorts(at=self.command, navdata=self.state, video=self.video, control=0)


class _CommandEndpoint(AtServer):
    """The command socket: ``AtServer``'s loss, latency and offline rules, plus the sender's address."""

    def __init__(self, owner: TelloSimulator) -> None:
        super().__init__(
            owner._on_command,
            drop=owner._faults.drop_at,
            delay_s=lambda: owner._faults.delay_s("at"),
            offline=owner._offline,
        )
        self.peer: tuple[str, int] | None = None

    def datagram_received(self, data: bytes, addr: tuple[str | bytes, int] | tuple[object, ...]) -> None:
        if not self._offline():
            self.peer = (str(addr[0]), int(str(addr[1])))
        super().datagram_received(data, addr)


class TelloSimulator(Simulator):
    """A simulated Tello on real sockets; the API is ``Simulator``'s (``ports`` maps command → ``at``,
    state → ``navdata``, video → ``video``; ``tello_ports`` says it plainly)."""

    def __init__(
        self,
        settings: Settings,
        scenario: Scenario | None = None,
        ports: TelloPorts | None = None,
        *,
        video_mode: VideoMode = TELLO_VIDEO,
        **kwargs: Any,
    ) -> None:
        self._tello_requested = ports or TelloPorts()
        super().__init__(settings, scenario, self._tello_requested.as_sim_ports(), **kwargs)
        self._video_mode_tello = video_mode
        self._cmd: _CommandEndpoint | None = None
        self._empty_sender: socket.socket | None = None  # the command socket's duplicate, for b""
        self._video_task: asyncio.Task[None] | None = None
        self._next_state = 0.0
        self.state_sent = 0
        self.state_dropped = 0
        self.replies_sent = 0
        self.replies_dropped = 0
        self.video_datagrams_sent = 0
        self.video_units_sent = 0
        self._delayed = 0

    @property
    def video_mode(self) -> VideoMode:
        return self._video_mode_tello

    @property
    def tello_ports(self) -> TelloPorts:
        p = self.ports
        return TelloPorts(command=p.at, state=p.navdata, video=p.video)

    @property
    def tello(self) -> TelloFirmware:
        drone = self.drone
        assert isinstance(drone, TelloFirmware)
        return drone

    def _offline(self) -> bool:
        return self._faults.rebooting() or self._faults.wifi_lost()

    # ---- hooks of Simulator -----------------------------------------------------------------------

    def _make_drone(self, now: float) -> SimDrone:
        return TelloFirmware(self._events, now=now, **self._body_kwargs())

    async def _bind(self, loop: asyncio.AbstractEventLoop, host: str, req: SimPorts) -> SimPorts:
        transport, proto = await loop.create_datagram_endpoint(
            lambda: _CommandEndpoint(self), local_addr=(host, req.at)
        )
        self._transports.append(transport)
        self._cmd = proto
        sock = transport.get_extra_info("socket")
        self._empty_sender = socket.fromfd(sock.fileno(), sock.family, sock.type)
        self._empty_sender.setblocking(False)
        self._next_state = loop.time()
        self._video_task = asyncio.create_task(self._video_loop(), name="sim-tello-video")
        return SimPorts(
            at=int(transport.get_extra_info("sockname")[1]),
            navdata=req.navdata,
            video=req.video,
            control=0,
        )

    async def _close_endpoints(self) -> None:
        if self._video_task is not None:
            self._video_task.cancel()
            with contextlib.suppress(asyncio.CancelledError):
                await self._video_task
            self._video_task = None
        if self._empty_sender is not None:
            self._empty_sender.close()
            self._empty_sender = None
        await super()._close_endpoints()

    def _begin_reboot(self, now: float) -> None:
        self.drone.reboot(now)
        self._reboot_pending = True

    def _telemetry(self, now: float, wind: tuple[float, float], motor: bool) -> None:
        self._flush_replies()
        fw = self.tello
        if not fw.sdk_mode or self._cmd is None or self._cmd.peer is None:
            self._next_state = now
            return
        if now < self._next_state:
            return
        self._next_state += STATE_PERIOD_S
        if self._next_state < now - STATE_PERIOD_S:
            self._next_state = now + STATE_PERIOD_S
        if self._offline() or self._faults.drop_navdata():
            self.state_dropped += 1
            return
        self._send(fw.state_line(), self._cmd.peer[0], self.ports.navdata, self._faults.delay_s("navdata"))
        self.state_sent += 1

    def state(self) -> dict[str, Any]:
        snap = super().state()
        snap.update(
            state_sent=self.state_sent,
            state_dropped=self.state_dropped,
            replies_sent=self.replies_sent,
            replies_dropped=self.replies_dropped,
            video_datagrams_sent=self.video_datagrams_sent,
            video_frames_sent=self.video_units_sent,
            wifi_lost=self._faults.wifi_lost(),
            peer=self._cmd.peer if self._cmd else None,
        )
        return snap

    # ---- wire -------------------------------------------------------------------------------------

    def _on_command(self, data: bytes, now: float) -> None:
        self._maybe_connect_start(now)
        fw = self.tello
        fw.imu_invalid = self._faults.imu_invalid()
        fw.odd_first_reply = self._faults.odd_first_reply()
        fw.handle_command(data, now)
        self._flush_replies()

    def _flush_replies(self) -> None:
        fw = self.tello
        cmd = self._cmd
        while fw.outbox:
            reply = fw.outbox.popleft()
            if cmd is None or cmd.peer is None or self._offline() or self._faults.drop_reply():
                self.replies_dropped += 1
                self._emit_now("sim_tello_reply_lost", {"reply": reply.decode("ascii", "replace")})
                continue
            self._send(reply, cmd.peer[0], cmd.peer[1], self._faults.delay_s("at"))
            self.replies_sent += 1
            self._emit_now("sim_tello_reply", {"reply": reply.decode("ascii", "replace")})

    def _send(self, data: bytes, host: str, port: int, delay_s: float = 0.0) -> None:
        cmd = self._cmd
        if cmd is None or cmd.transport is None or cmd.transport.is_closing():
            return
        if delay_s <= 0.0:
            if data or self._empty_sender is None:
                cmd.transport.sendto(data, (host, port))
            else:
                with contextlib.suppress(OSError):  # a full buffer loses it, as any datagram
                    self._empty_sender.sendto(data, (host, port))
            return
        if self._delayed >= MAX_DELAYED:
            return
        self._delayed += 1
        asyncio.get_running_loop().call_later(delay_s, self._late_send, data, host, port)

    def _late_send(self, data: bytes, host: str, port: int) -> None:
        self._delayed -= 1
        if not self._offline():
            self._send(data, host, port)

    # ---- video ------------------------------------------------------------------------------------

    async def _video_loop(self) -> None:
        loop = asyncio.get_running_loop()
        mode = self._video_mode_tello
        encoder: H264Encoder | None = None
        camera: FrameSource | None = None
        pending: asyncio.Future[EncodedFrame] | None = None
        gate = self.lockstep
        frame = sent = 0  # per stream: frames filmed, access units sent (the receiver's count)
        next_t = loop.time()
        try:
            while True:
                now = loop.time()
                if now < next_t:
                    await asyncio.sleep(next_t - now)
                    now = loop.time()
                next_t = max(next_t + 1.0 / FPS, now)
                fw = self.tello
                peer = self._cmd.peer if self._cmd else None
                if not fw.streaming or peer is None or self._offline():
                    if encoder is not None:
                        encoder.close()
                        encoder = None
                    continue
                if encoder is None:
                    encoder = H264Encoder(mode, fps=FPS, gop=GOP)
                    frame = sent = 0
                    if gate is not None:
                        gate.connection_started()
                if camera is None:
                    camera = self._camera_factory(mode.display_width, mode.display_height)
                if self._faults.video_stalled():
                    frame += 1
                    continue
                view = self._camera_view()
                gesture = view.gesture if abs(view.bearing_deg) < BEHIND_DEG else "none"
                if gate is not None:
                    gate.frame_begin()
                pending = loop.run_in_executor(
                    None,
                    functools.partial(
                        _render_and_encode, camera, encoder, gesture, view, now - fw.boot_s, frame % GOP == 0
                    ),
                )
                encoded = await asyncio.shield(pending)
                pending = None
                frame += 1
                unit = self._faults.corrupt_video(encoded.payload)
                delay = self._faults.delay_s("video")
                for gram in packetize(unit):
                    self._send(gram, peer[0], self.ports.video, delay)
                    self.video_datagrams_sent += 1
                if gate is not None:
                    if delay > 0.0:
                        gate.frame_dropped()
                    else:
                        gate.frame_sent(sent, keyframe=encoded.keyframe)
                sent += 1
                self.video_units_sent += 1
        finally:
            if gate is not None:
                gate.frame_dropped()
            if encoder is not None:
                if pending is not None and not pending.done():
                    enc = encoder
                    pending.add_done_callback(lambda _f: enc.close())
                else:
                    encoder.close()


def _free_udp_port(host: str) -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind((host, 0))
        return int(s.getsockname()[1])


async def start_for_daemon(
    settings: Settings, scenario: Scenario | None, **kwargs: Any
) -> tuple[TelloSimulator, Settings]:
    """A started Tello simulator on free loopback ports, and ``settings`` pointing the daemon at it
    (``drone.host`` the bind address, the command port the simulator's, state and video ports the
    free ones the simulator sends to, and the camera model the simulator films with: the operator
    renderer's lens, ``synth.camera.DEFAULT_DIAGONAL_FOV_DEG``, at 960x720; a real Tello's is
    82.6°). ``kwargs`` go to ``TelloSimulator``."""
    host = settings.simulator.bind
    ports = TelloPorts(0, _free_udp_port(host), _free_udp_port(host))
    sim = TelloSimulator(settings, scenario, ports, **kwargs)
    await sim.start()
    p = sim.tello_ports
    drone = settings.drone.model_copy(
        update={"host": host, "command_port": p.command, "state_port": p.state, "video_port": p.video}
    )
    mode = sim.video_mode
    camera = settings.vision.camera.model_copy(
        update={
            "width_px": mode.display_width,
            "height_px": mode.display_height,
            "diagonal_fov_deg": DEFAULT_DIAGONAL_FOV_DEG,
        }
    )
    vision = settings.vision.model_copy(update={"camera": camera})
    return sim, settings.model_copy(update={"drone": drone, "vision": vision})
