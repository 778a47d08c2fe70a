"""ActiveFaults bookkeeping and probabilities, in virtual time."""

from __future__ import annotations

import math

import pytest
from pydantic import ValidationError

from gesture_daemon.sim.faults import (
    ActiveFaults,
    AtLoss,
    Battery,
    Latency,
    Motors,
    NavdataBlackout,
    NavdataLoss,
    Reboot,
    VideoCorrupt,
    Wind,
)


def test_lasting_faults_expire_and_one_shots_are_not_kept() -> None:
    f = ActiveFaults()
    f.start(NavdataBlackout(duration=1.0), 10.0)
    f.start(Motors(), 10.0)
    f.start(Battery(level_pct=10), 10.0)
    assert f.drop_navdata() and f.motor_fault()
    assert f.expire(10.9) == []
    ended = f.expire(11.0)
    assert [type(e) for e in ended] == [NavdataBlackout]
    assert not f.drop_navdata() and f.motor_fault()
    assert [type(e) for e in f.active()] == [Motors]
    assert f.clear() and not f.motor_fault()


def test_loss_rates_are_about_right() -> None:
    f = ActiveFaults(seed=1)
    f.start(AtLoss(percent=30), 0.0)
    lost = sum(f.drop_at() for _ in range(5000))
    assert 1300 < lost < 1700
    f.start(NavdataLoss(percent=0), 0.0)
    assert not any(f.drop_navdata() for _ in range(100))


def test_latency_per_channel_with_jitter() -> None:
    f = ActiveFaults(seed=2)
    assert f.delay_s("at") == 0.0
    f.start(Latency(channel="navdata", latency_ms=100, jitter_ms=50), 0.0)
    delays = [f.delay_s("navdata") for _ in range(200)]
    assert min(delays) >= 0.1 and max(delays) <= 0.15 and max(delays) - min(delays) > 0.03
    assert f.delay_s("at") == 0.0
    f.start(Latency(channel="all", latency_ms=20), 0.0)
    assert f.delay_s("at") == pytest.approx(0.02)


def test_winds_add_up() -> None:
    f = ActiveFaults()
    f.start(Wind(speed_m_s=2.0, direction_deg=90), 0.0)
    f.start(Wind(speed_m_s=1.0, direction_deg=0), 0.0)
    wx, wy = f.wind_m_s()
    assert wx == pytest.approx(2.0) and wy == pytest.approx(1.0)
    assert math.hypot(wx, wy) == pytest.approx(math.sqrt(5))


def test_video_corruption_modes() -> None:
    frame = b"PaVE" + b"\x02\x04" + (64).to_bytes(2, "little") + bytes(56) + bytes(range(256)) * 4
    f = ActiveFaults(seed=3)
    assert f.corrupt_video(frame) is frame
    f.start(VideoCorrupt(mode="header"), 0.0)
    bad = f.corrupt_video(frame)
    assert bad[:4] != b"PaVE" and bad[4:] == frame[4:]
    f.clear()
    f.start(VideoCorrupt(mode="payload"), 0.0)
    bad = f.corrupt_video(frame)
    assert bad[:72] == frame[:72] and bad != frame and len(bad) == len(frame)


def test_reboot_has_a_default_downtime_and_models_are_strict() -> None:
    assert Reboot().duration == 2.0
    with pytest.raises(ValidationError):
        AtLoss(percent=101)
    with pytest.raises(ValidationError):
        Wind(speed_m_s=1, gust=3)  # type: ignore[call-arg]
