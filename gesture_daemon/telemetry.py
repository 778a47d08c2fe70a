"""What the daemon publishes for readers that must never slow it down (the console, the recorder).

Owns: ``Telemetry``, a fan-out of published items to subscribers, each with its own bounded,
newest-wins queue. Must not: decide anything, or let a reader push back on the daemon: ``publish``
never blocks and never raises; a subscriber that falls behind loses its oldest items (counted).

Kinds the daemon publishes (``Item.kind``, with ``Item.payload``):

- ``"pave"``: ``(PaveFrame, arrival_s)``, every video frame as received, before decoding;
- ``"navdata"``: ``(Navdata, arrival_s)``, every decoded navdata packet;
- ``"navdata_raw"``: ``(bytes, arrival_s)``, the same packets' bytes as received (for the recorder);
- ``"frame"``: ``DecodedFrame``, every decoded picture (``.image`` BGR, ``.frame_number``);
- ``"classified"``: ``Classified`` (``vision.pipeline``), every recognizer result;
- ``"event"``: ``(name, fields)``, every structured pilot event (command accepted/refused, state
  changes, failsafes, gestures) as logged;
- ``"decision"``: ``Decision`` (``control.pilot``), each 30 Hz tick's decision.

All publishing happens on the event loop's thread; subscribers read there too.
"""

from __future__ import annotations

import asyncio
import collections
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class Item:
    """One published thing: what it is, when (the daemon's clock), and the thing itself."""

    kind: str
    t_s: float
    payload: Any


class Subscription:
    """One reader's bounded queue of the kinds it asked for."""

    def __init__(self, kinds: Iterable[str], maxsize: int) -> None:
        if maxsize < 1:
            raise ValueError("maxsize must be at least 1")
        self.kinds = frozenset(kinds)
        self._items: collections.deque[Item] = collections.deque(maxlen=maxsize)
        self._event = asyncio.Event()
        self.dropped = 0
        self.closed = False

    def offer(self, item: Item) -> None:
        """Queue ``item``; when full, the oldest waiting item is dropped and counted."""
        if len(self._items) == self._items.maxlen:
            self.dropped += 1
        self._items.append(item)
        self._event.set()

    def get_nowait(self) -> Item | None:
        """The oldest waiting item, or ``None``."""
        if not self._items:
            self._event.clear()
            return None
        return self._items.popleft()

    def drain(self) -> list[Item]:
        """Every waiting item, oldest first."""
        out = list(self._items)
        self._items.clear()
        self._event.clear()
        return out

    async def get(self) -> Item:
        """Wait for the next item."""
        while True:
            item = self.get_nowait()
            if item is not None:
                return item
            await self._event.wait()


class Telemetry:
    """The daemon's publish side. Cheap when nobody listens: a kind with no subscriber costs a set lookup."""

    def __init__(self) -> None:
        self._subs: list[Subscription] = []
        self._wanted: collections.Counter[str] = collections.Counter()

    def subscribe(self, kinds: Iterable[str], maxsize: int = 64) -> Subscription:
        """A new reader of ``kinds``; call ``unsubscribe`` when done."""
        return self.attach(Subscription(kinds, maxsize))

    def attach(self, sub: Subscription) -> Subscription:
        """Feed an existing subscription (a subclass whose ``offer`` must never block: the recorder's)."""
        self._subs.append(sub)
        self._wanted.update(sub.kinds)
        return sub

    def unsubscribe(self, sub: Subscription) -> None:
        """Stop feeding ``sub`` (idempotent)."""
        if sub in self._subs:
            self._subs.remove(sub)
            self._wanted.subtract(sub.kinds)
        sub.closed = True

    def wants(self, kind: str) -> bool:
        """Whether anyone reads ``kind`` (lets the daemon skip building a payload)."""
        return self._wanted[kind] > 0

    def publish(self, kind: str, t_s: float, payload: Any) -> None:
        """Offer one item to every subscriber of ``kind``; never blocks, never raises."""
        if self._wanted[kind] <= 0:
            return
        item = Item(kind, t_s, payload)
        for sub in self._subs:
            if kind in sub.kinds:
                sub.offer(item)
