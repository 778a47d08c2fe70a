"""The one Annex-B scan: start codes of both lengths, types, units cut whole."""

from __future__ import annotations

from gesture_daemon.annexb import nal_spans, nal_types, split_nals, start_code_at

SPS, PPS, IDR = b"\x67\x42\x00\x1e", b"\x68\xce", b"\x65\x88\x84\x00\x00\x03\x01"
STREAM = b"\x00\x00\x00\x01" + SPS + b"\x00\x00\x01" + PPS + b"\x00\x00\x00\x01" + IDR


def test_types_of_units_after_three_and_four_byte_start_codes() -> None:
    assert nal_types(STREAM) == (7, 8, 5)
    assert nal_types(STREAM, limit=2) == (7, 8)
    assert nal_types(b"junk" + STREAM) == (7, 8, 5)  # bytes before the first start code: no unit
    assert nal_types(b"\x00\x00\x01") == ()  # a start code at the very end holds no unit


def test_a_four_byte_start_code_is_not_the_previous_units_last_byte() -> None:
    spans = list(nal_spans(STREAM))
    assert [(s.start, s.header) for s in spans] == [(0, 4), (8, 11), (13, 17)]
    assert [STREAM[s.start : s.end] for s in spans] == [
        b"\x00\x00\x00\x01" + SPS,
        b"\x00\x00\x01" + PPS,
        b"\x00\x00\x00\x01" + IDR,
    ]
    # an emulation-prevented 00 00 03 inside the IDR is no start code
    assert spans[-1].end == len(STREAM)


def test_split_gives_each_unit_a_four_byte_start_code() -> None:
    assert split_nals(STREAM) == [b"\x00\x00\x00\x01" + n for n in (SPS, PPS, IDR)]
    assert (start_code_at(STREAM, 0), start_code_at(STREAM, 8), start_code_at(STREAM, 9)) == (4, 3, 0)
