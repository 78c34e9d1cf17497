"""Page breaks of the certificate: a heading never ends a page, a value never loses its unit
to the next line (so a verification row is one line and is not cut by a page boundary)."""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path

import pytest
from calibration_fixture import solved
from pdf_tools import pdf_layout_text
from PySide6.QtCore import QSizeF
from PySide6.QtGui import QTextBlock, QTextDocument

from app.core.results import Notice
from app.report import pagination
from app.report.certificate import write_certificate
from app.report.qtapp import ensure_gui_app
from app.report.strings import strings_for

PAGE = QSizeF(300.0, 200.0)
LINE = "Line of body text."


def _doc(html: str) -> QTextDocument:
    ensure_gui_app()
    doc = QTextDocument()
    doc.setDocumentMargin(0)
    doc.setHtml(f'<html><body style="font-size: 10px;">{html}</body></html>')
    doc.setPageSize(PAGE)
    return doc


def _page(doc: QTextDocument, block: QTextBlock) -> int:
    return int(doc.documentLayout().blockBoundingRect(block).top() // PAGE.height())


def _heading(doc: QTextDocument) -> QTextBlock:
    block = doc.begin()
    while block.isValid() and block.blockFormat().headingLevel() == 0:
        block = block.next()
    assert block.isValid(), "no heading in the document"
    return block


def _orphaned_heading_doc() -> QTextDocument:
    """Body lines, a heading, then its paragraph: the first count of lines where the heading
    is the last thing on page 1 and its paragraph starts page 2."""
    for n in range(1, 60):
        doc = _doc(
            f'{"".join(f"<p>{LINE}</p>" for _ in range(n))}<h3 style="font-size: 10px;">9. Heading</h3>'
            f"<p>Its first paragraph.</p>"
        )
        h = _heading(doc)
        if _page(doc, h) == 0 and _page(doc, h.next()) == 1:
            return doc
    raise AssertionError("no line count leaves the heading alone at the page foot")


def test_a_heading_left_at_the_page_foot_moves_to_the_next_page_with_its_text() -> None:
    doc = _orphaned_heading_doc()
    assert pagination.keep_headings_with_next(doc) >= 1
    h = _heading(doc)
    assert _page(doc, h) == 1 and _page(doc, h.next()) == 1


# ---- the certificate as printed -------------------------------------------------------------

#: warnings of different lengths: each count shifts the sections after "8." down the page,
#: so across the counts headings and rows fall at every height of a page foot
WARNINGS = tuple(
    Notice.of("temperature_range", range_c=5.5 + i, limit_c=5.0)
    if i % 2
    else Notice.of("not_estimable", fields=", ".join(["noise", "u_reading", "dip drift"][: 1 + i % 3]))
    for i in range(6)
)


def _pages(pdf: Path) -> list[list[str]]:
    """Each page's non-empty lines, the footer (last line) left off."""
    return [
        [ln for ln in page.splitlines() if ln.strip()][:-1] for page in pdf_layout_text(pdf).split("\f") if page.strip()
    ]


def _headings(s: dict[str, str]) -> set[str]:
    return {v for k, v in s.items() if k.startswith("sec_")}


@pytest.fixture(scope="module")
def certificates(tmp_path_factory: pytest.TempPathFactory) -> list[tuple[str, Path]]:
    d = tmp_path_factory.mktemp("paged")
    base, out = solved(), []
    for lang in ("ru", "en"):
        for n in range(len(WARNINGS) + 1):
            pdf = d / f"{lang}-{n}.pdf"
            write_certificate(dataclasses.replace(base, notices=WARNINGS[:n]), pdf, lang)
            out.append((lang, pdf))
    return out


def test_no_unit_or_value_piece_starts_a_line_of_the_certificate(certificates: list[tuple[str, Path]]) -> None:
    for _lang, pdf in certificates:
        for n, page in enumerate(_pages(pdf), 1):
            bad = [ln for ln in page if re.match(r"\s*°", ln)]
            assert not bad, f"{pdf.name} page {n}: a line starts with the degree sign: {bad}"


def test_no_page_of_the_certificate_ends_with_a_section_heading(certificates: list[tuple[str, Path]]) -> None:
    for lang, pdf in certificates:
        headings = _headings(strings_for(lang))
        for n, page in enumerate(_pages(pdf), 1):
            assert page, f"{pdf.name} page {n} is empty"
            assert page[-1].strip() not in headings, f"{pdf.name} page {n} ends with the heading {page[-1].strip()!r}"


def test_verification_values_keep_their_degree_sign(certificates: list[tuple[str, Path]]) -> None:
    """Every verification row prints its azimuths whole, e.g. "250.25°", on the row's line."""
    cal = solved()
    for _lang, pdf in certificates[:1] + certificates[len(WARNINGS) + 1 :][:1]:
        text = pdf_layout_text(pdf)
        for v in cal.verification:
            line = next(ln for ln in text.splitlines() if re.match(rf"\s*{re.escape(v.id)}\s", ln))
            assert f"{v.reference_azimuth_deg:.2f}°" in line, (pdf.name, line)
            if v.azimuth_deg is not None:
                assert f"{v.azimuth_deg:.2f}°" in line, (pdf.name, line)
