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
from tests.guard import PROCESS_GUARD_S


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


def _simulate(*args: str) -> subprocess.Popen[str]:
    """``gesture-daemon simulate ... --exit-at-end`` as a child process."""
    return subprocess.Popen(
        [sys.executable, "-m", "gesture_daemon.cli", "simulate", *args, "--exit-at-end"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


def _first_answer(proc: subprocess.Popen[str], sock: socket.socket, ask: bytes, port: int) -> bytes:
    """Send ``ask`` to ``port`` until an answer comes (the child may still be importing); fail if
    the child exits first, or after the process guard."""
    sock.settimeout(0.3)  # how often to ask again, not a limit
    deadline = time.monotonic() + PROCESS_GUARD_S  # a failure guard only
    while proc.poll() is None:
        assert time.monotonic() < deadline, "the simulator never answered"
        sock.sendto(ask, ("127.0.0.1", port))
        try:
            return sock.recv(65535)
        except (TimeoutError, ConnectionRefusedError):
            continue
    raise AssertionError(
        f"the simulator exited {proc.returncode} before answering: {proc.stderr and proc.stderr.read()}"
    )


def _events_at_exit(proc: subprocess.Popen[str]) -> list[str]:
    """Wait for the child's own exit at the scenario's end; its event names, in order."""
    out, err = proc.communicate(timeout=PROCESS_GUARD_S)  # a failure guard only
    assert proc.returncode == 0, err
    events = [json.loads(line)["event"] for line in out.splitlines() if line.startswith("{")]
    assert events[0] == "sim_started" and "sim_scenario_ended" in events
    assert events[-1] == "simulate_exited"
    return events


def _stop(proc: subprocess.Popen[str]) -> None:
    if proc.poll() is None:
        proc.kill()
        proc.wait()


def test_simulate_serves_navdata_and_exits_at_the_scenario_end(tmp_path: Path) -> None:
    sc = tmp_path / "short.yaml"
    sc.write_text("start_on: start\nend: 2.5\nsteps:\n  - {at: 0.5, gesture: palm, hold: 1}\n")
    nav_port = _free(socket.SOCK_DGRAM)
    ports = f"{_free(socket.SOCK_DGRAM)},{nav_port},{_free(socket.SOCK_STREAM)},{_free(socket.SOCK_STREAM)}"
    proc = _simulate("--scenario", str(sc), "--ports", ports)
    try:
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as sock:
            sock.bind(("127.0.0.1", 0))
            packet = _first_answer(proc, sock, b"\x01", nav_port)
        assert decode_navdata(packet).flag(StateFlag.NAVDATA_BOOTSTRAP)
        assert "sim_navdata_client" in _events_at_exit(proc)
    finally:
        _stop(proc)


def test_tello_ports_parse() -> None:
    assert TelloPorts.parse("0, 5,6") == TelloPorts(0, 5, 6)
    for bad in ("1,2", "a,b,c", "1,2,70000"):
        with pytest.raises(UserInputError, match="COMMAND,STATE,VIDEO"):
            TelloPorts.parse(bad)


def test_simulate_model_tello_answers_command_and_sends_state(tmp_path: Path) -> None:
    sc = tmp_path / "short.yaml"
    sc.write_text("start_on: connect\nend: 3.0\nsteps:\n  - {at: 0.2, gesture: palm, hold: 0.5}\n")
    command_port = _free(socket.SOCK_DGRAM)
    with (
        socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as cmd,
        socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as state,
    ):
        cmd.bind(("127.0.0.1", 0))
        state.bind(("127.0.0.1", 0))
        state.settimeout(PROCESS_GUARD_S)  # a failure guard only
        ports = f"{command_port},{state.getsockname()[1]},{_free(socket.SOCK_DGRAM)}"
        proc = _simulate("--model", "tello", "--scenario", str(sc), "--ports", ports)
        try:
            assert _first_answer(proc, cmd, b"command", command_port) == b"ok"
            assert parse_state(state.recv(4096)).bat == 100
            _events_at_exit(proc)
        finally:
            _stop(proc)
