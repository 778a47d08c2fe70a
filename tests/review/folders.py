"""Flight folders for tests, written by the recorder's own ``FlightWriter`` (navdata packets from the
project's encoder, pilot events as the daemon records them), then left as a kill would leave them."""

from __future__ import annotations

from pathlib import Path

from gesture_daemon.ardrone.navdata import Demo, encode_demo, encode_navdata
from gesture_daemon.recorder.writer import EventItem, FlightWriter, NavdataItem

T0 = 100.0


def _navdata(altitude_mm: int, battery: int) -> bytes:
    demo = Demo(4, 0, battery, 0.0, 0.0, 1000.0, altitude_mm, 0.0, 0.0, 0.0)
    return encode_navdata(0x0F800001, 1, 0, [(0, encode_demo(demo))])


def killed_flight(folder: Path) -> FlightWriter:
    """A flight the daemon was killed in: navdata and events flushed, no video, flight.json never
    finished, a torn last line in events.jsonl and a torn last record in navdata.bin."""
    writer = FlightWriter(folder, 10**9, T0)
    for i in range(40):
        writer.navdata(NavdataItem(_navdata(10 * i, 90 - i // 10), T0 + 0.1 * i))
    events = [
        {"event": "flight_state_changed", "from_phase": "unknown", "to_phase": "landed", "t_s": T0},
        {"event": "command_accepted", "command": "takeoff", "gesture": "palm", "t_s": T0 + 0.5},
        {"event": "flight_state_changed", "from_phase": "landed", "to_phase": "flying", "t_s": T0 + 1.0},
        {"event": "failsafe_triggered", "rule": "video_silent", "action": "hover", "t_s": T0 + 2.0},
    ]
    for e in events:
        writer.event(EventItem({**e, "kind": "event"}))
    writer.flush()
    with (folder / "events.jsonl").open("a") as f:
        f.write('{"t_s": 104.0, "kind": "ev')
    with (folder / "navdata.bin").open("ab") as f:
        f.write(b"\x00\x01\x02")
    return writer
