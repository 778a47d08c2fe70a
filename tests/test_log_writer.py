"""The queued log writer: writes never block, a full queue drops and counts, the report follows."""

from __future__ import annotations

import fcntl
import io
import json
import os
import threading
from pathlib import Path

from gesture_daemon.log_writer import LineWriter
from gesture_daemon.logs import close_outputs, configure_logging, get_logger

F_SETPIPE_SZ = 1031


def test_every_line_reaches_a_stream_that_keeps_reading(tmp_path: os.PathLike[str]) -> None:
    path = os.path.join(tmp_path, "log.txt")
    with open(path, "w", encoding="utf-8") as f:
        writer = LineWriter(f, max_lines=10)
        for i in range(2_000):
            while writer.queued >= 9:  # a caller that never outruns the writer
                writer.drain(5.0)
            writer.write(f"line {i}\n")
        assert writer.drain(10.0)
        writer.close()
    assert Path(path).read_text(encoding="utf-8").splitlines() == [f"line {i}" for i in range(2_000)]
    assert writer.dropped == 0


def test_a_pipe_nobody_reads_drops_lines_without_blocking_and_reports_them() -> None:
    read_end, write_end = os.pipe()
    fcntl.fcntl(write_end, F_SETPIPE_SZ, 4096)
    out = os.fdopen(write_end, "w", encoding="utf-8")
    reports: list[int] = []

    def report(n: int) -> str:
        reports.append(n)
        return json.dumps({"event": "log_records_dropped", "count": n})

    writer = LineWriter(out, max_lines=20, on_dropped=report)
    for i in range(1_000):  # 1,000 lines of 100 bytes into 4 KiB of pipe and 20 queued lines
        writer.write(f"{i:04d} " + "x" * 94 + "\n")
    assert writer.dropped > 900  # the caller was never held up: most lines had nowhere to go
    # Somebody reads again: the writer catches up, reports, and closes; the pipe then ends.
    chunks: list[bytes] = []
    reader = threading.Thread(target=lambda: chunks.append(os.fdopen(read_end, "rb").read()))
    reader.start()
    writer.close(30.0)
    out.close()
    reader.join(30.0)
    lines = chunks[0].decode().splitlines()
    kept = [line for line in lines if not line.startswith("{")]
    assert all(len(line) == 99 for line in kept)  # whole lines only
    assert len(kept) + writer.dropped == 1_000
    assert sum(reports) == writer.dropped
    assert [json.loads(line)["count"] for line in lines if line.startswith("{")] == reports


def test_structured_logs_to_a_file_go_through_the_queue(tmp_path: os.PathLike[str]) -> None:
    path = os.path.join(tmp_path, "log.jsonl")
    with open(path, "a", encoding="utf-8") as f:
        configure_logging("info", "json", stream=f, queue_lines=100)
        for i in range(50):
            get_logger("unit").info("command_sent", n=i)
        close_outputs()
    records = [json.loads(line) for line in Path(path).read_text(encoding="utf-8").splitlines()]
    assert [r["n"] for r in records] == list(range(50))
    configure_logging("info", "json", stream=io.StringIO())  # leave the process as other tests expect
