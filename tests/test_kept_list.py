"""KeptList: the run summary's lists stay bounded however long the run, and say what they dropped."""

from __future__ import annotations

import pytest

from gesture_daemon.daemon import RunSummary
from gesture_daemon.kept_list import KeptList


def test_short_lists_are_kept_whole() -> None:
    kept = KeptList(head=2, tail=3)
    for i in range(5):
        kept.append(str(i))
    assert kept.as_list() == ["0", "1", "2", "3", "4"]
    assert (len(kept), kept.left_out) == (5, 0)


def test_a_long_run_keeps_its_first_and_last_entries_and_counts_the_rest() -> None:
    kept = KeptList(head=2, tail=3)
    for i in range(10_000):
        kept.append(str(i))
    assert kept.as_list() == ["0", "1", "… 9995 left out …", "9997", "9998", "9999"]
    assert (len(kept), kept.left_out) == (10_000, 9995)


def test_empty_is_false_and_bad_sizes_are_refused() -> None:
    assert not KeptList() and KeptList().as_list() == []
    with pytest.raises(ValueError):
        KeptList(head=1, tail=0)


def test_the_run_summary_lists_are_bounded() -> None:
    summary = RunSummary()
    for i in range(5_000):
        summary.failsafes.append(f"rule{i}: hover")
        summary.phases.append("flying" if i % 2 else "hovering")
    assert len(summary.failsafes.as_list()) <= 101 and len(summary.phases.as_list()) <= 101
    assert summary.failsafes.as_list()[0] == "rule0: hover"
    assert summary.failsafes.as_list()[-1] == "rule4999: hover"
