"""Reviews of flight folders cut short, and of folders that are not flights.

The folders are written by the recorder's own ``FlightWriter`` (navdata packets from the project's
encoder, pilot events as the daemon records them), then left as a kill would leave them.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from gesture_daemon.ardrone.navdata import Demo, encode_demo, encode_navdata
from gesture_daemon.recorder.writer import EventItem, FlightWriter, NavdataItem
from gesture_daemon.review.flight_data import NotAFlightError, load_review_data
from gesture_daemon.review.page import build_review
from tests.e2e.harness import ROOT

T0 = 100.0


def _navdata(altitude_mm: int, battery: int) -> bytes:
    demo = Demo(4, 0, battery, 0.0, 0.0, 1000.0, altitude_mm, 0.0, 0.0, 0.0)
    return encode_navdata(0x0F800001, 1, 0, [(0, encode_demo(demo))])


def _killed_flight(folder: Path) -> FlightWriter:
    """A flight the daemon was killed in: navdata and events flushed, no video, flight.json never
    finished, a torn last line in events.jsonl and a torn last record in navdata.bin."""
    writer = FlightWriter(folder, 10**9, T0)
    for i in range(40):
        writer.navdata(NavdataItem(_navdata(10 * i, 90 - i // 10), T0 + 0.1 * i))
    events = [
        {"event": "flight_state_changed", "from_phase": "unknown", "to_phase": "landed", "t_s": T0},
        {"event": "command_accepted", "command": "takeoff", "gesture": "palm", "t_s": T0 + 0.5},
        {"event": "flight_state_changed", "from_phase": "landed", "to_phase": "flying", "t_s": T0 + 1.0},
        {"event": "failsafe_triggered", "rule": "video_silent", "action": "hover", "t_s": T0 + 2.0},
    ]
    for e in events:
        writer.event(EventItem({**e, "kind": "event"}))
    writer.flush()
    with (folder / "events.jsonl").open("a") as f:
        f.write('{"t_s": 104.0, "kind": "ev')
    with (folder / "navdata.bin").open("ab") as f:
        f.write(b"\x00\x01\x02")
    return writer


def test_a_killed_flight_still_gives_a_review_saying_what_is_missing(tmp_path: Path) -> None:
    folder = tmp_path / "20261220T100000Z"
    writer = _killed_flight(folder)
    try:
        data = load_review_data(folder)
        assert len(data.navdata) == 40
        assert data.navdata.columns["altitude_m"][-1] == pytest.approx(0.39)
        page = build_review(folder)
    finally:
        writer.close()
    missing = page[page.index('<div class="missing"') : page.index("</div>")]
    assert "video.mp4 is missing" in missing
    assert "the recording has no end" in missing
    assert "no recognizer results" in missing
    # what is there is drawn: the take-off, the failsafe (never cleared) and the phases
    assert 'id="command-0"' in page and 'id="failsafe-0"' in page and 'id="phase-1"' in page
    assert "video_silent: hover (never cleared)" in page
    for plot in ("timeline", "altitude", "battery", "motion", "link"):
        assert f'id="plot-{plot}"' in page


def test_a_flight_with_only_its_summary_is_reviewed_as_empty(tmp_path: Path) -> None:
    folder = tmp_path / "20261220T100000Z"
    writer = FlightWriter(folder, 10**9, T0)
    writer.close({"exit_code": 0})
    for name in ("events.jsonl", "navdata.bin", "frames.csv"):
        (folder / name).unlink()
    page = build_review(folder)
    for name in ("events.jsonl", "navdata.bin", "frames.csv", "video.mp4"):
        assert f"{name} is missing" in page
    assert "no navdata" in page


def test_a_folder_that_is_not_a_flight_is_a_clear_error(tmp_path: Path) -> None:
    photos = tmp_path / "photos"
    photos.mkdir()
    (photos / "a.jpg").write_bytes(b"\xff\xd8")
    with pytest.raises(NotAFlightError, match="not a recorded flight"):
        load_review_data(photos)
    with pytest.raises(NotAFlightError, match="no such folder"):
        load_review_data(tmp_path / "nowhere")
    proc = subprocess.run(
        [sys.executable, "-m", "gesture_daemon.cli", "review", str(photos)],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
        cwd=ROOT,
    )
    assert proc.returncode == 2
    assert proc.stderr.startswith("gesture-daemon review: ") and "not a recorded flight" in proc.stderr
    assert not (photos / "review.html").exists()
