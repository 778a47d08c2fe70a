"""Issue #23, Tello flight safety: each defect as a timeline through ``TelloLink.tick``, no sockets.

A ``Timeline`` advances a fake clock at the command loop's 30 Hz, runs the link's tick, records what
it would send (the link's ``sink``), and plays a scripted drone: a reply to each command after a
delay (or none: lost), the height it then shows, and a state line every 0.1 s. Tests change the
script, the pilot's wants and the daemon's health between steps, and read the wire.
"""

from __future__ import annotations

import itertools
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field, replace

from gesture_daemon.control.events import DroneStatus
from gesture_daemon.link.tello_link import STATE_SILENCE_S, TelloLink
from gesture_daemon.link.tello_status import TelloPhase
from gesture_daemon.tello import commands as tc
from gesture_daemon.tello.state import TelloState, encode_state

from .tello_wants import Wants

RATE_HZ = 30.0
DT = 1.0 / RATE_HZ
GROUND = TelloState(
    pitch=0, roll=0, yaw=0, vgx=0, vgy=0, vgz=0, templ=44, temph=47, tof=10, h=0, bat=87, baro=17.8, time=0
)


@dataclass
class Act:
    """How the drone answers one command: ``reply`` after ``after_s`` (None: lost), then shows ``h``."""

    reply: str | None = "ok"
    after_s: float = 0.02
    h: int | None = None


DEFAULT_ACTS = {
    "takeoff": Act("ok", 1.0, h=80),
    "land": Act("ok", 1.0, h=0),
    "emergency": Act("ok", 0.02, h=0),
}


@dataclass
class Drone:
    """The scripted Tello: ``script[name]`` acts are used first in first out, then the default."""

    h: int = 0
    tof: int | None = None  # None: follows h (10 on the floor)
    vgz: int = 0
    sends_state: bool = True
    hears: bool = True
    script: dict[str, deque[Act]] = field(default_factory=dict)
    pending: list[tuple[float, str | None, int | None]] = field(default_factory=list)

    def plan(self, name: str, *acts: Act) -> None:
        self.script.setdefault(name, deque()).extend(acts)

    def act_for(self, name: str) -> Act:
        queue = self.script.get(name)
        if queue:
            return queue.popleft()
        return DEFAULT_ACTS.get(name, Act())

    def line(self) -> bytes:
        tof = self.tof if self.tof is not None else max(0, self.h) + 10
        return encode_state(replace(GROUND, h=self.h, tof=tof, vgz=self.vgz))


class Timeline:
    def __init__(self, *, sdk: bool = True) -> None:
        self.t = 0.0
        self.wants = Wants()
        self.healthy = True
        self.drone = Drone()
        self.wire: list[tuple[float, str]] = []
        self.statuses: list[DroneStatus] = []
        self._next_state_s = 0.0
        self.link = TelloLink(
            "192.168.10.1",
            8889,
            8890,
            11111,
            rate_hz=RATE_HZ,
            decide=lambda now: self.wants,
            healthy=lambda now: self.healthy,
            on_status=lambda status, now: self.statuses.append(status),
            on_frame=lambda frame, now: None,
            clock=lambda: self.t,
            sink=self._on_datagram,
        )
        if sdk:
            self.until(lambda: self.link.streaming and self.link.tracker.phase is not None, 2.0)

    def _on_datagram(self, data: bytes) -> None:
        text = data.decode("ascii")
        self.wire.append((self.t, text))
        name = text.split(" ", 1)[0]
        if name == "rc" or not self.drone.hears:
            return
        act = self.drone.act_for(name)
        self.drone.pending.append((self.t + act.after_s, act.reply, act.h))

    def step(self) -> None:
        self.t = round(self.t + DT, 9)
        self.link.tick(self.t)
        due = [p for p in self.drone.pending if p[0] <= self.t]
        self.drone.pending = [p for p in self.drone.pending if p[0] > self.t]
        for _, reply, h in due:
            if h is not None:
                self.drone.h = h
            if reply is not None and self.drone.hears:
                self.link.feed_reply(reply.encode("ascii"), self.t)
        if self.t >= self._next_state_s:
            self._next_state_s = self.t + 0.1
            if self.drone.sends_state and self.link.sdk_mode:
                self.link.feed_state(self.drone.line(), self.t)

    def run(self, seconds: float) -> None:
        end = self.t + seconds
        while self.t < end - 1e-9:
            self.step()

    def until(self, pred: Callable[[], bool], limit_s: float) -> float:
        """Step until ``pred``; returns the time it took (fails after ``limit_s`` of fake time)."""
        start = self.t
        while not pred():
            assert self.t - start < limit_s, f"not within {limit_s} s (t={self.t:.2f})"
            self.step()
        return self.t - start

    def sent(self, name: str, since: float = 0.0) -> list[tuple[float, str]]:
        return [(t, c) for t, c in self.wire if t >= since and c.split(" ", 1)[0] == name]

    def fly(self) -> None:
        """Take off (the default script) and wait until the link flies."""
        self.wants.airborne = True
        self.until(lambda: self.link.tracker.phase is TelloPhase.FLYING, 3.0)


# ---- 1: a take-off nobody asked for -----------------------------------------------------------------


def test_held_takeoff_is_one_takeoff_and_land_clears_the_queue() -> None:
    tl = Timeline(sdk=False)
    tl.drone.plan("streamon", Act(None))  # the streamon reply is lost: it waits 7 s
    tl.until(lambda: tl.link.sdk_mode, 1.0)
    tl.wants.airborne = True  # the palm is held through the wait
    tl.run(5.0)
    assert tl.sent("takeoff") == []  # nothing goes while a command waits for its reply
    assert tl.link.matcher.queued <= 1
    tl.until(lambda: tl.link.tracker.phase is TelloPhase.FLYING, 8.0)
    tl.run(1.0)
    assert len(tl.sent("takeoff")) == 1
    tl.wants.airborne = False  # land
    tl.until(lambda: tl.link.tracker.phase is TelloPhase.LANDED, 5.0)
    assert tl.link.matcher.queued == 0
    landed_at = tl.t
    tl.wants.airborne = True  # the pilot's bit comes back (a new hold): one take-off, no more
    tl.run(4.0)
    assert len(tl.sent("takeoff", since=landed_at)) == 1
    assert tl.link.matcher.counters["rejected"] == 0


def test_land_and_emergency_clear_the_queue() -> None:
    tl = Timeline()
    tl.fly()
    tl.drone.plan("stop", Act(None))
    for _ in range(3):
        tl.link.matcher.submit(tc.stop(), tl.t)
    assert tl.link.matcher.queued == 2
    tl.wants.airborne = False
    tl.step()
    assert tl.link.matcher.queued == 0 and tl.sent("land")
    tl.wants.emergency = True
    tl.link.matcher.submit(tc.stop(), tl.t)
    assert tl.link.matcher.queued == 1
    tl.step()
    assert tl.link.matcher.queued == 0 and tl.sent("emergency")


# ---- 2: a late take-off ok confirms land ------------------------------------------------------------


def test_late_takeoff_ok_does_not_confirm_land() -> None:
    tl = Timeline()
    tl.drone.plan("takeoff", Act("ok", 1.5, h=100))
    tl.drone.plan("land", Act(None), Act("ok", 1.0, h=0))  # the first land changes nothing
    tl.wants.airborne = True
    tl.until(lambda: tl.sent("takeoff"), 1.0)
    tl.run(0.3)
    tl.drone.h = 50  # climbing
    tl.run(0.2)
    tl.wants.airborne = False  # land during the take-off
    tl.until(lambda: tl.sent("land"), 0.2)
    tl.run(1.5)  # the take-off's ok arrives: it must not count as the land's
    assert tl.drone.h == 100
    assert tl.link.tracker.phase is not TelloPhase.LANDED
    assert tl.statuses[-1].flying
    tl.until(lambda: len(tl.sent("land")) == 2, 4.0)  # still landing: the land is sent again
    assert tl.link.tracker.phase is TelloPhase.LANDING and tl.drone.h == 100
    tl.until(lambda: tl.link.tracker.phase is TelloPhase.LANDED, 2.0)
    assert tl.drone.h == 0


def test_height_above_20_cm_is_flying_whatever_a_reply_said() -> None:
    """Believed landed (whatever put it there) while the lines say 100 cm: flying, and the pilot,
    who wants it down, gets its land."""
    tl = Timeline()
    assert tl.link.tracker.phase is TelloPhase.LANDED
    tl.drone.h = 100
    tl.until(lambda: tl.link.tracker.phase is TelloPhase.FLYING, 0.5)
    assert tl.statuses[-1].airborne
    tl.until(lambda: tl.sent("land"), 0.1)
    assert tl.sent("takeoff") == []


# ---- 3: an unhealthy daemon withholds land ----------------------------------------------------------


def test_unhealthy_daemon_still_lands_and_retries() -> None:
    tl = Timeline()
    tl.fly()
    tl.healthy = False
    tl.drone.plan("land", Act(None, h=None), Act("ok", 1.0, h=0))  # the first land is lost
    tl.wants.airborne = False
    tl.wants.keepalive = False
    tl.until(lambda: tl.sent("land"), 0.2)
    tl.until(lambda: len(tl.sent("land")) >= 2, 4.0)  # the retry goes too
    tl.until(lambda: tl.link.tracker.phase is TelloPhase.LANDED, 3.0)


# ---- 4: a false "landed" in flight --------------------------------------------------------------------


def test_h_below_takeoff_point_with_tof_up_is_not_landed() -> None:
    tl = Timeline()
    tl.fly()
    tl.wants.motion = (0.0, -0.15, -0.15, 0.0)
    tl.run(0.5)
    assert tl.sent("rc")[-1][1] == "rc 0 15 -15 0"
    tl.drone.h, tl.drone.tof = -2, 60  # below the take-off point (a table take-off), 60 cm up
    mark = tl.t
    tl.run(2.0)
    assert tl.link.tracker.phase is TelloPhase.FLYING
    assert tl.sent("takeoff", since=mark) == []
    assert len(tl.sent("rc", since=mark)) > 50  # the sticks keep flowing


def test_every_exit_from_flying_zeroes_the_sticks() -> None:
    tl = Timeline()
    tl.fly()
    tl.wants.motion = (0.0, -0.15, -0.15, 0.0)
    tl.run(0.3)
    tl.drone.h = 0  # it lands by itself (its 15 s rule, a flat battery)
    tl.until(lambda: tl.link.tracker.phase is TelloPhase.LANDED, 1.0)
    tl.run(0.5)
    assert tl.sent("rc")[-1][1] == "rc 0 0 0 0"
    assert len(tl.sent("takeoff")) == 1  # the held bit is no new gesture


def test_land_from_flying_zeroes_the_sticks_first() -> None:
    tl = Timeline()
    tl.fly()
    tl.wants.motion = (0.2, 0.0, 0.0, 0.0)
    tl.run(0.3)
    tl.wants.airborne = False
    tl.until(lambda: tl.sent("land"), 0.2)
    last_two = [c for _, c in tl.wire][-2:]
    assert last_two == ["rc 0 0 0 0", "land"]


# ---- 6: Wi-Fi loss and reboot -------------------------------------------------------------------------


def test_state_silence_enters_sdk_mode_and_the_stream_again() -> None:
    tl = Timeline()
    tl.link.feed_video(b"\x00\x00\x00\x01\x67" + bytes(1455), tl.t)  # half a frame in the reassembler
    old_reassembler = tl.link.reassembler
    mark = tl.t
    tl.drone.hears = False
    tl.drone.sends_state = False  # Wi-Fi lost (or a reboot)
    tl.run(STATE_SILENCE_S + 0.2)
    assert not tl.link.sdk_mode and tl.link.reassembler is not old_reassembler
    assert tl.link.counters["sdk_reentries"] == 1
    tl.run(3.0)
    assert len(tl.sent("command", since=mark)) >= 1
    tl.drone.hears = True
    tl.drone.sends_state = True  # back
    tl.until(lambda: tl.link.sdk_mode and tl.link.streaming, 8.0)
    assert tl.sent("streamon", since=mark)
    tl.run(2.0)
    assert tl.link.sdk_mode and tl.link.counters["sdk_reentries"] == 1


def test_failed_streamon_is_retried_with_bounded_backoff() -> None:
    tl = Timeline(sdk=False)
    tl.drone.plan("streamon", *[Act("error")] * 6)
    tl.until(lambda: tl.link.streaming, 60.0)
    times = [t for t, _ in tl.sent("streamon")]
    assert len(times) == 7
    gaps = [round(b - a) for a, b in itertools.pairwise(times)]  # plus the reply's 1-2 ticks
    assert gaps == [1, 2, 4, 8, 8, 8]


# ---- 7: a refused take-off ----------------------------------------------------------------------------


def test_refused_takeoff_needs_a_fresh_gesture() -> None:
    tl = Timeline()
    tl.drone.plan("takeoff", Act("error No valid imu", 0.05))
    tl.wants.airborne = True
    tl.run(3.0)  # held on
    assert len(tl.sent("takeoff")) == 1
    assert tl.link.tracker.phase is TelloPhase.LANDED
    tl.wants.airborne = False  # released
    tl.run(0.2)
    tl.wants.airborne = True  # and held again
    tl.until(lambda: tl.link.tracker.phase is TelloPhase.FLYING, 3.0)
    assert len(tl.sent("takeoff")) == 2


# ---- 8: a lost take-off reply -------------------------------------------------------------------------


def test_lost_takeoff_reply_flies_from_steady_state_lines() -> None:
    tl = Timeline()
    tl.drone.plan("takeoff", Act(None, 1.0, h=80))
    tl.wants.airborne = True
    tl.until(lambda: tl.sent("takeoff"), 0.2)
    took = tl.until(lambda: tl.link.tracker.phase is TelloPhase.FLYING, 4.0)
    assert took < 2.5  # a second of steady lines after it reached its height, not the 20 s time-out
    tl.run(0.2)
    assert tl.sent("rc")
