"""The operator console in a real headless browser (Debian's chromium and chromedriver, Selenium),
against the real daemon flying the simulator: the page loads, the video shows frames, the state
updates, and pressing Land lands the simulated drone (seen in the simulator's own track).

It needs Debian's ``chromium`` and ``chromium-driver`` (``.ci/run`` installs them): without them it is
skipped, with that reason, outside CI and fails under ``CI=true``.

Set ``CONSOLE_SCREENSHOT=PATH`` to keep a screenshot taken while a gesture is steady
(``docs/console.png`` is made this way).
"""

from __future__ import annotations

import asyncio
import os
import tempfile
import time
from pathlib import Path
from typing import Any

import cv2
import numpy as np
from selenium import webdriver
from selenium.webdriver.common.by import By
from selenium.webdriver.support.ui import WebDriverWait

from gesture_daemon.daemon import Daemon
from gesture_daemon.sim.simulator import Simulator
from tests.browser import browser_or_skip, start_chromium

from .harness import fly, settings_for

GUARD_S = 120.0
"""Failure guard for every wait in the browser (the machine may be heavily loaded)."""


def text_of(driver: webdriver.Chrome, element_id: str) -> str:
    return str(driver.find_element(By.ID, element_id).text)


def wait_page(driver: webdriver.Chrome, pred: Any, what: str) -> None:
    WebDriverWait(driver, GUARD_S, poll_frequency=0.1).until(pred, message=what)


def video_centre(png: bytes, rect: dict[str, float]) -> np.ndarray:
    shot = cv2.imdecode(np.frombuffer(png, np.uint8), cv2.IMREAD_COLOR)
    cx, cy = int(rect["x"] + rect["width"] / 2), int(rect["y"] + rect["height"] / 2)
    return np.asarray(shot[cy - 60 : cy + 60, cx - 100 : cx + 100])


async def test_console_in_a_browser_shows_the_flight_and_lands_it(tmp_path: Path) -> None:
    browser_or_skip()  # before anything flies
    # Frames up to 3 s old count here: on a loaded machine the recognizer lags, and this test is
    # about the console, not the recognizer's latency.
    settings = settings_for(
        tmp_path, console={"enabled": True, "bind": "127.0.0.1:0"}, video={"max_frame_age_s": 3.0}
    )
    # The operator holds a palm for a long time: take-off, then (in the air) hover. Never a fist.
    scenario = {"operator_distance_m": 1.5, "end": 300, "steps": [{"at": 4, "gesture": "palm", "hold": 60}]}
    seen: dict[str, Any] = {}

    async def during(sim: Simulator, daemon: Daemon) -> None:
        try:
            await browse(sim, daemon)
        except Exception as err:  # the harness swallows the helper's errors: keep it for the assert
            seen["error"] = repr(err)
        finally:
            daemon.request_stop("test_done")

    async def browse(sim: Simulator, daemon: Daemon) -> None:
        console = daemon.console
        await asyncio.wait_for(console.started.wait(), GUARD_S)
        # The browser comes once the drone is up (take-off by gesture is tested elsewhere; on a
        # loaded machine the browser's own CPU would only slow the recognizer down).
        await sim.wait_for(lambda s: s["phase"] in ("flying", "hovering"), GUARD_S)
        profile = Path(tempfile.mkdtemp(prefix="console-chromium-", dir=tmp_path))
        driver = await asyncio.to_thread(start_chromium, profile)
        try:
            await asyncio.to_thread(driver.get, console.url)
            seen["title"] = driver.title
            # The video element shows frames.
            await asyncio.to_thread(
                wait_page,
                driver,
                lambda d: d.execute_script("return document.getElementById('video').naturalWidth") > 0,
                "no video frame shown",
            )
            # The state arrives and keeps updating.
            await asyncio.to_thread(
                wait_page, driver, lambda d: text_of(d, "phase").lower() == "flying", "never shown flying"
            )
            first_updates = int(await asyncio.to_thread(text_of, driver, "updates"))
            await asyncio.to_thread(
                wait_page, driver, lambda d: int(text_of(d, "updates")) >= first_updates + 3, "no updates"
            )
            seen["updates"] = (first_updates, int(await asyncio.to_thread(text_of, driver, "updates")))
            seen["last_accepted_before"] = await asyncio.to_thread(text_of, driver, "last-accepted")
            seen["battery"] = await asyncio.to_thread(text_of, driver, "battery")
            png = await asyncio.to_thread(driver.get_screenshot_as_png)
            rect = await asyncio.to_thread(lambda: driver.find_element(By.ID, "video").rect)
            seen["centre"] = video_centre(png, rect)
            (tmp_path / "console.png").write_bytes(png)
            if os.environ.get("CONSOLE_SCREENSHOT"):  # for the docs: a moment with a steady gesture
                await asyncio.to_thread(
                    wait_page, driver, lambda d: text_of(d, "gesture") != "-", "no gesture to show"
                )
                shot = await asyncio.to_thread(driver.get_screenshot_as_png)
                Path(os.environ["CONSOLE_SCREENSHOT"]).write_bytes(shot)
            # Press Land.
            seen["sim_phase_at_click"] = sim.state()["phase"]
            seen["click_unix_s"] = time.time()
            await asyncio.to_thread(lambda: driver.find_element(By.ID, "land").click())
            await sim.wait_for(lambda s: s["phase"] == "landed", GUARD_S)
            await asyncio.to_thread(
                wait_page, driver, lambda d: text_of(d, "phase").lower() == "landed", "never shown landed"
            )
            seen["last_accepted_after"] = await asyncio.to_thread(text_of, driver, "last-accepted")
        except Exception:
            seen["page"] = await asyncio.to_thread(lambda: driver.find_element(By.TAG_NAME, "body").text)
            raise
        finally:
            await asyncio.to_thread(driver.quit)

    flight = await fly(tmp_path, scenario, settings=settings, during=during, timeout_s=400)
    assert "error" not in seen, (seen["error"], seen.get("page"), flight.accepted(), flight.sim_phases())
    assert flight.exit_code == 0, flight.summary
    assert seen["title"] == "gesture-daemon console"
    # The video's centre is a picture, not a blank box.
    centre = seen["centre"]
    assert centre.size and float(centre.std()) > 8.0, float(centre.std())
    assert seen["updates"][1] > seen["updates"][0]
    assert seen["last_accepted_before"].startswith(("takeoff (palm", "hover (palm")), seen[
        "last_accepted_before"
    ]
    assert seen["battery"].endswith("%")
    # Land came from the button, went through the state machine, and the simulated drone landed.
    assert seen["sim_phase_at_click"] not in ("landed", "landing")
    assert seen["last_accepted_after"].startswith("land (console button")
    lands = flight.events("command_accepted")
    assert [(e["command"], e.get("source")) for e in lands if e["command"] == "land"] == [("land", "console")]
    after = [p["phase"] for p in flight.samples if p["unix_s"] >= seen["click_unix_s"]]
    assert "landing" in after and after[-1] == "landed", after
    before = [p["phase"] for p in flight.samples if p["unix_s"] < seen["click_unix_s"]]
    assert "landing" not in before
    assert "flying" in before or "hovering" in before, set(before)
