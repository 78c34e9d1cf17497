"""Defensive reading and formatting of calibration.json values for the certificate.

The solver's layout may grow or lose optional keys; the certificate must still be written,
showing a dash for anything absent or malformed instead of failing.
"""

from __future__ import annotations

import html
import math
from typing import Any

DASH = "—"


def get(d: Any, *path: str | int) -> Any:
    """d[path[0]][path[1]]…, or None where any step is missing or of the wrong type."""
    cur = d
    for key in path:
        if isinstance(key, int):
            if not isinstance(cur, (list, tuple)) or not -len(cur) <= key < len(cur):
                return None
            cur = cur[key]
        else:
            if not isinstance(cur, dict) or key not in cur:
                return None
            cur = cur[key]
    return cur


def number(v: Any) -> float | None:
    """A finite float, or None for null, text, NaN and infinities."""
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        return None
    f = float(v)
    return f if math.isfinite(f) else None


def fnum(v: Any, spec: str = ".3f", unit: str = "") -> str:
    """A number formatted by `spec` (ASCII minus, so values copy cleanly), or a dash."""
    f = number(v)
    if f is None:
        return DASH
    return f"{f:{spec}}{unit}"


def esc(v: Any) -> str:
    """HTML-escaped text of a value; a dash for None or an empty string."""
    if v is None or (isinstance(v, str) and not v.strip()):
        return DASH
    return html.escape(str(v))


def floats(v: Any, n: int) -> list[float | None]:
    """Exactly n entries of a list of numbers, None where missing or not a number."""
    seq = v if isinstance(v, (list, tuple)) else []
    return [number(seq[i]) if i < len(seq) else None for i in range(n)]


def date_part(iso: Any) -> str:
    """The YYYY-MM-DD part of an ISO-8601 timestamp, or a dash."""
    if isinstance(iso, str) and len(iso) >= 10 and iso[4] == "-" and iso[7] == "-":
        return iso[:10]
    return DASH


def utc_text(iso: Any) -> str:
    """An ISO-8601 UTC timestamp as 'YYYY-MM-DD HH:MM UTC' (readable), or as given."""
    if not isinstance(iso, str) or not iso.strip():
        return DASH
    s = iso.strip()
    if len(s) >= 16 and s[10] in "T " and s.endswith("Z"):
        return f"{s[:10]} {s[11:16]} UTC"
    return html.escape(s)
