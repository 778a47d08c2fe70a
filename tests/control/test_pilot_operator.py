"""The console's Hover and Land buttons reach the pilot as ``OperatorRequest`` and obey its rules."""

from __future__ import annotations

import pytest

from gesture_daemon.config import Command
from gesture_daemon.control import OperatorRequest
from gesture_daemon.control.pilot import ControlInputError
from tests.control.test_pilot import SPEED, flying_timeline
from tests.control.timeline import Timeline


def test_land_request_in_the_air_lands_and_latches_like_a_fist() -> None:
    tl = flying_timeline()
    tl.pilot.feed(OperatorRequest("land"), tl.now)
    d = tl.tick()
    assert not d.intent.airborne and d.phase == "landing" and d.last_command is Command.LAND
    accepted = tl.events("command_accepted", command="land", source="console")
    assert len(accepted) == 1 and accepted[0].fields["phase"] == "flying"
    # Latched: a palm (hover) or a motion gesture during the landing changes nothing.
    ds = tl.run(0.3, "go")
    assert all(not x.intent.airborne and x.motion is None for x in ds)
    tl.run_until(lambda x: x.phase == "landed", 5.0)
    assert not any(x.intent.airborne for x in tl.decisions[-10:])


def test_land_request_during_take_off_is_accepted() -> None:
    tl = Timeline()
    tl.run_until(lambda d: d.phase == "taking_off", 5.0, "palm")
    tl.pilot.feed(OperatorRequest("land"), tl.now)
    assert not tl.tick(None).intent.airborne
    assert tl.events("command_accepted", command="land", source="console")


def test_hover_request_stops_motion_until_the_gesture_is_shown_afresh() -> None:
    tl = flying_timeline()
    assert tl.arm_and_move("go").motion == (-SPEED, 0.0, 0.0, 0.0)
    tl.pilot.feed(OperatorRequest("hover"), tl.now)
    ds = tl.run(1.0, "go")  # the operator keeps showing go: no motion
    assert all(d.motion is None for d in ds)
    assert all(d.intent.airborne for d in ds)
    assert tl.events("command_accepted", command="hover", source="console")
    assert tl.events("motion_disarmed", reason="operator_hover")
    # Drop the hand, show go again: it moves.
    tl.run(0.5, None)
    assert tl.arm_and_move("go").motion == (-SPEED, 0.0, 0.0, 0.0)


@pytest.mark.parametrize("command", ["hover", "land"])
def test_requests_on_the_ground_are_refused_and_never_take_off(command: str) -> None:
    tl = Timeline()
    tl.run(0.5)
    tl.pilot.feed(OperatorRequest(command), tl.now)  # type: ignore[arg-type]
    ds = tl.run(1.0)
    assert not any(d.intent.airborne for d in ds)
    refused = tl.events("command_rejected", command=command, source="console")
    assert len(refused) == 1 and refused[0].fields["reason"] == "not_flying"
    assert not tl.events("command_accepted")


def test_requests_before_navdata_are_refused() -> None:
    tl = Timeline()
    tl.pilot.feed(OperatorRequest("land"), tl.now)
    d = tl.pilot.poll(tl.now)
    assert not d.ready and not d.intent.airborne
    assert [e.fields["reason"] for e in d.log if e.event == "command_rejected"] == ["not_flying"]


def test_hover_while_landing_is_refused_as_latched() -> None:
    tl = flying_timeline()
    tl.run(0.5, "fist")
    tl.run_until(lambda d: d.phase == "landing", 3.0, "fist")
    tl.pilot.feed(OperatorRequest("hover"), tl.now)
    tl.pilot.feed(OperatorRequest("land"), tl.now)
    tl.tick()
    reasons = [e.fields["reason"] for e in tl.events("command_rejected", source="console")]
    assert reasons == ["landing_latched", "landing_latched"]


def test_take_off_cannot_be_requested() -> None:
    tl = Timeline()
    tl.run(0.5)
    with pytest.raises(ControlInputError, match="hover or land"):
        tl.pilot.feed(OperatorRequest("takeoff"), tl.now)  # type: ignore[arg-type]
    assert not any(d.intent.airborne for d in tl.run(0.5))
