"""A recorded simulator flight with a failsafe, its review built by the CLI and read in a real browser.

The daemon flies the simulator (take-off on a palm, a navdata blackout that makes it hover with a
gust beside it, a land on a fist) with the recorder on; ``gesture-daemon review`` writes the page; headless chromium loads
it from the disk and the test finds every plot drawn, the failsafe on the timeline where it
happened, a picture per command, and no network request in DevTools' log.

Set ``REVIEW_SCREENSHOT=PATH`` to keep a screenshot of the whole page.
"""

from __future__ import annotations

import itertools
import json
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

from selenium.webdriver.common.by import By

from gesture_daemon.review.plots import PLOTS
from tests.browser import start_chromium

from .harness import ROOT, fly, settings_for

VISION = {"backend": "cascades", "min_size_px": 56}
"""As the recorder's test: the operator 1 m away, the search from 56 px, cheap enough at 15 frames/s."""
SCENARIO = {
    "start_on": "connect",
    "operator_distance_m": 1.0,
    "end": 24,
    "steps": [
        {"at": 0, "gesture": "none"},
        {"at": 4, "gesture": "palm", "hold": 2.5},  # take off
        {"at": 16, "gesture": "fist", "hold": 2.0},  # land
    ],
    "faults": [
        {"at": 10, "fault": "navdata_blackout", "duration": 1.5},  # hover, then clear
        {"at": 10.4, "fault": "wind", "duration": 1.0, "speed_m_s": 0.5},  # close by, in the next lane
    ],
}


def _requests(log: list[dict[str, Any]], page: str) -> list[str]:
    """Every URL ``page`` asked for (itself first), from DevTools' performance log."""
    urls = []
    for entry in log:
        message = json.loads(entry["message"])["message"]
        params = message.get("params", {})
        if message.get("method") == "Network.requestWillBeSent" and params.get("documentURL") == page:
            urls.append(str(params["request"]["url"]))
    return urls


async def test_review_of_a_recorded_flight_in_a_browser(tmp_path: Path) -> None:
    flights = tmp_path / "flights"
    settings = settings_for(tmp_path, record={"dir": str(flights)}, vision=VISION, drone={"video_fps": 15})
    flight = await fly(tmp_path, SCENARIO, settings=settings)
    assert flight.exit_code == 0
    triggered = flight.events("failsafe_triggered")
    assert [e["rule"] for e in triggered] == ["navdata_silent"], triggered
    accepted = flight.accepted()
    assert "takeoff" in accepted and "land" in accepted, accepted
    (folder,) = (p for p in flights.iterdir() if p.is_dir())

    page = tmp_path / "review.html"
    proc = subprocess.run(
        [sys.executable, "-m", "gesture_daemon.cli", "review", str(folder), "--out", str(page)],
        capture_output=True,
        text=True,
        timeout=600,
        check=False,
        cwd=ROOT,
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert str(page) in proc.stdout
    text = page.read_text(encoding="utf-8")
    # nothing outside the page: no script, no URL to load, and a policy that forbids any fetch
    assert "<script" not in text
    assert not re.search(r"""(?:src|href)\s*=\s*["']?(?:https?:|//)|url\(\s*["']?https?:""", text)
    assert "default-src 'none'" in text

    profile = Path(tempfile.mkdtemp(prefix="review-chromium-", dir=tmp_path))
    driver = start_chromium(profile, width=1200, height=900, network_log=True)
    try:
        driver.get("about:blank")
        driver.get_log("performance")  # drained: what the log holds from now on is the page's
        driver.get(page.as_uri())
        assert driver.title == f"Flight review {folder.name}"
        # every plot is on the page, drawn: an SVG of some size with lines or shapes in it
        figures = driver.find_elements(By.CSS_SELECTOR, "figure.plot")
        assert [f.get_attribute("id") for f in figures] == [f"plot-{p.__name__}" for p in PLOTS]
        for fig in figures:
            svg = fig.find_element(By.TAG_NAME, "svg")
            assert svg.size["width"] > 500 and svg.size["height"] > 100, (fig.get_attribute("id"), svg.size)
            assert svg.find_elements(By.CSS_SELECTOR, "path"), fig.get_attribute("id")
        # the failsafe on the timeline: its bar, where the trigger happened on the time axis
        timeline = driver.find_element(By.ID, "plot-timeline")
        bar = timeline.find_element(By.CSS_SELECTOR, "[id='failsafe-0'] use")
        assert bar.is_displayed()
        assert "navdata_silent: hover" in timeline.text
        axes = timeline.find_element(By.CSS_SELECTOR, "[id='timeline-axes'] path").rect
        x_end = float(timeline.get_attribute("data-x-end-s"))
        started = (bar.rect["x"] - axes["x"]) / axes["width"] * x_end
        summary = json.loads((folder / "flight.json").read_text())
        t_trigger = float(triggered_at(folder)) - float(summary["clock_t0_s"])
        assert abs(started - t_trigger) < 0.02 * x_end, (started, t_trigger, x_end)
        # the injected faults on the fault lane, and no two labels on the timeline over each other
        assert timeline.find_elements(By.CSS_SELECTOR, "[id='fault-0'] use")
        assert "navdata_blackout: simulated" in timeline.text and "wind: simulated" in timeline.text
        labels = [
            (e.text, e.rect) for e in timeline.find_elements(By.CSS_SELECTOR, "[id^='label-'] text") if e.text
        ]
        assert len(labels) >= 4, labels
        for (a, ra), (b, rb) in itertools.combinations(labels, 2):
            apart = (
                ra["x"] + ra["width"] <= rb["x"]
                or rb["x"] + rb["width"] <= ra["x"]
                or ra["y"] + ra["height"] <= rb["y"]
                or rb["y"] + rb["height"] <= ra["y"]
            )
            assert apart, (a, ra, b, rb)
        assert "Parrot AR.Drone 2.0, simulated" in driver.find_element(By.ID, "header").text
        # the table of marks and the header name it too
        row = driver.find_element(By.CSS_SELECTOR, "#marks tr.failsafe")
        assert "navdata_silent" in row.get_attribute("textContent")
        assert "navdata_silent" in driver.find_element(By.ID, "header").text
        # a picture of the video at each accepted command, decoded by the browser
        thumbs = driver.find_elements(By.CSS_SELECTOR, "#thumbnails img")
        assert len(thumbs) == len(accepted)
        for img in thumbs:
            assert int(img.get_property("naturalWidth")) > 0
        assert not driver.find_elements(By.ID, "missing")  # a whole flight: nothing said missing
        if os.environ.get("REVIEW_SCREENSHOT"):
            height = int(driver.execute_script("return document.body.scrollHeight"))
            driver.set_window_size(1200, height + 40)
            Path(os.environ["REVIEW_SCREENSHOT"]).write_bytes(driver.get_screenshot_as_png())
        requests = _requests(driver.get_log("performance"), page.as_uri())
    finally:
        driver.quit()
    assert requests and requests[0] == page.as_uri(), requests  # the log does see requests
    assert [u for u in requests[1:] if not u.startswith("data:")] == []


def triggered_at(folder: Path) -> float:
    """When the recording says the failsafe triggered (the daemon's clock)."""
    for line in (folder / "events.jsonl").read_text().splitlines():
        record = json.loads(line)
        if record.get("event") == "failsafe_triggered":
            return float(record["t_s"])
    raise AssertionError("no failsafe_triggered in events.jsonl")
