"""The simulator's operator camera is rendered once per picture size, not once per video client."""

from __future__ import annotations

import threading

import numpy as np

from gesture_daemon.sim.simulator import CAMERAS_KEPT, _default_camera_factory


def test_a_reconnecting_client_gets_the_camera_it_had() -> None:
    make = _default_camera_factory(seed=3)
    first = make(640, 360)
    picture = first.frame("palm", "well_lit", "clear", 1.5, 0.0)
    assert picture.shape == (360, 640, 3)
    again = make(640, 360)  # the next TCP client (a reconnect) asks for the same size
    assert again is first
    assert np.array_equal(again.frame("palm", "well_lit", "clear", 1.5, 0.0), picture)


def test_sizes_are_kept_apart_and_bounded() -> None:
    make = _default_camera_factory(seed=3)
    small = make(640, 360)
    big = make(1280, 720)
    assert big is not small and make(640, 360) is small
    for k in range(CAMERAS_KEPT):
        make(320 + 16 * k, 180)
    assert make(1280, 720) is not big  # pushed out by newer sizes, made again


def test_two_streams_rendering_at_once_get_whole_pictures() -> None:
    camera = _default_camera_factory(seed=3)(640, 360)
    pictures: list[np.ndarray] = []

    def render(gesture: str) -> None:
        pictures.append(camera.frame(gesture, "well_lit", "clear", 1.5, 0.0))

    threads = [threading.Thread(target=render, args=(g,)) for g in ("palm", "fist", "palm", "fist")]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    alone = {g: camera.frame(g, "well_lit", "clear", 1.5, 0.0) for g in ("palm", "fist")}
    assert sum(np.array_equal(p, alone["palm"]) for p in pictures) == 2
    assert sum(np.array_equal(p, alone["fist"]) for p in pictures) == 2
