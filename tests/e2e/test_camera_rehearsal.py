"""Rehearsal with a real camera source: real palm, then real fist photographs take off and land the drone.

A video is built at test time from photographs of real hands (``tests/data/hands-real``, from the
HandsDataset, Apache-2.0): black, then palm photographs, black, then fist photographs, black. It becomes the
simulated drone's front camera (``sim.camera_source``, the path ``--camera`` takes), is sent through
the simulator's H.264/PaVE stream, and the daemon, with the backend under test, must take off on
the palms and land on the fists; the simulator's own track must show it.

The photographs are chosen from the annotations alone (one hand in the picture, a hand box
between ``MIN_BOX_PX`` and ``MAX_BOX_PX`` tall after fitting to 640x360, spread over the recording
sessions), never by asking a recognizer which ones it gets right. Each is held 2 s, as a person
rehearsing holds a gesture. A person rehearsing stands within arm's reach of the webcam, so their
hand is at least about 100 px tall in the picture: the cascade backend searches from 80 px
(``BACKEND_VISION``), which skips the small scales that cost most of a sweep.
"""

from __future__ import annotations

import collections
import csv
from fractions import Fraction
from pathlib import Path

import av
import cv2
import numpy as np
import pytest

from gesture_daemon.sim.camera_source import SharedCamera, fit_frame

from .harness import ROOT, fly, settings_for

HANDS = ROOT / "tests" / "data" / "hands-real"
FPS = 15
MIN_BOX_PX = 110
MAX_BOX_PX = 250
PHOTOS_PER_GESTURE = 5
SECONDS_PER_PHOTO = 2.0
SCALE = 360 / 480  # 640x480 photographs fitted to 640x360
BACKEND_VISION: dict[str, dict[str, object]] = {"cascades": {"min_size_px": 80}, "landmarks": {}}


def _photos(label: str) -> list[Path]:
    rows = list(csv.DictReader((HANDS / "annotations.csv").open()))
    hands_in = collections.Counter(r["file"] for r in rows)
    by_session: dict[str, list[dict[str, str]]] = collections.defaultdict(list)
    for r in rows:
        tall = float(r["h"]) * SCALE
        if r["label"] == label and hands_in[r["file"]] == 1 and MIN_BOX_PX <= tall <= MAX_BOX_PX:
            by_session[r["session"]].append(r)
    picked: list[Path] = []
    sessions = sorted(by_session)
    i = 0
    while len(picked) < PHOTOS_PER_GESTURE and any(by_session.values()):
        rows_left = by_session[sessions[i % len(sessions)]]
        if rows_left:
            picked.append(HANDS / rows_left.pop(len(rows_left) // 2)["file"])
        i += 1
    assert len(picked) == PHOTOS_PER_GESTURE, f"only {len(picked)} {label} photographs fit"
    return picked


def _build_video(path: Path, segments: list[tuple[list[Path] | None, float]]) -> float:
    """Write ``segments`` (photographs shown ``SECONDS_PER_PHOTO`` each, or black for a duration)."""
    black = np.zeros((360, 640, 3), dtype=np.uint8)
    n = 0
    with av.open(str(path), "w") as out:
        stream = out.add_stream("mpeg4", rate=FPS)
        stream.width, stream.height, stream.pix_fmt = 640, 360, "yuv420p"
        stream.bit_rate = 4_000_000

        def put(image: np.ndarray, seconds: float) -> None:
            nonlocal n
            for _ in range(round(seconds * FPS)):
                frame = av.VideoFrame.from_ndarray(image, format="bgr24")
                frame.pts, frame.time_base = n, Fraction(1, FPS)
                n += 1
                for packet in stream.encode(frame):
                    out.mux(packet)

        for photos, seconds in segments:
            if photos is None:
                put(black, seconds)
                continue
            for p in photos:
                image = cv2.imread(str(p), cv2.IMREAD_COLOR)
                assert image is not None, p
                put(fit_frame(np.asarray(image, dtype=np.uint8), 640, 360), SECONDS_PER_PHOTO)
        for packet in stream.encode():
            out.mux(packet)
    return n / FPS


@pytest.mark.parametrize("backend", ["landmarks"])
async def test_real_palm_then_fist_photographs_take_off_and_land(tmp_path: Path, backend: str) -> None:
    video = tmp_path / "rehearsal.mp4"
    palms, fists = _photos("palm"), _photos("fist")
    length = _build_video(video, [(None, 2.0), (palms, 0), (None, 4.0), (fists, 0), (None, 4.0)])
    camera = SharedCamera(str(video))
    try:
        settings = settings_for(tmp_path, vision={"backend": backend, **BACKEND_VISION[backend]})
        flight = await fly(
            tmp_path,
            {"start_on": "connect", "end": length + 6.0, "steps": [{"at": 0, "gesture": "none"}]},
            settings=settings,
            camera_factory=camera,
            timeout_s=240.0,
        )
    finally:
        camera.close()
    assert flight.exit_code == 0
    accepted = flight.accepted()
    assert "takeoff" in accepted and "land" in accepted, (accepted, flight.events("gesture_recognized"))
    assert accepted.index("takeoff") < accepted.index("land")
    phases = flight.sim_phases()
    assert "takeoff" in phases and phases[-1] == "landed", phases
    assert max(s["z_m"] for s in flight.samples) > 0.5  # it really flew
