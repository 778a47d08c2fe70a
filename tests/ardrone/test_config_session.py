"""ConfigSession: the CONFIG → ACK → CTRL 5,0 → ACK cleared handshake, played as timelines."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gesture_daemon.ardrone import at
from gesture_daemon.ardrone.config_session import ConfigFailure, ConfigPhase, ConfigSession
from gesture_daemon.ardrone.errors import CommandValueError

CTRL5 = at.ctrl(at.CTRL_ACK)
IDS = at.config_ids("11111111", "22222222", "33333333")


def session(**kw: float) -> ConfigSession:
    return ConfigSession("11111111", "22222222", "33333333", **kw)  # type: ignore[arg-type]


def test_one_key_full_handshake() -> None:
    s = session()
    s.submit("general:navdata_demo", True)
    assert s.poll(0.0, False) == [at.config("general:navdata_demo", True)]
    assert s.phase is ConfigPhase.WAIT_ACK and s.in_flight == "general:navdata_demo"
    assert s.poll(0.1, False) == []  # waiting for the ACK
    assert s.poll(0.2, True) == [CTRL5]
    assert s.done == ["general:navdata_demo"]
    assert s.phase is ConfigPhase.WAIT_CLEAR and not s.idle
    assert s.poll(0.25, True) == []  # bit 6 still set: wait
    assert s.poll(0.3, False) == []
    assert s.idle and s.failed == []


def test_one_config_in_flight_and_next_only_after_ack_cleared() -> None:
    s = session()
    for i in range(3):
        s.submit(f"control:key{i}", i)
    sent: list[at.AtCommand] = []
    timeline = [
        (0.0, False),
        (0.05, False),
        (0.1, True),
        (0.15, True),
        (0.2, False),
        (0.3, True),
        (0.4, False),
    ]
    for now, ack in timeline:
        sent.extend(s.poll(now, ack))
    assert sent == [
        at.config("control:key0", 0),
        CTRL5,
        at.config("control:key1", 1),  # only once the ACK bit cleared
        CTRL5,
        at.config("control:key2", 2),
    ]
    assert s.done == ["control:key0", "control:key1"]
    assert s.pending == 0 and s.in_flight == "control:key2"


def test_stale_ack_cleared_before_first_config() -> None:
    s = session()
    s.submit("general:navdata_demo", True)
    assert s.poll(0.0, True) == [CTRL5]  # bit 6 already set (forum capture 0x4F800C50)
    assert s.phase is ConfigPhase.CLEARING_STALE
    assert s.poll(0.1, True) == []
    assert s.poll(0.2, False) == [at.config("general:navdata_demo", True)]
    assert s.done == []  # the stale ACK did not count as ours
    assert s.poll(0.3, True) == [CTRL5]
    assert s.done == ["general:navdata_demo"]


def test_scoped_key_gets_config_ids_immediately_before() -> None:
    s = session()
    s.submit("video:video_codec", 131, scoped=True)
    s.submit("general:navdata_demo", False)
    first = s.poll(0.0, False)
    assert first == [IDS, at.config("video:video_codec", 131)]
    data = at.AtEncoder().encode(first, 0.0)
    assert data == [
        b'AT*CONFIG_IDS=1,"11111111","22222222","33333333"\rAT*CONFIG=2,"video:video_codec","131"\r'
    ]
    s.poll(0.1, True)
    assert s.poll(0.2, False) == [at.config("general:navdata_demo", False)]  # unscoped: no CONFIG_IDS


def test_timeout_retries_then_fails_with_reason() -> None:
    s = session(ack_timeout_s=0.5, max_attempts=3)
    s.submit("control:outdoor", True)
    s.submit("control:altitude_max", 3000)
    cfg = at.config("control:outdoor", True)
    assert s.poll(0.0, False) == [cfg]
    assert s.poll(0.49, False) == []
    assert s.poll(0.5, False) == [cfg]  # retry 2
    assert s.poll(1.0, False) == [cfg]  # retry 3
    # attempts exhausted: fail and go straight on to the next key
    assert s.poll(1.5, False) == [at.config("control:altitude_max", 3000)]
    assert s.failed == [ConfigFailure("control:outdoor", "no_ack")]
    assert s.in_flight == "control:altitude_max"


def test_scoped_retry_resends_the_pair() -> None:
    s = session(ack_timeout_s=0.5)
    s.submit("video:video_channel", 0, scoped=True)
    pair = [IDS, at.config("video:video_channel", 0)]
    assert s.poll(0.0, False) == pair
    assert s.poll(0.6, False) == pair


def test_lost_ctrl5_is_resent_then_given_up_bounded() -> None:
    s = session(ack_timeout_s=0.5, max_attempts=2)
    s.submit("control:key0", 0)
    s.submit("control:key1", 1)
    s.poll(0.0, False)
    assert s.poll(0.1, True) == [CTRL5]
    assert s.poll(0.6, True) == [CTRL5]  # lost: resend (node-ar-drone's bug was to send it once)
    # attempts exhausted; the next key starts by clearing the still-set ACK
    assert s.poll(1.1, True) == [CTRL5]
    assert s.phase is ConfigPhase.CLEARING_STALE
    assert s.poll(1.2, False) == [at.config("control:key1", 1)]
    assert s.done == ["control:key0"]


def test_stuck_ack_fails_key_and_queue_drains() -> None:
    s = session(ack_timeout_s=0.5, max_attempts=2)
    s.submit("control:key0", 0)
    s.submit("control:key1", 1)
    now, sent = 0.0, []
    while now < 5.0:
        sent.extend(s.poll(now, True))
        now += 0.1
    assert s.failed == [
        ConfigFailure("control:key0", "ack_stuck"),
        ConfigFailure("control:key1", "ack_stuck"),
    ]
    assert all(c == CTRL5 for c in sent)
    assert 4 <= len(sent) <= 6  # bounded: one per timeout
    assert s.idle


def test_queue_bounded() -> None:
    s = session(max_pending=2)
    assert s.submit("a:a", 1) and s.submit("a:b", 2)
    assert not s.submit("a:c", 3)
    assert s.failed == [ConfigFailure("a:c", "queue_full")]


def test_reset_fails_in_flight_and_queued() -> None:
    s = session()
    s.submit("a:a", 1)
    s.submit("a:b", 2)
    s.poll(0.0, False)
    s.reset()
    assert [f.key for f in s.failed] == ["a:a", "a:b"] and all(f.reason == "reset" for f in s.failed)
    assert s.idle and s.poll(1.0, False) == []


def test_submit_validates_now() -> None:
    s = session()
    with pytest.raises(CommandValueError):
        s.submit("nokey", 1)
    with pytest.raises(CommandValueError):
        s.submit("a:b", 'x"y')
    with pytest.raises(CommandValueError):
        ConfigSession("", "p", "a")


def test_results_bounded() -> None:
    s = ConfigSession(max_results=3, max_pending=10)
    now = 0.0
    for i in range(6):
        s.submit(f"a:k{i}", i)
    for _ in range(6):
        s.poll(now, False)
        s.poll(now + 0.01, True)
        now += 0.02
    s.poll(now, False)
    assert s.done == ["a:k3", "a:k4", "a:k5"]


# ------------------------------------------------------------------------- against a lossy drone


class HandshakeDrone:
    """The drone's side, as SDK 2.0 behaves: CONFIG sets bit 6, CTRL 5,0 clears it; links may lose datagrams."""

    def __init__(self, losses: list[bool], stale_ack: bool) -> None:
        self.ack = stale_ack
        self.applied: list[str] = []
        self.ids_before: list[bool] = []
        self._losses = iter(losses)

    def receive(self, cmds: list[at.AtCommand]) -> None:
        if not cmds or next(self._losses, False):
            return  # the whole datagram was lost
        for i, c in enumerate(cmds):
            if c.name == "CONFIG":
                self.applied.append(str(c.args[0]))
                self.ids_before.append(i > 0 and cmds[i - 1].name == "CONFIG_IDS")
                self.ack = True
            elif c.name == "CTRL" and c.args[0] == at.CTRL_ACK:
                self.ack = False


@settings(max_examples=150, deadline=None)
@given(
    st.lists(st.booleans(), min_size=1, max_size=8),
    st.lists(st.booleans(), max_size=60),
    st.booleans(),
)
def test_handshake_against_lossy_drone(scoped: list[bool], losses: list[bool], stale_ack: bool) -> None:
    s = ConfigSession("11111111", "22222222", "33333333", ack_timeout_s=0.3, max_attempts=3)
    keys = [f"video:k{i}" for i in range(len(scoped))]
    for key, sc in zip(keys, scoped):
        s.submit(key, 1, scoped=sc)
    drone = HandshakeDrone(losses, stale_ack)
    now, configs_in_flight = 0.0, 0
    while now < 60.0 and not s.idle:
        cmds = s.poll(now, drone.ack)
        n_config = sum(c.name == "CONFIG" for c in cmds)
        assert n_config <= 1
        if n_config:
            assert not drone.ack  # a CONFIG never goes out while bit 6 is set
            configs_in_flight += 1
        drone.receive(cmds)
        now += 0.033
    assert s.idle
    done, failed = s.done, [f.key for f in s.failed]
    assert sorted(done + failed) == sorted(keys)  # every key accounted for exactly once
    assert set(done) <= set(drone.applied)  # done only when the drone really got it
    for key, sc in zip(drone.applied, drone.ids_before):
        assert sc == scoped[keys.index(key)]  # CONFIG_IDS right before exactly the scoped keys
    if not any(losses):
        assert done == keys and failed == []
