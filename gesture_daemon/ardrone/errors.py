"""Typed errors of the AR.Drone protocol core.

Owns: the exceptions raised (or reported) by ``ardrone/``. Must not: import anything from the project
except ``gesture_daemon.errors``.

Blame split:

- ``ProtocolError`` and its subclasses (``NavdataError``, ``PaveError``, ``AtParseError``) are bytes from
  the drone or the network that do not parse: the caller logs them, counts them and carries on.
- ``CommandValueError`` is our own bug: a value we were asked to put on the wire (a NaN speed, a
  CONFIG value with a quote in it, a command longer than a datagram, a header field out of range).
"""

from __future__ import annotations

from gesture_daemon.errors import DroneDataError, InternalError


class ProtocolError(DroneDataError):
    """Bytes from the drone (or a peer) that do not follow the AR.Drone 2.0 protocol."""


class NavdataError(ProtocolError):
    """A navdata packet that cannot be decoded (short, bad magic, option overrun, no checksum)."""


class PaveError(ProtocolError):
    """A PaVE video header that cannot be decoded."""


class AtParseError(ProtocolError):
    """One malformed AT command; ``raw`` holds the command text as received (latin-1 decoded)."""

    def __init__(self, message: str, raw: str = "") -> None:
        super().__init__(f"{message}: {raw!r}" if raw else message)
        self.reason = message
        self.raw = raw


class CommandValueError(InternalError):
    """A value we were asked to encode is unusable (NaN/inf, out of range, unquotable, too long)."""
