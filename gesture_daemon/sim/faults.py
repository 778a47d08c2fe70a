"""Faults the simulator can inject, and the bookkeeping of the active ones; sans-IO.

Owns: the fault models (pydantic, one class per ``fault`` type, used by scenario files and by
``Simulator.inject``) and ``ActiveFaults``, which starts, expires and answers questions about them
("drop this AT datagram?", "how long to delay this navdata packet?") with time passed in.
Must not: touch sockets or the flight model; the simulator applies the one-shot faults itself.

Fault types (``fault:`` key) and what each does on the wire:

| fault | parameters | effect |
|---|---|---|
| ``at_loss`` | ``percent`` | that share of incoming AT datagrams is dropped |
| ``navdata_loss`` | ``percent`` | that share of outgoing navdata datagrams is dropped |
| ``latency`` | ``channel`` (at, navdata, video, all), ``latency_ms``, ``jitter_ms`` | datagrams/frames delayed |
| ``navdata_blackout`` | | no navdata at all |
| ``video_stall`` | | the video connection stays open but no frame is sent |
| ``video_corrupt`` | ``percent``, ``mode`` (payload, header) | bytes of that share of frames garbled |
| ``tcp_drop`` | ``channel`` (video, control, all) | the TCP connection(s) closed once |
| ``battery`` | ``level_pct`` | the battery drops to that level at once (keeps draining from there) |
| ``emergency`` | | motors cut as if the user had toggled emergency; the drone falls |
| ``motors`` | | motor problem (state bits 12 and 22): emergency, not resettable while active |
| ``wind`` | ``speed_m_s``, ``direction_deg`` (0 = toward +y, 90 = toward +x) | drift |
| ``reboot`` | | drone power-cycles: navdata back to bootstrap, sequences restart, config reset, TCP closed; silent for ``duration`` |
| ``reply_loss`` | ``percent`` | Tello only: that share of command replies is lost (the command itself is carried out) |
| ``wifi_loss`` | | Tello only: nothing in or out (commands, replies, state, video); the drone flies on its own rules |
| ``imu_invalid`` | | Tello only: ``takeoff`` is refused with ``error No valid imu`` (a drone not settled or not calibrated) |
| ``odd_first_reply`` | | Tello only: the first ``command`` after power-on is answered with the 32-byte binary packet starting 0xCC instead of ``ok`` (SDK mode is entered all the same) |

On the Tello simulator ``at_*`` faults and ``latency`` ``at`` act on its commands, ``navdata_*`` and
``latency`` ``navdata`` on its state lines, and ``tcp_drop`` does nothing (there is no TCP).

Every fault has ``at`` (seconds after the scenario start; ignored by ``inject``) and ``duration``
(seconds; ``None`` = until the simulator stops). One-shot faults (``tcp_drop``, ``battery``,
``emergency``) ignore ``duration``; for ``reboot`` it is the time the drone stays silent.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass
from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field


class _Fault(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    at: float = Field(0.0, ge=0.0, description="Start, in seconds after the scenario start.")
    duration: float | None = Field(None, gt=0.0, description="How long it lasts, in seconds (None: forever).")


class AtLoss(_Fault):
    fault: Literal["at_loss"] = "at_loss"
    percent: float = Field(ge=0.0, le=100.0, description="Share of AT datagrams dropped.")


class NavdataLoss(_Fault):
    fault: Literal["navdata_loss"] = "navdata_loss"
    percent: float = Field(ge=0.0, le=100.0, description="Share of navdata datagrams dropped.")


class Latency(_Fault):
    fault: Literal["latency"] = "latency"
    channel: Literal["at", "navdata", "video", "all"] = "all"
    latency_ms: float = Field(ge=0.0, le=5000.0, description="Added delay, in milliseconds.")
    jitter_ms: float = Field(0.0, ge=0.0, le=5000.0, description="Uniform extra delay up to this, in ms.")


class NavdataBlackout(_Fault):
    fault: Literal["navdata_blackout"] = "navdata_blackout"


class VideoStall(_Fault):
    fault: Literal["video_stall"] = "video_stall"


class VideoCorrupt(_Fault):
    fault: Literal["video_corrupt"] = "video_corrupt"
    percent: float = Field(100.0, gt=0.0, le=100.0, description="Share of frames garbled.")
    mode: Literal["payload", "header"] = "payload"


class TcpDrop(_Fault):
    fault: Literal["tcp_drop"] = "tcp_drop"
    channel: Literal["video", "control", "all"] = "video"


class Battery(_Fault):
    fault: Literal["battery"] = "battery"
    level_pct: float = Field(ge=0.0, le=100.0, description="Battery level to drop to, in percent.")


class Emergency(_Fault):
    fault: Literal["emergency"] = "emergency"


class Motors(_Fault):
    fault: Literal["motors"] = "motors"


class Wind(_Fault):
    fault: Literal["wind"] = "wind"
    speed_m_s: float = Field(gt=0.0, le=20.0, description="Wind speed, in m/s.")
    direction_deg: float = Field(90.0, description="Where the wind blows toward: 0 = +y, 90 = +x.")


class Reboot(_Fault):
    fault: Literal["reboot"] = "reboot"
    duration: float | None = Field(2.0, gt=0.0, description="Time the drone stays silent, in seconds.")


class ReplyLoss(_Fault):
    fault: Literal["reply_loss"] = "reply_loss"
    percent: float = Field(ge=0.0, le=100.0, description="Share of Tello command replies dropped.")


class WifiLoss(_Fault):
    fault: Literal["wifi_loss"] = "wifi_loss"


class ImuInvalid(_Fault):
    fault: Literal["imu_invalid"] = "imu_invalid"


class OddFirstReply(_Fault):
    fault: Literal["odd_first_reply"] = "odd_first_reply"


Fault = Annotated[
    AtLoss
    | NavdataLoss
    | Latency
    | NavdataBlackout
    | VideoStall
    | VideoCorrupt
    | TcpDrop
    | Battery
    | Emergency
    | Motors
    | Wind
    | Reboot
    | ReplyLoss
    | WifiLoss
    | ImuInvalid
    | OddFirstReply,
    Field(discriminator="fault"),
]
"""Any fault; ``fault`` picks the class."""

AnyFault = _Fault
"""The base class every fault model derives from (for type annotations)."""

ONE_SHOT: frozenset[str] = frozenset({"tcp_drop", "battery", "emergency"})
MAX_ACTIVE = 64


@dataclass
class _Active:
    fault: _Fault
    started_s: float
    ends_s: float | None


class ActiveFaults:
    """The faults in force, with their end times. Time is always an argument."""

    def __init__(self, seed: int = 0) -> None:
        self._active: list[_Active] = []
        self._rng = random.Random(seed)

    def start(self, fault: _Fault, now: float) -> None:
        """Record a lasting fault (one-shot faults are applied by the caller and not kept)."""
        name = getattr(fault, "fault", "")
        if name in ONE_SHOT:
            return
        ends = None if fault.duration is None else now + fault.duration
        self._active.append(_Active(fault, now, ends))
        if len(self._active) > MAX_ACTIVE:
            del self._active[0]

    def expire(self, now: float) -> list[_Fault]:
        """Drop the faults whose time is up and return them."""
        ended = [a.fault for a in self._active if a.ends_s is not None and now >= a.ends_s]
        if ended:
            self._active = [a for a in self._active if a.ends_s is None or now < a.ends_s]
        return ended

    def clear(self) -> list[_Fault]:
        ended = [a.fault for a in self._active]
        self._active.clear()
        return ended

    def active(self) -> list[_Fault]:
        return [a.fault for a in self._active]

    def _of(self, kind: type[_Fault]) -> list[_Fault]:
        return [a.fault for a in self._active if isinstance(a.fault, kind)]

    def is_active(self, kind: type[_Fault]) -> bool:
        return any(isinstance(a.fault, kind) for a in self._active)

    def _lose(self, kind: type[AtLoss] | type[NavdataLoss] | type[ReplyLoss]) -> bool:
        pct = max(
            (f.percent for f in self._of(kind) if isinstance(f, AtLoss | NavdataLoss | ReplyLoss)),
            default=0.0,
        )
        return pct > 0.0 and self._rng.random() * 100.0 < pct

    def drop_at(self) -> bool:
        """Should this incoming AT datagram be lost?"""
        return self._lose(AtLoss)

    def drop_navdata(self) -> bool:
        """Should this outgoing navdata datagram be lost (loss or blackout)?"""
        return self.is_active(NavdataBlackout) or self._lose(NavdataLoss)

    def drop_reply(self) -> bool:
        """Should this Tello command reply be lost?"""
        return self._lose(ReplyLoss)

    def wifi_lost(self) -> bool:
        return self.is_active(WifiLoss)

    def imu_invalid(self) -> bool:
        return self.is_active(ImuInvalid)

    def odd_first_reply(self) -> bool:
        return self.is_active(OddFirstReply)

    def delay_s(self, channel: Literal["at", "navdata", "video"]) -> float:
        """Added latency for one datagram/frame on ``channel``, in seconds (0 when none)."""
        total = 0.0
        for f in self._of(Latency):
            assert isinstance(f, Latency)
            if f.channel in (channel, "all"):
                total += (f.latency_ms + self._rng.random() * f.jitter_ms) / 1000.0
        return total

    def video_stalled(self) -> bool:
        return self.is_active(VideoStall)

    def corrupt_video(self, frame: bytes) -> bytes:
        """Garble a PaVE frame (header + payload) when a ``video_corrupt`` fault says so."""
        for f in self._of(VideoCorrupt):
            assert isinstance(f, VideoCorrupt)
            if self._rng.random() * 100.0 >= f.percent:
                continue
            buf = bytearray(frame)
            if f.mode == "header":
                # Break the signature so the client's parser must resynchronise on the next frame.
                buf[0:4] = b"XXXX"
            else:
                header = int.from_bytes(buf[6:8], "little") if len(buf) >= 8 else 0
                lo = min(max(header, 0) + 8, len(buf))
                for _ in range(max(8, (len(buf) - lo) // 16)):
                    if lo >= len(buf):
                        break
                    i = self._rng.randrange(lo, len(buf))
                    buf[i] = self._rng.randrange(256)
            return bytes(buf)
        return frame

    def wind_m_s(self) -> tuple[float, float]:
        """Sum of the active winds as an (x, y) velocity."""
        wx = wy = 0.0
        for f in self._of(Wind):
            assert isinstance(f, Wind)
            a = math.radians(f.direction_deg)
            wx += f.speed_m_s * math.sin(a)
            wy += f.speed_m_s * math.cos(a)
        return wx, wy

    def motor_fault(self) -> bool:
        return self.is_active(Motors)

    def rebooting(self) -> bool:
        return self.is_active(Reboot)
