"""Why the registry is out of reach, in our words and the user's language: the common
failures of SQLite and PostgreSQL get a sentence of their own; the driver's line (foreign
data, English) is kept in brackets after it, never in place of it."""

from __future__ import annotations

import os
import re
import socket
from pathlib import Path

import pytest
from aged import aged_session

from app.cli import main
from app.core import messages
from app.core.session import write_session
from app.registry import Registry, RegistryUnavailable
from app.registry.engine import failure_code

#: what the drivers print for each failure (sqlite3, psycopg 3 / libpq), first line
DRIVER_LINES = {
    "database is locked": "registry_locked",
    "attempt to write a readonly database": "registry_read_only",
    "file is not a database": "registry_corrupt",
    "database disk image is malformed": "registry_corrupt",
    "unable to open database file": "registry_cannot_open",
    'connection failed: connection to server at "127.0.0.1", port 5432 failed: Connection refused': "registry_refused",
    'connection failed: connection to server at "10.0.0.5", port 5432 failed: FATAL:  password authentication '
    'failed for user "lab"': "registry_auth",
    'connection failed: connection to server at "10.0.0.5", port 5432 failed: FATAL:  role "lab" does not exist': (
        "registry_auth"
    ),
    'connection failed: connection to server at "10.0.0.5", port 5432 failed: FATAL:  database "registr" does '
    "not exist": "registry_no_database",
    'failed to resolve host "db.lab": [Errno -2] Name or service not known': "registry_unknown_host",
    "connection timeout expired": "registry_timeout",
    "server closed the connection unexpectedly": None,  # no words of ours: "cannot connect" by the error's kind
}
CYRILLIC = re.compile("[а-яА-ЯёЁ]")


def _closed_port() -> int:
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


@pytest.mark.parametrize("line", list(DRIVER_LINES))
def test_each_common_driver_failure_has_our_own_words(line: str) -> None:
    assert failure_code(line) == DRIVER_LINES[line]


def _outside_brackets(text: str) -> str:
    """The message without the driver's bracketed words and the URL: what we wrote ourselves."""
    text = re.sub(r"\((?:the database said|сообщение базы данных): .*\)$", "", text)
    return re.sub(r"\S+://\S+", "", text)


def test_a_server_that_refuses_is_named_in_russian_with_the_drivers_words_kept() -> None:
    with pytest.raises(RegistryUnavailable) as info:
        Registry(f"postgresql://lab@127.0.0.1:{_closed_port()}/registry")
    e = info.value
    assert e.why == "registry_refused"
    en, ru = messages.error_text(e, "en"), messages.error_text(e, "ru")
    assert "the server refused the connection" in en and "(the database said: " in en
    assert "Connection refused" in ru  # the driver's own line, as it said it
    assert ru.startswith("реестр postgresql") and "сервер отказал в соединении" in ru
    assert "(сообщение базы данных: connection failed" in ru
    assert not re.search("[A-Za-z]{3}", _outside_brackets(ru)), ru


def test_a_corrupt_file_in_russian(tmp_path: Path) -> None:
    f = tmp_path / "registry.sqlite"
    f.write_bytes(b"not a database\n" * 300)
    with pytest.raises(RegistryUnavailable) as info:
        Registry(f"sqlite:///{f}")
    ru = messages.error_text(info.value, "ru")
    assert "не является исправной базой данных SQLite" in ru and "file is not a database" in ru
    assert not re.search("[A-Za-z]{3}", _outside_brackets(ru).replace("SQLite", "")), ru


def test_a_folder_that_cannot_be_created_is_named_with_the_systems_reason(tmp_path: Path) -> None:
    (tmp_path / "a-file").write_text("in the way")  # a file where the registry's folder should be
    where = tmp_path / "a-file" / "sub"
    with pytest.raises(RegistryUnavailable) as info:
        Registry(f"sqlite:///{where / 'registry.sqlite'}")
    e = info.value
    assert e.why == "registry_folder" and not e.driver_said
    assert messages.error_text(e, "en").endswith(f"cannot create the folder {where}: Not a directory")
    assert messages.error_text(e, "ru").endswith(f"не удаётся создать папку {where}: не папка")


def test_solve_in_russian_says_why_the_registration_is_pending_in_russian(tmp_path: Path, capsys) -> None:
    src = tmp_path / "s.json"
    write_session(aged_session(0.0), src)
    out = tmp_path / "out"
    bad = f"postgresql://lab@127.0.0.1:{_closed_port()}/registry"
    assert main(["solve", str(src), "-o", str(out), "--registry", bad, "--lang", "ru"]) == 0
    err = capsys.readouterr().err
    line = next(x for x in err.splitlines() if "реестр postgresql" in x)
    assert "сервер отказал в соединении" in line, err
    assert "registry postgresql" not in err and "the server refused" not in err
    assert (out / "registration-pending.json").exists()


def test_an_unknown_database_and_a_wrong_password_on_a_real_server() -> None:
    url = os.environ.get("INCLICAL_TEST_PG_URL")
    if not url:
        if os.environ.get("CI"):
            pytest.fail("CI is set but INCLICAL_TEST_PG_URL is not")
        pytest.skip("PostgreSQL: INCLICAL_TEST_PG_URL is not set (.ci/pg_throwaway.sh starts a server)")
    from sqlalchemy.engine import make_url

    base = make_url(url)
    with pytest.raises(RegistryUnavailable) as info:
        Registry(base.set(database="inclical_no_such_database").render_as_string(hide_password=False))
    assert info.value.why == "registry_no_database", info.value.driver_said
    with pytest.raises(RegistryUnavailable) as info:
        Registry(base.set(username="inclical_no_such_role", password="x").render_as_string(hide_password=False))
    assert info.value.why == "registry_auth", info.value.driver_said
