"""``gesture-daemon simulate``: a real process on real ports, and its error paths."""

from __future__ import annotations

import json
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

from gesture_daemon.ardrone.navdata import StateFlag, decode_navdata
from gesture_daemon.cli import main
from gesture_daemon.errors import UserInputError
from gesture_daemon.sim.simulator import SimPorts
from gesture_daemon.sim.tello_server import TelloPorts
from gesture_daemon.tello.state import parse_state


def _free(kind: int) -> int:
    with socket.socket(socket.AF_INET, kind) as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def test_ports_parse() -> None:
    assert SimPorts.parse("1,2,3") == SimPorts(1, 2, 3, 5559)
    assert SimPorts.parse(" 0, 0,0,0 ") == SimPorts.free()
    for bad in ("1,2", "a,b,c", "1,2,3,70000", "1,2,3,4,5"):
        with pytest.raises(UserInputError):
            SimPorts.parse(bad)


def test_bad_arguments_exit_2_with_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["simulate", "--ports", "1,2"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--ports" in err[0]
    sc = tmp_path / "s.yaml"
    sc.write_text("steps:\n  - {at: 1, gesture: wave}\n")
    assert main(["simulate", "--scenario", str(sc), "--ports", "0,0,0,0"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "steps.0.gesture" in err[0]


def test_simulate_serves_navdata_and_exits_at_the_scenario_end(tmp_path: Path) -> None:
    sc = tmp_path / "short.yaml"
    sc.write_text("start_on: start\nend: 2.5\nsteps:\n  - {at: 0.5, gesture: palm, hold: 1}\n")
    nav_port = _free(socket.SOCK_DGRAM)
    ports = f"{_free(socket.SOCK_DGRAM)},{nav_port},{_free(socket.SOCK_STREAM)},{_free(socket.SOCK_STREAM)}"
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "gesture_daemon.cli",
            "simulate",
            "--scenario",
            str(sc),
            "--ports",
            ports,
            "--exit-at-end",
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        sock.bind(("127.0.0.1", 0))
        sock.settimeout(0.3)
        packet = None
        deadline = time.monotonic() + 10
        while packet is None and time.monotonic() < deadline:
            sock.sendto(b"\x01", ("127.0.0.1", nav_port))
            try:
                packet = sock.recv(65535)
            except TimeoutError:
                continue
        sock.close()
        assert packet is not None
        assert decode_navdata(packet).flag(StateFlag.NAVDATA_BOOTSTRAP)
        out, err = proc.communicate(timeout=15)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == 0, err
    events = [json.loads(line)["event"] for line in out.splitlines() if line.startswith("{")]
    assert events[0] == "sim_started"
    assert "sim_navdata_client" in events and "sim_scenario_ended" in events
    assert events[-1] == "simulate_exited"


def test_tello_ports_parse() -> None:
    assert TelloPorts.parse("0, 5,6") == TelloPorts(0, 5, 6)
    for bad in ("1,2", "a,b,c", "1,2,70000"):
        with pytest.raises(UserInputError, match="COMMAND,STATE,VIDEO"):
            TelloPorts.parse(bad)


def test_simulate_model_tello_answers_command_and_sends_state(tmp_path: Path) -> None:
    sc = tmp_path / "short.yaml"
    sc.write_text("start_on: connect\nend: 3.0\nsteps:\n  - {at: 0.2, gesture: palm, hold: 0.5}\n")
    cmd = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    state = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    cmd.bind(("127.0.0.1", 0))
    state.bind(("127.0.0.1", 0))
    cmd.settimeout(0.3)
    state.settimeout(5.0)
    command_port = _free(socket.SOCK_DGRAM)
    ports = f"{command_port},{state.getsockname()[1]},{_free(socket.SOCK_DGRAM)}"
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "gesture_daemon.cli",
            "simulate",
            "--model",
            "tello",
            "--scenario",
            str(sc),
            "--ports",
            ports,
            "--exit-at-end",
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        reply = None
        deadline = time.monotonic() + 60  # a loaded machine imports slowly
        while reply is None and time.monotonic() < deadline:
            cmd.sendto(b"command", ("127.0.0.1", command_port))
            try:
                reply = cmd.recv(64)
            except (TimeoutError, ConnectionRefusedError):
                continue
        assert reply == b"ok"
        assert parse_state(state.recv(4096)).bat == 100
        out, err = proc.communicate(timeout=15)
    finally:
        cmd.close()
        state.close()
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == 0, err
    events = [json.loads(line)["event"] for line in out.splitlines() if line.startswith("{")]
    assert events[0] == "sim_started" and "sim_scenario_ended" in events
    assert events[-1] == "simulate_exited"
