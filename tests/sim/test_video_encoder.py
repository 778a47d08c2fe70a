"""The libx264 encoder set up like the drone's live stream, checked by decoding with PyAV."""

from __future__ import annotations

import av
import numpy as np

from gesture_daemon.sim.video_encoder import (
    H264_360P,
    H264_720P,
    NAL_IDR,
    NAL_PPS,
    NAL_SLICE,
    NAL_SPS,
    H264Encoder,
    mode_for_codec,
    split_nals,
)


def _picture(i: int, w: int = 640, h: int = 360) -> np.ndarray:
    img = np.zeros((h, w, 3), np.uint8)
    img[:, :, 1] = 60
    x = (i * 11) % (w - 80)
    img[100:180, x : x + 80] = (40, 200, 240)
    return img


def test_idr_every_forced_frame_with_sps_pps_in_front_and_p_frames_between() -> None:
    enc = H264Encoder()
    frames = [enc.encode(_picture(i), force_idr=i % 15 == 0) for i in range(31)]
    kinds = [f.keyframe for f in frames]
    assert [i for i, k in enumerate(kinds) if k] == [0, 15, 30]
    for f in frames:
        types = [n[4] & 0x1F for n in split_nals(f.payload)]
        if f.keyframe:
            assert types[:2] == [NAL_SPS, NAL_PPS] and NAL_IDR in types
            nals = split_nals(f.payload)
            assert (f.sps_size, f.pps_size) == (len(nals[0]), len(nals[1]))
            assert f.payload[4] == 0x67 and f.payload[5] == 66  # Baseline profile_idc
        else:
            assert set(types) == {NAL_SLICE} and f.sps_size == f.pps_size == 0
        assert 6 not in types  # no SEI
    enc.close()


def test_stream_decodes_to_the_encoded_size_in_order() -> None:
    enc = H264Encoder()
    codec = av.CodecContext.create("h264", "r")
    out = []
    for i in range(20):
        f = enc.encode(_picture(i), force_idr=i == 0)
        out += [p.to_ndarray(format="bgr24") for p in codec.decode(av.Packet(f.payload))]
    assert len(out) == 20  # zero latency: one picture out per frame in, no B-frame reordering
    assert out[0].shape == (368, 640, 3)
    # The picture content survives: the moving box is where it was drawn.
    x = (19 * 11) % (640 - 80)
    box = out[-1][110:170, x + 10 : x + 70].astype(int).mean(axis=(0, 1))
    assert box[2] > 180 and box[0] < 100
    assert out[-1][360:].max() < 40  # the 8 padding rows are black


def test_720p_mode() -> None:
    assert mode_for_codec(131) is H264_720P and mode_for_codec(129) is H264_360P
    enc = H264Encoder(H264_720P)
    f = enc.encode(_picture(0, 1280, 720), force_idr=True)
    codec = av.CodecContext.create("h264", "r")
    pics = codec.decode(av.Packet(f.payload))
    assert f.keyframe and pics[0].width == 1280 and pics[0].height == 720


def test_split_nals_handles_three_and_four_byte_start_codes() -> None:
    data = b"\x00\x00\x00\x01\x67abc\x00\x00\x01\x68de\x00\x00\x00\x01\x65fgh"
    assert split_nals(data) == [
        b"\x00\x00\x00\x01\x67abc",
        b"\x00\x00\x00\x01\x68de",
        b"\x00\x00\x00\x01\x65fgh",
    ]
