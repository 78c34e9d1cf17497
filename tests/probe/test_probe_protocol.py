"""INC ASCII v1: the formats.md sentence, every kind of bad input, and a property test."""

from __future__ import annotations

import random

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from app.probe.protocol import PROTOCOLS, IncAsciiV1, Protocol, RateMeter, inc_checksum, make_protocol

EXAMPLE = b"$INC,17,-1203,-18344,13020,-7712,-10874,12601,23.41*6F\r\n"


def sentence(seq: int, raw=(1, -2, 3, -4, 5, -6), temp: float = 21.5) -> bytes:
    return IncAsciiV1().encode(seq, raw, temp)


def with_checksum(body: bytes) -> bytes:
    return b"$" + body + b"*%02X\r\n" % inc_checksum(body)


def test_the_formats_md_example_decodes():
    p = IncAsciiV1()
    (f,) = p.feed(EXAMPLE, 1.5)
    assert f.seq == 17
    assert f.raw == (-1203, -18344, 13020, -7712, -10874, 12601)
    assert f.temp_c == pytest.approx(23.41)
    assert f.t == 1.5
    assert p.counters.frames == 1 and p.counters.rejected_total == 0


def test_checksum_is_case_insensitive_and_cr_optional():
    p = IncAsciiV1()
    frames = p.feed(EXAMPLE.replace(b"*6F", b"*6f") + EXAMPLE.replace(b"\r\n", b"\n"), 0.0)
    assert len(frames) == 2


def test_encode_round_trips():
    p = IncAsciiV1()
    s = sentence(65535, (32767, -32768, 0, 1, -1, 12345), -12.25)
    (f,) = p.feed(s, 0.0)
    assert (f.seq, f.raw, f.temp_c) == (65535, (32767, -32768, 0, 1, -1, 12345), -12.25)


@pytest.mark.parametrize(
    "bad, reason",
    [
        (EXAMPLE.replace(b"*6F", b"*6E"), "checksum"),
        (with_checksum(b"INC,17,1,2,3,4,5,6"), "format"),  # 8 fields
        (with_checksum(b"INC,17,1,2,3,4,5,6,7,20.0"), "format"),  # 10 fields
        (with_checksum(b"INC,17,1,2,x3,4,5,6,20.0"), "format"),  # non-numeric
        (with_checksum(b"INC,17,1,2,+3,4,5,6,20.0"), "format"),  # a sign is not decimal
        (with_checksum(b"INC,17,1,2,3,4,5,6,nan"), "format"),
        (with_checksum(b"INC,17,1,2, 3,4,5,6,20.0"), "format"),
        (with_checksum(b"INC,17,1_0,2,3,4,5,6,20.0"), "format"),
        (with_checksum(b"XYZ,17,1,2,3,4,5,6,20.0"), "format"),  # another talker
        (with_checksum(b"INC,65536,1,2,3,4,5,6,20.0"), "range"),
        (with_checksum(b"INC,1,1,2,3,4,5,40000,20.0"), "range"),
        (with_checksum(b"INC,1,-32769,2,3,4,5,6,20.0"), "range"),
        (with_checksum(b"INC,1,1,2,3,4,5,6,999.0"), "range"),
        (b"$INC,17,-1203,-18344,13020,-77\xff\xfe,-10874,12601,23.41*6F\r\n", "checksum"),
        (b"$INC,17,-1203,-18344\r\n", "format"),  # truncated
        (b"$INC,17,-1203,-18344,13020,-7712,-10874,12601,23.41*6\r\n", "format"),
        (b"hello world\r\n", "format"),  # noise line
    ],
)
def test_each_bad_sentence_is_counted_by_reason_and_the_stream_goes_on(bad, reason):
    p = IncAsciiV1()
    frames = p.feed(sentence(1) + bad + sentence(2), 0.0)
    assert [f.seq for f in frames] == [1, 2]
    rej = p.counters.rejected
    assert rej[reason] == 1, rej
    assert p.counters.rejected_total == 1


def test_non_utf8_with_a_matching_checksum_is_a_format_error():
    p = IncAsciiV1()
    assert p.feed(with_checksum(b"INC,1,\xff\xfe,2,3,4,5,6,20.0"), 0.0) == []
    assert p.counters.rejected["format"] == 1


def test_a_dollar_starts_a_new_sentence_so_a_truncated_one_does_not_eat_the_next():
    p = IncAsciiV1()
    frames = p.feed(b"\x00\x13garbage$INC,3,1,2" + sentence(4) + b"$INC," + sentence(5), 0.0)
    assert [f.seq for f in frames] == [4, 5]
    assert p.counters.rejected["format"] == 3  # the garbage, the truncated one, "$INC,"


def test_sentences_split_at_every_byte_boundary():
    data = b"".join(sentence(i) for i in range(5))
    p = IncAsciiV1()
    frames = [f for b in data for f in p.feed(bytes([b]), 0.0)]
    assert [f.seq for f in frames] == list(range(5))
    assert p.counters.rejected_total == 0


def test_an_over_long_line_is_dropped_without_buffering_it():
    p = IncAsciiV1()
    p.feed(sentence(1), 0.0)
    for _ in range(1000):  # 1 MB without a line end
        p.feed(b"A" * 1000, 0.0)
        assert len(p._pending) <= IncAsciiV1.MAX_LINE
    frames = p.feed(b"tail\r\n" + sentence(2), 0.0)
    assert [f.seq for f in frames] == [2]
    assert p.counters.rejected["overlong"] == 1
    assert p.counters.rejected_total == 1


def test_an_over_long_line_ended_by_a_new_sentence_recovers_it():
    p = IncAsciiV1()
    p.feed(b"$INC," + b"9" * 400, 0.0)
    assert [f.seq for f in p.feed(sentence(7), 0.0)] == [7]
    assert p.counters.rejected["overlong"] == 1


def test_sequence_gaps_count_lost_frames_across_the_wrap():
    p = IncAsciiV1()
    seqs = [65533, 65534, 65535, 0, 1, 5, 6, 6, 2]  # +3 lost (2, 3, 4), a repeat, a step back
    p.feed(b"".join(sentence(s) for s in seqs), 0.0)
    assert p.counters.frames == len(seqs)
    assert p.counters.lost == 3
    assert p.counters.seq_backwards == 2


def test_reset_drops_partial_input_but_keeps_counters():
    p = IncAsciiV1()
    p.feed(sentence(1) + b"$INC,2,1,2,3", 0.0)
    p.reset()
    assert [f.seq for f in p.feed(b",4,5,6,20.0*00\r\n" + sentence(2), 0.0)] == [2]
    assert p.counters.frames == 2


def test_rate_meter_measures_frames_per_second():
    p = IncAsciiV1()
    for k in range(100):
        p.feed(sentence(k), k / 25.0)
    assert p.counters.snapshot()["rate_hz"] == pytest.approx(25.0, rel=0.05)
    m = RateMeter(2.0)
    m.add(0.0, 1)
    assert m.rate(10.0) == 0.0  # nothing in the last two seconds


def test_sentence_sink_sees_valid_and_rejected_sentences():
    seen = []
    p = IncAsciiV1()
    p.sentence_sink = lambda t, s, f: seen.append((s, f is not None))
    bad = EXAMPLE.replace(b"*6F", b"*00")
    p.feed(sentence(1) + bad + b"noise\n", 0.0)
    assert seen == [(sentence(1)[:-2], True), (bad[:-2], False)]


def test_protocol_registry_and_interface():
    assert isinstance(make_protocol("INC ASCII v1"), IncAsciiV1)
    assert issubclass(PROTOCOLS["INC ASCII v1"], Protocol)
    with pytest.raises(KeyError, match="unknown protocol"):
        make_protocol("NOPE")


def test_random_bytes_never_crash_and_are_all_rejected():
    rng = random.Random(5)
    p = IncAsciiV1()
    for _ in range(200):
        assert p.feed(bytes(rng.randrange(256) for _ in range(rng.randrange(200))), 0.0) == []
    assert p.counters.frames == 0
    assert p.counters.rejected_total > 0


# -- property: every valid sentence, and only those, comes out ------------------------------

raw_values = st.tuples(*[st.integers(-32768, 32767)] * 6)
valid = st.builds(
    lambda s, r, t: (s, r, t), st.integers(0, 65535), raw_values, st.integers(-4000, 12000).map(lambda v: v / 100)
)
# noise may hold anything but '*': without one no noise can complete a checksum, so the
# only sentences that can be valid are the ones the test put in
noise = st.one_of(
    st.binary(max_size=60).map(lambda b: b.replace(b"*", b"")),
    valid.map(lambda v: sentence(v[0], v[1], v[2])).flatmap(
        lambda s: st.integers(1, s.index(b"*") - 1).map(lambda k: s[:k])
    ),  # truncated
    valid.map(lambda v: sentence(v[0], v[1], v[2])[:-4] + b"ZZ\r\n"),  # broken checksum
    st.just(b"\n" + b"Q" * 300),  # over-long
)


@settings(max_examples=300, deadline=None)
@given(
    st.lists(st.one_of(valid.map(lambda v: ("v", v)), noise.map(lambda n: ("n", n))), max_size=30),
    st.lists(st.integers(1, 64), min_size=1, max_size=20),
)
def test_valid_sentences_and_only_those_come_out(pieces, cuts):
    stream = b"".join(sentence(*x) if kind == "v" else x for kind, x in pieces)
    expected = [(v[0], v[1], v[2]) for kind, v in pieces if kind == "v"]
    p = IncAsciiV1()
    out = []
    pos, k = 0, 0
    while pos < len(stream):  # arbitrary chunking, as a port delivers it
        n = cuts[k % len(cuts)]
        out += p.feed(stream[pos : pos + n], 0.0)
        pos, k = pos + n, k + 1
    assert [(f.seq, f.raw, f.temp_c) for f in out] == expected
    assert len(p._pending) <= IncAsciiV1.MAX_LINE
