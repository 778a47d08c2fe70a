"""The track lane: which worker of the classifier pool takes the next frame."""

from __future__ import annotations

import pytest

from gesture_daemon.vision.lanes import TrackLane


def test_without_a_tracked_hand_any_free_worker_takes_a_frame() -> None:
    lanes = TrackLane(2)
    assert lanes.choose({0, 1}) == 0
    assert lanes.choose({1}) == 1
    assert lanes.choose(set()) is None


def test_a_tracked_hand_keeps_every_frame_on_its_worker_until_it_is_lost() -> None:
    lanes = TrackLane(2)
    lanes.finished(1, tracking=True)
    assert lanes.lane == 1
    assert lanes.choose({0, 1}) == 1
    assert lanes.choose({0}) is None  # wait for the lane's worker rather than track over a jump
    lanes.finished(1, tracking=True)
    assert lanes.lane == 1 and lanes.lanes_started == 1
    lanes.finished(1, tracking=False)
    assert lanes.lane is None
    assert lanes.choose({0}) == 0


def test_the_other_workers_forget_their_own_track_once_a_lane_begins() -> None:
    lanes = TrackLane(3)
    lanes.finished(2, tracking=True)
    assert [lanes.started(w) for w in (0, 1, 2)] == [True, True, False]
    assert [lanes.started(w) for w in (0, 1)] == [False, False]  # once


def test_a_second_tracker_gives_way_to_the_lane() -> None:
    lanes = TrackLane(2)
    lanes.finished(0, tracking=True)
    lanes.started(1)  # the forget of the lane's start is used up by a frame already in flight
    lanes.finished(1, tracking=True)  # that frame found the hand as well
    assert lanes.lane == 0 and lanes.conflicts == 1
    assert lanes.started(1) is True


def test_a_failed_worker_forgets_and_leaves_the_lane() -> None:
    lanes = TrackLane(2)
    lanes.finished(0, tracking=True)
    lanes.failed(0)
    assert lanes.lane is None
    assert lanes.started(0) is True
    with pytest.raises(ValueError, match="no worker 2"):
        lanes.finished(2, tracking=True)
