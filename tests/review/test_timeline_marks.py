"""The review's timeline keeps its labels readable, shows injected faults, names the drone's model,
and says when a lockstep flight has no real latency: from flight folders the recorder's writer makes."""

from __future__ import annotations

import itertools
from pathlib import Path

from matplotlib.text import Text

from gesture_daemon.recorder.writer import EventItem, FlightWriter
from gesture_daemon.review.flight_data import Mark, ReviewData, load_review_data
from gesture_daemon.review.page import build_review
from gesture_daemon.review.plots import latency, timeline_figure

T0 = 50.0


def _folder(tmp_path: Path, events: list[dict[str, object]], extra: dict[str, object]) -> Path:
    folder = tmp_path / "flight"
    writer = FlightWriter(folder, 10**9, T0, {"settings": {"drone": {"model": "tello", "host": "127.0.0.1"}}})
    for e in events:
        writer.event(EventItem({**e, "kind": "event"}))
    writer.close(extra)
    return folder


def _boxes(labels: list[Text]) -> list[tuple[str, object]]:
    fig = labels[0].get_figure()
    assert fig is not None
    renderer = fig.canvas.get_renderer()  # type: ignore[attr-defined]
    return [(t.get_text(), t.get_window_extent(renderer)) for t in labels if t.get_visible()]


def test_close_marks_in_next_lanes_are_both_labelled_without_overlap() -> None:
    # the case seen in a browser: a navdata blackout at 22.5 s and a battery failsafe at 26 s
    marks = [
        Mark("phase", 0.0, "landed", end_s=5.0),
        Mark("phase", 5.0, "flying", end_s=40.0),
        Mark("fault", 22.5, "navdata_blackout", end_s=24.5, detail="simulated"),
        Mark("failsafe", 26.0, "battery_low", end_s=40.0, detail="land"),
        Mark("command", 22.6, "hover"),
        Mark("command", 22.9, "left"),
        Mark("refused", 23.0, "takeoff", detail="airborne"),
    ]
    _fig, labels = timeline_figure(ReviewData(Path("x"), {}, 0.0, 40.0, marks=marks))
    shown = _boxes(labels)
    names = [name for name, _ in shown]
    assert "navdata_blackout: simulated" in names and "battery_low: land" in names
    for (a, box_a), (b, box_b) in itertools.combinations(shown, 2):
        assert not box_a.overlaps(box_b), (a, b)  # type: ignore[attr-defined]


def test_a_crowd_of_marks_hides_what_cannot_be_placed_and_never_overlaps() -> None:
    marks = [Mark("command", 10.0 + 0.05 * i, f"command{i}") for i in range(30)]
    _fig, labels = timeline_figure(ReviewData(Path("x"), {}, 0.0, 60.0, marks=marks))
    shown = _boxes(labels)
    assert 1 <= len(shown) < 30  # the rest are named by the table under the plot
    for (a, box_a), (b, box_b) in itertools.combinations(shown, 2):
        assert not box_a.overlaps(box_b), (a, b)  # type: ignore[attr-defined]


def test_simulated_faults_fill_the_fault_lane_with_their_spans(tmp_path: Path) -> None:
    events: list[dict[str, object]] = [
        {"event": "sim_fault_started", "t_s": T0 + 3.0, "fault": "video_stall", "duration": 2.0},
        {"event": "sim_fault_started", "t_s": T0 + 4.0, "fault": "wind", "duration": 1.0, "speed_m_s": 1.5},
        {"event": "sim_fault_ended", "t_s": T0 + 5.0, "fault": "video_stall"},
        {"event": "sim_fault_ended", "t_s": T0 + 5.0, "fault": "wind"},
        {"event": "sim_fault_started", "t_s": T0 + 6.0, "fault": "battery", "level_pct": 20.0},
        {"event": "sim_fault_started", "t_s": T0 + 7.0, "fault": "navdata_blackout", "duration": 9.0},
    ]
    data = load_review_data(_folder(tmp_path, events, {"simulator": True}))
    faults = [(m.label, m.t_s, m.end_s, m.detail) for m in data.marks if m.lane == "fault"]
    assert faults == [
        ("video_stall", 3.0, 5.0, "simulated"),
        ("wind", 4.0, 5.0, "simulated, speed_m_s 1.5"),
        ("battery", 6.0, None, "simulated, level_pct 20.0"),
        ("navdata_blackout", 7.0, data.duration_s, "simulated"),  # still on when the recording ended
    ]


def test_the_header_names_the_model_and_a_lockstep_flight_shows_no_latency_axis(tmp_path: Path) -> None:
    events: list[dict[str, object]] = [{"event": "command_accepted", "command": "takeoff", "t_s": T0 + 1.0}]
    folder = _folder(tmp_path, events, {"simulator": True, "lockstep": True})
    page = build_review(folder)
    assert "DJI Tello, simulated (127.0.0.1)" in page
    data = load_review_data(folder)
    assert "no real latency to show" in latency(data).svg
    real = _folder(tmp_path / "real", events, {"simulator": False, "lockstep": False})
    assert "DJI Tello at 127.0.0.1" in build_review(real)
    assert "no real latency to show" not in latency(load_review_data(real)).svg
