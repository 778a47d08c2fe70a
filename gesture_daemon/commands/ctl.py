"""``gesture-daemon ctl COMMAND``: a manual remote for an operator, without the daemon.

Owns: the operator commands (status, takeoff, land, hover, emergency, reset, ftrim, magneto-calib,
led, config), what each one sends every tick, what navdata must show for it to count as confirmed,
and the exit codes: 0 confirmed, 1 not confirmed (with a message saying what was seen), 2 bad
arguments or an unreachable drone (no navdata within the timeout), 3 refused because a live
gesture-daemon flies that drone (``runmarker``; ``--force`` overrides, and ``land`` only warns). Every command runs the real
30 Hz ``CommandLoop`` with a ``NavdataLink``. Must not: hold protocol logic (``ardrone/``) or
transport logic (``link/``).

``land`` is the panic button: it sends the land REF from the very first tick, whether or not
navdata ever arrives, for its whole timeout, and only then says it could not confirm. It must start
fast: without ``--config``, ctl takes the ``drone:`` defaults from ``LinkParams`` and imports
neither pydantic nor YAML (a test keeps ``LinkParams()`` equal to ``config.DroneConfig()``).

A Tello (``--model tello``, or a config whose ``drone.model`` is ``tello``; a mismatch of the two
is refused) gets ``land`` and ``emergency`` in its own SDK (``commands/ctl_tello.py``: ``command``
then the word, repeated, confirmed by its state lines); the other commands refuse a Tello.

What each command sends per tick to an AR.Drone (besides the navdata link's CONFIG / CTRL / COMWDG)::

    status          nothing else (one readable line a second; --json: every packet as a JSON line)
    takeoff         REF take-off + PCMD hover, once navdata shows no emergency and the drone landed
    land            REF land + PCMD hover from the first tick
    hover           REF take-off + PCMD hover (flag 0), only if navdata shows the drone flying
    emergency       REF with the emergency bit until navdata shows EMERGENCY, then REF land
    reset           while navdata shows EMERGENCY: REF with bit 8 toggling on/off every few ticks
    ftrim           AT*FTRIM on a few ticks, on the ground only (the drone has no FTRIM ack)
    magneto-calib   AT*CALIB=0 (re-sent each second) with REF take-off + hover, in flight only
    led ANIM        CONFIG leds:leds_anim through the ACK flow + AT*LED
    config KEY VAL  CONFIG through the ACK flow
"""

from __future__ import annotations

import argparse
import asyncio
import json
import sys
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, fields, replace
from typing import TYPE_CHECKING, Any

from gesture_daemon.ardrone import at
from gesture_daemon.ardrone.at import AtCommand
from gesture_daemon.ardrone.config_session import ConfigSession
from gesture_daemon.ardrone.errors import CommandValueError
from gesture_daemon.ardrone.navdata import ControlState, Navdata, StateFlag
from gesture_daemon.commands.inspect import logs_to_stderr, navdata_json
from gesture_daemon.errors import UserInputError
from gesture_daemon.link.command_loop import CommandLoop
from gesture_daemon.link.navdata_link import NavdataLink
from gesture_daemon.logs import get_logger
from gesture_daemon.runmarker import live_markers

if TYPE_CHECKING:
    from gesture_daemon.config import DroneConfig

log = get_logger("commands.ctl")

EXIT_OK = 0
EXIT_NOT_CONFIRMED = 1
EXIT_UNREACHABLE = 2
EXIT_DAEMON_RUNNING = 3

LED_ANIMATIONS: tuple[str, ...] = (
    "blinkGreenRed",
    "blinkGreen",
    "blinkRed",
    "blinkOrange",
    "snakeGreenRed",
    "fire",
    "standard",
    "red",
    "green",
    "redSnake",
    "blank",
    "rightMissile",
    "leftMissile",
    "doubleMissile",
    "frontLeftGreenOthersRed",
    "frontRightGreenOthersRed",
    "rearRightGreenOthersRed",
    "rearLeftGreenOthersRed",
    "leftGreenRightRed",
    "leftRedRightGreen",
    "blinkStandard",
)

DEFAULT_TIMEOUT_S = {"land": 15.0, "takeoff": 10.0, "status": 5.0}
_FLYING_STATES = {ControlState.FLYING, ControlState.HOVERING, ControlState.TRANS_GOTOFIX}
_RESET_TOGGLE_TICKS = 3
_FTRIM_TICKS = 5
_CALIB_RESEND_S = 1.0
_HOVERING_MAGNETO_CALIB = 12


def led_animation(text: str) -> int:
    """An LED animation by id (0-20) or name (case-insensitive, e.g. ``blinkGreen``)."""
    if text.isdigit():
        anim = int(text)
        if 0 <= anim < len(LED_ANIMATIONS):
            return anim
    else:
        for i, name in enumerate(LED_ANIMATIONS):
            if name.lower() == text.lower():
                return i
    raise UserInputError(
        f"unknown LED animation {text!r}; use an id 0-{len(LED_ANIMATIONS) - 1} or one of "
        + ", ".join(LED_ANIMATIONS)
    )


def is_flying(nav: Navdata) -> bool:
    """Airborne and under control: the demo control state if present, else the FLYING state bit."""
    if nav.demo is not None:
        return nav.demo.ctrl_state in _FLYING_STATES
    return nav.flag(StateFlag.FLYING)


def is_landed(nav: Navdata) -> bool:
    """On the ground: demo control state LANDED (or DEFAULT/INIT), else the FLYING bit clear."""
    if nav.demo is not None:
        return nav.demo.ctrl_state in (ControlState.LANDED, ControlState.DEFAULT, ControlState.INIT)
    return not nav.flag(StateFlag.FLYING)


def describe(nav: Navdata | None) -> str:
    """A short human description of what navdata last showed."""
    if nav is None:
        return "no navdata"
    parts = []
    if nav.demo is not None:
        parts.append(nav.demo.control_state_name)
        parts.append(f"battery {nav.demo.battery_pct}%")
        parts.append(f"altitude {nav.demo.altitude_mm / 1000:.2f} m")
    else:
        parts.append("flying bit set" if nav.flag(StateFlag.FLYING) else "flying bit clear")
    if nav.flag(StateFlag.EMERGENCY):
        parts.append("EMERGENCY")
    if nav.flag(StateFlag.NAVDATA_BOOTSTRAP):
        parts.append("bootstrap")
    return ", ".join(parts)


@dataclass(frozen=True)
class LinkParams:
    """What ctl needs of the ``drone:`` config section; the defaults are ``DroneConfig()``'s."""

    model: str = "ardrone2"
    host: str = "192.168.1.1"
    at_port: int = 5556
    navdata_port: int = 5554
    navdata_local_port: int = 0
    navdata_retrigger_s: float = 1.0
    command_rate_hz: float = 30.0
    config_ack_timeout_s: float = 0.5
    config_retries: int = 5
    session_id: str = "4a1d0c3e"
    profile_id: str = "6a7e5f21"
    application_id: str = "9c0b1d7a"

    @classmethod
    def from_drone(cls, drone: DroneConfig) -> LinkParams:
        """The same fields from a loaded (validated) ``drone:`` section."""
        names = {"at_port": "command_port", "navdata_port": "state_port"}
        return cls(**{f.name: getattr(drone, names.get(f.name, f.name)) for f in fields(cls)})


class Remote:
    """The command loop and navdata link of one ctl run, plus the REF/PCMD state it sends.

    ``ref_takeoff`` None sends no REF at all; ``pcmd`` None sends no PCMD. ``oneshots`` go out on the
    next tick. ``emergency_pattern`` None keeps bit 8 clear; otherwise it is called with the tick
    number and returns whether to set bit 8 on this tick.
    """

    def __init__(self, drone: LinkParams, *, rate_hz: float | None = None, demo: bool = True) -> None:
        self.drone = drone
        self.ref_takeoff: bool | None = None
        self.emergency_pattern: Callable[[int], bool] | None = None
        self.pcmd: AtCommand | None = None
        self.oneshots: deque[AtCommand] = deque(maxlen=64)
        self.queue: asyncio.Queue[Navdata] = asyncio.Queue(maxsize=256)
        self.total_packets = 0
        self._changed = asyncio.Event()
        self._tick = 0
        self.nav = NavdataLink(
            drone.host,
            drone.navdata_port,
            on_navdata=self._on_navdata,
            local_port=drone.navdata_local_port,
            demo=demo,
            retrigger_s=drone.navdata_retrigger_s,
            config_session=ConfigSession(
                drone.session_id,
                drone.profile_id,
                drone.application_id,
                ack_timeout_s=drone.config_ack_timeout_s,
                max_attempts=drone.config_retries + 1,
            ),
        )
        self.loop = CommandLoop(drone.host, drone.at_port, rate_hz or drone.command_rate_hz, self._produce)
        self._tasks: list[asyncio.Task[None]] = []

    @property
    def latest(self) -> Navdata | None:
        return self.nav.latest

    def _on_navdata(self, nav: Navdata, now: float) -> None:
        if self.queue.full():
            self.queue.get_nowait()  # newest wins
        self.queue.put_nowait(nav)
        self.total_packets += 1
        self._changed.set()

    def _produce(self, now: float) -> list[AtCommand]:
        self._tick += 1
        cmds = self.nav.pending_commands()
        while self.oneshots:
            cmds.append(self.oneshots.popleft())
        if self.ref_takeoff is not None or self.emergency_pattern is not None:
            emergency = self.emergency_pattern(self._tick) if self.emergency_pattern is not None else False
            cmds.append(at.ref(bool(self.ref_takeoff), emergency))
        if self.pcmd is not None:
            cmds.append(self.pcmd)
        return cmds

    async def __aenter__(self) -> Remote:
        await self.nav.start()
        try:
            await self.loop.start()
        except BaseException:
            self.nav.close()
            raise
        self._tasks = [asyncio.create_task(self.nav.run()), asyncio.create_task(self.loop.run())]
        return self

    async def __aexit__(self, *exc: object) -> None:
        self.loop.stop()
        self.nav.stop()
        results = await asyncio.gather(*self._tasks, return_exceptions=True)
        for r in results:
            if isinstance(r, BaseException) and not isinstance(r, asyncio.CancelledError):
                raise r

    def _check_tasks(self) -> None:
        for task in self._tasks:
            if task.done() and not task.cancelled():
                err = task.exception()
                if err is not None:
                    raise err

    async def wait_for(self, predicate: Callable[[Navdata], bool], deadline: float) -> Navdata | None:
        """The first navdata (the latest, or one arriving later) satisfying ``predicate`` before ``deadline``."""
        while True:
            self._check_tasks()
            latest = self.latest
            if latest is not None and predicate(latest):
                return latest
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                return None
            self._changed.clear()
            try:
                await asyncio.wait_for(self._changed.wait(), min(remaining, 0.25))
            except TimeoutError:
                continue

    async def settle(self, limit_s: float = 1.0) -> None:
        """Before leaving: let a CONFIG handshake finish (ACK cleared) and the last commands go out."""
        end = time.monotonic() + limit_s
        while time.monotonic() < end and not self.nav.config.idle:
            await asyncio.sleep(self.loop.period_s)
        await asyncio.sleep(2 * self.loop.period_s)

    async def first_navdata(self, deadline: float) -> Navdata | None:
        return await self.wait_for(lambda nav: True, deadline)


# -- the commands --------------------------------------------------------------------------------


class Outcome:
    """Exit code and message of one command."""

    def __init__(self, code: int, message: str) -> None:
        self.code = code
        self.message = message


def _unreachable(drone: LinkParams, timeout_s: float) -> Outcome:
    return Outcome(
        EXIT_UNREACHABLE,
        f"no navdata from {drone.host}:{drone.navdata_port} within {timeout_s:g} s: "
        "is the drone on, and is this machine on its WiFi?",
    )


STATUS_FLAGS: tuple[tuple[StateFlag, str], ...] = (
    (StateFlag.EMERGENCY, "EMERGENCY"),
    (StateFlag.VBAT_LOW, "battery low"),
    (StateFlag.COM_LOST, "com lost"),
    (StateFlag.COM_WATCHDOG, "watchdog"),
)
"""State bits a person must see in ``ctl status`` (shown only when set)."""

STATUS_EVERY_S = 1.0


def status_line(nav: Navdata, packets_per_s: float | None) -> str:
    """One readable line: phase, battery, altitude, speeds, link, and any alarm bits."""
    parts = [time.strftime("%H:%M:%S")]
    d = nav.demo
    if d is None:
        parts.append("no demo navdata yet")
    else:
        parts += [
            f"{CONTROL_STATE_TEXT.get(d.ctrl_state, f'state {d.ctrl_state}'):<9}",
            f"battery {d.battery_pct:3d} %",
            f"altitude {d.altitude_mm / 1000:4.2f} m",
            f"speed x {d.vx_mm_s / 1000:+.2f} y {d.vy_mm_s / 1000:+.2f} z {d.vz_mm_s / 1000:+.2f} m/s",
        ]
    link = []
    if packets_per_s is not None:
        link.append(f"{packets_per_s:.0f} navdata/s")
    if nav.wifi is not None:
        link.append(f"wifi {nav.wifi.link_quality}")
    if link:
        parts.append("link " + ", ".join(link))
    alarms = [text for flag, text in STATUS_FLAGS if nav.flag(flag)]
    if alarms:
        parts.append("! " + ", ".join(alarms))
    return "  ".join(parts)


CONTROL_STATE_TEXT: dict[int, str] = {
    int(ControlState.DEFAULT): "unknown",
    int(ControlState.INIT): "starting",
    int(ControlState.LANDED): "landed",
    int(ControlState.FLYING): "flying",
    int(ControlState.HOVERING): "hovering",
    int(ControlState.TEST): "test",
    int(ControlState.TRANS_TAKEOFF): "take-off",
    int(ControlState.TRANS_GOTOFIX): "goto-fix",
    int(ControlState.TRANS_LANDING): "landing",
    int(ControlState.TRANS_LOOPING): "looping",
}


async def _cmd_status(r: Remote, args: argparse.Namespace, deadline: float) -> Outcome:
    printed = 0
    received: deque[float] = deque(maxlen=256)  # arrival times, for the navdata rate
    next_line_s = 0.0
    while args.count is None or printed < args.count:
        # the first packet must come before the deadline; later, with --count, a silence as long
        # as the timeout ends the wait (without --count we wait for the drone until interrupted)
        if printed == 0:
            wait: float | None = max(0.0, deadline - time.monotonic())
        else:
            wait = args.timeout if args.count is not None else None
        try:
            nav = await asyncio.wait_for(r.queue.get(), wait)
        except TimeoutError:
            if printed == 0:
                return _unreachable(r.drone, args.timeout)
            return Outcome(EXIT_NOT_CONFIRMED, f"navdata stopped after {printed} packets")
        now = time.monotonic()
        received.append(now)
        if args.json:
            print(json.dumps(navdata_json(nav), allow_nan=False), flush=True)
            printed += 1
            continue
        if now < next_line_s:
            continue  # the latest packet of each second is the one shown
        if nav.demo is None and now - received[0] < STATUS_EVERY_S:
            continue  # the bootstrap packets before demo navdata: give demo mode a second
        next_line_s = now + STATUS_EVERY_S
        recent = [t for t in received if t > now - STATUS_EVERY_S]
        rate = len(recent) / STATUS_EVERY_S if printed else None
        print(status_line(nav, rate), flush=True)
        printed += 1
    return Outcome(EXIT_OK, "")


async def _cmd_takeoff(r: Remote, args: argparse.Namespace, deadline: float) -> Outcome:
    nav = await r.first_navdata(deadline)
    if nav is None:
        return _unreachable(r.drone, args.timeout)
    if nav.flag(StateFlag.EMERGENCY):
        return Outcome(EXIT_NOT_CONFIRMED, "the drone is in emergency: run `gesture-daemon ctl reset` first")
    if is_flying(nav):
        r.ref_takeoff, r.pcmd = True, at.hover()
        return Outcome(EXIT_OK, f"already flying ({describe(nav)})")
    r.ref_takeoff, r.pcmd = True, at.hover()
    log.info("ctl_takeoff_sent")
    done = await r.wait_for(is_flying, deadline)
    if done is None:
        # not confirmed: do not leave a half-started take-off behind
        r.ref_takeoff = False
        await asyncio.sleep(0.5)
        return Outcome(
            EXIT_NOT_CONFIRMED,
            f"take-off not confirmed within {args.timeout:g} s (last seen: {describe(r.latest)}); sent land",
        )
    return Outcome(
        EXIT_OK,
        f"take-off confirmed ({describe(done)}); the drone now hovers on its own: "
        "`gesture-daemon ctl land` lands it",
    )


async def _cmd_land(r: Remote, args: argparse.Namespace, deadline: float) -> Outcome:
    r.ref_takeoff, r.pcmd = False, at.hover()  # from the first tick, navdata or not
    log.info("ctl_land_sent")
    done = await r.wait_for(is_landed, deadline)
    if done is not None:
        return Outcome(EXIT_OK, f"landed ({describe(done)})")
    if r.latest is None:
        return Outcome(
            EXIT_NOT_CONFIRMED,
            f"sent land for {args.timeout:g} s but no navdata arrived from {r.drone.host}: "
            "could not confirm the drone landed",
        )
    return Outcome(
        EXIT_NOT_CONFIRMED, f"land not confirmed within {args.timeout:g} s (last seen: {describe(r.latest)})"
    )


async def _cmd_hover(r: Remote, args: argparse.Namespace, deadline: float) -> Outcome:
    nav = await r.first_navdata(deadline)
    if nav is None:
        return _unreachable(r.drone, args.timeout)
    if not is_flying(nav) and not nav.flag(StateFlag.FLYING):
        return Outcome(EXIT_NOT_CONFIRMED, f"the drone is not flying ({describe(nav)}): nothing to hover")
    r.ref_takeoff, r.pcmd = True, at.hover()
    done = await r.wait_for(
        lambda n: n.demo is not None and n.demo.ctrl_state == ControlState.HOVERING, deadline
    )
    if done is None:
        return Outcome(EXIT_NOT_CONFIRMED, f"hover not confirmed (last seen: {describe(r.latest)})")
    return Outcome(EXIT_OK, f"hovering ({describe(done)})")


async def _cmd_emergency(r: Remote, args: argparse.Namespace, deadline: float) -> Outcome:
    def pattern(tick: int) -> bool:
        latest = r.latest
        return latest is None or not latest.flag(StateFlag.EMERGENCY)

    r.ref_takeoff, r.emergency_pattern = False, pattern
    log.info("ctl_emergency_sent")
    done = await r.wait_for(lambda n: n.flag(StateFlag.EMERGENCY), deadline)
    if done is None:
        if r.latest is None:
            return _unreachable(r.drone, args.timeout)
        return Outcome(EXIT_NOT_CONFIRMED, f"emergency not confirmed (last seen: {describe(r.latest)})")
    r.emergency_pattern = None  # plain REF land from now on, so nothing toggles it back
    await asyncio.sleep(0.2)
    return Outcome(EXIT_OK, "emergency: motors cut")


async def _cmd_reset(r: Remote, args: argparse.Namespace, deadline: float) -> Outcome:
    nav = await r.first_navdata(deadline)
    if nav is None:
        return _unreachable(r.drone, args.timeout)
    if not nav.flag(StateFlag.EMERGENCY):
        return Outcome(EXIT_OK, f"not in emergency, nothing to reset ({describe(nav)})")

    def pattern(tick: int) -> bool:
        latest = r.latest
        if latest is None or not latest.flag(StateFlag.EMERGENCY):
            return False
        return (tick // _RESET_TOGGLE_TICKS) % 2 == 0

    r.ref_takeoff, r.emergency_pattern = False, pattern
    log.info("ctl_emergency_reset_sent")
    done = await r.wait_for(lambda n: not n.flag(StateFlag.EMERGENCY), deadline)
    r.emergency_pattern = None
    if done is None:
        return Outcome(
            EXIT_NOT_CONFIRMED,
            f"emergency not cleared within {args.timeout:g} s (is its cause still present? {describe(r.latest)})",
        )
    await asyncio.sleep(0.2)
    return Outcome(EXIT_OK, f"emergency cleared ({describe(done)})")


async def _cmd_ftrim(r: Remote, args: argparse.Namespace, deadline: float) -> Outcome:
    nav = await r.first_navdata(deadline)
    if nav is None:
        return _unreachable(r.drone, args.timeout)
    if not is_landed(nav):
        return Outcome(EXIT_NOT_CONFIRMED, f"FTRIM is for the ground only ({describe(nav)})")
    for _ in range(_FTRIM_TICKS):
        r.oneshots.append(at.ftrim())
        await asyncio.sleep(r.loop.period_s)
    log.info("ctl_ftrim_sent", times=_FTRIM_TICKS)
    after = r.total_packets
    done = await r.wait_for(lambda n: r.total_packets > after, deadline)
    if done is None:
        return Outcome(EXIT_NOT_CONFIRMED, "FTRIM sent, but navdata stopped: cannot tell whether it arrived")
    if not is_landed(done):
        return Outcome(EXIT_NOT_CONFIRMED, f"the drone is no longer on the ground ({describe(done)})")
    return Outcome(EXIT_OK, "FTRIM sent on flat ground (the drone does not acknowledge it)")


async def _cmd_magneto_calib(r: Remote, args: argparse.Namespace, deadline: float) -> Outcome:
    nav = await r.first_navdata(deadline)
    if nav is None:
        return _unreachable(r.drone, args.timeout)
    if not is_flying(nav):
        return Outcome(
            EXIT_NOT_CONFIRMED, f"magnetometer calibration needs the drone in flight ({describe(nav)})"
        )
    r.ref_takeoff, r.pcmd = True, at.hover()

    def calibrating(n: Navdata) -> bool:
        return (
            n.demo is not None
            and n.demo.ctrl_state == ControlState.HOVERING
            and n.demo.ctrl_minor == _HOVERING_MAGNETO_CALIB
        )

    while True:
        r.oneshots.append(at.calib(0))
        log.info("ctl_calib_sent", device=0)
        done = await r.wait_for(calibrating, min(deadline, time.monotonic() + _CALIB_RESEND_S))
        if done is not None:
            return Outcome(EXIT_OK, "magnetometer calibration running (the drone turns a full circle)")
        if time.monotonic() >= deadline:
            return Outcome(EXIT_NOT_CONFIRMED, f"calibration not confirmed (last seen: {describe(r.latest)})")


async def _config_flow(
    r: Remote, args: argparse.Namespace, deadline: float, key: str, value: str, scoped: bool
) -> Outcome:
    nav = await r.first_navdata(deadline)
    if nav is None:
        return _unreachable(r.drone, args.timeout)
    session = r.nav.config
    done_before = session.done.count(key)
    failed_before = sum(1 for f in session.failed if f.key == key)
    if not r.nav.submit_config(key, value, scoped):
        return Outcome(EXIT_NOT_CONFIRMED, f"{key}: the CONFIG queue is full")

    def finished(_: Navdata) -> bool:
        return (
            session.done.count(key) > done_before
            or sum(1 for f in session.failed if f.key == key) > failed_before
        )

    result = await r.wait_for(finished, deadline)
    if session.done.count(key) > done_before:
        return Outcome(EXIT_OK, f"{key} = {value}: acknowledged by the drone")
    if result is None:
        return Outcome(EXIT_NOT_CONFIRMED, f"{key} = {value}: no acknowledgement within {args.timeout:g} s")
    reason = next(f.reason for f in reversed(session.failed) if f.key == key)
    return Outcome(EXIT_NOT_CONFIRMED, f"{key} = {value}: not acknowledged ({reason})")


def _led_request(args: argparse.Namespace) -> tuple[int, AtCommand, str]:
    anim = led_animation(args.anim)
    try:
        led_cmd = at.led(anim, args.freq, args.duration)
    except CommandValueError as err:
        raise UserInputError(f"bad LED parameters: {err}") from None
    return anim, led_cmd, f"{anim},{at.float_to_int(args.freq)},{args.duration}"


def _check_config_request(args: argparse.Namespace) -> None:
    if ":" not in args.key:
        raise UserInputError(
            f"config key {args.key!r} must look like section:name (e.g. control:altitude_max)"
        )
    try:
        at.config(args.key, args.value)
    except CommandValueError as err:
        raise UserInputError(f"cannot send {args.key}={args.value!r}: {err}") from None


async def _cmd_led(r: Remote, args: argparse.Namespace, deadline: float) -> Outcome:
    anim, led_cmd, value = _led_request(args)
    nav = await r.first_navdata(deadline)
    if nav is None:
        return _unreachable(r.drone, args.timeout)
    r.oneshots.append(led_cmd)
    out = await _config_flow(r, args, deadline, "leds:leds_anim", value, False)
    if out.code == EXIT_OK:
        out.message = (
            f"LED animation {LED_ANIMATIONS[anim]} ({anim}) at {args.freq:g} Hz for {args.duration} s"
        )
    return out


async def _cmd_config(r: Remote, args: argparse.Namespace, deadline: float) -> Outcome:
    return await _config_flow(r, args, deadline, args.key, args.value, args.scoped)


_COMMANDS: dict[str, Callable[[Remote, argparse.Namespace, float], Any]] = {
    "status": _cmd_status,
    "takeoff": _cmd_takeoff,
    "land": _cmd_land,
    "hover": _cmd_hover,
    "emergency": _cmd_emergency,
    "reset": _cmd_reset,
    "ftrim": _cmd_ftrim,
    "magneto-calib": _cmd_magneto_calib,
    "led": _cmd_led,
    "config": _cmd_config,
}


# -- the command line ----------------------------------------------------------------------------


def register(sub: Any) -> None:
    p = sub.add_parser("ctl", help="manual remote: status, takeoff, land, hover, emergency, ...")
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--config", metavar="FILE", help="read the drone section of this config file")
    common.add_argument(
        "--model",
        choices=["ardrone2", "tello"],
        help="which drone (default from the config: ardrone2); a config saying another is refused",
    )
    common.add_argument("--host", help="drone address (default from the config: 192.168.1.1)")
    common.add_argument("--at-port", type=int, metavar="P", help="AT command UDP port (5556)")
    common.add_argument("--navdata-port", type=int, metavar="P", help="navdata UDP port (5554)")
    common.add_argument(
        "--timeout",
        type=float,
        metavar="S",
        help="seconds to wait for confirmation (default: land 15, takeoff 10, the others 5)",
    )
    common.add_argument(
        "--force", action="store_true", help="command the drone even while a gesture-daemon flies it"
    )
    common.add_argument(
        "--log-level",
        default="error",
        choices=["debug", "info", "warning", "error"],
        help="structured logs on stderr from this level (error)",
    )
    cmds = p.add_subparsers(dest="ctl_command", metavar="COMMAND", parser_class=type(p))
    cmds.required = True
    s = cmds.add_parser(
        "status", parents=[common], help="one readable line a second (phase, battery, altitude, speeds, link)"
    )
    s.add_argument("--count", type=int, metavar="N", help="stop after N lines")
    s.add_argument("--json", action="store_true", help="every navdata packet as a JSON line, for machines")
    cmds.add_parser("takeoff", parents=[common], help="take off and wait until airborne")
    cmds.add_parser("land", parents=[common], help="land (works without navdata; the panic button)")
    cmds.add_parser("hover", parents=[common], help="stop moving and hold position")
    cmds.add_parser("emergency", parents=[common], help="cut the motors NOW (the drone falls)")
    cmds.add_parser("reset", parents=[common], help="clear an emergency state")
    cmds.add_parser("ftrim", parents=[common], help="flat trim (on flat ground)")
    cmds.add_parser("magneto-calib", parents=[common], help="calibrate the magnetometer (in flight)")
    led = cmds.add_parser("led", parents=[common], help="play an LED animation")
    led.add_argument("anim", help=f"animation id 0-{len(LED_ANIMATIONS) - 1} or name (e.g. blinkGreen)")
    led.add_argument("--freq", type=float, default=2.0, help="frequency in Hz (2)")
    led.add_argument("--duration", type=int, default=3, help="duration in seconds (3)")
    cfg = cmds.add_parser("config", parents=[common], help="set a drone config key (waits for its ACK)")
    cfg.add_argument("key", help="section:name, e.g. control:altitude_max")
    cfg.add_argument("value", help="value as the drone expects it (TRUE/FALSE, decimal, text)")
    cfg.add_argument("--scoped", action="store_true", help="send CONFIG_IDS first (session/profile/app keys)")
    p.set_defaults(func=run)


#: ``--model tello`` without a config: the Tello's address and ports (``config.TELLO_DRONE_DEFAULTS``).
TELLO_LINK = LinkParams(model="tello", host="192.168.10.1", at_port=8889, navdata_port=8890)


def _drone_config(args: argparse.Namespace) -> LinkParams:
    model = getattr(args, "model", None)
    if args.config:
        from gesture_daemon.config import load_settings  # pydantic and YAML only for a config file

        drone = LinkParams.from_drone(load_settings(args.config).drone)
        if model is not None and model != drone.model:
            raise UserInputError(
                f"--model {model} but {args.config} says drone.model: {drone.model}; refusing to "
                f"send {model} commands to a {drone.model} (drop --model, or use the right config)"
            )
    elif model == "tello":
        drone = TELLO_LINK
    else:
        drone = LinkParams()
    changes: dict[str, Any] = {}
    if args.host is not None:
        if not args.host.strip():
            raise UserInputError("--host must not be empty")
        changes["host"] = args.host
    for name, value in (("at_port", args.at_port), ("navdata_port", args.navdata_port)):
        if value is not None:
            if not 1 <= value <= 65535:
                raise UserInputError(f"--{name.replace('_', '-')} {value} is not a port (1-65535)")
            changes[name] = value
    if drone.host == "sim" and "host" not in changes:
        raise UserInputError("the config says host: sim; give --host and ports of a running simulator")
    return replace(drone, **changes)


async def _run(args: argparse.Namespace, drone: LinkParams) -> Outcome:
    deadline = time.monotonic() + args.timeout
    async with Remote(drone) as remote:
        outcome: Outcome = await _COMMANDS[args.ctl_command](remote, args, deadline)
        if remote.latest is not None:
            await remote.settle()
    return outcome


def run(args: argparse.Namespace) -> int:
    if args.timeout is None:
        args.timeout = DEFAULT_TIMEOUT_S.get(args.ctl_command, 5.0)
    if not args.timeout > 0:
        raise UserInputError(f"--timeout must be positive, got {args.timeout}")
    if getattr(args, "count", None) is not None and args.count < 1:
        raise UserInputError("--count must be at least 1")
    if args.ctl_command == "led":
        _led_request(args)
    elif args.ctl_command == "config":
        _check_config_request(args)
    drone = _drone_config(args)
    if drone.model == "tello" and args.ctl_command not in ("land", "emergency"):
        raise UserInputError(f"ctl {args.ctl_command} does not speak to a Tello yet (land and emergency do)")
    busy = [m for m in live_markers() if m.flies(drone.host, drone.at_port)]
    if busy:
        who = f"pid {busy[0].pid}" if busy[0].pid is not None else f"see {busy[0].path}"
        if args.ctl_command == "land":
            print(
                f"gesture-daemon ctl land: a gesture-daemon ({who}) is flying this drone; landing anyway",
                file=sys.stderr,
            )
        elif not args.force:
            print(
                f"gesture-daemon ctl {args.ctl_command}: a gesture-daemon ({who}) is flying {drone.host}; "
                "ctl would take its navdata away. Stop it first (systemctl stop gesture-daemon), "
                "or pass --force",
                file=sys.stderr,
            )
            return EXIT_DAEMON_RUNNING
    with logs_to_stderr(args.log_level):
        if drone.model == "tello":
            from gesture_daemon.commands.ctl_tello import run_tello

            code, message = run_tello(
                args.ctl_command, drone.host, drone.at_port, drone.navdata_port, args.timeout
            )
            outcome = Outcome(code, message)
        else:
            outcome = asyncio.run(_run(args, drone))
    if outcome.message:
        stream = sys.stdout if outcome.code == EXIT_OK else sys.stderr
        prefix = "" if outcome.code == EXIT_OK else f"gesture-daemon ctl {args.ctl_command}: "
        print(prefix + outcome.message, file=stream)
    return outcome.code
