"""`*.inclrec` recordings (formats.md): write while streaming, read strictly, replay.

A recording keeps each sentence exactly as received (so replay goes through the same
parser and sees the same rejections) and the operator's events. The writer flushes every
line, so a crash loses at most the line being written; the reader accepts such a torn last
line (no line end) by ignoring it, and rejects anything else malformed with a SessionError
naming the file, the line and what was expected.
"""

from __future__ import annotations

import datetime as _dt
import json
import logging
import math
import os
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import IO, Any, NamedTuple

from ..core.errors import SessionError, check_format
from ..core.fileio import OutputError, describe_os_error, dumps_strict, english_strerror, fsync_folder
from ..core.recording_schema import parse_json_line, validate_event, validate_header_fields
from .frames import Frame, LinkState
from .protocol import PROTOCOLS, IncAsciiV1, Protocol, make_protocol
from .source import QueuedSource

log = logging.getLogger(__name__)

FORMAT = "inclical.recording"
VERSION = 1
#: Longest line a reader takes (header, sentence or event); anything longer is refused.
MAX_LINE_BYTES = 64 * 1024


@dataclass(frozen=True)
class RecordedEvent:
    """An operator event of a recording, e.g. {"event": "capture", "position": "A1-3", …}."""

    t: float
    data: dict
    line: int = 0  # where it stands in the file (1 is the header)

    @property
    def kind(self) -> str:
        return str(self.data.get("event", ""))


class Record(NamedTuple):
    """One line after the header: its time, the sentence (str) or event (dict), its line number."""

    t: float
    data: str | dict
    line: int


class Recording:
    """A recording: the header, read and checked when opened, and its records, streamed.

    Every `records()` reads the file again line by line, so a replay holds one line at a
    time whatever the length of the recording; a malformed line raises SessionError when
    the reading reaches it. `lines_read` is the number of the last line read so far.
    """

    def __init__(self, file: str, header: dict, lines: Callable[[], Iterator[bytes]]) -> None:
        self.path = file
        self.header = header
        self._lines = lines
        self.lines_read = 1
        self._torn_said = False

    def records(self) -> Iterator[Record]:
        file = self.path
        last_t = 0.0
        it = self._lines()
        next(it, None)  # the header, checked on opening
        for i, raw in enumerate(it, start=2):
            self.lines_read = i
            torn = not raw.endswith(b"\n")  # the writer died mid-line: only the last line can be
            try:
                line = raw.decode("utf-8").rstrip("\r\n")
            except UnicodeDecodeError:
                if torn:
                    self._say_torn(i, "not UTF-8 text")
                    return
                raise SessionError.coded(file, f"line {i}", "not_utf8_text") from None
            try:
                t, data = _parse_line(line, file, i, last_t)
            except SessionError as e:
                if torn:
                    self._say_torn(i, str(e))
                    return
                raise
            last_t = t
            yield Record(t, data, i)

    def _say_torn(self, line: int, why: str) -> None:
        """Log once (every pass reads the file again) that the last line is left out."""
        if not self._torn_said:
            self._torn_said = True
            log.warning(
                "%s: line %d is cut short (the recorder stopped mid-line); it is left out: %s", self.path, line, why
            )

    def sentences(self) -> Iterator[tuple[float, str]]:
        return ((r.t, r.data) for r in self.records() if isinstance(r.data, str))

    def events(self) -> Iterator[RecordedEvent]:
        return (RecordedEvent(r.t, r.data, r.line) for r in self.records() if isinstance(r.data, dict))


def utc_now() -> str:
    return _dt.datetime.now(_dt.UTC).strftime("%Y-%m-%dT%H:%M:%SZ")


class RecordingWriter:
    """Append-only writer. `t` passed to the writes is seconds since the recording started.

    Use `clock()` for that time from `time.monotonic()` stamps (Frame.t of a live link).
    The file is created, never replaced: an existing `path` is refused (OutputError). It is
    written in place rather than renamed at the end, so that a crash keeps everything up to
    the last flush (the reader accepts a torn last line). With `autoflush` every line is
    flushed; otherwise the owner calls `flush()` (once per batch). `close()` syncs it to disk.
    A failed write (disk full, …) raises OutputError naming the file.
    """

    def __init__(
        self,
        path: str | os.PathLike,
        *,
        protocol: str = IncAsciiV1.name,
        probe: dict | None = None,
        started_utc: str | None = None,
        t0_monotonic: float | None = None,
        extra: dict | None = None,
        autoflush: bool = True,
    ) -> None:
        self.path = os.fspath(path)
        self.t0 = time.monotonic() if t0_monotonic is None else t0_monotonic
        header = {
            "format": FORMAT,
            "version": VERSION,
            "protocol": protocol,
            "probe": dict(probe or {}),
            "started_utc": started_utc or utc_now(),
        }
        header.update(extra or {})
        self.header = header
        self.sentences = 0
        self.events = 0
        self.autoflush = autoflush
        self._last_t = 0.0
        try:
            self._f: IO[str] | None = open(self.path, "x", encoding="utf-8", newline="\n")
        except FileExistsError:
            raise OutputError.coded(self.path, "record_exists") from None
        except OSError as e:
            raise OutputError.coded(self.path, "record_cannot_write", reason=describe_os_error(e)) from None
        self._write(dumps_strict(header, self.path) + "\n")
        self.flush()

    def clock(self, t_monotonic: float) -> float:
        """Recording time for a monotonic timestamp."""
        return t_monotonic - self.t0

    def _t(self, t: float) -> str:
        t = max(t, self._last_t)  # never backwards, whatever the caller's clocks did
        self._last_t = t
        return f"{t:.4f}"

    def _write(self, line: str) -> None:
        assert self._f is not None, "recording is closed"
        try:
            self._f.write(line)
            if self.autoflush:
                self._f.flush()
        except OSError as e:
            raise OutputError.coded(self.path, "record_cannot_write", reason=describe_os_error(e)) from None

    def flush(self) -> None:
        if self._f is not None:
            try:
                self._f.flush()
            except OSError as e:
                raise OutputError.coded(self.path, "record_cannot_write", reason=describe_os_error(e)) from None

    def write_sentence(self, t: float, sentence: bytes | str) -> None:
        """A sentence as received, without its line end (non-UTF-8 bytes become U+FFFD)."""
        s = sentence.decode("utf-8", "replace") if isinstance(sentence, bytes) else sentence
        s = s.rstrip("\r\n")
        if not s or s.startswith("#") or "\n" in s:
            raise ValueError("a recorded sentence must be one non-empty line not starting with '#'")
        self._write(f"{self._t(t)}\t{s}\n")
        self.sentences += 1

    def write_event(self, t: float, event: dict) -> None:
        """An operator event: a JSON object with an "event" key."""
        if not isinstance(event, dict) or not isinstance(event.get("event"), str):
            raise ValueError('an event is a dict with a string "event" key')
        self._write(f"{self._t(t)}\t#{dumps_strict(event, self.path)}\n")
        self.events += 1

    def close(self) -> None:
        """Flush, sync and close (idempotent); OutputError if the last lines cannot be written."""
        f, self._f = self._f, None
        if f is None:
            return
        try:
            f.flush()
            os.fsync(f.fileno())
        except OSError as e:
            raise OutputError.coded(self.path, "record_cannot_write", reason=describe_os_error(e)) from None
        finally:
            try:
                f.close()
            except OSError:
                pass
        fsync_folder(os.path.dirname(os.path.abspath(self.path)))

    def __enter__(self) -> RecordingWriter:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _bad(file: str, where: str, code: str, **params: Any) -> SessionError:
    """A malformed recording, worded from `code` (core/messages.py)."""
    return SessionError.coded(file, where, code, **params)


def _check_header(h: Any, file: str) -> dict:
    if not isinstance(h, dict):
        raise _bad(file, "line 1", "rec_header_object")
    check_format(h, FORMAT, VERSION, file, "line 1: ")
    p = h.get("protocol")
    if not isinstance(p, str):
        raise _bad(file, "line 1: protocol", "rec_protocol_name", got=json.dumps(p))
    if p not in PROTOCOLS:
        raise _bad(file, "line 1: protocol", "rec_unknown_protocol", protocol=repr(p), known=", ".join(PROTOCOLS))
    validate_header_fields(h, file)
    return h


def _open(file: str, header_line: bytes, lines: Callable[[], Iterator[bytes]]) -> Recording:
    if not header_line.strip():
        raise _bad(file, "line 1", "rec_empty")
    try:
        text = header_line.decode("utf-8")
    except UnicodeDecodeError:
        raise _bad(file, "line 1", "not_utf8_text") from None
    header = parse_json_line(text.rstrip("\r\n"), file, "line 1")
    return Recording(file, _check_header(header, file), lines)


def parse_recording(text: str, file: str = "<recording>") -> Recording:
    """A recording held in a string (see read_recording)."""
    data = text.encode("utf-8")

    def lines() -> Iterator[bytes]:
        return iter(data.splitlines(keepends=True))

    return _open(file, next(lines(), b""), lines)


def _parse_line(line: str, file: str, i: int, last_t: float) -> tuple[float, str | dict]:
    where = f"line {i}"
    ts, tab, rest = line.partition("\t")
    if not tab:
        raise _bad(file, where, "rec_line_shape")
    try:
        t = float(ts)
    except ValueError:
        raise _bad(file, where, "rec_time_not_number", time=repr(ts)) from None
    if not math.isfinite(t) or t < 0 or ts.strip() != ts or not ts:
        raise _bad(file, where, "rec_time_negative", time=repr(ts))
    if t < last_t:
        raise _bad(file, where, "rec_time_backwards", time=ts, last=last_t)
    if rest.startswith("#"):
        return t, validate_event(parse_json_line(rest[1:], file, where, len(ts) + 3), file, where)
    if not rest:
        raise _bad(file, where, "rec_empty_sentence")
    return t, rest


def read_recording(path: str | os.PathLike) -> Recording:
    """Open a recording: the header is read and validated now, the records as they are read.

    Raises SessionError(file, "line N…", problem) for anything malformed.
    """
    file = os.fspath(path)

    def lines() -> Iterator[bytes]:
        try:
            f = open(file, "rb")
        except OSError as e:
            raise SessionError.coded(
                file, "", "cannot_read", reason=english_strerror(e.errno) if e.errno else str(e)
            ) from None
        with f:
            n = 0
            while raw := f.readline(MAX_LINE_BYTES + 1):  # never more than one bounded line in memory
                n += 1
                if len(raw) > MAX_LINE_BYTES and not raw.endswith(b"\n"):
                    raise SessionError.coded(file, f"line {n}", "rec_line_too_long", max=MAX_LINE_BYTES)
                yield raw

    return _open(file, next(lines(), b""), lines)


def replay_items(recording: Recording, protocol: Protocol | None = None) -> Iterator[Frame | RecordedEvent]:
    """Frames and events of a recording in order, as fast as possible, no threads.

    Sentences go through `protocol` (default: the header's), each stamped with its recorded
    time; the parser's counters then tell what the recording held.
    """
    proto = protocol or make_protocol(recording.header["protocol"])
    for t, r, line in recording.records():
        if isinstance(r, dict):
            yield RecordedEvent(t, r, line)
        else:
            yield from proto.feed(r.encode("utf-8", "replace") + b"\r\n", t)


class ReplaySource(QueuedSource):
    """A recording as a FrameSource, at recorded speed (`speed`=1.0, 2.0 = twice as fast) or
    as fast as the consumer drains (`speed`=None; never drops: the thread waits instead).

    `poll()` returns frames; `poll_items()` returns frames and RecordedEvents in order —
    use one or the other. `finished` is True once everything was queued; the state then
    becomes DISCONNECTED (the stream has ended).
    """

    thread_name = "probe-replay"

    def __init__(
        self,
        recording: Recording | str | os.PathLike,
        *,
        speed: float | None = 1.0,
        protocol: Protocol | None = None,
        queue_max: int = 10_000,
        notify: Callable[[], None] | None = None,
    ) -> None:
        super().__init__(queue_max=queue_max, notify=notify, block_when_full=True)
        self.recording = recording if isinstance(recording, Recording) else read_recording(recording)
        self.protocol = protocol or make_protocol(self.recording.header["protocol"])
        self.speed = speed
        self.finished = False
        self.events: list[RecordedEvent] = []

    @property
    def header(self) -> dict:
        return self.recording.header

    def poll(self, max_frames: int | None = None, timeout: float = 0.0) -> list[Frame]:
        """Frames only; events met on the way are kept in `self.events`."""
        out: list[Frame] = []
        for x in self._take(max_frames, timeout):
            if isinstance(x, Frame):
                out.append(x)
            else:
                self.events.append(x)
        return out

    def poll_items(self, max_items: int | None = None, timeout: float = 0.0) -> list[Frame | RecordedEvent]:
        return self._take(max_items, timeout)

    def stats(self) -> dict:
        s = self.protocol.counters.snapshot()
        s.update(state=self.state.value, finished=self.finished, queued=self.pending())
        return s

    def _run(self) -> None:
        start = time.monotonic()
        self._set_state(LinkState.STREAMING)
        for item in replay_items(self.recording, self.protocol):
            if self._stop.is_set():
                return
            if self.speed:
                delay = start + item.t / self.speed - time.monotonic()
                if delay > 0 and self._stop.wait(delay):
                    return
            self._put([item])
        self.finished = True
        self._set_state(LinkState.DISCONNECTED, "end of recording")
