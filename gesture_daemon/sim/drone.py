"""The simulated AR.Drone 2.0 firmware: AT interpretation, watchdogs, state bits, navdata; sans-IO.

Owns: what the drone does with each AT command (sequence rules, REF/PCMD/PCMD_MAG/FTRIM/CALIB/
CONFIG/CONFIG_IDS/COMWDG/CTRL/LED/ANIM), the configuration ACK bit, the multiconfig rule, the two
communication watchdogs, the navdata bootstrap and the packets themselves, the mapping of flight
phases onto SDK control states, and the simulator's event log. Time is always an argument; the
asyncio servers in ``sim/*_server.py`` only move bytes. Must not: open sockets, sleep, read a clock.

Theory of operation
-------------------
AT sequence (``_accept_seq``): a command numbered lower than the last accepted one is ignored; a
command numbered 1 always resets the counter; after ``AT_SEQUENCE_GAP_S`` without any command, any
number is accepted (so [NODE]'s first command numbered 0 is fine). Equal numbers are accepted.

Watchdogs: state bit 30 (COM_WATCHDOG) is set while no AT command arrived for
``com_watchdog_bit_s`` (the Developer Guide says 50 ms; the default here is 250 ms so a 30 Hz client
on a loaded machine does not flap it; it is set at boot before any traffic, as in captured bootstrap
packets). After ``general:com_watchdog`` seconds (default 2) without a command the drone declares the
link lost: state bit 13, and it hovers in place (minor state HOVERING_LOST_COM) until commands return.

CONFIG: every CONFIG sets the ACK bit (6) whether or not the value was applied; ``AT*CTRL=n,5,0``
clears it. Keys outside CAT_COMMON (e.g. ``video:video_codec``, ``control:euler_angle_max``) are only
applied when the command right before them was an ``AT*CONFIG_IDS``; otherwise they are ignored with
a ``sim_config_ignored`` event, like the real drone's silent ignore.

Navdata: bootstrap packets (bit 11, header + checksum only) until a CONFIG of
``general:navdata_demo`` arrives; then demo packets (15 Hz, the options in ``general:navdata_options``)
or full packets (200 Hz, every option the simulator models). Sequence numbers start at 1 on every
boot and go up by one per packet.
"""

from __future__ import annotations

import math
import struct
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from gesture_daemon.ardrone.at import (
    CTRL_ACK,
    CTRL_CFG_GET,
    CTRL_CUSTOM_CFG_GET,
    PCMD_FLAG_COMBINED_YAW,
    PCMD_FLAG_PROGRESSIVE,
    REF_EMERGENCY_BIT,
    REF_TAKEOFF_BIT,
    ParsedAt,
    parse_datagram,
)
from gesture_daemon.ardrone.errors import AtParseError
from gesture_daemon.ardrone.navdata import (
    STATE_FLAG_NAMES,
    Altitude,
    ControlState,
    Demo,
    PhysMeasures,
    RawMeasures,
    StateFlag,
    Tag,
    Wifi,
    encode_altitude,
    encode_demo,
    encode_navdata,
    encode_phys_measures,
    encode_raw_measures,
    encode_time,
    encode_wifi,
)
from gesture_daemon.logs import get_logger
from gesture_daemon.sim.drone_config import DroneConfigStore
from gesture_daemon.sim.flight_model import (
    AIRBORNE,
    BATTERY_LOW_PCT,
    FlightInputs,
    FlightModel,
    Limits,
    Pcmd,
    Phase,
)

AT_SEQUENCE_GAP_S = 2.0
COM_WATCHDOG_BIT_S = 0.25
DEMO_PERIOD_S = 13 / 200  # the SDK's NAVDATA_SUBSAMPLING 13 of the 200 Hz loop: about 15 Hz
FULL_PERIOD_S = 1 / 200
MAX_EVENTS = 20_000
MAX_CONTROL_OUTBOX = 16
VISION_DETECT_PAYLOAD = 324  # tag 16: 328 bytes with its 4-byte option header; nothing detected
WIND_BIT_M_S = 6.0
VBAT_FULL_MV = 12_500
VBAT_EMPTY_MV = 9_000

_ALWAYS_ON = (
    StateFlag.ALTITUDE_CONTROL_ALGORITHM
    | StateFlag.CAMERA_READY
    | StateFlag.PIC_VERSION_OK
    | StateFlag.ATCODEC_THREAD_ON
    | StateFlag.NAVDATA_THREAD_ON
    | StateFlag.VIDEO_THREAD_ON
    | StateFlag.ACQ_THREAD_ON
)

_FULL_TAGS = (
    Tag.DEMO,
    Tag.TIME,
    Tag.RAW_MEASURES,
    Tag.PHYS_MEASURES,
    Tag.ALTITUDE,
    Tag.VISION_DETECT,
    Tag.WIFI,
)


class SimEvents:
    """The simulator's structured state log: a bounded list of dicts and structlog ``sim_*`` events."""

    def __init__(self, maxlen: int = MAX_EVENTS) -> None:
        self._events: deque[dict[str, Any]] = deque(maxlen=maxlen)
        self._log = get_logger("sim")
        self.listeners: list[Callable[[dict[str, Any]], None]] = []

    def emit(self, event: str, now: float, *, level: str = "info", **fields: Any) -> None:
        record = {"event": event, "t_s": round(now, 4), **fields}
        self._events.append(record)
        getattr(self._log, level)(event, t_s=record["t_s"], **fields)
        for listener in list(self.listeners):
            listener(record)

    def as_list(self) -> list[dict[str, Any]]:
        return list(self._events)

    def named(self, event: str) -> list[dict[str, Any]]:
        return [e for e in self._events if e["event"] == event]


@dataclass
class _Link:
    """What the drone knows about its client."""

    last_seq: int | None = None
    last_command_s: float | None = None
    commands: int = 0
    datagrams: int = 0
    ignored_old_seq: int = 0
    malformed: int = 0
    com_lost: bool = False
    ids_pending: bool = False  # the previous command was CONFIG_IDS
    last_ref: int | None = None
    last_pcmd: tuple[Any, ...] | None = None
    last_by_name: dict[str, str] = field(default_factory=dict)


class SimDrone:
    """One simulated AR.Drone 2.0 (firmware + body). Feed it datagrams and ticks with ``now``."""

    def __init__(
        self,
        events: SimEvents,
        *,
        now: float,
        start_distance_m: float = 2.0,
        battery_pct: float = 100.0,
        com_watchdog_bit_s: float = COM_WATCHDOG_BIT_S,
    ) -> None:
        self.events = events
        self.config = DroneConfigStore()
        self.model = FlightModel(start_distance_m=start_distance_m, battery_pct=battery_pct)
        self.com_watchdog_bit_s = com_watchdog_bit_s
        self.control_outbox: deque[bytes] = deque(maxlen=MAX_CONTROL_OUTBOX)
        self.led: tuple[int, float, int] | None = None
        self.anim: tuple[int, int] | None = None
        self._boot(now)

    def _boot(self, now: float) -> None:
        self.boot_s = now
        self.link = _Link()
        self.ack = False
        self.bootstrap = True
        self.navdata_seq = 0
        self.takeoff_bit = False
        self.emergency_bit = False
        self.pcmd = Pcmd()
        self.pcmd_flags = 0
        self._battery_low = self.model.state.battery_pct < BATTERY_LOW_PCT
        self.config.reset()

    def reboot(self, now: float) -> None:
        """Power cycle: config, sequences, bootstrap, ACK reset; the body lands where it is."""
        for old, new, reason in self.model.reboot():
            self.events.emit("sim_phase_changed", now, old=old.value, new=new.value, reason=reason)
        self._boot(now)
        self.control_outbox.clear()

    # ---- AT commands ------------------------------------------------------------------------------

    def handle_datagram(self, data: bytes, now: float) -> None:
        """One UDP datagram on the AT port: every command in it, in order."""
        self.link.datagrams += 1
        commands, errors = parse_datagram(data)
        for err in errors:
            self._malformed(err, now)
        for cmd in commands:
            self._handle(cmd, now)

    def _malformed(self, err: AtParseError, now: float) -> None:
        self.link.malformed += 1
        self.events.emit("sim_at_malformed", now, level="warning", reason=err.reason, raw=err.raw[:120])

    def _accept_seq(self, seq: int, now: float) -> bool:
        link = self.link
        gap = link.last_command_s is None or now - link.last_command_s > AT_SEQUENCE_GAP_S
        if seq == 1 or gap or link.last_seq is None or seq >= link.last_seq:
            if link.last_seq is not None and (seq == 1 or gap) and seq < link.last_seq:
                self.events.emit("sim_at_sequence_reset", now, seq=seq, last_seq=link.last_seq, gap=gap)
            link.last_seq = seq
            return True
        link.ignored_old_seq += 1
        if link.ignored_old_seq <= 20 or link.ignored_old_seq % 100 == 0:
            self.events.emit(
                "sim_at_old_sequence",
                now,
                level="debug",
                seq=seq,
                last_seq=link.last_seq,
                ignored=link.ignored_old_seq,
            )
        return False

    def _handle(self, cmd: ParsedAt, now: float) -> None:
        if not self._accept_seq(cmd.seq, now):
            return
        link = self.link
        link.last_command_s = now
        link.commands += 1
        if link.com_lost:
            link.com_lost = False
            self.events.emit("sim_com_restored", now)
        ids_pending, link.ids_pending = link.ids_pending, False
        handler = _HANDLERS.get(cmd.name)
        if handler is None:
            self._note(cmd, now, known=False)
            return
        try:
            handler(self, cmd, now, ids_pending)
        except AtParseError as err:
            self._malformed(err, now)

    def _note(self, cmd: ParsedAt, now: float, *, known: bool = True, **extra: Any) -> None:
        """Log a command when it differs from the last one of its name (repeats are counted, not logged)."""
        text = ",".join(cmd.args)
        if self.link.last_by_name.get(cmd.name) == text:
            return
        self.link.last_by_name[cmd.name] = text
        self.events.emit(
            "sim_command", now, name=cmd.name, seq=cmd.seq, args=list(cmd.args), known=known, **extra
        )

    def _ref(self, cmd: ParsedAt, now: float, ids: bool) -> None:
        value = cmd.int_arg(0) & 0xFFFFFFFF
        self.takeoff_bit = bool(value & REF_TAKEOFF_BIT)
        self.emergency_bit = bool(value & REF_EMERGENCY_BIT)
        self.link.last_ref = value
        self._note(cmd, now, takeoff=self.takeoff_bit, emergency=self.emergency_bit)

    def _pcmd(self, cmd: ParsedAt, now: float, ids: bool) -> None:
        flag = cmd.int_arg(0)
        values = [cmd.float_arg(i) for i in range(1, 5)]
        if cmd.name == "PCMD_MAG":
            cmd.float_arg(5), cmd.float_arg(6)  # psi, psi_accuracy: validated, heading not modelled
        if not all(math.isfinite(v) for v in values):
            # A real drone shuts its motors off on NaN arguments (felixge/node-ar-drone#62).
            self._note(cmd, now, nan=True)
            if self.model.state.phase is not Phase.EMERGENCY:
                self._phase_changes(self.model.emergency("nan_pcmd"), now)
            return
        roll, pitch, gaz, yaw = (max(-1.0, min(1.0, v)) for v in values)
        progressive = bool(flag & PCMD_FLAG_PROGRESSIVE)
        if flag & PCMD_FLAG_COMBINED_YAW:
            yaw = max(-1.0, min(1.0, yaw + roll))
        self.pcmd_flags = flag
        self.pcmd = Pcmd(progressive, roll, pitch, gaz, yaw) if progressive else Pcmd()
        self.link.last_pcmd = (flag, roll, pitch, gaz, yaw)
        self._note(cmd, now, progressive=progressive, roll=roll, pitch=pitch, gaz=gaz, yaw=yaw)

    def _ftrim(self, cmd: ParsedAt, now: float, ids: bool) -> None:
        if self.model.state.phase is not Phase.LANDED:
            self.events.emit("sim_command_refused", now, name="FTRIM", reason="not_on_the_ground")
            return
        self._note(cmd, now)

    def _calib(self, cmd: ParsedAt, now: float, ids: bool) -> None:
        device = cmd.int_arg(0)
        if not self.model.start_calibration():
            self.events.emit("sim_command_refused", now, name="CALIB", device=device, reason="not_flying")
            return
        self._note(cmd, now, device=device)

    def _config(self, cmd: ParsedAt, now: float, ids: bool) -> None:
        if len(cmd.args) != 2:
            raise AtParseError("AT*CONFIG needs a key and a value", ",".join(cmd.args))
        key, value = cmd.args
        result = self.config.set(key, value, with_ids=ids)
        self.ack = True
        if not result.applied:
            self.events.emit(
                "sim_config_ignored", now, key=key, value=value, reason=result.reason, with_ids=ids
            )
            return
        self.events.emit("sim_config_set", now, key=key, value=result.value, with_ids=ids, seq=cmd.seq)
        if key == "general:navdata_demo" and self.bootstrap:
            self.bootstrap = False
            self.events.emit("sim_navdata_bootstrap_left", now, demo=self.config.get_bool(key))

    def _config_ids(self, cmd: ParsedAt, now: float, ids: bool) -> None:
        if len(cmd.args) != 3:
            raise AtParseError("AT*CONFIG_IDS needs session, profile and application ids", ",".join(cmd.args))
        session, profile, app = (a.strip().lower() for a in cmd.args)
        current = self.config.ids
        if (session, profile, app) != current:
            for key, v in zip(
                ("custom:session_id", "custom:profile_id", "custom:application_id"), (session, profile, app)
            ):
                self.config.set(key, v, with_ids=True)
            self.events.emit(
                "sim_config_ids_switched", now, session=session, profile=profile, application=app
            )
        self.link.ids_pending = True
        self._note(cmd, now)

    def _comwdg(self, cmd: ParsedAt, now: float, ids: bool) -> None:
        self._note(cmd, now)

    def _ctrl(self, cmd: ParsedAt, now: float, ids: bool) -> None:
        mode = cmd.int_arg(0)
        if mode == CTRL_ACK:
            if self.ack:
                self.ack = False
                self.events.emit("sim_config_ack_cleared", now, seq=cmd.seq)
        elif mode == CTRL_CFG_GET:
            self.control_outbox.append(self.config.dump())
            self.events.emit("sim_config_dump_queued", now, kind="config")
        elif mode == CTRL_CUSTOM_CFG_GET:
            self.control_outbox.append(self.config.dump_ids())
            self.events.emit("sim_config_dump_queued", now, kind="custom_ids")
        self._note(cmd, now, mode=mode)

    def _led(self, cmd: ParsedAt, now: float, ids: bool) -> None:
        self.led = (cmd.int_arg(0), cmd.float_arg(1), cmd.int_arg(2))
        self._note(cmd, now, anim=self.led[0], freq_hz=self.led[1], duration_s=self.led[2])

    def _anim(self, cmd: ParsedAt, now: float, ids: bool) -> None:
        self.anim = (cmd.int_arg(0), cmd.int_arg(1))
        self._note(cmd, now, anim=self.anim[0], duration=self.anim[1])

    # ---- time -------------------------------------------------------------------------------------

    def limits(self) -> Limits:
        c = self.config
        return Limits(
            euler_angle_max_rad=max(0.0, min(0.52, c.get_float("control:euler_angle_max", 0.2094))),
            control_vz_max_m_s=max(0.0, min(2000.0, c.get_float("control:control_vz_max", 700.0))) / 1000.0,
            control_yaw_rad_s=max(0.0, min(6.11, c.get_float("control:control_yaw", 1.745))),
            altitude_max_m=max(0.5, c.get_int("control:altitude_max", 3000) / 1000.0),
            altitude_min_m=max(0.0, c.get_int("control:altitude_min", 50) / 1000.0),
        )

    def com_watchdog_s(self) -> float:
        return max(0.5, float(self.config.get_int("general:com_watchdog", 2)))

    def step(self, dt: float, now: float, *, wind_m_s: tuple[float, float], motor_fault: bool) -> None:
        """Advance the firmware and the body by ``dt`` seconds ending at ``now``."""
        link = self.link
        if (
            link.last_command_s is not None
            and not link.com_lost
            and now - link.last_command_s > self.com_watchdog_s()
        ):
            link.com_lost = True
            self.events.emit(
                "sim_com_lost", now, level="warning", silence_s=round(now - link.last_command_s, 3)
            )
        inputs = FlightInputs(
            takeoff=self.takeoff_bit,
            emergency=self.emergency_bit,
            pcmd=Pcmd() if link.com_lost else self.pcmd,
            com_lost=link.com_lost,
            wind_m_s=wind_m_s,
            motor_fault=motor_fault,
            limits=self.limits(),
        )
        self._phase_changes(self.model.step(dt, inputs), now)
        low = self.model.state.battery_pct < BATTERY_LOW_PCT
        if low != self._battery_low:
            self._battery_low = low
            self.events.emit(
                "sim_battery_low" if low else "sim_battery_ok",
                now,
                battery_pct=round(self.model.state.battery_pct, 1),
            )

    def _phase_changes(self, changes: list[tuple[Phase, Phase, str]], now: float) -> None:
        for old, new, reason in changes:
            s = self.model.state
            self.events.emit(
                "sim_phase_changed",
                now,
                old=old.value,
                new=new.value,
                reason=reason,
                altitude_m=round(s.z_m, 3),
            )

    def emergency(self, cause: str, now: float) -> None:
        self._phase_changes(self.model.emergency(cause), now)

    # ---- state bits and navdata -------------------------------------------------------------------

    def com_watchdog_bit(self, now: float) -> bool:
        last = self.link.last_command_s
        return last is None or now - last > self.com_watchdog_bit_s

    def state_bits(self, now: float, *, motor_fault: bool = False, wind_m_s: float = 0.0) -> int:
        s = self.model.state
        c = self.config
        bits = _ALWAYS_ON
        if s.phase in AIRBORNE:
            bits |= StateFlag.FLYING
        if c.get_bool("general:video_enable"):
            bits |= StateFlag.VIDEO_ENABLED
        if c.get_bool("general:vision_enable"):
            bits |= StateFlag.VISION_ENABLED
        if self.takeoff_bit:
            bits |= StateFlag.USER_FEEDBACK_START
        if self.ack:
            bits |= StateFlag.COMMAND_ACK
        if self.bootstrap:
            bits |= StateFlag.NAVDATA_BOOTSTRAP | StateFlag.NAVDATA_DEMO
        elif c.get_bool("general:navdata_demo"):
            bits |= StateFlag.NAVDATA_DEMO
        if motor_fault or s.emergency_cause == "motor_fault":
            bits |= StateFlag.MOTORS_PROBLEM | StateFlag.CUTOUT
        if self.link.com_lost:
            bits |= StateFlag.COM_LOST
        if s.battery_pct < BATTERY_LOW_PCT:
            bits |= StateFlag.VBAT_LOW
        if s.phase is Phase.EMERGENCY:
            bits |= StateFlag.EMERGENCY
            if s.emergency_cause == "user":
                bits |= StateFlag.USER_EMERGENCY_LANDING
        if wind_m_s >= WIND_BIT_M_S:
            bits |= StateFlag.WIND
        if self.com_watchdog_bit(now):
            bits |= StateFlag.COM_WATCHDOG
        return int(bits)

    def control_state(self) -> tuple[ControlState, int]:
        """(major, minor) for the demo option's ``ctrl_state``."""
        s = self.model.state
        if s.phase is Phase.LANDED:
            return ControlState.LANDED, 0
        if s.phase is Phase.TAKEOFF:
            return ControlState.TRANS_TAKEOFF, 0 if s.z_m <= 0.0 else 1
        if s.phase is Phase.LANDING:
            return ControlState.TRANS_LANDING, 0
        if s.phase is Phase.FLYING:
            return ControlState.FLYING, 4 if self.pcmd_flags & PCMD_FLAG_COMBINED_YAW else 0
        if s.phase is Phase.HOVERING:
            if self.link.com_lost:
                return ControlState.HOVERING, 8
            if s.calibrating:
                return ControlState.HOVERING, 12
            return ControlState.HOVERING, 0
        return ControlState.DEFAULT, 0

    def navdata_period_s(self) -> float:
        if self.bootstrap or self.config.get_bool("general:navdata_demo"):
            return DEMO_PERIOD_S
        return FULL_PERIOD_S

    def demo(self) -> Demo:
        s = self.model.state
        major, minor = self.control_state()
        fwd, right = s.body_velocity_m_s
        return Demo(
            ctrl_state=int(major),
            ctrl_minor=minor,
            battery_pct=round(s.battery_pct),
            theta_mdeg=math.degrees(s.theta_rad) * 1000.0,
            phi_mdeg=math.degrees(s.phi_rad) * 1000.0,
            psi_mdeg=math.degrees(s.psi_rad) * 1000.0,
            altitude_mm=round(s.z_m * 1000.0),
            vx_mm_s=fwd * 1000.0,
            vy_mm_s=right * 1000.0,
            vz_mm_s=-s.vz_m_s * 1000.0,  # the SDK's body frame points z down (ardrone_autonomy negates it)
        )

    def _option(self, tag: int, now: float) -> bytes | None:
        s = self.model.state
        z_mm = round(s.z_m * 1000.0)
        if tag == Tag.DEMO:
            return encode_demo(self.demo())
        if tag == Tag.TIME:
            return encode_time(max(0.0, now - self.boot_s))
        if tag == Tag.RAW_MEASURES:
            vbat = int(VBAT_EMPTY_MV + (VBAT_FULL_MV - VBAT_EMPTY_MV) * s.battery_pct / 100.0)
            return encode_raw_measures(
                RawMeasures(
                    raw_accs=(2048, 2048, 2560),
                    raw_gyros=(0, 0, 0),
                    raw_gyros_110=(0, 0),
                    vbat_raw=vbat,
                    us_debut_echo=0,
                    us_fin_echo=0,
                    us_association_echo=0,
                    us_distance_echo=min(z_mm, 65535),
                    us_courbe_temps=0,
                    us_courbe_valeur=0,
                    us_courbe_ref=0,
                    flag_echo_ini=1,
                    nb_echo=1 if s.z_m > 0 else 0,
                    sum_echo=0,
                    alt_temp_raw=z_mm,
                    gradient=0,
                )
            )
        if tag == Tag.PHYS_MEASURES:
            return encode_phys_measures(
                PhysMeasures(
                    accs_temp=40.0,
                    gyro_temp=40,
                    phys_accs=(0.0, 0.0, -1000.0),
                    phys_gyros=(0.0, 0.0, 0.0),
                    alim3v3=3300,
                    vref_epson=1200,
                    vref_idg=1350,
                )
            )
        if tag == Tag.ALTITUDE:
            return encode_altitude(
                Altitude(
                    altitude_vision=z_mm,
                    altitude_vz=s.vz_m_s * 1000.0,
                    altitude_ref=z_mm,
                    altitude_raw=z_mm,
                    obs_acc_z=0.0,
                    obs_alt=s.z_m,
                    obs_x=(s.z_m, s.vz_m_s, 0.0),
                    obs_state=0,
                    est_vb=(0.0, 0.0),
                    est_state=0,
                )
            )
        if tag == Tag.VISION_DETECT:
            return bytes(VISION_DETECT_PAYLOAD)
        if tag == Tag.WIFI:
            return encode_wifi(Wifi(link_quality=1))
        return None

    def navdata_packet(self, now: float, *, motor_fault: bool = False, wind_m_s: float = 0.0) -> bytes:
        """The next navdata datagram (numbered; the sequence advances)."""
        self.navdata_seq += 1
        state = self.state_bits(now, motor_fault=motor_fault, wind_m_s=wind_m_s)
        options: list[tuple[int, bytes]] = []
        if not self.bootstrap:
            if self.config.get_bool("general:navdata_demo"):
                mask = self.config.get_int("general:navdata_options", 65537)
                tags = [t for t in _FULL_TAGS if mask & (1 << int(t))]
            else:
                tags = list(_FULL_TAGS)
            for tag in tags:
                payload = self._option(tag, now)
                if payload is not None:
                    options.append((int(tag), payload))
        return encode_navdata(state, self.navdata_seq, 0, options)

    # ---- snapshot ---------------------------------------------------------------------------------

    def snapshot(self, now: float, *, motor_fault: bool = False, wind_m_s: float = 0.0) -> dict[str, Any]:
        s = self.model.state
        bits = self.state_bits(now, motor_fault=motor_fault, wind_m_s=wind_m_s)
        major, minor = self.control_state()
        return {
            "t_s": round(now, 4),
            "phase": s.phase.value,
            "control_state": major.name,
            "control_minor": minor,
            "x_m": s.x_m,
            "y_m": s.y_m,
            "z_m": s.z_m,
            "vx_m_s": s.vx_m_s,
            "vy_m_s": s.vy_m_s,
            "vz_m_s": s.vz_m_s,
            "theta_deg": math.degrees(s.theta_rad),
            "phi_deg": math.degrees(s.phi_rad),
            "psi_deg": math.degrees(s.psi_rad),
            "operator_distance_m": self.model.operator_distance_m(),
            "operator_bearing_deg": math.degrees(self.model.operator_bearing_rad()),
            "battery_pct": s.battery_pct,
            "state_bits": bits,
            "flags": {name: bool(bits >> i & 1) for i, name in enumerate(STATE_FLAG_NAMES)},
            "emergency": s.phase is Phase.EMERGENCY,
            "emergency_cause": s.emergency_cause,
            "com_lost": self.link.com_lost,
            "com_watchdog": self.com_watchdog_bit(now),
            "command_ack": self.ack,
            "bootstrap": self.bootstrap,
            "navdata_demo": self.config.get_bool("general:navdata_demo"),
            "navdata_sequence": self.navdata_seq,
            "at_last_sequence": self.link.last_seq,
            "at_commands": self.link.commands,
            "at_datagrams": self.link.datagrams,
            "at_ignored_old_sequence": self.link.ignored_old_seq,
            "at_malformed": self.link.malformed,
            "last_ref": self.link.last_ref,
            "last_pcmd": self.link.last_pcmd,
            "takeoff_bit": self.takeoff_bit,
            "emergency_bit": self.emergency_bit,
            "led": self.led,
            "anim": self.anim,
            "limits": self.limits().__dict__,
            "video_codec": self.config.get_int("video:video_codec", 129),
        }


_Handler = Callable[[SimDrone, ParsedAt, float, bool], None]
_HANDLERS: dict[str, _Handler] = {
    "REF": SimDrone._ref,
    "PCMD": SimDrone._pcmd,
    "PCMD_MAG": SimDrone._pcmd,
    "FTRIM": SimDrone._ftrim,
    "CALIB": SimDrone._calib,
    "CONFIG": SimDrone._config,
    "CONFIG_IDS": SimDrone._config_ids,
    "COMWDG": SimDrone._comwdg,
    "CTRL": SimDrone._ctrl,
    "LED": SimDrone._led,
    "ANIM": SimDrone._anim,
}

# Struct of a trigger datagram value (for the navdata server): int32 LE 1 (unicast) or 2 (multicast).
TRIGGER = struct.Struct("<i")
