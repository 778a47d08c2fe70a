"""The console's recorded flights: the list, and each flight's review page.

Owns: ``FlightShelf``: listing the flight folders under ``record.dir`` (newest first, at most
``MAX_LISTED``), and a flight's ``review.html``, built when missing or older than the flight by a
child process (``gesture-daemon review``, niced, one at a time, with a time limit). Must not: touch
the disk on the event loop's thread (listing runs in a worker thread), build a review inside the
daemon (plotting would hold the interpreter for seconds while the 30 Hz loop waits), or serve any
file but a listed flight's review.
"""

from __future__ import annotations

import asyncio
import contextlib
import json
import shutil
import sys
from dataclasses import asdict, dataclass
from pathlib import Path

from gesture_daemon.recorder import layout

MAX_LISTED = 200
BUILD_TIMEOUT_S = 300.0
REVIEW = layout.REVIEW


class ReviewFailed(Exception):
    """``gesture-daemon review`` did not make the page (its last words are the message)."""


@dataclass(frozen=True)
class FlightEntry:
    """One recorded flight, as the console lists it."""

    name: str
    started_utc: str | None
    megabytes: float
    complete: bool
    """flight.json says how the flight ended (a flight being recorded, or killed, is not)."""
    reviewed: bool


def _entry(folder: Path) -> FlightEntry:
    summary: dict[str, object] = {}
    with contextlib.suppress(OSError, ValueError):
        loaded = json.loads((folder / layout.SUMMARY).read_text(encoding="utf-8"))
        summary = loaded if isinstance(loaded, dict) else {}
    size = 0
    for p in folder.iterdir():
        with contextlib.suppress(OSError):
            size += p.stat().st_size if p.name != REVIEW else 0
    started = summary.get("started_utc")
    return FlightEntry(
        folder.name,
        started if isinstance(started, str) else None,
        round(size / 2**20, 2),
        "exit_code" in summary,
        (folder / REVIEW).is_file(),
    )


def _review_is_fresh(folder: Path) -> bool:
    page = folder / REVIEW
    if not page.is_file():
        return False
    built = page.stat().st_mtime
    return all(p.stat().st_mtime <= built for p in folder.iterdir() if p.name != REVIEW and p.is_file())


class FlightShelf:
    """The flights under ``root`` (``None``: the recorder is off, and the list is empty)."""

    def __init__(self, root: Path | None) -> None:
        self.root = root
        self._lock = asyncio.Lock()

    def _folders(self) -> list[Path]:
        if self.root is None or not self.root.is_dir():
            return []
        folders = [p for p in self.root.iterdir() if layout.is_flight_folder(p)]
        return sorted(folders, key=lambda p: p.name, reverse=True)[:MAX_LISTED]

    async def flights(self) -> list[dict[str, object]]:
        """The listed flights as JSON data, newest first."""

        def read() -> list[dict[str, object]]:
            return [asdict(_entry(p)) for p in self._folders()]

        return await asyncio.to_thread(read)

    async def review(self, name: str) -> Path | None:
        """The review page of the listed flight ``name`` (built if needed); None for no such flight."""
        folders = await asyncio.to_thread(self._folders)
        folder = next((p for p in folders if p.name == name), None)  # only a listed name, never a path
        if folder is None:
            return None
        async with self._lock:
            if await asyncio.to_thread(_review_is_fresh, folder):
                return folder / REVIEW
            await self._build(folder)
        return folder / REVIEW

    async def _build(self, folder: Path) -> None:
        out = folder / (REVIEW + ".tmp")
        nice = ["nice", "-n", "10"] if shutil.which("nice") else []  # behind the daemon for the CPU
        proc = await asyncio.create_subprocess_exec(
            *nice,
            sys.executable,
            "-m",
            "gesture_daemon.cli",
            "review",
            str(folder),
            "--out",
            str(out),
            stdout=asyncio.subprocess.DEVNULL,
            stderr=asyncio.subprocess.PIPE,
        )
        try:
            async with asyncio.timeout(BUILD_TIMEOUT_S):
                _, err = await proc.communicate()
        except TimeoutError:
            proc.kill()
            await proc.wait()
            raise ReviewFailed(f"the review took longer than {BUILD_TIMEOUT_S:.0f} s") from None
        if proc.returncode != 0:
            raise ReviewFailed(err.decode("utf-8", "replace").strip()[-500:] or f"exit {proc.returncode}")
        await asyncio.to_thread(out.replace, folder / REVIEW)
