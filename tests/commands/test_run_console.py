"""``run --console`` turns the operator console on over whatever the config file says."""

from __future__ import annotations

from pathlib import Path

from gesture_daemon.cli import build_parser
from gesture_daemon.commands.run import with_flags
from gesture_daemon.config import load_settings


def test_console_flag_turns_the_console_on_and_keeps_the_rest(tmp_path: Path) -> None:
    cfg = tmp_path / "config.yaml"
    cfg.write_text("console:\n  bind: 127.0.0.1:9123\n  max_clients: 2\n")
    settings = load_settings(cfg)
    parser = build_parser()
    on = with_flags(settings, parser.parse_args(["run", "--config", str(cfg), "--console"]))
    off = with_flags(settings, parser.parse_args(["run", "--config", str(cfg)]))
    assert on.console.enabled and not off.console.enabled
    assert on.console.bind == off.console.bind == "127.0.0.1:9123" and on.console.max_clients == 2
    assert on.model_copy(update={"console": off.console}) == off
