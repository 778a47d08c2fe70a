"""The live video endpoint of the simulated drone (TCP, port 5555 on a real drone).

Owns: the TCP server that streams PaVE-framed H.264 to one client at a time (a second connection is
closed at once, as the drone's single video socket behaves), the frame pacing (``video:codec_fps``,
30 frames/s unless the client asked for fewer), rendering the
operator through a ``FrameSource`` and encoding in a worker thread (``asyncio.to_thread``) so the
event loop never blocks, the video faults (stall, corrupt bytes, latency, TCP drop), and
backpressure: when the client reads too slowly, frames are dropped up to the next IDR, like the
SDK's latency drop. Must not: decide what the operator shows (the simulator passes a ``scene``
callable) or touch the flight model.

Like a real drone joined mid-stream, a new client usually gets P-frames first: IDRs fall on frame
numbers divisible by ``GOP`` (frame numbers count from the drone's boot at 30 frames/s), and the
encoder's own first IDR is not sent unless it falls on that grid.
"""

from __future__ import annotations

import asyncio
import contextlib
import functools
import math
import socket
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np
import numpy.typing as npt

from gesture_daemon.ardrone.pave import FrameType, encode_pave
from gesture_daemon.sim.faults import ActiveFaults
from gesture_daemon.sim.lockstep import Lockstep
from gesture_daemon.sim.video_encoder import EncodedFrame, H264Encoder, VideoMode

FPS = 30
GOP = 15
WRITE_BUFFER_LIMIT = 256 * 1024
SOCKET_SNDBUF = 64 * 1024  # a small kernel queue, like the drone's, so a slow reader shows up as drops
BEHIND_DEG = 90.0
"""An operator at this bearing or more is behind the camera: not drawn at all. Nearer the axis they
are drawn at their bearing, so they leave the picture at its edge (about 42° for the 92° diagonal
lens at 16:9)."""
SCENARIO_TO_SYNTH_LIGHTING = {"well": "well_lit", "dim": "dim"}
"""Scenario files say ``well``/``dim``; the renderer calls them ``well_lit``/``dim``."""


class FrameSource(Protocol):
    """Renders the front camera's picture of the operator (``synth.live.OperatorCamera`` fits)."""

    def frame(
        self,
        gesture: str,
        lighting: str,
        background: str,
        distance_m: float,
        t_s: float,
        bearing_deg: float = 0.0,
    ) -> npt.NDArray[np.uint8]: ...


@dataclass(frozen=True)
class CameraView:
    """What the camera films right now."""

    gesture: str
    lighting: str
    background: str
    distance_m: float
    bearing_deg: float


class VideoServer:
    """One-client PaVE/H.264 TCP server."""

    def __init__(
        self,
        *,
        view: Callable[[], CameraView],
        mode: Callable[[], VideoMode],
        fps: Callable[[], int] = lambda: FPS,
        camera_factory: Callable[[int, int], FrameSource],
        faults: ActiveFaults,
        offline: Callable[[], bool],
        boot_s: Callable[[], float],
        emit: Callable[[str, dict[str, Any]], None],
        header_size: int = 64,
        write_buffer_limit: int = WRITE_BUFFER_LIMIT,
        gate: Lockstep | None = None,
    ) -> None:
        self._view = view
        self._mode = mode
        self._fps = fps
        self._camera_factory = camera_factory
        self._faults = faults
        self._offline = offline
        self._boot_s = boot_s
        self._emit = emit
        self.header_size = header_size
        self.write_buffer_limit = write_buffer_limit
        self._gate = gate  # lockstep: the clock stands while a frame is on its way to the pilot
        self.server: asyncio.Server | None = None
        self._writer: asyncio.StreamWriter | None = None
        self._task: asyncio.Task[None] | None = None
        self.frames_sent = 0
        self.frames_dropped = 0
        self.frames_corrupted = 0
        self.idr_sent = 0
        self.clients_served = 0
        self.clients_refused = 0

    async def start(self, host: str, port: int) -> int:
        self.server = await asyncio.start_server(self._client, host, port)
        return int(self.server.sockets[0].getsockname()[1])

    @property
    def connected(self) -> bool:
        return self._writer is not None

    async def _client(self, reader: asyncio.StreamReader, writer: asyncio.StreamWriter) -> None:
        peer = str(writer.get_extra_info("peername"))
        if self._writer is not None or self._offline():
            self.clients_refused += 1
            self._emit(
                "sim_video_client_refused", {"peer": peer, "reason": "busy" if self._writer else "offline"}
            )
            writer.close()
            return
        self._writer = writer
        sock = writer.get_extra_info("socket")
        if sock is not None:
            with contextlib.suppress(OSError):
                sock.setsockopt(socket.SOL_SOCKET, socket.SO_SNDBUF, SOCKET_SNDBUF)
        self.clients_served += 1
        self._emit("sim_video_client_connected", {"peer": peer})
        stream = asyncio.create_task(self._stream(writer), name="sim-video-stream")
        self._task = stream
        try:
            while await reader.read(4096):
                pass  # the drone ignores anything a video client sends
        except (ConnectionError, OSError):
            pass
        finally:
            stream.cancel()
            with contextlib.suppress(asyncio.CancelledError, ConnectionError, OSError):
                await stream
            if self._writer is writer:
                self._writer = None
                self._task = None
            writer.close()
            self._emit("sim_video_client_disconnected", {"peer": peer})

    def drop_client(self, reason: str) -> bool:
        """Close the current client's connection (a ``tcp_drop`` fault or a reboot)."""
        w = self._writer
        if w is None:
            return False
        self._emit("sim_video_client_dropped", {"reason": reason})
        w.close()
        if self._task is not None:
            self._task.cancel()
        return True

    async def _stream(self, writer: asyncio.StreamWriter) -> None:
        loop = asyncio.get_running_loop()
        encoder: H264Encoder | None = None
        camera: FrameSource | None = None
        camera_size: tuple[int, int] | None = None
        byte_position = 0
        joining = True  # the connection's first frame: emulate joining the drone's stream mid-GOP
        skip_until_idr = False  # after a backpressure drop, nothing until the next IDR
        encoded_any = False
        last_write_at = 0.0
        last_frame_number = -1
        last_gop: int | None = None
        pending: asyncio.Future[EncodedFrame] | None = None
        gate = self._gate
        release = gate.frame_dropped if gate is not None else _no_gate
        if gate is not None:
            gate.connection_started()
        try:
            next_t = loop.time()
            while not writer.is_closing():
                now = loop.time()
                if now < next_t:
                    await asyncio.sleep(next_t - now)
                    now = loop.time()
                fps = min(max(self._fps(), 1), FPS)  # video:codec_fps, at most the camera's 30
                next_t = max(next_t + 1.0 / fps, now)  # skip missed ticks rather than bursting
                # Frame numbers follow the drone's clock (fps per second since boot) and never repeat.
                frame_number = max(int((now - self._boot_s()) * fps), last_frame_number + 1)
                last_frame_number = frame_number
                if self._offline():
                    break
                mode = self._mode()
                if encoder is None or encoder.mode != mode or encoder.fps != fps:
                    if encoder is not None:
                        encoder.close()
                        self._emit(
                            "sim_video_mode_changed",
                            {"codec": mode.codec, "width": mode.display_width, "fps": fps},
                        )
                    encoder = H264Encoder(mode, fps=fps, gop=GOP)
                    encoded_any = False
                if camera is None or camera_size != (mode.display_width, mode.display_height):
                    camera = self._camera_factory(mode.display_width, mode.display_height)
                    camera_size = (mode.display_width, mode.display_height)
                if self._faults.video_stalled():
                    continue
                # An IDR opens each GOP window of the drone's frame clock (even if ticks were skipped).
                gop_index = frame_number // GOP
                on_grid = frame_number % GOP == 0 if last_gop is None else gop_index != last_gop
                last_gop = gop_index
                view = self._view()
                gesture = view.gesture if abs(view.bearing_deg) < BEHIND_DEG else "absent"
                t_s = now - self._boot_s()
                if gate is not None:
                    gate.frame_begin()
                # The shield keeps a cancelled stream from closing the encoder under the worker thread.
                pending = loop.run_in_executor(
                    None,
                    functools.partial(
                        _render_and_encode, camera, encoder, gesture, view, t_s, on_grid or not encoded_any
                    ),
                )
                encoded = await asyncio.shield(pending)
                pending = None
                encoded_any = True
                first, joining = joining, False
                if first and encoded.keyframe and not on_grid:
                    release()
                    continue  # the encoder's start-up IDR, off the drone's grid: never on the wire
                # The position in the encoder's stream: frames dropped below leave a gap in it.
                position = byte_position
                byte_position += len(encoded.payload)
                if skip_until_idr and not encoded.keyframe:
                    self.frames_dropped += 1
                    release()
                    continue
                skip_until_idr = False
                if writer.transport.get_write_buffer_size() > self.write_buffer_limit:
                    self.frames_dropped += 1
                    skip_until_idr = True
                    release()
                    continue
                packet = encode_pave(
                    encoded.payload,
                    frame_number=frame_number,
                    timestamp_ms=int(t_s * 1000) & 0xFFFFFFFF,
                    frame_type=FrameType.IDR if encoded.keyframe else FrameType.P,
                    display_width=mode.display_width,
                    display_height=mode.display_height,
                    encoded_width=mode.encoded_width,
                    encoded_height=mode.encoded_height,
                    header_size=self.header_size,
                    header1_size=encoded.sps_size,
                    header2_size=encoded.pps_size,
                    stream_id=mode.stream_id,
                    stream_byte_position=position,
                )
                corrupted = self._faults.corrupt_video(packet)
                if corrupted is not packet:
                    self.frames_corrupted += 1
                self.frames_sent += 1
                if encoded.keyframe:
                    self.idr_sent += 1
                delay = self._faults.delay_s("video")
                if delay <= 0.0 and last_write_at <= loop.time():
                    writer.write(corrupted)
                    if gate is not None:
                        gate.frame_sent(frame_number, keyframe=encoded.keyframe)
                else:
                    at = max(last_write_at, loop.time() + delay)
                    last_write_at = at
                    loop.call_at(at, _late_write, writer, corrupted)
                    release()  # a delayed frame arrives later in simulated time
        finally:
            release()
            if encoder is not None:
                _close_after(encoder, pending)

    async def close(self) -> None:
        self.drop_client("shutdown")
        if self.server is not None:
            self.server.close()
            with contextlib.suppress(asyncio.TimeoutError):
                await asyncio.wait_for(self.server.wait_closed(), 2.0)


def _close_after(encoder: H264Encoder, pending: asyncio.Future[EncodedFrame] | None) -> None:
    """Close ``encoder`` now, or once the worker thread still using it is done."""
    if pending is None or pending.done():
        if pending is not None and not pending.cancelled():
            pending.exception()  # retrieved, so an error there is not reported as unhandled
        encoder.close()
        return

    def done(f: asyncio.Future[EncodedFrame]) -> None:
        if not f.cancelled():
            f.exception()
        encoder.close()

    pending.add_done_callback(done)


def _no_gate() -> None:
    """No lockstep: nothing to release."""


def _late_write(writer: asyncio.StreamWriter, data: bytes) -> None:
    if not writer.is_closing():
        writer.write(data)


def _render_and_encode(
    camera: FrameSource, encoder: H264Encoder, gesture: str, view: CameraView, t_s: float, force_idr: bool
) -> EncodedFrame:
    bearing = view.bearing_deg if math.isfinite(view.bearing_deg) else 0.0
    # Off the axis the hand's depth (what its size in the picture shows) is distance x cos(bearing).
    depth = view.distance_m * math.cos(math.radians(min(abs(bearing), 89.0)))
    distance = depth if math.isfinite(depth) and depth > 0.05 else 0.05
    lighting = SCENARIO_TO_SYNTH_LIGHTING.get(view.lighting, view.lighting)
    image = camera.frame(gesture, lighting, view.background, distance, t_s, bearing_deg=bearing)
    return encoder.encode(image, force_idr=force_idr)
