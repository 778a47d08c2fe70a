"""H264Decoder on real libx264 streams wrapped in real PaVE frames."""

from __future__ import annotations

import asyncio
import functools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gesture_daemon.ardrone.pave import FrameType, PaveFrame, PaveParser, encode_pave
from gesture_daemon.link.h264 import DecodedFrame, H264Decoder, is_sync_point

from .videogen import EncodedFrame, encode_clip, pave_frames, sample_image


@functools.cache
def _clip() -> list[EncodedFrame]:
    return encode_clip(45, gop=15)  # IDRs at 0, 15, 30


@pytest.fixture
def clip() -> list[EncodedFrame]:
    return _clip()


def _frames(
    clip: list[EncodedFrame], header_size: int = 64, set_header_sizes: bool = True
) -> list[PaveFrame]:
    parser = PaveParser()
    out = parser.feed(b"".join(pave_frames(clip, header_size=header_size, set_header_sizes=set_header_sizes)))
    assert len(out) == len(clip)
    return out


def _close_to_source(d: DecodedFrame) -> bool:
    src = sample_image(d.frame_number)[:360]
    return float(np.abs(d.image.astype(int) - src.astype(int)).mean()) < 12.0


def test_decodes_every_frame_cropped_to_display_size(clip: list[EncodedFrame]) -> None:
    dec = H264Decoder()
    out: list[DecodedFrame] = []
    for i, f in enumerate(_frames(clip)):
        out.extend(dec.decode(f, arrival_s=100.0 + i))
    assert [d.frame_number for d in out] == list(range(45))
    assert dec.decoded == 45 and dec.errors == 0 and dec.skipped == 0
    first = out[0]
    assert first.image.shape == (360, 640, 3) and first.image.dtype == np.uint8
    assert first.image.flags.c_contiguous
    assert first.keyframe and not out[1].keyframe and out[15].keyframe
    assert first.drone_timestamp_ms == 0 and out[3].drone_timestamp_ms == 99
    assert out[7].arrival_s == 107.0
    assert all(_close_to_source(d) for d in out)
    # the 8 red rows below the display area are gone: the last row is not red
    last_row = out[5].image[-1].astype(int)
    assert last_row[:, 2].mean() - last_row[:, 1].mean() < 100


def test_drops_everything_until_the_first_idr(clip: list[EncodedFrame]) -> None:
    dec = H264Decoder()
    out: list[DecodedFrame] = []
    for f in _frames(clip)[3:]:  # join the stream mid-GOP: P-frames first
        out.extend(dec.decode(f, 0.0))
    assert dec.skipped == 12
    assert out[0].frame_number == 15 and out[0].keyframe
    assert [d.frame_number for d in out] == list(range(15, 45))
    assert all(_close_to_source(d) for d in out)


def test_sync_point_rules(clip: list[EncodedFrame]) -> None:
    frames = _frames(clip)
    assert is_sync_point(frames[0]) and not is_sync_point(frames[1])
    idr = clip[0]
    as_i_slice0 = PaveParser().feed(
        encode_pave(
            idr.data, frame_number=0, timestamp_ms=0, frame_type=FrameType.I, header1_size=idr.sps_size
        )
    )[0]
    assert is_sync_point(as_i_slice0)
    as_i_slice1 = PaveParser().feed(
        encode_pave(
            idr.data, frame_number=0, timestamp_ms=0, frame_type=FrameType.I, header1_size=27, slice_index=1
        )
    )[0]
    assert not is_sync_point(as_i_slice1)
    # a header that claims IDR without SPS (header1_size 0) over a P payload is no sync point
    fake_idr = PaveParser().feed(
        encode_pave(clip[1].data, frame_number=1, timestamp_ms=0, frame_type=FrameType.IDR)
    )[0]
    assert not is_sync_point(fake_idr)
    # but a muxer that leaves header1_size at 0 on a real IDR (SPS in band) still syncs
    assert all(is_sync_point(f) == c.keyframe for f, c in zip(_frames(clip, set_header_sizes=False), clip))


def test_68_byte_headers_decode_the_same(clip: list[EncodedFrame]) -> None:
    a, b = H264Decoder(), H264Decoder()
    out64 = [d for f in _frames(clip[:20], 64) for d in a.decode(f, 0.0)]
    out68 = [d for f in _frames(clip[:20], 68) for d in b.decode(f, 0.0)]
    assert len(out64) == len(out68) == 20
    assert all(np.array_equal(x.image, y.image) for x, y in zip(out64, out68))


def test_corrupt_packets_are_counted_and_decoding_resumes_at_the_next_idr(clip: list[EncodedFrame]) -> None:
    rng = np.random.default_rng(1)
    frames = _frames(clip)
    garbage = rng.integers(0, 256, 600, dtype=np.uint8).tobytes()
    bad = PaveParser().feed(encode_pave(garbage, frame_number=5, timestamp_ms=165, frame_type=FrameType.P))[0]
    stream = [*frames[:5], bad, *frames[6:]]
    dec = H264Decoder()
    out = [d for f in stream for d in dec.decode(f, 0.0)]
    assert dec.errors >= 1
    numbers = [d.frame_number for d in out]
    assert numbers[:5] == [0, 1, 2, 3, 4]
    # nothing between the corruption and the next IDR is shown; everything after it is
    assert not any(5 <= n < 15 for n in numbers)
    assert numbers[5:] == list(range(15, 45))
    assert dec.resets == 1
    assert all(_close_to_source(d) for d in out)


def test_a_damaged_frame_body_withholds_output_until_the_next_idr(clip: list[EncodedFrame]) -> None:
    frames = _frames(clip)
    body = bytearray(frames[16].payload)
    rng = np.random.default_rng(2)
    body[12:] = rng.integers(0, 256, len(body) - 12, dtype=np.uint8).tobytes()
    h = frames[16].header
    damaged = PaveFrame(h, bytes(body))
    dec = H264Decoder()
    out = [d for f in [*frames[:16], damaged, *frames[17:]] for d in dec.decode(f, 0.0)]
    numbers = [d.frame_number for d in out]
    assert dec.errors >= 1
    assert numbers == [*range(16), *range(30, 45)]
    assert all(_close_to_source(d) for d in out)


def test_backlog_skips_to_the_newest_sync_point(clip: list[EncodedFrame]) -> None:
    frames = _frames(clip)
    dec = H264Decoder()
    dec.decode(frames[0], 0.0)
    backlog = [(f, float(i)) for i, f in enumerate(frames[1:41], start=1)]
    out = dec.decode_backlog(backlog)
    assert [d.frame_number for d in out] == list(range(30, 41))
    assert dec.skipped == 29
    assert out[0].keyframe and out[0].arrival_s == 30.0
    assert all(_close_to_source(d) for d in out)


def test_backlog_without_sync_point_decodes_everything(clip: list[EncodedFrame]) -> None:
    frames = _frames(clip)
    dec = H264Decoder()
    dec.decode(frames[15], 0.0)
    out = dec.decode_backlog([(f, 0.0) for f in frames[16:25]])
    assert [d.frame_number for d in out] == list(range(16, 25))
    assert dec.skipped == 0


def test_backlog_before_any_idr_still_finds_it(clip: list[EncodedFrame]) -> None:
    frames = _frames(clip)
    dec = H264Decoder()
    out = dec.decode_backlog([(f, 0.0) for f in frames[5:20]])
    assert [d.frame_number for d in out] == list(range(15, 20))
    assert dec.skipped == 10


async def test_decode_from_a_worker_thread(clip: list[EncodedFrame]) -> None:
    frames = _frames(clip)
    dec = H264Decoder()
    results = [await asyncio.to_thread(dec.decode, f, 0.0) for f in frames[:10]]
    assert [d.frame_number for r in results for d in r] == list(range(10))


@settings(max_examples=60, deadline=None)
@given(payload=st.binary(max_size=3000), kind=st.sampled_from([FrameType.P, FrameType.I, FrameType.IDR]))
def test_arbitrary_payloads_never_raise(payload: bytes, kind: FrameType) -> None:
    frames = _frames(_clip()[:16])
    dec = H264Decoder()
    dec.decode(frames[0], 0.0)
    junk = PaveParser().feed(
        encode_pave(payload, frame_number=1, timestamp_ms=0, frame_type=kind, header1_size=9)
    )
    for d in dec.decode(junk[0], 0.0):
        assert d.image.shape == (360, 640, 3)
    # the decoder still works at the next IDR
    assert [d.frame_number for d in dec.decode(frames[15], 0.0)] == [15]


def _split_headers(clip: list[EncodedFrame]) -> list[PaveFrame]:
    """The stream as firmware that sends SPS/PPS in their own HEADERS frame before each IDR."""
    blobs: list[bytes] = []
    for n, c in enumerate(clip):
        if c.keyframe:
            cut = c.sps_size + c.pps_size
            blobs.append(
                encode_pave(c.data[:cut], frame_number=n, timestamp_ms=0, frame_type=FrameType.HEADERS)
            )
            blobs.append(encode_pave(c.data[cut:], frame_number=n, timestamp_ms=0, frame_type=FrameType.IDR))
        else:
            blobs.append(encode_pave(c.data, frame_number=n, timestamp_ms=0, frame_type=FrameType.P))
    return PaveParser().feed(b"".join(blobs))


def test_separate_headers_frames_start_decoding(clip: list[EncodedFrame]) -> None:
    frames = _split_headers(clip)
    assert not is_sync_point(frames[1])  # the bare IDR slice alone is no sync point
    dec = H264Decoder()
    out = [d for f in frames[5:] for d in dec.decode(f, 0.0)]  # join mid-GOP
    assert [d.frame_number for d in out] == list(range(15, 45))
    assert out[0].keyframe and all(_close_to_source(d) for d in out)


def test_backlog_keeps_the_headers_frame_of_the_newest_idr(clip: list[EncodedFrame]) -> None:
    frames = _split_headers(clip)
    dec = H264Decoder()
    backlog = [(f, 0.0) for f in frames[3:40]]  # 37 PaVE frames: P3.., H15, I15, .., H30, I30, .., P36
    out = dec.decode_backlog(backlog)
    assert [d.frame_number for d in out] == list(range(30, 37))
    assert dec.skipped == 29  # everything before H30
    assert all(_close_to_source(d) for d in out)
