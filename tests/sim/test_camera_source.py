"""Real pictures as the simulator's front camera: folders, video files, an OpenCV capture, bad sources.

Files are written for real (OpenCV, PyAV) and read back through ``sim.camera_source``; the device
source is driven by a real ``cv2.VideoCapture`` (of a file: this machine has no webcam).
"""

from __future__ import annotations

import subprocess
import sys
import threading
from fractions import Fraction
from pathlib import Path

import av
import cv2
import numpy as np
import pytest

from gesture_daemon.errors import UserInputError
from gesture_daemon.sim.camera_source import (
    DeviceSource,
    FolderSource,
    SharedCamera,
    VideoFileSource,
    fit_frame,
    open_camera_source,
)
from tests.guard import GUARD_S


def _level(image: np.ndarray) -> int:
    """The grey level in the middle of a picture."""
    return int(image[180, 320].mean())


def _folder(tmp_path: Path, levels: list[int], size: tuple[int, int] = (640, 480)) -> Path:
    folder = tmp_path / "images"
    folder.mkdir()
    for i, level in enumerate(levels):
        cv2.imwrite(str(folder / f"img{i:03d}.png"), np.full((size[1], size[0], 3), level, dtype=np.uint8))
    (folder / "notes.txt").write_text("not an image")
    return folder


def _video(path: Path, levels: list[int], fps: int = 10) -> Path:
    with av.open(str(path), "w") as out:
        stream = out.add_stream("mpeg4", rate=fps)
        stream.width, stream.height, stream.pix_fmt = 320, 240, "yuv420p"
        for i, level in enumerate(levels):
            frame = av.VideoFrame.from_ndarray(np.full((240, 320, 3), level, dtype=np.uint8), format="bgr24")
            frame.pts = i
            frame.time_base = Fraction(1, fps)
            for packet in stream.encode(frame):
                out.mux(packet)
        for packet in stream.encode():
            out.mux(packet)
    return path


def test_fit_keeps_the_aspect_on_black() -> None:
    image = np.full((480, 640, 3), 200, dtype=np.uint8)  # 4:3 into 16:9: bars left and right
    out = fit_frame(image, 640, 360)
    assert out.shape == (360, 640, 3) and out.dtype == np.uint8
    assert out[:, :70].max() == 0 and out[:, -70:].max() == 0
    assert out[:, 90:550].min() == 200
    grey = fit_frame(np.full((100, 100), 50, dtype=np.uint8), 640, 360)
    assert grey.shape == (360, 640, 3) and grey[180, 320, 0] == 50


def test_folder_shows_images_in_order_at_the_rate_then_holds_or_loops(tmp_path: Path) -> None:
    folder = _folder(tmp_path, [10, 60, 110])
    held = FolderSource(folder, rate_hz=2.0)
    t0 = 1000.0  # simulator time when the first frame is asked for
    seen = [_level(held.frame("none", "well", "clear", 1.0, t0 + t)) for t in (0.0, 0.4, 0.6, 1.1, 5.0)]
    assert seen == [10, 10, 60, 110, 110]
    looped = open_camera_source(str(folder), rate_hz=2.0, loop=True)
    assert isinstance(looped, FolderSource)
    seen = [_level(looped.frame("palm", "dim", "clear", 1.0, t0 + t)) for t in (0.0, 1.6, 2.1)]
    assert seen == [10, 10, 60]


def test_video_file_follows_its_own_times(tmp_path: Path) -> None:
    path = _video(tmp_path / "clip.mp4", [20, 20, 20, 20, 20, 120, 120, 120, 120, 120, 220, 220], fps=10)
    source = open_camera_source(str(path))
    assert isinstance(source, VideoFileSource)
    seen = [
        _level(source.frame("none", "well", "clear", 1.0, 50.0 + t))
        for t in (0.0, 0.3, 0.55, 0.95, 1.05, 9.0)
    ]
    assert [round(v / 50) for v in seen] == [0, 0, 2, 2, 4, 4]  # mpeg4 is lossy: compare coarse levels
    source.close()
    looped = VideoFileSource(path, loop=True)
    seen = [_level(looped.frame("none", "well", "clear", 1.0, t)) for t in (0.0, 1.15, 1.3)]
    assert [round(v / 50) for v in seen] == [0, 4, 0]
    looped.close()


def test_device_source_keeps_only_the_newest_picture_from_an_opencv_capture(tmp_path: Path) -> None:
    path = _video(tmp_path / "cam.mp4", [30] * 5 + [230] * 300, fps=30)
    source = DeviceSource("/dev/video-test", capture_factory=lambda _d: cv2.VideoCapture(str(path)))
    got_bright = threading.Event()

    def watch() -> None:
        while not got_bright.is_set():
            if _level(source.frame("none", "well", "clear", 1.0, 0.0)) > 200:
                got_bright.set()

    watcher = threading.Thread(target=watch, daemon=True)
    watcher.start()
    assert got_bright.wait(60.0)
    assert source.frames_read > 5
    source.close()
    assert not source._thread.is_alive()


def test_bad_sources_are_user_errors(tmp_path: Path) -> None:
    with pytest.raises(UserInputError, match="no such file"):
        open_camera_source(str(tmp_path / "missing.mp4"))
    empty = tmp_path / "empty"
    empty.mkdir()
    with pytest.raises(UserInputError, match="no images"):
        open_camera_source(str(empty))
    (tmp_path / "junk.mp4").write_bytes(b"not a video at all")
    with pytest.raises(UserInputError, match="not a readable video"):
        open_camera_source(str(tmp_path / "junk.mp4"))
    with pytest.raises(UserInputError, match="cannot open that camera"):
        open_camera_source("/dev/video97")


def test_shared_camera_opens_once_per_size(tmp_path: Path) -> None:
    camera = SharedCamera(str(_folder(tmp_path, [10, 60])))
    assert camera(640, 360) is camera(640, 360)
    assert camera(1280, 720).frame("none", "well", "clear", 1.0, 0.0).shape == (720, 1280, 3)
    camera.close()


def test_simulate_refuses_a_bad_camera_with_a_clear_message(tmp_path: Path) -> None:
    proc = subprocess.run(
        [sys.executable, "-m", "gesture_daemon.cli", "simulate", "--camera", str(tmp_path / "nothing.mp4")],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert proc.returncode == 2
    assert "--camera" in proc.stderr and "no such file" in proc.stderr


def test_run_takes_a_camera_only_with_the_simulator(tmp_path: Path) -> None:
    clip = _video(tmp_path / "clip.mp4", [10, 20])
    proc = subprocess.run(
        [sys.executable, "-m", "gesture_daemon.cli", "run", "--camera", str(clip)],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert proc.returncode == 2
    assert "--camera needs --simulate" in proc.stderr


async def test_the_simulator_streams_the_camera_source_over_h264_pave(tmp_path: Path) -> None:
    """``simulate --camera``: the source's pictures come out of the simulator's real video port."""
    from gesture_daemon.config import Settings
    from gesture_daemon.sim.simulator import SimPorts, Simulator
    from tests.sim.client import VideoClient

    folder = tmp_path / "pictures"
    folder.mkdir()
    picture = np.zeros((480, 640, 3), dtype=np.uint8)
    picture[:, :320] = (0, 0, 255)  # left half red, right half green (BGR)
    picture[:, 320:] = (0, 255, 0)
    cv2.imwrite(str(folder / "a.png"), picture)
    camera = SharedCamera(str(folder))
    sim = Simulator(Settings(), None, SimPorts.free(), camera_factory=camera)
    await sim.start()
    video = VideoClient()
    try:
        await video.connect(sim.ports.video)
        frames = await video.read_frames(20, timeout_s=GUARD_S)
        assert all(f.header.display_width == 640 and f.header.display_height == 360 for f in frames)
        pictures = video.decode(frames)
        assert pictures, "no decodable picture"
        last = pictures[-1][:360].astype(np.int16)
        # letterboxed 4:3 in 16:9: black bars, then the red and green halves where they belong
        assert last[:, :40].max() < 40 and last[:, -40:].max() < 40
        red, green = last[180, 200], last[180, 440]
        assert red[2] > 180 and red[1] < 80, red
        assert green[1] > 180 and green[2] < 80, green
    finally:
        if video.writer is not None:
            video.writer.close()
        await sim.stop()
        camera.close()
