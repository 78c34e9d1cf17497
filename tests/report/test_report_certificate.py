"""The certificate PDF: what a lab reviewer and an archive's text search must find in it."""

from __future__ import annotations

from pathlib import Path

import pytest
from calibration_fixture import calibration, rejected
from pdf_tools import gray_pixels, page_count, pdf_text, render_page

from app.core.errors import InclicalError
from app.report.certificate import write_certificate


@pytest.fixture(scope="module")
def pdfs(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """The fixture calibration written once per language, plus the rejected one."""
    d = tmp_path_factory.mktemp("certs")
    out = {"en": d / "en.pdf", "ru": d / "ru.pdf", "rejected": d / "rejected.pdf", "rejected_ru": d / "rej_ru.pdf"}
    write_certificate(calibration(), out["en"], "en")
    write_certificate(calibration(), str(out["ru"]), lang="ru")
    write_certificate(rejected(), out["rejected"])
    write_certificate(rejected(), out["rejected_ru"], "ru")
    return out


def test_pdf_is_written_and_is_a_pdf(pdfs: dict[str, Path]) -> None:
    for pdf in pdfs.values():
        assert pdf.read_bytes()[:5] == b"%PDF-"
        assert 1 <= page_count(pdf) <= 8


def test_identity_and_status_are_printed(pdfs: dict[str, Path]) -> None:
    text = pdf_text(pdfs["en"])
    for expected in ("Calibration certificate", "0421-20261213", "BI-33", "0421", "Ivanov A. P.",
                     "Stand 2, Tver", "52400 nT", "Result: ACCEPTED", "inclical 0.1.0"):
        assert expected in text, expected
    assert "NOT ACCEPTED" not in text


def test_coefficients_of_both_triads_are_printed(pdfs: dict[str, Path]) -> None:
    text = pdf_text(pdfs["en"])
    accelerometer = ["-123.46", "87.21", "16384.12", "+1.2345e-03", "-8.7650e-04", "+7.0130e-04",
                     "+4.1000e-03", "-3.3000e-03"]
    magnetometer = ["312.80", "11876.61", "-2.2101e-03", "-1.7765e-03", "+1.8000e-03", "-1.5000e-03"]
    for value in accelerometer + magnetometer:
        assert value in text, value
    # the term name, its power set as a superscript (pdftotext puts a raised "2" either in
    # place or just before the word, depending on where the row falls on the page)
    assert "v2·H(+v)" in text or "2 v ·H(+v)" in text


def test_offset_dip_fit_and_uncertainty_are_printed(pdfs: dict[str, Path]) -> None:
    text = pdf_text(pdfs["en"])
    assert "Azimuth zero offset of the stand Δα +1.234°" in text
    assert "71.962°" in text
    assert "2.13e-04" in text and "2.88e-04" in text  # overall and plane-1 RMS
    assert "0.118°" in text  # magnetometer azimuth RMS
    assert "0.392°" in text and "Uncertainty of Δα (u): 0.038°" in text  # U of the azimuth at 10°
    assert "Uncertainty of the fitted dip δ (u): 0.012°" in text


def test_verification_table_and_max_errors(pdfs: dict[str, Path]) -> None:
    text = pdf_text(pdfs["en"])
    for vid in ("V-0", "V-1", "V-2", "V-3", "V-4"):
        assert vid in text, vid
    assert "359.71°" in text and "-0.290°" in text
    # max |error| over the table: zenith 0.090 (V-3), azimuth 0.480 (V-1); V-4's azimuth is undefined
    assert "Maximum absolute error: zenith angle 0.090°, azimuth 0.480°" in text


def test_warnings_sha_and_signature(pdfs: dict[str, Path]) -> None:
    text = pdf_text(pdfs["en"])
    assert "Position A1-3: residual 9.8 times the median of its plane" in text
    assert calibration()["session_sha256"] in text
    assert "Calibrated by" in text and "Authorised by" in text
    n = page_count(pdfs["en"])
    assert f"Page {n} of {n}" in text


def test_russian_certificate_has_russian_labels(pdfs: dict[str, Path]) -> None:
    text = pdf_text(pdfs["ru"])
    for expected in ("Сертификат калибровки", "КАЛИБРОВКА ПРИНЯТА", "Заводской номер", "зенитный угол",
                     "азимут", "угол установки отклонителя", "Сдвиг нуля азимута установки Δα",
                     "Калибровку выполнил", "Лист 1 из"):
        assert expected in text, expected
    assert "Calibration certificate" not in text
    assert "+1.2345e-03" in text and "V-3" in text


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


def test_missing_optional_keys_still_give_a_certificate(tmp_path: Path) -> None:
    pdf = tmp_path / "bare.pdf"
    write_certificate({"format": "inclical.calibration", "version": 1, "probe": {"serial": "0999"},
                       "accelerometer": {"bias": [1.0, "x", None]}, "verification": [{"id": "V-7"}]}, pdf)
    text = pdf_text(pdf)
    assert "0999" in text and "V-7" in text and "1.00" in text
    assert "NOT ACCEPTED" in text  # no "accepted": true means not accepted
    assert text.count("—") > 20  # every absent value is shown as a dash


def test_unwritable_paths_raise_one_line_inclical_errors(tmp_path: Path) -> None:
    cases = [tmp_path / "no-such-folder" / "certificate.pdf", tmp_path]
    for bad in cases:
        with pytest.raises(InclicalError) as err:
            write_certificate(calibration(), bad)
        message = str(err.value)
        assert str(bad) in message and "\n" not in message
        assert err.value.exit_code == 2
    assert not (tmp_path / "no-such-folder").exists()


def test_unknown_language_is_a_usage_error(tmp_path: Path) -> None:
    with pytest.raises(InclicalError, match="de"):
        write_certificate(calibration(), tmp_path / "c.pdf", "de")
    assert not (tmp_path / "c.pdf").exists()
