"""A client that talks like node-ar-drone 0.3.3 (raw bytes, not our encoder) flies the simulator.

node-ar-drone: 1-byte navdata trigger from an ephemeral port, AT sequence from 0, REF without the
base bits (512 = take off), CR terminators, the CONFIG alone in a second datagram, ``CTRL 5,0`` when
it sees the ACK bit, never COMWDG.
"""

from __future__ import annotations

import asyncio
from collections.abc import AsyncIterator

import pytest

from gesture_daemon.ardrone.navdata import ControlState, Navdata, StateFlag
from gesture_daemon.config import Settings
from gesture_daemon.sim.simulator import SimPorts, Simulator
from tests.guard import GUARD_S
from tests.sim.client import NavdataClient


@pytest.fixture
async def sim() -> AsyncIterator[Simulator]:
    s = Simulator(Settings(), None, SimPorts.free())
    await s.start()
    yield s
    await s.stop()


class NodeLikeClient:
    def __init__(self, sim: Simulator, nav: NavdataClient) -> None:
        self.sim = sim
        self.nav = nav
        self.seq = 0
        self.fly = False
        self.pcmd = "0,0,0,0,0"
        self.pending_config: str | None = '"general:navdata_demo","TRUE"'
        self.queued = ["CTRL={seq},5,0"]
        self.waiting_ack = False
        self.last: Navdata | None = None

    def _cmd(self, body: str) -> str:
        text = "AT*" + body.replace("{seq}", str(self.seq), 1) + "\r"
        self.seq += 1
        return text

    def tick(self) -> None:
        dg = "".join(self._cmd(c) for c in self.queued)
        self.queued = []
        dg += self._cmd("REF={seq}," + ("512" if self.fly else "0"))
        dg += self._cmd("PCMD={seq}," + self.pcmd)
        self.nav.sock.sendto(dg.encode(), ("127.0.0.1", self.sim.ports.at))
        if self.pending_config is not None and not self.waiting_ack:
            self.nav.sock.sendto(
                self._cmd("CONFIG={seq}," + self.pending_config).encode(), ("127.0.0.1", self.sim.ports.at)
            )
            self.waiting_ack = True

    def on_navdata(self, n: Navdata) -> None:
        self.last = n
        if n.flag(StateFlag.COMMAND_ACK) and self.waiting_ack:
            self.queued.append("CTRL={seq},5,0")
            self.pending_config = None
            self.waiting_ack = False


async def test_node_like_client_bootstraps_takes_off_and_flies(sim: Simulator) -> None:
    nav = NavdataClient(sim.ports.navdata)
    client = NodeLikeClient(sim, nav)
    nav.trigger(b"\x01")

    async def loop() -> None:
        while True:
            client.tick()
            await asyncio.sleep(0.03)

    async def read() -> None:
        while True:
            client.on_navdata(await nav.recv(GUARD_S))

    tasks = [asyncio.create_task(loop()), asyncio.create_task(read())]
    try:
        await sim.wait_for(lambda s: not s["bootstrap"] and not s["command_ack"], GUARD_S)
        assert client.last is not None and client.last.demo is not None
        client.fly = True
        await sim.wait_for(lambda s: s["phase"] == "hovering", GUARD_S)
        client.pcmd = "1,0,-1090519040,0,0"  # front(0.5)
        snap = await sim.wait_for(lambda s: s["phase"] == "flying", GUARD_S)
        assert snap["at_ignored_old_sequence"] == 0
        await asyncio.sleep(0.5)
        assert client.last.demo is not None and client.last.demo.ctrl_state == ControlState.FLYING
        assert not client.last.flag(StateFlag.COM_LOST)
        client.fly = False
        client.pcmd = "0,0,0,0,0"
        await sim.wait_for(lambda s: s["phase"] == "landing", GUARD_S)  # REF 0 without base bits: land
        assert sim.state()["at_malformed"] == 0
    finally:
        for t in tasks:
            t.cancel()
        nav.close()
