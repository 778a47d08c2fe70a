"""NavdataLink + CommandLoop against a fake drone over real loopback UDP sockets."""

from __future__ import annotations

import asyncio
import contextlib
import socket
import struct
from collections.abc import AsyncIterator, Callable

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gesture_daemon.ardrone.at import AtCommand
from gesture_daemon.ardrone.config_session import ConfigSession
from gesture_daemon.ardrone.navdata import Navdata, encode_navdata
from gesture_daemon.config import DroneConfig
from gesture_daemon.errors import UserInputError
from gesture_daemon.link.command_loop import CommandLoop
from gesture_daemon.link.navdata_link import DEMO_NAVDATA_OPTIONS, TRIGGER, NavdataLink
from tests.guard import GUARD_S

from .fakedrone import FakeDrone


class Harness:
    def __init__(self, drone: FakeDrone, link: NavdataLink, loop: CommandLoop) -> None:
        self.drone = drone
        self.link = link
        self.loop = loop
        self.received: list[Navdata] = []
        self.bootstrap_reasons: list[str] = []

    async def until(
        self, cond: Callable[[], bool], timeout: float = GUARD_S, what: Callable[[], object] | None = None
    ) -> None:
        end = asyncio.get_running_loop().time() + timeout
        while not cond():
            if asyncio.get_running_loop().time() > end:
                raise AssertionError(f"condition not reached in time: {what() if what else ''}")
            await asyncio.sleep(0.01)


@contextlib.asynccontextmanager
async def harness(drone: FakeDrone, **kw: object) -> AsyncIterator[Harness]:
    received: list[Navdata] = []
    reasons: list[str] = []
    params: dict[str, object] = {
        "on_navdata": lambda nav, now: received.append(nav),
        "on_bootstrap": reasons.append,
        "local_host": "127.0.0.1",
        "retrigger_s": 0.2,
        "config_session": ConfigSession(ack_timeout_s=0.2, max_attempts=5),
        "poll_interval_s": 0.02,
    }
    params.update(kw)
    link = NavdataLink("127.0.0.1", drone.navdata_port, **params)  # type: ignore[arg-type]

    def produce(now: float) -> list[AtCommand]:
        return link.pending_commands()

    loop = CommandLoop("127.0.0.1", drone.at_port, 50.0, produce)
    h = Harness(drone, link, loop)
    h.received = received
    h.bootstrap_reasons = reasons
    tasks = [asyncio.create_task(link.run()), asyncio.create_task(loop.run())]
    try:
        yield h
    finally:
        link.stop()
        loop.stop()
        await asyncio.wait_for(asyncio.gather(*tasks, return_exceptions=True), GUARD_S)


def _at_names(drone: FakeDrone) -> list[tuple[str, tuple[str, ...]]]:
    return [(c.name, c.args) for c in drone.at_log]


async def test_bootstrap_flow_from_trigger_to_demo_packets() -> None:
    async with FakeDrone() as drone, harness(drone) as h:
        await h.until(lambda: h.link.bootstrapped and any(n.demo is not None for n in h.received))
        at_log = _at_names(drone)
    assert drone.triggers[0][0] == TRIGGER
    assert h.bootstrap_reasons == ["first"]
    # CONFIG navdata_demo -> (drone ACKs) -> CTRL 5,0 -> (cleared) -> CONFIG navdata_options -> CTRL 5,0
    assert at_log[:4] == [
        ("CONFIG", ("general:navdata_demo", "TRUE")),
        ("CTRL", ("5", "0")),
        ("CONFIG", ("general:navdata_options", str(DEMO_NAVDATA_OPTIONS))),
        ("CTRL", ("5", "0")),
    ]
    assert not drone.model.ack
    # AT commands came through the command loop's one sequence counter: strictly increasing from 1
    seqs = [c.seq for c in drone.at_log]
    assert seqs == list(range(1, len(seqs) + 1))
    assert h.link.link_up and h.link.last_rx_s is not None
    demo = next(n.demo for n in h.received if n.demo is not None)
    assert demo.battery_pct == 87
    assert h.received[0].bootstrap  # bootstrap packets are delivered too
    assert h.link.stats()["bootstraps"] == 1


async def test_stale_ack_is_cleared_before_the_first_config() -> None:
    async with FakeDrone() as drone:
        drone.model.ack = True  # left over from a previous client
        async with harness(drone) as h:
            await h.until(lambda: h.link.bootstrapped)
            at_log = _at_names(drone)
    assert at_log[0] == ("CTRL", ("5", "0"))
    assert at_log[1] == ("CONFIG", ("general:navdata_demo", "TRUE"))


async def test_full_navdata_mode_sends_false_and_no_options() -> None:
    async with FakeDrone() as drone, harness(drone, demo=False) as h:
        await h.until(lambda: h.link.bootstrapped)
        at_log = _at_names(drone)
    configs = [a for n, a in at_log if n == "CONFIG"]
    assert configs == [("general:navdata_demo", "FALSE")]


async def test_retrigger_after_silence_and_link_lost_then_up() -> None:
    async with FakeDrone() as drone, harness(drone) as h:
        await h.until(lambda: h.link.bootstrapped)
        triggers = len(drone.triggers)
        drone.talking = False
        await h.until(lambda: not h.link.link_up)
        await h.until(lambda: len(drone.triggers) >= triggers + 2)
        # the drone restarts its numbering (as after a reboot of the navdata thread)
        drone.sequence = 0
        n = len(h.received)
        drone.talking = True
        await h.until(lambda: h.link.link_up and len(h.received) > n + 3)
    assert h.received[-1].sequence < 20  # low numbers accepted: the filter was reset by the silence
    assert all(data == TRIGGER for data, _ in drone.triggers)


async def test_rebootstrap_when_the_drone_reboots() -> None:
    async with FakeDrone() as drone, harness(drone) as h:
        await h.until(lambda: h.link.bootstrapped)
        configs_before = len(drone.model.configs)
        drone.model.bootstrap = True  # battery swap: bootstrap bit back, demo mode gone
        drone.model.demo_mode = False
        await h.until(lambda: len(h.bootstrap_reasons) == 2)
        await h.until(lambda: h.link.bootstrapped and drone.model.demo_mode)
    assert h.bootstrap_reasons == ["first", "drone_rebooted"]
    assert drone.model.configs[configs_before][0] == "general:navdata_demo"
    assert h.link.bootstraps == 2


async def test_mode_mismatch_without_bootstrap_bit_reconfigures() -> None:
    async with FakeDrone() as drone:
        drone.model.bootstrap = False  # a previous client left it in full mode
        drone.model.demo_mode = False
        async with harness(drone) as h:
            await h.until(lambda: h.link.bootstrapped and drone.model.demo_mode)
    assert h.bootstrap_reasons == ["mode_mismatch"]


async def test_comwdg_sent_when_the_com_watchdog_bit_is_set() -> None:
    async with FakeDrone() as drone, harness(drone) as h:
        await h.until(lambda: h.link.bootstrapped)
        assert drone.model.comwdg_count == 0
        drone.sequence = 1000
        await h.until(lambda: h.received[-1].sequence > 1000)
        drone.model.com_watchdog = True
        drone.sequence = 5  # the drone restarted its numbering: the watchdog bit resets our filter
        await h.until(lambda: drone.model.comwdg_count >= 1)
        await h.until(lambda: 6 < h.received[-1].sequence < 1000)
    assert h.link.comwdg_queued >= 1
    assert any(n.sequence <= 7 for n in h.received)


async def test_foreign_and_bad_datagrams_are_dropped_and_counted() -> None:
    async with FakeDrone() as drone, harness(drone) as h:
        await h.until(lambda: h.link.bootstrapped)
        target = h.link.local_address
        assert target is not None
        good = drone.packet()
        # same host, other port; and another loopback address
        for host in ("127.0.0.1", "127.0.0.2"):
            with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
                s.bind((host, 0))
                s.sendto(good, target)
        bad_checksum = bytearray(drone.packet())
        bad_checksum[-1] ^= 0xFF
        drone.send_navdata(bytes(bad_checksum))
        drone.send_navdata(b"\x88\x77\x66\x55garbage")
        drone.send_navdata(b"\x00")
        old = encode_navdata(drone.state_word(), 1, 0, [])
        drone.send_navdata(old)
        await h.until(
            lambda: (
                h.link.foreign_dropped == 2
                and h.link.bad_checksum == 1
                and h.link.invalid == 2
                and h.link.out_of_order >= 1
            ),
            what=h.link.stats,
        )
        n = len(h.received)
        await h.until(lambda: len(h.received) > n + 2)  # still alive
    assert all(nav.checksum_ok for nav in h.received)
    assert all(nav.sequence != 1 or i == 0 for i, nav in enumerate(h.received))


async def test_callback_exception_ends_run() -> None:
    def boom(nav: Navdata, now: float) -> None:
        raise RuntimeError("daemon bug")

    async with FakeDrone() as drone:
        link = NavdataLink(
            "127.0.0.1", drone.navdata_port, on_navdata=boom, local_host="127.0.0.1", poll_interval_s=0.02
        )
        with pytest.raises(RuntimeError, match="daemon bug"):
            await asyncio.wait_for(link.run(), 5)


async def test_unresolvable_host_is_a_user_error() -> None:
    link = NavdataLink("no-such-drone.invalid", 5554)
    with pytest.raises(UserInputError, match="cannot resolve"):
        await link.start()


def test_from_config_takes_the_drone_section() -> None:
    cfg = DroneConfig(host="10.0.0.7", state_port=6000, navdata_demo=False, navdata_retrigger_s=0.3)
    link = NavdataLink.from_config(cfg)
    assert (link.host, link.port, link.demo, link.retrigger_s) == ("10.0.0.7", 6000, False, 0.3)
    assert link.config.max_attempts == cfg.config_retries + 1


@settings(max_examples=200, deadline=None)
@given(data=st.binary(max_size=600))
def test_arbitrary_datagrams_never_raise(data: bytes) -> None:
    link = NavdataLink("127.0.0.1", 5554)
    link.datagram_received(data, ("127.0.0.1", 5554))
    # a valid header with arbitrary options and a good checksum never raises either
    body = struct.pack("<IIII", 0x55667788, 1 << 11, 7, 0) + data
    packet = body + struct.pack("<HHI", 0xFFFF, 8, sum(body) & 0xFFFFFFFF)
    link.datagram_received(packet, ("127.0.0.1", 5554))
    assert link.received == 2
    assert link.accepted + link.invalid + link.bad_checksum + link.out_of_order == 2


async def test_bootstrap_retried_when_the_drone_never_acknowledges() -> None:
    async with FakeDrone() as drone:
        drone.ack_configs = False  # CONFIGs vanish: no ACK, bootstrap bit stays
        session = ConfigSession(ack_timeout_s=0.05, max_attempts=2)
        async with harness(drone, config_session=session, rebootstrap_hold_s=0.2) as h:
            await h.until(lambda: len(h.bootstrap_reasons) >= 3)
            assert not h.link.bootstrapped
            drone.ack_configs = True
            await h.until(lambda: h.link.bootstrapped)
    assert h.bootstrap_reasons[:3] == ["first", "retry", "retry"]
    assert any(f.reason == "no_ack" for f in session.failed)
    demo_configs = [c for c in drone.model.configs if c[0] == "general:navdata_demo"]
    assert len(demo_configs) >= 4  # each bootstrap retried its CONFIG, and more than once
