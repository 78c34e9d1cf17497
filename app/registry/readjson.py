"""The registry's own JSON files (the lab's settings, the drift limits) read as one object,
each failure a RegistryError in the file's own words (core/messages.py codes)."""

from __future__ import annotations

from importlib.resources.abc import Traversable
from typing import Any

from app.core import jsonfile

from .errors import RegistryError


def read_object(path: Traversable, unreadable: str, not_object: str) -> dict[str, Any]:
    """The JSON object in `path`. `unreadable` is the code for a file that cannot be read
    (its parameter `reason`), `not_object` the one for a document that is not an object."""
    try:
        doc = jsonfile.read_json(path)
    except jsonfile.Unreadable as e:
        raise RegistryError.said(unreadable, file=str(path), reason=e.reason) from None
    except jsonfile.NotJson as e:
        raise RegistryError.said("file_not_json", file=str(path), line=e.line, detail=e.detail) from None
    if not isinstance(doc, dict):
        raise RegistryError.said(not_object, file=str(path), where="$")
    return doc
