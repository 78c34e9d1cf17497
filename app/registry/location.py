"""Which registry to use: --registry URL, else INCLICAL_REGISTRY, else the settings file,
else an SQLite file in the user's data directory (formats.md, "Registry").

URLs are SQLAlchemy's. `postgresql://` (as formats.md writes them) is mapped to the
psycopg 3 driver, the one this program ships with.
"""

from __future__ import annotations

import logging
import os
from pathlib import Path

from sqlalchemy.engine import URL, make_url
from sqlalchemy.exc import ArgumentError

from app.core import userconfig

from .errors import RegistryError
from .readjson import read_object

log = logging.getLogger(__name__)

ENV_VAR = "INCLICAL_REGISTRY"
SETTINGS_KEY = "registry_url"


def config_dir() -> Path:
    """The settings file's folder: the program's one configuration folder
    ($INCLICAL_CONFIG_DIR, else the platform's), not a second lookup that would ignore it."""
    return userconfig.config_dir()


def data_dir() -> Path:
    """The default registry's folder: the program's data folder ($INCLICAL_DATA_DIR, else the
    platform's). Looking up the platform's folder here directly made `solve` register into the
    user's home even where INCLICAL_DATA_DIR named another data folder."""
    return userconfig.data_dir()


def settings_file() -> Path:
    return config_dir() / "settings.json"


def default_url() -> str:
    return f"sqlite:///{(data_dir() / 'registry.sqlite').as_posix()}"


def _from_settings() -> str | None:
    path = settings_file()
    if not path.exists():
        return None
    doc = read_object(path, "settings_unreadable", "settings_not_object")
    value = doc.get(SETTINGS_KEY)
    if value is None:
        return None
    if not isinstance(value, str) or not value.strip():
        raise RegistryError.said("settings_registry_url", file=str(path), where=SETTINGS_KEY, got=repr(value))
    return value


def resolve(cli_url: str | None = None) -> str:
    """The registry URL in the order of formats.md (not yet normalised)."""
    for value in (cli_url, os.environ.get(ENV_VAR)):
        if value:
            return value
    return _from_settings() or default_url()


def normalise(url: str) -> URL:
    """An SQLAlchemy URL with our drivers: postgresql → postgresql+psycopg, sqlite → pysqlite."""
    try:
        u = make_url(url)
    except ArgumentError:
        raise RegistryError.said("registry_bad_url", url=repr(url)) from None
    backend = u.get_backend_name()
    if backend in ("postgresql", "postgres"):
        if u.drivername in ("postgresql", "postgres", "postgresql+psycopg2"):
            u = u.set(drivername="postgresql+psycopg")
    elif backend != "sqlite":
        raise RegistryError.said("registry_bad_backend", url=redact(u), backend=repr(backend))
    return u


def redact(url: URL | str) -> str:
    """The URL without its password, for messages and logs."""
    u = url if isinstance(url, URL) else make_url(url)
    return u.render_as_string(hide_password=True)
