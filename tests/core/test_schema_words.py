"""The rare checks of a calibration file's budget and certificate facts name the problem in
the user's language, like every other schema check (a code with parameters)."""

from __future__ import annotations

import copy
import json
import re

import pytest

from app.core.calibration import Calibration
from app.core.errors import SessionError
from app.core.simulate import simulate_session
from app.core.solver import solve


@pytest.fixture(scope="module")
def doc() -> dict:
    session, _ = simulate_session(4, verification=True)
    d = json.loads(json.dumps(solve(session).to_json()))
    d["session"].setdefault("file", "s.session.json")  # as the export records them
    d["session_sha256"] = d.get("session_sha256") or "ab" * 32
    return d


def _russian(e: SessionError) -> str:
    ru = e.text("ru")
    assert not re.search(r"\b(expected|got|empty|matrix)\b", ru), ru
    return ru


def test_a_covariance_of_the_wrong_shape_in_russian(doc) -> None:
    bad = copy.deepcopy(doc)
    bad["uncertainty"]["covariance"] = [[1.0]]
    with pytest.raises(SessionError) as info:
        Calibration.from_json(bad, "c.json")
    n = len(doc["uncertainty"]["parameters"])
    assert info.value.path == "uncertainty.covariance"
    assert f"ожидалась конечная матрица чисел {n}×{n}" in _russian(info.value)
    assert f"expected a finite {n}×{n} matrix" in info.value.text("en")


def test_a_negative_variance_in_russian(doc) -> None:
    bad = copy.deepcopy(doc)
    key = next(iter(bad["uncertainty"]["bias_variance"]))
    bad["uncertainty"]["bias_variance"][key] = -1.0
    with pytest.raises(SessionError) as info:
        Calibration.from_json(bad, "c.json")
    assert "ожидалось конечное число ≥ 0; записано -1.0" in _russian(info.value)


def test_certificate_facts_in_russian(doc) -> None:
    from app.core.lab import load_lab_settings
    from app.report.facts import read_facts

    lab = load_lab_settings()
    for change, path, russian in [
        (lambda d: d["session"].update(started_utc="12.12.2026 08:00"), "session.started_utc", "ожидалось время UTC"),
        (lambda d: d["session"].update(operator="  "), "session.operator", "пусто: здесь нужно значение"),
        (lambda d: d["uncertainty"].update(by_zenith=[]), "uncertainty.by_zenith", "пусто: U указывается"),
    ]:
        bad = copy.deepcopy(doc)
        change(bad)
        with pytest.raises(SessionError) as info:
            read_facts(Calibration.from_json(bad, "c.json"), lab, "c.json")
        assert info.value.path == path and russian in _russian(info.value), info.value.text("ru")


def test_files_that_cannot_be_written_are_named_in_russian(tmp_path) -> None:
    """A NaN in a file about to be written, a PDF cut short, a recording that cannot be written."""
    from app.core.fileio import OutputError, check_pdf, dumps_strict
    from app.probe.recording import RecordingWriter

    with pytest.raises(OutputError) as info:
        dumps_strict({"bias": [1.0, float("nan")]}, "c.json")
    assert (
        info.value.text("ru") == "c.json: $.bias[1]: не конечное число; файл, который не был бы JSON, не записывается"
    )
    short = tmp_path / "c.pdf"
    short.write_bytes(b"%PDF-1.4\n")
    with pytest.raises(OutputError) as info:
        check_pdf(short)
    assert info.value.text("ru").startswith(f"{short}: PDF записан не полностью (9 байт)")
    (tmp_path / "r.inclrec").write_text("kept")
    with pytest.raises(OutputError) as info:
        RecordingWriter(tmp_path / "r.inclrec")
    assert "запись никогда не заменяет файл" in info.value.text("ru")
