"""journald priorities: JSON log lines carry ``<N>`` only when stdout really is the journal stream."""

from __future__ import annotations

import json
import os
from collections.abc import Iterator
from pathlib import Path
from typing import IO

import pytest
import structlog

from gesture_daemon.logs import configure_logging, flush_outputs, get_logger, stdout_is_journal


@pytest.fixture(autouse=True)
def _restore_structlog() -> Iterator[None]:
    saved = structlog.get_config()
    yield
    structlog.configure(**saved)


@pytest.fixture
def stream(tmp_path: Path) -> Iterator[IO[str]]:
    with open(tmp_path / "journal.stream", "w+", encoding="utf-8") as f:
        yield f


def journal_id(f: IO[str]) -> str:
    st = os.fstat(f.fileno())
    return f"{st.st_dev}:{st.st_ino}"


def emit_all(f: IO[str]) -> list[str]:
    configure_logging(level="debug", fmt="json", stream=f)
    log = get_logger("journald_test")
    log.debug("probe_debug")
    log.info("probe_info", n=1)
    log.warning("probe_warning")
    log.error("probe_error")
    assert flush_outputs()  # the lines go through the log's writer thread
    f.flush()
    f.seek(0)
    return f.read().splitlines()


def test_priority_prefix_when_stdout_is_the_journal(stream: IO[str], monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("JOURNAL_STREAM", journal_id(stream))
    assert stdout_is_journal(stream)
    lines = emit_all(stream)
    assert [line[:3] for line in lines] == ["<7>", "<6>", "<4>", "<3>"]
    records = [json.loads(line[3:]) for line in lines]
    assert [r["event"] for r in records] == ["probe_debug", "probe_info", "probe_warning", "probe_error"]
    assert [r["level"] for r in records] == ["debug", "info", "warning", "error"]
    assert records[1]["component"] == "journald_test" and records[1]["n"] == 1


def test_no_prefix_without_journal_stream(stream: IO[str], monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("JOURNAL_STREAM", raising=False)
    assert not stdout_is_journal(stream)
    lines = emit_all(stream)
    assert len(lines) == 4
    assert all(line.startswith("{") for line in lines)
    assert json.loads(lines[2])["level"] == "warning"


def test_no_prefix_when_journal_stream_names_another_file(
    stream: IO[str], tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    # A child that inherited JOURNAL_STREAM but writes elsewhere must not fake priorities.
    with open(tmp_path / "other", "w", encoding="utf-8") as other:
        monkeypatch.setenv("JOURNAL_STREAM", journal_id(other))
    assert not stdout_is_journal(stream)
    assert all(line.startswith("{") for line in emit_all(stream))


@pytest.mark.parametrize("value", ["", "garbage", "1:", ":2"])
def test_malformed_journal_stream_means_no_prefix(
    value: str, stream: IO[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("JOURNAL_STREAM", value)
    assert not stdout_is_journal(stream)
