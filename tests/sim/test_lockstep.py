"""Lockstep: the virtual clock advances one beat at a time, stands while a frame is on its way to the pilot, and only then.

The rules run against a hand-driven real clock and hand-called beats (no waiting); two tests
install the clock on the running event loop: timers stand with it while I/O and executor results
still arrive, and a starved loop loses time instead of leaping over it.
"""

from __future__ import annotations

import asyncio
import math
import time

import pytest

from gesture_daemon.sim.lockstep import Lockstep
from tests.guard import GUARD_S

STEP = 0.005


class FakeReal:
    def __init__(self) -> None:
        self.t = 100.0

    def __call__(self) -> float:
        return self.t


def _lockstep(max_pause_s: float = 10.0) -> tuple[Lockstep, FakeReal]:
    real = FakeReal()
    ls = Lockstep(max_pause_s, step_s=STEP, real=real)
    ls.connection_started()
    return ls, real


def test_beats_advance_the_clock_and_a_frame_holds_it_until_classified() -> None:
    ls, real = _lockstep()
    assert ls.now() == 100.0
    real.t += 1.0
    assert ls.now() == 100.0  # real time alone does not move it
    ls.beat()
    assert ls.now() == pytest.approx(100.0 + STEP)
    ls.frame_begin()
    real.t += 2.0
    ls.beat()
    assert ls.now() == pytest.approx(100.0 + STEP) and ls.paused
    ls.frame_sent(30, keyframe=True)
    real.t += 3.0
    ls.beat()
    assert ls.now() == pytest.approx(100.0 + STEP)
    ls.frame_classified(29)  # an older frame's result does not release it
    ls.beat()
    assert ls.paused and ls.now() == pytest.approx(100.0 + STEP)
    ls.frame_classified(30)
    assert not ls.paused
    ls.beat()
    assert ls.now() == pytest.approx(100.0 + 2 * STEP)
    assert ls.paused_s == 5.0
    assert (ls.frames_gated, ls.frames_released, ls.timeouts) == (1, 0, 0)


def test_frames_that_never_reach_the_pilot_release_the_clock() -> None:
    ls, real = _lockstep()
    ls.frame_begin()
    real.t += 1.0
    ls.frame_sent(1, keyframe=False)  # a P-frame before the connection's first IDR: undecodable
    assert not ls.paused
    ls.frame_begin()
    ls.frame_sent(2, keyframe=True)
    assert ls.paused
    ls.frame_classified(2)
    ls.frame_begin()
    ls.frame_sent(3, keyframe=False)  # decodable now: it waits
    assert ls.paused
    ls.frame_classified(3)
    ls.frame_begin()
    ls.frame_dropped()  # back-pressure, a delay fault, or the client went away
    assert not ls.paused
    ls.connection_started()  # a new client's decoder needs an IDR again
    ls.frame_begin()
    ls.frame_sent(4, keyframe=False)
    assert not ls.paused
    assert ls.frames_released == 3


def test_a_lost_frame_times_out_then_no_pausing_until_results_return() -> None:
    ls, real = _lockstep(max_pause_s=10.0)
    ls.frame_begin()
    ls.frame_sent(10, keyframe=True)
    real.t += 9.0
    ls.beat()
    assert ls.paused and ls.now() == 100.0
    real.t += 2.0  # 11 s: longer than max_pause_s
    ls.beat()
    assert ls.timeouts == 1 and not ls.paused
    assert ls.now() == pytest.approx(100.0 + STEP)  # it runs on from where it stood
    ls.frame_begin()  # a wedged pipeline: frames no longer hold the clock
    assert not ls.paused
    ls.frame_sent(11, keyframe=False)
    assert not ls.paused
    ls.frame_classified(11)  # the pipeline delivers again: lockstep from the next frame
    ls.frame_begin()
    assert ls.paused


async def _until(cond: object) -> None:
    assert callable(cond)
    deadline = time.monotonic() + GUARD_S  # a failure guard only
    while not cond():
        assert time.monotonic() < deadline, "the metronome never beat"
        await asyncio.sleep(0)


def _spin(seconds: float) -> float:
    """Keep the calling thread busy for ``seconds`` of real time (bounded; not a sleep)."""
    start = time.monotonic()
    while time.monotonic() - start < seconds:
        pass
    return time.monotonic() - start


async def test_installed_on_the_loop_timers_stand_while_io_goes_on() -> None:
    loop = asyncio.get_running_loop()
    ls = Lockstep(max_pause_s=60.0)
    ls.install(loop)
    try:
        assert loop.__dict__["time"] == ls.now  # the loop reads the virtual clock
        t0 = loop.time()
        await _until(lambda: loop.time() > t0)  # the metronome beats
        fired = asyncio.Event()
        ls.frame_begin()
        loop.call_later(0.001, fired.set)
        stood = loop.time()
        spent = await loop.run_in_executor(None, _spin, 0.05)  # executor results still arrive
        assert spent >= 0.05
        assert loop.time() == stood  # but the clock stood
        assert not fired.is_set()  # and so did the timer due 1 ms later
        ls.frame_dropped()
        await asyncio.wait_for(fired.wait(), GUARD_S)
        assert loop.time() >= stood + 0.001
        assert ls.paused_s >= 0.05
    finally:
        ls.uninstall()
    assert "time" not in loop.__dict__


async def test_a_starved_loop_loses_time_instead_of_leaping() -> None:
    loop = asyncio.get_running_loop()
    ls = Lockstep(step_s=STEP)
    ls.install(loop)
    try:
        t0 = loop.time()
        _spin(0.1)  # the loop thread is busy for 100 ms (20 beats of real time)
        assert loop.time() == t0  # no beat could run meanwhile
        await _until(lambda: loop.time() > t0)
        assert loop.time() - t0 <= 2 * STEP + 1e-9  # at most the one beat that was waiting
    finally:
        ls.uninstall()


@pytest.mark.parametrize("speed", [0.5, 0.0, -1.0, float("nan")])
def test_a_speed_below_real_time_is_refused(speed: float) -> None:
    with pytest.raises(ValueError, match="speed"):
        Lockstep(speed=speed)


async def test_unbounded_speed_still_stands_for_a_frame_and_beats_one_step_at_a_time() -> None:
    loop = asyncio.get_running_loop()
    ls = Lockstep(max_pause_s=60.0, step_s=STEP, speed=math.inf)
    ls.install(loop)
    try:
        t0 = loop.time()
        await asyncio.sleep(0.2)  # 40 beats, asked for back to back
        advanced = loop.time() - t0
        assert advanced >= 0.2
        assert advanced == pytest.approx(round(advanced / STEP) * STEP)  # whole beats only
        ls.connection_started()
        ls.frame_begin()
        ls.frame_sent(1, keyframe=True)
        stood = loop.time()
        spent = await loop.run_in_executor(None, _spin, 0.05)
        assert spent >= 0.05 and loop.time() == stood  # however fast it may run, a frame holds it
        ls.frame_classified(1)
        await _until(lambda: loop.time() > stood)
        assert (ls.frames_gated, ls.timeouts) == (1, 0)
    finally:
        ls.uninstall()
