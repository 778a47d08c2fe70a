"""Config loading, validation messages and the shipped config.yaml."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from gesture_daemon.cli import main
from gesture_daemon.config import (
    Command,
    ConfigError,
    Settings,
    iter_fields,
    load_settings,
    parse_settings,
)
from gesture_daemon.configdoc import render_yaml

ROOT = Path(__file__).resolve().parents[1]


def test_opencv_has_cascade_classifier() -> None:
    import cv2

    assert hasattr(cv2, "CascadeClassifier"), "OpenCV 5 moved CascadeClassifier out; pin opencv to 4.x"
    assert int(cv2.__version__.split(".")[0]) == 4


def test_shipped_config_is_the_defaults_and_every_key_is_commented() -> None:
    text = (ROOT / "config.yaml").read_text()
    assert load_settings(ROOT / "config.yaml") == Settings()
    assert text == render_yaml(), (
        "config.yaml is stale: python -m gesture_daemon.configdoc write-yaml config.yaml"
    )
    lines = text.splitlines()
    for key, _type, _default, _desc in iter_fields():
        leaf = key.split(".")[-1]
        idx = next(i for i, line in enumerate(lines) if line.strip().startswith(f"{leaf}:"))
        assert lines[idx - 1].strip().startswith("#"), f"{key} has no comment above it"
        assert "Default:" in lines[idx - 1], key


def test_empty_file_gives_defaults(tmp_path: Path) -> None:
    f = tmp_path / "c.yaml"
    f.write_text("")
    assert load_settings(f) == Settings()


def test_problems_name_key_value_and_expectation(tmp_path: Path) -> None:
    f = tmp_path / "c.yaml"
    f.write_text("drone:\n  command_port: 70000\n  hots: x\nvision:\n  scale_factor: 0.9\n")
    with pytest.raises(ConfigError) as info:
        load_settings(f)
    problems = {p.path: p for p in info.value.problems}
    assert set(problems) == {"drone.command_port", "drone.hots", "vision.scale_factor"}
    assert problems["drone.command_port"].value == "70000"
    assert "65535" in problems["drone.command_port"].expected
    assert "no such key" in problems["drone.hots"].expected
    assert "greater than 1" in problems["vision.scale_factor"].expected


def test_cross_field_rules() -> None:
    with pytest.raises(ConfigError) as info:
        parse_settings({"control": {"debounce_k": 7, "debounce_n": 6}})
    assert "debounce_k" in str(info.value)
    with pytest.raises(ConfigError):
        parse_settings({"watchdog": {"navdata_hover_s": 6, "navdata_land_s": 5}})


def test_mapping_rejects_nonsense() -> None:
    with pytest.raises(ConfigError) as info:
        parse_settings({"control": {"mapping": {"landed": {"go": [{"command": "left"}]}}}})
    assert "only `takeoff`" in str(info.value)
    with pytest.raises(ConfigError) as info:
        parse_settings({"control": {"mapping": {"flying": {"wave": [{"command": "hover"}]}}}})
    assert "unknown gesture" in str(info.value)
    ok = parse_settings({"control": {"mapping": {"flying": {"go": [{"command": "forward"}]}}}})
    assert ok.control.mapping["flying"]["go"][0].command is Command.FORWARD


def test_yaml_syntax_error_names_the_line(tmp_path: Path) -> None:
    f = tmp_path / "c.yaml"
    f.write_text("drone:\n  host: [1, 2\n")
    with pytest.raises(ConfigError) as info:
        load_settings(f)
    assert info.value.problems[0].path == "(syntax)"
    assert "line" in info.value.problems[0].value


def test_focal_length_of_the_front_camera() -> None:
    focal = Settings().vision.camera.focal_px
    assert 350 < focal < 360  # about 355 px for 640x360 at 92 degrees diagonal


def test_check_config_cli(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    good = tmp_path / "good.yaml"
    good.write_text("drone:\n  host: 10.0.0.5\n")
    assert main(["check-config", str(good)]) == 0
    out = yaml.safe_load(capsys.readouterr().out)
    assert out["drone"]["host"] == "10.0.0.5"
    bad = tmp_path / "bad.yaml"
    bad.write_text("drone:\n  command_port: -1\nleds:\n  bogus: 1\n")
    assert main(["check-config", str(bad)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 2
    assert any("drone.command_port: got -1" in line for line in err)
    assert any("leds.bogus" in line for line in err)
    assert main(["check-config", str(tmp_path / "missing.yaml")]) == 2
    assert "existing YAML file" in capsys.readouterr().err


def test_cli_user_error_has_no_traceback(tmp_path: Path) -> None:
    proc = subprocess.run(
        [sys.executable, "-m", "gesture_daemon.cli", "check-config", str(tmp_path / "nope.yaml")],
        capture_output=True,
        text=True,
        check=False,
    )
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr
    assert proc.stderr.count("\n") == 1


def test_the_config_table_in_the_docs_is_current() -> None:
    from gesture_daemon.configdoc import refresh_readme

    text = (ROOT / "docs" / "configuration.md").read_text()
    assert text == refresh_readme(text), (
        "docs/configuration.md's config table is stale: "
        "python -m gesture_daemon.configdoc readme docs/configuration.md"
    )
    for key, *_ in iter_fields():
        assert f"`{key}`" in text


def test_drone_model_tello_brings_its_defaults() -> None:
    s = parse_settings({"drone": {"model": "tello"}})
    d = s.drone
    assert (d.model, d.host, d.command_port, d.state_port, d.video_port) == (
        "tello",
        "192.168.10.1",
        8889,
        8890,
        11111,
    )
    cam = s.vision.camera
    assert (cam.width_px, cam.height_px, cam.diagonal_fov_deg) == (960, 720, 82.6)
    assert Settings().drone.model == "ardrone2" and Settings().vision.camera.width_px == 640


def test_drone_model_tello_keys_in_the_file_win() -> None:
    s = parse_settings(
        {"drone": {"model": "tello", "host": "10.0.0.7"}, "vision": {"camera": {"diagonal_fov_deg": 80}}}
    )
    assert s.drone.host == "10.0.0.7" and s.drone.command_port == 8889
    assert s.vision.camera.diagonal_fov_deg == 80 and s.vision.camera.width_px == 960


def test_drone_model_unknown_names_the_key() -> None:
    with pytest.raises(ConfigError) as info:
        parse_settings({"drone": {"model": "mavic"}})
    (problem,) = info.value.problems
    assert problem.path == "drone.model" and "'tello'" in problem.expected


# ---------------------------------------------------------------- renamed port keys


@pytest.mark.parametrize(
    ("model", "section", "expected"),
    [
        ("ardrone2", {"at_port": 6556, "navdata_port": 6554}, (6556, 6554, 5555)),
        ("tello", {"at_port": 9889, "navdata_port": 9890}, (9889, 9890, 11111)),
        ("tello", {"navdata_port": 9890}, (8889, 9890, 11111)),
    ],
)
def test_old_port_keys_still_work_with_a_warning_naming_the_new_key(
    model: str, section: dict[str, int], expected: tuple[int, int, int]
) -> None:
    import structlog

    with structlog.testing.capture_logs() as logs:
        d = parse_settings({"drone": {"model": model, **section}}).drone
    assert (d.command_port, d.state_port, d.video_port) == expected
    renamed = {(e["old"], e["new"]) for e in logs if e["event"] == "config_key_renamed"}
    assert all(e["log_level"] == "warning" for e in logs if e["event"] == "config_key_renamed")
    names = {"at_port": "drone.command_port", "navdata_port": "drone.state_port"}
    assert renamed == {(f"drone.{old}", names[old]) for old in section}


def test_new_port_keys_log_no_warning_and_an_old_key_beside_its_new_one_is_refused() -> None:
    import structlog

    with structlog.testing.capture_logs() as logs:
        d = parse_settings({"drone": {"command_port": 7000, "state_port": 7001, "video_port": 7002}}).drone
    assert (d.command_port, d.state_port, d.video_port) == (7000, 7001, 7002)
    assert not [e for e in logs if e["event"] == "config_key_renamed"]
    with pytest.raises(ConfigError) as info:
        parse_settings({"drone": {"at_port": 7000, "command_port": 7000}})
    assert any("command_port" in str(p) for p in info.value.problems)


def test_old_port_keys_in_a_file(tmp_path: Path) -> None:
    f = tmp_path / "old.yaml"
    f.write_text("drone:\n  model: tello\n  at_port: 9000\n  navdata_port: 9001\n")
    d = load_settings(f).drone
    assert (d.command_port, d.state_port) == (9000, 9001)


def test_drone_model_tello_brings_its_failsafe_timings() -> None:
    """Ten and fifty of the Tello's 10 Hz state lines; the AR.Drone keeps its own."""
    w = parse_settings({"drone": {"model": "tello"}}).watchdog
    assert (w.navdata_hover_s, w.navdata_land_s) == (1.0, 5.0)
    assert Settings().watchdog.navdata_hover_s == 0.5
    w = parse_settings({"drone": {"model": "tello"}, "watchdog": {"navdata_hover_s": 0.8}}).watchdog
    assert (w.navdata_hover_s, w.navdata_land_s) == (0.8, 5.0)
    assert load_settings(ROOT / "config-tello.yaml").watchdog.navdata_hover_s == 1.0
