"""One percentile for every figure: numpy's default method, without numpy, wherever it is used."""

from __future__ import annotations

import random

import numpy as np
import pytest

from gesture_daemon.link.command_loop import _percentile
from gesture_daemon.stats import percentile


def test_over_one_to_a_hundred_it_gives_what_numpy_gives() -> None:
    values = list(range(1, 101))
    assert percentile(values, 50) == pytest.approx(50.5)
    assert percentile(values, 99) == pytest.approx(99.01)  # not the maximum, not 99
    assert percentile(values, 100) == 100 and percentile(values, 0) == 1


@pytest.mark.parametrize("n", [1, 2, 3, 10, 99, 100, 101, 1000])
def test_it_matches_numpy_on_random_values(n: int) -> None:
    rng = random.Random(n)
    values = [rng.uniform(-5.0, 50.0) for _ in range(n)]
    for q in (0, 1, 5, 25, 50, 90, 95, 99, 99.9, 100):
        assert percentile(values, q) == pytest.approx(float(np.percentile(values, q)), rel=1e-12, abs=1e-12)


def test_no_values_and_a_bad_q() -> None:
    assert percentile([], 50) is None
    with pytest.raises(ValueError, match=r"0\.\.100"):
        percentile([1.0], 101)


def test_the_command_loop_uses_it() -> None:
    values = [float(v) for v in range(1, 101)]
    assert _percentile(values, 0.99) == pytest.approx(99.01)
    assert np.isnan(_percentile([], 0.5))
