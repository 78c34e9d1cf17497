"""`solve` with INCLICAL_PROGRESS=1: one line per solver stage on stderr, for automation —
a fixed English key=value form, the same whatever the language (README, "One language")."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from app.cli import main
from app.core.session import write_session
from app.core.simulate import simulate_session

LINE = re.compile(r'progress fraction=(\d\.\d{3}) stage=(".*")')


def _progress(err: str) -> list[tuple[float, str]]:
    return [(float(m[1]), json.loads(m[2])) for m in map(LINE.fullmatch, err.splitlines()) if m]


def test_progress_lines_are_key_value_and_the_same_in_russian(tmp_path: Path, capsys, monkeypatch) -> None:
    session, _ = simulate_session(3)
    src = tmp_path / "s.session.json"
    write_session(session, src)
    monkeypatch.setenv("INCLICAL_PROGRESS", "1")
    monkeypatch.setenv("INCLICAL_REGISTRY", f"sqlite:///{tmp_path / 'registry.sqlite'}")
    seen = {}
    for lang in ("en", "ru"):
        capsys.readouterr()
        assert main(["solve", str(src), "-o", str(tmp_path / lang), "--lang", lang]) == 0
        err = capsys.readouterr().err
        lines = [x for x in err.splitlines() if x.startswith("progress ")]
        assert lines and all(LINE.fullmatch(x) for x in lines), lines  # nothing else shaped like it
        seen[lang] = _progress(err)
    assert seen["en"] == seen["ru"]  # no word of it follows the language
    fractions = [f for f, _ in seen["ru"]]
    assert fractions == sorted(fractions) and fractions[-1] == pytest.approx(1.0)
    assert seen["ru"][0][1] == "initial solution" and seen["ru"][-1][1] == "done"
