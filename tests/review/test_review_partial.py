"""Reviews of flight folders cut short, and of folders that are not flights."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from gesture_daemon.cli import main
from gesture_daemon.recorder.writer import FlightWriter
from gesture_daemon.review.flight_data import NotAFlightError, load_review_data
from gesture_daemon.review.page import build_review
from tests.e2e.harness import ROOT
from tests.review.folders import killed_flight


def test_a_killed_flight_still_gives_a_review_saying_what_is_missing(tmp_path: Path) -> None:
    folder = tmp_path / "20261220T100000Z"
    writer = killed_flight(folder)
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
    assert "0 video frames, 40 navdata packets, 0 recognizer results" in page  # counted, not flight.json's
    for plot in ("timeline", "altitude", "battery", "motion", "link"):
        assert f'id="plot-{plot}"' in page


def test_a_flight_with_only_its_summary_is_reviewed_as_empty(tmp_path: Path) -> None:
    folder = tmp_path / "20261220T100000Z"
    writer = FlightWriter(folder, 10**9, 100.0)
    writer.close({"exit_code": 0})
    for name in ("events.jsonl", "navdata.bin", "frames.csv"):
        (folder / name).unlink()
    assert main(["review", str(folder)]) == 0  # by default, into the flight's folder
    page = (folder / "review.html").read_text(encoding="utf-8")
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
