"""Write the calibration certificate as an A4 PDF (the entry point of app.report).

Layout: QTextDocument in points. The writer's page is A4 with margins in millimetres; the
document's page size is the writer's paint rectangle in points (less a footer strip), so
1 layout unit prints as 1 pt whatever the writer's resolution. Pages are painted one by one
so each gets a footer with the certificate number and "page n of N".
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path

from PySide6.QtCore import QMarginsF, QPointF, QRectF, QSizeF, Qt, QUrl
from PySide6.QtGui import (
    QColor,
    QFont,
    QImage,
    QPageLayout,
    QPageSize,
    QPainter,
    QPdfWriter,
    QTextDocument,
    QTextOption,
)

from app.core.calibration import Calibration
from app.core.errors import InclicalError
from app.core.fileio import OutputError, StagedFile, check_pdf, describe_os_error, pause_point
from app.core.lab import LabSettings, load_lab_settings, recalibration_due

from . import desk_sections, figures, iso, pagination, sections
from .facts import Facts, read_facts
from .issue import DRAFT, Issue
from .plot import FONT, SCALE
from .qtapp import ensure_gui_app
from .strings import strings_for
from .values import date_part

MARGINS_MM = QMarginsF(15.0, 12.0, 15.0, 10.0)  # left, top, right, bottom
FOOTER_PT = 16.0
RESOLUTION_DPI = 600  # the writer's device resolution; layout does not depend on it


def write_certificate(
    calibration: Calibration,
    path: str | Path,
    lang: str = "en",
    issue: Issue = DRAFT,
    attachments: dict[str, bytes] | None = None,
    source: str = "<calibration>",
) -> None:
    """Write `calibration` as a PDF certificate at `path`; `source` names its file in errors.

    `attachments` (file name → bytes) are embedded in the PDF; by default the calibration.json
    and the session file named in it, where they lie beside the certificate, else the
    calibration as given.

    `issue` is its approval state: the default, a draft, has no number and "DRAFT — not
    approved" on every page; a final one (from `inclical review --approve`) its number.

    The PDF is rendered to a temporary sibling, checked to be a whole PDF and only then
    renamed to `path` (app.core.fileio): a full disk or a signal leaves the previous file, or
    none, never a cut-short certificate. Raises InclicalError (OutputError for the file,
    facts.CertificateDataError for a field the certificate must state and the calibration
    lacks) so the CLI exits 2 with one line.
    """
    staged = stage_certificate(calibration, path, lang, issue, attachments, source)
    try:
        staged.commit()
    finally:
        staged.discard()


def stage_certificate(
    calibration: Calibration,
    path: str | Path,
    lang: str = "en",
    issue: Issue = DRAFT,
    attachments: dict[str, bytes] | None = None,
    source: str = "<calibration>",
) -> StagedFile:
    """Render and check the certificate into a temporary sibling of `path`; the caller commits.

    For callers that must order several renames (the export: the calibration, then its certificate).
    What the certificate must state is read first: a missing field stops it before any file.
    """
    s = strings_for(lang)
    facts = read_facts(calibration, load_lab_settings(), source)
    staged = StagedFile(path, check=check_pdf, make_folder=False)
    try:
        files = attachments if attachments is not None else default_attachments(facts, staged.path)
        render_certificate(facts, staged.tmp, s, issue, files, str(staged.path))
        pause_point(staged.path, "rendered")
        staged.sync()
        staged.verify()
    except BaseException:
        staged.discard()
        raise
    return staged


def render_certificate(
    facts: Facts,
    out: Path,
    s: dict[str, str],
    issue: Issue = DRAFT,
    files: dict[str, bytes] | None = None,
    where: str | None = None,
) -> None:
    """Paint the certificate into the PDF file `out` and embed `files` (no checks, no rename:
    see write_certificate). `where` names the file in messages (the final name, not the
    temporary one)."""
    ensure_gui_app()
    files = files or {}
    doc = document_of(facts, s, issue, list(files))
    writer = QPdfWriter(str(out))
    writer.setResolution(RESOLUTION_DPI)
    writer.setPageLayout(
        QPageLayout(
            QPageSize(QPageSize.PageSizeId.A4),
            QPageLayout.Orientation.Portrait,
            MARGINS_MM,
            QPageLayout.Unit.Millimeter,
        )
    )
    number = issue.number or s["draft_mark"]
    writer.setTitle(f"{s['title']} {number}")
    writer.setCreator(sections.software(facts))
    footer = f"{s['cert_no']} {issue.number or s['draft_number']} · {sections.software(facts)}"
    mark = s["not_accepted"] if not facts.cal.accepted else s["draft_mark"] if issue.draft else ""
    name = where or str(out)
    _paint(doc, writer, footer, mark, s, name)
    del writer  # closes the file
    try:
        check_pdf(out)  # Qt reports no failed write: a cut-short PDF stops here, before pypdf reads it
        attach(out, files)
    except OutputError as e:
        raise OutputError(name, e.problem, e.code, e.params) from None
    except OSError as e:
        raise OutputError.coded(name, "cannot_write", reason=describe_os_error(e)) from None


def default_attachments(f: Facts, out: Path) -> dict[str, bytes]:
    """The calibration and session files beside the certificate (the calibration as written
    by its codec when its file is not there)."""
    files: dict[str, bytes] = {}
    cal_file = out.parent / "calibration.json"
    files["calibration.json"] = (
        cal_file.read_bytes()
        if cal_file.is_file()
        else json.dumps(f.cal.to_json(), ensure_ascii=False, indent=1).encode("utf-8")
    )
    name = f.session.file
    if (out.parent / name).is_file():
        files[name] = (out.parent / name).read_bytes()
    else:
        # a registered folder keeps the solved session as session.json (app/registry/folder.py):
        # the same bytes, embedded under the session's own name once its SHA-256 says so
        copy = out.parent / "session.json"
        data = copy.read_bytes() if copy.is_file() else b""
        if data and hashlib.sha256(data).hexdigest() == f.session_sha256:
            files[name] = data
    return files


def attach(pdf: Path, files: dict[str, bytes]) -> None:
    """Embed the data files in the PDF Qt wrote (QPdfWriter cannot attach files; pypdf, a
    maintained pure-Python PDF library, adds them as standard embedded files, §7.11.3)."""
    if not files:
        return
    from pypdf import PdfReader, PdfWriter

    writer = PdfWriter(clone_from=PdfReader(str(pdf)))
    for name, data in files.items():
        writer.add_attachment(name, data)
    tmp = pdf.with_name(pdf.name + ".attach.tmp")
    try:
        with open(tmp, "wb") as f:
            writer.write(f)
        os.replace(tmp, pdf)
    finally:
        tmp.unlink(missing_ok=True)


def build_document(
    cal: Calibration,
    s: dict[str, str],
    issue: Issue = DRAFT,
    lab: LabSettings | None = None,
    attached: list[str] | None = None,
    source: str = "<calibration>",
) -> QTextDocument:
    """The whole certificate as one QTextDocument (the review page shows it as is)."""
    return document_of(
        read_facts(cal, lab if lab is not None else load_lab_settings(), source), s, issue, attached or []
    )


def document_of(f: Facts, s: dict[str, str], issue: Issue = DRAFT, attached: list[str] | None = None) -> QTextDocument:
    """The certificate of `f` as one QTextDocument, figures attached as image resources."""
    cal = f.cal
    doc = QTextDocument()
    doc.setDefaultFont(_text_font(9))
    doc.setDocumentMargin(0)
    doc.setDefaultStyleSheet(sections.STYLESHEET)
    # lines break between words only: "250.25°" or "Погрешность" is never cut inside, so a
    # table's columns are at least as wide as their widest word
    option = doc.defaultTextOption()
    option.setWrapMode(QTextOption.WrapMode.WordWrap)
    doc.setDefaultTextOption(option)
    images: dict[str, QImage] = {
        "acc": figures.nonlinearity_figure(cal.accel.nonlinearity_curves(), s, s["fig_acc_title"]),
        "mag": figures.nonlinearity_figure(cal.mag.nonlinearity_curves(), s, s["fig_mag_title"]),
        "res": figures.residuals_figure(cal.fit.positions, s),
    }
    urls = {k: f"inclical-fig://{k}.png" for k in images}
    sizes = {k: (img.width() / SCALE, img.height() / SCALE) for k, img in images.items()}
    for k, img in images.items():
        doc.addResource(QTextDocument.ResourceType.ImageResource, QUrl(urls[k]), img)
    due = recalibration_due(date_part(f.session.started_utc), f.lab.recalibration_interval_months)
    html = "".join(
        [
            sections.header(f, s, issue),
            sections.status(f, s, desk_sections.approval(issue, s) if cal.accepted else ""),
            iso.laboratory(f, s),
            iso.item(f, s, issue),
            iso.method(f, s),
            iso.verification(f, s),
            desk_sections.as_found(issue, s),
            desk_sections.drift(issue, f.probe.model, s),
            iso.uncertainty_statement(f, s),
            iso.conditions(f, s),
            iso.traceability(f, s),
            sections.warnings(f, s),
            iso.statements(s, due),
            iso.signatures(f, s, issue),
            iso.annex_title(s),
            sections.coefficients(f, s),
            sections.fit_quality(f, s),
            iso.budget(f, s),
            sections.figures(s, urls, sizes),
            iso.residual_table(f, s),
            iso.data_files(f, s, attached or []),
            iso.end(s),
        ]
    )
    doc.setHtml(f'<html><body style="font-size: 9px;">{html}</body></html>')
    return doc


def _text_font(px: int) -> QFont:
    """The PDF text font: px because the layout unit is the point (see module docstring);
    no "fi" ligatures, which would make words like "Certificate" unsearchable in the PDF."""
    f = QFont(FONT)
    f.setPixelSize(px)
    for tag in ("liga", "clig"):
        f.setFeature(QFont.Tag(tag), 0)
    return f


def _paint(doc: QTextDocument, writer: QPdfWriter, footer: str, mark: str, s: dict[str, str], where: str) -> None:
    """Lay the document out on the writer's pages and paint each with its footer.

    `mark` (NOT ACCEPTED, DRAFT — not approved, or empty) is repeated in red on every page,
    so no single page of a rejected or unapproved calibration can pass for a certificate.
    """
    body = writer.pageLayout().paintRect(QPageLayout.Unit.Point)
    page = QSizeF(body.width(), body.height() - FOOTER_PT)
    doc.setPageSize(page)
    pagination.keep_headings_with_next(doc)
    total = doc.pageCount()
    painter = QPainter()
    if not painter.begin(writer):
        raise InclicalError.said("certificate_cannot_paint", file=where)
    try:
        k = writer.width() / body.width()  # device pixels per point
        painter.scale(k, k)
        small = _text_font(7)
        for n in range(total):
            if n:
                writer.newPage()
            painter.save()
            painter.translate(0, -n * page.height())
            doc.drawContents(painter, QRectF(0, n * page.height(), page.width(), page.height()))
            painter.restore()
            y = page.height() + 4
            painter.setPen(Qt.GlobalColor.darkGray)
            painter.drawLine(QPointF(0, y), QPointF(page.width(), y))
            painter.setFont(small)
            r = QRectF(0, y + 1.5, page.width(), FOOTER_PT - 5)
            painter.drawText(r, int(Qt.AlignmentFlag.AlignLeft | Qt.AlignmentFlag.AlignVCenter), footer)
            painter.drawText(
                r,
                int(Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter),
                s["page"].format(n=n + 1, total=total),
            )
            if mark:
                painter.save()
                painter.setPen(QColor("#b71c1c"))
                bold = _text_font(8)
                bold.setBold(True)
                painter.setFont(bold)
                painter.drawText(r, int(Qt.AlignmentFlag.AlignHCenter | Qt.AlignmentFlag.AlignVCenter), mark)
                painter.restore()
    finally:
        painter.end()
