"""``gesture-daemon inspect navdata FILE`` and ``inspect video FILE [--frames DIR]``: look at captures.

Owns: reading raw captures from disk (navdata payloads back to back; a raw TCP video stream),
rendering navdata packets as JSON (``navdata_json``, also used by ``ctl status``; decoded float32
values at their own shortest decimal, never rounded), and the video
summary (PaVE framing plus H.264 decoding, optional PNG export). Must not: talk to a drone, or
parse/decode bytes itself (``ardrone/`` and ``link/h264`` do). Logs go to stderr, JSON to stdout.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import math
import struct
import sys
from collections.abc import Iterator
from decimal import Decimal
from pathlib import Path
from typing import Any

import structlog

from gesture_daemon.ardrone.errors import NavdataError
from gesture_daemon.ardrone.navdata import CONTROL_STATE_NAMES, Navdata, Tag, iter_navdata_stream
from gesture_daemon.ardrone.pave import FrameType, PaveParser
from gesture_daemon.errors import UserInputError
from gesture_daemon.logs import configure_logging

_READ_CHUNK = 1 << 20


class _LazyStderr:
    """Writes to whatever ``sys.stderr`` is at the time (pytest's capture swaps it)."""

    def write(self, text: str) -> int:
        return sys.stderr.write(text)

    def flush(self) -> None:
        sys.stderr.flush()

    def isatty(self) -> bool:
        return False

    def fileno(self) -> int:
        return sys.stderr.fileno()


@contextlib.contextmanager
def logs_to_stderr(level: str = "warning") -> Iterator[None]:
    """Send structured logs to stderr (stdout carries the command's JSON) and restore on exit."""
    saved = structlog.get_config()
    configure_logging(level, "json", stream=_LazyStderr())  # type: ignore[arg-type]
    try:
        yield
    finally:
        structlog.configure(**saved)


def f32_shortest(x: float) -> str:
    """The shortest decimal text that reads back as the same float32 (what is on the wire, no more)."""
    packed = struct.pack("<f", x)
    for digits in range(1, 10):  # 9 significant digits always round-trip a float32
        text = f"{x:.{digits}g}"
        if struct.pack("<f", float(text)) == packed:
            return text
    return repr(x)


def _f32(x: float, scale_exp: int = 0) -> float | None:
    """A decoded float32, unrounded, optionally scaled by ``10**scale_exp`` exactly (mdeg to deg).

    The JSON number is the float whose shortest repr is the float32's shortest decimal (shifted), so
    ``0.0585...`` mm/s prints as the float32 says, not as ``0.1``. Non-finite values print as null.
    """
    if not math.isfinite(x):
        return None
    return float(Decimal(f32_shortest(x)).scaleb(scale_exp))


def _scaled_int(value: int, scale_exp: int) -> float:
    """An integer field scaled exactly by ``10**scale_exp`` (mm to m)."""
    return float(Decimal(value).scaleb(scale_exp))


def _tag_name(tag: int) -> str:
    if tag == Tag.CHECKSUM:
        return "checksum"
    try:
        return Tag(tag).name.lower()
    except ValueError:
        return f"unknown_{tag}"


def navdata_json(nav: Navdata) -> dict[str, Any]:
    """One navdata packet as a JSON-ready dict (state bits by SDK snake_case names, units in keys)."""
    out: dict[str, Any] = {
        "sequence": nav.sequence,
        "magic": f"0x{nav.magic:08x}",
        "vision_flag": nav.vision_flag,
        "checksum_ok": nav.checksum_ok,
        "state_raw": f"0x{nav.state:08x}",
        "state": nav.state_dict(),
        "options": [{"tag": o.tag, "name": _tag_name(o.tag), "size": o.size} for o in nav.options]
        + [{"tag": int(Tag.CHECKSUM), "name": "checksum", "size": 8}],
    }
    if nav.demo is not None:
        d = nav.demo
        out["demo"] = {
            "ctrl_state": CONTROL_STATE_NAMES.get(d.ctrl_state, f"UNKNOWN_{d.ctrl_state}"),
            "ctrl_minor": d.ctrl_minor,
            "ctrl_minor_name": d.minor_state_name,
            "battery_percent": d.battery_pct,
            "theta_deg": _f32(d.theta_mdeg, -3),
            "phi_deg": _f32(d.phi_mdeg, -3),
            "psi_deg": _f32(d.psi_mdeg, -3),
            "altitude_m": _scaled_int(d.altitude_mm, -3),
            "vx_mm_s": _f32(d.vx_mm_s),
            "vy_mm_s": _f32(d.vy_mm_s),
            "vz_mm_s": _f32(d.vz_mm_s),
        }
    if nav.time_s is not None:
        # whole seconds plus microseconds on the wire: six decimals are exact, nothing is rounded away
        out["time_s"] = round(nav.time_s, 6) if math.isfinite(nav.time_s) else None
    if nav.altitude is not None:
        out["altitude_raw_mm"] = nav.altitude.altitude_raw
    if nav.wifi is not None:
        out["wifi_link_quality"] = nav.wifi.link_quality
    return out


def _read(path: str) -> bytes:
    p = Path(path)
    try:
        data = p.read_bytes()
    except FileNotFoundError:
        raise UserInputError(f"{path}: no such file") from None
    except IsADirectoryError:
        raise UserInputError(f"{path}: is a directory, expected a capture file") from None
    except OSError as err:
        raise UserInputError(f"{path}: cannot read ({err.strerror})") from None
    if not data:
        raise UserInputError(f"{path}: the file is empty")
    return data


def _open_chunks(path: str) -> Iterator[bytes]:
    p = Path(path)
    try:
        f = p.open("rb")
    except FileNotFoundError:
        raise UserInputError(f"{path}: no such file") from None
    except IsADirectoryError:
        raise UserInputError(f"{path}: is a directory, expected a capture file") from None
    except OSError as err:
        raise UserInputError(f"{path}: cannot read ({err.strerror})") from None
    with f:
        first = True
        while True:
            chunk = f.read(_READ_CHUNK)
            if not chunk:
                if first:
                    raise UserInputError(f"{path}: the file is empty")
                return
            first = False
            yield chunk


def register(sub: Any) -> None:
    p = sub.add_parser("inspect", help="decode navdata or video captures to JSON")
    what = p.add_subparsers(dest="what", metavar="KIND", parser_class=type(p))
    what.required = True
    nav = what.add_parser("navdata", help="one JSON object per navdata packet in FILE")
    nav.add_argument("file", help="raw navdata payloads back to back")
    nav.set_defaults(func=run_navdata)
    vid = what.add_parser("video", help="a JSON summary of a raw TCP video capture")
    vid.add_argument("file", help="raw bytes of the drone's TCP 5555 stream")
    vid.add_argument("--frames", metavar="DIR", help="write decoded frames as PNG files into DIR")
    vid.set_defaults(func=run_video)


def run_navdata(args: argparse.Namespace) -> int:
    data = _read(args.file)
    packets = 0
    errors: list[str] = []
    with logs_to_stderr():
        for item in iter_navdata_stream(data):
            if isinstance(item, NavdataError):
                errors.append(str(item))
                continue
            packets += 1
            print(json.dumps(navdata_json(item), allow_nan=False))
    if packets == 0:
        raise UserInputError(f"{args.file}: no navdata packets found ({errors[0] if errors else 'no data'})")
    for message in errors:
        print(f"gesture-daemon inspect: {args.file}: skipped: {message}", file=sys.stderr)
    return 0


def run_video(args: argparse.Namespace) -> int:
    import cv2

    from gesture_daemon.link.h264 import H264Decoder

    frames_dir: Path | None = None
    if args.frames:
        frames_dir = Path(args.frames)
        try:
            frames_dir.mkdir(parents=True, exist_ok=True)
        except OSError as err:
            raise UserInputError(f"{args.frames}: cannot create the frames folder ({err.strerror})") from None
    parser = PaveParser(max_buffer=8 * 1024 * 1024)
    decoder = H264Decoder()
    pave_frames = idr = 0
    header_sizes: set[int] = set()
    frame_types: dict[str, int] = {}
    display: tuple[int, int] | None = None
    decoded_size: tuple[int, int] | None = None
    written = 0
    with logs_to_stderr():
        for chunk in _open_chunks(args.file):
            for frame in parser.feed(chunk):
                h = frame.header
                pave_frames += 1
                header_sizes.add(h.header_size)
                kind = h.kind.name.lower()
                frame_types[kind] = frame_types.get(kind, 0) + 1
                if h.frame_type == FrameType.IDR:
                    idr += 1
                if display is None:
                    display = (h.display_width, h.display_height)
                for pic in decoder.decode(frame, 0.0):
                    decoded_size = (pic.image.shape[1], pic.image.shape[0])
                    if frames_dir is not None:
                        target = frames_dir / f"frame_{pic.frame_number:06d}.png"
                        if not cv2.imwrite(str(target), pic.image):
                            raise UserInputError(f"{target}: cannot write the PNG")
                        written += 1
    if pave_frames == 0:
        raise UserInputError(f"{args.file}: no PaVE frames found (is this a raw TCP 5555 capture?)")
    width, height = decoded_size or display or (0, 0)
    summary = {
        "pave_frames": pave_frames,
        "decoded_frames": decoder.decoded,
        "idr_frames": idr,
        "width": width,
        "height": height,
        "header_sizes": sorted(header_sizes),
        "frame_types": frame_types,
        "decode_errors": decoder.errors,
        "skipped_frames": decoder.skipped,
        "resyncs": parser.resyncs,
        "garbage_bytes": parser.garbage_bytes,
        "trailing_bytes": parser.buffered,
    }
    if frames_dir is not None:
        summary["frames_written"] = written
        summary["frames_dir"] = str(frames_dir)
    print(json.dumps(summary))
    return 0
