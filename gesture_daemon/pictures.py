"""Saving the pictures the pilot asks for: the newest decoded frame as a JPEG with a JSON note.

Owns: the pictures folder (``pictures.dir``, under systemd's ``STATE_DIRECTORY`` when relative), the
file names, the JPEG encoding off the event loop, the note (time, frame, gesture, the drone's
battery, altitude and phase from its ``DroneReport``), and the ``picture_saved`` /
``picture_failed`` log events. Must not: decide when to take one (the pilot does), block the loop.
"""

from __future__ import annotations

import asyncio
import json
import os
from collections.abc import Callable
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import cv2

from gesture_daemon.config import Settings
from gesture_daemon.control.pilot import PictureRequest
from gesture_daemon.link.drone import DecodedFrame, DroneReport
from gesture_daemon.logs import get_logger

log = get_logger("pictures")


def pictures_dir(settings: Settings, env: dict[str, str] | None = None) -> Path:
    """Where pictures go: ``pictures.dir``, relative to ``STATE_DIRECTORY`` when systemd sets one."""
    folder = settings.pictures.dir
    state = (os.environ if env is None else env).get("STATE_DIRECTORY")
    if not folder.is_absolute() and state:
        folder = Path(state.split(":")[0]) / folder
    return folder


class PictureTaker:
    """``take(request, frame, report)`` writes one picture in a worker thread; ``on_saved(path)``."""

    def __init__(self, settings: Callable[[], Settings], on_saved: Callable[[str], None]) -> None:
        self._settings = settings
        self._on_saved = on_saved

    def take(self, request: PictureRequest, frame: DecodedFrame | None, report: DroneReport) -> None:
        if frame is None:
            log.warning("picture_failed", reason="no video frame yet", gesture=request.gesture)
            return
        meta = {
            "taken_utc": datetime.now(UTC).isoformat(),
            "frame_number": frame.frame_number,
            "drone_timestamp_ms": frame.drone_timestamp_ms,
            "gesture": request.gesture,
            "drone_model": report.model,
            "battery_pct": report.battery_pct,
            "altitude_m": report.altitude_m,
            "drone_phase": str(report.phase),
        }
        task = asyncio.get_running_loop().run_in_executor(None, self._write, frame, meta)
        task.add_done_callback(self._written)

    def _write(self, frame: DecodedFrame, meta: dict[str, Any]) -> str:
        settings = self._settings()
        folder = pictures_dir(settings)
        folder.mkdir(parents=True, exist_ok=True)
        stamp = datetime.now(UTC).strftime("%Y%m%dT%H%M%S_%fZ")
        name = f"{stamp}_f{frame.frame_number:06d}_{meta['gesture']}"
        ok, data = cv2.imencode(
            ".jpg", frame.image, [cv2.IMWRITE_JPEG_QUALITY, settings.pictures.jpeg_quality]
        )
        if not ok:
            raise OSError("JPEG encoding failed")
        (folder / f"{name}.jpg").write_bytes(data.tobytes())
        (folder / f"{name}.json").write_text(json.dumps(meta, indent=2) + "\n")
        return str(folder / f"{name}.jpg")

    def _written(self, fut: asyncio.Future[str]) -> None:
        try:
            path = fut.result()
        except Exception as err:
            log.error("picture_failed", reason=repr(err))
            return
        log.info("picture_saved", path=path)
        self._on_saved(path)
