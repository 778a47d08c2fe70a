"""Run the daemon's native stack under the seccomp filter systemd uses for MemoryDenyWriteExecute=yes.

systemd 252 implements ``MemoryDenyWriteExecute=yes`` as a seccomp filter returning EPERM for
``mmap`` with PROT_WRITE|PROT_EXEC, ``mprotect``/``pkey_mprotect`` adding PROT_EXEC and ``shmat`` with
SHM_EXEC. Without systemd as PID 1 we cannot ``systemd-run -p MemoryDenyWriteExecute=yes``, so this
script installs the same rules itself (a classic BPF program loaded with prctl through ctypes), proves
they bite, then imports and exercises numpy, OpenCV (cascade detection, JPEG), PyAV (libx264 encode and
H.264 decode), pydantic, asyncio, aiohttp (the console's server) and LiteRT (the landmark backend). It prints one ``ok <step>`` line per step and ``ALL OK`` at the end.
Run by ``test_memory_deny_write_execute.py`` in a subprocess (the filter cannot be removed once loaded).
"""

from __future__ import annotations

import ctypes
import errno
import mmap
import os
import platform
import struct
import sys

# (AUDIT_ARCH, mmap, mprotect, pkey_mprotect, shmat) per machine
_ARCHES = {
    "x86_64": (0xC000003E, 9, 10, 329, 30),
    "aarch64": (0xC00000B7, 222, 226, 288, 196),
}
PROT_WRITE, PROT_EXEC, SHM_EXEC = 0x2, 0x4, 0o100000


def _ins(code: int, jt: int, jf: int, k: int) -> bytes:
    return struct.pack("HBBI", code, jt, jf, k)


def install_filter() -> None:
    audit_arch, nr_mmap, nr_mprotect, nr_pkey, nr_shmat = _ARCHES[platform.machine()]
    ld, jeq, jset, and_, ret = 0x20, 0x15, 0x45, 0x54, 0x06
    allow, deny = 0x7FFF0000, 0x00050000 | errno.EPERM
    arg2 = 16 + 2 * 8  # seccomp_data.args[2], low 32 bits (little endian)
    prog = [
        _ins(ld, 0, 0, 4),  # 0: arch
        _ins(jeq, 1, 0, audit_arch),  # 1: native? -> 3
        _ins(ret, 0, 0, allow),  # 2
        _ins(ld, 0, 0, 0),  # 3: syscall number
        _ins(jeq, 4, 0, nr_mmap),  # 4 -> 9
        _ins(jeq, 6, 0, nr_mprotect),  # 5 -> 12
        _ins(jeq, 5, 0, nr_pkey),  # 6 -> 12
        _ins(jeq, 6, 0, nr_shmat),  # 7 -> 14
        _ins(ret, 0, 0, allow),  # 8
        _ins(ld, 0, 0, arg2),  # 9: mmap prot
        _ins(and_, 0, 0, PROT_WRITE | PROT_EXEC),  # 10
        _ins(jeq, 4, 5, PROT_WRITE | PROT_EXEC),  # 11 -> 16 deny / 17 allow
        _ins(ld, 0, 0, arg2),  # 12: mprotect prot
        _ins(jset, 2, 3, PROT_EXEC),  # 13 -> 16 / 17
        _ins(ld, 0, 0, arg2),  # 14: shmat flags
        _ins(jset, 0, 1, SHM_EXEC),  # 15 -> 16 / 17
        _ins(ret, 0, 0, deny),  # 16
        _ins(ret, 0, 0, allow),  # 17
    ]
    code = ctypes.create_string_buffer(b"".join(prog))

    class SockFprog(ctypes.Structure):
        _fields_ = [("len", ctypes.c_ushort), ("filter", ctypes.c_void_p)]

    fprog = SockFprog(len(prog), ctypes.cast(code, ctypes.c_void_p))
    libc = ctypes.CDLL(None, use_errno=True)
    if libc.prctl(38, 1, 0, 0, 0) != 0:  # PR_SET_NO_NEW_PRIVS
        raise OSError(ctypes.get_errno(), "PR_SET_NO_NEW_PRIVS")
    if libc.prctl(22, 2, ctypes.byref(fprog), 0, 0) != 0:  # PR_SET_SECCOMP, SECCOMP_MODE_FILTER
        raise OSError(ctypes.get_errno(), "PR_SET_SECCOMP")


def prove_filter_bites() -> None:
    try:
        mmap.mmap(-1, 4096, prot=mmap.PROT_READ | mmap.PROT_WRITE | mmap.PROT_EXEC)
    except PermissionError:
        pass
    else:
        raise SystemExit("W+X mmap was allowed: the filter is not active")
    libc = ctypes.CDLL(None, use_errno=True)
    libc.mmap.restype = ctypes.c_void_p
    libc.mmap.argtypes = [
        ctypes.c_void_p,
        ctypes.c_size_t,
        ctypes.c_int,
        ctypes.c_int,
        ctypes.c_int,
        ctypes.c_long,
    ]
    libc.mprotect.argtypes = [ctypes.c_void_p, ctypes.c_size_t, ctypes.c_int]
    page = libc.mmap(None, 4096, 0x1 | 0x2, 0x02 | 0x20, -1, 0)  # RW, MAP_PRIVATE|MAP_ANONYMOUS
    if libc.mprotect(page, 4096, 0x1 | PROT_EXEC) == 0 or ctypes.get_errno() != errno.EPERM:
        raise SystemExit("mprotect(PROT_EXEC) was allowed: the filter is not active")
    print("ok filter_active", flush=True)


def exercise_stack() -> None:
    import asyncio
    import io
    from concurrent.futures import ThreadPoolExecutor

    import av
    import cv2
    import numpy as np
    import pydantic
    import structlog
    import yaml

    from gesture_daemon import config, logs, sdnotify

    assert pydantic and structlog and yaml and config and logs and sdnotify
    print("ok imports", flush=True)

    rng = np.random.default_rng(1)
    a = rng.random((300, 300))
    assert np.isfinite((a @ a).sum()) and np.linalg.svd(a[:40, :40])[1][0] > 0
    print("ok numpy", flush=True)

    img = (rng.random((368, 640, 3)) * 255).astype(np.uint8)
    cv2.rectangle(img, (200, 100), (300, 220), (255, 255, 255), -1)
    gray = cv2.equalizeHist(cv2.cvtColor(img, cv2.COLOR_BGR2GRAY))
    xml = os.path.join(cv2.data.haarcascades, "haarcascade_frontalface_default.xml")  # type: ignore[attr-defined]

    def detect(scale: float) -> int:
        cascade = cv2.CascadeClassifier(xml)
        assert not cascade.empty()
        return len(cascade.detectMultiScale(gray, scaleFactor=scale, minNeighbors=3))

    with ThreadPoolExecutor(2) as pool:
        list(pool.map(detect, [1.1, 1.2]))
    ok, jpeg = cv2.imencode(".jpg", img, [cv2.IMWRITE_JPEG_QUALITY, 90])
    back = cv2.imdecode(jpeg, cv2.IMREAD_COLOR)
    assert ok and back is not None and back.shape == img.shape
    print("ok opencv", flush=True)

    buf = io.BytesIO()
    out = av.open(buf, "w", format="h264")
    stream = out.add_stream("libx264", rate=30)
    stream.width, stream.height, stream.pix_fmt = 640, 368, "yuv420p"
    stream.options = {"preset": "ultrafast", "tune": "zerolatency"}
    for i in range(20):
        frame = av.VideoFrame.from_ndarray(np.roll(img, i * 8, axis=1), format="bgr24")
        for packet in stream.encode(frame):
            out.mux(packet)
    for packet in stream.encode():
        out.mux(packet)
    out.close()
    print("ok x264_encode", flush=True)
    decoder = av.CodecContext.create("h264", "r")
    decoded = [f.to_ndarray(format="bgr24") for p in decoder.parse(buf.getvalue()) for f in decoder.decode(p)]
    decoded += [f.to_ndarray(format="bgr24") for f in decoder.decode(None)]
    assert len(decoded) >= 15 and decoded[0].shape == (368, 640, 3), len(decoded)
    print(f"ok h264_decode {len(decoded)}", flush=True)

    async def loopback() -> bytes:
        loop = asyncio.get_running_loop()
        got: asyncio.Future[bytes] = loop.create_future()

        class Proto(asyncio.DatagramProtocol):
            def datagram_received(self, data: bytes, addr: object) -> None:
                got.set_result(data)

        transport, _ = await loop.create_datagram_endpoint(Proto, local_addr=("127.0.0.1", 0))
        transport.sendto(b"AT*REF=1,290717696\r", transport.get_extra_info("sockname"))
        data = await asyncio.wait_for(
            got, 120
        )  # a failure guard only (tests/guard.py: this probe runs alone)
        transport.close()
        return data

    assert asyncio.run(loopback()).startswith(b"AT*REF")
    print("ok asyncio", flush=True)

    async def console_http() -> bytes:  # the operator console's server (aiohttp, its C HTTP parser)
        import aiohttp
        from aiohttp import web

        async def page(request: web.Request) -> web.Response:
            return web.Response(body=jpeg.tobytes(), content_type="image/jpeg")

        app = web.Application()
        app.router.add_get("/", page)
        runner = web.AppRunner(app, access_log=None)
        await runner.setup()
        site = web.TCPSite(runner, "127.0.0.1", 0)
        await site.start()
        port = runner.addresses[0][1]
        try:
            async with aiohttp.ClientSession() as http, http.get(f"http://127.0.0.1:{port}/") as resp:
                return await resp.read()
        finally:
            await runner.cleanup()

    assert asyncio.run(console_http()) == jpeg.tobytes()
    print("ok aiohttp", flush=True)

    # the landmark backend: LiteRT with XNNPACK running both hand models on a frame
    from gesture_daemon.config import VisionConfig
    from gesture_daemon.vision.landmarks.recognizer import LandmarkRecognizer

    rec = LandmarkRecognizer(VisionConfig(backend="landmarks"))
    rec.recognize_full(np.full((360, 640, 3), 128, np.uint8))
    rgb = np.zeros((360, 640, 3), np.uint8)
    from gesture_daemon.vision.landmarks.region import Region

    hand = rec.hands.run(rgb, Region(320.0, 180.0, 200.0))
    assert rec.palms.calls >= 1 and 0.0 <= hand.presence <= 1.0
    print("ok litert", flush=True)


if __name__ == "__main__":
    install_filter()
    prove_filter_bites()
    exercise_stack()
    print("ALL OK", flush=True)
    sys.exit(0)
