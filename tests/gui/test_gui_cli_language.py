"""The command line reads the language the workstation saved (View ▸ Language) without Qt."""

from __future__ import annotations

from app import cli_lang
from app.gui.settings import WorkstationSettings


def test_the_language_the_workstation_saves_is_the_one_the_command_line_reads(tmp_path):
    path = tmp_path / "workstation.ini"
    s = WorkstationSettings(path)
    s.set("ui/language", "ru")
    s.set("operator/name", "Иванов, И. И.")  # a value QSettings quotes, in the same file
    assert s.save() is None
    assert cli_lang.configured_language(path) == "ru"
    assert cli_lang.choose(None, {"LANG": "en_US.UTF-8"}, path) == ("ru", "workstation.ini")
    s.set("ui/language", "en")
    assert s.save() is None
    assert cli_lang.configured_language(path) == "en"
