"""``Adam``: the one optimiser of the project's small numpy networks (the landmark shape classifier
in ``train.gesture_trainer`` and the cascade verifier in ``train.verifier``).

Owns: Adam's update (Kingma and Ba, 2015: first and second moment estimates with bias correction)
over a list of numpy arrays, updated in place so their dtype stays (float32 or float64). Must not:
compute a loss or a gradient, or choose batches: each trainer keeps its own network.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np


class Adam:
    """Adam over ``params`` (updated in place by ``step``)."""

    def __init__(
        self,
        params: Sequence[np.ndarray],
        learning_rate: float,
        beta1: float = 0.9,
        beta2: float = 0.999,
        eps: float = 1e-8,
    ) -> None:
        if learning_rate <= 0 or not (0.0 <= beta1 < 1.0 and 0.0 <= beta2 < 1.0):
            raise ValueError("Adam needs learning_rate > 0 and betas within [0, 1)")
        self.params = list(params)
        self.learning_rate = learning_rate
        self.beta1, self.beta2, self.eps = beta1, beta2, eps
        self._m = [np.zeros_like(p) for p in self.params]
        self._v = [np.zeros_like(p) for p in self.params]
        self.steps = 0

    def step(self, grads: Sequence[np.ndarray]) -> None:
        """One update of every parameter from its gradient (the same order as ``params``)."""
        if len(grads) != len(self.params):
            raise ValueError(f"{len(grads)} gradients for {len(self.params)} parameters")
        self.steps += 1
        b1, b2 = self.beta1, self.beta2
        c1, c2 = 1 - b1**self.steps, 1 - b2**self.steps
        for i, (p, g) in enumerate(zip(self.params, grads, strict=True)):
            self._m[i] = b1 * self._m[i] + (1 - b1) * g
            self._v[i] = b2 * self._v[i] + (1 - b2) * g * g
            p -= self.learning_rate * (self._m[i] / c1) / (np.sqrt(self._v[i] / c2) + self.eps)
