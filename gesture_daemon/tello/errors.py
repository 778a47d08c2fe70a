"""Typed errors of the Tello protocol core.

Owns: the exceptions raised by ``tello/``. Must not: import anything from the project except
``gesture_daemon.errors``.

- ``TelloProtocolError`` and its subclasses (``StateError``, ``ReplyError``) are bytes from the drone
  or the network that do not parse: the caller logs them, counts them and carries on.
- ``TelloCommandValueError`` is our own bug: a value we were asked to put on the wire that the SDK
  does not take (a NaN stick, a speed outside 10..100, an unknown read).
"""

from __future__ import annotations

from gesture_daemon.errors import DroneDataError, InternalError


class TelloProtocolError(DroneDataError):
    """Bytes from the drone (or a peer) that do not follow the Tello SDK."""


class StateError(TelloProtocolError):
    """A state datagram (port 8890) that is not a well-formed ``key:value;`` line."""


class ReplyError(TelloProtocolError):
    """A command reply (port 8889) that is neither text we understand nor the known binary packet."""


class TelloCommandValueError(InternalError):
    """A value we were asked to encode is unusable (NaN/inf, out of the SDK's range, unknown)."""
