"""The operator console: a small web page showing what the drone sees and what the daemon decides.

Owns: the console's state model (``state``), drawing the recognizer's output on a frame and
encoding it (``overlay``), the aiohttp server with its security rules (``server``) and the static
page (``static/``). Must not: reach into the pilot or the links. It reads only what the daemon
publishes through ``telemetry.Telemetry`` and asks for hover or land through one callback that
feeds an ``OperatorRequest`` to the pilot's state machine.
"""

from gesture_daemon.console.server import Console

__all__ = ["Console"]
