"""Reading `*.inclrec` recordings for the replay (formats.md), behind one small adapter.

The probe layer owns the recording format; this reader turns a file into the items the
replay needs (frames and operator events, in order). Sentences that fail INC ASCII v1
(noise, truncation, checksum) are counted and dropped, as on a live port; a malformed
header or event is a SessionError naming the file and line.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

from ..core.errors import SessionError
from ..probe.frames import Frame

FORMAT = "inclical.recording"
VERSION = 1


@dataclass
class Item:
    kind: str                  # "frame" or "event"
    t: float
    line: int
    frame: Frame | None = None
    event: dict = field(default_factory=dict)


@dataclass
class Recording:
    path: str
    header: dict
    items: list[Item]
    rejected: int = 0
    last_line: int = 1


def parse_inc_ascii(sentence: str, t: float) -> Frame | None:
    """One INC ASCII v1 sentence → Frame, or None if it is not a valid sentence."""
    s = sentence.strip()
    if not s.startswith("$") or "*" not in s:
        return None
    body, _, cs = s[1:].rpartition("*")
    if len(cs) != 2:
        return None
    x = 0
    for ch in body.encode("ascii", "replace"):
        x ^= ch
    try:
        if int(cs, 16) != x:
            return None
    except ValueError:
        return None
    parts = body.split(",")
    if len(parts) != 9 or parts[0] != "INC":
        return None
    try:
        seq = int(parts[1])
        raw = tuple(int(v) for v in parts[2:8])
        temp = float(parts[8]) if parts[8] else None
    except ValueError:
        return None
    if not 0 <= seq <= 65535:
        return None
    return Frame(seq=seq, raw=raw, temp_c=temp, t=t)  # type: ignore[arg-type]


class _Parser:
    """The probe layer's INC ASCII v1 parser when it is there (one protocol, one parser), else ours."""

    def __init__(self) -> None:
        try:
            from ..probe.protocol import IncAsciiV1
        except ImportError:
            self._proto = None
        else:
            self._proto = IncAsciiV1()

    def __call__(self, sentence: str, t: float) -> Frame | None:
        if self._proto is None:
            return parse_inc_ascii(sentence, t)
        self._proto.reset()
        frames = self._proto.feed(sentence.encode("ascii", "replace") + b"\r\n", t)
        return frames[0] if len(frames) == 1 else None


def read_recording(path: str | Path) -> Recording:
    p = str(path)
    try:
        text = Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise SessionError(p, "", "no such file") from None
    except UnicodeDecodeError as e:
        raise SessionError(p, "", f"not UTF-8 text (byte {e.start})") from None
    except OSError as e:
        raise SessionError(p, "", f"cannot read: {e.strerror}") from None
    lines = text.splitlines()
    if not lines or not lines[0].strip():
        raise SessionError(p, "line 1", "the file is empty (expected a JSON header)")
    try:
        header = json.loads(lines[0])
    except json.JSONDecodeError as e:
        raise SessionError(p, "line 1", f"the header is not valid JSON: {e.msg}") from None
    if not isinstance(header, dict) or header.get("format") != FORMAT:
        got = header.get("format") if isinstance(header, dict) else header
        raise SessionError(p, "line 1.format", f"expected \"{FORMAT}\", got {got!r}")
    ver = header.get("version")
    if not isinstance(ver, int) or isinstance(ver, bool) or ver < 1:
        raise SessionError(p, "line 1.version", f"expected an integer ≥ 1, got {ver!r}")
    if ver > VERSION:
        raise SessionError(p, "line 1.version", f"version {ver} is newer than this program reads ({VERSION})")
    rec = Recording(path=p, header=header, items=[])
    parse = _Parser()
    for n, line in enumerate(lines[1:], start=2):
        if not line.strip():
            continue
        t_txt, tab, rest = line.partition("\t")
        try:
            t = float(t_txt)
        except ValueError:
            t = float("nan")
        if not tab or t != t:
            rec.rejected += 1       # a line torn by a crash of the recorder: dropped like noise
            continue
        rec.last_line = n
        if rest.startswith("#"):
            try:
                ev = json.loads(rest[1:])
            except json.JSONDecodeError as e:
                raise SessionError(p, f"line {n}", f"operator event is not valid JSON: {e.msg}") from None
            if not isinstance(ev, dict) or not isinstance(ev.get("event"), str):
                raise SessionError(p, f"line {n}", "expected an event object with an \"event\" name")
            rec.items.append(Item(kind="event", t=t, line=n, event=ev))
            continue
        f = parse(rest, t)
        if f is None:
            rec.rejected += 1
        else:
            rec.items.append(Item(kind="frame", t=t, line=n, frame=f))
    return rec
