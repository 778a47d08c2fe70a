"""Frame queue (newest wins), reorder buffer and the classifier pool with real threads."""

from __future__ import annotations

import asyncio
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pytest

from gesture_daemon.vision.pipeline import Classified, ClassifierPool, FrameQueue, ReorderBuffer
from tests.guard import GUARD_S


@dataclass
class Frame:
    image: np.ndarray
    frame_number: int
    arrival_s: float


def _frame(n: int, arrival: float | None = None) -> Frame:
    return Frame(np.full((4, 4), n % 256, np.uint8), n, time.monotonic() if arrival is None else arrival)


async def test_newest_frame_wins_and_drops_are_counted() -> None:
    q = FrameQueue(3)
    for n in range(5):
        q.put(_frame(n))
    assert len(q) == 3
    assert q.dropped == 2
    got = await q.get()
    assert got.frame_number == 4
    assert q.dropped == 4  # 2 pushed out, 2 skipped in favour of the newest
    assert len(q) == 0


async def test_get_waits_for_a_frame() -> None:
    q = FrameQueue(1)
    task = asyncio.create_task(q.get())
    await asyncio.sleep(0)
    assert not task.done()
    q.put(_frame(7))
    assert (await asyncio.wait_for(task, GUARD_S)).frame_number == 7


def _c(n: int) -> Classified:
    return Classified(n, 0.0, 0.0, 0.0, None)


def test_reorder_buffer_releases_in_frame_order() -> None:
    r = ReorderBuffer()
    r.started(1)
    r.started(2)
    assert r.finished(_c(2)) == []  # 1 still running
    out = r.finished(_c(1))
    assert [c.frame_number for c in out] == [1, 2]
    r.started(3)
    r.started(4)
    assert [c.frame_number for c in r.finished(_c(4))] == []
    assert [c.frame_number for c in r.abandoned(3)] == [4]
    r.started(2)  # a late, older frame
    assert r.finished(_c(2)) == []
    assert r.discarded == 1


class SlowRecognizer:
    def __init__(self, delays: dict[int, float]) -> None:
        self.delays = delays
        self.threads: set[str] = set()

    def recognize(self, frame: np.ndarray) -> int:
        self.threads.add(threading.current_thread().name)
        time.sleep(self.delays.get(int(frame[0, 0]), 0.0))
        return int(frame[0, 0])


async def test_pool_drops_stale_frames_and_keeps_order() -> None:
    q = FrameQueue(1)
    results: list[Classified] = []
    recognizer = SlowRecognizer({1: 0.05})
    pool = ClassifierPool(q, lambda: recognizer, results.append, workers=2, max_age_s=0.3)
    runner = asyncio.create_task(pool.run())
    q.put(_frame(0, arrival=time.monotonic() - 5.0))  # far too old: never classified
    await asyncio.sleep(0.01)
    q.put(_frame(1))
    await asyncio.sleep(0.005)
    q.put(_frame(2))
    for _ in range(200):
        if len(results) >= 2:
            break
        await asyncio.sleep(0.005)
    runner.cancel()
    with pytest.raises(asyncio.CancelledError):
        await runner
    assert pool.stats.stale_dropped == 1
    assert [r.frame_number for r in results] == [1, 2]
    assert [r.detection for r in results] == [1, 2]
    assert all(name.startswith("classifier") for name in recognizer.threads)
    assert len(recognizer.threads) == 2  # frame 2 ran while frame 1 was still being classified


class Boom:
    def recognize(self, frame: np.ndarray) -> int:
        if frame[0, 0] == 3:
            raise RuntimeError("bad frame")
        return int(frame[0, 0])


async def test_pool_survives_a_recognizer_error() -> None:
    q = FrameQueue(1)
    results: list[Classified] = []
    pool = ClassifierPool(q, Boom, results.append, workers=1)
    runner = asyncio.create_task(pool.run())
    q.put(_frame(3))
    for _ in range(400):
        if pool.stats.errors:
            break
        await asyncio.sleep(0.005)
    q.put(_frame(4))
    for _ in range(400):
        if results:
            break
        await asyncio.sleep(0.005)
    runner.cancel()
    with pytest.raises(asyncio.CancelledError):
        await runner
    assert pool.stats.errors == 1
    assert [r.frame_number for r in results] == [4]


class EchoRecognizer:
    """Picklable: used by a real process pool."""

    def recognize(self, frame: np.ndarray) -> int:
        return int(frame[0, 0])


async def test_process_pool_classifies_in_worker_processes() -> None:
    q = FrameQueue(1)
    results: list[Classified] = []
    pool = ClassifierPool(q, EchoRecognizer, results.append, workers=1, kind="process", max_age_s=30.0)
    runner = asyncio.create_task(pool.run())
    q.put(_frame(9))
    for _ in range(3000):  # a spawned worker imports numpy first
        if results:
            break
        await asyncio.sleep(0.01)
    runner.cancel()
    with pytest.raises(asyncio.CancelledError):
        await runner
    assert [r.detection for r in results] == [9]


class Tracker:
    """Tracks a 'hand' on frames whose value is odd, and logs (recognizer id, frame, tracking)."""

    log: list[tuple[int, int, bool]] = []  # noqa: RUF012 - shared by the pool's recognizers
    resets: list[int] = []  # noqa: RUF012
    gate = threading.Event()

    def __init__(self) -> None:
        self.tracking = False

    def reset(self) -> None:
        self.tracking = False
        self.resets.append(id(self))

    def recognize(self, frame: np.ndarray) -> int:
        value = int(frame[0, 0])
        if value == 0:
            self.gate.wait(10)  # frame 0 holds its worker busy until the test lets it go
        self.tracking = value % 2 == 1
        self.log.append((id(self), value, self.tracking))
        return value


def _valued(n: int, value: int) -> Frame:
    return Frame(np.full((4, 4), value, np.uint8), n, time.monotonic())


async def _until(pred: Callable[[], bool], what: str) -> None:
    deadline = time.monotonic() + GUARD_S  # a failure guard only
    while not pred():
        if time.monotonic() > deadline:
            raise AssertionError(f"timed out waiting for {what}")
        await asyncio.sleep(0.005)


async def test_pool_sends_the_tracked_hands_frames_to_one_worker_in_order() -> None:
    Tracker.log.clear()
    Tracker.resets.clear()
    Tracker.gate.clear()
    q = FrameQueue(1)
    results: list[Classified] = []
    pool = ClassifierPool(q, Tracker, results.append, workers=2, max_age_s=30.0)
    runner = asyncio.create_task(pool.run())
    try:
        q.put(_frame(0))  # worker 0 is kept busy with an empty frame
        await _until(lambda: pool.oldest_in_flight_s() is not None, "frame 0 to start")
        for n, value in enumerate([1, 3, 5, 7, 9], start=1):  # a hand, tracked
            q.put(_valued(n, value))
            await _until(lambda n=n: len(Tracker.log) == n, f"frame {n}")
        Tracker.gate.set()  # worker 0 is free now; the hand's frames must stay on the tracker's worker
        await _until(lambda: len(Tracker.log) == 6, "frame 0 to finish")
        for n, value in enumerate([11, 13, 2, 4], start=6):  # tracked, tracked, lost, a search
            q.put(_valued(n, value))
            await _until(lambda n=n: len(Tracker.log) == n + 1, f"frame {n}")
        Tracker.gate.clear()
        q.put(_valued(10, 0))  # the worker that lost the hand searches first: it is kept busy
        await _until(lambda: len(pool._busy) == 1, "frame 10 to start")
        q.put(_valued(11, 6))  # so this one goes to the other worker, which forgets its old track
        await _until(lambda: len(Tracker.log) == 11, "frame 11")
        Tracker.gate.set()
        await _until(lambda: len(results) == 12, "every result")
    finally:
        runner.cancel()
        with pytest.raises(asyncio.CancelledError):
            await runner
    hand = [(rec, value) for rec, value, _t in Tracker.log if value % 2 == 1]
    assert len({rec for rec, _v in hand}) == 1  # one recognizer tracked the hand
    assert [v for _r, v in hand] == [1, 3, 5, 7, 9, 11, 13]  # in frame order
    empty_rec = Tracker.log[5][0]  # frame 0 finished after the five hand frames
    assert Tracker.log[5][1] == 0 and empty_rec != hand[0][0]
    # after the loss, the worker that lost the hand searches first (it looks where the hand was)
    assert Tracker.log[9][:2] == (hand[0][0], 4)
    assert Tracker.log[10][:2] == (empty_rec, 6)
    assert Tracker.resets == [empty_rec]
    assert [r.frame_number for r in results] == list(range(12))
    assert pool.lanes.lanes_started == 1 and pool.lanes.lane is None


@dataclass(frozen=True)
class Seen:
    score: float


class HalfBlind:
    """The second recognizer built finds (and then tracks) the hand on odd frames; the first never does."""

    made: list[HalfBlind] = []  # noqa: RUF012 - the pool's recognizers, in the order built

    def __init__(self) -> None:
        self.index = len(self.made)
        self.made.append(self)
        self.frames: list[int] = []
        self.tracking = False

    def reset(self) -> None:
        self.tracking = False

    def recognize(self, frame: np.ndarray) -> Seen | None:
        value = int(frame[0, 0])
        self.frames.append(value)
        self.tracking = self.index == 1 and value % 2 == 1
        return Seen(0.9) if self.tracking else None


async def test_fan_out_searches_one_frame_on_every_free_worker_and_keeps_the_best() -> None:
    HalfBlind.made.clear()
    q = FrameQueue(1)
    results: list[Classified] = []
    pool = ClassifierPool(q, HalfBlind, results.append, workers=2, max_age_s=30.0, fan_out=True)
    runner = asyncio.create_task(pool.run())
    try:
        for n, value in enumerate([2, 4, 1, 3, 5]):  # two empty frames, then a hand
            q.put(_valued(n, value))
            await _until(lambda n=n: len(results) == n + 1, f"frame {n}")
    finally:
        runner.cancel()
        with pytest.raises(asyncio.CancelledError):
            await runner
    blind, seeing = sorted(HalfBlind.made, key=lambda r: r.index)
    assert blind.frames == [2, 4, 1]  # searched every frame while nothing was tracked
    assert seeing.frames == [2, 4, 1, 3, 5]  # and the tracker's frames went to the tracker alone
    assert [r.detection for r in results] == [None, None, Seen(0.9), Seen(0.9), Seen(0.9)]
