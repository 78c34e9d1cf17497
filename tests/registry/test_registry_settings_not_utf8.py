"""A settings file that is not UTF-8 text is named in the user's language, reason included."""

from __future__ import annotations

import pytest

from app.registry import location
from app.registry.errors import RegistryError


def test_a_settings_file_that_is_not_utf8_is_refused_in_russian_words(tmp_path, monkeypatch):
    monkeypatch.setenv("INCLICAL_CONFIG_DIR", str(tmp_path))
    monkeypatch.delenv("INCLICAL_REGISTRY", raising=False)
    location.settings_file().parent.mkdir(parents=True, exist_ok=True)
    location.settings_file().write_bytes(b'{"registry": "\xff\xfe"}')
    with pytest.raises(RegistryError) as caught:
        location.resolve()
    ru = caught.value.text("ru")
    assert str(location.settings_file()) in ru
    assert "текст не в кодировке UTF-8" in ru
    assert "not UTF-8" not in ru
    assert "not UTF-8 text" in caught.value.text("en")
