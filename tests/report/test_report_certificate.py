"""The certificate PDF of the demo session's real calibration: what a lab reviewer and an
archive's text search must find in it, in English and Russian."""

from __future__ import annotations

import dataclasses
import math
import re
from pathlib import Path

import pytest
from calibration_fixture import rejected, solved
from pdf_tools import gray_pixels, page_count, pdf_layout_text, pdf_text, render_page

from app import __version__
from app.core.calibration import Calibration
from app.core.errors import InclicalError
from app.core.results import Noise, Notice
from app.report.certificate import write_certificate
from app.report.strings import EN, RU

NOTICE = Notice.of("temperature_range", range_c=6.2, limit_c=5.0)
WARNING = NOTICE.text("en")


def _warned() -> Calibration:
    """The demo calibration with one warning, so the warnings section has something to print."""
    return dataclasses.replace(solved(), notices=(NOTICE,))


@pytest.fixture(scope="module")
def cal() -> Calibration:
    return _warned()


@pytest.fixture(scope="module")
def pdfs(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """The demo calibration written once per language, plus the rejected one."""
    d = tmp_path_factory.mktemp("certs")
    out = {"en": d / "en.pdf", "ru": d / "ru.pdf", "rejected": d / "rejected.pdf", "rejected_ru": d / "rej_ru.pdf"}
    write_certificate(_warned(), out["en"], "en")
    write_certificate(_warned(), str(out["ru"]), lang="ru")
    write_certificate(rejected(), out["rejected"])
    write_certificate(rejected(), out["rejected_ru"], "ru")
    return out


def test_pdf_is_written_and_is_a_pdf(pdfs: dict[str, Path]) -> None:
    for pdf in pdfs.values():
        assert pdf.read_bytes()[:5] == b"%PDF-"
        assert 1 <= page_count(pdf) <= 8


def test_identity_and_status_are_printed(pdfs: dict[str, Path], cal: Calibration) -> None:
    text = pdf_text(pdfs["en"])
    site = cal.session["site"]
    cert_id = f"{cal.probe['serial']}-{cal.created_utc[:10].replace('-', '')}"
    for expected in (
        "Calibration certificate",
        cert_id,
        cal.probe["model"],
        cal.probe["serial"],
        cal.session["operator"],
        site["name"],
        f"{site['total_field_nt']:.0f} nT",
        "Result: ACCEPTED",
        f"inclical {__version__}",
    ):
        assert expected in text, expected
    assert "NOT ACCEPTED" not in text


def test_coefficients_of_both_triads_are_printed(pdfs: dict[str, Path], cal: Calibration) -> None:
    text = pdf_text(pdfs["en"])
    for triad in (cal.accel, cal.mag):
        for v in list(triad.bias) + list(triad.scale):
            assert f"{v:.2f}" in text, v
        for g in triad.nonorthogonality:
            assert f"{g:+.4e}" in text, g
        for c in triad.nl_coefficients.ravel():
            assert f"{c:+.4e}" in text, c
    # the term name, its power set as a superscript (pdftotext puts a raised "2" either in
    # place or just before the word, depending on where the row falls on the page)
    assert "v2·H(+v)" in text or "2 v ·H(+v)" in text


def test_offset_dip_fit_and_uncertainty_are_printed(pdfs: dict[str, Path], cal: Calibration) -> None:
    text = pdf_text(pdfs["en"])
    assert f"Azimuth zero offset of the stand Δα {cal.azimuth_offset_deg:+z.3f}°" in text
    assert f"{cal.dip_deg:.3f}°" in text
    fa = cal.fit.accelerometer
    assert f"{fa.rms:.2e}" in text and all(f"{p:.2e}" in text for p in fa.by_plane)
    assert f"{cal.fit.magnetometer.rms_azimuth_deg:.3f}°" in text
    budget = cal.uncertainty
    assert budget is not None
    at10 = next(r for r in budget.summary["by_zenith"] if r["zenith_deg"] == 10.0)
    assert f"{at10['U_azimuth_deg']:.3f}°" in text
    assert f"Uncertainty of Δα (u): {budget.summary['azimuth_offset_deg']:.3f}°" in text
    assert f"Uncertainty of the fitted dip δ (u): {budget.summary['dip_deg']:.3f}°" in text


def test_verification_table_and_max_errors(pdfs: dict[str, Path], cal: Calibration) -> None:
    text = pdf_text(pdfs["en"])
    for v in cal.verification:
        assert f" {v.id} " in text, v.id
        assert f"{v.azimuth_deg:.2f}°" in text and f"{v.zenith_error_deg:+z.3f}°" in text
    ez = max(abs(v.zenith_error_deg) for v in cal.verification if v.zenith_error_deg is not None)
    ea = max(abs(v.azimuth_error_deg) for v in cal.verification if v.azimuth_error_deg is not None)
    assert f"Maximum absolute error: zenith angle {ez:.3f}°, azimuth {ea:.3f}°" in text


def test_warnings_sha_and_signature(pdfs: dict[str, Path], cal: Calibration) -> None:
    text = pdf_text(pdfs["en"])
    assert WARNING in text
    assert NOTICE.text("ru") in pdf_text(pdfs["ru"])  # worded from its code in each language
    assert cal.session_sha256 in text
    assert "Calibrated by" in text and "Approved by" in text and "not approved yet: this is a draft" in text
    n = page_count(pdfs["en"])
    assert f"Page {n} of {n}" in text


def test_what_may_be_absent_is_said_in_words(pdfs: dict[str, Path], cal: Calibration) -> None:
    """The demo session names no customer, its probe reports no board or firmware, the
    shipped lab settings are empty, and six positions near vertical have no azimuth
    residual: each is stated in the certificate's language."""
    assert cal.session["customer"] == "" and "board" not in cal.probe
    en, ru = pdf_text(pdfs["en"]), pdf_text(pdfs["ru"])
    assert "Customer not given" in en and "Заказчик не указано" in ru
    assert "Board / firmware not reported by the probe" in en and "прибор не сообщает" in ru
    assert "Laboratory not set (lab_settings.json" in en and "не задана (lab_settings.json" in ru
    undefined = sum(p.azimuth_residual_deg is None for p in cal.fit.positions)
    assert undefined > 0 and en.count(" n/a") >= undefined and ru.count("не опр.") >= undefined


#: a dash alone in a table cell: apart from its neighbours by column gaps (two spaces or
#: more, or the line's end); a dash in a sentence ("DRAFT — not approved", a wrapped line
#: ending "… M —") has a word one space away
LONE_DASH = re.compile(r"(?:^|\s{2,})[—–-](?:\s{2,}|$)|^[—–-](?:\s{2,}|$)|\s{2,}[—–-]$")


@pytest.mark.parametrize("which", ["en", "ru", "rejected", "rejected_ru"])
def test_no_dash_stands_in_for_a_value(pdfs: dict[str, Path], which: str) -> None:
    lines = [ln.strip() for ln in pdf_layout_text(pdfs[which]).splitlines()]
    found = [ln for ln in lines if LONE_DASH.search(ln)]
    assert not found, found
    # the check would see it: the customer's row with a dash where "not given" is printed
    not_given = EN["not_given"] if which in ("en", "rejected") else RU["not_given"]
    row = next(ln for ln in lines if not_given in ln)
    assert LONE_DASH.search(row.replace(not_given, "—", 1)), row


def test_no_budget_and_no_verification_are_stated_not_left_blank(tmp_path: Path) -> None:
    """A calibration without a budget (the paper's gradient procedure), without verification
    positions, temperature readings or a noise estimate (one sample per position) is certified
    with those facts said in words."""
    nan3 = (math.nan, math.nan, math.nan)
    bare = dataclasses.replace(solved(), uncertainty=None, verification=(), temperature=None, noise=Noise(nan3, nan3))
    pdf = tmp_path / "bare.pdf"
    write_certificate(bare, pdf)
    text = pdf_text(pdf)
    assert text.count("No uncertainty budget was computed for this calibration.") == 2  # statement and annex
    assert "No verification positions were recorded." in text
    assert "Deviations from the method no verification positions were recorded" in text
    assert "No conformity statement" not in text  # no table, no decision to state
    assert "Board temperature not recorded in the session" in text
    assert "Accelerometers: n/a, n/a, n/a; Magnetometers: n/a, n/a, n/a" in text
    assert not [ln for ln in pdf_layout_text(pdf).splitlines() if LONE_DASH.search(ln.strip())]


def test_russian_certificate_has_russian_labels(pdfs: dict[str, Path], cal: Calibration) -> None:
    text = pdf_text(pdfs["ru"])
    for expected in (
        "Сертификат калибровки",
        "КАЛИБРОВКА ПРИНЯТА",
        "Заводской номер",
        "зенитный угол",
        "азимут",
        "угол установки отклонителя",
        "Сдвиг нуля азимута установки Δα",
        "Калибровку выполнил",
        "Лист 1 из",
    ):
        assert expected in text, expected
    assert "Calibration certificate" not in text
    assert f"{cal.accel.nonorthogonality[0]:+.4e}" in text and cal.verification[3].id in text


def test_rejected_calibration_shows_the_failed_gate_and_positions(pdfs: dict[str, Path]) -> None:
    text = pdf_text(pdfs["rejected"])
    assert "Result: NOT ACCEPTED" in text
    assert "misplaced-position: residual 9.8 times the median of plane 1 (positions: A1-3)" in text
    assert text.count("NOT ACCEPTED") >= 1 + page_count(pdfs["rejected"])  # status box + every footer
    ru = pdf_text(pdfs["rejected_ru"])
    assert "КАЛИБРОВКА НЕ ПРИНЯТА" in ru and "(положения: A1-3)" in ru


@pytest.mark.parametrize("which", ["en", "ru"])
def test_pages_render_and_are_not_blank(pdfs: dict[str, Path], tmp_path: Path, which: str) -> None:
    for page in range(1, page_count(pdfs[which]) + 1):
        px = gray_pixels(render_page(pdfs[which], page, tmp_path))
        assert px.shape[0] > px.shape[1] > 400  # A4 portrait at 60 dpi: 496 × 702
        ink = (px < 200).mean()
        assert px.std() > 10 and 0.01 < ink < 0.5, f"page {page}: std {px.std():.1f}, ink {ink:.3f}"


def test_unwritable_paths_raise_one_line_inclical_errors(tmp_path: Path) -> None:
    cases = [tmp_path / "no-such-folder" / "certificate.pdf", tmp_path]
    for bad in cases:
        with pytest.raises(InclicalError) as err:
            write_certificate(solved(), bad)
        message = str(err.value)
        assert str(bad) in message and "\n" not in message
        assert err.value.exit_code == 2
    assert not (tmp_path / "no-such-folder").exists()


def test_unknown_language_is_a_usage_error(tmp_path: Path) -> None:
    with pytest.raises(InclicalError, match="de"):
        write_certificate(solved(), tmp_path / "c.pdf", "de")
    assert not (tmp_path / "c.pdf").exists()
