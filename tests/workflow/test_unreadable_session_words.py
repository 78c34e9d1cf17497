"""A new session refused over a file it cannot read says why in the operator's language,
with the place in that file (the reason was English inside the Russian sentence)."""

from __future__ import annotations

import json

import pytest
from wf_bench import details

from app.core.errors import SessionError
from app.workflow.controller import WorkflowController
from app.workflow.text import install_catalogue


@pytest.mark.parametrize(
    ("data", "en", "ru"),
    [
        (
            json.dumps({"format": "inclical.session", "version": 99}),
            "(version: version 99 is newer than this program reads (1))",
            "(version: версия 99 новее той, что читает эта программа (1))",
        ),
        ('{"format": "inclical.session", "ver', "(not valid JSON at line 1 column 32", "(не JSON: ошибка в строке 1"),
    ],
)
def test_the_reason_a_file_cannot_be_resumed_is_in_the_operators_language(qapp, tmp_path, data, en, ru):
    p = tmp_path / "old.session.json"
    p.write_text(data)
    for lang, said, kept in (("en", en, "it is kept as it is"), ("ru", ru, "он оставлен как есть")):
        catalogue = install_catalogue(qapp, lang)
        c = WorkflowController(lang=lang)
        try:
            with pytest.raises(SessionError) as e:
                c.new_session(details(), p)
        finally:
            c.shutdown()
            qapp.removeTranslator(catalogue)
        line = e.value.text(lang)
        assert line.startswith(f"{p}: ") and said in line and kept in line, line
        if lang == "ru":
            assert "newer" not in line and "not valid" not in line, line
    assert p.read_text() == data
