"""Lockstep: virtual time for the in-process simulator and daemon, so a flight does not depend on the machine's speed.

Owns: the virtual clock of one event loop and the video gate that stops it. Like PX4's
software-in-the-loop lockstep, simulated time advances only when both sides are ready: from the
moment the simulator starts rendering a video frame until the daemon has fed that frame's
classification to its pilot, the clock stands still. Rendering, encoding, the TCP hop, decoding and
recognition then take no simulated time, every frame the simulated camera films is classified, and
the frame the pilot acts on is never late in simulated time. On a fast machine the clock runs with
real time; on a slow one it runs slower, and the flight is the same.

How: ``install(loop)`` replaces the running loop's ``time()`` by ``now()``. Everything in the
simulator already runs on ``loop.time()`` (its 200 Hz tick, navdata, the video frame clock, the
scenario, faults), and so do ``asyncio.sleep`` and every timeout, so they all stop with it; the daemon
must be built with ``clock=lockstep.now`` (``Simulator.clock``) so its links, pilot and age gate use
the same time. The clock does not follow real time: a metronome thread asks the loop for a beat
every ``step_s / speed`` of real time (``speed`` 1: every 5 ms), and each beat the loop runs advances
it by 5 ms, unless a frame holds it. So simulated time never runs faster than ``speed`` times real
time, and a loop starved by a busy machine loses time rather than leaping over it (no navdata
silence, no late command tick that the simulated world did not see). ``speed`` above 1 (the
end-to-end tests) only shortens the real wait between frames: the metronome never asks for a beat
before the last one ran, and while a frame holds the clock it beats at the real ``step_s`` (only to
notice ``max_pause_s``) and is woken the moment the frame is classified.
I/O and executor results still arrive while the clock stands (they wake the loop), so the frame's
journey completes. A frame the daemon will not classify (dropped by back-pressure, sent before the
first IDR of a connection, or a delay fault) releases the clock at once; any other wait ends after
``max_pause_s`` of real time (``timeouts`` counts those), so a lost frame can never hang the flight;
after such a timeout frames stop holding the clock (a wedged pipeline is then wedged in simulated
time too, as the daemon's watchdog must see it) until the daemon classifies a frame again.

In process only (``run --simulate --lockstep`` and the end-to-end tests): the daemon tells the
simulator by calling ``frame_classified(frame_number)``. Not for a systemd service: while the clock
stands the daemon's sd_notify watchdog pings stand too. Must not: know the protocol, the pilot or
the recognizer; touch anything but the clock of the loop it was installed on.
"""

from __future__ import annotations

import asyncio
import math
import threading
import time
from collections.abc import Callable

DEFAULT_MAX_PAUSE_S = 10.0
"""Real seconds one frame may hold the clock before it runs on regardless (a frame that got lost)."""

STEP_S = 0.005
"""One beat of the virtual clock: the simulator's 200 Hz tick."""


class Lockstep:
    """The virtual clock of one event loop, stopped while a video frame is on its way to the pilot."""

    def __init__(
        self,
        max_pause_s: float = DEFAULT_MAX_PAUSE_S,
        *,
        step_s: float = STEP_S,
        real: Callable[[], float] = time.monotonic,
        metronome: bool = True,
        speed: float = 1.0,
    ) -> None:
        if not speed >= 1.0:  # also refuses NaN
            raise ValueError(
                f"lockstep speed must be 1 or more (math.inf: as fast as the loop runs), got {speed}"
            )
        self.max_pause_s = max_pause_s
        self.step_s = step_s
        self.speed = speed
        self._real = real
        self._metronome_wanted = metronome
        self._loop: asyncio.AbstractEventLoop | None = None
        self._virtual = real()
        self._offset: float | None = None  # after uninstall: real minus virtual, the clock runs on
        self._paused_at: float | None = None  # real time the current pause began
        self._paused_total = 0.0
        self._waiting_for: int | None = None
        self._synced = False
        self._suspended = False  # after a timeout: no pausing until the daemon classifies again
        self._beat_pending = False
        # ends the metronome's wait early: a beat ran, or a frame was classified
        self._wake = threading.Event()
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self.frames_gated = 0
        """Frames the clock waited for until the daemon classified them."""
        self.frames_released = 0
        """Frames that released the clock at once (never reach the pilot)."""
        self.timeouts = 0
        """Waits that ended after ``max_pause_s`` of real time."""

    # ---- the clock ----------------------------------------------------------------------------------

    def install(self, loop: asyncio.AbstractEventLoop) -> None:
        """Make ``loop.time()`` this virtual clock (it starts at the loop's own time) and start beating."""
        if self._loop is not None:
            return
        self._loop = loop
        self._virtual = loop.time()
        self._offset = None
        loop.time = self.now  # type: ignore[method-assign]
        if self._metronome_wanted:
            self._stop.clear()
            self._thread = threading.Thread(target=self._metronome, name="sim-lockstep", daemon=True)
            self._thread.start()

    def uninstall(self) -> None:
        """Give the loop its own clock back (it jumps ahead by the time spent paused or starved)."""
        if self._loop is None:
            return
        self._stop.set()
        self._wake.set()
        if self._thread is not None:
            self._thread.join(timeout=1.0)
            self._thread = None
        self._resume()
        if self._loop.__dict__.get("time") == self.now:
            del self._loop.time
        self._loop = None
        self._offset = self._real() - self._virtual

    @property
    def installed(self) -> bool:
        return self._loop is not None

    @property
    def paused(self) -> bool:
        return self._paused_at is not None

    @property
    def paused_s(self) -> float:
        """Real seconds the clock stood still for a frame so far."""
        return self._paused_total

    def now(self) -> float:
        """Virtual time: advanced only by ``beat()``, one ``step_s`` at a time."""
        if self._offset is not None:
            return self._real() - self._offset
        return self._virtual

    def beat(self) -> None:
        """One step of the metronome, on the loop: advance the clock by ``step_s`` unless it stands.

        The metronome thread asks for a beat every ``step_s`` of real time, but never queues a
        second before the first ran: a loop that was starved for a while loses that time instead of
        leaping over it (navdata and the command loop see no silence that did not happen).
        """
        self._beat_pending = False
        if self._paused_at is not None:
            if self._real() - self._paused_at <= self.max_pause_s:
                return
            self.timeouts += 1
            self._suspended = True
            self._resume()
        self._virtual += self.step_s

    def _metronome(self) -> None:
        loop = self._loop
        fast = 0.0 if math.isinf(self.speed) else self.step_s / self.speed
        while loop is not None and not self._stop.is_set():
            # Paced at step_s / speed; at the real step_s while a frame holds the clock (then the
            # beats only watch max_pause_s, and the frame's classification wakes this wait).
            self._wake.wait(self.step_s if self._paused_at is not None else fast)
            self._wake.clear()
            if self._stop.is_set():
                return
            if self._beat_pending:
                if self.speed > 1.0:  # wait for the beat asked for to run (it sets _wake)
                    self._wake.wait(self.step_s)
                continue
            self._beat_pending = True
            try:
                loop.call_soon_threadsafe(self._beat_and_wake)
            except RuntimeError:  # the loop closed
                return

    def _beat_and_wake(self) -> None:
        self.beat()
        if self.speed > 1.0:
            self._wake.set()  # the next beat may be asked for at once

    def _pause(self) -> None:
        if self._paused_at is None:
            self._paused_at = self._real()

    def _resume(self) -> None:
        if self._paused_at is not None:
            self._paused_total += self._real() - self._paused_at
            if self.speed > 1.0:
                self._wake.set()  # the metronome slept at the real step: beat again now
        self._paused_at = None
        self._waiting_for = None

    # ---- the simulator's video server -----------------------------------------------------------------

    def frame_begin(self) -> None:
        """The camera starts rendering a frame: stop the clock (not while suspended by a timeout)."""
        if not self._suspended:
            self._pause()

    def connection_started(self) -> None:
        """A video client connected: its decoder needs an IDR before any frame counts."""
        self._synced = False

    def frame_sent(self, frame_number: int, *, keyframe: bool) -> None:
        """The frame is on the wire: keep the clock stopped until the daemon classified it.

        Frames before the first IDR of a connection cannot be decoded, so they release the clock.
        """
        if keyframe:
            self._synced = True
        if not self._synced or self._suspended:
            self.frame_dropped()
            return
        self._waiting_for = frame_number
        self.frames_gated += 1

    def frame_dropped(self) -> None:
        """The frame will not reach the daemon (or not now): run the clock on."""
        if self._paused_at is not None:
            self.frames_released += 1
        self._resume()

    # ---- the daemon -------------------------------------------------------------------------------

    def frame_classified(self, frame_number: int) -> None:
        """The daemon fed this frame's result to its pilot: the clock runs on if it waited for it."""
        self._suspended = False  # the pipeline delivers again: back to lockstep from the next frame
        if self._waiting_for is not None and frame_number >= self._waiting_for:
            self._resume()
