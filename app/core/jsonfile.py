"""One small JSON file read whole (the lab's settings, the drift limits, a lab file): the ways
it fails told apart in one place, so each reader words them with its own codes.

`Unreadable.reason` is the system's words (strerror) or ours, both ones core/messages.py
REASONS translates; `NotJson` carries the line and the parser's detail. Session and
calibration files have their own, stricter reader (validate.load_json: size bound, depth,
no NaN).
"""

from __future__ import annotations

import json
from importlib.resources.abc import Traversable
from typing import Any

NO_FILE = "No such file or directory"
NOT_UTF8 = "not UTF-8 text"


class JsonFileError(Exception):
    """A JSON file that could not be read or parsed (worded by the caller, never shown as it is)."""


class Unreadable(JsonFileError):
    """No file, a folder, no permission…, or bytes that are not UTF-8 (then `not_utf8`)."""

    def __init__(self, reason: str, not_utf8: bool = False) -> None:
        self.reason = reason
        self.not_utf8 = not_utf8
        super().__init__(reason)


class NotJson(JsonFileError):
    """Text that is not JSON: where the parser stopped and what it said."""

    def __init__(self, line: int, column: int, detail: str) -> None:
        self.line, self.column, self.detail = line, column, detail
        super().__init__(f"line {line} column {column}: {detail}")


def read_json(path: Traversable) -> Any:
    """The parsed document of a UTF-8 JSON file; Unreadable or NotJson otherwise."""
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise Unreadable(NO_FILE) from None
    except OSError as e:
        raise Unreadable(str(e.strerror or e)) from None
    except UnicodeDecodeError:
        raise Unreadable(NOT_UTF8, not_utf8=True) from None
    try:
        return json.loads(text)
    except json.JSONDecodeError as e:
        raise NotJson(e.lineno, e.colno, e.msg) from None
