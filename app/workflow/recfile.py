"""Recordings (`*.inclrec`) as the replay needs them: frames and operator events, in order.

A thin adapter over the probe layer's reader (app.probe.recording), which validates the
file and owns the format; the sentences go through the header's protocol parser exactly
as `replay_items` does, and each item keeps its line number so that an unusable event can
be named by line.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field

from ..probe.frames import Frame
from ..probe.protocol import make_protocol
from ..probe.recording import read_recording as _read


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


def read_recording(path: str | os.PathLike) -> Recording:
    """Read and parse a recording (SessionError naming file and line when malformed)."""
    rec = _read(path)
    proto = make_protocol(rec.header["protocol"])
    items: list[Item] = []
    for i, (t, r) in enumerate(rec.records):
        line = i + 2
        if isinstance(r, dict):
            items.append(Item(kind="event", t=t, line=line, event=r))
        else:
            for f in proto.feed(r.encode("utf-8", "replace") + b"\r\n", t):
                items.append(Item(kind="frame", t=t, line=line, frame=f))
    return Recording(path=os.fspath(path), header=rec.header, items=items,
                     rejected=int(proto.counters.rejected_total), last_line=len(rec.records) + 1)
