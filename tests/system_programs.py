"""System programs some tests need beyond Python (a browser, Node.js, systemd's tools).

``require`` finds a program on PATH. Outside CI a missing one skips the test with the Debian packages
that bring it; with ``CI=true`` (``.ci/run``, which installs them) a missing program fails the test,
so CI can never pass by skipping.
"""

from __future__ import annotations

import os
import shutil

import pytest


def in_ci() -> bool:
    return os.environ.get("CI", "").lower() in ("1", "true", "yes")


def require(program: str, packages: str, why: str) -> str:
    """The path of ``program``; else skip (outside CI) or fail (CI), naming ``packages`` to install."""
    path = shutil.which(program)
    if path is not None:
        return path
    reason = f"{why} needs `{program}` on PATH: install it with `apt-get install {packages}`"
    if in_ci():
        pytest.fail(f"{reason} (CI=true: the test must run)")
    pytest.skip(reason)
