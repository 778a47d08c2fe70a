"""The simulated Tello firmware: SDK commands, replies, the 15 s auto-land, state lines; sans-IO.

Owns: what a Tello does with each SDK text command (nothing before ``command``; ``rc`` never
answered and ignored on the ground; ``takeoff`` answered once it hovers, refused with ``error`` below
``TAKEOFF_MIN_BATTERY_PCT``; ``land`` answered once down; ``emergency`` cuts the motors; moves and
turns answered ``error Motor stop`` on the ground and flown as timed stick inputs in the air; reads),
the auto-land after ``AUTO_LAND_S`` without any command, and the SDK 2.0 state line built from the
body. It reuses ``SimDrone``'s body wiring (flight model, take-off and emergency levels, stick
inputs, the event log) and replaces its AT firmware. Time is always an argument; the asyncio front
end (``sim/tello_server.py``) only moves bytes. Must not: open sockets, sleep, read a clock.

Stick mapping (``rc a b c d``, each −100..100) onto the body's progressive command::

    roll = a/100   pitch = −b/100 (forward is nose down)   gaz = c/100   yaw = d/100

Habits of real drones it copies (the faults ``imu_invalid`` and ``odd_first_reply`` switch the first
two on, see ``sim/faults.py``)::

    odd first reply     the first ``command`` after power-on answered with a 32-byte packet
                        starting 0xCC instead of ``ok`` (SDK mode entered all the same)
    no valid imu        ``takeoff`` refused with ``error No valid imu``
    land while taking   ignored, unanswered: the take-off goes on and answers ``ok`` when it
    off                 hovers. What is known: users of public clients report a ``land`` sent
                        1-3 s after ``takeoff`` ignored until the take-off has ended (SMerrony/tello
                        issue 12: "not accepting the land command until it has finished"), and
                        djitellopy users a land that "does not land even if it responds true";
                        whether a real Tello answers the ignored ``land`` at all is not known.
    reboot              SDK mode and the stream dropped: no state or video until ``command`` and
                        ``streamon`` again

Known gaps: ``flip``, ``go``, ``curve`` and the mission-pad commands answer ``error`` (not modelled).
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass
from typing import Any

from gesture_daemon.sim.drone import SimDrone, SimEvents
from gesture_daemon.sim.flight_model import AIRBORNE, Pcmd, Phase
from gesture_daemon.tello.state import TelloState, encode_state

AUTO_LAND_S = 15.0
TAKEOFF_MIN_BATTERY_PCT = 10.0
STATE_PERIOD_S = 0.1
SERIAL = "0TQSIMULATED01"
#: What some Tellos answer the first ``command`` with (its bytes after the mark are not understood).
ODD_FIRST_REPLY = bytes([0xCC, 0x18, 0x01, 0xB9, 0x88, 0x56]) + bytes(26)
MAX_OUTBOX = 32
TOF_MAX_CM = 800
TOF_OUT_OF_RANGE = 6553
_MOVES = {"up", "down", "left", "right", "forward", "back", "cw", "ccw"}
_UNMODELLED = {"flip", "go", "curve", "jump", "mon", "moff", "mdirection", "wifi", "ap", "motoron"}


@dataclass
class _Pending:
    """A long command answered when it ends: ``until`` (a time) or a phase reached."""

    name: str
    until_s: float | None = None
    stick: Pcmd | None = None


class TelloFirmware(SimDrone):
    """One simulated Tello. Feed it datagrams (``handle_command``) and ticks (``step``); read its
    replies from ``outbox`` and its state from ``state_line``."""

    def __init__(self, events: SimEvents, *, now: float, start_distance_m: float, battery_pct: float):
        super().__init__(events, now=now, start_distance_m=start_distance_m, battery_pct=battery_pct)
        self.outbox: deque[bytes] = deque(maxlen=MAX_OUTBOX)
        self.sdk_mode = False
        self.streaming = False
        self.speed_cm_s = 100
        self.pending: _Pending | None = None
        self.rc_stick = Pcmd()
        self.last_command_s: float | None = None
        self.motor_on_s = 0.0
        self.counters = {
            "commands": 0,
            "ignored_before_sdk": 0,
            "rc": 0,
            "auto_lands": 0,
            "refused": 0,
            "lands_ignored": 0,
        }
        self.imu_invalid = False  # the simulator sets these two from its faults
        self.odd_first_reply = False
        self._greeted = False  # a command answered since power-on

    def com_watchdog_s(self) -> float:
        """The AR.Drone's 2 s hover rule does not exist on a Tello (it has the 15 s auto-land)."""
        return math.inf

    def reboot(self, now: float) -> None:
        super().reboot(now)
        self.sdk_mode = False
        self.streaming = False
        self.pending = None
        self.rc_stick = Pcmd()
        self.last_command_s = None
        self._greeted = False

    # ---- commands ---------------------------------------------------------------------------------

    def _reply(self, text: str) -> None:
        self.outbox.append(text.encode("ascii"))

    def handle_command(self, data: bytes, now: float) -> None:
        """One datagram on the command port; replies go to ``outbox``."""
        try:
            text = data.decode("ascii").strip()
        except UnicodeDecodeError:
            self.events.emit("sim_tello_garbage", now, level="warning", raw=data[:40].hex())
            return
        words = text.split()
        if not words:
            return
        name = words[0]
        if not self.sdk_mode and name != "command":
            self.counters["ignored_before_sdk"] += 1
            self.events.emit("sim_tello_ignored", now, level="debug", command=text[:40], reason="no_sdk_mode")
            return
        self.counters["commands"] += 1
        self.last_command_s = now
        self.link.last_command_s = now
        if name == "rc":
            self._rc(words, now)
            return
        self.events.emit("sim_command", now, name=name, args=words[1:])
        self._dispatch(name, words[1:], text, now)

    def _dispatch(self, name: str, args: list[str], text: str, now: float) -> None:
        s = self.model.state
        airborne = s.phase in AIRBORNE and s.phase is not Phase.LANDING
        if name == "command":
            self.sdk_mode = True
            if self.odd_first_reply and not self._greeted:
                self.outbox.append(ODD_FIRST_REPLY)
                self.events.emit("sim_tello_odd_reply", now, level="warning")
            else:
                self._reply("ok")
            self._greeted = True
        elif name == "takeoff":
            self._takeoff(now)
        elif name == "land":
            self._land(now)
        elif name == "emergency":
            self.pending = None
            self.takeoff_bit = False
            self.rc_stick = Pcmd()
            if s.phase is not Phase.EMERGENCY:
                self._phase_changes(self.model.emergency("user"), now)
            self._reply("ok")
        elif name == "stop":
            self.rc_stick = Pcmd()
            if self.pending is not None and self.pending.stick is not None:
                self.pending = None
            self._reply("ok")
        elif name in ("streamon", "streamoff"):
            self.streaming = name == "streamon"
            self._reply("ok")
        elif name == "speed":
            value = _int_arg(args)
            if value is None or not 10 <= value <= 100:
                self._reply("out of range")
            else:
                self.speed_cm_s = value
                self._reply("ok")
        elif name.endswith("?"):
            self._read(name)
        elif name in _MOVES:
            self._move(name, args, airborne, now)
        elif name in _UNMODELLED:
            self._reply("error")
        else:
            self._reply(f"unknown command: {text[:40]}")

    def _takeoff(self, now: float) -> None:
        s = self.model.state
        if s.phase in AIRBORNE:
            self._reply("error")
            return
        if s.phase is Phase.EMERGENCY:
            self._reply("error Motor stop")
            return
        if s.battery_pct < TAKEOFF_MIN_BATTERY_PCT:
            self.counters["refused"] += 1
            self.events.emit("sim_command_refused", now, name="takeoff", reason="battery_low")
            self._reply("error")
            return
        if self.imu_invalid:
            self.counters["refused"] += 1
            self.events.emit("sim_command_refused", now, name="takeoff", reason="no_valid_imu")
            self._reply("error No valid imu")
            return
        self.takeoff_bit = True
        self.rc_stick = Pcmd()
        self.pending = _Pending("takeoff")

    def _land(self, now: float) -> None:
        s = self.model.state
        if self.pending is not None and self.pending.name == "takeoff":
            # A Tello takes no land until its take-off has ended (see the module docstring).
            self.counters["lands_ignored"] += 1
            self.events.emit("sim_tello_land_ignored", now, level="warning", reason="taking_off")
            return
        self.rc_stick = Pcmd()
        if s.phase not in AIRBORNE:
            self.pending = None
            self._reply("ok" if s.phase is Phase.LANDED else "error")
            return
        self.takeoff_bit = False
        self.pending = _Pending("land")

    def _move(self, name: str, args: list[str], airborne: bool, now: float) -> None:
        if not airborne:
            self._reply("error Motor stop")
            return
        if self.pending is not None:
            self._reply("error Not joystick")
            return
        value = _int_arg(args)
        turn = name in ("cw", "ccw")
        lo, hi = (1, 360) if turn else (20, 500)
        if value is None or not lo <= value <= hi:
            self._reply("out of range")
            return
        limits = self.limits()
        if turn:
            rate = min(1.0, math.radians(90) / limits.control_yaw_rad_s)
            stick = Pcmd(True, 0.0, 0.0, 0.0, rate if name == "cw" else -rate)
            duration = math.radians(value) / (rate * limits.control_yaw_rad_s)
        else:
            v = self.speed_cm_s / 100.0
            tilt = min(1.0, v / (10.0 * limits.euler_angle_max_rad))
            climb = min(1.0, v / max(limits.control_vz_max_m_s, 1e-3))
            axis = {
                "up": (0.0, 0.0, climb),
                "down": (0.0, 0.0, -climb),
                "left": (-tilt, 0.0, 0.0),
                "right": (tilt, 0.0, 0.0),
                "forward": (0.0, -tilt, 0.0),
                "back": (0.0, tilt, 0.0),
            }[name]
            stick = Pcmd(True, axis[0], axis[1], axis[2], 0.0)
            duration = value / self.speed_cm_s
        self.pending = _Pending(name, until_s=now + duration, stick=stick)

    def _read(self, name: str) -> None:
        s = self.model.state
        values = {
            "battery?": f"{round(s.battery_pct)}",
            "speed?": f"{float(self.speed_cm_s):.1f}",
            "time?": f"{round(self.motor_on_s)}s",
            "wifi?": "90",
            "sdk?": "20",
            "sn?": SERIAL,
            "height?": f"{round(s.z_m * 10)}dm",
            "temp?": f"{self._temps()[0]}~{self._temps()[1]}C",
            "attitude?": f"pitch:{self._attitude()[0]};roll:{self._attitude()[1]};yaw:{self._attitude()[2]};",
            "baro?": f"{self._baro():.2f}",
            "tof?": f"{self._tof_cm() * 10}mm",
            "acceleration?": "agx:0.00;agy:0.00;agz:-1000.00;",
        }
        self._reply(values.get(name, f"unknown command: {name}"))

    def _rc(self, words: list[str], now: float) -> None:
        self.counters["rc"] += 1
        values = [_int_word(w) for w in words[1:5]]
        if len(words) != 5 or any(v is None for v in values):
            self.events.emit("sim_tello_rc_malformed", now, level="warning", text=" ".join(words)[:40])
            return
        a, b, c, d = (max(-100, min(100, v or 0)) / 100.0 for v in values)
        stick = Pcmd(any(values), a, -b, c, d)
        if stick != self.rc_stick:
            self.events.emit("sim_command", now, name="rc", args=words[1:5])
        self.rc_stick = stick

    # ---- the tick ---------------------------------------------------------------------------------

    def step(self, dt: float, now: float, *, wind_m_s: tuple[float, float], motor_fault: bool) -> None:
        s = self.model.state
        if s.phase is Phase.EMERGENCY and s.z_m <= 0.0 and not motor_fault:
            self.emergency_bit = not self.emergency_bit  # a Tello resets itself once on the floor
        elif self.emergency_bit:
            self.emergency_bit = False
        if (
            s.phase in AIRBORNE
            and self.takeoff_bit
            and self.last_command_s is not None
            and now - self.last_command_s > AUTO_LAND_S
        ):
            self.takeoff_bit = False
            self.counters["auto_lands"] += 1
            self.events.emit(
                "sim_tello_auto_land", now, level="warning", silence_s=round(now - self.last_command_s, 2)
            )
        pending = self.pending
        if pending is not None and pending.stick is not None:
            self.pcmd = pending.stick
        else:
            self.pcmd = self.rc_stick if s.phase in (Phase.HOVERING, Phase.FLYING) else Pcmd()
        super().step(dt, now, wind_m_s=wind_m_s, motor_fault=motor_fault)
        s = self.model.state
        if s.phase in AIRBORNE:
            self.motor_on_s += dt
        self._settle_pending(now)

    def _settle_pending(self, now: float) -> None:
        pending = self.pending
        if pending is None:
            return
        phase = self.model.state.phase
        done: str | None = None
        if pending.name == "takeoff":
            if phase in (Phase.HOVERING, Phase.FLYING):
                done = "ok"
            elif phase in (Phase.LANDED, Phase.EMERGENCY, Phase.LANDING):
                done = "error"
        elif pending.name == "land":
            if phase is Phase.LANDED:
                done = "ok"
            elif phase is Phase.EMERGENCY:
                done = "error"
        elif pending.until_s is not None and now >= pending.until_s:
            done = "ok" if phase in AIRBORNE else "error"
            self.rc_stick = Pcmd()
        if done is not None:
            self.pending = None
            self._reply(done)

    # ---- state ------------------------------------------------------------------------------------

    def _temps(self) -> tuple[int, int]:
        low = min(90, 40 + int(self.motor_on_s / 30.0))
        return low, low + 3

    def _attitude(self) -> tuple[int, int, int]:
        s = self.model.state
        yaw = (math.degrees(s.psi_rad) + 180.0) % 360.0 - 180.0
        return round(math.degrees(s.theta_rad)), round(math.degrees(s.phi_rad)), round(yaw)

    def _tof_cm(self) -> int:
        z_cm = self.model.state.z_m * 100.0
        return TOF_OUT_OF_RANGE if z_cm > TOF_MAX_CM else round(z_cm) + 10

    def _baro(self) -> float:
        return 100.0 + self.model.state.z_m

    def tello_state(self) -> TelloState:
        s = self.model.state
        pitch, roll, yaw = self._attitude()
        templ, temph = self._temps()
        return TelloState(
            pitch=pitch,
            roll=roll,
            yaw=yaw,
            vgx=round(s.vx_m_s * 10),
            vgy=round(s.vy_m_s * 10),
            vgz=round(s.vz_m_s * 10),
            templ=templ,
            temph=temph,
            tof=self._tof_cm(),
            h=round(s.z_m * 100),
            bat=max(0, min(100, round(s.battery_pct))),
            baro=round(self._baro(), 2),
            time=round(self.motor_on_s),
            agx=0.0,
            agy=0.0,
            agz=-1000.0,
            mid=-1,
            x=0,
            y=0,
            z=0,
            mpry=(0, 0, 0),
        )

    def state_line(self) -> bytes:
        return encode_state(self.tello_state())

    def snapshot(self, now: float, *, motor_fault: bool = False, wind_m_s: float = 0.0) -> dict[str, Any]:
        snap = super().snapshot(now, motor_fault=motor_fault, wind_m_s=wind_m_s)
        snap.update(
            model="tello",
            sdk_mode=self.sdk_mode,
            streaming=self.streaming,
            pending=self.pending.name if self.pending else None,
            rc=(self.rc_stick.roll, -self.rc_stick.pitch, self.rc_stick.gaz, self.rc_stick.yaw),
            last_command_s=self.last_command_s,
            tello=dict(self.counters),
        )
        return snap


def _int_word(word: str) -> int | None:
    try:
        return int(word, 10)
    except ValueError:
        return None


def _int_arg(args: list[str]) -> int | None:
    return _int_word(args[0]) if len(args) == 1 else None
