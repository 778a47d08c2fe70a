"""The frame pipeline between the decoder and the control layer.

Owns: the bounded frame queue (the newest frame wins; older ones are dropped and counted), the
classifier worker pool (threads or processes, one recognizer and one executor per worker), handing
each frame to a worker (``vision.lanes``: the tracked hand's frames go to one worker), the age gate
(a frame older than the configured age is never classified or acted on), and putting results back
in frame order. Must not: know about the drone, the flight state or sockets.

Theory of operation: the decoder calls ``FrameQueue.put`` for every picture. A dispatcher waits for
a worker the ``TrackLane`` allows (the lane's worker while a hand is tracked, else any free one),
takes the newest frame, drops it if it is already too old, and runs that worker's recognizer in its
own executor so that the event loop (and the 30 Hz command loop on it) never waits for OpenCV.
Results go through a ``ReorderBuffer``: one is released only when no older frame is still being
classified, and a result older than one already released is discarded, so the control layer sees
frame numbers only rise.
"""

from __future__ import annotations

import asyncio
import collections
import concurrent.futures
import multiprocessing
import threading
import time
from collections.abc import Awaitable, Callable
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from gesture_daemon.logs import get_logger
from gesture_daemon.vision.lanes import TrackLane


class FrameLike(Protocol):
    """What the pipeline needs of a decoded frame."""

    @property
    def image(self) -> np.ndarray: ...
    @property
    def frame_number(self) -> int: ...
    @property
    def arrival_s(self) -> float: ...


class RecognizerLike(Protocol):
    """What the pipeline needs of a recognizer."""

    def recognize(self, frame: np.ndarray) -> Any: ...


@dataclass(frozen=True)
class Classified:
    """One frame's recognizer output with its timing."""

    frame_number: int
    arrival_s: float
    started_s: float
    finished_s: float
    detection: Any

    @property
    def latency_s(self) -> float:
        """Frame arrival to classifier result."""
        return self.finished_s - self.arrival_s


class FrameQueue:
    """A bounded queue where the newest frame wins; every frame pushed out is counted."""

    def __init__(self, maxsize: int) -> None:
        if maxsize < 1:
            raise ValueError("maxsize must be at least 1")
        self._frames: collections.deque[FrameLike] = collections.deque(maxlen=maxsize)
        self._event = asyncio.Event()
        self.dropped = 0
        self.put_count = 0

    def put(self, frame: FrameLike) -> None:
        """Add a frame; if the queue is full the oldest waiting one is dropped."""
        if len(self._frames) == self._frames.maxlen:
            self.dropped += 1
        self._frames.append(frame)
        self.put_count += 1
        self._event.set()

    def __len__(self) -> int:
        return len(self._frames)

    async def get(self) -> FrameLike:
        """The newest waiting frame; older waiting frames are dropped (and counted)."""
        while not self._frames:
            self._event.clear()
            await self._event.wait()
        frame = self._frames.pop()
        self.dropped += len(self._frames)
        self._frames.clear()
        return frame


class ReorderBuffer:
    """Releases classifier results in frame order; late results of older frames are discarded."""

    def __init__(self) -> None:
        self._in_flight: set[int] = set()
        self._ready: dict[int, Classified] = {}
        self.last_released = -1
        self.discarded = 0

    def started(self, frame_number: int) -> None:
        """A worker began classifying this frame."""
        self._in_flight.add(frame_number)

    def finished(self, result: Classified) -> list[Classified]:
        """A worker finished; returns the results that may now be released, in order."""
        self._in_flight.discard(result.frame_number)
        if result.frame_number <= self.last_released:
            self.discarded += 1
        else:
            self._ready[result.frame_number] = result
        return self._release()

    def abandoned(self, frame_number: int) -> list[Classified]:
        """A worker gave up on a frame (error); later results may now be released."""
        self._in_flight.discard(frame_number)
        return self._release()

    def _release(self) -> list[Classified]:
        out: list[Classified] = []
        oldest_busy = min(self._in_flight) if self._in_flight else None
        for number in sorted(self._ready):
            if oldest_busy is not None and number > oldest_busy:
                break
            out.append(self._ready.pop(number))
            self.last_released = number
        return out


_thread_local = threading.local()
_process_recognizer: Any = None

Job = tuple[float, Any, float, bool]
"""A worker's answer: (started, detection, finished, whether its recognizer now tracks a hand)."""


def _run(recognizer: RecognizerLike, image: np.ndarray, forget: bool) -> Job:
    if forget:
        reset = getattr(recognizer, "reset", None)
        if reset is not None:
            reset()
    started = time.monotonic()
    detection = recognizer.recognize(image)
    return started, detection, time.monotonic(), bool(getattr(recognizer, "tracking", False))


def _run_in_thread(factory: Callable[[], RecognizerLike], image: np.ndarray, forget: bool) -> Job:
    recognizer = getattr(_thread_local, "recognizer", None)
    if recognizer is None:
        recognizer = factory()
        _thread_local.recognizer = recognizer
    return _run(recognizer, image, forget)


def _process_init(factory: Callable[[], RecognizerLike]) -> None:
    global _process_recognizer
    _process_recognizer = factory()


def _run_in_process(image: np.ndarray, forget: bool) -> Job:
    return _run(_process_recognizer, image, forget)


def _rank(detection: Any) -> tuple[bool, float]:
    """Order of the detections of one frame searched by several workers: a hand, then its score."""
    if detection is None:
        return (False, 0.0)
    score = getattr(detection, "score", 0.0)
    return (True, float(score) if isinstance(score, int | float) else 0.0)


@dataclass
class PoolStats:
    """Counters of the classifier pool."""

    classified: int = 0
    stale_dropped: int = 0
    errors: int = 0
    latencies_s: collections.deque[float] = field(default_factory=lambda: collections.deque(maxlen=2048))
    """Frame arrival to result, on the pool's clock (simulated time in lockstep)."""
    process_s: collections.deque[float] = field(default_factory=lambda: collections.deque(maxlen=2048))
    """Real (wall-clock) time the recognizer took per frame, whatever the pool's clock."""


class ClassifierPool:
    """N workers classifying the newest frames of a ``FrameQueue`` off the event loop.

    ``factory`` builds one recognizer per worker (it must be picklable for ``kind="process"``).
    ``on_result`` receives results in frame order. ``clock`` must be the clock of ``arrival_s``.
    Each worker has its own single-thread (or single-process) executor, so a recognizer's memory (the
    tracked hand) belongs to one worker and the ``TrackLane`` can send the tracked hand's frames to it.
    With ``fan_out`` (thread workers only), a frame that comes while no hand is tracked goes to every
    free worker; their recognizers search different views (``SearchCursor``) and the frame's result
    is the best of their detections (highest score).
    """

    def __init__(
        self,
        queue: FrameQueue,
        factory: Callable[[], RecognizerLike],
        on_result: Callable[[Classified], Awaitable[None] | None],
        *,
        workers: int = 2,
        kind: str = "thread",
        max_age_s: float = 0.3,
        clock: Callable[[], float] = time.monotonic,
        fan_out: bool = False,
    ) -> None:
        self._queue = queue
        self._fan_out = fan_out and kind == "thread"  # process workers do not share the search cursor
        self._factory = factory
        self._on_result = on_result
        self._workers = workers
        self._kind = kind
        self._max_age_s = max_age_s
        self._clock = clock
        self._reorder = ReorderBuffer()
        self.lanes = TrackLane(workers)
        self.stats = PoolStats()
        self.last_result_s: float | None = None
        self._busy: dict[int, float] = {}
        self._free: set[int] = set(range(workers))
        self._changed = asyncio.Event()
        self._log = get_logger("classifier_pool")
        self._executors: list[concurrent.futures.Executor] = []
        for i in range(workers):
            if kind == "process":
                # spawn, not fork: the daemon has threads (decoder, classifiers, encoder) that a fork
                # would copy mid-lock
                self._executors.append(
                    concurrent.futures.ProcessPoolExecutor(
                        max_workers=1,
                        initializer=_process_init,
                        initargs=(factory,),
                        mp_context=multiprocessing.get_context("spawn"),
                    )
                )
            else:
                self._executors.append(
                    concurrent.futures.ThreadPoolExecutor(max_workers=1, thread_name_prefix=f"classifier-{i}")
                )

    def oldest_in_flight_s(self) -> float | None:
        """Clock time at which the longest-running classification began (None when idle)."""
        return min(self._busy.values()) if self._busy else None

    @property
    def discarded_out_of_order(self) -> int:
        """Results thrown away because a newer frame's result was already released."""
        return self._reorder.discarded

    async def run(self) -> None:
        """Run the workers until cancelled."""
        try:
            async with asyncio.TaskGroup() as tg:
                tg.create_task(self._dispatch(tg), name="classifier-dispatch")
        finally:
            for executor in self._executors:
                executor.shutdown(wait=False, cancel_futures=True)

    async def _worker_allowed(self) -> int:
        while True:
            worker = self.lanes.choose(self._free)
            if worker is not None:
                return worker
            self._changed.clear()
            await self._changed.wait()

    async def _dispatch(self, tg: asyncio.TaskGroup) -> None:
        while True:
            await self._worker_allowed()
            frame = await self._queue.get()
            # The lane may have changed while waiting for the frame: ask again (at once, unless the
            # lane's worker is still busy; then a newer frame that came meanwhile wins).
            worker = await self._worker_allowed()
            if len(self._queue):
                self._queue.dropped += 1
                frame = await self._queue.get()
            age = self._clock() - frame.arrival_s
            if age > self._max_age_s:
                self.stats.stale_dropped += 1
                continue
            group = self.lanes.fan_out(worker, self._free) if self._fan_out else [worker]
            now = self._clock()
            for w in group:
                self._free.discard(w)
                self._busy[w] = now
            self._reorder.started(frame.frame_number)
            forgets = [self.lanes.started(w) for w in group]
            tg.create_task(self._classify(group, frame, forgets), name=f"classifier-{worker}")

    def _submit(self, worker: int, frame: FrameLike, forget: bool) -> asyncio.Future[Job]:
        loop = asyncio.get_running_loop()
        executor = self._executors[worker]
        if self._kind == "process":
            return loop.run_in_executor(executor, _run_in_process, frame.image, forget)
        return loop.run_in_executor(executor, _run_in_thread, self._factory, frame.image, forget)

    async def _classify(self, group: list[int], frame: FrameLike, forgets: list[bool]) -> None:
        try:
            answers = await asyncio.gather(
                *(self._submit(w, frame, f) for w, f in zip(group, forgets, strict=True)),
                return_exceptions=True,
            )
        finally:
            for w in group:
                self._busy.pop(w, None)
                self._free.add(w)
            self._changed.set()
        jobs: list[tuple[int, Job]] = []
        for w, answer in zip(group, answers, strict=True):
            if isinstance(answer, BaseException):
                if not isinstance(answer, Exception):
                    raise answer
                # a recognizer failure must not kill the pipeline
                self.stats.errors += 1
                self.lanes.failed(w)
                self._log.error("classifier_error", frame_number=frame.frame_number, error=repr(answer))
            else:
                jobs.append((w, answer))
        if not jobs:
            ready = self._reorder.abandoned(frame.frame_number)
        else:
            # the best detection's worker first, so that it is the one that takes the lane
            jobs.sort(key=lambda wj: _rank(wj[1][1]), reverse=True)
            for w, job in jobs:
                self.lanes.finished(w, job[3])
            detection = jobs[0][1][1]
            started = min(job[0] for _w, job in jobs)
            finished = max(job[2] for _w, job in jobs)
            result = Classified(frame.frame_number, frame.arrival_s, started, finished, detection)
            self.stats.classified += 1
            self.stats.latencies_s.append(self._clock() - frame.arrival_s)  # arrival is on our clock
            self.stats.process_s.append(finished - started)  # the workers' own monotonic clock
            ready = self._reorder.finished(result)
        for item in ready:
            self.last_result_s = self._clock()
            out = self._on_result(item)
            if out is not None:
                await out
