"""Holds that survive a blink (``control.hold_gap_s``): timelines through the debouncer and the pilot."""

from __future__ import annotations

from collections.abc import Sequence

import pytest

from gesture_daemon.config import ControlConfig, Settings, WatchdogConfig
from gesture_daemon.control import OperatorRequest
from gesture_daemon.control.debouncer import Debouncer, GestureChange
from tests.control.timeline import RATE_HZ, Timeline

DT = 1 / 30
SPEED = ControlConfig().motion_speed


def make(hold_gap_s: float = 0.3) -> Debouncer:
    return Debouncer(
        k=4,
        n=6,
        min_score=0.5,
        min_distance_m=0.2,
        max_distance_m=4.0,
        lost_after_s=0.5,
        release_k=2,
        hold_gap_s=hold_gap_s,
    )


def play(deb: Debouncer, seq: Sequence[str | None], t0: float = 10.0) -> list[GestureChange]:
    out: list[GestureChange] = []
    for i, g in enumerate(seq):
        out.extend(deb.add(g, 1.0, 1.0, t0 + i * DT))
    return out


def kinds(changes: Sequence[GestureChange]) -> list[tuple[str, str]]:
    return [(c.kind, c.gesture) for c in changes]


# ---------------------------------------------------------------- the debouncer


def test_a_blink_shorter_than_the_gap_keeps_the_episode_and_its_onset() -> None:
    deb = make()
    # 7 frames without it: 8 frame times (0.27 s) from the last sighting to the next, below 0.3 s
    changes = play(deb, ["palm"] * 10 + [None] * 7 + ["palm"] * 10)
    assert kinds(changes) == [("recognized", "palm"), ("gap_started", "palm"), ("gap_bridged", "palm")]
    bridged = changes[-1]
    assert bridged.gap_s == pytest.approx(8 * DT, abs=1e-3)
    stable = deb.stable
    assert stable is not None and stable.episode == 1
    assert stable.onset_s == pytest.approx(10.0 + 3 * DT)  # the hold timer did not restart


def test_without_a_gap_the_same_blink_ends_the_episode() -> None:
    deb = make(hold_gap_s=0.0)
    changes = play(deb, ["palm"] * 10 + [None] * 7 + ["palm"] * 10)
    assert kinds(changes) == [("recognized", "palm"), ("released", "palm"), ("recognized", "palm")]
    assert changes[1].reason == "faded"
    stable = deb.stable
    assert stable is not None and stable.episode == 2


def test_a_gap_longer_than_hold_gap_releases_when_it_runs_out() -> None:
    deb = make()
    changes = play(deb, ["palm"] * 10 + [None] * 20)
    assert kinds(changes) == [("recognized", "palm"), ("gap_started", "palm"), ("released", "palm")]
    released = changes[-1]
    assert released.reason == "gap_expired"
    last_seen = 10.0 + 9 * DT
    assert released.time_s - last_seen == pytest.approx(0.3, abs=DT + 1e-6)
    assert released.time_s - last_seen >= 0.3 - 1e-9
    assert deb.stable is None


def test_expire_ends_a_gap_without_any_result() -> None:
    deb = make()
    play(deb, ["fist"] * 10 + [None] * 5)
    assert deb.in_gap
    last_seen = 10.0 + 9 * DT
    assert deb.expire(last_seen + 0.29) == []
    (change,) = deb.expire(last_seen + 0.3)
    assert (change.kind, change.reason) == ("released", "gap_expired")
    assert not deb.in_gap


def test_a_different_gesture_in_a_gap_ends_the_episode_at_once() -> None:
    deb = make()
    changes = play(deb, ["go"] * 10 + [None] * 5 + ["little_finger"] * 6)
    assert kinds(changes) == [
        ("recognized", "go"),
        ("gap_started", "go"),
        ("released", "go"),
        ("recognized", "little_finger"),
    ]
    assert changes[2].reason == "other_gesture"
    assert changes[2].time_s == pytest.approx(10.0 + 15 * DT)  # the first little finger
    assert changes[3].time_s == pytest.approx(10.0 + 18 * DT)  # freshly debounced, 4 of 6


def test_a_gap_is_not_opened_by_another_gesture() -> None:
    # go falls below R on frames that count for fist: that is another gesture, not a missed hand.
    deb = make()
    changes = play(deb, ["go"] * 10 + ["fist"] * 3)
    assert kinds(changes) == [("recognized", "go")]  # fist 3 of 6, go 3 of 6: go holds on R
    changes = play(deb, ["fist"] * 2, t0=10.0 + 13 * DT)
    assert kinds(changes) == [("released", "go"), ("recognized", "fist")]
    assert changes[0].reason == "replaced"


def test_hold_gap_must_stay_below_the_operator_lost_time() -> None:
    with pytest.raises(ValueError, match="hold_gap_s"):
        Debouncer(
            k=4, n=6, min_score=0.5, min_distance_m=0.2, max_distance_m=4.0, lost_after_s=0.3, hold_gap_s=0.3
        )
    with pytest.raises(ValueError, match=r"control\.hold_gap_s .* watchdog\.operator_lost_s"):
        Settings(control=ControlConfig(hold_gap_s=0.5), watchdog=WatchdogConfig(operator_lost_s=0.5))


# ---------------------------------------------------------------- the pilot


def blink_timeline(hold_gap_s: float) -> Timeline:
    return Timeline(Settings(control=ControlConfig(hold_gap_s=hold_gap_s)))


def takeoff_time(tl: Timeline) -> float:
    (accepted,) = tl.events("command_accepted", command="takeoff")
    return accepted.time_s - tl.start_s


@pytest.mark.parametrize(("hold_gap_s", "episodes", "takeoff_tick"), [(0.3, 1, 3 + 30), (0.0, 2, 31 + 30)])
def test_a_takeoff_hold_survives_a_blink_of_the_tracker_only_with_the_gap(
    hold_gap_s: float, episodes: int, takeoff_tick: int
) -> None:
    tl = blink_timeline(hold_gap_s)
    tl.run(0.7, "palm")
    tl.run(7 / RATE_HZ, None)
    tl.run(1.5, "palm")
    # with the gap: one episode, its hold counted from the first onset (3 frames in); without it the
    # blink ends the episode and the hold starts again when the palm is back (tick 28, onset 31).
    assert len(tl.events("gesture_recognized", gesture="palm")) == episodes
    assert takeoff_time(tl) == pytest.approx(takeoff_tick / RATE_HZ, abs=1e-6)
    assert bool(tl.events("gesture_gap_bridged")) == (episodes == 1)


def test_a_hold_that_runs_out_in_a_gap_fires_only_when_the_hand_is_seen_again() -> None:
    tl = blink_timeline(0.3)
    tl.run(28 / RATE_HZ, "palm")  # onset at tick 3, last seen at tick 27
    ds = tl.run(7 / RATE_HZ, None)  # the one-second hold runs out at tick 33, unseen for 0.2 s
    assert not tl.events("command_accepted")
    assert all(d.gesture == "palm" for d in ds)
    tl.tick("palm")
    assert takeoff_time(tl) == pytest.approx(35 / RATE_HZ, abs=1e-6)


def test_a_hold_whose_hand_has_gone_never_fires() -> None:
    tl = blink_timeline(0.3)
    tl.run(28 / RATE_HZ, "palm")
    tl.run(1.0, None)
    assert not tl.events("command_accepted")
    (released,) = tl.events("gesture_released", gesture="palm")
    assert released.fields["reason"] == "gap_expired"


def flying(hold_gap_s: float = 0.3) -> Timeline:
    tl = blink_timeline(hold_gap_s)
    tl.take_off()
    assert tl.last.phase == "flying"
    return tl


def test_motion_hovers_within_release_hover_in_a_gap_and_resumes_when_the_hand_returns() -> None:
    tl = flying()
    tl.arm_and_move("go")
    tl.run(0.5, "go")
    last_seen = tl.last.time_s
    ds = tl.run(7 / RATE_HZ, None)
    assert all(d.gesture == "go" for d in ds)  # the episode goes on
    assert all(d.motion is None for d in ds if d.time_s - last_seen >= 0.2 - 1e-9)
    assert all(d.time_s - last_seen < 0.2 for d in ds if d.motion is not None)
    d = tl.tick("go")
    assert d.motion == (-SPEED, 0.0, 0.0, 0.0)
    assert len(tl.events("gesture_recognized", gesture="go")) == 1


def test_another_gesture_in_a_gap_stops_motion_at_once() -> None:
    tl = flying()
    tl.arm_and_move("go")
    tl.run(0.5, "go")
    tl.run(5 / RATE_HZ, None)
    d = tl.tick("palm")
    assert d.motion is None and d.gesture is None
    (released,) = tl.events("gesture_released", gesture="go")
    assert released.fields["reason"] == "other_gesture"


def test_a_held_motion_gesture_does_not_arm_itself_by_blinking() -> None:
    tl = flying()
    tl.arm_and_move("go")
    tl.pilot.feed(OperatorRequest("hover", "console"), tl.now)  # disarms; go is still held
    ds = tl.run(0.3, "go")
    for _ in range(3):  # blinks inside the gap, the hold never ends
        ds += tl.run(4 / RATE_HZ, None)
        ds += tl.run(0.3, "go")
    assert all(d.motion is None for d in ds)
    assert len(tl.events("gesture_recognized", gesture="go")) == 1
    tl.run(0.5, None)  # released for real, then shown afresh: armed
    assert tl.arm_and_move("go").motion == (-SPEED, 0.0, 0.0, 0.0)
