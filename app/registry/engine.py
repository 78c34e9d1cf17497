"""One SQLAlchemy engine per registry URL, with the locking each database needs.

SQLite: the driver's own transaction handling is switched off and every writing
transaction starts with BEGIN IMMEDIATE, so two workstations on one file queue for the
write lock at the start instead of failing half-way (busy timeout LOCK_TIMEOUT_S).
PostgreSQL: psycopg 3; writers lock the counter row with SELECT … FOR UPDATE (store.py).
"""

from __future__ import annotations

import logging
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
            raise RegistryUnavailable(redact(url), f"cannot create the folder {parent}: {e.strerror}") from None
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


def unavailable(url: URL, e: SQLAlchemyError) -> RegistryUnavailable:
    """The driver's error in words a supervisor can act on."""
    text = str(getattr(e, "orig", None) or e).strip().splitlines()[0] if str(e).strip() else type(e).__name__
    low = text.lower()
    if "locked" in low or "busy" in low:
        why = f"locked by another program for more than {LOCK_TIMEOUT_S:g} s ({text})"
    elif "readonly" in low or "read-only" in low or "read only" in low:
        why = f"read-only ({text})"
    elif "not a database" in low or "malformed" in low or "corrupt" in low:
        why = f"the file is not a usable SQLite database — corrupt? ({text})"
    elif "unable to open" in low:
        why = f"cannot open the file ({text})"
    elif isinstance(e, DBAPIError) and e.connection_invalidated or "connect" in low or "timeout" in low:
        why = f"cannot connect ({text})"
    else:
        why = text
    return RegistryUnavailable(redact(url), why)
