"""``KeptList``: a list a long run appends to without end, kept to its first and last entries.

Owns: keeping the first ``head`` and the last ``tail`` of what was appended, and the count of those
left out between them, for the run summary's failsafes, flight phases and pictures (a day-long
service run would otherwise grow them for ever). Must not: know what its entries mean.
"""

from __future__ import annotations

from collections import deque


class KeptList:
    """The first ``head`` entries, the last ``tail`` ones, and how many were left out between."""

    def __init__(self, head: int = 20, tail: int = 80) -> None:
        if head < 0 or tail < 1:
            raise ValueError("head must be >= 0 and tail >= 1")
        self._head_n = head
        self._head: list[str] = []
        self._tail: deque[str] = deque(maxlen=tail)
        self.total = 0

    def append(self, item: str) -> None:
        self.total += 1
        if len(self._head) < self._head_n:
            self._head.append(item)
        else:
            self._tail.append(item)

    @property
    def left_out(self) -> int:
        return self.total - len(self._head) - len(self._tail)

    def as_list(self) -> list[str]:
        """The kept entries in order, with one ``… N left out …`` entry where some were dropped."""
        gap = [f"… {self.left_out} left out …"] if self.left_out else []
        return [*self._head, *gap, *self._tail]

    def __len__(self) -> int:
        return self.total

    def __bool__(self) -> bool:
        return self.total > 0
