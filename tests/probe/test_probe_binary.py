"""A binary protocol of another probe family fits behind the Protocol interface unchanged.

The toy frame: sync A5 5A, seq u16, six i16 counts, temperature i16 in 0.01 °C, then the
XOR of the 16 payload bytes — 21 bytes, little-endian.
"""

from __future__ import annotations

import struct
from functools import reduce

from probe_helpers import Drain, wait_for

from app.probe.frames import Frame, LinkState
from app.probe.link import SerialLink
from app.probe.protocol import Protocol, SequenceTracker

SYNC = b"\xa5\x5a"
BODY = struct.Struct("<H6hh")


class ToyBinary(Protocol):
    name = "TOY BIN v1"

    def __init__(self) -> None:
        super().__init__()
        self._buf = bytearray()
        self.seq = SequenceTracker()

    def reset(self) -> None:
        self._buf.clear()

    def encode(self, seq, raw, temp_c):
        body = BODY.pack(seq, *raw, round((temp_c or 0) * 100))
        return SYNC + body + bytes([reduce(lambda a, b: a ^ b, body, 0)])

    def feed(self, data: bytes, t: float) -> list[Frame]:
        buf = self._buf
        buf += data
        self.counters.bytes += len(data)
        out = []
        while True:
            i = buf.find(SYNC)
            if i < 0:
                del buf[: max(0, len(buf) - 1)]
                return out
            if i:
                self.counters.rejected["format"] += 1
                del buf[:i]
            if len(buf) < 2 + BODY.size + 1:
                return out
            body = bytes(buf[2 : 2 + BODY.size])
            cs = buf[2 + BODY.size]
            if reduce(lambda a, b: a ^ b, body, 0) != cs:
                self.counters.rejected["checksum"] += 1
                del buf[:2]
                continue
            seq, *raw, temp = BODY.unpack(body)
            del buf[: 2 + BODY.size + 1]
            f = Frame(seq, tuple(raw), temp / 100, t)
            self.seq.update(seq, self.counters)
            self.counters.frames += 1
            out.append(f)


def test_a_binary_protocol_plugs_into_the_serial_link_unchanged():
    proto = ToyBinary()
    link = SerialLink("loop://", protocol=proto)
    link.open()
    stream = b"".join(proto.encode(k, (k, -k, 3, 4, 5, 6), 21.5) for k in range(5))
    stream = b"\x00\x01" + stream[:30] + b"\xff" + stream[30:]  # noise and a broken frame
    link._preopened.write(stream)
    link.start()
    try:
        d = Drain(link)
        assert wait_for(lambda: len(d.frames) >= 4, poll=d)
        assert link.state is LinkState.STREAMING
    finally:
        link.stop()
    assert d.frames[0].raw == (0, 0, 3, 4, 5, 6) and d.frames[0].temp_c == 21.5
    st = link.stats()
    assert st["rejected_total"] >= 1 and st["lost"] == 1
