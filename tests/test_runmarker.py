"""The run marker: written and removed by the daemon, read by ctl; stale markers are ignored."""

from __future__ import annotations

import json
import os
import stat
import subprocess
import sys
from pathlib import Path

from gesture_daemon.runmarker import (
    MARKER_NAME,
    SYSTEM_RUN_DIR,
    live_markers,
    marker_paths,
    own_marker_path,
    read_marker,
    run_marker,
)


def test_places_follow_the_environment(tmp_path: Path) -> None:
    assert own_marker_path({"GESTURE_DAEMON_RUN_DIR": str(tmp_path)}) == tmp_path / MARKER_NAME
    assert own_marker_path({"RUNTIME_DIRECTORY": "/run/gesture-daemon"}) == SYSTEM_RUN_DIR / MARKER_NAME
    assert own_marker_path({"XDG_RUNTIME_DIR": "/run/user/1000"}) == Path(
        "/run/user/1000/gesture-daemon/daemon.json"
    )
    assert marker_paths({"XDG_RUNTIME_DIR": "/run/user/1000"}) == [
        SYSTEM_RUN_DIR / MARKER_NAME,
        Path("/run/user/1000/gesture-daemon/daemon.json"),
    ]
    assert marker_paths({"GESTURE_DAEMON_RUN_DIR": str(tmp_path)}) == [tmp_path / MARKER_NAME]


def test_the_marker_lives_exactly_as_long_as_the_daemon_holds_it(tmp_path: Path) -> None:
    env = {"GESTURE_DAEMON_RUN_DIR": str(tmp_path / "run")}
    with run_marker("192.168.1.1", 5556, env) as path:
        assert path == tmp_path / "run" / MARKER_NAME
        data = json.loads(path.read_text())
        assert (data["pid"], data["host"], data["at_port"]) == (os.getpid(), "192.168.1.1", 5556)
        assert stat.S_IMODE(path.stat().st_mode) == 0o644  # ctl in another account can read it
        [marker] = live_markers(env)
        assert marker.pid == os.getpid()
        assert marker.flies("192.168.1.1", 5556)
        assert not marker.flies("192.168.1.1", 6000) and not marker.flies("10.0.0.2", 5556)
    assert not path.exists() and live_markers(env) == []


def test_stale_half_written_and_foreign_markers_are_ignored(tmp_path: Path) -> None:
    gone = subprocess.run(
        [sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True, text=True
    )
    dead_pid = int(gone.stdout)
    path = tmp_path / MARKER_NAME
    path.write_text(json.dumps({"pid": dead_pid, "host": "192.168.1.1", "at_port": 5556}))
    assert read_marker(path) is None  # its daemon died without cleaning up (SIGKILL)
    path.write_text('{"pid": 12')
    assert read_marker(path) is None
    path.write_text(json.dumps({"pid": "x", "host": 1}))
    assert read_marker(path) is None
    assert read_marker(tmp_path / "missing.json") is None


def test_a_marker_replaced_by_another_daemon_is_left_alone(tmp_path: Path) -> None:
    env = {"GESTURE_DAEMON_RUN_DIR": str(tmp_path)}
    other = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(30)"])
    try:
        with run_marker("192.168.1.1", 5556, env) as path:
            assert path is not None
            path.write_text(json.dumps({"pid": other.pid, "host": "192.168.1.1", "at_port": 5556}))
        assert path.exists()  # not ours any more: the newer daemon keeps its marker
        [marker] = live_markers(env)
        assert marker.pid == other.pid
    finally:
        other.kill()
        other.wait()


def test_an_unwritable_place_yields_none_and_the_daemon_goes_on(tmp_path: Path) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    with run_marker("192.168.1.1", 5556, {"GESTURE_DAEMON_RUN_DIR": str(blocker)}) as path:
        assert path is None
