"""Which classifier worker takes the next frame: one lane for the tracked hand.

Owns: the choice of worker for each frame, which worker holds the one tracked hand (the *lane*),
and which workers must forget a track of their own before their next frame. Must not: run a
recognizer, touch asyncio, queues or clocks (the pool calls it on its event loop).

Why: a recognizer tracks sequentially (frame n's search region comes from frame n-1's landmarks). Two
workers taking alternate frames each track over two-frame jumps and lose the hand more often than
one worker does. So while a worker's recognizer tracks a hand, every frame goes to that worker, in
frame order, and the others wait; tracking is cheap, one worker keeps up with the camera. While no
hand is tracked, the worker that held the last lane comes first (it looks again where the hand was
lost), and with ``fan_out`` every free worker searches the same frame, each another view (the search
views are spread over frames, so two workers search twice as fast).

Rules, applied as results come back (each worker's results come in its own frame order):

| result of worker w       | lane          | then                                                   |
|--------------------------|---------------|--------------------------------------------------------|
| tracking                 | none          | lane = w                                               |
| tracking                 | w             | (stays)                                                |
| tracking                 | another v     | v keeps the lane; w forgets its track before its next frame |
| not tracking (or error)  | w             | lane = none: every worker searches                     |
| not tracking             | none / other  | (nothing)                                              |

A worker that did not hold the lane while another did has a track that is stale by the time the
lane ends, so every worker but the lane's is marked to forget when a lane begins.
"""

from __future__ import annotations


class TrackLane:
    """The frame-to-worker policy of a pool of ``workers`` recognizers."""

    def __init__(self, workers: int) -> None:
        if workers < 1:
            raise ValueError(f"need at least one worker, got {workers}")
        self.workers = workers
        self._lane: int | None = None
        self._last_lane: int | None = None
        self._forget: set[int] = set()
        self.lanes_started = 0
        """How many times a worker took the lane (a hand began to be tracked)."""
        self.conflicts = 0
        """Results that tracked a hand while another worker held the lane (that worker forgot)."""

    @property
    def lane(self) -> int | None:
        """The worker whose recognizer tracks the hand, or None (all search)."""
        return self._lane

    def choose(self, free: set[int]) -> int | None:
        """The worker to give the next frame to, among ``free`` ones; None: wait for the lane's.
        Without a lane, the worker that held the last one comes first (it remembers where the hand
        was lost and looks there again)."""
        if self._lane is not None:
            return self._lane if self._lane in free else None
        if self._last_lane is not None and self._last_lane in free:
            return self._last_lane
        return min(free) if free else None

    def fan_out(self, first: int, free: set[int]) -> list[int]:
        """The workers that search one frame together while no hand is tracked: ``first``, then
        the other free ones (each recognizer searches another view of the same frame)."""
        if self._lane is not None:
            return [first]
        return [first, *sorted(free - {first})]

    def started(self, worker: int) -> bool:
        """``worker`` takes a frame; True when it must forget its own track first."""
        self._check(worker)
        if worker in self._forget:
            self._forget.discard(worker)
            return True
        return False

    def finished(self, worker: int, tracking: bool) -> None:
        """``worker``'s recognizer finished a frame and now does (or does not) track a hand."""
        self._check(worker)
        if tracking:
            if self._lane is None:
                self._lane = self._last_lane = worker
                self.lanes_started += 1
                self._forget = set(range(self.workers)) - {worker}
            elif self._lane != worker:
                self.conflicts += 1
                self._forget.add(worker)
        elif self._lane == worker:
            self._lane = None

    def failed(self, worker: int) -> None:
        """``worker``'s recognizer raised: its state is unknown, so it forgets and leaves the lane."""
        self._check(worker)
        self._forget.add(worker)
        if self._lane == worker:
            self._lane = None
        if self._last_lane == worker:
            self._last_lane = None

    def _check(self, worker: int) -> None:
        if not 0 <= worker < self.workers:
            raise ValueError(f"no worker {worker} in a pool of {self.workers}")
