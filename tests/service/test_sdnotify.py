"""sd_notify over real Unix datagram sockets: path and abstract, the watchdog pinger and its silence."""

from __future__ import annotations

import asyncio
import json
import os
import socket
import tempfile
import time
import uuid
from collections.abc import Awaitable, Callable, Iterator
from pathlib import Path

import pytest
import structlog
from hypothesis import given
from hypothesis import strategies as st

from gesture_daemon.sdnotify import Notifier, WatchdogPinger, notify_address, watchdog_interval_s


class Receiver:
    """A bound AF_UNIX datagram socket standing in for systemd's notify socket."""

    def __init__(self, address: str) -> None:
        self.address = address  # the NOTIFY_SOCKET value
        self.sock = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
        bind_to = "\0" + address[1:] if address.startswith("@") else address
        self.sock.bind(bind_to)
        self.sock.setblocking(False)

    def drain(self) -> list[str]:
        out = []
        while True:
            try:
                out.append(self.sock.recv(4096).decode())
            except BlockingIOError:
                return out

    def recv(self, timeout_s: float = 5.0) -> str:
        self.sock.settimeout(timeout_s)
        try:
            return self.sock.recv(4096).decode()
        finally:
            self.sock.setblocking(False)


@pytest.fixture
def path_receiver(tmp_path: Path) -> Iterator[Receiver]:
    folder = tmp_path if len(str(tmp_path)) < 90 else Path(tempfile.mkdtemp(prefix="sdn"))
    r = Receiver(str(folder / "notify.sock"))
    yield r
    r.sock.close()


@pytest.fixture
def abstract_receiver() -> Iterator[Receiver]:
    r = Receiver(f"@gesture-daemon-test/{uuid.uuid4().hex}")
    yield r
    r.sock.close()


async def wait_until(cond: Callable[[], bool], timeout_s: float = 10.0) -> None:
    """Poll ``cond`` on the event loop; a generous deadline only guards against a hang."""
    deadline = time.monotonic() + timeout_s
    while not cond():
        assert time.monotonic() < deadline, "condition never became true"
        await asyncio.sleep(0.005)


# --- addresses and the watchdog period ------------------------------------------------------------


def test_notify_address_forms() -> None:
    assert notify_address("/run/systemd/notify") == "/run/systemd/notify"
    assert notify_address("@abc") == b"\0abc"
    assert notify_address(None) is None
    assert notify_address("") is None
    assert notify_address("@") is None
    assert notify_address("relative/path") is None
    assert notify_address("vsock:2:1234") is None


def test_watchdog_interval_is_half_of_usec_and_respects_pid() -> None:
    assert watchdog_interval_s({"WATCHDOG_USEC": "10000000"}) == 5.0
    assert watchdog_interval_s({"WATCHDOG_USEC": "10000000", "WATCHDOG_PID": "42"}, pid=42) == 5.0
    assert watchdog_interval_s({"WATCHDOG_USEC": "10000000", "WATCHDOG_PID": "41"}, pid=42) is None
    assert watchdog_interval_s({"WATCHDOG_USEC": "10000000", "WATCHDOG_PID": str(os.getpid())}) == 5.0
    assert watchdog_interval_s({"WATCHDOG_USEC": "10000000", "WATCHDOG_PID": "1"}) is None
    assert watchdog_interval_s({}) is None
    assert watchdog_interval_s({"WATCHDOG_USEC": "0"}) is None
    assert watchdog_interval_s({"WATCHDOG_USEC": "-5"}) is None
    assert watchdog_interval_s({"WATCHDOG_USEC": "ten"}) is None
    assert watchdog_interval_s({"WATCHDOG_USEC": "10000000", "WATCHDOG_PID": "x"}) is None


def test_watchdog_interval_reads_the_environment(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("WATCHDOG_USEC", "3000000")
    monkeypatch.delenv("WATCHDOG_PID", raising=False)
    assert watchdog_interval_s() == 1.5


# --- the notifier ---------------------------------------------------------------------------------


def test_ready_status_stopping_over_a_path_socket(path_receiver: Receiver) -> None:
    n = Notifier(path_receiver.address)
    assert n.enabled
    assert n.ready()
    assert path_receiver.recv() == "READY=1"
    assert n.ready("flying: idle")
    assert path_receiver.recv() == "READY=1\nSTATUS=flying: idle"
    assert n.status("battery 81 %")
    assert path_receiver.recv() == "STATUS=battery 81 %"
    assert n.watchdog()
    assert path_receiver.recv() == "WATCHDOG=1"
    assert n.stopping()
    assert path_receiver.recv() == "STOPPING=1"
    assert n.stopping("landing")
    assert path_receiver.recv() == "STOPPING=1\nSTATUS=landing"
    assert n.extend_timeout(2.5)
    assert path_receiver.recv() == "EXTEND_TIMEOUT_USEC=2500000"
    assert n.sent == 7 and n.failures == 0
    n.close()


def test_abstract_socket_from_the_environment(
    abstract_receiver: Receiver, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("NOTIFY_SOCKET", abstract_receiver.address)
    n = Notifier()
    assert n.enabled
    assert n.ready("up")
    assert abstract_receiver.recv() == "READY=1\nSTATUS=up"
    assert n.stopping()
    assert abstract_receiver.recv() == "STOPPING=1"


def test_reloading_carries_the_monotonic_clock(abstract_receiver: Receiver) -> None:
    n = Notifier(abstract_receiver.address)
    before = time.clock_gettime_ns(time.CLOCK_MONOTONIC) // 1000
    assert n.reloading()
    after = time.clock_gettime_ns(time.CLOCK_MONOTONIC) // 1000
    first, second = abstract_receiver.recv().split("\n")
    assert first == "RELOADING=1"
    key, _, value = second.partition("=")
    assert key == "MONOTONIC_USEC"
    assert before <= int(value) <= after
    assert n.reloading(monotonic_usec=123)
    assert abstract_receiver.recv() == "RELOADING=1\nMONOTONIC_USEC=123"


def test_status_is_one_line(path_receiver: Receiver) -> None:
    n = Notifier(path_receiver.address)
    n.status("two\nlines\r\nREADY=1")
    assert path_receiver.recv() == "STATUS=two lines READY=1"


@given(st.text(max_size=200))
def test_any_status_text_makes_exactly_one_status_field(text: str) -> None:
    with tempfile.TemporaryDirectory(prefix="sdn") as d:
        r = Receiver(os.path.join(d, "n.sock"))
        try:
            assert Notifier(r.address).status(text)
            got = r.recv()
            assert got.startswith("STATUS=")
            assert "\n" not in got and "\r" not in got
        finally:
            r.sock.close()


def test_noop_when_notify_socket_is_unset(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("NOTIFY_SOCKET", raising=False)
    n = Notifier()
    assert not n.enabled
    assert not n.ready()
    assert not n.status("x")
    assert not n.watchdog()
    assert not n.stopping()
    assert not n.reloading()
    assert n.sent == 0 and n.failures == 0
    assert not Notifier("").enabled


def test_unsupported_address_is_logged_and_disabled() -> None:
    with structlog.testing.capture_logs() as logs:
        n = Notifier("relative.sock")
    assert not n.enabled
    assert not n.ready()
    assert [e["event"] for e in logs] == ["sdnotify_unsupported_address"]


def test_missing_socket_is_logged_once_and_recovers(tmp_path: Path) -> None:
    folder = tmp_path if len(str(tmp_path)) < 90 else Path(tempfile.mkdtemp(prefix="sdn"))
    address = str(folder / "gone.sock")
    with structlog.testing.capture_logs() as logs:
        n = Notifier(address)
        assert not n.ready()
        assert not n.watchdog()
        assert not n.watchdog()
        assert n.failures == 3
        failed = [e for e in logs if e["event"] == "sdnotify_send_failed"]
        assert len(failed) == 1
        assert failed[0]["log_level"] == "warning"
        assert failed[0]["message"] == "READY=1"
        r = Receiver(address)  # systemd came back
        try:
            assert n.watchdog()
            assert r.recv() == "WATCHDOG=1"
        finally:
            r.sock.close()
    assert [e["event"] for e in logs] == ["sdnotify_send_failed", "sdnotify_send_recovered"]


def test_socket_that_disappears_never_raises(path_receiver: Receiver) -> None:
    n = Notifier(path_receiver.address)
    assert n.watchdog()
    path_receiver.sock.close()
    os.unlink(path_receiver.address)
    for _ in range(5):
        assert not n.watchdog()
    assert n.sent == 1 and n.failures == 5


# --- the watchdog pinger --------------------------------------------------------------------------


class _Stop(Exception):
    pass


def scripted_sleep(steps: int, delays: list[float]) -> Callable[[float], Awaitable[None]]:
    """A sleep that records each delay and stops the loop after ``steps`` beats."""

    async def sleep(delay: float) -> None:
        delays.append(delay)
        if len(delays) >= steps:
            raise _Stop

    return sleep


async def test_pinger_pings_only_while_healthy(path_receiver: Receiver) -> None:
    health = iter([True, True, False, False, False, True, True])
    delays: list[float] = []
    pinger = WatchdogPinger(
        Notifier(path_receiver.address),
        lambda: next(health),
        interval_s=2.5,
        sleep=scripted_sleep(7, delays),
    )
    with structlog.testing.capture_logs() as logs, pytest.raises(_Stop):
        await pinger.run()
    assert path_receiver.drain() == ["WATCHDOG=1"] * 4
    assert delays == [2.5] * 7
    assert pinger.pings == 4 and pinger.withheld == 3
    events = [e["event"] for e in logs]
    assert events == [
        "watchdog_started",
        "watchdog_withheld",
        "watchdog_withheld",
        "watchdog_withheld",
        "watchdog_resumed",
    ]
    assert logs[1]["log_level"] == "warning"


async def test_pinger_period_comes_from_watchdog_usec(
    abstract_receiver: Receiver, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("WATCHDOG_USEC", "40000")  # ping every 20 ms
    monkeypatch.setenv("WATCHDOG_PID", str(os.getpid()))
    pinger = WatchdogPinger(Notifier(abstract_receiver.address), lambda: True)
    assert pinger.interval_s == pytest.approx(0.02)
    arrivals: list[float] = []

    def collect() -> bool:
        for message in abstract_receiver.drain():
            assert message == "WATCHDOG=1"
            arrivals.append(time.monotonic())
        return len(arrivals) >= 4

    task = asyncio.create_task(pinger.run())
    try:
        await wait_until(collect)
    finally:
        task.cancel()
        with pytest.raises(asyncio.CancelledError):
            await task
    # Sleep never wakes early, so consecutive pings are at least (about) one interval apart; a
    # pinger that ignored the period would flood the socket.
    span = arrivals[3] - arrivals[0]
    assert span >= 3 * 0.02 * 0.5
    assert pinger.pings >= 4


async def test_wedged_daemon_gets_no_pings(path_receiver: Receiver) -> None:
    checks = 0

    def wedged() -> bool:
        nonlocal checks
        checks += 1
        return False

    pinger = WatchdogPinger(Notifier(path_receiver.address), wedged, interval_s=0.01)
    with structlog.testing.capture_logs() as logs:
        task = asyncio.create_task(pinger.run())
        try:
            await wait_until(lambda: checks >= 5)
        finally:
            task.cancel()
            with pytest.raises(asyncio.CancelledError):
                await task
    assert path_receiver.drain() == []
    assert pinger.pings == 0 and pinger.withheld >= 5
    assert sum(e["event"] == "watchdog_withheld" for e in logs) == pinger.withheld


async def test_a_health_check_that_raises_withholds(path_receiver: Receiver) -> None:
    def broken() -> bool:
        raise RuntimeError("boom")

    pinger = WatchdogPinger(Notifier(path_receiver.address), broken, interval_s=1.0)
    with structlog.testing.capture_logs() as logs:
        assert not pinger.beat()
    assert path_receiver.drain() == []
    assert logs[0]["event"] == "watchdog_withheld"
    assert logs[0]["error"] == "RuntimeError: boom"


async def test_pinger_survives_a_vanished_socket(path_receiver: Receiver) -> None:
    delays: list[float] = []
    pinger = WatchdogPinger(
        Notifier(path_receiver.address),
        lambda: True,
        interval_s=1.0,
        sleep=scripted_sleep(4, delays),
    )
    path_receiver.sock.close()
    os.unlink(path_receiver.address)
    with structlog.testing.capture_logs() as logs, pytest.raises(_Stop):
        await pinger.run()
    assert len(delays) == 4 and pinger.pings == 0
    assert [e["event"] for e in logs].count("sdnotify_send_failed") == 1


async def test_pinger_is_inactive_without_socket_or_period(
    path_receiver: Receiver, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.delenv("WATCHDOG_USEC", raising=False)
    calls: list[float] = []
    no_period = WatchdogPinger(Notifier(path_receiver.address), lambda: True, sleep=scripted_sleep(1, calls))
    assert not no_period.active
    await no_period.run()  # returns at once instead of looping
    no_socket = WatchdogPinger(Notifier(""), lambda: True, interval_s=1.0, sleep=scripted_sleep(1, calls))
    assert not no_socket.active
    await no_socket.run()
    assert calls == [] and path_receiver.drain() == []
    with pytest.raises(ValueError):
        WatchdogPinger(Notifier(""), lambda: True, interval_s=0.0)


def test_logs_follow_logging_set_up_after_the_notifier(tmp_path: Path) -> None:
    # The daemon may build its Notifier before configure_logging (and reconfigure on SIGHUP).
    from gesture_daemon.logs import configure_logging, flush_outputs

    folder = tmp_path if len(str(tmp_path)) < 90 else Path(tempfile.mkdtemp(prefix="sdn"))
    n = Notifier(str(folder / "absent.sock"))
    saved = structlog.get_config()
    try:
        with open(tmp_path / "log.jsonl", "w+", encoding="utf-8") as f:
            configure_logging(level="info", fmt="json", stream=f)
            assert not n.ready()
            assert flush_outputs()  # the line goes through the log's writer thread
            f.flush()
            f.seek(0)
            record = json.loads(f.read().splitlines()[-1])
    finally:
        structlog.configure(**saved)
    assert record["event"] == "sdnotify_send_failed"
    assert record["component"] == "sdnotify" and record["level"] == "warning"
