"""A real headless browser for tests: Debian's chromium and chromedriver, driven by Selenium.

``browser_or_skip`` is the rule for a machine without them: outside CI the test is skipped with the
packages to install; under ``CI=true`` a missing browser fails the test (CI must run it).
"""

from __future__ import annotations

from pathlib import Path

from selenium import webdriver
from selenium.webdriver.chrome.service import Service

from tests.system_programs import require

PACKAGES = "chromium chromium-driver"
HEADLESS_FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]


def browser_or_skip() -> tuple[str, str]:
    """The chromium and chromedriver paths; skip (or fail, under CI) when either is missing."""
    return (
        require("chromium", PACKAGES, "a browser test"),
        require("chromedriver", PACKAGES, "a browser test"),
    )


def start_chromium(
    profile: Path, *, width: int = 1120, height: int = 720, network_log: bool = False
) -> webdriver.Chrome:
    """A headless chromium with its own profile; ``network_log`` keeps DevTools' performance log
    (every ``Network.*`` event) for ``driver.get_log("performance")``."""
    chromium, driver = browser_or_skip()
    opts = webdriver.ChromeOptions()
    opts.binary_location = chromium
    for flag in [*HEADLESS_FLAGS, f"--window-size={width},{height}", f"--user-data-dir={profile}"]:
        opts.add_argument(flag)
    if network_log:
        opts.set_capability("goog:loggingPrefs", {"performance": "ALL"})
    return webdriver.Chrome(service=Service(driver), options=opts)
