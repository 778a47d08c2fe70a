"""Control inputs agree with the wire protocol's numbering, and log records reach structlog."""

from __future__ import annotations

import structlog

from gesture_daemon.ardrone.navdata import ControlState, StateFlag
from gesture_daemon.control import DroneStatus, FailsafeAction, LogEvent
from gesture_daemon.control.events import CTRL_STATE_NAMES


def test_control_state_numbers_match_the_protocol_module() -> None:
    assert {s.value: s.name.lower() for s in ControlState} == CTRL_STATE_NAMES


def test_status_bits_match_the_protocol_module() -> None:
    cases = {
        StateFlag.FLYING: "flying",
        StateFlag.MOTORS_PROBLEM: "motors_problem",
        StateFlag.COM_LOST: "com_lost",
        StateFlag.SOFTWARE_FAULT: "software_fault",
        StateFlag.VBAT_LOW: "vbat_low",
        StateFlag.CUTOUT: "cutout",
        StateFlag.EMERGENCY: "emergency",
    }
    names = set(cases.values())
    for flag, name in cases.items():
        st = DroneStatus.from_navdata(int(flag), ControlState.HOVERING, 50, 1000)
        assert getattr(st, name) is True
        assert not any(getattr(st, other) for other in names - {name})


def test_raw_and_major_ctrl_state_are_both_understood() -> None:
    raw = (ControlState.TRANS_LANDING << 16) | 2
    assert DroneStatus.from_navdata(1, raw).ctrl_state == ControlState.TRANS_LANDING
    assert DroneStatus.from_navdata(1, ControlState.TRANS_LANDING).ctrl_state == ControlState.TRANS_LANDING


def test_log_event_emits_through_structlog_with_its_level_and_fields() -> None:
    with structlog.testing.capture_logs() as logs:
        LogEvent("failsafe_triggered", 12.3456, "warning", {"rule": "ceiling"}).emit(structlog.get_logger())
    assert logs == [
        {"event": "failsafe_triggered", "log_level": "warning", "rule": "ceiling", "control_time_s": 12.346}
    ]


def test_failsafe_action_prints_its_label() -> None:
    assert str(FailsafeAction.DESCEND) == "descend" and f"{FailsafeAction.LAND}" == "land"
