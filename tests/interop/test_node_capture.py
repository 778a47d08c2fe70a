"""``inspect navdata`` on node-ar-drone's real navdata capture prints what is on the wire, unrounded.

The capture is ``test/fixtures/navdata.bin`` of the pinned node-ar-drone package (installed by
``npm ci`` as for the interop flight). The expected values are read from the packet's bytes here with
``struct`` and printed by numpy's float32 (its shortest round-tripping decimal), not by our code.
"""

from __future__ import annotations

import json
import struct
from decimal import Decimal
from pathlib import Path

import numpy as np
import pytest

from gesture_daemon.cli import main

from .test_node_ar_drone import INTEROP_DIR, _node

HEADER_SIZE = 16  # magic, state, sequence, vision flag
OPTION_HEADER_SIZE = 4  # tag, size
DEMO_LAYOUT = "<IIfffifff"  # ctrl_state, battery, theta, phi, psi (mdeg), altitude (mm), vx, vy, vz (mm/s)


def _capture() -> Path:
    _node()  # installs node-ar-drone from package-lock.json when missing
    path = INTEROP_DIR / "node_modules" / "ar-drone" / "test" / "fixtures" / "navdata.bin"
    assert path.is_file(), f"node-ar-drone's navdata capture is missing: {path}"
    return path


def test_inspect_navdata_prints_the_demo_floats_at_full_precision(
    capsys: pytest.CaptureFixture[str],
) -> None:
    path = _capture()
    raw = path.read_bytes()
    tag, _size = struct.unpack_from("<HH", raw, HEADER_SIZE)
    assert tag == 0, "the capture's first option is the demo option"
    fields = struct.unpack_from(DEMO_LAYOUT, raw, HEADER_SIZE + OPTION_HEADER_SIZE)
    theta, phi, psi, altitude_mm, vx, vy, vz = fields[2:]

    assert main(["inspect", "navdata", str(path)]) == 0
    demo = json.loads(capsys.readouterr().out.splitlines()[0])["demo"]

    for key, wire in (("vx_mm_s", vx), ("vy_mm_s", vy), ("vz_mm_s", vz)):
        printed = demo[key]
        assert struct.pack("<f", printed) == struct.pack("<f", wire), key  # the same float32
        assert repr(printed) == str(np.float32(wire)), key  # and its shortest decimal, no rounding
    # the example: 0.0585... and -0.8817... mm/s, which used to print as 0.1 and -0.9
    assert 0.0585 < demo["vx_mm_s"] < 0.0586 and repr(demo["vx_mm_s"]) != "0.1"
    assert -0.8818 < demo["vy_mm_s"] < -0.8817
    for key, wire in (("theta_deg", theta), ("phi_deg", phi), ("psi_deg", psi)):
        # degrees are the float32 millidegrees with the decimal point moved, exactly
        assert Decimal(repr(demo[key])) == Decimal(str(np.float32(wire))).scaleb(-3), key
    assert demo["altitude_m"] == altitude_mm / 1000
