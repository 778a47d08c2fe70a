"""Small pictures of a flight's video at given moments, for the review page.

Owns: ``thumbnails``: for each requested time, the last recorded frame at or before it, decoded
from ``video.mp4`` (a seek to the keyframe before it, then decoding forward) and shrunk into a
JPEG. Must not: decode the whole video (a 10-minute flight holds 18,000 frames), or write files.
"""

from __future__ import annotations

import bisect
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

MAX_THUMBNAILS = 200
"""Pictures per page at most (the first ones are kept): each is a few kilobytes."""
WIDTH_PX = 192


@dataclass(frozen=True)
class Thumbnail:
    t_s: float
    jpeg: bytes


def _shrink(image: np.ndarray) -> bytes:
    h, w = image.shape[:2]
    small = cv2.resize(image, (WIDTH_PX, max(1, round(h * WIDTH_PX / w))), interpolation=cv2.INTER_AREA)
    ok, buf = cv2.imencode(".jpg", small, [cv2.IMWRITE_JPEG_QUALITY, 70])
    return bytes(buf) if ok else b""


def thumbnails(
    video: Path, frame_t: list[float], frame_pts_ms: list[float], at: list[float]
) -> list[Thumbnail]:
    """For each time in ``at`` (seconds, the review's clock), the frame shown then.

    ``frame_t``/``frame_pts_ms`` are ``frames.csv``'s rows on the same clock (sorted); a time before
    the first frame, or an unreadable video, gives no picture for it.
    """
    import av

    wanted: list[tuple[float, float]] = []
    for t in at[:MAX_THUMBNAILS]:
        i = bisect.bisect_right(frame_t, t) - 1
        if i >= 0:
            wanted.append((t, frame_pts_ms[i] / 1000.0))
    if not wanted:
        return []
    out: list[Thumbnail] = []
    try:
        container = av.open(str(video))
    except (av.error.FFmpegError, OSError):
        return []
    with container:
        stream = container.streams.video[0]
        base = stream.time_base
        if base is None:
            return []
        for t, target_s in wanted:
            try:
                container.seek(int(target_s / base), stream=stream, backward=True, any_frame=False)
                picture = None
                for frame in container.decode(stream):
                    picture = frame
                    if frame.time is not None and frame.time >= target_s - 1e-3:
                        break
            except av.error.FFmpegError:
                continue  # a torn tail: what decoded before counts
            if picture is not None:
                out.append(Thumbnail(t, _shrink(picture.to_ndarray(format="bgr24"))))
    return out
