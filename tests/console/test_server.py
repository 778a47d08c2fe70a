"""The console's server over real loopback HTTP: pages, state, MJPEG, buttons, token, Origin, limits."""

from __future__ import annotations

import asyncio
import io
import json
import socket

import aiohttp
import cv2
import numpy as np

from gesture_daemon.config import parse_settings
from gesture_daemon.console import Console
from gesture_daemon.console.overlay import BOX_BGR
from gesture_daemon.control import OperatorRequest
from gesture_daemon.logs import configure_logging
from gesture_daemon.telemetry import Telemetry
from tests.console.conftest import BOX, StartConsole, frame, landed_decision, until
from tests.guard import GUARD_S


async def read_parts(resp: aiohttp.ClientResponse, n: int) -> list[bytes]:
    """The first ``n`` JPEGs of an MJPEG response."""
    out: list[bytes] = []
    while len(out) < n:
        line = await resp.content.readline()
        assert line, "stream ended"
        if line.strip() != b"--frame":
            continue
        headers: dict[str, str] = {}
        while (h := (await resp.content.readline()).strip()) != b"":
            k, _, v = h.decode().partition(":")
            headers[k.lower()] = v.strip()
        assert headers["content-type"] == "image/jpeg"
        out.append(await resp.content.readexactly(int(headers["content-length"])))
    return out


async def test_page_script_and_state_on_loopback(start_console: StartConsole) -> None:
    r = await start_console()
    async with aiohttp.ClientSession() as http:
        async with http.get(r.url + "/") as resp:
            assert resp.status == 200 and resp.content_type == "text/html"
            body = await resp.text()
            assert ">Land</button>" in body and ">Hover</button>" in body and "console.js" in body
            assert "frame-ancestors 'none'" in resp.headers["Content-Security-Policy"]
            assert resp.headers["X-Frame-Options"] == "DENY"
        async with http.get(r.url + "/console.js") as resp:
            assert resp.status == 200 and "api/state" in await resp.text()
        async with http.get(r.url + "/api/state") as resp:
            assert (await resp.json())["phase"] == "starting"
        r.telemetry.publish("decision", 1.0, landed_decision())
        await until(lambda: r.console.state.decision is not None)
        async with http.get(r.url + "/api/state") as resp:
            state = await resp.json()
        assert state["phase"] == "landed" and state["ready"] is True
        # Nothing reads files by name: no such path, and no way up the tree.
        for path in ("/static/../../config.yaml", "/config.yaml", "/console.js/../index.html"):
            async with http.get(r.url + path) as resp:
                assert resp.status == 404, path


async def test_buttons_need_a_post_from_the_console_s_own_origin(start_console: StartConsole) -> None:
    r = await start_console()
    async with aiohttp.ClientSession() as http:
        async with http.post(r.url + "/api/land") as resp:
            assert resp.status == 403  # no Origin
        async with http.post(r.url + "/api/land", headers={"Origin": "http://evil.example"}) as resp:
            assert resp.status == 403
        async with http.get(r.url + "/api/land") as resp:
            assert resp.status == 405
        async with http.post(r.url + "/api/takeoff", headers={"Origin": r.origin}) as resp:
            assert resp.status == 404  # nothing that could take off or fly
        assert r.requests == []
        async with http.post(r.url + "/api/land", headers={"Origin": r.origin}) as resp:
            assert resp.status == 202
        async with http.post(r.url + "/api/hover", headers={"Origin": r.origin}) as resp:
            assert resp.status == 202
    assert r.requests == [OperatorRequest("land", "console"), OperatorRequest("hover", "console")]


async def test_loopback_console_refuses_foreign_host_names(start_console: StartConsole) -> None:
    r = await start_console()
    async with aiohttp.ClientSession() as http:
        async with http.get(r.url + "/api/state", headers={"Host": "attacker.example"}) as resp:
            assert resp.status == 403  # DNS rebinding
        async with http.get(r.url + "/api/state", headers={"Host": "localhost:1234"}) as resp:
            assert resp.status == 200


async def test_off_loopback_every_request_needs_the_token(start_console: StartConsole) -> None:
    token = "correct-horse-battery-staple"
    r = await start_console(bind="0.0.0.0:0", token=token)
    assert r.console.token == token
    async with aiohttp.ClientSession() as http:
        for path in ("/", "/api/state", "/video.mjpg", "/console.js"):
            async with http.get(r.url + path) as resp:
                assert resp.status == 401, path
            async with http.get(r.url + path, params={"token": "wrong-wrong-wrong-wrong"}) as resp:
                assert resp.status == 401, path
        async with http.get(r.url + "/", params={"token": token}) as resp:
            assert resp.status == 200
        async with http.get(r.url + "/api/state", headers={"X-Console-Token": token}) as resp:
            assert resp.status == 200
        async with http.post(r.url + "/api/land", headers={"Origin": r.origin}) as resp:
            assert resp.status == 401
        async with http.post(
            r.url + "/api/land", headers={"Origin": "http://evil.example", "X-Console-Token": token}
        ) as resp:
            assert resp.status == 403
        async with http.post(
            r.url + "/api/land", headers={"Origin": r.origin, "X-Console-Token": token}
        ) as resp:
            assert resp.status == 202
    assert r.requests == [OperatorRequest("land", "console")]


def test_off_loopback_without_a_configured_token_one_is_generated_and_logged_once() -> None:
    stream = io.StringIO()
    configure_logging("info", "json", stream=stream)
    settings = parse_settings({"console": {"enabled": True, "bind": "0.0.0.0:0"}})
    a = Console(settings, Telemetry(), lambda _: None)
    b = Console(settings, Telemetry(), lambda _: None)
    assert a.token and b.token and a.token != b.token and len(a.token) >= 24
    logged = [json.loads(line) for line in stream.getvalue().splitlines() if line.startswith("{")]
    tokens = [e["token"] for e in logged if e["event"] == "console_token_generated"]
    assert tokens == [a.token, b.token]
    loopback = Console(parse_settings({"console": {"enabled": True}}), Telemetry(), lambda _: None)
    assert loopback.token is None


async def test_video_is_mjpeg_with_the_detection_drawn(start_console: StartConsole) -> None:
    r = await start_console()
    r.publish_frames()
    async with aiohttp.ClientSession() as http, http.get(r.url + "/video.mjpg") as resp:
        assert resp.status == 200
        assert resp.headers["Content-Type"] == "multipart/x-mixed-replace; boundary=frame"
        parts = await read_parts(resp, 3)
    for jpeg in parts:
        img = cv2.imdecode(np.frombuffer(jpeg, np.uint8), cv2.IMREAD_COLOR)
        assert img.shape == (360, 640, 3)
        x, y, _w, h = BOX
        edge = img[y + h // 2, x].astype(int)  # on the box's left edge
        assert abs(edge - np.array(BOX_BGR)).max() < 60, edge
        far = img[300, 600].astype(int)
        assert abs(far - 128).max() < 20, far
    assert r.console.frames_encoded >= 3


async def test_nothing_is_encoded_while_nobody_watches(start_console: StartConsole) -> None:
    r = await start_console()
    r.publish_frames()
    await until(lambda: r.console.state.frames_decoded >= 20)
    assert r.console.frames_encoded == 0


async def test_client_limit(start_console: StartConsole) -> None:
    r = await start_console(max_clients=1)
    r.publish_frames()
    async with aiohttp.ClientSession() as http:
        first = await http.get(r.url + "/video.mjpg")
        await read_parts(first, 1)
        async with http.get(r.url + "/video.mjpg") as second:
            assert second.status == 503
        first.close()
        await until(lambda: r.console.clients == 0)
        async with http.get(r.url + "/video.mjpg") as third:
            assert third.status == 200
            await read_parts(third, 1)


async def test_a_stalled_client_does_not_hold_up_another(start_console: StartConsole) -> None:
    r = await start_console()
    r.publish_frames(period_s=0.01)
    host, port = r.url.removeprefix("http://").split(":")
    sock = socket.socket()
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
    sock.connect((host, int(port)))
    sock.sendall(f"GET /video.mjpg HTTP/1.1\r\nHost: {host}:{port}\r\n\r\n".encode())
    try:
        await until(lambda: r.console.clients == 1)  # it is in, and never reads
        before = r.console.frames_encoded
        async with aiohttp.ClientSession() as http, http.get(r.url + "/video.mjpg") as resp:
            parts = await read_parts(resp, 40)
        assert len(parts) == 40 and r.console.frames_encoded >= before + 39  # 40 distinct encodings
        assert r.console.clients >= 1  # the stalled one is still connected
        async with aiohttp.ClientSession() as http, http.get(r.url + "/api/state") as resp:
            assert resp.status == 200
    finally:
        sock.close()


async def test_a_console_that_cannot_bind_logs_and_returns() -> None:
    stream = io.StringIO()
    configure_logging("info", "json", stream=stream)
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen(1)
        port = taken.getsockname()[1]
        settings = parse_settings({"console": {"enabled": True, "bind": f"127.0.0.1:{port}"}})
        c = Console(settings, Telemetry(), lambda _: None)
        await asyncio.wait_for(c.run(), GUARD_S)
    assert not c.started.is_set()
    events = [json.loads(line)["event"] for line in stream.getvalue().splitlines() if line.startswith("{")]
    assert "console_failed" in events


async def test_a_bad_frame_is_skipped_and_a_reader_failure_stops_only_the_console() -> None:
    stream = io.StringIO()
    configure_logging("info", "json", stream=stream)
    tel = Telemetry()
    c = Console(parse_settings({"console": {"enabled": True, "bind": "127.0.0.1:0"}}), tel, lambda _: None)
    task = asyncio.create_task(c.run())
    await until(c.started.is_set)
    assert c.url is not None
    async with aiohttp.ClientSession() as http, http.get(c.url + "video.mjpg") as resp:
        await until(lambda: c.clients == 1)
        grey = frame(1)
        tel.publish("frame", 1.0, type(grey)(np.zeros((4, 4), np.uint8), 1, 0, 1.0, True))  # not a picture
        await until(lambda: "console_frame_skipped" in stream.getvalue())
        tel.publish("frame", 1.1, frame(2))
        assert len(await read_parts(resp, 1)) == 1  # still serving
    tel.publish("frame", 2.0, "garbage")  # a payload the reader cannot take
    await asyncio.wait_for(task, GUARD_S)  # run() returns: the daemon's task group is not disturbed
    events = [json.loads(line)["event"] for line in stream.getvalue().splitlines() if line.startswith("{")]
    assert "console_crashed" in events and events[-1] == "console_stopped"
