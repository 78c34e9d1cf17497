"""The recording (`*.inclrec`) header and operator-event schema (formats.md).

The probe layer's reader (app.probe.recording) parses lines and calls these for the
JSON parts, so a replay never feeds a NaN limb reading, a string quadrant value or a
megabyte operator name into the workflow. Unknown events pass (they are ignored by the
replay) but are bounded like everything else.
"""

from __future__ import annotations

from typing import Any

from . import validate as V
from .errors import SessionError
from .session import ANGLE_RANGE, ZENITH_RANGE, validate_site

#: the longest header or event line accepted (a header with a long probe description)
MAX_JSON_LINE_CHARS = 64 * 1024


def parse_json_line(text: str, file: str, where: str, column: int = 1) -> Any:
    """Strict, bounded JSON of one header or event line; `column` is where `text` starts on
    its line, so a JSON error names the column of the file's line (not "line 1" of the JSON)."""
    if len(text) > MAX_JSON_LINE_CHARS:
        raise V.expected(file, where, "json_line_too_long", n=len(text), max=MAX_JSON_LINE_CHARS)
    try:
        return V.parse_json_text(text, file, where)
    except SessionError as e:
        if e.code not in ("not_json", "json_truncated"):
            raise
        at, detail = int(e.params["column"]) - 1, str(e.params["detail"])  # one line: the column is the offset
        cut = at >= len(text.rstrip()) or detail.startswith("Unterminated string")
        code = "json_line_truncated" if cut else "json_line_bad"
        raise SessionError.coded(file, where, code, column=at + column, detail=detail) from None


def validate_header_fields(h: dict[str, Any], file: str) -> None:
    """Header fields besides format/version/protocol (which the reader checks first)."""
    w = "line 1: "
    if "probe" in h:
        probe = V.obj(h["probe"], file, f"{w}probe")
        for key in ("model", "serial"):
            if key in probe:
                V.string(probe[key], file, f"{w}probe.{key}", V.MAX_NAME_CHARS, nullable=True)
    if "started_utc" in h:
        V.string(h["started_utc"], file, f"{w}started_utc", 64, "a UTC time string")
    if "operator" in h:
        V.string(h["operator"], file, f"{w}operator", V.MAX_NAME_CHARS, "the operator's name", nullable=True)
    if "site" in h and h["site"] is not None:
        validate_site(h["site"], file, w)


def validate_event(ev: Any, file: str, where: str) -> dict[str, Any]:
    """An operator event: {"event": str, ...}; capture and note events field by field."""
    if not isinstance(ev, dict) or not isinstance(ev.get("event"), str):
        raise V.expected(file, where, "event_not_object")
    V.string(ev["event"], file, f"{where}: event", 32, "an event name")
    if ev["event"] == "capture":
        V.string(ev.get("position"), file, f"{where}: position", 16, "a position id")
        ref = ev.get("reference")
        if ref is not None:
            V.obj(ref, file, f"{where}: reference")
            V.number(ref.get("azimuth_deg"), file, f"{where}: reference.azimuth_deg", *ANGLE_RANGE, "°", nullable=True)
            V.number(ref.get("zenith_deg"), file, f"{where}: reference.zenith_deg", *ZENITH_RANGE, "°", nullable=True)
        V.string(ev.get("override_reason"), file, f"{where}: override_reason", V.MAX_TEXT_CHARS, nullable=True)
    elif ev["event"] == "note":
        V.string(ev.get("text", ""), file, f"{where}: text", V.MAX_TEXT_CHARS)
    return ev
