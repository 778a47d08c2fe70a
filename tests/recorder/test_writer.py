"""The flight writer and its retention, on real files: ENOSPC (``/dev/full``), the cap, rotation.

The writer is driven with real PaVE frames from the simulator's own H.264 encoder and real navdata
packets from the simulator's navdata encoder.
"""

from __future__ import annotations

import json
from pathlib import Path

import av
import numpy as np
import pytest

from gesture_daemon.ardrone.pave import FrameType, PaveFrame, decode_header, encode_pave
from gesture_daemon.errors import UserInputError
from gesture_daemon.recorder import layout
from gesture_daemon.recorder.layout import read_flight
from gesture_daemon.recorder.recorder import scrub
from gesture_daemon.recorder.retention import prune
from gesture_daemon.recorder.writer import EventItem, FlightWriter, NavdataItem, VideoItem, WriterThread
from gesture_daemon.sim.video_encoder import H264Encoder, mode_for_codec


def _pave_frames(n: int) -> list[PaveFrame]:
    mode = mode_for_codec(129)
    encoder = H264Encoder(mode, fps=30, gop=15)
    out = []
    try:
        for i in range(n):
            image = np.full((360, 640, 3), (7 * i) % 255, dtype=np.uint8)
            e = encoder.encode(image, force_idr=i % 15 == 0)
            packet = encode_pave(
                e.payload,
                frame_number=i,
                timestamp_ms=33 * i,
                frame_type=FrameType.IDR if e.keyframe else FrameType.P,
                display_width=640,
                display_height=360,
                encoded_width=640,
                encoded_height=368,
                header1_size=e.sps_size,
                header2_size=e.pps_size,
            )
            header = decode_header(packet)
            out.append(
                PaveFrame(header, packet[header.header_size : header.header_size + header.payload_size])
            )
    finally:
        encoder.close()
    return out


def _finish(thread: WriterThread) -> None:
    thread.close({"reason": "test"})
    assert thread.done.wait(30.0)


def test_writer_round_trip_starts_at_an_idr(tmp_path: Path) -> None:
    frames = _pave_frames(40)
    thread = WriterThread(lambda: FlightWriter(tmp_path / "f", 10 * 2**20, 100.0), maxsize=1000)
    for i, frame in enumerate(frames[3:]):  # joined mid-GOP: P-frames first, then the IDR at 15
        assert thread.offer(VideoItem(frame, 100.0 + i / 30))
    thread.offer(NavdataItem(b"\x88\x77\x66\x55navdata", 100.5))
    thread.offer(EventItem({"t_s": 100.6, "kind": "event", "event": "command_accepted", "command": "land"}))
    _finish(thread)
    rec = read_flight(tmp_path / "f")
    assert rec.summary["video_frames_skipped_before_idr"] == 12
    assert len(rec.frames) == 40 - 15 and rec.frames[0].keyframe
    with av.open(str(rec.video)) as c:
        assert sum(1 for _ in c.decode(video=0)) == 25
    assert rec.navdata == [(100.5, b"\x88\x77\x66\x55navdata")]
    assert rec.accepted_commands() == ["land"]
    assert rec.summary["stopped_early"] is None and rec.summary["reason"] == "test"


def test_enospc_stops_the_recording_with_a_reason(tmp_path: Path) -> None:
    writer = FlightWriter(tmp_path / "f", 10 * 2**20, 0.0)
    writer._events.close()
    writer._events = Path("/dev/full").open("w", encoding="utf-8", buffering=1)  # noqa: SIM115 - a real ENOSPC; the writer closes it
    thread = WriterThread(lambda: writer, maxsize=100)
    thread.offer(EventItem({"t_s": 1.0, "kind": "event", "event": "x"}))
    assert thread.done.wait(0.0) is False
    thread.close()
    assert thread.done.wait(30.0)
    assert thread.stopped is not None and "No space left" in thread.stopped
    assert not thread.offer(EventItem({"t_s": 2.0, "kind": "event", "event": "y"}))
    summary = json.loads((tmp_path / "f" / layout.SUMMARY).read_text())
    assert "No space left" in summary["stopped_early"]


def test_the_budget_stops_the_recording(tmp_path: Path) -> None:
    thread = WriterThread(lambda: FlightWriter(tmp_path / "f", 1000, 0.0), maxsize=100)
    for i in range(50):
        thread.offer(NavdataItem(bytes(100), float(i)))
    _finish(thread)
    assert thread.stopped is not None and thread.stopped.startswith("cap")
    assert len(list(layout.iter_navdata(tmp_path / "f" / layout.NAVDATA))) < 10


def test_a_full_queue_drops_and_counts_instead_of_blocking(tmp_path: Path) -> None:
    writer = FlightWriter(tmp_path / "f", 10 * 2**20, 0.0)
    thread = WriterThread(lambda: writer, maxsize=16)
    results = [thread.offer(NavdataItem(bytes(200), float(i))) for i in range(5000)]
    _finish(thread)
    kept = len(list(layout.iter_navdata(tmp_path / "f" / layout.NAVDATA)))
    assert kept == results.count(True)
    assert thread.dropped == results.count(False)


def test_a_folder_that_cannot_be_made_stops_the_recording(tmp_path: Path) -> None:
    (tmp_path / "taken").write_text("a file where the flight folder should go")
    thread = WriterThread(lambda: FlightWriter(tmp_path / "taken", 2**20, 0.0), maxsize=10)
    thread.offer(EventItem({"t_s": 0.0, "kind": "event", "event": "x"}))
    _finish(thread)
    assert thread.stopped is not None and thread.stopped.startswith("cannot open")
    assert thread.writer is None


def _fake_flight(root: Path, name: str, size: int) -> Path:
    folder = root / name
    folder.mkdir(parents=True)
    (folder / layout.SUMMARY).write_text("{}")
    (folder / layout.VIDEO).write_bytes(bytes(size))
    return folder


def test_prune_deletes_the_oldest_flights_and_nothing_else(tmp_path: Path) -> None:
    for i in range(5):
        _fake_flight(tmp_path, f"20260101T00000{i}Z", 100_000)
    other = tmp_path / "notes"
    other.mkdir()
    (other / "keep.txt").write_text("not a flight")
    pruned = prune(tmp_path, keep_flights=3, max_total_bytes=10_000_000)
    assert pruned.deleted == ["20260101T000000Z", "20260101T000001Z", "20260101T000002Z"]
    assert (other / "keep.txt").exists()
    pruned = prune(tmp_path, keep_flights=20, max_total_bytes=200_000)  # 75 % of 200 kB: one 100 kB flight
    assert pruned.deleted == ["20260101T000003Z"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["20260101T000004Z", "notes"]


def test_secrets_are_not_recorded_with_the_settings() -> None:
    data = {
        "console": {"token": "abc", "bind": "0.0.0.0:8080"},
        "list": [{"password": "x"}],
        "drone": {"host": "h"},
    }
    assert scrub(data) == {"console": {"bind": "0.0.0.0:8080"}, "list": [{}], "drone": {"host": "h"}}
    # what is left still loads as settings (a replay reads them back)
    from gesture_daemon.config import Settings, parse_settings

    recorded = scrub(Settings(console={"token": "s3cret-token-0123456789"}).model_dump(mode="json"))
    assert "token" not in recorded["console"]
    assert parse_settings(recorded).console.token == ""


def test_reading_something_that_is_not_a_flight_names_it(tmp_path: Path) -> None:
    with pytest.raises(UserInputError, match="not a recorded flight"):
        read_flight(tmp_path)
