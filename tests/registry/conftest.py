"""Registry fixtures: every registry test runs on SQLite (a temporary file) and on
PostgreSQL (a fresh database on the server named by INCLICAL_TEST_PG_URL, which .ci/run
starts). Without that variable PostgreSQL is skipped — except under CI, where a missing
server is a failure, so the PostgreSQL half can never silently not run.
"""

from __future__ import annotations

import os
import uuid
from pathlib import Path

import pytest
from aged import copy_folder, solve_aged

PG_ENV = "INCLICAL_TEST_PG_URL"


def _pg_admin_url() -> str | None:
    url = os.environ.get(PG_ENV)
    if not url:
        if os.environ.get("CI"):
            pytest.fail(f"CI is set but {PG_ENV} is not: .ci/run must start the PostgreSQL test server")
        pytest.skip(f"PostgreSQL: {PG_ENV} is not set (.ci/pg_throwaway.sh starts a server)")
    return url


def _pg_database(url: str) -> tuple[str, callable]:
    """A new empty database on the test server; returns its URL and a function dropping it."""
    import psycopg
    from sqlalchemy.engine import make_url

    base = make_url(url)
    name = f"inclical_t_{uuid.uuid4().hex[:12]}"
    admin = base.set(drivername="postgresql", database="postgres").render_as_string(hide_password=False)
    with psycopg.connect(admin, autocommit=True) as conn:
        conn.execute(f'CREATE DATABASE "{name}"')

    def drop() -> None:
        with psycopg.connect(admin, autocommit=True) as conn:
            conn.execute(f'DROP DATABASE IF EXISTS "{name}" WITH (FORCE)')

    return base.set(database=name).render_as_string(hide_password=False), drop


@pytest.fixture(params=["sqlite", "postgresql"])
def registry_url(request, tmp_path: Path):
    """An empty registry URL on each database."""
    if request.param == "sqlite":
        yield f"sqlite:///{tmp_path / 'registry.sqlite'}"
        return
    url, drop = _pg_database(_pg_admin_url())
    yield url
    drop()


@pytest.fixture(scope="session")
def solved_folders(tmp_path_factory) -> list[Path]:
    """Three solved folders of one simulated probe (#0007) whose coefficients drift between
    calibrations: the second a little (inside the limits), the third beyond them."""

    root = tmp_path_factory.mktemp("solved")
    return [solve_aged(root / f"cal{k}", age) for k, age in enumerate((0.0, 0.1, 1.0))]


@pytest.fixture
def folder(solved_folders, tmp_path: Path) -> Path:
    """A fresh copy of the first solved folder (calibration.json, session.json, draft PDF)."""
    return copy_folder(solved_folders[0], tmp_path / "out")
