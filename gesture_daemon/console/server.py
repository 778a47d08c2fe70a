"""The console's web server: the page, the state as JSON, the video as MJPEG, two buttons.

Owns: ``Console`` (an aiohttp application on its own socket), the security rules (loopback by
default; off loopback every request needs the token; the buttons are POSTs that check the token and
the Origin; on loopback the Host must be a loopback name, against DNS rebinding), the client limit,
and the frame fan-out (JPEG encoding in the console's own worker thread, at most ``max_fps``, the
newest frame wins, so a slow client gets fewer frames and never holds anyone up). Must not: read
files at request time but a listed flight's review (the page is read from the package once, at
start), change the config, or
reach into the pilot: it reads ``Telemetry`` and asks for hover/land through ``request``. The
recorded flights are ``console.flights``'s (which reads ``record.dir`` off the loop).

Endpoints: ``GET /`` (the page), ``GET /console.js``, ``GET /console.css``, ``GET /api/state``
(JSON), ``GET /video.mjpg`` (``multipart/x-mixed-replace``), ``POST /api/hover``, ``POST /api/land``,
``GET /api/flights`` (the recorded flights, JSON), ``GET /flights/NAME`` (a flight's review page).
The token goes in the ``X-Console-Token`` header or the ``token`` query parameter.
"""

from __future__ import annotations

import asyncio
import concurrent.futures
import hmac
import ipaddress
import secrets
import socket
import time
from collections.abc import Awaitable, Callable
from importlib import resources
from typing import Any

from aiohttp import web

from gesture_daemon.config import Settings
from gesture_daemon.console.flights import FlightShelf, ReviewFailed
from gesture_daemon.console.overlay import OverlayError, encode_frame
from gesture_daemon.console.state import ConsoleState
from gesture_daemon.control.events import OperatorRequest
from gesture_daemon.logs import get_logger
from gesture_daemon.recorder.recorder import record_root
from gesture_daemon.telemetry import Telemetry

KINDS = ("frame", "classified", "event", "decision", "navdata")
"""What the console reads from the telemetry."""

SUBSCRIPTION_SIZE = 1024
"""Items waiting for the console's reader; beyond this the oldest are dropped (counted)."""

WRITE_TIMEOUT_S = 10.0
"""A video client that takes longer than this to accept one frame is dropped."""

DETECTION_MAX_AGE_S = 3.0
"""A detection is drawn on frames that arrived at most this long after its own frame, in seconds
(the recognizer lags the video by its latency, over a second on a loaded machine)."""

TOKEN_HEADER = "X-Console-Token"

BOUNDARY = "frame"

_STATIC = {
    "/": ("index.html", "text/html"),
    "/console.js": ("console.js", "application/javascript"),
    "/console.css": ("console.css", "text/css"),
}

_SECURITY_HEADERS = {
    "Content-Security-Policy": "default-src 'self'; img-src 'self'; connect-src 'self'; "
    "frame-ancestors 'none'; base-uri 'none'; form-action 'none'",
    "X-Frame-Options": "DENY",
    "X-Content-Type-Options": "nosniff",
    "Referrer-Policy": "no-referrer",
    "Cache-Control": "no-store",
}

_REVIEW_CSP = "default-src 'none'; img-src data:; style-src 'unsafe-inline'; frame-ancestors 'none'"
"""A review page holds its pictures and style inline, and nothing else."""

LOOPBACK_NAMES = ("localhost", "127.0.0.1", "[::1]", "::1")


def split_bind(bind: str) -> tuple[str, int]:
    """``HOST:PORT`` (IPv6 in brackets) as ``(host, port)``."""
    host, _, port = bind.rpartition(":")
    return host.strip("[]"), int(port)


def is_loopback(host: str) -> bool:
    """Whether ``host`` is a loopback address or ``localhost``."""
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def _read_static() -> dict[str, tuple[bytes, str]]:
    folder = resources.files("gesture_daemon.console").joinpath("static")
    return {route: (folder.joinpath(name).read_bytes(), ctype) for route, (name, ctype) in _STATIC.items()}


class Console:
    """The operator console. ``await Console(...).run()`` serves until cancelled.

    ``request`` is called (on the event loop) with the ``OperatorRequest`` a button asked for.
    A console that cannot bind its address logs ``console_failed`` and returns, one whose reader or
    encoder fails logs ``console_crashed`` and stops: either way the flight goes on.
    """

    def __init__(
        self,
        settings: Settings,
        telemetry: Telemetry,
        request: Callable[[OperatorRequest], None],
        *,
        clock: Callable[[], float] = time.monotonic,
        announce: Callable[[str], None] | None = None,
    ) -> None:
        self.settings = settings
        self.config = settings.console
        self.telemetry = telemetry
        self._request = request
        self._clock = clock
        self._announce = announce
        self.log = get_logger("console")
        self.host, self.port = split_bind(self.config.bind)
        self.loopback = is_loopback(self.host)
        self.token: str | None = None
        if not self.loopback:
            self.token = self.config.token or secrets.token_urlsafe(24)
            if not self.config.token:
                # Logged once: the operator needs it to open the page from another machine.
                self.log.warning("console_token_generated", token=self.token, bind=self.config.bind)
        self.state = ConsoleState(settings)
        self.flights = FlightShelf(record_root(settings.record))
        self.started = asyncio.Event()
        self.url: str | None = None
        self.clients = 0
        self.frames_encoded = 0
        self.encode_cpu_s = 0.0
        """CPU time the encoder thread spent drawing and encoding, in seconds."""
        self.requests_refused = 0
        self._static = _read_static()
        self._latest_frame: Any = None
        self._latest_classified: Any = None
        self._frame_arrived = asyncio.Event()
        self._jpeg = b""
        self._seq = 0
        self._new_jpeg = asyncio.Event()
        self._closing = False
        self._executor: concurrent.futures.ThreadPoolExecutor | None = None

    # ------------------------------------------------------------------ running

    async def run(self) -> None:
        """Serve until cancelled (or return at once, logged, if the address cannot be bound)."""
        try:
            sock = self._bind()
        except OSError as err:
            self.log.error("console_failed", bind=self.config.bind, error=str(err))
            return
        self._executor = concurrent.futures.ThreadPoolExecutor(1, thread_name_prefix="console-jpeg")
        runner = web.AppRunner(self._app(), access_log=None, handle_signals=False, shutdown_timeout=1.0)
        try:
            await runner.setup()
            site = web.SockSite(runner, sock)
            await site.start()
            port = sock.getsockname()[1]
            shown = f"[{self.host}]" if ":" in self.host else self.host
            self.url = f"http://{shown}:{port}/"
            self.log.info(
                "console_started", url=self.url, token_required=self.token is not None, bind=self.config.bind
            )
            if self._announce is not None:
                self._announce(self.url if self.token is None else f"{self.url}?token={self.token}")
            self.started.set()
            async with asyncio.TaskGroup() as tg:
                tg.create_task(self._read_task(), name="console_reader")
                tg.create_task(self._encode_task(), name="console_encoder")
        except* Exception as group:
            # A viewer's bug must not end the flight: log it, stop the console, fly on.
            for exc in group.exceptions:
                self.log.error("console_crashed", error=repr(exc))
        finally:
            self._closing = True
            self._wake_clients()
            await runner.cleanup()
            self._executor.shutdown(wait=False, cancel_futures=True)
            self.log.info("console_stopped", frames_encoded=self.frames_encoded)

    def _bind(self) -> socket.socket:
        family = socket.AF_INET6 if ":" in self.host else socket.AF_INET
        sock = socket.socket(family, socket.SOCK_STREAM)
        try:
            sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
            sock.bind((self.host, self.port))
            sock.listen(16)
            sock.setblocking(False)
        except OSError:
            sock.close()
            raise
        return sock

    def _app(self) -> web.Application:
        app = web.Application(middlewares=[self._guard], client_max_size=4096)
        for route in _STATIC:
            app.router.add_get(route, self._static_page)
        app.router.add_get("/api/state", self._state)
        app.router.add_get("/video.mjpg", self._video)
        app.router.add_post("/api/hover", self._hover)
        app.router.add_post("/api/land", self._land)
        app.router.add_get("/api/flights", self._flights)
        app.router.add_get("/flights/{name}", self._review)
        return app

    # ------------------------------------------------------------------ telemetry

    async def _read_task(self) -> None:
        sub = self.telemetry.subscribe(KINDS, SUBSCRIPTION_SIZE)
        try:
            while True:
                item = await sub.get()
                self.state.apply(item)
                self.state.dropped_items = sub.dropped
                if item.kind == "frame":
                    self._latest_frame = item.payload
                    self._frame_arrived.set()
                elif item.kind == "classified":
                    self._latest_classified = item.payload
        finally:
            self.telemetry.unsubscribe(sub)

    def _detection_for(self, frame: Any) -> Any:
        c = self._latest_classified
        if c is None or abs(frame.arrival_s - c.arrival_s) > DETECTION_MAX_AGE_S:
            return None
        return c.detection

    async def _encode_task(self) -> None:
        loop = asyncio.get_running_loop()
        period = 1.0 / self.config.max_fps
        next_s = self._clock()
        while True:
            await self._frame_arrived.wait()
            self._frame_arrived.clear()
            if self.clients == 0:
                continue  # nobody watches: encode nothing
            wait = next_s - self._clock()
            if wait > 0:
                await asyncio.sleep(wait)
            frame = self._latest_frame  # the newest, whatever came while waiting
            started = self._clock()
            try:
                jpeg = await loop.run_in_executor(
                    self._executor, self._encode, frame, self._detection_for(frame)
                )
            except OverlayError as err:
                self.log.warning("console_frame_skipped", frame_number=frame.frame_number, error=str(err))
                continue
            next_s = max(next_s + period, started)
            self.frames_encoded += 1
            self._jpeg = jpeg
            self._seq += 1
            self._wake_clients()

    def _encode(self, frame: Any, detection: Any) -> bytes:
        """In the console's worker thread: overlay and JPEG, with the thread's CPU time counted."""
        t0 = time.thread_time()
        try:
            return encode_frame(frame.image, detection, self.config.jpeg_quality)
        finally:
            self.encode_cpu_s += time.thread_time() - t0

    def _wake_clients(self) -> None:
        ev, self._new_jpeg = self._new_jpeg, asyncio.Event()
        ev.set()

    # ------------------------------------------------------------------ security

    def _token_ok(self, request: web.Request) -> bool:
        if self.token is None:
            return True
        given = request.headers.get(TOKEN_HEADER) or request.query.get("token", "")
        return hmac.compare_digest(given.encode(), self.token.encode())

    def _host_ok(self, request: web.Request) -> bool:
        if not self.loopback:
            return True  # the token guards it
        host = request.headers.get("Host", "")
        name = host.rsplit(":", 1)[0] if not host.endswith("]") else host
        return name in LOOPBACK_NAMES

    @web.middleware
    async def _guard(
        self, request: web.Request, handler: Callable[[web.Request], Awaitable[web.StreamResponse]]
    ) -> web.StreamResponse:
        if not self._host_ok(request):
            return self._refuse(request, 403, "host not allowed")
        if not self._token_ok(request):
            return self._refuse(request, 401, "token missing or wrong")
        if request.method == "POST":
            origin = request.headers.get("Origin")
            if origin != f"{request.scheme}://{request.host}":
                return self._refuse(request, 403, "origin not allowed")
        try:
            resp = await handler(request)
        except web.HTTPException as exc:
            exc.headers.update(_SECURITY_HEADERS)
            raise
        if not resp.prepared:
            for key, value in _SECURITY_HEADERS.items():
                resp.headers.setdefault(key, value)  # a review page brings its own policy
        return resp

    def _refuse(self, request: web.Request, status: int, why: str) -> web.Response:
        self.requests_refused += 1
        self.log.warning(
            "console_request_refused", path=request.path, method=request.method, status=status, reason=why
        )
        return web.Response(status=status, text=why + "\n", headers=_SECURITY_HEADERS)

    # ------------------------------------------------------------------ handlers

    async def _static_page(self, request: web.Request) -> web.Response:
        body, ctype = self._static[request.path]
        return web.Response(body=body, content_type=ctype, charset="utf-8")

    async def _state(self, request: web.Request) -> web.Response:
        snap = self.state.snapshot(self._clock())
        snap["console"] = {
            "clients": self.clients,
            "max_clients": self.config.max_clients,
            "frames_encoded": self.frames_encoded,
        }
        return web.json_response(snap)

    async def _flights(self, request: web.Request) -> web.Response:
        return web.json_response({"flights": await self.flights.flights()})

    async def _review(self, request: web.Request) -> web.StreamResponse:
        name = request.match_info["name"]
        try:
            page = await self.flights.review(name)
        except ReviewFailed as err:
            self.log.warning("console_review_failed", flight=name, error=str(err))
            return web.Response(status=500, text=f"no review of {name}: {err}\n")
        if page is None:
            raise web.HTTPNotFound(text=f"no recorded flight {name}\n")
        self.log.info("console_review_served", flight=name)
        return web.FileResponse(
            page, headers={"Content-Security-Policy": _REVIEW_CSP, "Content-Type": "text/html"}
        )

    async def _hover(self, request: web.Request) -> web.Response:
        return self._operator(request, "hover")

    async def _land(self, request: web.Request) -> web.Response:
        return self._operator(request, "land")

    def _operator(self, request: web.Request, command: str) -> web.Response:
        self.log.info("console_button", command=command, peer=request.remote)
        self._request(OperatorRequest("land" if command == "land" else "hover", source="console"))
        return web.json_response({"requested": command}, status=202)

    async def _video(self, request: web.Request) -> web.StreamResponse:
        if self.clients >= self.config.max_clients:
            raise web.HTTPServiceUnavailable(text="too many console clients\n")
        self.clients += 1
        self.log.info("console_client_connected", peer=request.remote, clients=self.clients)
        resp = web.StreamResponse(
            headers={**_SECURITY_HEADERS, "Content-Type": f"multipart/x-mixed-replace; boundary={BOUNDARY}"}
        )
        try:
            await resp.prepare(request)
            seen = self._seq - 1 if self._jpeg else self._seq  # the newest frame goes out at once
            while not self._closing:
                if self._seq <= seen:
                    await self._new_jpeg.wait()
                    continue
                jpeg, seen = self._jpeg, self._seq
                head = f"--{BOUNDARY}\r\nContent-Type: image/jpeg\r\nContent-Length: {len(jpeg)}\r\n\r\n"
                async with asyncio.timeout(WRITE_TIMEOUT_S):
                    await resp.write(head.encode() + jpeg + b"\r\n")
        except (ConnectionError, TimeoutError):
            if request.transport is not None:
                request.transport.close()  # gone or too slow: free the slot
        finally:
            self.clients -= 1
            self.log.info("console_client_disconnected", peer=request.remote, clients=self.clients)
        return resp
