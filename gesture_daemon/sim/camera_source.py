"""Real pictures as the simulated drone's front camera: a V4L2 device, a video file, or a folder of images.

Owns: opening a camera source from the text the user gave (``open_camera_source``; from the
``--camera`` arguments, ``camera_from_args``), reading its
pictures, and fitting each to the drone's frame size (letterboxed: scaled to fit, the rest black,
so a hand keeps its shape). Must not: encode video, open sockets, or know about the flight model.
``CameraSource.frame`` has the simulator's ``FrameSource`` signature and ignores what the scene says
the operator shows: the picture is whatever the source holds at that moment.

Timing: the first ``frame`` call starts the source's clock (``t_s`` is the simulator's time).

- A **folder** of images (``.jpg``, ``.jpeg``, ``.png``, ``.bmp``, sorted by name) shows image
  ``floor(elapsed * rate_hz)``; at the end it holds the last image, or starts again with ``loop``.
- A **video file** (anything PyAV opens: ``.mp4``, ``.mkv``, ``.avi``, a recorder flight's
  ``video.mp4``) shows the frame whose presentation time was last passed; same end rule.
- A **device** (``/dev/videoN``, or a bare number N) is read by ``cv2.VideoCapture`` in its own
  thread that keeps only the newest picture (one slot: bounded, never a backlog); ``frame`` returns
  it, or a black picture until the first one arrives.

The simulator's video server calls ``frame`` from a worker thread, so reading a file here never
blocks the event loop.
"""

from __future__ import annotations

import abc
import contextlib
import math
import re
import threading
from collections.abc import Callable, Iterator
from fractions import Fraction
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import numpy.typing as npt

from gesture_daemon.errors import UserInputError
from gesture_daemon.sim.camera_args import DEFAULT_RATE_HZ

IMAGE_SUFFIXES = (".jpg", ".jpeg", ".png", ".bmp")

Image = npt.NDArray[np.uint8]


def fit_frame(image: Image, width: int, height: int) -> Image:
    """``image`` scaled to fit ``width`` x ``height`` with its aspect kept, centred on black (BGR uint8)."""
    if image.ndim == 2:
        image = np.asarray(cv2.cvtColor(image, cv2.COLOR_GRAY2BGR), dtype=np.uint8)
    elif image.shape[2] == 4:
        image = np.asarray(cv2.cvtColor(image, cv2.COLOR_BGRA2BGR), dtype=np.uint8)
    h, w = image.shape[:2]
    if (w, h) == (width, height):
        return np.ascontiguousarray(image, dtype=np.uint8)
    scale = min(width / w, height / h)
    nw, nh = max(1, round(w * scale)), max(1, round(h * scale))
    interp = cv2.INTER_AREA if scale < 1.0 else cv2.INTER_LINEAR
    small = cv2.resize(image, (nw, nh), interpolation=interp)
    out = np.zeros((height, width, 3), dtype=np.uint8)
    x0, y0 = (width - nw) // 2, (height - nh) // 2
    out[y0 : y0 + nh, x0 : x0 + nw] = small
    return out


class CameraSource(abc.ABC):
    """Base: the clock, the size, the last picture. Subclasses say what the picture is at ``elapsed_s``."""

    kind = "source"

    def __init__(self, description: str, width: int = 640, height: int = 360, *, loop: bool = False) -> None:
        self.description = description
        self.width = width
        self.height = height
        self.loop = loop
        self.frames_read = 0
        self._t0: float | None = None
        self._lock = threading.Lock()
        self._black: Image = np.zeros((height, width, 3), dtype=np.uint8)

    def frame(
        self,
        gesture: str,
        lighting: str,
        background: str,
        distance_m: float,
        t_s: float,
        bearing_deg: float = 0.0,
    ) -> Image:
        """The source's picture at simulator time ``t_s`` (the scene arguments are ignored)."""
        del gesture, lighting, background, distance_m, bearing_deg
        with self._lock:
            if self._t0 is None or not math.isfinite(t_s):
                self._t0 = t_s if math.isfinite(t_s) else 0.0
            picture = self._at(max(0.0, t_s - self._t0))
        return self._black if picture is None else picture

    @abc.abstractmethod
    def _at(self, elapsed_s: float) -> Image | None:
        """The picture ``elapsed_s`` after the source started (``None``: nothing yet)."""

    def close(self) -> None:  # noqa: B027 - a source with nothing to release keeps this
        """Release the file or device (idempotent)."""


class FolderSource(CameraSource):
    """A sorted folder of images, shown ``rate_hz`` per second."""

    kind = "folder"

    def __init__(
        self,
        folder: Path,
        width: int = 640,
        height: int = 360,
        *,
        rate_hz: float = DEFAULT_RATE_HZ,
        loop: bool = False,
    ) -> None:
        super().__init__(str(folder), width, height, loop=loop)
        if not rate_hz > 0:
            raise UserInputError(f"--camera-fps: must be above 0, got {rate_hz}")
        self.paths = sorted(p for p in folder.iterdir() if p.suffix.lower() in IMAGE_SUFFIXES)
        if not self.paths:
            raise UserInputError(f"--camera {folder}: no images ({', '.join(IMAGE_SUFFIXES)}) in that folder")
        self.rate_hz = rate_hz
        self._index = -1
        self._current: Image | None = None

    def _at(self, elapsed_s: float) -> Image | None:
        index = math.floor(elapsed_s * self.rate_hz)
        index = index % len(self.paths) if self.loop else min(index, len(self.paths) - 1)
        if index != self._index:
            self._index = index
            image = cv2.imread(str(self.paths[index]), cv2.IMREAD_COLOR)
            if image is not None:  # an unreadable file keeps the previous picture
                self._current = fit_frame(np.asarray(image, dtype=np.uint8), self.width, self.height)
                self.frames_read += 1
        return self._current


class VideoFileSource(CameraSource):
    """A video file decoded by PyAV, frame by frame at its own presentation times."""

    kind = "video"

    def __init__(self, path: Path, width: int = 640, height: int = 360, *, loop: bool = False) -> None:
        super().__init__(str(path), width, height, loop=loop)
        self.path = path
        self._container: Any = None
        self._frames: Iterator[tuple[float, Image]] | None = None
        self._offset_s = 0.0  # added to the file's times after each loop
        self._last_time_s = 0.0
        self._step_s = 1.0 / 30.0  # the file's frame interval, learnt while reading it
        self._current: Image | None = None
        self._pending: tuple[float, Image] | None = None
        self._ended = False
        self._open()  # a file PyAV cannot open is a start-up error, not a black stream

    def _open(self) -> None:
        import av

        self.close()
        try:
            self._container = av.open(str(self.path))
            stream = self._container.streams.video[0]
        except (av.error.FFmpegError, IndexError, OSError) as err:
            raise UserInputError(f"--camera {self.path}: not a readable video ({err})") from err
        stream.thread_type = "AUTO"
        tb = stream.time_base or Fraction(1, 90000)
        container = self._container

        def frames() -> Iterator[tuple[float, Image]]:
            first: float | None = None
            for vf in container.decode(stream):
                t = float(vf.pts * tb) if vf.pts is not None else (first or 0.0) + 1.0 / 30.0
                first = t if first is None else first
                yield t - first, vf.to_ndarray(format="bgr24")

        self._frames = frames()

    def _next(self) -> tuple[float, Image] | None:
        assert self._frames is not None
        try:
            t, image = next(self._frames)
        except StopIteration:
            return None
        except Exception:  # a damaged tail ends the file like its end would
            return None
        if t > self._last_time_s:
            self._step_s = t - self._last_time_s
        self._last_time_s = t
        return self._offset_s + t, image

    def _at(self, elapsed_s: float) -> Image | None:
        while not self._ended:
            if self._pending is None:
                self._pending = self._next()
                if self._pending is None:
                    if not self.loop:
                        self._ended = True
                        break
                    self._offset_s += self._last_time_s + self._step_s
                    self._last_time_s = 0.0
                    self._open()
                    continue
            t, image = self._pending
            if t > elapsed_s and self._current is not None:
                break
            self._current = fit_frame(image, self.width, self.height)
            self.frames_read += 1
            self._pending = None
        return self._current

    def close(self) -> None:
        if self._container is not None:
            with contextlib.suppress(Exception):
                self._container.close()
            self._container = None


class DeviceSource(CameraSource):
    """A V4L2 camera (a laptop's webcam) read by OpenCV in a thread that keeps only the newest picture."""

    kind = "device"

    def __init__(
        self,
        device: str | int,
        width: int = 640,
        height: int = 360,
        *,
        capture_factory: Callable[[str | int], Any] | None = None,
    ) -> None:
        super().__init__(str(device), width, height)
        factory = capture_factory or (lambda d: cv2.VideoCapture(d, cv2.CAP_V4L2))
        self._capture = factory(device)
        if not self._capture.isOpened():
            self._capture.release()
            raise UserInputError(f"--camera {device}: cannot open that camera device")
        self._newest: Image | None = None
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._read_forever, name=f"camera-{device}", daemon=True)
        self._thread.start()

    def _read_forever(self) -> None:
        while not self._stop.is_set():
            ok, image = self._capture.read()
            if not ok or image is None:
                if self._stop.wait(0.05):
                    break
                continue
            fitted = fit_frame(np.asarray(image, dtype=np.uint8), self.width, self.height)
            with self._lock:
                self._newest = fitted
                self.frames_read += 1

    def _at(self, elapsed_s: float) -> Image | None:
        return self._newest

    def close(self) -> None:
        self._stop.set()
        if self._thread.is_alive() and threading.current_thread() is not self._thread:
            self._thread.join(timeout=2.0)
        self._capture.release()


def open_camera_source(
    spec: str, width: int = 640, height: int = 360, *, rate_hz: float = DEFAULT_RATE_HZ, loop: bool = False
) -> CameraSource:
    """The source ``spec`` names: a device (``/dev/videoN`` or ``N``), a folder of images, or a video file."""
    if re.fullmatch(r"\d+", spec):
        return DeviceSource(int(spec), width, height)
    path = Path(spec)
    if spec.startswith("/dev/video"):
        return DeviceSource(spec, width, height)
    if path.is_dir():
        return FolderSource(path, width, height, rate_hz=rate_hz, loop=loop)
    if path.is_file():
        return VideoFileSource(path, width, height, loop=loop)
    raise UserInputError(
        f"--camera {spec}: no such file, folder or device (expected /dev/videoN, a video file, or a folder of images)"
    )


class SharedCamera:
    """A ``camera_factory`` for the simulator that opens the source once and reuses it for every client.

    The simulator asks for a new camera on each video connection and on each video mode change; a
    webcam or a file must not restart each time. A different frame size gets its own source.
    """

    def __init__(self, spec: str, *, rate_hz: float = DEFAULT_RATE_HZ, loop: bool = False) -> None:
        self.spec = spec
        self.rate_hz = rate_hz
        self.loop = loop
        self._sources: dict[tuple[int, int], CameraSource] = {}
        self._lock = threading.Lock()
        self.open(640, 360)  # fail at start-up on a bad source

    def open(self, width: int, height: int) -> CameraSource:
        with self._lock:
            source = self._sources.get((width, height))
            if source is None:
                source = open_camera_source(self.spec, width, height, rate_hz=self.rate_hz, loop=self.loop)
                self._sources[(width, height)] = source
            return source

    def __call__(self, width: int, height: int) -> CameraSource:
        return self.open(width, height)

    def close(self) -> None:
        with self._lock:
            for source in self._sources.values():
                source.close()
            self._sources.clear()


def camera_from_args(args: Any) -> SharedCamera | None:
    """The camera the ``--camera`` arguments ask for, opened (a bad source is a ``UserInputError``
    now), or None."""
    if getattr(args, "camera", None) is None:
        return None
    return SharedCamera(args.camera, rate_hz=args.camera_fps, loop=args.camera_loop)
