"""The panic button's first datagram: ``ctl land`` sends one land REF before anything else loads.

Owns: recognising ``ctl land`` on the raw command line, the drone's address from ``--host`` and
``--at-port`` (or the ``drone:`` defaults), and one best-effort UDP datagram ``AT*REF=1,<land>``.
Must not: import anything but the standard library's ``socket``, wait, or fail: the real ``ctl land``
(``commands/ctl.py``) runs right after and keeps sending land from its first tick until the drone
is down; this only spares the operator the interpreter's import time (asyncio, the protocol and
logging modules: about 0.3 s on a small machine) before the drone starts to descend.

With ``--config`` the address is in the file, which needs YAML and the config model to read: then
nothing is sent early. Sequence number 1 is what the drone treats as a restart of the sequence, so
this datagram is accepted whatever a previous client sent, and so is the real ``ctl``'s own
sequence, which also starts at 1.
"""

from __future__ import annotations

import socket
from collections.abc import Sequence

DEFAULT_HOST = "192.168.1.1"
DEFAULT_AT_PORT = 5556
LAND_REF = b"AT*REF=1,290717696\r"
"""Sequence 1, the REF base value with neither the take-off nor the emergency bit: land."""


def _option(words: Sequence[str], name: str) -> str | None:
    for i, word in enumerate(words):
        if word == name and i + 1 < len(words):
            return words[i + 1]
        if word.startswith(name + "="):
            return word[len(name) + 1 :]
    return None


def land_target(words: Sequence[str]) -> tuple[str, int] | None:
    """Where the early land datagram goes for this command line, or None when it is not a plain
    ``ctl land ...`` (another command, ``--help``, ``--config``, a host that is not an IPv4 address,
    or a port it cannot read: the real ``ctl`` then starts as it always does)."""
    commands = [w for w in words if not w.startswith("-")]
    if len(commands) < 2 or commands[0] != "ctl" or commands[1] != "land":
        return None
    if any(w in ("-h", "--help") or w == "--config" or w.startswith("--config=") for w in words):
        return None
    host = _option(words, "--host") or DEFAULT_HOST
    try:
        socket.inet_pton(socket.AF_INET, host)  # a name would need a DNS lookup, which may stall
    except OSError:
        return None
    port_text = _option(words, "--at-port")
    try:
        port = int(port_text) if port_text is not None else DEFAULT_AT_PORT
    except ValueError:
        return None  # argparse will say what is wrong with it
    if not 0 < port < 65536:
        return None
    return host, port


def send_early_land(words: Sequence[str]) -> bool:
    """Send the land datagram if ``words`` is a ``ctl land`` command line; True when it went out."""
    target = land_target(words)
    if target is None:
        return False
    try:
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as sock:
            sock.sendto(LAND_REF, target)
    except OSError:  # no route, no network: the real ctl reports it
        return False
    return True
