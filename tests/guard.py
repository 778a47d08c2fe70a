"""How long a test waits for the event it means before it fails: a failure guard, never a measure.

A test waits for an event (a datagram, a phase, a line, a process's exit) and fails only when the
event has not come by ``GUARD_S``: generous, so that a loaded machine makes a test slower, never red.
A test that asserts something does *not* happen watches a window of its own, named where it is used.
``GD_TEST_GUARD_S`` in the environment changes it (for example to see a hang sooner by hand).
"""

from __future__ import annotations

import os

GUARD_S = float(os.environ.get("GD_TEST_GUARD_S", "120"))
"""Seconds a test waits for an in-process event before it fails."""

PROCESS_GUARD_S = max(GUARD_S, float(os.environ.get("GD_TEST_PROCESS_GUARD_S", "600")))
"""Seconds a test waits for a child process (its start-up imports, its whole flight)."""
