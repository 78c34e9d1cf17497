"""Wire protocols: bytes in, Frames out, with counters that say what was thrown away.

A `Protocol` is fed arbitrary chunks of a byte stream (whatever the port returned) and
returns the complete frames found so far; partial input is kept for the next call, within a
fixed bound. Callers (the serial link, the simulator, replay) only ever see this interface,
so a binary protocol of another probe family is one more subclass and a `PROTOCOLS` entry.

`IncAsciiV1` implements "INC ASCII v1" of formats.md. A sentence starts at `$` and ends at
`\\n` (an optional `\\r` before it); a `$` inside a candidate starts a new one, so a sentence
that arrives intact is recovered whatever noise surrounds it. Everything else on a line is
counted by reason and dropped.
"""

from __future__ import annotations

import abc
import functools
import operator
import re
import threading
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import ClassVar

from ..core.session import TEMP_RANGE_C
from .frames import Frame

#: Rejection reasons every protocol reports (a protocol may add its own keys).
REJECT_REASONS = ("checksum", "format", "range", "overlong")

#: Called for each complete sentence (valid or not): (t, sentence bytes without line end, frame or None).
SentenceSink = Callable[[float, bytes, "Frame | None"], None]


class RateMeter:
    """Frames per second over a sliding time window, from the frames' own timestamps."""

    def __init__(self, window_s: float = 2.0) -> None:
        self.window_s = window_s
        self._events: deque[tuple[float, int]] = deque()
        self._count = 0
        self._first: float | None = None

    def add(self, t: float, n: int) -> None:
        if n <= 0:
            return
        if self._first is None:
            self._first = t
        self._events.append((t, n))
        self._count += n
        self._trim(t)

    def _trim(self, now: float) -> None:
        lo = now - self.window_s
        ev = self._events
        while ev and ev[0][0] <= lo:
            self._count -= ev.popleft()[1]

    def rate(self, now: float | None = None) -> float:
        """Frames/s in the window ending at `now` (default: the latest frame's time)."""
        if not self._events or self._first is None:
            return 0.0
        if now is None:
            now = self._events[-1][0]
        self._trim(now)
        span = min(self.window_s, now - self._first)
        if span <= 0:
            return 0.0
        # the first frame opens the span, so it is not counted in it
        n = self._count - (1 if now - self._first < self.window_s else 0)
        return max(0, n) / span

    def reset(self) -> None:
        self._events.clear()
        self._count = 0
        self._first = None


@dataclass
class ProtocolCounters:
    """What a protocol has seen. Written by one thread (the reader); read with `snapshot()`."""

    frames: int = 0
    rejected: dict[str, int] = field(default_factory=lambda: {r: 0 for r in REJECT_REASONS})
    lost: int = 0  # frames missing by sequence gaps
    seq_backwards: int = 0  # sequence went back (probe restart or duplicate): not counted as lost
    bytes: int = 0
    rate: RateMeter = field(default_factory=RateMeter)
    _lock: threading.RLock = field(default_factory=threading.RLock, repr=False)

    @property
    def rejected_total(self) -> int:
        return sum(self.rejected.values())

    def snapshot(self, now: float | None = None) -> dict:
        """A consistent copy: frames, rejected (by reason), rejected_total, lost, rate_hz, …"""
        with self._lock:
            return {
                "frames": self.frames,
                "rejected": dict(self.rejected),
                "rejected_total": self.rejected_total,
                "lost": self.lost,
                "seq_backwards": self.seq_backwards,
                "bytes": self.bytes,
                "rate_hz": self.rate.rate(now),
            }


class SequenceTracker:
    """Counts frames lost by gaps in a wrapping sequence number (formats.md: +1 per frame)."""

    def __init__(self, modulo: int = 65536) -> None:
        self.modulo = modulo
        self.last: int | None = None

    def update(self, seq: int, counters: ProtocolCounters) -> int:
        """Count the frame in; returns how many frames were lost just before it."""
        last = self.last
        self.last = seq
        if last is None:
            return 0
        gap = (seq - last - 1) % self.modulo
        if gap == 0:
            return 0
        if gap < self.modulo // 2:
            counters.lost += gap
            return gap
        counters.seq_backwards += 1  # a step back: a restarted probe or a repeated frame, not a loss
        return 0

    def reset(self) -> None:
        self.last = None


class Protocol(abc.ABC):
    """Bytes → Frames for one wire protocol. Not thread-safe: one feeder at a time.

    `feed` never raises on bad input and never buffers more than `max_line` bytes of an
    incomplete sentence. `sentence_sink`, if set, sees every complete sentence (for
    recording), valid or not.
    """

    name: ClassVar[str] = ""

    def __init__(self) -> None:
        self.counters = ProtocolCounters()
        self.sentence_sink: SentenceSink | None = None

    @abc.abstractmethod
    def feed(self, data: bytes, t: float) -> list[Frame]:
        """Parse the next chunk of the stream received at time `t`; return its complete frames."""

    @abc.abstractmethod
    def reset(self) -> None:
        """Forget any partial input (after a reconnect); counters and sequence tracking stay."""

    def encode(self, seq: int, raw: tuple[int, ...], temp_c: float | None) -> bytes:
        """One frame on the wire (for simulators). Protocols that cannot encode raise."""
        raise NotImplementedError(f"{self.name} cannot encode frames")


def inc_checksum(body: bytes) -> int:
    """NMEA-style checksum: XOR of every byte between `$` and `*`."""
    return functools.reduce(operator.xor, body, 0)


_NUM_INT = re.compile(rb"-?\d+\Z")
_NUM_UINT = re.compile(rb"\d+\Z")
_NUM_DEC = re.compile(rb"-?\d+(?:\.\d+)?\Z")
_HEX2 = re.compile(rb"[0-9A-Fa-f]{2}\Z")


class IncAsciiV1(Protocol):
    """INC ASCII v1: `$INC,<seq>,<ax>,<ay>,<az>,<fx>,<fy>,<fz>,<temp>*<cs>\\r\\n`."""

    name: ClassVar[str] = "INC ASCII v1"
    #: Longest candidate kept while waiting for its line end; a valid sentence is < 100 bytes.
    MAX_LINE = 256

    _SENTENCE = re.compile(
        rb"\$INC,(\d+),(-?\d+),(-?\d+),(-?\d+),(-?\d+),(-?\d+),(-?\d+),(-?\d+(?:\.\d+)?)\*([0-9A-Fa-f]{2})\r?\n"
    )

    def __init__(
        self, count_range: tuple[int, int] = (-32768, 32767), temp_range: tuple[float, float] = TEMP_RANGE_C
    ) -> None:
        super().__init__()
        self.count_range = count_range
        self.temp_range = temp_range
        self.seq = SequenceTracker(65536)
        self._pending = b""
        self._skipping = False  # inside a discarded over-long candidate

    def reset(self) -> None:
        self._pending = b""
        self._skipping = False

    def encode(self, seq: int, raw: tuple[int, ...], temp_c: float | None) -> bytes:
        t = 0.0 if temp_c is None else temp_c
        body = "INC,%d,%d,%d,%d,%d,%d,%d,%.2f" % (seq % 65536, *(int(v) for v in raw), t)
        b = body.encode("ascii")
        return b"$" + b + b"*%02X\r\n" % inc_checksum(b)

    # -- parsing -------------------------------------------------------------------------

    def feed(self, data: bytes, t: float) -> list[Frame]:
        c = self.counters
        with c._lock:
            c.bytes += len(data)
            if self._skipping:
                data = self._skip_rest(data)
                if not data:
                    return []
            buf = self._pending + data if self._pending else data
            frames: list[Frame] = []
            pos = 0
            lo, hi = self.count_range
            tlo, thi = self.temp_range
            sink = self.sentence_sink
            seq_update = self.seq.update
            for m in self._SENTENCE.finditer(buf):
                start = m.start()
                if start > pos:
                    self._reject_gap(buf[pos:start], t)
                pos = m.end()
                g = m.groups()
                if int(g[8], 16) != functools.reduce(operator.xor, buf[start + 1 : m.start(9) - 1], 0):
                    c.rejected["checksum"] += 1
                    if sink:
                        sink(t, m.group(0).rstrip(b"\r\n"), None)
                    continue
                seq = int(g[0])
                raw = (int(g[1]), int(g[2]), int(g[3]), int(g[4]), int(g[5]), int(g[6]))
                temp = float(g[7])
                if seq > 65535 or not (tlo <= temp <= thi) or min(raw) < lo or max(raw) > hi:
                    c.rejected["range"] += 1
                    if sink:
                        sink(t, m.group(0).rstrip(b"\r\n"), None)
                    continue
                f = Frame(seq, raw, temp, t)
                frames.append(f)
                seq_update(seq, c)
                if sink:
                    sink(t, m.group(0).rstrip(b"\r\n"), f)
            tail = buf[pos:] if pos else buf
            nl = tail.rfind(b"\n")
            if nl >= 0:
                self._reject_gap(tail[: nl + 1], t)
                tail = tail[nl + 1 :]
            d = tail.rfind(b"$")
            if d > 0:
                self._reject_gap(tail[:d], t)
                tail = tail[d:]
            if len(tail) > self.MAX_LINE:
                c.rejected["overlong"] += 1
                tail = b""
                self._skipping = True
            self._pending = tail
            if frames:
                c.frames += len(frames)
                c.rate.add(t, len(frames))
            return frames

    def _skip_rest(self, data: bytes) -> bytes:
        """Drop the rest of an over-long candidate: up to its line end or the next `$`."""
        nl, d = data.find(b"\n"), data.find(b"$")
        if nl < 0 and d < 0:
            return b""
        self._skipping = False
        if d >= 0 and (nl < 0 or d < nl):
            return data[d:]
        return data[nl + 1 :]

    def _reject_gap(self, gap: bytes, t: float) -> None:
        """Count each candidate in text that holds no valid sentence (one per piece)."""
        for line in gap.split(b"\n"):
            pieces = line.split(b"$")
            if pieces[0].strip():
                self.counters.rejected["format"] += 1  # noise before any `$`
            sink = self.sentence_sink
            for p in pieces[1:]:
                if p and p != b"\r":
                    self._reject_candidate(b"$" + p, t)
                    continue
                self.counters.rejected["format"] += 1  # a lone `$` (a flood of them is cheap to count)
                if sink:
                    sink(t, b"$", None)

    def _reject_candidate(self, s: bytes, t: float) -> None:
        s = s.rstrip(b"\r")
        reason = self.classify(s)
        self.counters.rejected[reason] += 1
        if self.sentence_sink and reason != "overlong":
            self.sentence_sink(t, s, None)

    def classify(self, s: bytes) -> str:
        """Why a `$…` candidate (no line end) is not a frame: a key of REJECT_REASONS."""
        if len(s) > self.MAX_LINE:
            return "overlong"
        star = s.rfind(b"*")
        if star < 0 or not _HEX2.match(s, star + 1):
            return "format"
        body = s[1:star]
        if int(s[star + 1 :], 16) != inc_checksum(body):
            return "checksum"
        f = body.split(b",")
        if len(f) != 9 or f[0] != b"INC" or not _NUM_UINT.match(f[1]) or not _NUM_DEC.match(f[8]):
            return "format"
        if not all(_NUM_INT.match(v) for v in f[2:8]):
            return "format"
        lo, hi = self.count_range
        if int(f[1]) > 65535 or any(not lo <= int(v) <= hi for v in f[2:8]):
            return "range"
        if not self.temp_range[0] <= float(f[8]) <= self.temp_range[1]:
            return "range"
        return "format"  # well-formed parts but not a sentence as a whole (e.g. a stray \r)


#: Protocols by the name a recording header or a probe profile uses.
PROTOCOLS: dict[str, type[Protocol]] = {IncAsciiV1.name: IncAsciiV1}


def make_protocol(name: str = IncAsciiV1.name) -> Protocol:
    """A fresh parser for a protocol name; KeyError names the known ones."""
    try:
        return PROTOCOLS[name]()
    except KeyError:
        raise KeyError(f"unknown protocol {name!r} (known: {', '.join(PROTOCOLS)})") from None
