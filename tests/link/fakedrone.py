"""Small fake drone peers over real loopback sockets, for the link and ctl tests.

``UdpCollector`` records every datagram it receives. ``FakeDrone`` answers the navdata trigger and
reads AT commands like the firmware: bootstrap packets until ``general:navdata_demo`` arrives, the
command-ACK bit after a CONFIG until ``CTRL 5,0``, REF take-off/land moving the control state, the
com-watchdog bit on request, and so on. Tests drive and inspect its state directly.
"""

from __future__ import annotations

import asyncio
import socket
from collections.abc import Awaitable, Callable
from dataclasses import dataclass, field
from types import TracebackType

from gesture_daemon.ardrone.at import REF_EMERGENCY_BIT, REF_TAKEOFF_BIT, ParsedAt, parse_datagram


class _Recorder(asyncio.DatagramProtocol):
    def __init__(self, sink: UdpCollector) -> None:
        self.sink = sink

    def datagram_received(self, data: bytes, addr: tuple[str | object, int]) -> None:
        self.sink.datagrams.append(data)
        self.sink.addrs.append((str(addr[0]), int(addr[1])))
        self.sink.changed.set()


class UdpCollector:
    """A UDP server on 127.0.0.1 (free port) that keeps what it receives."""

    def __init__(self, host: str = "127.0.0.1") -> None:
        self.host = host
        self.port = 0
        self.datagrams: list[bytes] = []
        self.addrs: list[tuple[str, int]] = []
        self.changed = asyncio.Event()
        self.transport: asyncio.DatagramTransport | None = None

    async def __aenter__(self) -> UdpCollector:
        loop = asyncio.get_running_loop()
        transport, _ = await loop.create_datagram_endpoint(
            lambda: _Recorder(self), local_addr=(self.host, 0), family=socket.AF_INET
        )
        self.transport = transport
        self.port = int(transport.get_extra_info("sockname")[1])
        return self

    async def __aexit__(
        self, et: type[BaseException] | None, e: BaseException | None, tb: TracebackType | None
    ) -> None:
        if self.transport is not None:
            self.transport.close()

    async def settle(self, quiet_s: float = 0.05, limit_s: float = 2.0) -> None:
        """Wait until nothing arrived for ``quiet_s`` (loopback delivery is fast but asynchronous)."""
        loop = asyncio.get_running_loop()
        end = loop.time() + limit_s
        while loop.time() < end:
            self.changed.clear()
            try:
                await asyncio.wait_for(self.changed.wait(), quiet_s)
            except TimeoutError:
                return

    def commands(self) -> list[ParsedAt]:
        """Every AT command received so far, in order."""
        out: list[ParsedAt] = []
        for data in self.datagrams:
            out.extend(parse_datagram(data)[0])
        return out


@dataclass
class DroneModel:
    """What the fake firmware remembers."""

    bootstrap: bool = True
    demo_mode: bool = False
    ack: bool = False
    flying: bool = False
    emergency: bool = False
    com_watchdog: bool = False
    ctrl_state: int = 2  # LANDED
    ctrl_minor: int = 0
    battery_pct: int = 87
    altitude_mm: int = 0
    configs: list[tuple[str, str]] = field(default_factory=list)
    ctrl_modes: list[int] = field(default_factory=list)
    comwdg_count: int = 0
    refs: list[int] = field(default_factory=list)
    others: list[str] = field(default_factory=list)


class _AtServer(asyncio.DatagramProtocol):
    def __init__(self, drone: FakeDrone) -> None:
        self.drone = drone

    def datagram_received(self, data: bytes, addr: tuple[str | object, int]) -> None:
        cmds, _ = parse_datagram(data)
        for cmd in cmds:
            self.drone.on_at(cmd)


class _NavServer(asyncio.DatagramProtocol):
    def __init__(self, drone: FakeDrone) -> None:
        self.drone = drone

    def datagram_received(self, data: bytes, addr: tuple[str | object, int]) -> None:
        self.drone.on_trigger(data, (str(addr[0]), int(addr[1])))


class FakeDrone:
    """A scripted AR.Drone on loopback: UDP AT server + UDP navdata server (free ports).

    Navdata is sent at ``rate_hz`` to whoever sent the last trigger, while ``talking`` is True. With
    ``answer_triggers`` False the drone stays silent (an unreachable drone).
    """

    def __init__(self, *, rate_hz: float = 50.0, host: str = "127.0.0.1") -> None:
        self.host = host
        self.rate_hz = rate_hz
        self.model = DroneModel()
        self.at_port = 0
        self.navdata_port = 0
        self.talking = True
        self.answer_triggers = True
        self.takeoff_ticks = 3
        self.ack_configs = True
        self.ignore_ref = False
        self.emergency_clearable = True
        self._last_select = False
        self.triggers: list[tuple[bytes, tuple[str, int]]] = []
        self.at_log: list[ParsedAt] = []
        self.sequence = 0
        self.sent = 0
        self._client: tuple[str, int] | None = None
        self._at: asyncio.DatagramTransport | None = None
        self._nav: asyncio.DatagramTransport | None = None
        self._task: asyncio.Task[None] | None = None
        self._pending_takeoff = 0

    async def __aenter__(self) -> FakeDrone:
        loop = asyncio.get_running_loop()
        self._at, _ = await loop.create_datagram_endpoint(
            lambda: _AtServer(self), local_addr=(self.host, 0), family=socket.AF_INET
        )
        self._nav, _ = await loop.create_datagram_endpoint(
            lambda: _NavServer(self), local_addr=(self.host, 0), family=socket.AF_INET
        )
        self.at_port = int(self._at.get_extra_info("sockname")[1])
        self.navdata_port = int(self._nav.get_extra_info("sockname")[1])
        self._task = asyncio.create_task(self._send_loop())
        return self

    async def __aexit__(
        self, et: type[BaseException] | None, e: BaseException | None, tb: TracebackType | None
    ) -> None:
        if self._task is not None:
            self._task.cancel()
            await asyncio.gather(self._task, return_exceptions=True)
        for t in (self._at, self._nav):
            if t is not None:
                t.close()

    # --- what the drone hears -------------------------------------------------------------------
    def on_trigger(self, data: bytes, addr: tuple[str, int]) -> None:
        self.triggers.append((data, addr))
        if self.answer_triggers:
            self._client = addr

    def on_at(self, cmd: ParsedAt) -> None:
        self.at_log.append(cmd)
        m = self.model
        if cmd.name == "CONFIG":
            key, value = cmd.args[0], cmd.args[1]
            m.configs.append((key, value))
            if not self.ack_configs:
                return
            if key == "general:navdata_demo":
                m.demo_mode = value == "TRUE"
                m.bootstrap = False
            m.ack = True
        elif cmd.name == "CTRL":
            mode = cmd.int_arg(0)
            m.ctrl_modes.append(mode)
            if mode == 5:
                m.ack = False
        elif cmd.name == "COMWDG":
            m.comwdg_count += 1
            m.com_watchdog = False
        elif cmd.name == "REF":
            bits = cmd.int_arg(0)
            m.refs.append(bits)
            if self.ignore_ref:
                return
            select = bool(bits & REF_EMERGENCY_BIT)
            if select and not self._last_select:  # the emergency bit acts on its rising edge
                if not m.emergency:
                    m.emergency = True
                    m.flying = False
                    m.ctrl_state = 2
                    m.altitude_mm = 0
                elif self.emergency_clearable:
                    m.emergency = False
            self._last_select = select
            if m.emergency:
                return
            if bits & REF_TAKEOFF_BIT and not m.flying:
                m.flying = True
                m.ctrl_state = 6  # TRANS_TAKEOFF
                self._pending_takeoff = self.takeoff_ticks
            elif not bits & REF_TAKEOFF_BIT and m.flying:
                m.flying = False
                m.ctrl_state = 2
                m.altitude_mm = 0
                m.ctrl_minor = 0
        elif cmd.name == "CALIB":
            m.others.append("CALIB")
            if m.flying and cmd.int_arg(0) == 0:
                m.ctrl_minor = 12  # HOVERING_MAGNETO_CALIB
        else:
            m.others.append(cmd.name)

    # --- what the drone says --------------------------------------------------------------------
    def fly(self) -> None:
        """Put the drone in the air, hovering, out of bootstrap (as if another client flew it)."""
        m = self.model
        m.bootstrap, m.demo_mode = False, True
        m.flying, m.ctrl_state, m.altitude_mm = True, 4, 900

    def state_word(self) -> int:
        m = self.model
        state = (1 << 23) | (1 << 24) | (1 << 25) | (1 << 26) | (1 << 27)
        if m.flying:
            state |= 1 << 0
        if m.ack:
            state |= 1 << 6
        if m.demo_mode:
            state |= 1 << 10
        if m.bootstrap:
            state |= 1 << 11
        if m.com_watchdog:
            state |= 1 << 30
        if m.emergency:
            state |= 1 << 31
        return state

    def packet(self) -> bytes:
        from gesture_daemon.ardrone.navdata import Demo, encode_demo, encode_navdata, encode_time

        m = self.model
        self.sequence += 1
        options: list[tuple[int, bytes]] = []
        if not m.bootstrap:
            demo = Demo(
                ctrl_state=m.ctrl_state,
                ctrl_minor=m.ctrl_minor,
                battery_pct=m.battery_pct,
                theta_mdeg=1500.0,
                phi_mdeg=-2500.0,
                psi_mdeg=90000.0,
                altitude_mm=m.altitude_mm,
                vx_mm_s=10.0,
                vy_mm_s=-20.0,
                vz_mm_s=0.0,
            )
            options = [(0, encode_demo(demo)), (1, encode_time(12.5))]
        return encode_navdata(self.state_word(), self.sequence, 1, options)

    def send_navdata(self, data: bytes | None = None) -> None:
        if self._nav is not None and self._client is not None:
            self._nav.sendto(data if data is not None else self.packet(), self._client)
            self.sent += 1

    async def _send_loop(self) -> None:
        while True:
            await asyncio.sleep(1.0 / self.rate_hz)
            if self._pending_takeoff:
                self._pending_takeoff -= 1
                if not self._pending_takeoff and self.model.flying:
                    self.model.ctrl_state = 4  # HOVERING
                    self.model.altitude_mm = 800
            if self.talking:
                self.send_navdata()


Script = Callable[[int, asyncio.StreamWriter], Awaitable[None]]


class VideoServer:
    """A TCP server on 127.0.0.1 (free port); connection number k (from 0) runs ``script(k, writer)``.

    When the script returns the connection is closed (the drone dropping the stream).
    """

    def __init__(self, script: Script) -> None:
        self.script = script
        self.port = 0
        self.connections = 0
        self._server: asyncio.Server | None = None
        self._handlers: set[asyncio.Task[None]] = set()

    async def __aenter__(self) -> VideoServer:
        self._server = await asyncio.start_server(self._handle, "127.0.0.1", 0)
        self.port = int(self._server.sockets[0].getsockname()[1])
        return self

    async def __aexit__(
        self, et: type[BaseException] | None, e: BaseException | None, tb: TracebackType | None
    ) -> None:
        if self._server is not None:
            self._server.close()
        for task in list(self._handlers):
            task.cancel()
        await asyncio.gather(*self._handlers, return_exceptions=True)
        if self._server is not None:
            await self._server.wait_closed()

    async def _handle(self, reader: asyncio.StreamReader, writer: asyncio.StreamWriter) -> None:
        k = self.connections
        self.connections += 1
        task = asyncio.current_task()
        assert task is not None
        self._handlers.add(task)
        try:
            await self.script(k, writer)
            await writer.drain()
        except ConnectionError:
            pass
        finally:
            writer.close()
            self._handlers.discard(task)
