"""Typed checks shared by every format's schema, and bounded strict JSON in and out.

Each format (session, calibration, recording) has one validator built from these
helpers, used by every reader (CLI, GUI, replay). A failed check is a SessionError naming
the file, the JSON path (``positions[17].samples[3]``) and what was expected, so the
command line can print one line and exit 2.

Limits (sizes, depth) bound the work a hostile or broken file can cause: a document is
refused before it is parsed when it is larger than its format allows, and nesting deeper
than MAX_DEPTH is refused instead of exhausting the interpreter's stack.
"""

from __future__ import annotations

import json
import math
import os
from typing import Any

from .errors import SessionError
from .fileio import english_strerror

#: deepest nesting of arrays/objects any of our documents needs is 4 (session →
#: positions → samples → row); unknown fields kept on rewrite get some room more.
MAX_DEPTH = 32
#: largest session file read (a 48-position session at 20 Hz × 2 s is ~0.2 MB; long
#: windows and many verification positions stay far below this)
MAX_SESSION_BYTES = 64 * 1024 * 1024
MAX_CALIBRATION_BYTES = 16 * 1024 * 1024
#: operator, site and probe names: what a certificate can print on one line
MAX_NAME_CHARS = 256
#: free text (notes, override reasons, comments)
MAX_TEXT_CHARS = 4096


def fail(file: str, path: str, problem: str) -> SessionError:
    return SessionError(file, path, problem)


def expected(file: str, path: str, code: str, **params: Any) -> SessionError:
    """A failed check worded from its code (core/messages.py): "expected …, got …" in any language."""
    return SessionError.coded(file, path, code, **params)


def show(v: Any, limit: int = 40) -> str:
    """A short printable form of a bad value (a 1 MB string is not echoed whole)."""
    try:
        s = json.dumps(v, ensure_ascii=False, allow_nan=True)
    except (TypeError, ValueError):
        s = repr(v)
    return s if len(s) <= limit else s[: limit - 1] + "…"


def is_number(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def obj(v: Any, file: str, path: str, what: str = "a JSON object") -> dict[str, Any]:
    if not isinstance(v, dict):
        raise expected(file, path, "expected_what", what=what, got=show(v))
    return v


def array(
    v: Any, file: str, path: str, what: str = "a list", max_len: int | None = None, length: int | None = None
) -> list[Any]:
    if not isinstance(v, list):
        raise expected(file, path, "expected_what", what=what, got=show(v))
    if length is not None and len(v) != length:
        raise expected(file, path, "expected_what_items", what=what, n=len(v))
    if max_len is not None and len(v) > max_len:
        raise expected(file, path, "expected_what_max_items", what=what, max=max_len, n=len(v))
    return v


def number(
    v: Any,
    file: str,
    path: str,
    lo: float | None = None,
    hi: float | None = None,
    unit: str = "",
    nullable: bool = False,
) -> float | None:
    """A finite number (not a bool) within [lo, hi]; None passes only when nullable."""
    if v is None and nullable:
        return None
    if not is_number(v) or (lo is not None and v < lo) or (hi is not None and v > hi):
        code = {
            (True, True): "expected_finite_within",
            (True, False): "expected_finite_min",
            (False, True): "expected_finite_max",
            (False, False): "expected_finite",
        }[(lo is not None, hi is not None)]
        bounds = {k: x for k, x in (("lo", lo), ("hi", hi)) if x is not None}
        or_null = " or null" if nullable else ""
        raise expected(file, path, code, **bounds, unit=unit, or_null=or_null, got=show(v))
    return float(v)


def integer(v: Any, file: str, path: str, lo: int | None = None, hi: int | None = None) -> int:
    ok = isinstance(v, int) and not isinstance(v, bool)
    if not ok or (lo is not None and v < lo) or (hi is not None and v > hi):
        if lo is not None and hi is not None:
            raise expected(file, path, "expected_integer_within", lo=lo, hi=hi, got=show(v))
        raise expected(file, path, "expected_integer", got=show(v))
    return int(v)


def string(
    v: Any, file: str, path: str, max_chars: int = MAX_NAME_CHARS, what: str = "a string", nullable: bool = False
) -> str | None:
    if v is None and nullable:
        return None
    if not isinstance(v, str):
        raise expected(file, path, "expected_what", what=what, got=show(v))
    if len(v) > max_chars:
        raise expected(file, path, "expected_what_chars", what=what, max=max_chars, n=len(v))
    return v


def check_depth(doc: Any, file: str, max_depth: int = MAX_DEPTH) -> None:
    """Refuse nesting deeper than max_depth (iterative: a deep document cannot recurse us)."""
    stack: list[tuple[Any, int, str]] = [(doc, 1, "$")]
    while stack:
        v, d, path = stack.pop()
        if isinstance(v, dict):
            items: Any = ((f"{path}.{k}" if path != "$" else str(k), x) for k, x in v.items())
        elif isinstance(v, list):
            if v and not isinstance(v[0], (list, dict)) and all(not isinstance(x, (list, dict)) for x in v):
                continue  # a row of scalars (the bulk of a session): nothing deeper
            items = ((f"{path}[{i}]", x) for i, x in enumerate(v))
        else:
            continue
        if d > max_depth:
            raise SessionError.coded(file, path, "too_deep", levels=max_depth)
        for p, x in items:
            if isinstance(x, (dict, list)):
                stack.append((x, d + 1, p))


class _Constant(str):
    """A NaN/Infinity met while parsing: kept in place so its JSON path can be named."""


def _constant_path(doc: Any, where: str) -> tuple[str, str] | None:
    """(JSON path, constant) of the first _Constant in `doc`, depth first in document order."""
    stack: list[tuple[Any, str]] = [(doc, "")]
    while stack:
        v, path = stack.pop()
        if isinstance(v, _Constant):
            return (f"{where}: {path}" if where and path else where or path or "$"), str(v)
        if isinstance(v, dict):
            stack.extend(reversed([(x, f"{path}.{k}" if path else str(k)) for k, x in v.items()]))
        elif isinstance(v, list):
            stack.extend(reversed([(x, f"{path}[{i}]") for i, x in enumerate(v)]))
    return None


def parse_json_text(text: str, file: str, where: str = "", max_depth: int = MAX_DEPTH) -> Any:
    """Strict JSON (no NaN/Infinity: refused naming its JSON path), bounded depth; SessionError
    on anything else."""
    seen: list[str] = []

    def constant(c: str) -> _Constant:
        seen.append(c)
        return _Constant(c)

    try:
        doc = json.loads(text, parse_constant=constant)
    except json.JSONDecodeError as e:
        raise SessionError.coded(
            file,
            where,
            "json_truncated" if e.pos >= len(text.rstrip()) - 1 else "not_json",
            line=e.lineno,
            column=e.colno,
            detail=e.msg,
        ) from None
    except RecursionError:
        raise SessionError.coded(file, where, "too_deep", levels=max_depth) from None
    check_depth(doc, file, max_depth)
    if seen:
        path, c = _constant_path(doc, where) or (where, seen[0])
        raise SessionError.coded(file, path, "json_constant", constant=c)
    return doc


def read_bounded(path: str | os.PathLike[str], max_bytes: int) -> bytes:
    """A file's bytes, refused (before reading) when larger than max_bytes; SessionError naming it."""
    p = str(path)
    try:
        with open(path, "rb") as f:
            size = os.fstat(f.fileno()).st_size
            if size > max_bytes:
                raise SessionError.coded(p, "", "too_large", size_mb=size / 2**20, limit_mb=max_bytes / 2**20)
            raw = f.read(max_bytes + 1)
    except FileNotFoundError:
        raise SessionError.coded(p, "", "no_such_file") from None
    except IsADirectoryError:
        raise SessionError.coded(p, "", "is_folder") from None
    except OSError as e:
        raise SessionError.coded(
            p, "", "cannot_read", reason=english_strerror(e.errno) if e.errno else str(e)
        ) from None
    if len(raw) > max_bytes:  # a pipe or special file that reported no size
        raise SessionError.coded(p, "", "too_large_stream", limit_mb=max_bytes / 2**20)
    return raw


def parse_json_bytes(raw: bytes, file: str, max_depth: int = MAX_DEPTH) -> Any:
    """UTF-8 strict JSON of bounded depth; SessionError naming the file."""
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as e:
        raise SessionError.coded(file, "", "not_utf8", byte=e.start) from None
    if text.startswith("\ufeff"):
        text = text[1:]
    if not text.strip():
        raise SessionError.coded(file, "", "empty_file")
    return parse_json_text(text, file, "", max_depth)


def load_json(path: str | os.PathLike[str], max_bytes: int = MAX_SESSION_BYTES) -> Any:
    """Read and parse a JSON file of at most max_bytes; any failure is a SessionError naming it."""
    return parse_json_bytes(read_bounded(path, max_bytes), str(path))


def null_nonfinite(doc: Any, path: str = "$") -> tuple[Any, list[str]]:
    """A copy of doc with every NaN/Infinity replaced by null, and the JSON paths replaced.

    For a writer's last line of defence: the caller reports the paths (null means "could
    not be estimated"), so nothing is hidden and the file stays strict JSON.
    """
    found: list[str] = []

    def walk(v: Any, p: str) -> Any:
        if isinstance(v, float) and not math.isfinite(v):
            found.append(p)
            return None
        if isinstance(v, dict):
            return {k: walk(x, f"{p}.{k}" if p != "$" else str(k)) for k, x in v.items()}
        if isinstance(v, (list, tuple)):
            return [walk(x, f"{p}[{i}]") for i, x in enumerate(v)]
        return v

    return walk(doc, path), found


def finite_or_none(x: Any, ndigits: int | None = None) -> float | None:
    """A float for JSON output, None where the value is not a finite number."""
    if x is None:
        return None
    try:
        v = float(x)
    except (TypeError, ValueError):
        return None
    if not math.isfinite(v):
        return None
    return round(v, ndigits) if ndigits is not None else v


__all__ = [
    "MAX_DEPTH",
    "MAX_SESSION_BYTES",
    "MAX_CALIBRATION_BYTES",
    "MAX_NAME_CHARS",
    "MAX_TEXT_CHARS",
    "fail",
    "show",
    "is_number",
    "obj",
    "array",
    "number",
    "integer",
    "string",
    "check_depth",
    "parse_json_text",
    "read_bounded",
    "parse_json_bytes",
    "load_json",
    "null_nonfinite",
    "finite_or_none",
]
