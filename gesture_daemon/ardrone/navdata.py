"""Navdata of the AR.Drone 2.0 (UDP 5554): decoding, encoding, stream walking, sequence filtering.

Owns: the packet layout of SDK 2.0 ``navdata_common.h`` (16-byte header with magic 0x55667788 or
0x55667789, state bits, sequence, vision flag; options ``tag u16, size u16, payload`` where ``size``
counts the 4-byte option header; a final checksum option tag 0xFFFF of 8 bytes holding the uint32 sum
of every byte before it), the 32 state-bit names, the control-state tables, typed decoders for the
options we use (demo, time, raw_measures, phys_measures, altitude, wifi) and encoders producing the
same bytes for the simulator and tests. Must not: open sockets, read clocks, import asyncio, log per
packet (the link counts and logs), decide what to do with the data.

Theory of operation::

    decode_navdata(bytes) ──▶ Navdata   (raises NavdataError when the structure is broken)
        header ─▶ options walked by their size field (unknown or grown options never break parsing)
               ─▶ checksum option: checksum_ok = (stored == sum of the bytes before it)
               ─▶ typed fields decoded only when checksum_ok (a bad packet is reported, not trusted)
    iter_navdata_stream(blob) ──▶ Navdata | NavdataError, resyncing on the next magic
    NavdataSequence.accept(seq, com_watchdog) ──▶ keep or drop (old numbers dropped; reset on bit 30)

Any input bytes raise only ``NavdataError`` here, never IndexError/struct.error/ValueError.
"""

from __future__ import annotations

import struct
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from enum import IntEnum, IntFlag
from typing import NamedTuple

from gesture_daemon.ardrone.errors import CommandValueError, NavdataError
from gesture_daemon.logs import get_logger

__all__ = [
    "CHECKSUM_TAG",
    "CONTROL_STATE_NAMES",
    "MINOR_STATE_NAMES",
    "NAVDATA_HEADER_SIZE",
    "NAVDATA_MAGIC",
    "NAVDATA_MAGIC_ALT",
    "STATE_FLAG_NAMES",
    "Altitude",
    "ControlState",
    "Demo",
    "Navdata",
    "NavdataOption",
    "NavdataSequence",
    "PhysMeasures",
    "RawMeasures",
    "StateFlag",
    "Tag",
    "Wifi",
    "checksum",
    "decode_navdata",
    "encode_altitude",
    "encode_demo",
    "encode_navdata",
    "encode_phys_measures",
    "encode_raw_measures",
    "encode_time",
    "encode_wifi",
    "iter_navdata_stream",
    "minor_state_name",
]

_log = get_logger("ardrone.navdata")

NAVDATA_MAGIC = 0x55667788
#: Second header value seen from real drones (undocumented; node-ar-drone accepts it).
NAVDATA_MAGIC_ALT = 0x55667789
NAVDATA_HEADER_SIZE = 16
CHECKSUM_TAG = 0xFFFF
_CHECKSUM_SIZE = 8
_MAGIC_TAIL = b"\x77\x66\x55"  # the three high bytes shared by both magics (little-endian)


class Tag(IntEnum):
    """Option tags of SDK 2.0 (``navdata_keys.h``); 27 is GPS (216 B) on firmware 2.4.x, 28/29 are newer."""

    DEMO = 0
    TIME = 1
    RAW_MEASURES = 2
    PHYS_MEASURES = 3
    GYROS_OFFSETS = 4
    EULER_ANGLES = 5
    REFERENCES = 6
    TRIMS = 7
    RC_REFERENCES = 8
    PWM = 9
    ALTITUDE = 10
    VISION_RAW = 11
    VISION_OF = 12
    VISION = 13
    VISION_PERF = 14
    TRACKERS_SEND = 15
    VISION_DETECT = 16
    WATCHDOG = 17
    ADC_DATA_FRAME = 18
    VIDEO_STREAM = 19
    GAMES = 20
    PRESSURE_RAW = 21
    MAGNETO = 22
    WIND = 23
    KALMAN_PRESSURE = 24
    HDVIDEO_STREAM = 25
    WIFI = 26
    ZIMMU_3000 = 27
    GPS = 27
    CHECKSUM = CHECKSUM_TAG


class StateFlag(IntFlag):
    """The 32 bits of ``ardrone_state`` (SDK 2.0 ``def_ardrone_state_mask_t``)."""

    FLYING = 1 << 0
    VIDEO_ENABLED = 1 << 1
    VISION_ENABLED = 1 << 2
    CONTROL_ALGORITHM = 1 << 3
    ALTITUDE_CONTROL_ALGORITHM = 1 << 4
    USER_FEEDBACK_START = 1 << 5
    COMMAND_ACK = 1 << 6
    CAMERA_READY = 1 << 7
    TRAVELLING_ENABLED = 1 << 8
    USB_READY = 1 << 9
    NAVDATA_DEMO = 1 << 10
    NAVDATA_BOOTSTRAP = 1 << 11
    MOTORS_PROBLEM = 1 << 12
    COM_LOST = 1 << 13
    SOFTWARE_FAULT = 1 << 14
    VBAT_LOW = 1 << 15
    USER_EMERGENCY_LANDING = 1 << 16
    TIMER_ELAPSED = 1 << 17
    MAGNETO_NEEDS_CALIB = 1 << 18
    ANGLES_OUT_OF_RANGE = 1 << 19
    WIND = 1 << 20
    ULTRASOUND_DEAF = 1 << 21
    CUTOUT = 1 << 22
    PIC_VERSION_OK = 1 << 23
    ATCODEC_THREAD_ON = 1 << 24
    NAVDATA_THREAD_ON = 1 << 25
    VIDEO_THREAD_ON = 1 << 26
    ACQ_THREAD_ON = 1 << 27
    CTRL_WATCHDOG = 1 << 28
    ADC_WATCHDOG = 1 << 29
    COM_WATCHDOG = 1 << 30
    EMERGENCY = 1 << 31


#: snake_case names of the 32 state bits, in bit order (bit 0 first).
STATE_FLAG_NAMES: tuple[str, ...] = tuple(
    (StateFlag(1 << bit).name or f"bit_{bit}").lower() for bit in range(32)
)
_FLAG_ITEMS: tuple[tuple[str, int], ...] = tuple(
    (name, 1 << bit) for bit, name in enumerate(STATE_FLAG_NAMES)
)


class ControlState(IntEnum):
    """Major control states (SDK ``CTRL_STATES``), the high 16 bits of the demo ``ctrl_state``."""

    DEFAULT = 0
    INIT = 1
    LANDED = 2
    FLYING = 3
    HOVERING = 4
    TEST = 5
    TRANS_TAKEOFF = 6
    TRANS_GOTOFIX = 7
    TRANS_LANDING = 8
    TRANS_LOOPING = 9


CONTROL_STATE_NAMES: dict[int, str] = {s.value: s.name for s in ControlState}

#: Minor-state names per major state (meaningful only for the major state they belong to).
MINOR_STATE_NAMES: dict[ControlState, tuple[str, ...]] = {
    ControlState.FLYING: (
        "FLYING_OK",
        "FLYING_LOST_ALT",
        "FLYING_LOST_ALT_GO_DOWN",
        "FLYING_ALT_OUT_ZONE",
        "FLYING_COMBINED_YAW",
        "FLYING_BRAKE",
        "FLYING_NO_VISION",
    ),
    ControlState.HOVERING: (
        "HOVERING_OK",
        "HOVERING_YAW",
        "HOVERING_YAW_LOST_ALT",
        "HOVERING_YAW_LOST_ALT_GO_DOWN",
        "HOVERING_ALT_OUT_ZONE",
        "HOVERING_YAW_ALT_OUT_ZONE",
        "HOVERING_LOST_ALT",
        "HOVERING_LOST_ALT_GO_DOWN",
        "HOVERING_LOST_COM",
        "LOST_COM_LOST_ALT",
        "LOST_COM_LOST_ALT_TOO_LONG",
        "LOST_COM_ALT_OK",
        "HOVERING_MAGNETO_CALIB",
        "HOVERING_DEMO",
    ),
    ControlState.TRANS_TAKEOFF: ("TAKEOFF_GROUND", "TAKEOFF_AUTO"),
    ControlState.TRANS_GOTOFIX: ("GOTOFIX_OK", "GOTOFIX_LOST_ALT", "GOTOFIX_YAW"),
    ControlState.TRANS_LANDING: ("LANDING_CLOSED_LOOP", "LANDING_OPEN_LOOP", "LANDING_OPEN_LOOP_FAST"),
    ControlState.TRANS_LOOPING: ("LOOPING_IMPULSION", "LOOPING_OPEN_LOOP_CTRL", "LOOPING_PLANIF_CTRL"),
}


def minor_state_name(major: int, minor: int) -> str | None:
    """The name of ``minor`` within ``major`` (e.g. 4, 8 → ``HOVERING_LOST_COM``); None if it has none."""
    try:
        names = MINOR_STATE_NAMES.get(ControlState(major), ())
    except ValueError:
        return None
    return names[minor] if 0 <= minor < len(names) else None


class NavdataOption(NamedTuple):
    """One option block as received: tag, size field (including the 4-byte header) and raw payload."""

    tag: int
    size: int
    payload: bytes


@dataclass(frozen=True, slots=True)
class Demo:
    """The demo option (tag 0).

    ``altitude_mm``: the SDK header says centimetres, but clients and the ardrone_autonomy README treat
    it as millimetres; we do too (unverified against a real drone; cross-check with ``Altitude.altitude_raw``).
    ``battery_pct`` is a percentage (the SDK comment's "mV" is wrong). Angles are millidegrees.
    """

    ctrl_state: int
    ctrl_minor: int
    battery_pct: int
    theta_mdeg: float
    phi_mdeg: float
    psi_mdeg: float
    altitude_mm: int
    vx_mm_s: float
    vy_mm_s: float
    vz_mm_s: float

    @property
    def control_state(self) -> ControlState | None:
        """The major state as an enum, or None for a value outside the SDK table."""
        try:
            return ControlState(self.ctrl_state)
        except ValueError:
            return None

    @property
    def control_state_name(self) -> str:
        return CONTROL_STATE_NAMES.get(self.ctrl_state, f"UNKNOWN_{self.ctrl_state}")

    @property
    def minor_state_name(self) -> str | None:
        return minor_state_name(self.ctrl_state, self.ctrl_minor)


@dataclass(frozen=True, slots=True)
class RawMeasures:
    """Tag 2: raw sensor readings (``vbat_raw`` in mV, ``alt_temp_raw`` in mm)."""

    raw_accs: tuple[int, int, int]
    raw_gyros: tuple[int, int, int]
    raw_gyros_110: tuple[int, int]
    vbat_raw: int
    us_debut_echo: int
    us_fin_echo: int
    us_association_echo: int
    us_distance_echo: int
    us_courbe_temps: int
    us_courbe_valeur: int
    us_courbe_ref: int
    flag_echo_ini: int
    nb_echo: int
    sum_echo: int
    alt_temp_raw: int
    gradient: int


@dataclass(frozen=True, slots=True)
class PhysMeasures:
    """Tag 3: calibrated sensors (accelerations in mg, gyros in deg/s)."""

    accs_temp: float
    gyro_temp: int
    phys_accs: tuple[float, float, float]
    phys_gyros: tuple[float, float, float]
    alim3v3: int
    vref_epson: int
    vref_idg: int


@dataclass(frozen=True, slots=True)
class Altitude:
    """Tag 10: altitude estimator (``altitude_vision``, ``altitude_ref``, ``altitude_raw`` in mm)."""

    altitude_vision: int
    altitude_vz: float
    altitude_ref: int
    altitude_raw: int
    obs_acc_z: float
    obs_alt: float
    obs_x: tuple[float, float, float]
    obs_state: int
    est_vb: tuple[float, float]
    est_state: int


@dataclass(frozen=True, slots=True)
class Wifi:
    """Tag 26: WiFi link quality (a u32 as sent by the SDK)."""

    link_quality: int


_HEADER = struct.Struct("<IIII")
_OPT = struct.Struct("<HH")
_U32 = struct.Struct("<I")
_DEMO = struct.Struct("<IIfffifff")  # the first 36 payload bytes; the rest is deprecated
_DEMO_PAYLOAD_SIZE = 144
_RAW = struct.Struct("<3H3h2hI9HIih")
_PHYS = struct.Struct("<fH3f3f3I")
_ALT = struct.Struct("<ifiiff3fI2fI")


@dataclass(frozen=True, slots=True)
class Navdata:
    """One decoded navdata packet.

    ``options`` lists every option before the checksum, as received. The typed fields (``demo``,
    ``time_s``, ...) are None when the option is absent or when ``checksum_ok`` is False: callers must
    not act on a packet whose checksum failed.
    """

    magic: int
    state: int
    sequence: int
    vision_flag: int
    options: tuple[NavdataOption, ...]
    checksum_ok: bool
    demo: Demo | None = None
    time_s: float | None = None
    raw_measures: RawMeasures | None = None
    phys_measures: PhysMeasures | None = None
    altitude: Altitude | None = None
    wifi: Wifi | None = None

    def flag(self, flag: StateFlag) -> bool:
        """True when every bit of ``flag`` is set in ``state``."""
        return (self.state & flag) == flag

    def state_dict(self) -> dict[str, bool]:
        """All 32 state bits by their snake_case names."""
        state = self.state
        return {name: bool(state & mask) for name, mask in _FLAG_ITEMS}

    def option(self, tag: int) -> NavdataOption | None:
        """The first option with ``tag``, or None."""
        for opt in self.options:
            if opt.tag == tag:
                return opt
        return None

    @property
    def bootstrap(self) -> bool:
        return bool(self.state & StateFlag.NAVDATA_BOOTSTRAP)


def checksum(data: bytes | bytearray | memoryview) -> int:
    """The navdata checksum: the uint32 sum of the bytes."""
    return sum(data) & 0xFFFFFFFF


def _need(payload: bytes, st: struct.Struct, what: str) -> None:
    if len(payload) < st.size:
        raise NavdataError(f"{what} option payload is {len(payload)} bytes, needs {st.size}")


def _decode_demo(payload: bytes) -> Demo:
    _need(payload, _DEMO, "demo")
    ctrl, bat, theta, phi, psi, alt, vx, vy, vz = _DEMO.unpack_from(payload)
    return Demo(ctrl >> 16, ctrl & 0xFFFF, bat, theta, phi, psi, alt, vx, vy, vz)


def _decode_time(payload: bytes) -> float:
    _need(payload, _U32, "time")
    (t,) = _U32.unpack_from(payload)
    return (t >> 21) + (t & 0x1FFFFF) / 1e6


def _decode_raw(payload: bytes) -> RawMeasures:
    _need(payload, _RAW, "raw_measures")
    v = _RAW.unpack_from(payload)
    return RawMeasures(
        (v[0], v[1], v[2]),
        (v[3], v[4], v[5]),
        (v[6], v[7]),
        v[8],
        v[9],
        v[10],
        v[11],
        v[12],
        v[13],
        v[14],
        v[15],
        v[16],
        v[17],
        v[18],
        v[19],
        v[20],
    )


def _decode_phys(payload: bytes) -> PhysMeasures:
    _need(payload, _PHYS, "phys_measures")
    v = _PHYS.unpack_from(payload)
    return PhysMeasures(v[0], v[1], (v[2], v[3], v[4]), (v[5], v[6], v[7]), v[8], v[9], v[10])


def _decode_altitude(payload: bytes) -> Altitude:
    _need(payload, _ALT, "altitude")
    v = _ALT.unpack_from(payload)
    return Altitude(v[0], v[1], v[2], v[3], v[4], v[5], (v[6], v[7], v[8]), v[9], (v[10], v[11]), v[12])


def _decode_wifi(payload: bytes) -> Wifi:
    _need(payload, _U32, "wifi")
    return Wifi(_U32.unpack_from(payload)[0])


def _decode_at(data: bytes, start: int) -> tuple[Navdata, int]:
    """Decode the packet starting at ``start``; returns it and the offset just past its checksum option."""
    end = len(data)
    if end - start < NAVDATA_HEADER_SIZE:
        raise NavdataError(f"navdata packet of {end - start} bytes is shorter than the 16-byte header")
    magic, state, sequence, vision = _HEADER.unpack_from(data, start)
    if magic != NAVDATA_MAGIC and magic != NAVDATA_MAGIC_ALT:
        raise NavdataError(f"bad navdata magic 0x{magic:08x}")
    options: list[NavdataOption] = []
    off = start + NAVDATA_HEADER_SIZE
    while True:
        if end - off < 4:
            raise NavdataError(f"navdata packet ends at offset {off - start} without a checksum option")
        tag, size = _OPT.unpack_from(data, off)
        if size < 4:
            raise NavdataError(f"option tag {tag} at offset {off - start} has size {size} < 4")
        if off + size > end:
            raise NavdataError(
                f"option tag {tag} at offset {off - start} of size {size} overruns the {end - start}-byte packet"
            )
        if tag == CHECKSUM_TAG:
            if size != _CHECKSUM_SIZE:
                raise NavdataError(f"checksum option has size {size}, not 8")
            (stored,) = _U32.unpack_from(data, off + 4)
            ok = stored == (sum(data[start:off]) & 0xFFFFFFFF)
            return _build(magic, state, sequence, vision, options, ok), off + size
        options.append(NavdataOption(tag, size, data[off + 4 : off + size]))
        off += size


def _build(
    magic: int, state: int, sequence: int, vision: int, options: list[NavdataOption], ok: bool
) -> Navdata:
    demo = time_s = raw = phys = alt = wifi = None
    if ok:
        for tag, _size, payload in options:
            if tag == 0 and demo is None:
                demo = _decode_demo(payload)
            elif tag == 1 and time_s is None:
                time_s = _decode_time(payload)
            elif tag == 2 and raw is None:
                raw = _decode_raw(payload)
            elif tag == 3 and phys is None:
                phys = _decode_phys(payload)
            elif tag == 10 and alt is None:
                alt = _decode_altitude(payload)
            elif tag == 26 and wifi is None:
                wifi = _decode_wifi(payload)
    return Navdata(magic, state, sequence, vision, tuple(options), ok, demo, time_s, raw, phys, alt, wifi)


def decode_navdata(data: bytes | bytearray | memoryview) -> Navdata:
    """Decode one navdata datagram; raises ``NavdataError`` on a broken structure.

    A wrong checksum is not an exception: the packet comes back with ``checksum_ok=False`` and no typed
    fields. A known option shorter than its SDK layout raises (options may only grow at the end).
    Bytes after the checksum option are ignored. There is no size limit (real full packets are 2120+).
    """
    return _decode_at(bytes(data), 0)[0]


def iter_navdata_stream(blob: bytes | bytearray | memoryview) -> Iterator[Navdata | NavdataError]:
    """Walk packets stored back to back (each ending with its checksum option).

    Yields each ``Navdata`` (including ones with ``checksum_ok=False``) or a ``NavdataError`` for
    bytes that are not a packet, then resynchronises on the next magic (either header value). After a
    packet whose checksum failed, the walk rescans from just after its magic, so a packet cut short in
    the file never swallows the good packet that follows it.
    """
    data = bytes(blob)
    pos, n = 0, len(data)
    while pos < n:
        nxt = _find_magic(data, pos)
        if nxt < 0:
            yield NavdataError(f"{n - pos} trailing bytes at offset {pos} without a navdata magic")
            return
        if nxt > pos:
            yield NavdataError(f"{nxt - pos} garbage bytes at offset {pos} before a navdata magic")
            pos = nxt
        try:
            packet, end = _decode_at(data, pos)
        except NavdataError as exc:
            yield NavdataError(f"bad packet at offset {pos}: {exc}")
            nxt = _find_magic(data, pos + 1)
            if nxt < 0:
                return
            pos = nxt
            continue
        yield packet
        if packet.checksum_ok:
            pos = end
        else:
            # the walk may have run through the next packet's bytes: rescan rather than trust its end
            nxt = _find_magic(data, pos + 1)
            if nxt < 0:
                if end < n:
                    yield NavdataError(f"{n - end} trailing bytes at offset {end} without a navdata magic")
                return
            pos = nxt


def _find_magic(data: bytes, pos: int) -> int:
    """Offset of the next 0x55667788 or 0x55667789 at or after ``pos``, or -1 (one linear scan)."""
    i = pos + 1
    while True:
        j = data.find(_MAGIC_TAIL, i)
        if j < 0:
            return -1
        if data[j - 1] in (0x88, 0x89):
            return j - 1
        i = j + 1


def _pack(st: struct.Struct, what: str, *values: object) -> bytes:
    try:
        return st.pack(*values)
    except (struct.error, OverflowError, TypeError) as exc:
        raise CommandValueError(f"cannot encode {what}: {exc}") from exc


def encode_navdata(
    state: int,
    sequence: int,
    vision_flag: int,
    options: Iterable[tuple[int, bytes]],
    *,
    magic: int = NAVDATA_MAGIC,
) -> bytes:
    """A navdata packet: header, each ``(tag, payload)`` option (size field added) and the checksum."""
    parts = [_pack(_HEADER, "navdata header", magic, state, sequence, vision_flag)]
    for tag, payload in options:
        if tag == CHECKSUM_TAG:
            raise CommandValueError("the checksum option is added by encode_navdata")
        parts.append(_pack(_OPT, f"option tag {tag}", tag, len(payload) + 4))
        parts.append(bytes(payload))
    body = b"".join(parts)
    return body + _OPT.pack(CHECKSUM_TAG, _CHECKSUM_SIZE) + _U32.pack(checksum(body))


def encode_demo(demo: Demo) -> bytes:
    """The 144-byte demo payload (deprecated detection fields zero, camera type 3 = NONE)."""
    if not (0 <= demo.ctrl_state <= 0xFFFF and 0 <= demo.ctrl_minor <= 0xFFFF):
        raise CommandValueError(f"control state {demo.ctrl_state}/{demo.ctrl_minor} does not fit 16 bits")
    head = _pack(
        _DEMO,
        "demo",
        (demo.ctrl_state << 16) | demo.ctrl_minor,
        demo.battery_pct,
        demo.theta_mdeg,
        demo.phi_mdeg,
        demo.psi_mdeg,
        demo.altitude_mm,
        demo.vx_mm_s,
        demo.vy_mm_s,
        demo.vz_mm_s,
    )
    tail = bytearray(_DEMO_PAYLOAD_SIZE - _DEMO.size)
    tail[96 - 40 : 100 - 40] = _U32.pack(3)  # detection_camera_type at option offset 96
    return head + bytes(tail)


def encode_time(seconds: float) -> bytes:
    """The time payload: upper 11 bits seconds (wrapping at 2048 s), lower 21 bits microseconds."""
    if not seconds >= 0 or seconds == float("inf"):
        raise CommandValueError(f"time must be a finite non-negative number, got {seconds!r}")
    whole = int(seconds)
    micro = round((seconds - whole) * 1e6)
    if micro >= 1_000_000:
        whole, micro = whole + 1, micro - 1_000_000
    return _U32.pack(((whole % 2048) << 21) | micro)


def encode_raw_measures(raw: RawMeasures) -> bytes:
    """The 48-byte raw_measures payload."""
    return _pack(
        _RAW,
        "raw_measures",
        *raw.raw_accs,
        *raw.raw_gyros,
        *raw.raw_gyros_110,
        raw.vbat_raw,
        raw.us_debut_echo,
        raw.us_fin_echo,
        raw.us_association_echo,
        raw.us_distance_echo,
        raw.us_courbe_temps,
        raw.us_courbe_valeur,
        raw.us_courbe_ref,
        raw.flag_echo_ini,
        raw.nb_echo,
        raw.sum_echo,
        raw.alt_temp_raw,
        raw.gradient,
    )


def encode_phys_measures(phys: PhysMeasures) -> bytes:
    """The 42-byte phys_measures payload."""
    return _pack(
        _PHYS,
        "phys_measures",
        phys.accs_temp,
        phys.gyro_temp,
        *phys.phys_accs,
        *phys.phys_gyros,
        phys.alim3v3,
        phys.vref_epson,
        phys.vref_idg,
    )


def encode_altitude(alt: Altitude) -> bytes:
    """The 52-byte altitude payload."""
    return _pack(
        _ALT,
        "altitude",
        alt.altitude_vision,
        alt.altitude_vz,
        alt.altitude_ref,
        alt.altitude_raw,
        alt.obs_acc_z,
        alt.obs_alt,
        *alt.obs_x,
        alt.obs_state,
        *alt.est_vb,
        alt.est_state,
    )


def encode_wifi(wifi: Wifi) -> bytes:
    """The 4-byte wifi payload."""
    return _pack(_U32, "wifi", wifi.link_quality)


class NavdataSequence:
    """Drops navdata whose sequence number is not above the last one accepted.

    The counter resets (the next packet is accepted whatever its number) when the packet has the
    COM_WATCHDOG bit set, as the SDK does, or on an explicit ``reset()`` (the link calls it after a
    receive timeout or a re-trigger).
    """

    def __init__(self) -> None:
        self.last: int | None = None
        self.accepted = 0
        self.dropped = 0
        self.resets = 0

    def reset(self, reason: str = "explicit") -> None:
        if self.last is not None:
            self.resets += 1
            _log.debug("navdata_sequence_reset", reason=reason, last_sequence=self.last)
        self.last = None

    def accept(self, seq: int, com_watchdog: bool) -> bool:
        """True to keep the packet numbered ``seq``; False to drop it as old or duplicate."""
        if com_watchdog:
            self.reset("com_watchdog")
        if self.last is not None and seq <= self.last:
            self.dropped += 1
            return False
        self.last = seq
        self.accepted += 1
        return True
