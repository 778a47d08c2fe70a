"""``percentile``: the one percentile every figure of the project uses (summaries, loops, benchmarks).

Owns: the q-th percentile of a set of values by numpy's default method ("linear": the value at rank
``(n - 1) * q / 100`` of the sorted values, interpolated between neighbours), in plain Python so
that the command loop and the panic button need not import numpy. Over the values 1..100 it gives
p50 = 50.5 and p99 = 99.01, as ``numpy.percentile`` does. Must not: round, scale or drop values.
"""

from __future__ import annotations

import math
from collections.abc import Iterable


def percentile(values: Iterable[float], q: float) -> float | None:
    """The ``q``-th percentile (0 <= q <= 100) of ``values``; None when there are none."""
    if not 0.0 <= q <= 100.0:
        raise ValueError(f"percentile q must be within 0..100, not {q!r}")
    ordered = sorted(float(v) for v in values)
    if not ordered:
        return None
    rank = (len(ordered) - 1) * q / 100.0
    lo = math.floor(rank)
    hi = min(lo + 1, len(ordered) - 1)
    return ordered[lo] + (rank - lo) * (ordered[hi] - ordered[lo])
