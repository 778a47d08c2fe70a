"""``gesture-daemon ctl land`` / ``ctl emergency`` for a Tello: the panic button in the Tello's SDK.

Owns: what ctl sends a Tello and when it counts as confirmed. Must not: speak AT commands
(``commands/ctl.py`` does, for the AR.Drone), fly, or decide anything but landing.

What it sends, from a fresh command socket (replies come back to it)::

    start           "command", then "land" (or "emergency"), BURST times BURST_GAP_S apart
                    (``commands/panic.py`` sent the first pair before the imports)
    then            the pair again every RETRY_S until confirmed or the timeout

Confirmed: the state lines (bound on the state port, as the daemon does; the drone sends them to
the host that sent ``command``) show the drone on the ground (``h`` and ``tof`` both) for
``LANDED_LINES`` lines. Without state lines (the port is taken: a daemon still runs) it cannot
confirm and says so (exit 1), having sent land all along.
"""

from __future__ import annotations

import select
import socket
import time

from gesture_daemon.errors import UserInputError
from gesture_daemon.link.tello_status import LANDED_LINES, on_ground
from gesture_daemon.logs import get_logger
from gesture_daemon.tello.errors import TelloProtocolError
from gesture_daemon.tello.replies import classify_reply
from gesture_daemon.tello.state import parse_state

log = get_logger("commands.ctl_tello")

BURST = 3
BURST_GAP_S = 0.1
RETRY_S = 1.0
ACTIONS = ("land", "emergency")


def run_tello(
    action: str, host: str, command_port: int, state_port: int, timeout_s: float
) -> tuple[int, str]:
    """Send ``action`` to the Tello until it is down or ``timeout_s`` passes; (exit code, message)."""
    if action not in ACTIONS:
        raise UserInputError(f"ctl {action} does not speak to a Tello yet (land and emergency do)")
    try:
        ip = socket.gethostbyname(host)
    except OSError as err:
        raise UserInputError(f"cannot resolve the Tello's address {host!r}: {err}") from None
    cmd = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    cmd.bind(("0.0.0.0", 0))
    state: socket.socket | None = None
    listener = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    try:
        listener.bind(("0.0.0.0", state_port))
        state = listener
    except OSError as err:
        log.warning("tello_ctl_state_port_busy", port=state_port, error=err.strerror)
        listener.close()
    try:
        return _loop(action, cmd, state, (ip, command_port), state_port, timeout_s)
    finally:
        cmd.close()
        if state is not None:
            state.close()


def _loop(
    action: str,
    cmd: socket.socket,
    state: socket.socket | None,
    target: tuple[str, int],
    state_port: int,
    timeout_s: float,
) -> tuple[int, str]:
    start = time.monotonic()
    deadline = start + timeout_s
    next_send = start
    pairs = ground = lines = 0
    word = action.encode("ascii")
    while True:
        now = time.monotonic()
        if now >= deadline:
            break
        if now >= next_send:
            for data in (b"command", word):
                try:
                    cmd.sendto(data, target)
                except OSError as err:
                    log.warning("tello_ctl_send_failed", command=data.decode(), error=err.strerror)
            pairs += 1
            log.info("tello_ctl_sent", command=action, times=pairs)
            next_send = now + (BURST_GAP_S if pairs < BURST else RETRY_S)
        socks = [cmd] if state is None else [cmd, state]
        ready, _, _ = select.select(socks, [], [], max(0.0, min(next_send, deadline) - now))
        for sock in ready:
            data, addr = sock.recvfrom(4096)
            if addr[0] != target[0]:
                continue
            try:
                if sock is cmd:
                    reply = classify_reply(data)
                    log.info("tello_ctl_reply", reply=reply.text, ok=reply.ok)
                    continue
                line = parse_state(data)
            except TelloProtocolError as err:
                log.warning("tello_ctl_garbage", error=str(err))
                continue
            lines += 1
            ground = ground + 1 if on_ground(line) else 0
        if ground >= LANDED_LINES:
            elapsed = time.monotonic() - start
            log.info("tello_ctl_confirmed", command=action, elapsed_s=round(elapsed, 3))
            return 0, f"{action}: the Tello is on the ground ({elapsed:.1f} s, sent {pairs} times)"
    if state is None:
        why = f"the state port {state_port} is taken (a gesture-daemon still running?)"
    elif lines == 0:
        why = f"no state lines on port {state_port}"
    else:
        why = "the state lines do not show it on the ground"
    return 1, f"{action} sent {pairs} times over {timeout_s:g} s, not confirmed: {why}"
