"""node-ar-drone 0.3.3, an AR.Drone 2.0 client this project did not write, flies the simulator.

Owns: installing the pinned client (``npm ci`` in ``interop/node`` when ``node_modules`` lacks it),
running ``interop/node/fly.js`` against an in-process ``Simulator`` on free loopback ports, and
checking the flight from both ends: the client's JSON summary (navdata it decoded, its state
events, the raw video it recorded) and the simulator's own state log. Must not: speak the protocol
for the client (every byte comes from node-ar-drone). Without Node.js and npm it is skipped outside
CI (with the Debian packages to install) and fails under ``CI=true``.

What node-ar-drone does differently from the SDK and the simulator has to accept: AT sequence from
0, ``AT*REF`` without the base bits (0 = land, 512 = take off), a 1-byte navdata trigger, the CONFIG
alone in its own datagram, never COMWDG.
"""

from __future__ import annotations

import asyncio
import contextlib
import json
import math
import subprocess
from pathlib import Path
from typing import Any

import pytest

from gesture_daemon.ardrone.pave import FrameType, PaveParser
from gesture_daemon.config import Settings
from gesture_daemon.link.h264 import H264Decoder
from gesture_daemon.sim.simulator import SimPorts, Simulator
from tests.system_programs import require

INTEROP_DIR = Path(__file__).resolve().parents[2] / "interop" / "node"
AR_DRONE_VERSION = "0.3.3"
NPM_CI_TIMEOUT_S = 180.0
FLIGHT_TIMEOUT_S = 50.0  # fly.js gives up at 40 s and says why
SAMPLE_PERIOD_S = 0.02

PHASES = ["takeoff", "hovering", "flying", "hovering", "landing", "landed"]
NODE_STATES = [
    "CTRL_LANDED",
    "CTRL_TRANS_TAKEOFF",
    "CTRL_HOVERING",
    "CTRL_FLYING",
    "CTRL_HOVERING",
    "CTRL_TRANS_LANDING",
    "CTRL_LANDED",
]


def _installed_version() -> str | None:
    pkg = INTEROP_DIR / "node_modules" / "ar-drone" / "package.json"
    try:
        return str(json.loads(pkg.read_text(encoding="utf-8"))["version"])
    except (OSError, ValueError, KeyError):
        return None


def _node() -> str:
    """The node binary, with node-ar-drone installed from package-lock.json if it is not yet."""
    node = require("node", "nodejs npm", "the node-ar-drone interop test")
    npm = require("npm", "nodejs npm", "the node-ar-drone interop test")
    if _installed_version() != AR_DRONE_VERSION:
        try:
            done = subprocess.run(
                [npm, "ci", "--no-audit", "--no-fund"],
                cwd=INTEROP_DIR,
                capture_output=True,
                text=True,
                timeout=NPM_CI_TIMEOUT_S,
                check=False,
            )
        except subprocess.TimeoutExpired:
            pytest.fail(
                f"`npm ci` in {INTEROP_DIR} took over {NPM_CI_TIMEOUT_S} s (is the registry reachable?)"
            )
        if done.returncode != 0:
            pytest.fail(f"`npm ci` in {INTEROP_DIR} failed ({done.returncode}):\n{done.stderr[-2000:]}")
        if _installed_version() != AR_DRONE_VERSION:
            pytest.fail(f"`npm ci` did not install ar-drone {AR_DRONE_VERSION} (got {_installed_version()})")
    return node


def _is_subsequence(wanted: list[str], seen: list[str]) -> bool:
    it = iter(seen)
    return all(any(x == w for x in it) for w in wanted)


async def _fly(sim: Simulator, node: str, video_path: Path) -> tuple[int, str, str]:
    p = sim.ports
    proc = await asyncio.create_subprocess_exec(
        node,
        "fly.js",
        "--host",
        "127.0.0.1",
        "--at",
        str(p.at),
        "--navdata",
        str(p.navdata),
        "--video",
        str(p.video),
        "--out",
        str(video_path),
        cwd=INTEROP_DIR,
        stdout=asyncio.subprocess.PIPE,
        stderr=asyncio.subprocess.PIPE,
    )
    try:
        out, err = await asyncio.wait_for(proc.communicate(), FLIGHT_TIMEOUT_S)
    except TimeoutError:
        proc.kill()
        out, err = await proc.communicate()
    assert proc.returncode is not None
    return proc.returncode, out.decode(errors="replace"), err.decode(errors="replace")


async def test_node_ar_drone_takes_off_reads_navdata_and_video_and_lands(tmp_path: Path) -> None:
    node = _node()
    video_path = tmp_path / "node-video.pave"
    sim = Simulator(Settings(), None, SimPorts.free())
    await sim.start()
    samples: list[dict[str, Any]] = []

    async def sample() -> None:
        while True:
            samples.append(sim.state())
            await asyncio.sleep(SAMPLE_PERIOD_S)

    sampler = asyncio.create_task(sample())
    try:
        rc, out, err = await _fly(sim, node, video_path)
        final = sim.state()
    finally:
        sampler.cancel()
        with contextlib.suppress(asyncio.CancelledError):
            await sampler
        await sim.stop()

    # The client: it flew the whole flight and says what it saw.
    lines = out.strip().splitlines()
    summary: dict[str, Any] = json.loads(lines[-1]) if lines else {}
    assert rc == 0, (
        f"fly.js exited {rc}: {summary.get('error')}\nstdout: {out[-2000:]}\nstderr: {err[-2000:]}"
    )
    assert summary["error"] is None
    assert summary["config_ack"] == "ok"
    assert summary["navdata_demo_packets"] > 10
    assert summary["navdata_packets"] <= final["navdata_sent"]
    assert summary["control_states"] == NODE_STATES
    assert summary["events"] == PHASES
    assert 0.5 < summary["max_altitude_m"] < 2.0
    assert summary["at_sample"][0].startswith("AT*CTRL=0,5,0\r")  # node's sequence starts at 0

    # The simulator: its log shows the flight, and it accepted node's way of talking.
    events = sim.events
    phases = [e["new"] for e in events if e["event"] == "sim_phase_changed"]
    assert phases == PHASES, phases
    commands = [e for e in events if e["event"] == "sim_command"]
    assert (commands[0]["name"], commands[0]["seq"]) == ("CTRL", 0)
    refs = [e for e in commands if e["name"] == "REF"]
    assert [e["args"] for e in refs] == [["0"], ["512"], ["0"]]
    assert refs[1]["takeoff"] and not refs[2]["takeoff"]
    forward = [e for e in commands if e["name"] == "PCMD" and e["progressive"]]
    assert len(forward) == 1 and math.isclose(forward[0]["pitch"], -0.3, abs_tol=1e-6)
    assert forward[0]["roll"] == forward[0]["gaz"] == forward[0]["yaw"] == 0.0
    triggers = [e for e in events if e["event"] == "sim_navdata_client"]
    assert triggers and triggers[0]["trigger"] == "01"
    assert final["at_malformed"] == 0
    assert final["at_ignored_old_sequence"] == 0
    assert final["phase"] == "landed"

    # Forward motion: nose down towards the operator, so the distance to them shrank while flying.
    flying = [s for s in samples if s["phase"] == "flying"]
    assert len(flying) >= 10
    airborne = [s for s in samples if s["phase"] in ("takeoff", "hovering", "flying", "landing")]
    assert _is_subsequence(["hovering", "flying", "hovering"], [s["phase"] for s in airborne])
    start_m = airborne[0]["operator_distance_m"]
    assert flying[-1]["operator_distance_m"] < flying[0]["operator_distance_m"] - 0.1
    assert final["operator_distance_m"] < start_m - 0.2

    # The video node-ar-drone received: raw PaVE, parsed by us and by node alike, decodes to 640x360.
    data = video_path.read_bytes()
    assert len(data) == summary["video_bytes"] > 0
    parser = PaveParser()
    frames = parser.feed(data)
    assert parser.resyncs == 0 and parser.garbage_bytes == 0
    assert len(frames) == summary["video_frames"]
    assert summary["video_sizes"] == ["640x360"] and summary["video_parse_errors"] == 0
    assert sum(f.header.frame_type == FrameType.IDR for f in frames) == summary["video_idr_frames"] >= 1
    decoder = H264Decoder()
    pictures = [pic for i, f in enumerate(frames) for pic in decoder.decode(f, float(i))]
    assert len(pictures) >= 10
    assert decoder.errors == 0
    assert {pic.image.shape for pic in pictures} == {(360, 640, 3)}
    assert max(float(pic.image.std()) for pic in pictures) > 5.0  # a picture, not a blank

    d0, d1 = flying[0]["operator_distance_m"], flying[-1]["operator_distance_m"]
    print(
        f"operator distance (m): before takeoff {start_m:.3f}, flying {d0:.3f} -> {d1:.3f}, "
        f"landed {final['operator_distance_m']:.3f}"
    )
    print("node-ar-drone summary:", json.dumps({k: v for k, v in summary.items() if k != "at_sample"}))
    for dg in summary["at_sample"]:
        print("node-ar-drone AT datagram:", dg.replace("\r", "<CR>"))
