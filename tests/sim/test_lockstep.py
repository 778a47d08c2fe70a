"""Lockstep: the virtual clock stands while a frame is on its way to the pilot, and only then.

The rules run against a hand-driven real clock (no waiting); one test installs the clock on the
running event loop and checks that timers stand with it while I/O and executor results still arrive.
"""

from __future__ import annotations

import asyncio
import time

from gesture_daemon.sim.lockstep import Lockstep


class FakeReal:
    def __init__(self) -> None:
        self.t = 100.0

    def __call__(self) -> float:
        return self.t


def _lockstep(max_pause_s: float = 5.0) -> tuple[Lockstep, FakeReal]:
    real = FakeReal()
    ls = Lockstep(max_pause_s, real=real)
    ls.connection_started()
    return ls, real


def test_the_clock_stands_from_render_to_classification() -> None:
    ls, real = _lockstep()
    assert ls.now() == 100.0
    real.t += 1.0
    assert ls.now() == 101.0  # runs with real time while nothing is on its way
    ls.frame_begin()
    real.t += 2.0
    assert ls.now() == 101.0 and ls.paused
    ls.frame_sent(30, keyframe=True)
    real.t += 3.0
    assert ls.now() == 101.0
    ls.frame_classified(29)  # an older frame's result does not release it
    assert ls.now() == 101.0 and ls.paused
    ls.frame_classified(30)
    assert not ls.paused
    assert ls.now() == 101.0  # and it runs on from where it stood
    real.t += 0.5
    assert ls.now() == 101.5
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


def test_a_lost_frame_times_out_then_real_time_until_results_return() -> None:
    ls, real = _lockstep(max_pause_s=5.0)
    ls.frame_begin()
    ls.frame_sent(10, keyframe=True)
    real.t += 4.0
    assert ls.now() == 100.0
    real.t += 2.0  # 6 s: longer than max_pause_s
    assert ls.now() == 100.0  # the clock runs on from where it stood
    assert ls.timeouts == 1 and not ls.paused
    before = ls.now()
    ls.frame_begin()  # a wedged pipeline: no more waiting for it, time runs with real time
    real.t += 1.0
    assert not ls.paused and ls.now() == before + 1.0
    ls.frame_sent(11, keyframe=False)
    assert not ls.paused
    ls.frame_classified(11)  # the pipeline delivers again: lockstep from the next frame
    ls.frame_begin()
    assert ls.paused


async def test_installed_on_the_loop_timers_stand_while_io_goes_on() -> None:
    loop = asyncio.get_running_loop()
    ls = Lockstep(max_pause_s=60.0)
    ls.install(loop)
    try:
        assert loop.__dict__["time"] == ls.now  # the loop reads the virtual clock
        fired = asyncio.Event()
        ls.frame_begin()
        loop.call_later(0.001, fired.set)
        stood = loop.time()

        def let_real_time_pass() -> float:
            start = time.monotonic()
            while time.monotonic() - start < 0.01:  # a bounded spin: real time must pass
                pass
            return time.monotonic() - start

        spent = await loop.run_in_executor(None, let_real_time_pass)  # executor results still arrive
        assert spent >= 0.01
        assert loop.time() == stood  # but the clock stood
        assert not fired.is_set()  # and so did the timer due 1 ms later
        ls.frame_dropped()
        await asyncio.wait_for(fired.wait(), 30)
        assert loop.time() >= stood + 0.001
        assert ls.paused_s >= 0.01
    finally:
        ls.uninstall()
    assert "time" not in loop.__dict__
