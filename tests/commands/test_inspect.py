"""``gesture-daemon inspect navdata|video`` on capture files built with the real encoders."""

from __future__ import annotations

import json
from pathlib import Path

import cv2
import numpy as np
import pytest
from link.videogen import encode_clip, pave_frames, sample_image

from gesture_daemon.ardrone.navdata import STATE_FLAG_NAMES, Demo, encode_demo, encode_navdata, encode_time
from gesture_daemon.cli import main

LANDED = 2
HOVERING = 4


def _demo(major: int, minor: int = 0) -> bytes:
    return encode_demo(
        Demo(
            ctrl_state=major,
            ctrl_minor=minor,
            battery_pct=64,
            theta_mdeg=-1500.0,
            phi_mdeg=2250.0,
            psi_mdeg=-90000.0,
            altitude_mm=1234,
            vx_mm_s=12.5,
            vy_mm_s=-3.0,
            vz_mm_s=0.0,
        )
    )


def _navdata_file(tmp_path: Path) -> Path:
    bootstrap = encode_navdata((1 << 11) | (1 << 6), 1, 0, [])
    demo = encode_navdata((1 << 10) | (1 << 0), 2, 1, [(0, _demo(HOVERING, 1)), (1, encode_time(3.25))])
    landed = encode_navdata((1 << 10) | (1 << 31), 3, 0, [(0, _demo(LANDED))])
    broken = bytearray(encode_navdata(0, 4, 0, [(0, _demo(LANDED))]))
    broken[-1] ^= 0x55  # bad checksum: reported, fields not trusted
    f = tmp_path / "nav.bin"
    f.write_bytes(bootstrap + demo + landed + bytes(broken))
    return f


def test_inspect_navdata_prints_one_json_object_per_packet(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["inspect", "navdata", str(_navdata_file(tmp_path))]) == 0
    lines = capsys.readouterr().out.splitlines()
    packets = [json.loads(line) for line in lines]
    assert [p["sequence"] for p in packets] == [1, 2, 3, 4]
    boot, demo, landed, broken = packets
    assert list(boot["state"]) == list(STATE_FLAG_NAMES)
    assert len(boot["state"]) == 32
    assert boot["state"]["navdata_bootstrap"] and boot["state"]["command_ack"]
    assert not boot["state"]["flying"]
    assert boot["options"] == [{"tag": 65535, "name": "checksum", "size": 8}]
    assert "demo" not in boot and "time_s" not in boot
    assert demo["vision_flag"] == 1 and demo["checksum_ok"]
    assert demo["state"]["flying"] and demo["state"]["navdata_demo"]
    assert [o["name"] for o in demo["options"]] == ["demo", "time", "checksum"]
    assert demo["options"][0] == {"tag": 0, "name": "demo", "size": 148}
    d = demo["demo"]
    assert d["ctrl_state"] == "HOVERING" and d["ctrl_minor"] == 1
    assert d["battery_percent"] == 64
    assert (d["theta_deg"], d["phi_deg"], d["psi_deg"]) == (-1.5, 2.25, -90.0)
    assert d["altitude_m"] == 1.234
    assert (d["vx_mm_s"], d["vy_mm_s"], d["vz_mm_s"]) == (12.5, -3.0, 0.0)
    assert demo["time_s"] == 3.25
    assert landed["demo"]["ctrl_state"] == "LANDED" and landed["state"]["emergency"]
    assert not broken["checksum_ok"] and "demo" not in broken


def test_inspect_navdata_skips_garbage_between_packets(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    f = tmp_path / "nav.bin"
    f.write_bytes(b"junk" + encode_navdata(0, 9, 0, []) + b"\x01\x02")
    assert main(["inspect", "navdata", str(f)]) == 0
    out = capsys.readouterr()
    assert [json.loads(x)["sequence"] for x in out.out.splitlines()] == [9]
    assert "garbage" in out.err or "trailing" in out.err


def _video_file(tmp_path: Path) -> tuple[Path, int]:
    clip = encode_clip(40, gop=15)
    first = pave_frames(clip[:20], header_size=64)
    second = pave_frames(clip[20:], header_size=68, first_number=20)
    stream = b"".join(first[:3]) + b"\x00garbage" * 10 + b"".join(first[3:]) + b"".join(second)
    f = tmp_path / "video.bin"
    f.write_bytes(stream)
    return f, len(clip)


def test_inspect_video_summary_with_64_and_68_byte_headers(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    f, n = _video_file(tmp_path)
    frames_dir = tmp_path / "frames"
    assert main(["inspect", "video", str(f), "--frames", str(frames_dir)]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["pave_frames"] == n == 40
    assert summary["decoded_frames"] == 40
    assert summary["idr_frames"] == 3  # frames 0, 15, 30
    assert (summary["width"], summary["height"]) == (640, 360)
    assert summary["header_sizes"] == [64, 68]
    assert summary["decode_errors"] == 0
    assert summary["resyncs"] == 1
    pngs = sorted(p.name for p in frames_dir.iterdir())
    assert pngs == [f"frame_{i:06d}.png" for i in range(40)]
    img = cv2.imread(str(frames_dir / "frame_000007.png"))
    assert img is not None
    assert img.shape == (360, 640, 3)
    src = sample_image(7)[:360]
    assert float(np.abs(img.astype(int) - src.astype(int)).mean()) < 12.0


def test_inspect_video_joining_mid_gop_skips_until_idr(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    clip = encode_clip(20, gop=15)
    f = tmp_path / "late.bin"
    f.write_bytes(b"".join(pave_frames(clip)[4:]))
    assert main(["inspect", "video", str(f)]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["pave_frames"] == 16
    assert summary["decoded_frames"] == 5  # 15..19
    assert summary["skipped_frames"] == 11
    assert summary["idr_frames"] == 1


@pytest.mark.parametrize("kind", ["navdata", "video"])
@pytest.mark.parametrize("content", [None, b"", b"\x00\x01 not a capture at all " * 50])
def test_bad_files_exit_2_with_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], kind: str, content: bytes | None
) -> None:
    f = tmp_path / "capture.bin"
    if content is not None:
        f.write_bytes(content)
    assert main(["inspect", kind, str(f)]) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err
    lines = err.strip().splitlines()
    assert len(lines) == 1
    assert lines[0].startswith("gesture-daemon inspect:") and str(f) in lines[0]


def test_directory_instead_of_file_exits_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["inspect", "navdata", str(tmp_path)]) == 2
    assert "is a directory" in capsys.readouterr().err
