"""Navdata: hand-built SDK-layout fixtures, typed options, checksum, stream walking, sequence rules."""

from __future__ import annotations

import struct

import pytest

from gesture_daemon.ardrone import navdata as nd
from gesture_daemon.ardrone.errors import CommandValueError, NavdataError
from gesture_daemon.errors import DroneDataError

# The Parrot-forum bootstrap capture (fw 1.7.11): header + checksum option only.
BOOTSTRAP = bytes.fromhex("88776655 100c804f 01000000 00000000 ffff0800 a6020000".replace(" ", ""))

# Option sizes (including the 4-byte option header) of a captured fw 2.4.x full-mode packet.
FULL_SIZES = {
    0: 148, 1: 8, 2: 52, 3: 46, 4: 16, 5: 12, 6: 88, 7: 16, 8: 24, 9: 76, 10: 56, 11: 16, 12: 44, 13: 92,
    14: 108, 15: 364, 16: 328, 17: 8, 18: 40, 19: 65, 20: 12, 21: 18, 22: 75, 23: 56, 24: 72, 25: 32,
    26: 8, 27: 216, 28: 24, 29: 40,
}  # fmt: skip


def hand_packet(state: int, seq: int, options: list[tuple[int, bytes]], magic: int = 0x55667788) -> bytes:
    """Build a packet by hand from the SDK layout, independent of encode_navdata."""
    body = struct.pack("<IIII", magic, state, seq, 1)
    for tag, payload in options:
        body += struct.pack("<HH", tag, 4 + len(payload)) + payload
    cks = sum(body) & 0xFFFFFFFF
    return body + struct.pack("<HHI", 0xFFFF, 8, cks)


def hand_demo(major: int, minor: int, bat: int, theta: float, phi: float, psi: float, alt: int) -> bytes:
    head = struct.pack("<IIfffifff", (major << 16) | minor, bat, theta, phi, psi, alt, 10.0, -20.0, 30.0)
    return head + bytes(144 - len(head))


def full_packet(seq: int = 7) -> bytes:
    opts: list[tuple[int, bytes]] = []
    for tag, size in FULL_SIZES.items():
        if tag == 0:
            opts.append((0, hand_demo(4, 0, 73, 1500.0, -2500.0, 179000.0, 812)))
        elif tag == 1:
            opts.append((1, struct.pack("<I", (5 << 21) | 250000)))
        elif tag == 10:
            alt = struct.pack("<ifiiff3fI2fI", 805, -1.5, 800, 812, 0.1, 0.2, 1.0, 2.0, 3.0, 4, 5.0, 6.0, 7)
            opts.append((10, alt))
        elif tag == 26:
            opts.append((26, struct.pack("<I", 42)))
        else:
            opts.append((tag, bytes((tag + i) % 256 for i in range(size - 4))))
    return hand_packet(0x0F800001, seq, opts)


def test_forum_bootstrap_packet_decodes() -> None:
    pkt = nd.decode_navdata(BOOTSTRAP)
    assert pkt.magic == nd.NAVDATA_MAGIC
    assert pkt.state == 0x4F800C10
    assert pkt.sequence == 1
    assert pkt.vision_flag == 0
    assert pkt.checksum_ok
    assert pkt.options == ()
    assert pkt.demo is None
    assert pkt.flag(nd.StateFlag.NAVDATA_BOOTSTRAP) and pkt.bootstrap
    assert pkt.flag(nd.StateFlag.NAVDATA_DEMO)
    assert pkt.flag(nd.StateFlag.COM_WATCHDOG)
    assert not pkt.flag(nd.StateFlag.COMMAND_ACK)
    set_bits = [b for b in range(32) if pkt.state_dict()[nd.STATE_FLAG_NAMES[b]]]
    assert set_bits == [4, 10, 11, 23, 24, 25, 26, 27, 30]


def test_stale_ack_variant_of_forum_packet() -> None:
    pkt = nd.decode_navdata(hand_packet(0x4F800C50, 1, []))
    assert pkt.checksum_ok and pkt.bootstrap
    assert pkt.flag(nd.StateFlag.COMMAND_ACK)


def test_state_flag_names_exactly() -> None:
    assert nd.STATE_FLAG_NAMES == (
        "flying", "video_enabled", "vision_enabled", "control_algorithm", "altitude_control_algorithm",
        "user_feedback_start", "command_ack", "camera_ready", "travelling_enabled", "usb_ready",
        "navdata_demo", "navdata_bootstrap", "motors_problem", "com_lost", "software_fault", "vbat_low",
        "user_emergency_landing", "timer_elapsed", "magneto_needs_calib", "angles_out_of_range", "wind",
        "ultrasound_deaf", "cutout", "pic_version_ok", "atcodec_thread_on", "navdata_thread_on",
        "video_thread_on", "acq_thread_on", "ctrl_watchdog", "adc_watchdog", "com_watchdog", "emergency",
    )  # fmt: skip
    assert nd.StateFlag.COMMAND_ACK == 1 << 6
    assert nd.StateFlag.NAVDATA_DEMO == 1 << 10
    assert nd.StateFlag.NAVDATA_BOOTSTRAP == 1 << 11
    assert nd.StateFlag.COM_LOST == 1 << 13
    assert nd.StateFlag.VBAT_LOW == 1 << 15
    assert nd.StateFlag.COM_WATCHDOG == 1 << 30
    assert nd.StateFlag.EMERGENCY == 1 << 31


def test_state_dict_each_bit_alone() -> None:
    for bit in range(32):
        pkt = nd.decode_navdata(hand_packet(1 << bit, 1, []))
        d = pkt.state_dict()
        assert len(d) == 32
        assert [k for k, v in d.items() if v] == [nd.STATE_FLAG_NAMES[bit]]


def test_alternate_magic_accepted_and_other_magic_refused() -> None:
    pkt = nd.decode_navdata(hand_packet(0, 3, [], magic=0x55667789))
    assert pkt.magic == nd.NAVDATA_MAGIC_ALT and pkt.checksum_ok
    with pytest.raises(NavdataError, match="magic"):
        nd.decode_navdata(hand_packet(0, 3, [], magic=0x55667790))


def test_demo_packet_decodes_fields() -> None:
    pkt = nd.decode_navdata(
        hand_packet(1 << 10, 9, [(0, hand_demo(3, 4, 88, -1000.0, 2000.0, -90000.0, 1234))])
    )
    assert pkt.checksum_ok
    demo = pkt.demo
    assert demo is not None
    assert (demo.ctrl_state, demo.ctrl_minor) == (3, 4)
    assert demo.control_state is nd.ControlState.FLYING
    assert demo.minor_state_name == "FLYING_COMBINED_YAW"
    assert demo.battery_pct == 88
    assert (demo.theta_mdeg, demo.phi_mdeg, demo.psi_mdeg) == (-1000.0, 2000.0, -90000.0)
    assert demo.altitude_mm == 1234
    assert (demo.vx_mm_s, demo.vy_mm_s, demo.vz_mm_s) == (10.0, -20.0, 30.0)
    assert pkt.options[0].tag == 0 and pkt.options[0].size == 148 and len(pkt.options[0].payload) == 144


def test_full_mode_packet_with_gps_and_unknown_tags() -> None:
    data = full_packet()
    assert len(data) >= 2120 + 24 + 40
    pkt = nd.decode_navdata(data)
    assert pkt.checksum_ok
    assert [o.tag for o in pkt.options] == list(range(30))
    assert pkt.option(27) is not None and pkt.option(27).size == 216  # type: ignore[union-attr]
    assert len(pkt.option(29).payload) == 36  # type: ignore[union-attr]
    assert pkt.demo is not None and pkt.demo.battery_pct == 73 and pkt.demo.altitude_mm == 812
    assert pkt.demo.control_state is nd.ControlState.HOVERING
    assert pkt.time_s == pytest.approx(5.25)
    assert (
        pkt.altitude is not None
        and pkt.altitude.altitude_raw == 812
        and pkt.altitude.obs_x == (1.0, 2.0, 3.0)
    )
    assert pkt.wifi == nd.Wifi(42)
    assert pkt.raw_measures is not None and pkt.phys_measures is not None
    # payloads are the raw bytes as sent
    assert pkt.option(15).payload == bytes((15 + i) % 256 for i in range(360))  # type: ignore[union-attr]


def test_grown_option_is_skipped_by_its_size_field() -> None:
    grown_demo = hand_demo(2, 0, 50, 0.0, 0.0, 0.0, 0) + b"\xaa" * 20  # 20 new trailing bytes
    pkt = nd.decode_navdata(hand_packet(0, 1, [(0, grown_demo), (26, struct.pack("<I", 9)), (400, b"xyz")]))
    assert pkt.demo is not None and pkt.demo.control_state is nd.ControlState.LANDED
    assert pkt.wifi == nd.Wifi(9)
    assert pkt.options[2] == nd.NavdataOption(400, 7, b"xyz")


def test_packets_beyond_4kib() -> None:
    opts = [(t, bytes(1000)) for t in (28, 29, 30, 31, 32)]
    data = hand_packet(0, 1, [*opts, (1, struct.pack("<I", 1 << 21))])
    assert len(data) > 5000
    pkt = nd.decode_navdata(data)
    assert pkt.checksum_ok and pkt.time_s == 1.0 and len(pkt.options) == 6


def test_bad_checksum_reported_not_trusted() -> None:
    data = bytearray(hand_packet(1 << 10, 5, [(0, hand_demo(4, 0, 60, 0, 0, 0, 500))]))
    data[30] ^= 0x01  # flip a bit inside the demo payload
    pkt = nd.decode_navdata(bytes(data))
    assert not pkt.checksum_ok
    assert pkt.demo is None  # not trusted
    assert len(pkt.options) == 1  # but still reported
    data2 = bytearray(BOOTSTRAP)
    data2[-1] ^= 0x80
    assert not nd.decode_navdata(bytes(data2)).checksum_ok


@pytest.mark.parametrize(
    ("data", "match"),
    [
        (b"", "shorter"),
        (BOOTSTRAP[:15], "shorter"),
        (BOOTSTRAP[:16], "without a checksum"),
        (BOOTSTRAP[:18], "without a checksum"),
        (BOOTSTRAP[:-1], "overruns"),
        (BOOTSTRAP[:16] + struct.pack("<HH", 5, 2) + bytes(8), "size 2"),
        (BOOTSTRAP[:16] + struct.pack("<HHI", 0xFFFF, 12, 0) + bytes(4), "not 8"),
        (BOOTSTRAP[:16] + struct.pack("<HH", 3, 500) + bytes(20), "overruns"),
    ],
)
def test_broken_structure_raises_navdata_error(data: bytes, match: str) -> None:
    with pytest.raises(NavdataError, match=match):
        nd.decode_navdata(data)
    assert issubclass(NavdataError, DroneDataError)


def test_truncated_known_option_with_good_checksum_raises() -> None:
    with pytest.raises(NavdataError, match="demo"):
        nd.decode_navdata(hand_packet(0, 1, [(0, bytes(20))]))


def test_trailing_bytes_after_checksum_ignored() -> None:
    assert nd.decode_navdata(BOOTSTRAP + b"\x00\x01").checksum_ok


def test_time_option_bits() -> None:
    raw = (1234 << 21) | 999999
    pkt = nd.decode_navdata(hand_packet(0, 1, [(1, struct.pack("<I", raw))]))
    assert pkt.time_s == pytest.approx(1234.999999)
    assert nd.encode_time(1234.999999) == struct.pack("<I", raw)
    assert nd.encode_time(0.0) == bytes(4)
    assert struct.unpack("<I", nd.encode_time(2048.5))[0] == 500000  # seconds wrap at 11 bits
    with pytest.raises(CommandValueError):
        nd.encode_time(float("nan"))


def test_encode_navdata_matches_hand_built_bytes() -> None:
    demo = nd.Demo(4, 0, 73, 1500.0, -2500.0, 179000.0, 812, 10.0, -20.0, 30.0)
    ours = nd.encode_navdata(0x0F800001, 7, 1, [(0, nd.encode_demo(demo))])
    hand = bytearray(hand_packet(0x0F800001, 7, [(0, hand_demo(4, 0, 73, 1500.0, -2500.0, 179000.0, 812))]))
    # our demo encoder writes detection_camera_type = 3 (NONE) at option offset 96; put it in the hand copy
    struct.pack_into("<I", hand, 16 + 96, 3)
    struct.pack_into("<I", hand, len(hand) - 4, sum(hand[:-8]) & 0xFFFFFFFF)
    assert ours == bytes(hand)
    assert nd.encode_navdata(0x4F800C10, 1, 0, []) == BOOTSTRAP


def test_round_trip_every_encoder() -> None:
    demo = nd.Demo(6, 1, 99, 0.5, -0.25, 12.0, -40, 1.0, 2.0, -3.0)
    raw = nd.RawMeasures((1, 2, 3), (-1, -2, -3), (4, -5), 12000, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, -11, -12)
    phys = nd.PhysMeasures(25.5, 300, (1.0, -2.0, 1000.0), (0.5, 0.25, -0.125), 3300, 1200, 1100)
    alt = nd.Altitude(1000, -2.5, 900, 1010, 0.5, 1.5, (1.0, 2.0, 3.0), 7, (0.25, -0.25), 3)
    data = nd.encode_navdata(
        1 << 6,
        77,
        0,
        [
            (nd.Tag.DEMO, nd.encode_demo(demo)),
            (nd.Tag.TIME, nd.encode_time(3.125)),
            (nd.Tag.RAW_MEASURES, nd.encode_raw_measures(raw)),
            (nd.Tag.PHYS_MEASURES, nd.encode_phys_measures(phys)),
            (nd.Tag.ALTITUDE, nd.encode_altitude(alt)),
            (nd.Tag.WIFI, nd.encode_wifi(nd.Wifi(123))),
        ],
        magic=nd.NAVDATA_MAGIC_ALT,
    )
    pkt = nd.decode_navdata(data)
    assert pkt.checksum_ok and pkt.sequence == 77 and pkt.flag(nd.StateFlag.COMMAND_ACK)
    assert pkt.demo == demo
    assert pkt.time_s == 3.125
    assert pkt.raw_measures == raw
    assert pkt.phys_measures == phys
    assert pkt.altitude == alt
    assert pkt.wifi == nd.Wifi(123)
    assert [o.size for o in pkt.options] == [148, 8, 52, 46, 56, 8]


def test_encoders_refuse_out_of_range() -> None:
    with pytest.raises(CommandValueError):
        nd.encode_demo(nd.Demo(70000, 0, 1, 0, 0, 0, 0, 0, 0, 0))
    with pytest.raises(CommandValueError):
        nd.encode_wifi(nd.Wifi(-1))
    with pytest.raises(CommandValueError):
        nd.encode_navdata(0, 1, 0, [(0xFFFF, b"")])
    with pytest.raises(CommandValueError):
        nd.encode_navdata(0, 1, 0, [(1, bytes(70000))])


def test_control_state_tables() -> None:
    assert [s.name for s in nd.ControlState] == [
        "DEFAULT", "INIT", "LANDED", "FLYING", "HOVERING", "TEST",
        "TRANS_TAKEOFF", "TRANS_GOTOFIX", "TRANS_LANDING", "TRANS_LOOPING",
    ]  # fmt: skip
    assert nd.minor_state_name(4, 8) == "HOVERING_LOST_COM"
    assert nd.minor_state_name(4, 13) == "HOVERING_DEMO"
    assert nd.minor_state_name(8, 2) == "LANDING_OPEN_LOOP_FAST"
    assert nd.minor_state_name(6, 1) == "TAKEOFF_AUTO"
    assert nd.minor_state_name(7, 2) == "GOTOFIX_YAW"
    assert nd.minor_state_name(9, 0) == "LOOPING_IMPULSION"
    assert nd.minor_state_name(3, 6) == "FLYING_NO_VISION"
    assert nd.minor_state_name(2, 0) is None  # LANDED has no minor list
    assert nd.minor_state_name(4, 14) is None
    assert nd.minor_state_name(55, 0) is None
    d = nd.Demo(55, 0, 0, 0, 0, 0, 0, 0, 0, 0)
    assert d.control_state is None and d.control_state_name == "UNKNOWN_55"


# ---------------------------------------------------------------------------------- stream


def test_stream_walks_packets_back_to_back_and_resyncs() -> None:
    a = hand_packet(0, 1, [(26, struct.pack("<I", 1))])
    b = full_packet(2)
    c = hand_packet(0, 3, [], magic=0x55667789)
    broken = hand_packet(0, 99, [(26, struct.pack("<I", 1))])[:-10]  # cut inside its last option
    blob = b"junk" + a + b + broken + c + bytes(3)
    items = list(nd.iter_navdata_stream(blob))
    kinds = [type(i).__name__ for i in items]
    assert kinds == ["NavdataError", "Navdata", "Navdata", "NavdataError", "Navdata", "NavdataError"]
    packets = [i for i in items if isinstance(i, nd.Navdata)]
    assert [p.sequence for p in packets] == [1, 2, 3]
    assert all(p.checksum_ok for p in packets)
    assert "4 garbage bytes" in str(items[0])


def test_stream_yields_bad_checksum_packets_flagged() -> None:
    a = bytearray(hand_packet(0, 1, [(26, struct.pack("<I", 1))]))
    a[22] ^= 0xFF
    items = list(nd.iter_navdata_stream(bytes(a) + BOOTSTRAP))
    assert [isinstance(i, nd.Navdata) and i.checksum_ok for i in items] == [False, True]


def test_stream_empty_and_all_garbage() -> None:
    assert list(nd.iter_navdata_stream(b"")) == []
    items = list(nd.iter_navdata_stream(b"\x00" * 100))
    assert len(items) == 1 and isinstance(items[0], NavdataError)


# ---------------------------------------------------------------------------------- sequence


def test_sequence_drops_old_and_duplicates() -> None:
    s = nd.NavdataSequence()
    assert [s.accept(n, False) for n in (1, 2, 2, 5, 3, 6)] == [True, True, False, True, False, True]
    assert (s.accepted, s.dropped) == (4, 2)


def test_sequence_reset_on_com_watchdog_and_explicit() -> None:
    s = nd.NavdataSequence()
    assert s.accept(100, False)
    assert not s.accept(1, False)
    assert s.accept(1, True)  # com watchdog: the drone restarted its numbering
    assert s.accept(2, False)
    assert not s.accept(2, False)
    s.reset()
    assert s.accept(1, False)
    assert s.resets == 2


def test_stream_resync_ignores_partial_magic_lookalikes() -> None:
    a = hand_packet(0, 1, [], magic=0x55667789)
    b = hand_packet(0, 2, [])
    blob = b"\x00\x77\x66\x55\x87\x77\x66\x55" + a + b"\x77\x66\x55" + b
    items = list(nd.iter_navdata_stream(blob))
    assert [i.sequence for i in items if isinstance(i, nd.Navdata)] == [1, 2]
    assert [str(i).split(" garbage")[0] for i in items if isinstance(i, NavdataError)] == ["8", "3"]


def test_stream_cut_packet_does_not_swallow_the_next() -> None:
    """A packet cut inside a big option whose size field then spans the next packet's checksum."""
    nxt = hand_packet(0, 2, [(26, struct.pack("<I", 5))])
    # option size chosen so the walk lands exactly on the next packet's checksum option
    cut = struct.pack("<IIII", 0x55667788, 0, 1, 0) + struct.pack("<HH", 15, 4 + len(nxt) - 8)
    blob = cut + nxt
    items = list(nd.iter_navdata_stream(blob))
    good = [i for i in items if isinstance(i, nd.Navdata) and i.checksum_ok]
    assert [p.sequence for p in good] == [2]
    assert good[0].wifi == nd.Wifi(5)
