"""The panic button's first datagrams: ``ctl land`` / ``ctl emergency`` act before anything else loads.

Owns: recognising ``ctl land`` (either drone) and ``ctl emergency`` (Tello) on the raw command line,
which drone it is (``--model``, else the config file's ``drone.model``, else the AR.Drone), the
drone's address (``--host`` / ``--at-port``, else the file's ``drone.host`` / ``drone.command_port``
(or its old name ``at_port``), else the model's defaults), and best-effort UDP datagrams in that drone's protocol:

    AR.Drone   land        AT*REF=1,<land>
    Tello      land        "command" then "land"       (SDK mode first: nothing is taken before it)
    Tello      emergency   "command" then "emergency"

Must not: import anything but the standard library (and PyYAML, only to read ``--config``), wait, or
fail: the real ``ctl`` (``commands/ctl.py``) runs right after and keeps sending until the drone is
down; this only spares the operator the interpreter's import time (asyncio, pydantic, the protocol
and logging modules: about 0.3 s on a small machine) before the drone starts to descend. When the
command line and the file disagree on the model, nothing is sent: the real ``ctl`` refuses it.

Sequence number 1 is what the AR.Drone treats as a restart of the sequence, so its datagram is
accepted whatever a previous client sent, and so is the real ``ctl``'s own sequence, which also
starts at 1.
"""

from __future__ import annotations

import socket
from collections.abc import Sequence
from typing import Any

DEFAULT_HOST = "192.168.1.1"
DEFAULT_AT_PORT = 5556
TELLO_HOST = "192.168.10.1"
TELLO_COMMAND_PORT = 8889
LAND_REF = b"AT*REF=1,290717696\r"
"""Sequence 1, the REF base value with neither the take-off nor the emergency bit: land."""
TELLO_PANIC: dict[str, tuple[bytes, ...]] = {
    "land": (b"command", b"land"),
    "emergency": (b"command", b"emergency"),
}
MODELS = ("ardrone2", "tello")

Plan = tuple[tuple[str, int], tuple[bytes, ...]]


def _option(words: Sequence[str], name: str) -> str | None:
    for i, word in enumerate(words):
        if word == name and i + 1 < len(words):
            return words[i + 1]
        if word.startswith(name + "="):
            return word[len(name) + 1 :]
    return None


def _file_drone(path: str) -> dict[str, Any] | None:
    """The ``drone:`` section of a config file as written ({} when absent), None if unreadable."""
    try:
        import yaml

        with open(path, encoding="utf-8") as f:
            data = yaml.safe_load(f)
    except Exception:  # a missing or bad file: the real ctl says what is wrong with it
        return None
    if data is None:
        return {}
    if not isinstance(data, dict):
        return None
    drone = data.get("drone")
    if drone is None:
        return {}
    return drone if isinstance(drone, dict) else None


def panic_plan(words: Sequence[str]) -> Plan | None:
    """Where the early datagrams go and what they are for this command line, or None when it is not
    a plain ``ctl land ...`` / Tello ``ctl emergency ...`` (another command, ``--help``, a config it
    cannot read, a model mismatch, a host that is not an IPv4 address, or a port it cannot read:
    the real ``ctl`` then starts as it always does)."""
    commands = [w for w in words if not w.startswith("-")]
    if len(commands) < 2 or commands[0] != "ctl" or commands[1] not in ("land", "emergency"):
        return None
    if any(w in ("-h", "--help") for w in words):
        return None
    model = _option(words, "--model")
    drone: dict[str, Any] = {}
    config = _option(words, "--config")
    if config is not None:
        read = _file_drone(config)
        if read is None:
            return None
        drone = read
        in_file = drone.get("model", "ardrone2")
        if model is not None and model != in_file:
            return None  # the real ctl refuses the mismatch
        model = in_file
    model = model or "ardrone2"
    if model not in MODELS or (commands[1] == "emergency" and model != "tello"):
        return None
    tello = model == "tello"
    host = _option(words, "--host") or drone.get("host") or (TELLO_HOST if tello else DEFAULT_HOST)
    if not isinstance(host, str):
        return None
    try:
        socket.inet_pton(socket.AF_INET, host)  # a name would need a DNS lookup, which may stall
    except OSError:
        return None
    port_text = _option(words, "--at-port")
    try:
        port = int(port_text) if port_text is not None else drone.get("command_port", drone.get("at_port"))
    except ValueError:
        return None  # argparse will say what is wrong with it
    if port is None:
        port = TELLO_COMMAND_PORT if tello else DEFAULT_AT_PORT
    if isinstance(port, bool) or not isinstance(port, int) or not 0 < port < 65536:
        return None
    return (host, port), TELLO_PANIC[commands[1]] if tello else (LAND_REF,)


def land_target(words: Sequence[str]) -> tuple[str, int] | None:
    """Where ``panic_plan`` sends, if anywhere."""
    plan = panic_plan(words)
    return None if plan is None else plan[0]


def send_early_land(words: Sequence[str]) -> bool:
    """Send the panic datagrams if ``words`` is such a command line; True when they went out."""
    plan = panic_plan(words)
    if plan is None:
        return False
    target, datagrams = plan
    try:
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as sock:
            for data in datagrams:
                sock.sendto(data, target)
    except OSError:  # no route, no network: the real ctl reports it
        return False
    return True
