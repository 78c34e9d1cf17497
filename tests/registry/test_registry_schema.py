"""The registry's schema on both databases: created, migrated in place, newer refused."""

from __future__ import annotations

import json

import pytest
from alembic.autogenerate import compare_metadata
from alembic.runtime.migration import MigrationContext
from sqlalchemy import func, insert, select, text

from app.registry import Registry, RegistryTooNew, migrate
from app.registry.engine import make_engine
from app.registry.location import normalise
from app.registry.schema import calibrations, counters, metadata, probes, sessions


def _engine(url: str):
    return make_engine(normalise(url))


def test_a_new_registry_gets_every_revision_and_reopens_as_is(registry_url: str) -> None:
    with Registry(registry_url) as r:
        assert (r.found_revision, r.revision) == (None, migrate.head_revision())
        assert r.list_rows() == []
    with Registry(registry_url) as r:
        assert r.found_revision == r.revision == migrate.head_revision()


def test_the_migrations_build_exactly_the_tables_the_code_uses(registry_url: str) -> None:
    Registry(registry_url).close()
    eng = _engine(registry_url)
    with eng.connect() as conn:
        diff = compare_metadata(MigrationContext.configure(conn), metadata)
    eng.dispose()
    assert diff == []


def test_an_older_registry_is_migrated_and_keeps_its_rows(registry_url: str) -> None:
    eng = _engine(registry_url)
    migrate.upgrade_to(eng, "0001")
    with eng.begin() as conn:  # a registry as version 0001 of the program left it
        pid = conn.execute(
            text(
                "INSERT INTO probes (model, serial, first_seen_utc) "
                "VALUES ('BI-33', '0421', '2026-01-01T00:00:00Z') RETURNING id"
            )
        ).scalar_one()
        sid = conn.execute(
            text(
                "INSERT INTO sessions (sha256, probe_id, operator, started_utc, site, file_name, "
                "positions, registered_utc) VALUES (:s, :p, 'Ivanov', '2026-01-01T00:00:00Z', "
                "'Stand 2', 'session.json', 60, '2026-01-01T00:00:00Z') RETURNING id"
            ),
            {"s": "a" * 64, "p": pid},
        ).scalar_one()
        conn.execute(
            text(
                "INSERT INTO calibrations (sha256, probe_id, session_id, created_utc, registered_utc, "
                "status, folder, workstation, document) VALUES (:c, :p, :s, '2026-01-01T00:00:00Z', "
                "'2026-01-01T00:00:00Z', 'pending', '/old/folder', 'bench-1', :d)"
            ),
            {"c": "b" * 64, "p": pid, "s": sid, "d": json.dumps({"probe": {"serial": "0421"}})},
        )
    eng.dispose()
    with Registry(registry_url) as r:
        assert r.found_revision == "0001" and r.revision == migrate.head_revision()
        rows = r.list_rows()
        assert [(x["serial"], x["status"], x["calibration_sha256"]) for x in rows] == [("0421", "pending", "b" * 64)]
        assert r.calibration("b" * 64).as_found is None  # the column 0002 added, empty for old rows


def test_a_registry_from_a_newer_program_is_refused_and_left_untouched(registry_url: str) -> None:
    Registry(registry_url).close()
    eng = _engine(registry_url)
    with eng.begin() as conn:
        conn.execute(text("UPDATE alembic_version SET version_num = '0099_from_the_future'"))
        conn.execute(insert(counters).values(name="future", value=7))
    eng.dispose()
    with pytest.raises(RegistryTooNew) as err:
        Registry(registry_url)
    assert "0099_from_the_future" in str(err.value) and "newer" in str(err.value)
    eng = _engine(registry_url)
    with eng.connect() as conn:
        assert conn.execute(text("SELECT version_num FROM alembic_version")).scalar_one() == "0099_from_the_future"
        assert conn.execute(select(func.count()).select_from(counters)).scalar_one() == 2
    eng.dispose()


def test_postgresql_urls_as_formats_md_writes_them_use_psycopg_3() -> None:
    assert normalise("postgresql://lab@db.local:5432/registry").drivername == "postgresql+psycopg"
    assert normalise("postgresql+psycopg://lab@h/db").drivername == "postgresql+psycopg"
    assert normalise("sqlite:////var/lib/x.sqlite").drivername == "sqlite"


def test_tables_hold_what_the_issue_names() -> None:
    names = set(metadata.tables)
    assert {"probes", "sessions", "calibrations", "certificates", "decisions"} <= names
    assert {"sha256", "document"} <= set(calibrations.c.keys()) and "sha256" in sessions.c
    assert ("model", "serial") == tuple(
        c.name for c in next(iter(u for u in probes.constraints if u.name == "uq_probes_model_serial")).columns
    )
