"""Log format: JSON lines off a terminal, with UTC timestamp, level, event and bound context."""

from __future__ import annotations

import io
import json

from gesture_daemon.logs import configure_logging, get_logger


def test_json_lines_with_context() -> None:
    stream = io.StringIO()
    configure_logging("info", "json", stream=stream)
    log = get_logger("unit", drone="sim")
    log.info("command_sent", command="takeoff", frame_number=12)
    log.debug("not_shown")
    lines = stream.getvalue().splitlines()
    assert len(lines) == 1
    event = json.loads(lines[0])
    assert event["event"] == "command_sent"
    assert event["level"] == "info"
    assert event["component"] == "unit"
    assert event["drone"] == "sim"
    assert event["frame_number"] == 12
    assert event["timestamp"].endswith("Z")


def test_console_format_is_not_json() -> None:
    stream = io.StringIO()
    configure_logging("debug", "console", stream=stream)
    get_logger("unit").warning("failsafe_triggered", rule="navdata_silent")
    text = stream.getvalue()
    assert "failsafe_triggered" in text
    assert "rule=navdata_silent" in text
    assert not text.lstrip().startswith("{")
