"""The running daemon's marker: which drone a live daemon is flying, so ``ctl`` does not take its navdata.

Owns: where markers live, writing and removing the daemon's own marker, and finding the live
markers of other processes (a marker whose process has gone is stale and ignored).
Must not: talk to the drone, or decide anything about flight; ``ctl`` decides what to refuse.

Why: the drone sends navdata to whoever triggered it last, so a second client (``ctl status``,
another app) silently takes navdata away from a flying daemon.

Places: under systemd, the unit's ``RuntimeDirectory`` (``/run/gesture-daemon``, readable by the
operator's shell although the service runs as a dynamic user); otherwise ``$XDG_RUNTIME_DIR`` or
the temporary folder, one file per user. ``$GESTURE_DAEMON_RUN_DIR`` overrides both (tests).
"""

from __future__ import annotations

import contextlib
import json
import os
import tempfile
import time
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path

SYSTEM_RUN_DIR = Path("/run/gesture-daemon")
"""The systemd unit's ``RuntimeDirectory``."""

MARKER_NAME = "daemon.json"


@dataclass(frozen=True)
class Marker:
    """A daemon's marker: its pid and the drone's AT address (None when the file is unreadable)."""

    path: Path
    pid: int | None
    host: str | None
    at_port: int | None

    def flies(self, host: str, at_port: int) -> bool:
        """Whether this daemon may be flying that drone (an unreadable marker may be any drone)."""
        return self.host is None or (self.host == host and self.at_port == at_port)


def _user_dir(env: Mapping[str, str]) -> Path:
    xdg = env.get("XDG_RUNTIME_DIR")
    return (
        Path(xdg) / "gesture-daemon" if xdg else Path(tempfile.gettempdir()) / f"gesture-daemon-{os.getuid()}"
    )


def own_marker_path(env: Mapping[str, str] = os.environ) -> Path:
    """Where this process, as the daemon, writes its marker."""
    override = env.get("GESTURE_DAEMON_RUN_DIR")
    if override:
        return Path(override) / MARKER_NAME
    runtime = env.get("RUNTIME_DIRECTORY")
    if runtime:
        return Path(runtime.split(":")[0]) / MARKER_NAME
    return _user_dir(env) / MARKER_NAME


def marker_paths(env: Mapping[str, str] = os.environ) -> list[Path]:
    """Where ``ctl`` looks for daemons: the override alone, or the system and the user's places."""
    override = env.get("GESTURE_DAEMON_RUN_DIR")
    if override:
        return [Path(override) / MARKER_NAME]
    return [SYSTEM_RUN_DIR / MARKER_NAME, _user_dir(env) / MARKER_NAME]


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # another user's process (the service's dynamic user): alive
        return True
    return True


def read_marker(path: Path) -> Marker | None:
    """The marker at ``path`` if its daemon is alive; None when there is none or it is stale."""
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        return None
    except OSError:
        return Marker(path, None, None, None)  # there, but not ours to read: assume the worst
    try:
        data = json.loads(text)
        pid, host, port = int(data["pid"]), str(data["host"]), int(data["at_port"])
    except (ValueError, KeyError, TypeError):
        return None  # half-written or foreign: not a live daemon's marker
    if not _alive(pid):
        return None
    return Marker(path, pid, host, port)


def live_markers(env: Mapping[str, str] = os.environ) -> list[Marker]:
    """Every live daemon's marker in the places ``ctl`` looks."""
    found = (read_marker(p) for p in marker_paths(env))
    return [m for m in found if m is not None]


@contextlib.contextmanager
def run_marker(host: str, at_port: int, env: Mapping[str, str] = os.environ) -> Iterator[Path | None]:
    """Hold this daemon's marker for the duration; yields its path (None if it could not be written,
    which is logged by the caller and never stops the daemon)."""
    path = own_marker_path(env)
    body = json.dumps({"pid": os.getpid(), "host": host, "at_port": at_port, "started_unix": time.time()})
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(f".{path.name}.{os.getpid()}")
        tmp.write_text(body + "\n", encoding="utf-8")
        os.chmod(tmp, 0o644)  # readable by ctl in the operator's shell despite UMask=0077
        os.replace(tmp, path)
    except OSError:
        yield None
        return
    try:
        yield path
    finally:
        with contextlib.suppress(OSError, ValueError):
            if json.loads(path.read_text(encoding="utf-8")).get("pid") == os.getpid():
                path.unlink()
