"""The lab's own JSON files (lab settings, the stand's profile, a calibration folder's pending
registration) and the probe-model profiles, refused in the user's language when one is a
folder, not UTF-8 text or not JSON: all read through the one reader of small JSON files."""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path

import pytest

from app.core import lab, messages, probe_model, stand
from app.core.errors import SessionError
from app.registry.folder import PENDING, CalibrationFolder

#: what the file holds -> (English, Russian) after "<file>: "; None: a folder in its place;
#: {unreadable} is the reader's own words for a file that cannot be read
BROKEN: dict[str, tuple[bytes | None, str, str]] = {
    "a folder": (None, "{unreadable_en}: Is a directory", "{unreadable_ru}: это папка"),
    "not UTF-8": (b'{"a": "\xff\xfe"}', "not UTF-8 text", "текст не в кодировке UTF-8"),
    "not JSON": (b'{"a": 1,\n "b" 2}', "line 2: not valid JSON (Expecting ':' delimiter)", "строка 2: ошибка JSON"),
}

CANNOT_READ = {"unreadable_en": "cannot read", "unreadable_ru": "не читается"}

#: reader -> (file name, how it reads the file at a path, its words for a file it cannot read)
READERS: dict[str, tuple[str, Callable[[Path], object], dict[str, str]]] = {
    "lab settings": ("lab.json", lambda p: lab.load_lab_settings(p), CANNOT_READ),
    "stand profile": ("stand.json", lambda p: stand.load_profile(p), CANNOT_READ),
    "probe-model profile": ("SIM-33.json", lambda p: probe_model.read_profile(p), CANNOT_READ),
    "pending registration": (
        PENDING,
        lambda p: CalibrationFolder(p.parent).pending(),
        {
            "unreadable_en": "cannot read the pending registration",
            "unreadable_ru": "файл отложенной регистрации не читается",
        },
    ),
}


@pytest.mark.parametrize("broken", sorted(BROKEN))
@pytest.mark.parametrize("reader", sorted(READERS))
def test_a_broken_lab_file_is_named_with_its_problem_in_each_language(reader, broken, tmp_path) -> None:
    name, read, words = READERS[reader]
    content, english, russian = BROKEN[broken]
    path = tmp_path / name
    if content is None:
        path.mkdir()
    else:
        path.write_bytes(content)
    with pytest.raises(SessionError) as info:
        read(path)
    assert messages.error_text(info.value, "en") == f"{path}: " + english.format(**words)
    assert messages.error_text(info.value, "ru") == f"{path}: " + russian.format(**words)
    if reader == "probe-model profile":
        assert isinstance(info.value, probe_model.ProfileError)


def test_a_missing_lab_file_named_by_hand_is_an_error_in_each_language(tmp_path) -> None:
    path = tmp_path / "lab.json"
    with pytest.raises(SessionError) as info:
        lab.load_lab_settings(path)
    assert messages.error_text(info.value, "en") == f"{path}: cannot read: No such file or directory"
    assert messages.error_text(info.value, "ru") == f"{path}: не читается: нет такого файла или папки"


def test_good_lab_files_are_read(tmp_path) -> None:
    (tmp_path / "lab.json").write_text(json.dumps({"recalibration_interval_months": 12}), encoding="utf-8")
    (tmp_path / PENDING).write_text(json.dumps({"format": "inclical.registration-pending"}), encoding="utf-8")
    assert lab.load_lab_settings(tmp_path / "lab.json").recalibration_interval_months == 12
    assert CalibrationFolder(tmp_path).pending() == {"format": "inclical.registration-pending"}
    assert stand.default_profile().components and lab.load_lab_settings(tmp_path / "lab.json").source
