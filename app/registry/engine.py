"""One SQLAlchemy engine per registry URL, with the locking each database needs.

SQLite: the driver's own transaction handling is switched off and every writing
transaction starts with BEGIN IMMEDIATE, so two workstations on one file queue for the
write lock at the start instead of failing half-way (busy timeout LOCK_TIMEOUT_S).
PostgreSQL: psycopg 3; writers lock the counter row with SELECT … FOR UPDATE (store.py).
"""

from __future__ import annotations

import logging
import re
from pathlib import Path

from sqlalchemy import create_engine, event
from sqlalchemy.engine import URL, Engine
from sqlalchemy.exc import DBAPIError, SQLAlchemyError

from .errors import RegistryUnavailable
from .location import redact

log = logging.getLogger(__name__)

LOCK_TIMEOUT_S = 15.0
CONNECT_TIMEOUT_S = 5
#: execution option: this transaction only reads (SQLite: plain BEGIN, works on a read-only file)
READ_ONLY = "inclical_read_only"


def make_engine(url: URL) -> Engine:
    if url.get_backend_name() == "sqlite":
        return _sqlite_engine(url)
    return create_engine(url, connect_args={"connect_timeout": CONNECT_TIMEOUT_S}, pool_pre_ping=True)


def _sqlite_engine(url: URL) -> Engine:
    if url.database and url.database != ":memory:":
        parent = Path(url.database).expanduser().parent
        try:
            parent.mkdir(parents=True, exist_ok=True)
        except OSError as e:
            raise RegistryUnavailable(
                redact(url), "registry_folder", folder=str(parent), reason=str(e.strerror or e)
            ) from None
    engine = create_engine(url, connect_args={"timeout": LOCK_TIMEOUT_S})

    @event.listens_for(engine, "connect")
    def _connect(dbapi_conn, _record) -> None:
        dbapi_conn.isolation_level = None  # we issue BEGIN ourselves (below)
        cur = dbapi_conn.cursor()
        cur.execute("PRAGMA foreign_keys = ON")
        cur.execute(f"PRAGMA busy_timeout = {int(LOCK_TIMEOUT_S * 1000)}")
        cur.close()

    @event.listens_for(engine, "begin")
    def _begin(conn) -> None:
        conn.exec_driver_sql("BEGIN" if conn.get_execution_options().get(READ_ONLY) else "BEGIN IMMEDIATE")

    return engine


#: (pattern in the driver's message, our code for it): the common failures of SQLite and
#: PostgreSQL (psycopg), the first match wins; the driver's own line is kept beside our words
DRIVER_FAILURES: tuple[tuple[str, str], ...] = (
    (r"locked|busy", "registry_locked"),
    (r"readonly|read-only|read only", "registry_read_only"),
    (r"not a database|malformed|corrupt", "registry_corrupt"),
    (r"unable to open", "registry_cannot_open"),
    (r"authentication failed|no password supplied|role \S+ does not exist", "registry_auth"),
    (r"database \S+ does not exist", "registry_no_database"),
    (r"connection refused", "registry_refused"),
    (r"translate host name|resolve host|name or service not known|nodename nor servname", "registry_unknown_host"),
    (r"timeout|timed out", "registry_timeout"),
)


def failure_code(message: str) -> str | None:
    """Our code for a driver's message (DRIVER_FAILURES), None where none is known."""
    low = message.lower()
    return next((code for pattern, code in DRIVER_FAILURES if re.search(pattern, low)), None)


def unavailable(url: URL, e: SQLAlchemyError) -> RegistryUnavailable:
    """The driver's error in words a supervisor can act on: our sentence for the common
    failures, the driver's own first line kept beside it (it is foreign data, English)."""
    text = str(getattr(e, "orig", None) or e).strip().splitlines()[0] if str(e).strip() else type(e).__name__
    code = failure_code(text)
    if code is None:
        connecting = isinstance(e, DBAPIError) and e.connection_invalidated or "connect" in text.lower()
        code = "registry_cannot_connect" if connecting else "registry_driver_error"
    seconds = LOCK_TIMEOUT_S if code == "registry_locked" else CONNECT_TIMEOUT_S
    return RegistryUnavailable(redact(url), code, text, seconds=seconds)
