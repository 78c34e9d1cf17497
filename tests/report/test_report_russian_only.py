"""The Russian certificate holds no English: every warning and failed gate in Russian too.

The scan is a word list: every Latin word of three letters or more on the Russian
certificate must be a symbol, an abbreviation of a standard, a file name or a value the
operator typed (probe model, stand, operator). The same scan run on the English
certificate finds hundreds of words, so it is a scan that can fail.
"""

from __future__ import annotations

import re

import pytest
from pdf_tools import pdf_text

from app.core.calibration import Calibration
from app.core.plan import STAGE_VERIFY
from app.core.simulate import OperatorSlip, simulate_session

#: Latin words the Russian certificate may hold: standards, symbols, the program's name
ALLOWED = {
    "UTC",
    "SHA",
    "ILAC",
    "GUM",
    "JCGM",
    "WMM",
    "inclical",
    "json",
    "calibration",
    "session",
    "stand_profile",
    "lab_settings",
    "resources",
    "probe_models",
    "null",
    "PDF",
}


def _data_words(doc: dict) -> set[str]:
    """What the operator typed and the files named: may be in any script."""
    s = doc.get("session", {})
    typed = [
        s.get("operator"),
        s.get("customer"),
        (s.get("site") or {}).get("name"),
        s.get("file"),
        doc.get("probe", {}).get("model"),
        doc.get("probe", {}).get("serial"),
    ]
    return {w for t in typed if isinstance(t, str) for w in re.findall(r"[A-Za-z_]+", t)}


def english_words(text: str, doc: dict) -> list[str]:
    ok = ALLOWED | _data_words(doc)
    text = re.sub(r"\b[0-9a-f]{12,}\b", " ", text)  # SHA-256 digests
    return [w for w in re.findall(r"[A-Za-z][A-Za-z_]{2,}", text) if w not in ok]


def _warm(session) -> None:
    """The board warms by 8 °C over the session: the temperature warning."""
    for k, p in enumerate(session.positions):
        p.samples[:, 6] += 8.0 * k / len(session.positions)


def _solved(session, tmp_path_factory) -> dict:
    """calibration.json as the export writes it (solved from the session file's bytes)."""
    from app.core.session import write_session
    from app.export import solve_file

    path = tmp_path_factory.mktemp("session") / "s.session.json"
    write_session(session, path)
    return solve_file(path).document()


@pytest.fixture(scope="module")
def warned(tmp_path_factory) -> dict:
    """An accepted calibration with every kind of warning a real session gives: the site's dip
    and total field far from the geomagnetic model, and a board that warmed up."""
    session, _ = simulate_session(12, verification=True)
    _warm(session)
    session.extra.pop("simulated", None)  # a real session's site is checked against the model
    session.site["dip_deg"], session.site["total_field_nt"] = 66.0, 45000.0
    doc = _solved(session, tmp_path_factory)
    assert doc["accepted"] and {n["code"] for n in doc["warning_codes"]} >= {
        "site_dip",
        "site_field",
        "temperature_range",
    }
    return doc


@pytest.fixture(scope="module")
def rejected(tmp_path_factory) -> dict:
    """A calibration that failed its gates: a misplaced position and a verification beyond tolerance."""
    session, _ = simulate_session(402, verification=True, slips={"A0-3": OperatorSlip("zenith", 25.0)})
    _warm(session)
    ver = next(p for p in session.positions if p.stage == STAGE_VERIFY and p.reference.get("zenith_deg") is not None)
    ver.reference["zenith_deg"] += 1.0
    doc = _solved(session, tmp_path_factory)
    assert {f["gate"] for f in doc["gate_failures"]} >= {"misplaced position", "verification"}
    return doc


def _certificate(doc: dict, lang: str, tmp_path) -> str:
    from app.report.certificate import write_certificate

    out = tmp_path / f"{lang}.pdf"
    write_certificate(Calibration.from_json(doc), out, lang)
    return pdf_text(out)


@pytest.mark.gui
@pytest.mark.parametrize("which", ["warned", "rejected"])
def test_the_russian_certificate_has_no_english_word(which, request, tmp_path):
    doc = request.getfixturevalue(which)
    text = _certificate(doc, "ru", tmp_path)
    assert english_words(text, doc) == []
    # the one rule for numbers: a decimal point in Russian too, never a decimal comma
    assert re.search(r"\d\.\d", text) and not re.search(r"\d,\d", text)
    if which == "warned":
        assert "наклонение места 66.0° отличается на" in text and "45000 нТл" in text
        assert "температура платы за сеанс изменилась на" in text
    else:
        assert "неверно установленное положение: A0-3 не ложится в плоскость 0" in text
        assert "проверка: проверка V-" in text and "погрешность зенитного угла" in text


@pytest.mark.gui
def test_the_scan_finds_the_english_of_the_english_certificate(rejected, tmp_path):
    """The same scan on the English certificate: it does see English when there is some."""
    found = english_words(_certificate(rejected, "en", tmp_path), rejected)
    assert len(found) > 200 and {"does", "plane", "redo", "verification"} <= set(found)


@pytest.mark.gui
def test_the_sections_of_an_approved_recalibration_are_russian_too(warned, tmp_path):
    """As found and drift (printed once the registry knows an earlier calibration): the
    verification is «проверка», the probe «прибор», and each drifted quantity is named in
    words, not as its JSON key."""
    from app.report.certificate import write_certificate
    from app.report.issue import Issue

    ref = {"zenith_deg": 30.0, "azimuth_deg": 120.0}
    issue = Issue(
        number="IC-000002",
        approved_by="Петров",
        approved_utc="2026-12-14T10:00:00Z",
        as_found=[
            {"id": "V-1", "reference": ref, "as_found": {"zenith_deg": 0.081, "azimuth_deg": -0.42}, "as_left": ref},
            {
                "id": "V-2",
                "reference": {"zenith_deg": 0.0, "azimuth_deg": None},
                "as_found": {"zenith_deg": 0.02, "azimuth_deg": None},
                "as_left": {"zenith_deg": 0.01, "azimuth_deg": None},
            },
        ],
        as_found_from="IC-000001, 2025-12-12",
        drift_flags=[
            {"quantity": q, "change": 0.0123, "limit": 0.002}
            for q in (
                "accelerometer.bias.x",
                "magnetometer.scale.z",
                "accelerometer.nonorthogonality.g2",
                "verification.azimuth_deg",
                "as_found.zenith_deg",
            )
        ],
        drift_since="IC-000001, 2025-12-12",
    )
    out = tmp_path / "ru.pdf"
    write_certificate(Calibration.from_json(warned), out, "ru", issue)
    text = " ".join(pdf_text(out).split())
    assert english_words(text, warned) == []
    assert "Проверка до и после калибровки" in text and "пределы модели прибора" in text
    assert "акселерометры, смещение x" in text and "магнитометры, масштаб z" in text
    assert "наибольшая погрешность проверки до калибровки, зенитный угол" in text
    assert not re.search("поверк|зонд", text, re.IGNORECASE)
