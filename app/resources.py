"""The program's data files (the top-level resources/ folder), wherever the program is installed.

setup.py installs resources/ as the package `inclical_resources`; in a source checkout
with `pip install -e .` the same name points at the folder itself. Everything is read
through importlib.resources, so a wheel, an editable install and a bundle read alike.
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterator
from importlib.resources import as_file, files
from importlib.resources.abc import Traversable
from pathlib import Path

PACKAGE = "inclical_resources"


def resource(*parts: str) -> Traversable:
    """A file or folder under resources/, e.g. resource("demo", "demo.session.json")."""
    node = files(PACKAGE)
    for p in parts:
        node = node / p
    return node


def read_text(*parts: str) -> str:
    return resource(*parts).read_text(encoding="utf-8")


@contextlib.contextmanager
def resource_path(*parts: str) -> Iterator[Path]:
    """A real file path for APIs that want one (Qt's translators); valid inside the `with`."""
    with as_file(resource(*parts)) as p:
        yield Path(p)


def demo_session() -> Traversable:
    return resource("demo", "demo.session.json")


TOLERANCES = ("tolerances.json",)
TRANSLATIONS = ("translations",)
