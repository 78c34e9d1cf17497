"""UTC times as the certificate prints them ("2027-03-12 08:00 UTC"), not as the files hold
them ("2027-03-12T08:00:00Z"): the supervisor compares the two side by side."""

from __future__ import annotations

import datetime as _dt


def utc_text(stamp: str | None, zone: bool = True) -> str:
    """An ISO-8601 UTC time to minutes; `zone` False where the column's header says UTC. A
    value that does not parse is shown as it is (it comes from a file: nothing is hidden)."""
    if not stamp:
        return stamp or ""
    try:
        t = _dt.datetime.fromisoformat(stamp.replace("Z", "+00:00"))
    except ValueError:
        return stamp
    if t.tzinfo is not None:
        t = t.astimezone(_dt.UTC)
    text = t.strftime("%Y-%m-%d %H:%M")
    return text + " UTC" if zone else text
