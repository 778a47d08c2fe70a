"""K-of-N debouncing, onsets, releases, loss of sight and what counts."""

from __future__ import annotations

import math
from collections.abc import Sequence

import pytest

from gesture_daemon.control.debouncer import Debouncer

DT = 1 / 30


def make(k: int = 4, n: int = 6, lost_after_s: float = 0.2) -> Debouncer:
    return Debouncer(
        k=k, n=n, min_score=0.5, min_distance_m=0.2, max_distance_m=4.0, lost_after_s=lost_after_s
    )


def play(deb: Debouncer, seq: Sequence[str | None], t0: float = 10.0) -> list[tuple[float, str, str]]:
    out: list[tuple[float, str, str]] = []
    for i, g in enumerate(seq):
        for ch in deb.add(g, 1.0, 1.0, t0 + i * DT):
            out.append((round(ch.time_s - t0, 4), ch.kind, ch.gesture))
    return out


def test_four_of_six_becomes_stable_on_the_fourth_sighting_despite_flicker() -> None:
    deb = make()
    changes = play(deb, ["palm", None, "palm", None, "palm", "palm"])
    assert changes == [(round(5 * DT, 4), "recognized", "palm")]
    stable = deb.stable
    assert stable is not None and stable.gesture == "palm"
    assert stable.onset_s == pytest.approx(10.0 + 5 * DT)


def test_three_of_six_alternating_never_becomes_stable() -> None:
    deb = make()
    assert play(deb, ["fist", None] * 10) == []
    assert deb.stable is None


def test_two_different_gestures_flickering_count_separately() -> None:
    deb = make()
    assert play(deb, ["go", "palm", "go", "palm", "go", "palm", "go", "palm"]) == []


def test_release_when_the_gesture_falls_below_k() -> None:
    deb = make()
    changes = play(deb, ["go"] * 6 + [None] * 3)
    assert [c[1:] for c in changes] == [("recognized", "go"), ("released", "go")]
    assert changes[1][0] == pytest.approx(8 * DT, abs=1e-3)  # third frame without it


def test_switching_gesture_releases_the_old_and_recognises_the_new() -> None:
    deb = make()
    changes = play(deb, ["go"] * 6 + ["little_finger"] * 6)
    assert [c[1:] for c in changes] == [
        ("recognized", "go"),
        ("released", "go"),
        ("recognized", "little_finger"),
    ]
    assert deb.stable is not None and deb.stable.episode == 2


def test_lost_after_no_sighting_and_window_starts_over() -> None:
    deb = make()
    play(deb, ["palm"] * 6)
    assert deb.expire(10.0 + 5 * DT + 0.19) == []
    lost = deb.expire(10.0 + 5 * DT + 0.2)
    assert [(c.kind, c.gesture) for c in lost] == [("lost", "palm")]
    assert deb.stable is None
    # One sighting after the loss is not enough: the old positives were forgotten.
    assert deb.add("palm", 1.0, 1.0, 11.0) == []
    assert deb.stable is None


def test_gap_in_results_empties_the_window() -> None:
    deb = make()
    play(deb, ["palm", "palm", "palm"])
    # A long pause without any result, then one sighting: 3 old + 1 new must not make 4 of 6.
    assert deb.add("palm", 1.0, 1.0, 12.0) == []
    assert deb.stable is None


@pytest.mark.parametrize(
    ("gesture", "score", "distance", "reason"),
    [
        (None, 1.0, 1.0, "no_hand"),
        ("thumbs_up", 1.0, 1.0, "unknown_gesture"),
        ("palm", 0.1, 1.0, "low_score"),
        ("palm", math.nan, 1.0, "low_score"),
        ("palm", 1.0, None, "distance"),
        ("palm", 1.0, 0.1, "distance"),
        ("palm", 1.0, 9.0, "distance"),
        ("palm", 1.0, math.inf, "distance"),
    ],
)
def test_implausible_results_do_not_count(
    gesture: str | None, score: float, distance: float | None, reason: str
) -> None:
    deb = make()
    for i in range(12):
        assert deb.add(gesture, score, distance, 10.0 + i * DT) == []
    assert deb.stable is None
    assert deb.not_counted[reason] == 12
    assert deb.counted == 0


def test_current_gesture_is_kept_when_two_reach_k() -> None:
    deb = make(k=2, n=6)
    play(deb, ["go", "go", "palm", "palm", "palm", "go"])
    assert deb.stable is not None and deb.stable.gesture == "go"


def test_operator_distance_is_the_median_of_counted_results_and_goes_stale() -> None:
    deb = make()
    for i, d in enumerate([1.0, 3.0, 1.1, 0.9, 1.2]):
        deb.add("v_shape", 1.0, d, 10.0 + i * DT)
    t_last = 10.0 + 4 * DT
    assert deb.operator_distance_m(t_last) == pytest.approx(1.1)
    assert deb.operator_distance_m(t_last + 0.2) is None


def test_configure_keeps_the_newest_results_and_rejects_bad_k() -> None:
    deb = make()
    play(deb, ["palm"] * 6)
    deb.configure(k=2, n=3, min_score=0.5, min_distance_m=0.2, max_distance_m=4.0, lost_after_s=0.2)
    assert deb.stable is not None and deb.stable.gesture == "palm"
    with pytest.raises(ValueError):
        deb.configure(k=5, n=3, min_score=0.5, min_distance_m=0.2, max_distance_m=4.0, lost_after_s=0.2)


def test_hysteresis_keeps_a_hold_through_missed_frames() -> None:
    deb = Debouncer(
        k=4, n=6, min_score=0.5, min_distance_m=0.2, max_distance_m=4.0, lost_after_s=0.2, release_k=2
    )
    seq = ["fist"] * 4 + ["fist", None, None, "fist", None, "fist", None, None, "fist"]
    changes = play(deb, seq)
    assert changes == [(round(3 * DT, 4), "recognized", "fist")]  # never released: one episode
    # without hysteresis the same frames release and re-recognise the fist (a new episode, a new hold)
    plain = play(make(), seq)
    assert ("released" in {kind for _, kind, _ in plain}) and len(plain) > 1


def test_hysteresis_releases_when_the_gesture_is_really_gone() -> None:
    deb = Debouncer(
        k=4, n=6, min_score=0.5, min_distance_m=0.2, max_distance_m=4.0, lost_after_s=1.0, release_k=2
    )
    changes = play(deb, ["go"] * 6 + [None] * 5)
    assert changes[-1][1:] == ("released", "go")
    assert changes[-1][0] == round(10 * DT, 4)  # on the fifth empty frame: 1 of 6 left


def test_hysteresis_gives_way_to_another_gesture_reaching_k() -> None:
    deb = Debouncer(
        k=4, n=6, min_score=0.5, min_distance_m=0.2, max_distance_m=4.0, lost_after_s=1.0, release_k=2
    )
    changes = play(deb, ["palm"] * 6 + ["v_shape"] * 4)
    assert [c[1:] for c in changes] == [
        ("recognized", "palm"),
        ("released", "palm"),
        ("recognized", "v_shape"),
    ]


def test_release_k_above_k_is_refused() -> None:
    with pytest.raises(ValueError):
        Debouncer(k=3, n=6, min_score=0, min_distance_m=0.2, max_distance_m=4, lost_after_s=0.2, release_k=4)


def test_bearing_is_the_median_of_the_newest_results_of_the_steady_gesture() -> None:
    deb = make()
    t = 10.0
    changes = []
    for i, b in enumerate([10.0, 11.0, 12.0, 13.0]):
        changes += deb.add("palm", 1.0, 1.0, t + i * DT, bearing_deg=b)
    recognized = [c for c in changes if c.kind == "recognized"]
    assert recognized and recognized[0].bearing_deg == pytest.approx(12.0)  # median of 11, 12, 13
    now = t + 4 * DT
    deb.add("palm", 1.0, 1.0, now, bearing_deg=40.0)  # one stray result does not pull it
    assert deb.operator_bearing_deg(now) == pytest.approx(13.0)
    deb.add("fist", 1.0, 1.0, now + DT, bearing_deg=-30.0)  # another gesture's result is not palm's
    assert deb.operator_bearing_deg(now + DT) == pytest.approx(13.0)
    assert deb.last_counted == (pytest.approx(now + DT), -30.0)
    # out of sight: no bearing to steer on, but where and when they were last seen is kept
    later = now + 1.0
    deb.expire(later)
    assert deb.operator_bearing_deg(later) is None
    assert deb.last_counted is not None and deb.last_counted[1] == -30.0
    deb.add(None, 0.0, None, later, bearing_deg=5.0)  # no hand: its bearing is not the operator's
    assert deb.last_counted[1] == -30.0
