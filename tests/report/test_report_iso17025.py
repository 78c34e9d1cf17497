"""Acceptance of issue 8 point 3: what ISO/IEC 17025:2017 §7.8.2 / §7.8.4 ask of a calibration
certificate is on the English and the Russian certificate, as pdftotext reads them."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from app.core.session import write_session
from app.core.simulate import simulate_session

pytestmark = [
    pytest.mark.gui,
    pytest.mark.slow,
    pytest.mark.skipif(shutil.which("pdftotext") is None, reason="needs poppler-utils"),
]

LAB = {
    "en": {
        "name": "Borehole Instruments Calibration Lab",
        "address": "12 Survey Road, Tver",
        "location": "Stand hall 2",
        "authorised_by": "A. Petrova",
        "authorised_title": "Head of the laboratory",
    },
    "ru": {
        "name": "Лаборатория калибровки скважинных приборов",
        "address": "Тверь, ул. Геофизиков, 12",
        "location": "Зал стендов 2",
        "authorised_by": "Петрова А. А.",
        "authorised_title": "Начальник лаборатории",
    },
}
NAMES = {
    "en": ("J. Smith", "North Drilling Ltd", "Stand 2"),
    "ru": ("Иванов И. И.", "ООО «Северное бурение»", "Стенд 2"),
}
STAND = {"stand_certificate": "СК-0417/2026", "quadrant_certificate": "КВ-112/2025"}


def _pdftotext(pdf: Path, page: int | None = None, layout: bool = True) -> str:
    args = ["pdftotext"] + (["-layout"] if layout else []) + (["-f", str(page), "-l", str(page)] if page else [])
    args += [str(pdf), "-"]
    return subprocess.run(args, capture_output=True, text=True, check=True).stdout


def _pages(pdf: Path) -> int:
    out = subprocess.run(["pdfinfo", str(pdf)], capture_output=True, text=True, check=True).stdout
    return int(re.search(r"Pages:\s+(\d+)", out).group(1))


def _make(tmp: Path, lang: str, monkeypatch: pytest.MonkeyPatch, interval: int | None = None) -> Path:
    from app.export import export, solve_file

    cfg = tmp / f"config-{lang}-{interval}"
    cfg.mkdir()
    (cfg / "lab_settings.json").write_text(
        json.dumps({**LAB[lang], "recalibration_interval_months": interval}), encoding="utf-8"
    )
    name = "Стенд 2 лаборатории" if lang == "ru" else "Stand 2 of the laboratory"
    (cfg / "stand_profile.json").write_text(json.dumps({"name": name, **STAND}), encoding="utf-8")
    monkeypatch.setenv("INCLICAL_CONFIG_DIR", str(cfg))
    session, _ = simulate_session(7, verification=True)
    operator, customer, site = NAMES[lang]
    session.operator = operator
    session.extra["customer"] = customer
    session.site = {**session.site, "name": site, "stand": site, "field_source": "WMM2025, 2026-12-12"}
    session.probe = {**session.probe, "board": "IB-7 rev C", "firmware": "2.4.1"}
    path = tmp / f"{lang}-{interval}.session.json"
    write_session(session, path)
    out = tmp / f"out-{lang}-{interval}"
    assert export(solve_file(path), out, lang) == 0
    return out


@pytest.fixture(scope="module")
def made(tmp_path_factory):
    mp = pytest.MonkeyPatch()
    tmp = tmp_path_factory.mktemp("iso")
    try:
        yield {lang: _make(tmp, lang, mp) for lang in ("en", "ru")} | {"due": _make(tmp, "en", mp, 12)}
    finally:
        mp.undo()


@pytest.fixture(scope="module")
def text(made):
    return {k: _pdftotext(v / "certificate.pdf") for k, v in made.items()}


@pytest.fixture(scope="module")
def raw(made):
    """Reading order (a table cell's lines stay together), for values that wrap in a cell."""
    return {k: _flat(_pdftotext(v / "certificate.pdf", layout=False)) for k, v in made.items()}


def _near(t: str, label: str, value: str, window: int = 300) -> bool:
    """`value` printed within `window` characters of `label` (a signature block's row)."""
    i = t.find(label)
    return i >= 0 and value in t[max(0, i - window) : i + window]


def _flat(t: str) -> str:
    return re.sub(r"\s+", " ", t)


def test_title(text):
    assert "Calibration certificate" in text["en"] and "Сертификат калибровки" in text["ru"]


@pytest.mark.parametrize("lang", ["en", "ru"])
def test_laboratory_name_address_and_place_of_work(raw, lang):
    t = raw[lang]
    for key in ("name", "address", "location"):
        assert LAB[lang][key] in t, key


@pytest.mark.parametrize("lang", ["en", "ru"])
def test_page_x_of_y_on_every_page_and_a_clear_end(made, lang):
    pdf = made[lang] / "certificate.pdf"
    n = _pages(pdf)
    word = "Page {} of {}" if lang == "en" else "Лист {} из {}"
    for k in range(1, n + 1):
        assert word.format(k, n) in _pdftotext(pdf, k), k
    end = "End of certificate" if lang == "en" else "Конец сертификата"
    assert end in _pdftotext(pdf, n)
    calib_id = re.search(r"(0007-\d{8})", _pdftotext(pdf, 1))
    assert calib_id, "the calibration's unique identification is on page 1"


@pytest.mark.parametrize("lang", ["en", "ru"])
def test_customer_and_the_item_with_board_and_firmware(text, lang):
    t = _flat(text[lang])
    assert NAMES[lang][1] in t and "SIM-33" in t and "0007" in t
    assert "IB-7 rev C" in t and "2.4.1" in t


def test_dates_calibrated_and_issued(text):
    """A draft (what export writes) is not issued yet: its date of issue is the approval's
    (tests/report/test_report_approver.py reads an approved one)."""
    t = _flat(text["en"])
    assert re.search(r"Calibration date 2026-12-12", t) and "Date of issue not issued (a draft)" in t
    r = _flat(text["ru"])
    assert "Дата калибровки 2026-12-12" in r and "Дата выдачи не выдан (проект)" in r


def test_method_models_software_and_deviations(text):
    t = _flat(text["en"])
    assert "hybrid (Grinev, Korolev, Sitnikov)" in t and "by the sign of the axis itself, degree" in t
    assert re.search(r"Software inclical \d+\.\d+", t) and "Deviations from the method none" in t


@pytest.mark.parametrize("lang", ["en", "ru"])
def test_verification_table_has_reference_measured_error_and_u_k2_for_each_angle(made, text, lang):
    cal = json.loads((made[lang] / "calibration.json").read_text())
    t = text[lang]
    assert "U (k = 2)" in t
    for head in ("zenith angle", "azimuth", "toolface") if lang == "en" else ("зенитный угол", "азимут", "отклонителя"):
        assert head in t
    for v in cal["verification"]:
        row = next(ln for ln in t.splitlines() if ln.strip().startswith(v["id"] + " "))
        cells = [
            f"{v['reference']['zenith_deg']:.2f}°",
            f"{v['computed']['zenith_deg']:.2f}°",
            f"{v['error']['zenith_deg']:+z.3f}°",  # z: an error that rounds to zero prints +0.000, never -0.000
            f"{v['error_uncertainty']['zenith_deg']:.3f}°",
            f"{v['computed']['toolface_deg']:.2f}°",
            f"{v['uncertainty']['toolface_deg']:.3f}°",
        ]
        if v["error"]["azimuth_deg"] is not None:
            cells += [f"{v['error']['azimuth_deg']:+z.3f}°", f"{v['error_uncertainty']['azimuth_deg']:.3f}°"]
        for c in cells:
            assert c in row, (v["id"], c, row)
    ez = max(abs(v["error"]["zenith_deg"]) for v in cal["verification"])
    label = (
        "Maximum absolute error: zenith angle" if lang == "en" else "Максимальная абсолютная погрешность: зенитный угол"
    )
    assert f"{label} {ez:.3f}°" in _flat(t)


@pytest.mark.parametrize("lang", ["en", "ru"])
def test_conditions_temperature_field_dip_source_and_delta_alpha(made, text, lang):
    cal = json.loads((made[lang] / "calibration.json").read_text())
    t = _flat(text[lang])
    assert f"{cal['temperature']['min_c']:.1f} … {cal['temperature']['max_c']:.1f} °C" in t
    assert f"{cal['session']['site']['total_field_nt']:.0f} " + ("nT" if lang == "en" else "нТл") in t
    assert f"{cal['session']['site']['dip_deg']:.2f}°" in t and "WMM2025, 2026-12-12" in t
    assert f"{cal['azimuth_offset_deg']:+z.3f}°" in t


@pytest.mark.parametrize("lang", ["en", "ru"])
def test_traceability_names_the_stand_and_quadrant_certificates(text, lang):
    t = _flat(text[lang])
    assert STAND["stand_certificate"] in t and STAND["quadrant_certificate"] in t


def test_decision_rule_states_the_tolerance_and_how_u_is_used(text):
    t = _flat(text["en"])
    assert "Decision rule" in t and "zenith ±0.1°, azimuth ±0.5°" in t
    assert "ILAC-G8" in t and "|error| + U ≤ tolerance" in t and "Statement of conformity" in t
    r = _flat(text["ru"])
    assert "Правило принятия решения" in r and "|погрешность| + U ≤ допуска" in r


def test_results_relate_only_to_the_item_and_who_calibrated_and_authorises(text):
    t, r = _flat(text["en"]), _flat(text["ru"])
    assert "The results relate only to the item calibrated." in t
    assert "Результаты относятся только к прошедшему калибровку объекту." in r
    en, ru = text["en"], text["ru"]
    # a draft: not approved yet, to be approved by the lab's signatory (the approved
    # certificate names its approver: tests/report/test_report_approver.py)
    assert _near(en, "Calibrated by", "J. Smith") and _near(en, "not approved yet", "to be approved by A. Petrova")
    assert _near(en, "to be approved by", "Head of the laboratory")
    assert _near(ru, "Калибровку выполнил", "Иванов И. И.") and _near(ru, "ещё не утверждён", "Петрова А. А.")


@pytest.mark.parametrize("lang", ["en", "ru"])
def test_annex_coefficients_fit_budget_curves_residuals_and_sha(made, text, lang):
    cal = json.loads((made[lang] / "calibration.json").read_text())
    t = _flat(text[lang])
    for b in cal["accelerometer"]["bias"] + cal["magnetometer"]["bias"]:
        assert f"{b:.2f}" in t
    words = (
        (
            "A.1 Calibration coefficients",
            "A.2 Fit quality per stage",
            "A.3 Uncertainty budget",
            "Fig. 1. Accelerometer nonlinearity",
            "Fig. 2. Magnetometer nonlinearity",
            "A.5 Residuals per position",
        )
        if lang == "en"
        else (
            "П.1 Калибровочные коэффициенты",
            "П.2 Качество подгонки по этапам",
            "П.3 Бюджет неопределённости",
            "Рис. 1. Нелинейность акселерометров",
            "Рис. 2. Нелинейность магнитометров",
            "П.5 Невязки по положениям",
        )
    )
    for w in words:
        assert w in t, w
    for pid in ("A0-0", "A2-7", "M-23"):
        assert re.search(rf"{pid} [+-]\d\.\de-\d\d", t), pid
    assert cal["session_sha256"] in t


def test_nonlinearity_figures_are_drawn_and_titled_with_their_triad(made):
    """The figure titles are drawn in the images (the text layer cannot show them): the
    figures are there as images, and their captions name the triad."""
    out = subprocess.run(["pdfimages", "-list", str(made["en"] / "certificate.pdf")], capture_output=True, text=True)
    if out.returncode != 0:
        pytest.skip("pdfimages not available")
    assert len(out.stdout.strip().splitlines()) - 2 >= 3


@pytest.mark.parametrize("lang", ["en", "ru"])
def test_session_and_calibration_files_are_embedded_byte_for_byte(made, lang, tmp_path):
    from pypdf import PdfReader

    pdf = PdfReader(str(made[lang] / "certificate.pdf"))
    files = {name: data[0] for name, data in pdf.attachments.items()}
    assert files["calibration.json"] == (made[lang] / "calibration.json").read_bytes()
    session = [n for n in files if n.endswith(".session.json")]
    assert len(session) == 1 and files[session[0]] == (made[lang].parent / session[0]).read_bytes()


def test_no_recalibration_date_unless_the_lab_asks(text):
    assert "Recalibration" not in text["en"] and "повторную калибровку" not in text["ru"]
    assert re.search(r"Recalibration recommended by the laboratory before 2027-12-12", _flat(text["due"]))


#: identifiers a Russian certificate may carry in Latin letters: units, standards, file names,
#: the software's name, the probe's model, hardware and data identifiers
ALLOWED_LATIN = re.compile(
    r"UTC|GUM|JCGM|ILAC-G8|SHA-256|WMM\d*|SIM-33|IB-7 rev C|inclical|PDF|"
    r"[\w.-]+\.json|[\w./-]+\.json|\b[xyzgvcbsHkUunδ]\b|\|[vB]\||v\^?\d|sgn|ppm|rev"
)


def _english_phrases(t: str) -> list[str]:
    words = re.findall(r"[A-Za-z]{2,}(?:[ -][A-Za-z]{2,})*", ALLOWED_LATIN.sub(" ", t))
    return [w for w in words if len(w.split()) >= 2 or len(w) >= 4]


def test_russian_certificate_contains_no_english_sentence(text):
    assert len(_english_phrases(text["en"])) > 50, "the scan must find the English of the English certificate"
    assert not _english_phrases(text["ru"]), sorted(set(_english_phrases(text["ru"])))
