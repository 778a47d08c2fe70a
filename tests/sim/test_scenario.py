"""Scenario files: schema, error messages naming the key, the scenario clock, the example files."""

from __future__ import annotations

from pathlib import Path

import pytest

from gesture_daemon.config import ConfigError
from gesture_daemon.sim.faults import NavdataLoss, Reboot, Wind
from gesture_daemon.sim.scenario import ScenarioClock, load_scenario, parse_scenario

SCENARIOS = Path(__file__).resolve().parents[2] / "scenarios"


def test_a_full_scenario_parses() -> None:
    sc = parse_scenario(
        {
            "start_on": "takeoff",
            "operator_distance_m": 1.5,
            "end": 20,
            "steps": [
                {"at": 1, "gesture": "palm", "hold": 1.5},
                {"at": 5, "gesture": "go", "lighting": "dim"},
            ],
            "faults": [
                {"at": 2, "fault": "navdata_loss", "percent": 30, "duration": 5},
                {"at": 3, "fault": "wind", "speed_m_s": 2},
                {"at": 4, "fault": "reboot"},
            ],
        }
    )
    assert sc.start_on == "takeoff" and sc.end_s == 20
    assert isinstance(sc.faults[0], NavdataLoss) and sc.faults[0].percent == 30
    assert isinstance(sc.faults[1], Wind) and sc.faults[1].duration is None
    assert isinstance(sc.faults[2], Reboot) and sc.faults[2].duration == 2.0


@pytest.mark.parametrize(
    ("data", "path", "fragment"),
    [
        ({"steps": [{"at": 1, "gesture": "wave"}]}, "steps.0.gesture", "palm"),
        ({"steps": [{"at": 1, "gestur": "palm"}]}, "steps.0.gestur", "no such key"),
        ({"faults": [{"at": 1, "fault": "gremlins"}]}, "faults.0", "at_loss"),
        ({"faults": [{"at": 1}]}, "faults.0", "fault"),
        ({"faults": [{"at": 1, "fault": "navdata_loss", "percent": 150}]}, "faults.0.percent", "100"),
        ({"faults": [{"at": 1, "fault": "battery"}]}, "faults.0.level_pct", "required"),
        ({"lighting": "disco"}, "lighting", "dim"),
        ({"steps": [{"at": 5}, {"at": 1}]}, "(top level)", "order"),
        ({"end": 3, "steps": [{"at": 5}]}, "(top level)", "after `end`"),
    ],
)
def test_errors_name_the_key(data: dict[str, object], path: str, fragment: str) -> None:
    with pytest.raises(ConfigError) as info:
        parse_scenario(data, "s.yaml")
    problems = info.value.problems
    assert problems[0].path == path, problems
    assert fragment in problems[0].expected or fragment in str(problems[0])
    assert str(info.value).startswith("s.yaml: ")


def test_bad_files(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="an existing YAML file"):
        load_scenario(tmp_path / "missing.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("steps: [\n")
    with pytest.raises(ConfigError, match="valid YAML"):
        load_scenario(bad)
    listy = tmp_path / "list.yaml"
    listy.write_text("- 1\n- 2\n")
    with pytest.raises(ConfigError, match="a mapping"):
        load_scenario(listy)


def test_clock_holds_persists_and_fires_faults() -> None:
    sc = parse_scenario(
        {
            "steps": [
                {"at": 1, "gesture": "palm", "hold": 1.0, "lighting": "dim"},
                {"at": 4, "gesture": "fist", "operator_distance_m": 1.2},
            ],
            "faults": [{"at": 3, "fault": "video_stall", "duration": 1}],
        }
    )
    clock = ScenarioClock(sc)
    scene, reached, due = clock.advance(0.5)
    assert (scene.gesture, scene.lighting, reached, due) == ("none", "well", [], [])
    scene, reached, _ = clock.advance(1.0)
    assert (scene.gesture, scene.lighting, len(reached)) == ("palm", "dim", 1)
    scene, _, _ = clock.advance(2.1)
    assert (scene.gesture, scene.lighting) == ("none", "dim")  # hold over, lighting persists
    _, _, due = clock.advance(3.0)
    assert [f.fault for f in due] == ["video_stall"]
    _, _, due = clock.advance(3.5)
    assert due == []
    scene, _, _ = clock.advance(4.0)
    assert scene.gesture == "fist" and scene.operator_distance_m == 1.2
    scene, _, _ = clock.advance(10.0)
    assert scene.gesture == "fist" and scene.operator_distance_m is None  # no hold: stays; walk is once
    assert sc.end_s == 4.0 and clock.finished()


def test_walking_in_front_is_a_moment_and_keeps_the_distance_unless_given() -> None:
    sc = parse_scenario(
        {
            "steps": [
                {"at": 1, "gesture": "palm", "hold": 1.8, "in_front": True},
                {"at": 5, "gesture": "none", "in_front": True, "operator_distance_m": 1.5},
            ]
        }
    )
    clock = ScenarioClock(sc)
    assert clock.advance(0.5)[0].in_front is False
    scene = clock.advance(1.0)[0]
    assert (scene.gesture, scene.in_front, scene.operator_distance_m) == ("palm", True, None)
    assert clock.advance(2.0)[0].in_front is False  # once, at the step
    scene = clock.advance(5.0)[0]
    assert (scene.in_front, scene.operator_distance_m) == (True, 1.5)


@pytest.mark.parametrize("name", ["takeoff_land.yaml", "faults.yaml", "demo.yaml"])
def test_example_scenarios_load(name: str) -> None:
    sc = load_scenario(SCENARIOS / name)
    assert sc.end_s > 0 and sc.steps
