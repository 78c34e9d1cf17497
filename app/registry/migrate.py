"""Bring a registry to this program's schema with the Alembic scripts inside the package.

A new (empty) database gets every revision; an older registry is upgraded in place, its
rows kept; a registry whose revision this program does not know (made by a newer
version) is refused with RegistryTooNew and not touched. Writers are serialised: SQLite
by BEGIN IMMEDIATE, PostgreSQL by a transaction-scoped advisory lock.
"""

from __future__ import annotations

import contextlib
import logging
from collections.abc import Iterator
from importlib import resources
from pathlib import Path

from alembic import command
from alembic.config import Config
from alembic.runtime.migration import MigrationContext
from alembic.script import ScriptDirectory
from alembic.util import CommandError
from sqlalchemy import inspect, text
from sqlalchemy.engine import Connection, Engine

from .errors import RegistryError, RegistryTooNew

log = logging.getLogger(__name__)

ADVISORY_KEY = 0x1C1CA1  # any constant; the same for every inclical process


@contextlib.contextmanager
def _script_location() -> Iterator[Path]:
    with resources.as_file(resources.files("app.registry") / "migrations") as p:
        yield Path(p)


def _config(location: Path, connection: Connection | None = None) -> Config:
    cfg = Config()
    cfg.set_main_option("script_location", str(location))
    if connection is not None:
        cfg.attributes["connection"] = connection
    return cfg


def head_revision() -> str:
    with _script_location() as loc:
        head = ScriptDirectory.from_config(_config(loc)).get_current_head()
    assert head is not None
    return head


def current_revision(conn: Connection) -> str | None:
    heads = MigrationContext.configure(conn).get_current_heads()
    return heads[0] if heads else None


def _check_known(conn: Connection, script: ScriptDirectory, where: str) -> str | None:
    rev = current_revision(conn)
    if rev is None:
        ours = {"probes", "calibrations", "certificates"}
        if ours & set(inspect(conn).get_table_names()):
            raise RegistryError.said("registry_no_revision", where=where)
        return None
    try:
        script.get_revision(rev)
    except CommandError:
        raise RegistryTooNew(where, rev) from None
    return rev


def upgrade(engine: Engine, where: str) -> tuple[str | None, str]:
    """Check, then migrate to head if needed. Returns (revision found, revision now)."""
    from .engine import READ_ONLY

    with _script_location() as loc:
        script = ScriptDirectory.from_config(_config(loc))
        head = script.get_current_head()
        assert head is not None, "the package carries no migration"
        with engine.connect().execution_options(**{READ_ONLY: True}) as conn, conn.begin():
            found = _check_known(conn, script, where)
        if found == head:
            return found, head
        with engine.connect() as conn, conn.begin():
            if engine.dialect.name == "postgresql":
                conn.execute(text("SELECT pg_advisory_xact_lock(:k)"), {"k": ADVISORY_KEY})
            found = _check_known(conn, script, where)  # another process may have done it meanwhile
            if found != head:
                log.info("registry %s: migrating schema %s -> %s", where, found or "(new)", head)
                command.upgrade(_config(loc, conn), "head")
        return found, head


def upgrade_to(engine: Engine, revision: str) -> None:
    """Migrate to a given (older) revision — for tests that build an old registry."""
    with _script_location() as loc, engine.connect() as conn, conn.begin():
        command.upgrade(_config(loc, conn), revision)
