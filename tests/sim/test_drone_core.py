"""The simulated firmware (SimDrone) fed datagrams and ticks in virtual time: no sockets, no sleeping."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gesture_daemon.ardrone import at
from gesture_daemon.ardrone.navdata import StateFlag, Tag, decode_navdata
from gesture_daemon.sim.drone import COM_WATCHDOG_BIT_S, DEMO_PERIOD_S, FULL_PERIOD_S, SimDrone, SimEvents
from gesture_daemon.sim.flight_model import Phase

DT = 1 / 200


def make(now: float = 100.0) -> SimDrone:
    return SimDrone(SimEvents(), now=now)


def feed(d: SimDrone, text: str, now: float) -> None:
    d.handle_datagram(text.encode("latin-1"), now)


def tick(d: SimDrone, start: float, seconds: float) -> float:
    t = start
    for _ in range(round(seconds / DT)):
        t += DT
        d.step(DT, t, wind_m_s=(0.0, 0.0), motor_fault=False)
    return t


def fly_with(d: SimDrone, start: float, seconds: float, datagram: str) -> float:
    """Keep sending ``datagram`` (with rising sequence numbers filled in) at 30 Hz while ticking."""
    t = start
    seq = (d.link.last_seq or 0) + 1
    for _ in range(round(seconds * 30)):
        cmds = datagram.split("\r")
        text = ""
        for c in cmds:
            if c:
                text += c.replace("{seq}", str(seq)) + "\r"
                seq += 1
        feed(d, text, t)
        t = tick(d, t, 1 / 30)
    return t


def test_bare_512_ref_takes_off_like_node_ar_drone() -> None:
    d = make()
    # node-ar-drone's first tick: sequence from 0, REF without base bits, PCMD flag 0.
    feed(d, "AT*CTRL=0,5,0\rAT*REF=1,0\rAT*PCMD=2,0,0,0,0,0\r", 100.0)
    assert d.link.last_seq == 2
    t = fly_with(d, 100.0, 5.0, "AT*REF={seq},512\rAT*PCMD={seq},0,0,0,0,0\r")
    assert d.model.state.phase is Phase.HOVERING
    t = fly_with(d, t, 4.0, "AT*REF={seq},0\r")
    assert d.model.state.phase is Phase.LANDED


def test_sequence_rules() -> None:
    d = make()
    feed(d, f"AT*REF=10,{at.REF_BASE | at.REF_TAKEOFF_BIT}\r", 100.0)
    assert d.takeoff_bit
    feed(d, f"AT*REF=9,{at.REF_BASE}\r", 100.1)  # lower: ignored
    assert d.takeoff_bit and d.link.ignored_old_seq == 1
    feed(d, f"AT*REF=10,{at.REF_BASE}\r", 100.2)  # equal: accepted
    assert not d.takeoff_bit
    feed(d, f"AT*REF=1,{at.REF_BASE | at.REF_TAKEOFF_BIT}\r", 100.3)  # 1 resets
    assert d.takeoff_bit and d.link.last_seq == 1
    feed(d, f"AT*REF=50,{at.REF_BASE}\r", 100.4)
    feed(d, f"AT*REF=5,{at.REF_BASE | at.REF_TAKEOFF_BIT}\r", 101.0)  # still lower, within 2 s
    assert not d.takeoff_bit
    feed(d, f"AT*REF=5,{at.REF_BASE | at.REF_TAKEOFF_BIT}\r", 102.5)  # after > 2 s silence: any number
    assert d.takeoff_bit and d.link.last_seq == 5
    assert any(e["event"] == "sim_at_sequence_reset" for e in d.events.as_list())


def test_terminators_several_commands_and_malformed_ones() -> None:
    d = make()
    feed(d, "AT*COMWDG=1\nAT*REF=2,512\nAT*PCMD=3,1,0,0,0,0", 100.0)  # LF tolerated, last unterminated
    assert d.takeoff_bit and d.link.commands == 3
    feed(d, 'AT*REF=4,abc\rAT*CONFIG=5,"unterminated\rGARBAGE\rAT*REF=6,0\r', 100.1)
    assert not d.takeoff_bit
    assert d.link.malformed == 3
    assert len(d.events.named("sim_at_malformed")) == 3
    feed(d, "AT*REF=7," + "9" * 2000 + "\r", 100.2)  # over 1024 bytes: the whole datagram rejected
    assert d.link.last_seq == 6


@settings(max_examples=300, deadline=None)
@given(st.binary(max_size=1200))
def test_arbitrary_bytes_never_crash_the_firmware(data: bytes) -> None:
    d = make()
    d.handle_datagram(data, 100.0)
    d.handle_datagram(b"AT*" + data + b"\r", 100.01)
    d.step(DT, 100.02, wind_m_s=(0.0, 0.0), motor_fault=False)
    decode_navdata(d.navdata_packet(100.02))


def test_pcmd_progressive_flag_and_nan() -> None:
    d = make()
    feed(d, f"AT*PCMD=1,1,{at.float_to_int(-0.5)},{at.float_to_int(0.25)},0,{at.float_to_int(2.0)}\r", 100.0)
    assert (
        d.pcmd.progressive and d.pcmd.roll == -0.5 and d.pcmd.pitch == 0.25 and d.pcmd.yaw == 1.0
    )  # clamped
    feed(d, f"AT*PCMD=2,0,{at.float_to_int(-0.5)},0,0,0\r", 100.1)  # flag 0: hover, values ignored
    assert not d.pcmd.progressive and d.pcmd.roll == 0.0
    feed(d, f"AT*PCMD_MAG=3,1,0,{at.float_to_int(-0.3)},0,0,0,0\r", 100.2)
    assert d.pcmd.pitch == pytest.approx(-0.3)
    feed(d, "AT*PCMD=4,1,2143289344,0,0,0\r", 100.3)  # NaN roll: the real drone cuts its motors
    assert d.model.state.phase is Phase.EMERGENCY


def test_ftrim_refused_in_flight_and_calib_refused_on_the_ground() -> None:
    d = make()
    feed(d, "AT*FTRIM=1\rAT*CALIB=2,0\r", 100.0)
    assert d.events.named("sim_command_refused")[0]["name"] != "FTRIM"
    assert d.events.named("sim_command_refused")[0]["name"] == "CALIB"
    t = fly_with(d, 100.0, 5.0, "AT*REF={seq},512\r")
    feed(d, f"AT*FTRIM={d.link.last_seq + 1}\r", t)
    refused = [e["name"] for e in d.events.named("sim_command_refused")]
    assert refused == ["CALIB", "FTRIM"]


def test_config_ack_flow_and_scoped_keys() -> None:
    d = make()
    assert not d.ack
    feed(d, 'AT*CONFIG=1,"control:altitude_max","2000"\r', 100.0)
    assert d.ack and d.limits().altitude_max_m == 2.0
    assert d.state_bits(100.0) & StateFlag.COMMAND_ACK
    feed(d, "AT*CTRL=2,5,0\r", 100.1)
    assert not d.ack and not d.state_bits(100.1) & StateFlag.COMMAND_ACK
    # A session-scoped key without CONFIG_IDS right before it: acknowledged but not applied.
    feed(d, 'AT*CONFIG=3,"video:video_codec","131"\r', 100.2)
    assert d.ack and d.config.get("video:video_codec") == "129"
    assert d.events.named("sim_config_ignored")[-1]["reason"] == "needs_config_ids"
    feed(d, "AT*CTRL=4,5,0\r", 100.3)
    feed(
        d, 'AT*CONFIG_IDS=5,"4a1d0c3e","6a7e5f21","9c0b1d7a"\rAT*CONFIG=6,"video:video_codec","131"\r', 100.4
    )
    assert d.config.get("video:video_codec") == "131"
    assert d.config.ids == ("4a1d0c3e", "6a7e5f21", "9c0b1d7a")
    # CONFIG_IDS only covers the very next command.
    feed(d, 'AT*CONFIG_IDS=7,"4a1d0c3e","6a7e5f21","9c0b1d7a"\rAT*COMWDG=8\r', 100.5)
    feed(d, 'AT*CONFIG=9,"control:euler_angle_max","0.1"\r', 100.5)
    assert d.limits().euler_angle_max_rad == pytest.approx(0.2094, abs=1e-3)
    feed(
        d,
        'AT*CONFIG_IDS=10,"4a1d0c3e","6a7e5f21","9c0b1d7a"\rAT*CONFIG=11,"control:euler_angle_max","0.1"\r',
        100.6,
    )
    assert d.limits().euler_angle_max_rad == 0.1
    feed(d, 'AT*CONFIG=12,"control:altitude_max","lots"\r', 100.7)
    assert d.events.named("sim_config_ignored")[-1]["reason"] == "bad_value"


def test_ctrl_4_and_6_queue_the_dumps() -> None:
    d = make()
    feed(d, 'AT*CONFIG=1,"general:ardrone_name","sim one"\rAT*CTRL=2,4,0\rAT*CTRL=3,6,0\r', 100.0)
    dump, ids = list(d.control_outbox)
    assert dump.endswith(b"\x00") and ids.endswith(b"\x00")
    lines = dump[:-1].decode().splitlines()
    table = dict(line.split(" = ", 1) for line in lines)
    assert table["general:ardrone_name"] == "sim one"
    assert table["general:navdata_demo"] == "FALSE"
    assert table["video:video_codec"] == "129"
    assert b"[sessions]" in ids


def test_navdata_bootstrap_then_demo_then_full() -> None:
    d = make()
    raw = d.navdata_packet(100.0)
    assert len(raw) == 24  # header + checksum only
    n = decode_navdata(raw)
    assert n.sequence == 1 and n.checksum_ok and n.flag(StateFlag.NAVDATA_BOOTSTRAP) and n.demo is None
    assert n.flag(StateFlag.COM_WATCHDOG)  # no AT traffic yet
    assert d.navdata_period_s() == DEMO_PERIOD_S
    feed(d, 'AT*CONFIG=1,"general:navdata_demo","TRUE"\r', 100.0)
    n = decode_navdata(d.navdata_packet(100.01))
    assert n.sequence == 2 and not n.flag(StateFlag.NAVDATA_BOOTSTRAP) and n.flag(StateFlag.NAVDATA_DEMO)
    assert n.demo is not None and n.demo.ctrl_state == 2 and n.demo.battery_pct == 100
    assert {o.tag for o in n.options} == {Tag.DEMO, Tag.VISION_DETECT}  # navdata_options default 65537
    assert not n.flag(StateFlag.COM_WATCHDOG)
    feed(d, 'AT*CONFIG=2,"general:navdata_demo","FALSE"\r', 100.02)
    n = decode_navdata(d.navdata_packet(100.03))
    assert not n.flag(StateFlag.NAVDATA_DEMO) and d.navdata_period_s() == FULL_PERIOD_S
    assert n.time_s is not None and abs(n.time_s - 0.03) < 0.001
    assert n.raw_measures is not None and n.phys_measures is not None and n.altitude is not None
    assert n.wifi is not None


def test_watchdogs_bit_30_then_com_lost_then_restored() -> None:
    d = make()
    t = fly_with(d, 100.0, 5.0, "AT*REF={seq},512\r")
    assert d.model.state.phase is Phase.HOVERING
    feed(d, f"AT*PCMD={d.link.last_seq + 1},1,0,{at.float_to_int(-0.5)},0,0\r", t)
    last = t
    assert not d.state_bits(t) & StateFlag.COM_WATCHDOG
    t = tick(d, t, COM_WATCHDOG_BIT_S + 0.05)
    assert d.state_bits(t) & StateFlag.COM_WATCHDOG
    assert not d.state_bits(t) & StateFlag.COM_LOST and d.model.state.phase is Phase.FLYING
    t = tick(d, t, 2.0 - (t - last) + 0.05)
    assert d.state_bits(t) & StateFlag.COM_LOST
    assert d.model.state.phase is Phase.HOVERING
    assert d.control_state() == (4, 8)  # HOVERING_LOST_COM
    feed(d, f"AT*COMWDG={d.link.last_seq + 1}\r", t)
    assert not d.state_bits(t) & (StateFlag.COM_LOST | StateFlag.COM_WATCHDOG)
    assert [e["event"] for e in d.events.as_list() if e["event"].startswith("sim_com_")] == [
        "sim_com_lost",
        "sim_com_restored",
    ]


def test_emergency_toggle_with_ref_bit_8() -> None:
    d = make()
    t = fly_with(d, 100.0, 5.0, "AT*REF={seq},512\r")
    t = fly_with(d, t, 0.5, f"AT*REF={{seq}},{at.REF_BASE | at.REF_TAKEOFF_BIT | at.REF_EMERGENCY_BIT}\r")
    bits = d.state_bits(t)
    assert (
        bits & StateFlag.EMERGENCY and bits & StateFlag.USER_EMERGENCY_LANDING and not bits & StateFlag.FLYING
    )
    t = fly_with(d, t, 1.0, f"AT*REF={{seq}},{at.REF_BASE}\r")
    assert d.model.state.z_m == 0.0
    t = fly_with(d, t, 0.2, f"AT*REF={{seq}},{at.REF_BASE | at.REF_EMERGENCY_BIT}\r")
    assert not d.state_bits(t) & StateFlag.EMERGENCY and d.model.state.phase is Phase.LANDED


def test_reboot_resets_sequences_config_and_bootstrap() -> None:
    d = make()
    feed(d, 'AT*CONFIG=1,"general:navdata_demo","TRUE"\rAT*REF=2,512\r', 100.0)
    for _ in range(5):
        d.navdata_packet(100.0)
    d.reboot(101.0)
    n = decode_navdata(d.navdata_packet(101.0))
    assert n.sequence == 1 and n.flag(StateFlag.NAVDATA_BOOTSTRAP)
    assert d.config.get("general:navdata_demo") == "FALSE" and d.link.last_seq is None
    assert not d.takeoff_bit


def test_led_and_anim_are_recorded() -> None:
    d = make()
    feed(d, f"AT*LED=1,8,{at.float_to_int(4.0)},2\rAT*ANIM=2,3,1000\r", 100.0)
    assert d.led == (8, 4.0, 2) and d.anim == (3, 1000)
    names = [e["name"] for e in d.events.named("sim_command")]
    assert names == ["LED", "ANIM"]


def test_repeated_commands_are_counted_not_logged() -> None:
    d = make()
    fly_with(d, 100.0, 1.0, "AT*REF={seq},512\rAT*PCMD={seq},0,0,0,0,0\r")
    assert d.link.commands == 60
    assert len(d.events.named("sim_command")) == 2
