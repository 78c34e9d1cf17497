"""A malformed JSON part of a recording names the file's line and the column on that line.

It said "line 532: not valid JSON at line 1 column 1" — the JSON's own line 1, and the
column counted from after the `#`, so the operator looked in the wrong place."""

from __future__ import annotations

import pytest

from app.core.errors import SessionError
from app.probe.recording import parse_recording

HEADER = (
    '{"format": "inclical.recording", "version": 1, "protocol": "INC ASCII v1", "probe": {}, '
    '"started_utc": "2026-12-13T00:00:00Z"}'
)
GOOD = "0.1000\t$INC,17,-1203,-18344,13020,-7712,-10874,12601,23.41*6F"


def _error(text: str) -> SessionError:
    with pytest.raises(SessionError) as e:
        rec = parse_recording(text, "r.inclrec")
        list(rec.records())
    return e.value


@pytest.mark.parametrize(
    ("text", "en", "ru"),
    [
        (
            f"{HEADER}\n{GOOD}\n25.5000\t#GQKU8A\n{GOOD}\n",
            "r.inclrec: line 3: not valid JSON at column 10: Expecting value",
            "r.inclrec: строка 3: не JSON: ошибка в столбце 10",
        ),
        (
            f'{HEADER}\n0.2\t#{{"event": "note", "text": 5,}}\n{GOOD}\n',
            "r.inclrec: line 2: not valid JSON at column 34: Expecting property name enclosed in double quotes",
            "r.inclrec: строка 2: не JSON: ошибка в столбце 34",
        ),
        (
            HEADER[:40] + "\n",
            "r.inclrec: line 1: not valid JSON at column 34: Unterminated string starting at (the line is cut short)",
            "r.inclrec: строка 1: не JSON: ошибка в столбце 34 (строка обрезана)",
        ),
    ],
)
def test_a_bad_json_line_names_the_line_and_its_column(text, en, ru):
    e = _error(text)
    assert e.text("en").startswith(en), e.text("en")
    assert e.text("ru").startswith(ru), e.text("ru")
    assert "line 1 column" not in e.text("en")
    assert e.text("en").endswith("(the line is cut short)") == e.text("ru").endswith("(строка обрезана)")


def test_a_torn_last_line_is_left_out_and_logged(caplog):
    """A recorder killed mid-line leaves a cut last line: read without it, and said in the log."""
    rec = parse_recording(f'{HEADER}\n{GOOD}\n0.2000\t#{{"event": "no', "r.inclrec")
    with caplog.at_level("WARNING", logger="app.probe.recording"):
        assert [r.line for r in rec.records()] == [2]
        assert [r.line for r in rec.records()] == [2]  # read again (replay reads twice): said once
    said = [m for m in caplog.messages if "r.inclrec: line 3 is cut short" in m]
    assert len(said) == 1, caplog.messages
