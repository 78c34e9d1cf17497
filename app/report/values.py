"""Formatting of the certificate's values: numbers by a format spec, text HTML-escaped.

The values come typed (facts.py): a required one is always there (facts.py fails loudly
where it is not); one that may be undefined (an azimuth at a vertical attitude, a
component without a stated value) is None and prints as the language's own "n/a" text,
never as a dash.
"""

from __future__ import annotations

import html
import math
import re


def fnum(v: float | int, spec: str = ".3f", unit: str = "") -> str:
    """A number formatted by `spec` (ASCII minus, so values copy cleanly); a value that
    rounds to zero is 0 (or +0 with a sign spec), never "-0.000"."""
    text = f"{v:{spec}}"
    if "-" in text and not re.search("[1-9]", re.split("[eE]", text)[0]):
        text = f"{0.0:{spec}}"
    return f"{text}{unit}"


def onum(v: float | None, s: dict[str, str], spec: str = ".3f", unit: str = "") -> str:
    """An optional number: formatted, or the language's "n/a" where it is not defined."""
    if v is None or not math.isfinite(v):
        return s["n_a"]
    return fnum(v, spec, unit)


def esc(v: str) -> str:
    """HTML-escaped text."""
    return html.escape(v)


def otext(v: str | None, missing: str) -> str:
    """Optional text, escaped; `missing` (a translated "not given") where it is absent or blank."""
    return esc(v) if v is not None and v.strip() else missing


def date_part(iso: str) -> str:
    """The YYYY-MM-DD part of an ISO-8601 timestamp (facts.py checked its shape)."""
    return iso[:10]


def utc_text(iso: str) -> str:
    """An ISO-8601 UTC timestamp as 'YYYY-MM-DD HH:MM UTC' (readable), or as given."""
    s = iso.strip()
    if len(s) >= 16 and s[10] in "T " and s.endswith("Z"):
        return f"{s[:10]} {s[11:16]} UTC"
    return html.escape(s)
