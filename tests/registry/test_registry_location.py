"""Which registry a command uses: --registry, INCLICAL_REGISTRY, the settings, the default."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from app.registry import RegistryError, location


@pytest.fixture
def dirs(tmp_path: Path, monkeypatch):
    monkeypatch.setattr(location, "config_dir", lambda: tmp_path / "config")
    monkeypatch.setattr(location, "data_dir", lambda: tmp_path / "data")
    monkeypatch.delenv(location.ENV_VAR, raising=False)
    return tmp_path


def test_the_default_is_an_sqlite_file_in_the_data_folder(dirs: Path) -> None:
    assert location.resolve(None) == f"sqlite:///{(dirs / 'data' / 'registry.sqlite').as_posix()}"


def test_settings_then_environment_then_option_each_win_over_the_one_before(dirs: Path, monkeypatch) -> None:
    (dirs / "config").mkdir()
    (dirs / "config" / "settings.json").write_text(json.dumps({"registry_url": "sqlite:////s.sqlite"}))
    assert location.resolve(None) == "sqlite:////s.sqlite"
    monkeypatch.setenv(location.ENV_VAR, "postgresql://lab@db/reg")
    assert location.resolve(None) == "postgresql://lab@db/reg"
    assert location.resolve("sqlite:////cli.sqlite") == "sqlite:////cli.sqlite"


def test_a_malformed_settings_file_is_an_error_naming_it(dirs: Path) -> None:
    (dirs / "config").mkdir()
    (dirs / "config" / "settings.json").write_text("{not json")
    with pytest.raises(RegistryError, match="settings.json"):
        location.resolve(None)
    (dirs / "config" / "settings.json").write_text(json.dumps({"registry_url": 5}))
    with pytest.raises(RegistryError, match="registry_url"):
        location.resolve(None)


def test_an_unsupported_or_malformed_url_is_refused_with_its_text() -> None:
    with pytest.raises(RegistryError, match="unsupported database 'mysql'"):
        location.normalise("mysql://x@y/z")
    with pytest.raises(RegistryError, match="not a database URL"):
        location.normalise("just words")


def test_passwords_never_reach_messages() -> None:
    assert "s3cret" not in location.redact(location.normalise("postgresql://lab:s3cret@db:5432/reg"))


def test_the_default_registry_and_its_settings_follow_the_programs_folders(tmp_path: Path, monkeypatch) -> None:
    """INCLICAL_DATA_DIR / INCLICAL_CONFIG_DIR move the registry's default and its settings file
    with the rest of the program's files: `solve` must not register into the user's home then."""
    monkeypatch.delenv(location.ENV_VAR, raising=False)
    monkeypatch.setenv("INCLICAL_DATA_DIR", str(tmp_path / "lab-data"))
    monkeypatch.setenv("INCLICAL_CONFIG_DIR", str(tmp_path / "lab-config"))
    assert location.resolve(None) == f"sqlite:///{(tmp_path / 'lab-data' / 'registry.sqlite').as_posix()}"
    (tmp_path / "lab-config").mkdir()
    (tmp_path / "lab-config" / "settings.json").write_text(json.dumps({"registry_url": "sqlite:////lab.sqlite"}))
    assert location.resolve(None) == "sqlite:////lab.sqlite"
