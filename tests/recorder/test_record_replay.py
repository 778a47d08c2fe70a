"""Record a simulator flight, then replay it: the recorder's folder and the replay's commands.

The daemon flies the simulator (the real recognizer on its video) with ``record.dir`` set; the
test reads the flight folder back with PyAV and the project's navdata decoder, then replays it
through the recognizer and the pilot (in-process and through the CLI) and compares the commands,
and finally re-flies the recording: its ``video.mp4`` becomes the simulated drone's camera.
"""

from __future__ import annotations

import functools
import json
import subprocess
import sys
from pathlib import Path

import av

from gesture_daemon.ardrone.navdata import decode_navdata
from gesture_daemon.recorder.layout import read_flight
from gesture_daemon.recorder.replay import replay_flight
from gesture_daemon.sim.camera_source import SharedCamera
from gesture_daemon.vision.backends import make_recognizer
from tests.e2e.harness import ROOT, fly, settings_for

VISION = {"backend": "cascades", "min_size_px": 56}
"""The operator stands 1 m away (hand boxes of 70-85 px), so the search starts at 56 px: the smallest
scales, most of a sweep's cost, are skipped and a loaded machine's classifiers keep up. Record and
replay use the same settings (the replay takes them from ``flight.json``)."""

DRONE = {"video_fps": 15}
"""The daemon asks for 15 frames/s: the cascades take several times longer per frame than the
landmarks, and in lockstep the test waits for every frame (twice: the flight and its re-flight)."""

SCENARIO = {
    "start_on": "connect",  # the clock starts with the daemon's first datagram
    "operator_distance_m": 1.0,
    "end": 22,
    "steps": [
        {"at": 0, "gesture": "none"},
        {"at": 5, "gesture": "palm", "hold": 2.5},  # take off (and hover)
        {"at": 14, "gesture": "fist", "hold": 2.0},  # land
    ],
}


async def test_record_a_flight_then_replay_gives_the_same_commands(tmp_path: Path) -> None:
    flights = tmp_path / "flights"
    settings = settings_for(tmp_path, record={"dir": str(flights)}, vision=VISION, drone=DRONE)
    flight = await fly(tmp_path, SCENARIO, settings=settings)
    assert flight.exit_code == 0
    live = flight.accepted()
    assert not flight.events("record_stopped")
    folders = sorted(p for p in flights.iterdir() if p.is_dir())
    assert len(folders) == 1
    rec = read_flight(folders[0])

    # the video: H.264 as received, in an MP4 that PyAV (any player) opens, one frame per row
    with av.open(str(rec.video)) as container:
        stream = container.streams.video[0]
        assert stream.codec_context.name == "h264"
        assert (stream.codec_context.width, stream.codec_context.height) == (640, 360)
        decoded = sum(1 for _ in container.decode(stream))
    assert decoded == len(rec.frames) > 0
    assert rec.frames[0].keyframe
    received = flight.summary["frames"]["received"]
    assert len(rec.frames) + rec.summary["video_frames_skipped_before_idr"] == received
    assert all(b.arrival_s >= a.arrival_s for a, b in zip(rec.frames, rec.frames[1:], strict=False))

    # navdata: every packet as received, each decodes, in arrival order
    assert len(rec.navdata) > 10
    for _, data in rec.navdata:
        assert decode_navdata(data).checksum_ok
    assert all(b[0] >= a[0] for a, b in zip(rec.navdata, rec.navdata[1:], strict=False))

    # events and decisions: the same accepted commands as the daemon's own log
    assert rec.accepted_commands() == live
    kinds = {e["kind"] for e in rec.events}
    assert kinds == {"event", "decision", "classified"}
    assert rec.summary["settings"]["record"]["dir"] == str(flights)
    assert rec.summary["stopped_early"] is None
    assert rec.summary["exit_code"] == 0

    # replay in-process with the same backend: the same commands come out
    assert "takeoff" in live and "land" in live, live
    factory = functools.partial(make_recognizer, settings.vision, None, "cascades")
    # the live flight was in lockstep, which classifies every frame: so does the replay
    result = replay_flight(rec, settings, factory, classify_hz=None, workers=1)
    assert result.accepted == live
    assert result.classified > 50

    # and through the CLI, with the overlay drawn
    out_video = tmp_path / "overlay.mp4"
    out_json = tmp_path / "replay.json"
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "gesture_daemon.cli",
            "replay",
            str(folders[0]),
            "--backend",
            "cascades",
            "--classify-hz",
            "0",
            "--draw",
            str(out_video),
            "--json",
            str(out_json),
        ],
        capture_output=True,
        text=True,
        timeout=600,
        check=False,
        cwd=ROOT,
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert "command_accepted" in proc.stdout and "== replay ==" in proc.stdout
    replayed = json.loads(out_json.read_text())
    assert replayed["accepted"] == live == replayed["recorded_accepted"]
    with av.open(str(out_video)) as container:
        assert sum(1 for _ in container.decode(video=0)) == len(rec.frames)

    # re-fly the recording: its video.mp4 as the simulated drone's camera (simulate --camera FLIGHT/video.mp4)
    camera = SharedCamera(str(rec.video))
    try:
        again = await fly(
            tmp_path / "again",
            {"start_on": "connect", "end": SCENARIO["end"], "steps": [{"at": 0, "gesture": "none"}]},
            settings=settings_for(tmp_path / "again", vision=VISION, drone=DRONE),
            camera_factory=camera,
        )
    finally:
        camera.close()
    assert again.exit_code == 0
    refly = again.accepted()
    assert "takeoff" in refly and "land" in refly, refly
    assert refly.index("takeoff") < refly.index("land")


async def test_a_full_cap_stops_recording_once_and_the_flight_goes_on(tmp_path: Path) -> None:
    flights = tmp_path / "flights"
    settings = settings_for(
        tmp_path, record={"dir": str(flights), "max_total_mb": 0.1}, vision=VISION, drone=DRONE
    )
    flight = await fly(tmp_path, SCENARIO, settings=settings)
    assert flight.exit_code == 0
    stopped = flight.events("record_stopped")
    assert len(stopped) == 1, stopped
    assert stopped[0]["reason"].startswith("cap")
    (folder,) = (p for p in flights.iterdir() if p.is_dir())
    summary = json.loads((folder / "flight.json").read_text())
    assert summary["stopped_early"].startswith("cap")
    used = sum(p.stat().st_size for p in folder.iterdir())
    assert used <= 0.1 * 2**20 + 64 * 1024  # the cap, plus the last file headers and the summary
    rec = read_flight(folder)  # what was written before the stop is still readable
    assert rec.frames and rec.navdata
    # the flight went on: the daemon kept decoding video and ran its scenario to the end
    assert flight.summary["frames"]["decoded"] > len(rec.frames)
    assert flight.summary["reason"] == "scenario_ended"
    assert flight.sim_phases()[-1] == "landed"
