"""The one Adam both small networks train with: its first step, its bias correction, a minimum found."""

from __future__ import annotations

import numpy as np
import pytest

from gesture_daemon.train.adam import Adam


def test_the_first_step_moves_each_weight_by_the_learning_rate_against_its_gradient() -> None:
    w = np.array([1.0, -2.0, 3.0], np.float32)
    adam = Adam([w], learning_rate=0.01)
    adam.step([np.array([4.0, -0.5, 0.0], np.float32)])
    # bias-corrected moments make the first step lr * g / |g| (and nothing where g is 0)
    assert w == pytest.approx([0.99, -1.99, 3.0], abs=1e-6)
    assert w.dtype == np.float32  # updated in place, its dtype kept


def test_it_finds_the_minimum_of_a_quadratic() -> None:
    target = np.array([[0.5, -1.5], [2.0, 0.0]])
    w = np.zeros((2, 2))
    adam = Adam([w], learning_rate=0.05)
    for _ in range(2000):
        adam.step([2.0 * (w - target)])
    assert w == pytest.approx(target, abs=1e-3)


def test_a_gradient_list_of_the_wrong_length_is_refused() -> None:
    adam = Adam([np.zeros(2), np.zeros(3)], learning_rate=0.1)
    with pytest.raises(ValueError, match="2 parameters"):
        adam.step([np.zeros(2)])
    with pytest.raises(ValueError):
        Adam([np.zeros(1)], learning_rate=0.0)
