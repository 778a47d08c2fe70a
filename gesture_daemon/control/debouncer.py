"""The gesture debouncer: raw classifier verdicts in, one stable gesture (with its onset) out.

Owns: the K-of-N window over classified frames, which frames count, the stable gesture, its onset
time and episode number, the operator-distance and operator-bearing estimates. Must not: know about flight phases,
mapping, sockets, OpenCV or clocks (time is passed in).

Theory of operation
-------------------
Every fresh classifier result enters a window of the last N results. A result *counts* for its
gesture when the gesture is one of the five, ``score >= min_score`` and ``distance_m`` is known and
within ``[min_distance_m, max_distance_m]`` (a detection without a distance is implausible: it does
not count). A gesture becomes *stable* when it counts in at least K of the N results in the window,
and stays stable while it counts in at least R of them (``release_k``, R <= K: hysteresis, so a hold
survives the odd missed frame) and no other gesture reaches K. When several gestures reach K
(possible only when K <= N/2) the current stable one is kept; otherwise the one with the most counts
wins, ties going to the most recently seen.

Holds that survive a blink (``hold_gap_s``). The tracker and the search lose a real hand for a few
frames now and then. When a stable gesture G falls below R only through results that count for no
gesture (no hand, low score, implausible distance, a pose that is none of the five), G stays stable
in a *gap* for up to ``hold_gap_s`` after its newest sighting: same episode, same onset, so its hold
timer runs on. A result that counts for G closes the gap (bridged). A result that counts for any
other gesture while G is below R ends G at once. ``hold_gap_s`` 0 is the plain R-of-N rule. The
debouncer does not decide what a gap means for commands: the pilot hovers a motion
``control.release_hover_s`` after the newest sighting, gap or not.

Each stable gesture is an *episode* with an ``onset_s`` (the time of the result that made it stable),
a ``last_seen_s`` (the newest result that counted for it) and an ``episode`` number that grows by one
at every onset. Hold times are measured from ``onset_s``. A gesture that goes away and comes back is
a new episode (a fresh, deliberate gesture).

Transitions (``lost_after_s`` is ``watchdog.operator_lost_s``):

| stable | input                                                     | next stable | change     |
|--------|-----------------------------------------------------------|-------------|------------|
| none   | a result makes gesture G count K of N                     | G           | recognized |
| G      | a result keeps G at R or more, no other gesture at K      | G           | (none)     |
| G      | another gesture H reaches K (G below K)                   | H           | released G, recognized H |
| G      | a result counting for no gesture drops G below R, G seen within ``hold_gap_s`` | G | gap started |
| G (gap)| a result counts for G                                     | G           | gap bridged |
| G (gap)| ``now - last_seen_s >= hold_gap_s``                        | none        | released (gap_expired) |
| G      | a result drops G below R otherwise (another gesture counted, or no gap allowed) | (K rule) | released (other_gesture / faded) |
| G      | ``now - last_seen_s >= lost_after_s`` (no sighting)        | none        | lost; window emptied |
| any    | a result arrives ``lost_after_s`` or more after the previous one | (as above) | window emptied first |

Emptying the window on a gap means a gesture after a silence must be debounced from scratch.
"""

from __future__ import annotations

import math
import statistics
from collections import deque
from dataclasses import dataclass
from typing import Literal

from gesture_daemon.config import GESTURES

BEARING_MEDIAN_OF = 3
"""The bearing estimate is the median of this many newest results (one stray detection is ignored)."""

TIME_EPS_S = 1e-9
"""Time comparisons against a limit treat differences within this as equal (float sums of ticks)."""


@dataclass(frozen=True)
class StableGesture:
    """The gesture currently held, with the time it became stable and its episode number."""

    gesture: str
    onset_s: float
    last_seen_s: float
    episode: int

    def held_s(self, now: float) -> float:
        """How long this gesture has been stable at ``now``."""
        return max(0.0, now - self.onset_s)


@dataclass(frozen=True)
class GestureChange:
    """A change of the stable gesture: ``recognized``, ``released`` (see ``reason``), ``lost``, or a
    gap in its sightings that the hold survives (``gap_started``, ``gap_bridged``)."""

    kind: Literal["recognized", "released", "lost", "gap_started", "gap_bridged"]
    gesture: str
    time_s: float
    held_s: float
    episode: int
    score: float | None = None
    distance_m: float | None = None
    bearing_deg: float | None = None
    reason: str | None = None
    """Why a release happened: ``replaced`` (another gesture reached K), ``other_gesture`` (another
    gesture counted while G was below R), ``faded`` (G fell below R, no gap allowed), ``gap_expired``."""
    gap_s: float | None = None
    """For ``gap_bridged``: how long G went unseen."""


@dataclass(frozen=True)
class _Entry:
    time_s: float
    gesture: str | None  # the gesture this result counts for, or None
    distance_m: float | None
    score: float
    bearing_deg: float | None = None


class Debouncer:
    """K-of-N debouncer over classified frames. Feed with ``add``; age with ``expire``."""

    def __init__(
        self,
        *,
        k: int,
        n: int,
        min_score: float,
        min_distance_m: float,
        max_distance_m: float,
        lost_after_s: float,
        release_k: int | None = None,
        hold_gap_s: float = 0.0,
    ) -> None:
        self._window: deque[_Entry] = deque(maxlen=n)
        self._stable: StableGesture | None = None
        self._episode = 0
        self._last_result_s: float | None = None
        self._last_counted: tuple[float, float | None] | None = None
        self._in_gap = False
        self.counted = 0
        """Results that counted for a gesture."""
        self.not_counted: dict[str, int] = {"no_hand": 0, "unknown_gesture": 0, "low_score": 0, "distance": 0}
        """Results that did not count, by reason."""
        self.configure(
            k=k,
            n=n,
            min_score=min_score,
            min_distance_m=min_distance_m,
            max_distance_m=max_distance_m,
            lost_after_s=lost_after_s,
            release_k=release_k,
            hold_gap_s=hold_gap_s,
        )

    def configure(
        self,
        *,
        k: int,
        n: int,
        min_score: float,
        min_distance_m: float,
        max_distance_m: float,
        lost_after_s: float,
        release_k: int | None = None,
        hold_gap_s: float = 0.0,
    ) -> None:
        """Replace the thresholds (SIGHUP). The newest ``n`` results and the stable gesture are kept.

        ``release_k`` (default ``k``: no hysteresis) is how many of the N a stable gesture needs to stay;
        ``hold_gap_s`` (default 0: none) how long it may go unseen below R (below ``lost_after_s``).
        """
        if not 1 <= k <= n:
            raise ValueError(f"need 1 <= k <= n, got k={k} n={n}")
        release_k = k if release_k is None else release_k
        if not 1 <= release_k <= k:
            raise ValueError(f"need 1 <= release_k <= k, got release_k={release_k} k={k}")
        if not 0.0 <= hold_gap_s < lost_after_s:
            raise ValueError(f"need 0 <= hold_gap_s < lost_after_s, got {hold_gap_s} and {lost_after_s}")
        self.hold_gap_s = hold_gap_s
        self.release_k = release_k
        self.k = k
        self.n = n
        self.min_score = min_score
        self.min_distance_m = min_distance_m
        self.max_distance_m = max_distance_m
        self.lost_after_s = lost_after_s
        if self._window.maxlen != n:
            self._window = deque(self._window, maxlen=n)

    @property
    def stable(self) -> StableGesture | None:
        """The stable gesture, or None."""
        return self._stable

    def _classify(self, gesture: str | None, score: float, distance_m: float | None) -> str | None:
        if gesture is None:
            self.not_counted["no_hand"] += 1
            return None
        if gesture not in GESTURES:
            self.not_counted["unknown_gesture"] += 1
            return None
        if not math.isfinite(score) or score < self.min_score:
            self.not_counted["low_score"] += 1
            return None
        if (
            distance_m is None
            or not math.isfinite(distance_m)
            or not self.min_distance_m <= distance_m <= self.max_distance_m
        ):
            self.not_counted["distance"] += 1
            return None
        self.counted += 1
        return gesture

    def add(
        self,
        gesture: str | None,
        score: float,
        distance_m: float | None,
        now: float,
        bearing_deg: float | None = None,
    ) -> list[GestureChange]:
        """Add one fresh classifier result at ``now``; return the stable-gesture changes it caused.

        ``bearing_deg`` (where the hand is in the picture) is kept with a result that counts."""
        changes = self.expire(now)
        if self._last_result_s is not None and now - self._last_result_s >= self.lost_after_s - TIME_EPS_S:
            self._window.clear()
        self._last_result_s = now
        counted = self._classify(gesture, score, distance_m)
        bearing = bearing_deg if counted is not None and bearing_deg is not None else None
        if bearing is not None and not math.isfinite(bearing):
            bearing = None
        entry = _Entry(now, counted, distance_m if counted is not None else None, score, bearing)
        if counted is not None:
            self._last_counted = (now, bearing)
        self._window.append(entry)

        counts: dict[str, int] = {}
        last_index: dict[str, int] = {}
        for i, e in enumerate(self._window):
            if e.gesture is not None:
                counts[e.gesture] = counts.get(e.gesture, 0) + 1
                last_index[e.gesture] = i
        qualified = [g for g, c in counts.items() if c >= self.k]

        current = self._stable
        others = [g for g in qualified if current is None or g != current.gesture]
        if current is not None and not others:
            kept = counts.get(current.gesture, 0) >= self.release_k
            if counted == current.gesture and (kept or self._in_gap):
                if self._in_gap:
                    self._in_gap = False
                    changes.append(self._gap_change("gap_bridged", current, now))
                self._stable = StableGesture(current.gesture, current.onset_s, now, current.episode)
                return changes
            if kept:
                return changes
            if counted is None and now - current.last_seen_s < self.hold_gap_s - TIME_EPS_S:
                if not self._in_gap:
                    self._in_gap = True
                    changes.append(self._gap_change("gap_started", current, now))
                return changes
        winner: str | None = None
        if qualified:
            winner = max(qualified, key=lambda g: (counts[g], last_index[g]))
        if current is not None:
            if others:
                reason = "replaced"
            elif counted is not None and counted != current.gesture:
                reason = "other_gesture"
            else:
                reason = "gap_expired" if self._in_gap else "faded"
            self._in_gap = False
            changes.append(
                GestureChange(
                    "released", current.gesture, now, current.held_s(now), current.episode, reason=reason
                )
            )
            self._stable = None
        if winner is not None:
            self._episode += 1
            last_seen = max(e.time_s for e in self._window if e.gesture == winner)
            self._stable = StableGesture(winner, now, last_seen, self._episode)
            changes.append(
                GestureChange(
                    "recognized",
                    winner,
                    now,
                    0.0,
                    self._episode,
                    score=score if counted == winner else None,
                    distance_m=self._median_distance(winner),
                    bearing_deg=self._median_bearing(winner),
                )
            )
        return changes

    def expire(self, now: float) -> list[GestureChange]:
        """Drop the stable gesture when it has not been seen for ``lost_after_s`` (lost), or when its
        gap has lasted ``hold_gap_s`` (released)."""
        current = self._stable
        if current is None:
            return []
        unseen = now - current.last_seen_s
        if unseen >= self.lost_after_s - TIME_EPS_S:
            self._stable = None
            self._in_gap = False
            self._window.clear()
            return [GestureChange("lost", current.gesture, now, current.held_s(now), current.episode)]
        if self._in_gap and unseen >= self.hold_gap_s - TIME_EPS_S:
            self._stable = None
            self._in_gap = False
            return [
                GestureChange(
                    "released",
                    current.gesture,
                    now,
                    current.held_s(now),
                    current.episode,
                    reason="gap_expired",
                )
            ]
        return []

    @property
    def in_gap(self) -> bool:
        """The stable gesture is held through a gap in its sightings (see ``hold_gap_s``)."""
        return self._in_gap

    def _gap_change(
        self, kind: Literal["gap_started", "gap_bridged"], g: StableGesture, now: float
    ) -> GestureChange:
        gap = round(now - g.last_seen_s, 4) if kind == "gap_bridged" else None
        return GestureChange(kind, g.gesture, now, g.held_s(now), g.episode, gap_s=gap)

    def absent_gestures(self) -> frozenset[str]:
        """Gestures the window shows as absent: it is full (N fresh results) and they count fewer than
        K times. Empty while the window is not full, so a gesture seen from the very first result
        (held across a restart) is never reported absent."""
        if len(self._window) < self.n:
            return frozenset()
        counts = {g: 0 for g in GESTURES}
        for e in self._window:
            if e.gesture is not None:
                counts[e.gesture] += 1
        return frozenset(g for g, c in counts.items() if c < self.k)

    def last_seen_s(self, gesture: str) -> float | None:
        """The newest time ``gesture`` counted in the window, or None."""
        times = [e.time_s for e in self._window if e.gesture == gesture]
        return max(times) if times else None

    def _median_distance(self, gesture: str | None = None) -> float | None:
        ds = [
            e.distance_m
            for e in self._window
            if e.distance_m is not None and (gesture is None or e.gesture == gesture)
        ]
        return statistics.median(ds) if ds else None

    def operator_distance_m(self, now: float) -> float | None:
        """Median distance of the counted results in the window, if at least K counted and the newest
        is younger than ``lost_after_s``; otherwise None (the operator's distance is not known)."""
        counted = [e for e in self._window if e.gesture is not None]
        if len(counted) < self.k or now - counted[-1].time_s >= self.lost_after_s - TIME_EPS_S:
            return None
        return self._median_distance()

    def _median_bearing(self, gesture: str | None = None) -> float | None:
        bs = [
            e.bearing_deg
            for e in self._window
            if e.bearing_deg is not None and (gesture is None or e.gesture == gesture)
        ]
        # The newest few only: the yaw steers on this, and an older bearing is a delay in its loop.
        return statistics.median(bs[-BEARING_MEDIAN_OF:]) if bs else None

    def operator_bearing_deg(self, now: float) -> float | None:
        """The operator's bearing: the median bearing of the stable gesture's newest results
        (of all counted results while nothing is stable), under the same conditions as
        ``operator_distance_m``; otherwise None. The median keeps a stray detection elsewhere in the
        picture from pulling the estimate."""
        if self.operator_distance_m(now) is None:
            return None
        stable = self._stable
        if stable is not None:
            b = self._median_bearing(stable.gesture)
            if b is not None:
                return b
        return self._median_bearing()

    @property
    def last_counted(self) -> tuple[float, float | None] | None:
        """``(time_s, bearing_deg)`` of the newest result that counted for any gesture (kept when
        the window is emptied), or None before the first: where and when the operator was last seen."""
        return self._last_counted
