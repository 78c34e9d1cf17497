"""The certificate says which board temperatures its U holds for, as the customer reads it
(pdftotext): with temperature terms, U by zenith over the calibrated range and at T₀, and U at
temperatures away from T₀ — the figures of app/core/temperature_u.py, from the budget; without
them, the calibrated range and that U does not cover the uncorrected drift outside it."""

from __future__ import annotations

import functools
from pathlib import Path

import pytest
from pdf_tools import pdf_text
from test_report_russian_only import english_words

from app.core.calibration import Calibration
from app.core.simulate import simulate_session
from app.core.temperature_u import statement
from app.report.certificate import write_certificate

pytestmark = [pytest.mark.gui, pytest.mark.slow]

WORDS = {
    "en": {
        "table": "board temperature",
        "t0": "about T₀ = {t0} °C;",
        "range": "board temperature {lo} °C … {hi} °C, the calibration's range: the largest U within it",
        "unknown": "not reported",
        "no_terms": "U holds for board temperatures {lo} °C … {hi} °C, the calibration's range",
        "not_covered": "U does not cover it",
        "extrapolate": "extrapolate",
    },
    "ru": {
        "table": "температура платы",
        "t0": "относительно T₀ = {t0} °C;",
        "range": "температура платы {lo} °C … {hi} °C, диапазон калибровки: наибольшая U в нём",
        "unknown": "не передана",
        "no_terms": "U действительна при температуре платы {lo} °C … {hi} °C, в диапазоне калибровки",
        "not_covered": "в U не входит",
        "extrapolate": "продолжают их",
    },
}


@functools.lru_cache(maxsize=2)
def _doc(family: str, folder: str) -> dict:
    from app.core.session import write_session
    from app.export import solve_file

    # drifting probe 4 keeps temperature terms in both triads (tests/core/test_temperature_u.py)
    session, _ = simulate_session(4, verification=True, family=family)
    path = Path(folder) / f"{family}.session.json"
    write_session(session, path)
    return solve_file(path).document()


@pytest.fixture(scope="module")
def docs(tmp_path_factory) -> dict[str, dict]:
    d = str(tmp_path_factory.mktemp("temp-u"))
    return {f: _doc(f, d) for f in ("drifting", "standard")}


@pytest.fixture(scope="module")
def texts(docs, tmp_path_factory) -> dict[tuple[str, str], str]:
    d = tmp_path_factory.mktemp("temp-u-pdf")
    out = {}
    for family, doc in docs.items():
        for lang in ("en", "ru"):
            pdf = d / f"{family}-{lang}.pdf"
            write_certificate(Calibration.from_json(doc), pdf, lang)
            out[family, lang] = pdf_text(pdf)
    return out


def _u(x: float) -> str:
    return f"{x:.3f}°"


@pytest.mark.parametrize("lang", ["en", "ru"])
def test_with_temperature_terms_u_is_stated_over_the_range_at_t0_and_away_from_it(docs, texts, lang):
    cal = Calibration.from_json(docs["drifting"])
    st = statement(cal)
    assert st is not None and st.reference_c is not None and st.range_rows is not None
    text, w = texts["drifting", lang], WORDS[lang]
    assert w["range"].format(lo=f"{st.min_c:.1f}", hi=f"{st.max_c:.1f}") in text
    assert w["t0"].format(t0=f"{st.reference_c:.2f}") in text
    # by zenith: the range's largest U, each angle's row in the printed order
    for q in ("zenith", "azimuth", "toolface"):
        row = " ".join(_u(getattr(r, q)) for r in st.range_rows)
        assert row in text, (q, row)
    # against the board temperature: every column's largest U of each angle, in order
    head = " ".join(f"{a.temperature_c:.1f} °C" for a in st.table if a.temperature_c is not None)
    assert head.split(" °C")[0] in text
    i = text.index(w["unknown"], text.index(w["table"] + " " + head.split(" ")[0]))
    after = text[i:]
    for k in range(3):
        row = " ".join(_u(a.largest()[k]) for a in st.table)
        assert row in after, (k, row)
    # and U grows away from T₀: the table's far columns are larger than T₀'s
    t0_col = next(a for a in st.table if a.temperature_c == st.reference_c).largest()
    far = st.table[-2].largest()  # the hottest shown
    assert all(f > t for f, t in zip(far, t0_col, strict=True))


@pytest.mark.parametrize("lang", ["en", "ru"])
def test_without_temperature_terms_the_range_only_and_no_figures_beyond(docs, texts, lang):
    cal = Calibration.from_json(docs["standard"])
    assert not cal.temperature_terms and cal.temperature is not None
    text, w = texts["standard", lang], WORDS[lang]
    lo, hi = f"{cal.temperature.min_c:.1f}", f"{cal.temperature.max_c:.1f}"
    assert w["no_terms"].format(lo=lo, hi=hi) in text and w["not_covered"] in text
    assert "T₀" not in text and w["extrapolate"] not in text  # no temperature table, no figures beyond


def test_the_russian_temperature_statement_has_no_english_word(docs, texts):
    assert english_words(texts["drifting", "ru"], docs["drifting"]) == []
