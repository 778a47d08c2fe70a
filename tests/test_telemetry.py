"""The telemetry fan-out: bounded per reader, newest wins, never blocks the publisher."""

from __future__ import annotations

import asyncio

from gesture_daemon.telemetry import Telemetry


def test_publish_reaches_only_subscribers_of_the_kind() -> None:
    tel = Telemetry()
    frames = tel.subscribe(["frame"], maxsize=4)
    events = tel.subscribe(["event", "frame"], maxsize=4)
    tel.publish("frame", 1.0, "f1")
    tel.publish("event", 2.0, ("command_accepted", {}))
    tel.publish("navdata", 3.0, "ignored")
    assert [i.payload for i in frames.drain()] == ["f1"]
    assert [i.kind for i in events.drain()] == ["frame", "event"]
    assert not tel.wants("navdata")


def test_a_slow_reader_loses_its_oldest_items_and_counts_them() -> None:
    tel = Telemetry()
    sub = tel.subscribe(["frame"], maxsize=3)
    for n in range(10):
        tel.publish("frame", float(n), n)
    assert [i.payload for i in sub.drain()] == [7, 8, 9]
    assert sub.dropped == 7


def test_unsubscribed_reader_gets_nothing_more() -> None:
    tel = Telemetry()
    sub = tel.subscribe(["frame"])
    tel.unsubscribe(sub)
    tel.unsubscribe(sub)
    tel.publish("frame", 0.0, 1)
    assert sub.drain() == [] and sub.closed and not tel.wants("frame")


async def test_get_waits_for_the_next_item() -> None:
    tel = Telemetry()
    sub = tel.subscribe(["event"])
    waiter = asyncio.create_task(sub.get())
    await asyncio.sleep(0)
    assert not waiter.done()
    tel.publish("event", 5.0, ("x", {}))
    item = await waiter
    assert item.t_s == 5.0 and item.payload == ("x", {})
