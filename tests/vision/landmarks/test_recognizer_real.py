"""The landmark recognizer on real photographs: still images, small hands in drone-sized frames,
the video path's tracking and search, and 720p frames."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from gesture_daemon.config import VisionConfig
from gesture_daemon.synth.scene import background
from gesture_daemon.vision.backends import make_recognizer
from gesture_daemon.vision.landmarks.recognizer import (
    REACQUIRE_FRAMES,
    REACQUIRE_LATER_EVERY,
    LandmarkRecognizer,
)
from gesture_daemon.vision.landmarks.search import schedule, search_levels

from .conftest import Photo, pick

WANT = {"fist": "fist", "palm": "palm", "two_fingers": "v_shape"}


def _inside(box: tuple[int, int, int, int], truth: tuple[int, int, int, int]) -> bool:
    cx, cy = box[0] + box[2] / 2, box[1] + box[3] / 2
    return truth[0] <= cx <= truth[0] + truth[2] and truth[1] <= cy <= truth[1] + truth[3]


@pytest.mark.parametrize("label", sorted(WANT))
def test_still_photographs_give_the_gesture_on_the_hand(recognizer: LandmarkRecognizer, label: str) -> None:
    right = 0
    for photo in pick(label, 4):
        d = recognizer.recognize_full(photo.image())
        if d is None:
            continue  # a miss is allowed once (a backlit fist, say); a wrong gesture never
        assert d.gesture == WANT[label], (photo.path, d)
        assert _inside(d.box, photo.box)
        right += 1
        assert d.backend == "landmarks" and d.landmarks is not None and len(d.landmarks) == 21
        assert d.presence is not None and d.presence >= 0.8
        assert d.handedness in ("left", "right")
        # bearing: positive right of the picture's centre, from the wrist
        wrist_x = d.landmarks[0][0]
        assert (d.bearing_deg > 0) == (wrist_x > 320)
    assert right >= 3


@pytest.mark.parametrize("label", ["three_fingers", "four_fingers"])
def test_other_poses_are_no_gesture(recognizer: LandmarkRecognizer, label: str) -> None:
    for photo in pick(label, 3):
        assert recognizer.recognize_full(photo.image()) is None, photo.path


def test_an_empty_room_is_no_gesture(recognizer: LandmarkRecognizer) -> None:
    for seed in range(3):
        for style in ("clear", "cluttered"):
            room = background(style, 640, 360, np.random.default_rng(seed))
            assert recognizer.recognize_full(room) is None


def _drone_frame(
    photo: Photo, hand_px: int, width: int = 640, height: int = 360, shift_x: int = 0
) -> tuple[np.ndarray, tuple[int, int, int, int]]:
    """The photograph shrunk so its hand is ``hand_px`` tall, in a room, hand near the middle."""
    img = photo.image()
    s = hand_px / photo.box[3]
    small = cv2.resize(img, (round(img.shape[1] * s), round(img.shape[0] * s)), interpolation=cv2.INTER_AREA)
    frame = background("clear", width, height, np.random.default_rng(3)).copy()
    bx, by = photo.box[0] * s, photo.box[1] * s
    ox = round(width / 2 - bx - photo.box[2] * s / 2) + shift_x
    oy = round(height / 2 - by - hand_px / 2)
    h, w = small.shape[:2]
    x0, y0, x1, y1 = max(0, ox), max(0, oy), min(width, ox + w), min(height, oy + h)
    frame[y0:y1, x0:x1] = small[y0 - oy : y1 - oy, x0 - ox : x1 - ox]
    truth = (round(bx + ox), round(by + oy), round(photo.box[2] * s), hand_px)
    return frame, truth


def test_a_small_hand_in_a_drone_frame(recognizer: LandmarkRecognizer) -> None:
    photo = pick("palm", 1)[0]
    frame, truth = _drone_frame(photo, 45)
    d = recognizer.recognize_full(frame)
    assert d is not None and d.gesture == "palm" and _inside(d.box, truth)
    # the distance follows the hand's size: a 45 px hand is far, about 1.5 m with the drone's camera
    assert 0.8 < d.distance_m < 3.0


def test_video_path_searches_one_view_per_frame_then_tracks_without_the_palm_detector() -> None:
    rec = LandmarkRecognizer(VisionConfig(backend="landmarks"))
    photo = pick("fist", 1)[0]
    frames = [_drone_frame(photo, 60, shift_x=3 * i) for i in range(40)]
    views = schedule(
        search_levels(640, 360, rec.config.landmarks.search_tiles, rec.config.landmarks.tile_overlap)
    )
    found_at = None
    for i, (frame, _truth) in enumerate(frames):
        calls = rec.palms.calls
        d = rec.recognize(frame)
        if not rec.tracking:
            assert rec.palms.calls == calls + 1  # one view per frame while searching
        if d is not None:
            found_at = i
            break
    assert found_at is not None and found_at < len(views)  # within one pass of the schedule
    calls = rec.palms.calls
    for frame, truth in frames[found_at + 1 :]:
        d = rec.recognize(frame)
        assert d is not None and d.gesture == "fist" and _inside(d.box, truth)
    assert rec.palms.calls == calls  # the moving hand was tracked, never searched for again
    rec.reset()
    assert not rec.tracking


def test_a_lost_hand_is_searched_for_again() -> None:
    rec = LandmarkRecognizer(VisionConfig(backend="landmarks"))
    photo = pick("palm", 1)[0]
    frame, _ = _drone_frame(photo, 120)
    for _ in range(30):
        if rec.recognize(frame) is not None:
            break
    assert rec.tracking
    empty = background("clear", 640, 360, np.random.default_rng(3))
    calls = rec.palms.calls
    assert rec.recognize(empty) is None
    assert not rec.tracking and rec.palms.calls == calls + 1  # lost: the same frame starts the search
    # and looks first where the hand was, then every other step, at a view around the lost region
    lost_view = rec.last_view
    assert lost_view is not None
    x, _y, side, _ = lost_view
    assert x <= 320 <= x + side and side <= 360  # the hand was in the middle of the frame
    rec.recognize(empty)
    assert rec.last_view != lost_view  # the schedule's turn
    rec.recognize(empty)
    assert rec.last_view == lost_view
    for _ in range(REACQUIRE_FRAMES - 3):
        rec.recognize(empty)
    # later, every REACQUIRE_LATER_EVERY steps a wider view around the same place
    views = []
    for _ in range(2 * REACQUIRE_LATER_EVERY):
        rec.recognize(empty)
        views.append(rec.last_view)
    wide = views[REACQUIRE_LATER_EVERY - 1]  # steps 46..53: the wide view on 49 and 53
    assert wide is not None and views[-1] == wide and views.count(wide) == 2
    assert wide[2] == wide[3] >= round(0.6 * 360)  # at least the coarsest tile
    assert abs(wide[0] + wide[2] / 2 - (x + side / 2)) <= 1  # centred where the lost view was


def test_reacquire_view_is_square_inside_the_frame_and_around_the_region() -> None:
    from gesture_daemon.vision.landmarks.recognizer import reacquire_view
    from gesture_daemon.vision.landmarks.region import Region

    x, y, w, h = reacquire_view(Region(630.0, 10.0, 50.0), 640, 360, [0.6, 0.4])
    assert w == h == 144 and x + w == 640 and y == 0  # at least the finest tile, pushed inside
    x, y, w, h = reacquire_view(Region(320.0, 180.0, 100.0), 640, 360, [0.6, 0.4])
    assert (w, h) == (200, 200) and (x + w / 2, y + h / 2) == (320, 180)
    x, y, w, h = reacquire_view(Region(320.0, 180.0, 50.0), 640, 360, [0.6, 0.4], wide=True)
    assert (w, h) == (216, 216) and (x + w / 2, y + h / 2) == (320, 180)  # the coarsest tile


def test_720p_frames_are_taken_as_they_are() -> None:
    rec = make_recognizer(VisionConfig(backend="landmarks"))
    photo = pick("two_fingers", 1)[0]
    frame, truth = _drone_frame(photo, 54 * 2, width=1280, height=720)
    d = rec.recognize_full(frame)
    assert d is not None and d.gesture == "v_shape" and _inside(d.box, truth)


def test_720p_frames_are_searched_with_the_finer_hd_tiles() -> None:
    """A far operator's hand is a smaller part of a 720p picture: its search adds a finer level."""
    rec = LandmarkRecognizer(VisionConfig(backend="landmarks"))
    lm = rec.config.landmarks
    assert min(lm.search_tiles_hd) < min(lm.search_tiles)

    def sides(width: int, height: int) -> set[int]:
        empty = background("clear", width, height, np.random.default_rng(5))
        n = len(schedule(search_levels(width, height, lm.search_tiles_hd, lm.tile_overlap)))
        seen = set()
        for _ in range(n):  # one whole cycle of the longer (720p) schedule
            assert rec.recognize(empty) is None
            assert rec.last_view is not None
            seen.add(rec.last_view[2])
        return seen

    assert sides(640, 360) == {640, round(0.6 * 360), round(0.4 * 360)}
    assert sides(1280, 720) == {1280} | {round(t * 720) for t in lm.search_tiles_hd}
