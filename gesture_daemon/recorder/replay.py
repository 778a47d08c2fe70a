"""Re-running a recorded flight through the recognizer and the pilot, faster than real time.

Owns: ``replay_flight``: decoding a flight's ``video.mp4``, feeding the pilot (``control.Pilot``,
sans-IO) the recorded navdata and the video frames at their recorded arrival times, running the
recognizer on every frame, polling the pilot at the command rate on the recorded clock, and
collecting what it would have commanded; and drawing the overlay for ``--draw``. Must not: send
anything anywhere, or read the wall clock for decisions (only to report the replay's speed).

Differences from the live flight, on purpose: frames are classified at a steady rate
(``classify_hz``, or every frame; the live daemon classifies the newest frame whenever a worker is
free) and each result is fed at its frame's arrival time (the live one arrives a classifier
latency later). ``workers`` > 1 classifies in that many processes, in order, at most three
frames per worker ahead. The stop request is fed when the recorded decisions first
say ``shutting_down``.
"""

from __future__ import annotations

import collections
import concurrent.futures
import math
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from gesture_daemon.ardrone.navdata import decode_navdata
from gesture_daemon.config import Settings
from gesture_daemon.control.events import ClassifierResult, DroneStatus, ShutdownRequested, VideoFrameSeen
from gesture_daemon.control.pilot import Pilot
from gesture_daemon.errors import DroneDataError, UserInputError
from gesture_daemon.recorder.layout import FrameRow, RecordedFlight
from gesture_daemon.vision.detection import Recognizer

TOLD = {
    "gesture_recognized",
    "gesture_released",
    "operator_lost",
    "command_accepted",
    "command_rejected",
    "flight_state_changed",
    "failsafe_triggered",
    "failsafe_cleared",
    "picture_countdown_started",
}
"""Pilot events a replay prints."""

DEFAULT_CLASSIFY_HZ = 10.0
"""Frames classified per second of flight (about what the live daemon's two workers manage);
``None`` classifies every frame."""


@dataclass
class ReplayLine:
    """One thing the replay reports: at ``t_s`` seconds into the flight."""

    t_s: float
    event: str
    fields: dict[str, Any]

    def text(self) -> str:
        keys = ("gesture", "command", "score", "held_s", "from_phase", "to_phase", "rule", "action", "reason")
        parts = [f"{k}={self.fields[k]}" for k in keys if self.fields.get(k) is not None]
        return f"{self.t_s:8.2f}s  {self.event:<22} {' '.join(parts)}"


@dataclass
class ReplayResult:
    """What the replay saw and would have commanded."""

    lines: list[ReplayLine] = field(default_factory=list)
    accepted: list[str] = field(default_factory=list)
    frames: int = 0
    classified: int = 0
    frames_with_hand: int = 0
    navdata: int = 0
    flight_s: float = 0.0
    wall_s: float = 0.0

    @property
    def speed(self) -> float:
        """Flight seconds replayed per wall-clock second."""
        return self.flight_s / self.wall_s if self.wall_s > 0 else float("inf")


def _video_frames(path: Path) -> Iterator[np.ndarray]:
    import av

    try:
        container = av.open(str(path))
    except (av.error.FFmpegError, OSError) as err:
        raise UserInputError(f"{path}: not a readable video ({err})") from err
    with container:
        stream = container.streams.video[0]
        stream.thread_type = "AUTO"
        try:
            for vf in container.decode(stream):
                yield vf.to_ndarray(format="bgr24")
        except av.error.FFmpegError:
            return  # a torn tail (the daemon was killed): what decoded counts


def _status(data: bytes) -> DroneStatus | None:
    try:
        nav = decode_navdata(data)
    except DroneDataError:
        return None
    if not nav.checksum_ok:
        return None
    demo = nav.demo
    if demo is None:
        return DroneStatus.from_navdata(nav.state)
    return DroneStatus.from_navdata(
        nav.state, demo.ctrl_state, float(demo.battery_pct), float(demo.altitude_mm)
    )


def draw_overlay(image: np.ndarray, detection: Any, text: str) -> np.ndarray:
    """The frame with the recognizer's box, landmarks, gesture and score, and a status line."""
    out = image.copy()
    if detection is not None:
        x, y, w, h = (int(v) for v in detection.box)
        cv2.rectangle(out, (x, y), (x + w, y + h), (0, 255, 0), 2)
        label = f"{detection.gesture} {float(detection.score):.2f}"
        cv2.putText(
            out, label, (x, max(12, y - 6)), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (0, 255, 0), 1, cv2.LINE_AA
        )
        for lx, ly, *_ in detection.landmarks or ():
            cv2.circle(out, (int(lx), int(ly)), 2, (0, 200, 255), -1)
    cv2.rectangle(out, (0, out.shape[0] - 22), (out.shape[1], out.shape[0]), (0, 0, 0), -1)
    cv2.putText(
        out, text, (6, out.shape[0] - 7), cv2.FONT_HERSHEY_SIMPLEX, 0.45, (255, 255, 255), 1, cv2.LINE_AA
    )
    return out


class _Drawer:
    """Writes the overlay video (PyAV, H.264 when the build has an encoder for it, else MPEG-4)."""

    def __init__(self, path: Path, width: int, height: int) -> None:
        import av

        self._av = av
        self.container = av.open(str(path), "w")
        codec = "libx264" if "libx264" in av.codecs_available else "mpeg4"
        stream: Any = self.container.add_stream(codec, rate=30)
        stream.width = width
        stream.height = height
        stream.pix_fmt = "yuv420p"
        self.stream = stream
        self._last_pts = -1

    def write(self, image: np.ndarray, t_s: float) -> None:
        """Add a frame shown at ``t_s`` (on a 30 frames/s grid: a gap repeats no frame, it shortens)."""
        frame = self._av.VideoFrame.from_ndarray(image, format="bgr24")
        pts = max(round(30 * t_s), self._last_pts + 1)
        self._last_pts = pts
        frame.pts = pts
        frame.time_base = Fraction(1, 30)
        for packet in self.stream.encode(frame):
            self.container.mux(packet)

    def close(self) -> None:
        for packet in self.stream.encode():
            self.container.mux(packet)
        self.container.close()


_worker_recognizer: Any = None


def _worker_init(factory: Callable[[], Recognizer]) -> None:
    global _worker_recognizer
    _worker_recognizer = factory()


def _worker_recognize(image: np.ndarray) -> Any:
    return _worker_recognizer.recognize(image)


def replay_flight(
    flight: RecordedFlight,
    settings: Settings,
    recognizer_factory: Callable[[], Recognizer],
    *,
    classify_hz: float | None = DEFAULT_CLASSIFY_HZ,
    workers: int = 1,
    draw: Path | None = None,
    on_line: Callable[[ReplayLine], None] | None = None,
) -> ReplayResult:
    """Replay ``flight``: the pilot's events in order, the accepted commands, the replay's speed."""
    result = ReplayResult()
    wall0 = time.monotonic()
    pilot = Pilot(settings)
    period = 1.0 / settings.drone.command_rate_hz
    shutdown_at = next(
        (float(e["t_s"]) for e in flight.events if e.get("kind") == "decision" and e.get("shutting_down")),
        None,
    )
    times = [n[0] for n in flight.navdata] + [f.arrival_s for f in flight.frames]
    if not times:
        raise UserInputError(f"{flight.folder}: the recording holds no navdata and no video")
    t0 = min(times)
    next_tick = t0
    nav_i = 0
    shutdown_fed = False
    drawer: _Drawer | None = None
    last_text = ""

    def tick_until(t: float) -> None:
        nonlocal next_tick, shutdown_fed, last_text
        while next_tick <= t:
            if shutdown_at is not None and not shutdown_fed and next_tick >= shutdown_at:
                pilot.feed(ShutdownRequested("recorded stop"), next_tick)
                shutdown_fed = True
            decision = pilot.poll(next_tick)
            for ev in decision.log:
                if ev.event not in TOLD:
                    continue
                fields = dict(ev.fields)
                if ev.event == "command_accepted":
                    result.accepted.append(str(fields.get("command")))
                if fields.get("reason") == "landing_latched":
                    continue
                line = ReplayLine(round(next_tick - t0, 3), ev.event, fields)
                result.lines.append(line)
                if on_line is not None:
                    on_line(line)
            last_text = (
                f"{next_tick - t0:6.1f}s {decision.phase} gesture={decision.gesture or '-'} "
                f"last={decision.last_command or '-'} failsafe={decision.failsafe}"
            )
            next_tick += period

    def feed_navdata_until(t: float) -> None:
        nonlocal nav_i
        while nav_i < len(flight.navdata) and flight.navdata[nav_i][0] <= t:
            arrival, data = flight.navdata[nav_i]
            nav_i += 1
            tick_until(arrival)
            status = _status(data)
            if status is not None:
                pilot.feed(status, arrival)
                result.navdata += 1

    def use(row: FrameRow, image: np.ndarray, det: Any, classified: bool) -> None:
        nonlocal drawer
        feed_navdata_until(row.arrival_s)
        tick_until(row.arrival_s)
        pilot.feed(VideoFrameSeen(row.frame_number), row.arrival_s)
        if classified:
            result.classified += 1
            if det is not None:
                result.frames_with_hand += 1
            pilot.feed(
                ClassifierResult(
                    frame_number=row.frame_number,
                    gesture=None if det is None else det.gesture,
                    score=0.0 if det is None else float(det.score),
                    distance_m=None if det is None else float(det.distance_m),
                    frame_age_s=0.0,
                ),
                row.arrival_s,
            )
        if draw is not None:
            if drawer is None:
                drawer = _Drawer(draw, image.shape[1], image.shape[0])
            drawer.write(draw_overlay(image, det, last_text), row.arrival_s - t0)

    workers = max(1, workers)
    pool = (
        concurrent.futures.ProcessPoolExecutor(
            workers, initializer=_worker_init, initargs=(recognizer_factory,)
        )
        if workers > 1
        else None
    )
    local = recognizer_factory() if pool is None else None
    window: collections.deque[tuple[FrameRow, np.ndarray, concurrent.futures.Future[Any] | None]] = (
        collections.deque()
    )
    next_classify = -math.inf
    try:
        for row, image in zip(flight.frames, _video_frames(flight.video), strict=False):
            result.frames += 1
            future: concurrent.futures.Future[Any] | None = None
            if classify_hz is None or row.arrival_s >= next_classify:
                if classify_hz is not None:
                    next_classify = max(next_classify + 1.0 / classify_hz, row.arrival_s)
                if pool is not None:
                    future = pool.submit(_worker_recognize, image)
                else:
                    assert local is not None
                    done: concurrent.futures.Future[Any] = concurrent.futures.Future()
                    done.set_result(local.recognize(image))
                    future = done
            window.append((row, image, future))
            while len(window) > 3 * workers:  # bounded: at most 3 frames per worker in flight
                r, im, fut = window.popleft()
                use(r, im, None if fut is None else fut.result(), fut is not None)
        while window:
            r, im, fut = window.popleft()
            use(r, im, None if fut is None else fut.result(), fut is not None)
        end = max(times)
        feed_navdata_until(end)
        tick_until(end)
    finally:
        if pool is not None:
            pool.shutdown(cancel_futures=True)
        if drawer is not None:
            drawer.close()
    result.flight_s = max(times) - t0
    result.wall_s = time.monotonic() - wall0
    return result
