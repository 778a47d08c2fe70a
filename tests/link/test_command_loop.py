"""CommandLoop against a real UDP server on loopback: rate, content, sequence continuity, withholding."""

from __future__ import annotations

import asyncio
import math

import pytest

from gesture_daemon.ardrone.at import REF_BASE, REF_TAKEOFF_BIT, AtCommand, config, hover, parse_datagram, ref
from gesture_daemon.errors import UserInputError
from gesture_daemon.link.command_loop import CommandLoop
from tests.guard import GUARD_S

from .fakedrone import UdpCollector


async def _run_ticks(loop: CommandLoop, produce_ticks: list[float], n: int) -> None:
    async def waiter() -> None:
        while loop.ticks < n:
            await asyncio.sleep(0.005)
        loop.stop()

    await asyncio.wait_for(asyncio.gather(loop.run(), waiter()), GUARD_S)


async def test_sends_one_datagram_per_tick_with_continuous_sequence() -> None:
    async with UdpCollector() as server:
        stamps: list[float] = []

        def produce(now: float) -> list[AtCommand]:
            stamps.append(now)
            return [ref(takeoff=True), hover()]

        loop = CommandLoop("127.0.0.1", server.port, 100.0, produce)
        await _run_ticks(loop, stamps, 20)
        await server.settle()
    assert loop.ticks == 20
    assert len(server.datagrams) == 20
    seqs: list[int] = []
    for data in server.datagrams:
        cmds, errors = parse_datagram(data)
        assert errors == []
        assert [c.name for c in cmds] == ["REF", "PCMD"]
        assert cmds[0].int_arg(0) == REF_BASE | REF_TAKEOFF_BIT
        assert cmds[1].args == ("0", "0", "0", "0", "0")
        seqs.extend(c.seq for c in cmds)
    assert seqs == list(range(1, 41))
    # produce is called with monotonically increasing times
    assert stamps == sorted(stamps)


async def test_empty_produce_sends_nothing_and_keeps_ticking() -> None:
    async with UdpCollector() as server:
        flags: list[bool] = []

        def produce(now: float) -> list[AtCommand]:
            healthy = len(flags) % 2 == 0
            flags.append(healthy)
            return [ref(takeoff=False)] if healthy else []

        loop = CommandLoop("127.0.0.1", server.port, 100.0, produce)
        await _run_ticks(loop, [], 10)
        await server.settle()
    assert loop.ticks == 10
    assert len(server.datagrams) == flags.count(True) == 5
    seqs = [parse_datagram(d)[0][0].seq for d in server.datagrams]
    assert seqs == [1, 2, 3, 4, 5]


async def test_large_batches_split_into_datagrams_of_at_most_1024_bytes() -> None:
    async with UdpCollector() as server:
        sent = False

        def produce(now: float) -> list[AtCommand]:
            nonlocal sent
            if sent:
                return []
            sent = True
            return [config("general:ardrone_name", "x" * 60) for _ in range(40)]

        loop = CommandLoop("127.0.0.1", server.port, 100.0, produce)
        await _run_ticks(loop, [], 2)
        await server.settle()
    assert len(server.datagrams) > 1
    assert all(len(d) <= 1024 for d in server.datagrams)
    seqs = [c.seq for d in server.datagrams for c in parse_datagram(d)[0]]
    assert seqs == list(range(1, 41))


async def test_period_stats_are_near_nominal_and_bounded() -> None:
    async with UdpCollector() as server:
        loop = CommandLoop("127.0.0.1", server.port, 50.0, lambda now: [hover()], jitter_window=8)
        await _run_ticks(loop, [], 30)
    stats = loop.period_stats()
    assert stats.count == 8  # the ring is bounded
    assert stats.nominal_s == 0.02
    assert 0 < stats.p50_s <= stats.p99_s <= stats.max_s
    assert not math.isnan(stats.p50_s)


async def test_schedule_is_deadline_based_without_drift() -> None:
    """Tick k is due at start + k*period however long produce takes; a stall skips ticks, no burst."""
    async with UdpCollector() as server:
        t = 1000.0
        seen: list[float] = []
        loop: CommandLoop

        def clock() -> float:
            return t

        async def sleep(delay: float) -> None:
            nonlocal t
            t += delay
            if len(seen) >= 12:
                loop.stop()

        def produce(now: float) -> list[AtCommand]:
            nonlocal t
            seen.append(now)
            t += 0.03  # produce + send take 30% of a period
            if len(seen) == 3:
                t += 0.3  # this tick stalled for 3 more periods
            return [hover()]

        loop = CommandLoop("127.0.0.1", server.port, 10.0, produce, clock=clock, sleep=sleep)
        await asyncio.wait_for(loop.run(), GUARD_S)
    # ticks 0..2 on the grid; tick 2 overran to 1000.53, so grid slots 3 and 4 were skipped
    assert seen[:3] == [1000.0, 1000.1, 1000.2]
    assert loop.missed_ticks == 2
    assert abs(seen[3] - 1000.53) < 1e-9  # slot 5 (1000.5) was already due: runs at once
    for k, now in enumerate(seen[4:], start=6):
        assert abs(now - (1000.0 + 0.1 * k)) < 1e-9, (k, now)


async def test_send_errors_are_counted_not_raised() -> None:
    # a broadcast address without SO_BROADCAST: every sendto fails with EACCES
    loop = CommandLoop("255.255.255.255", 5556, 100.0, lambda now: [hover()])
    await _run_ticks(loop, [], 10)
    assert loop.ticks == 10
    assert loop.send_errors >= 10


async def test_unresolvable_host_is_a_user_error() -> None:
    loop = CommandLoop("no-such-drone.invalid", 5556, 30.0, lambda now: [])
    with pytest.raises(UserInputError, match="cannot resolve"):
        await loop.start()
