"""A registry that is down, locked, read-only or corrupt: a clear message, nothing lost,
and the registration done later by `inclical registry sync`."""

from __future__ import annotations

import json
import socket
import sqlite3
from pathlib import Path

import pytest
from aged import aged_session

from app.cli import main
from app.core.session import write_session
from app.registry import Registry, RegistryUnavailable
from app.registry import engine as reg_engine


def _closed_port() -> int:
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def test_postgresql_down_is_named_as_such() -> None:
    with pytest.raises(RegistryUnavailable, match="the server refused the connection"):
        Registry(f"postgresql://postgres@127.0.0.1:{_closed_port()}/registry")


def test_a_corrupt_sqlite_file_is_named_as_such_and_left_as_it_is(tmp_path: Path) -> None:
    f = tmp_path / "registry.sqlite"
    junk = b"this is not a database\n" * 200
    f.write_bytes(junk)
    with pytest.raises(RegistryUnavailable, match="corrupt"):
        Registry(f"sqlite:///{f}")
    assert f.read_bytes() == junk


def test_a_read_only_registry_can_be_read_but_not_written(tmp_path: Path) -> None:
    f = tmp_path / "registry.sqlite"
    Registry(f"sqlite:///{f}").close()
    ro = f"sqlite:///file:{f}?mode=ro&uri=true"
    with Registry(ro) as r:
        assert r.list_rows() == []
        from test_registry_store import _reg

        with pytest.raises(RegistryUnavailable, match="read-only"):
            r.register(_reg(1))


def test_a_registry_locked_by_another_program_times_out_with_a_message(tmp_path: Path, monkeypatch) -> None:
    from test_registry_store import _reg

    f = tmp_path / "registry.sqlite"
    Registry(f"sqlite:///{f}").close()
    monkeypatch.setattr(reg_engine, "LOCK_TIMEOUT_S", 0.3)
    holder = sqlite3.connect(f, isolation_level=None)
    holder.execute("BEGIN IMMEDIATE")  # another workstation in the middle of a write
    try:
        with Registry(f"sqlite:///{f}") as r:
            assert r.list_rows() == []  # reading still works
            with pytest.raises(RegistryUnavailable, match="locked by another program"):
                r.register(_reg(1))
        holder.execute("COMMIT")
        holder.execute("BEGIN EXCLUSIVE")  # nobody may even read
        with pytest.raises(RegistryUnavailable, match="locked by another program"):
            Registry(f"sqlite:///{f}")
    finally:
        holder.execute("ROLLBACK")
        holder.close()
    with Registry(f"sqlite:///{f}") as r:  # and once the lock is gone, it works
        r.register(_reg(1))
        assert len(r.list_rows()) == 1


@pytest.mark.parametrize("where", ["postgresql-down", "sqlite-corrupt"])
def test_solve_without_a_registry_keeps_its_outputs_and_sync_registers_them_later(
    where: str, registry_url: str, tmp_path: Path, capsys
) -> None:
    if where == "postgresql-down":
        bad = f"postgresql://postgres@127.0.0.1:{_closed_port()}/registry"
    else:
        (tmp_path / "bad.sqlite").write_bytes(b"garbage" * 100)
        bad = f"sqlite:///{tmp_path / 'bad.sqlite'}"
    src = tmp_path / "s.json"
    write_session(aged_session(0.0), src)
    out = tmp_path / "out"
    assert main(["solve", str(src), "-o", str(out), "--registry", bad]) == 0
    err = capsys.readouterr().err
    assert "registration is pending" in err and f"inclical registry sync {out}" in err
    assert {p.name for p in out.iterdir()} >= {
        "calibration.json",
        "certificate.pdf",
        "session.json",
        "registration-pending.json",
    }
    marker = json.loads((out / "registration-pending.json").read_text())
    assert marker["format"] == "inclical.registration-pending"
    # the registry is back (here: another, working one)
    assert main(["registry", "sync", str(out), "--registry", registry_url]) == 0
    assert not (out / "registration-pending.json").exists()
    assert main(["review", str(out), "--approve", "--by", "Petrov", "--registry", registry_url]) == 0
    assert capsys.readouterr().out.strip().endswith("IC-000001")


def test_review_of_a_pending_folder_registers_it_first(registry_url: str, tmp_path: Path, capsys) -> None:
    src = tmp_path / "s.json"
    write_session(aged_session(0.0), src)
    out = tmp_path / "out"
    assert (
        main(
            [
                "solve",
                str(src),
                "-o",
                str(out),
                "--registry",
                f"postgresql://postgres@127.0.0.1:{_closed_port()}/registry",
            ]
        )
        == 0
    )
    capsys.readouterr()
    assert main(["review", str(out), "--approve", "--by", "Petrov", "--registry", registry_url]) == 0
    assert capsys.readouterr().out.strip() == "IC-000001"
    assert not (out / "registration-pending.json").exists()


def test_a_pending_folder_edited_meanwhile_is_not_registered(registry_url: str, tmp_path: Path, capsys) -> None:
    src = tmp_path / "s.json"
    write_session(aged_session(0.0), src)
    out = tmp_path / "out"
    assert (
        main(
            [
                "solve",
                str(src),
                "-o",
                str(out),
                "--registry",
                f"postgresql://postgres@127.0.0.1:{_closed_port()}/registry",
            ]
        )
        == 0
    )
    doc = json.loads((out / "calibration.json").read_text())
    doc["azimuth_offset_deg"] += 0.5
    (out / "calibration.json").write_text(json.dumps(doc))
    capsys.readouterr()
    assert main(["registry", "sync", str(out), "--registry", registry_url]) == 2
    assert "calibration.json: changed since it was registered" in capsys.readouterr().err
    assert (out / "registration-pending.json").exists()
    with Registry(registry_url) as r:
        assert r.list_rows() == []
