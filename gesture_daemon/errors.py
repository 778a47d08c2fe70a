"""The project's error hierarchy, split by blame.

Owns: the base classes every layer raises. Must not: import anything from the project.

- ``UserInputError``: the user's bad input (a config file, a CLI argument, an image file). The CLI
  prints it in one line and exits 2, never with a traceback.
- ``DroneDataError``: garbage from the drone or the network (a malformed packet, a corrupt frame).
  It is logged and counted; the daemon keeps flying safely.
- ``InternalError``: our own bug. It lands the drone and ends the process with a logged reason.
"""

from __future__ import annotations


class GestureDaemonError(Exception):
    """Base of every error this project raises on purpose."""


class UserInputError(GestureDaemonError):
    """The user gave us something we cannot use; the message says what and how to fix it."""


class DroneDataError(GestureDaemonError):
    """Bytes from the drone (or anything on its network) that do not parse."""


class InternalError(GestureDaemonError):
    """A broken invariant inside the daemon: a bug."""
