"""The registry's two JSON files, the lab's settings and the drift limits, refused in the
user's language whichever way they fail: no file, a folder, not UTF-8 text, not JSON, not an
object. Both read through one reader; the lines a user sees are pinned here in full."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import pytest

from app.core import messages
from app.registry import RegistryError, drift, location

#: what the file holds -> (English, Russian) after "<file>: "; None: a folder in its place
BROKEN: dict[str, tuple[bytes | None, str, str]] = {
    "a folder": (None, "{what_en}: Is a directory", "{what_ru}: это папка"),
    "not UTF-8": (b'{"a": "\xff\xfe"}', "{what_en}: not UTF-8 text", "{what_ru}: текст не в кодировке UTF-8"),
    "not JSON": (b'{"a": 1,\n "b" 2}', "line 2: not valid JSON (Expecting ':' delimiter)", "строка 2: ошибка JSON"),
    "not an object": (b"[1, 2]", "$: {object_en}", "$: {object_ru}"),
}

READERS = {
    "settings": {
        "what_en": "cannot read the settings",
        "what_ru": "настройки не читаются",
        "object_en": "expected a JSON object",
        "object_ru": "ожидался объект JSON",
    },
    "drift limits": {
        "what_en": "cannot read the drift limits",
        "what_ru": "пределы дрейфа не читаются",
        "object_en": "expected an object of limits (name: largest change not flagged)",
        "object_ru": "ожидался объект пределов (имя: наибольшее изменение без отметки)",
    },
}


@pytest.fixture
def read_settings(tmp_path: Path, monkeypatch) -> Callable[[], object]:
    monkeypatch.setattr(location, "config_dir", lambda: tmp_path)
    monkeypatch.delenv(location.ENV_VAR, raising=False)
    return lambda: location.resolve(None)


@pytest.fixture
def read_limits(tmp_path: Path, monkeypatch) -> Callable[[], object]:
    monkeypatch.setattr(drift, "resource", lambda name: tmp_path / name)
    drift._limits_doc.cache_clear()
    yield lambda: drift.limits_for("SIM-33")
    drift._limits_doc.cache_clear()


def _file(reader: str, tmp_path: Path) -> Path:
    return tmp_path / ("settings.json" if reader == "settings" else drift.LIMITS_FILE)


@pytest.mark.parametrize("broken", sorted(BROKEN))
@pytest.mark.parametrize("reader", sorted(READERS))
def test_a_broken_file_is_named_with_its_problem_in_each_language(reader, broken, tmp_path, request) -> None:
    content, english, russian = BROKEN[broken]
    path = _file(reader, tmp_path)
    read = request.getfixturevalue("read_settings" if reader == "settings" else "read_limits")
    if content is None:
        path.mkdir()
    else:
        path.write_bytes(content)
    with pytest.raises(RegistryError) as info:
        read()
    words = READERS[reader]
    assert messages.error_text(info.value, "en") == f"{path}: " + english.format(**words)
    assert messages.error_text(info.value, "ru") == f"{path}: " + russian.format(**words)
    assert str(info.value) == f"{path}: " + english.format(**words)  # the log's line


def test_a_missing_limits_file_is_named_in_each_language(read_limits, tmp_path) -> None:
    with pytest.raises(RegistryError) as info:
        read_limits()
    path = _file("drift limits", tmp_path)
    assert messages.error_text(info.value, "en") == f"{path}: cannot read the drift limits: No such file or directory"
    assert messages.error_text(info.value, "ru") == f"{path}: пределы дрейфа не читаются: нет такого файла или папки"


def test_no_settings_file_is_the_default_registry(read_settings) -> None:
    assert read_settings() == location.default_url()


def test_a_good_file_of_each_reader_is_read(read_settings, read_limits, tmp_path) -> None:
    _file("settings", tmp_path).write_text('{"registry_url": "sqlite:////lab.sqlite"}', encoding="utf-8")
    _file("drift limits", tmp_path).write_text('{"default": {"accelerometer.bias": 0.5}}', encoding="utf-8")
    assert read_settings() == "sqlite:////lab.sqlite"
    assert read_limits() == {"accelerometer.bias": 0.5}
