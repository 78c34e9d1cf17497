"""Write the calibration certificate as an A4 PDF (the entry point of app.report).

Layout: QTextDocument in points. The writer's page is A4 with margins in millimetres; the
document's page size is the writer's paint rectangle in points (less a footer strip), so
1 layout unit prints as 1 pt whatever the writer's resolution. Pages are painted one by one
so each gets a footer with the certificate number and "page n of N".
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

from PySide6.QtCore import QMarginsF, QPointF, QRectF, QSizeF, Qt, QUrl
from PySide6.QtGui import QColor, QFont, QImage, QPageLayout, QPageSize, QPainter, QPdfWriter, QTextDocument

from app.core.errors import InclicalError
from app.core.fileio import OutputError, StagedFile, check_pdf, describe_os_error, pause_point
from app.core.lab import load_lab_settings, recalibration_due

from . import desk_sections, figures, iso, sections
from .issue import DRAFT, Issue
from .plot import FONT, SCALE
from .qtapp import ensure_gui_app
from .strings import strings_for
from .values import date_part, get

MARGINS_MM = QMarginsF(15.0, 12.0, 15.0, 10.0)  # left, top, right, bottom
FOOTER_PT = 16.0
RESOLUTION_DPI = 600  # the writer's device resolution; layout does not depend on it


def write_certificate(calibration: dict, path: str | Path, lang: str = "en", issue: Issue = DRAFT,
                      attachments: dict[str, bytes] | None = None) -> None:
    """Write `calibration` (decoded calibration.json) as a PDF certificate at `path`.

    `attachments` (file name → bytes) are embedded in the PDF; by default the calibration.json
    and the session file named in it, where they lie beside the certificate, else the
    calibration as given.

    `issue` is its approval state: the default, a draft, has no number and "DRAFT — not
    approved" on every page; a final one (from `inclical review --approve`) its number.

    The PDF is rendered to a temporary sibling, checked to be a whole PDF and only then
    renamed to `path` (app.core.fileio): a full disk or a signal leaves the previous file, or
    none, never a cut-short certificate. Raises InclicalError (OutputError for the file) so
    the CLI exits 2 with one line.
    """
    staged = stage_certificate(calibration, path, lang, issue, attachments)
    try:
        staged.commit()
    finally:
        staged.discard()


def stage_certificate(calibration: dict, path: str | Path, lang: str = "en", issue: Issue = DRAFT,
                      attachments: dict[str, bytes] | None = None) -> StagedFile:
    """Render and check the certificate into a temporary sibling of `path`; the caller commits.

    For callers that must order several renames (the export: the calibration, then its certificate).
    """
    s = strings_for(lang)
    if not isinstance(calibration, dict):
        raise InclicalError("certificate: the calibration is not a JSON object")
    staged = StagedFile(path, check=check_pdf, make_folder=False)
    try:
        files = attachments if attachments is not None else default_attachments(calibration, staged.path)
        render_certificate(calibration, staged.tmp, s, issue, files, str(staged.path))
        pause_point(staged.path, "rendered")
        staged.sync()
        staged.verify()
    except BaseException:
        staged.discard()
        raise
    return staged


def render_certificate(calibration: dict, out: Path, s: dict[str, str], issue: Issue = DRAFT,
                       files: dict[str, bytes] | None = None, where: str | None = None) -> None:
    """Paint the certificate into the PDF file `out` and embed `files` (no checks, no rename:
    see write_certificate). `where` names the file in messages (the final name, not the
    temporary one)."""
    ensure_gui_app()
    files = files or {}
    lab = load_lab_settings().to_json()
    doc = build_document(calibration, s, issue, lab, list(files))
    writer = QPdfWriter(str(out))
    writer.setResolution(RESOLUTION_DPI)
    writer.setPageLayout(QPageLayout(QPageSize(QPageSize.PageSizeId.A4), QPageLayout.Orientation.Portrait,
                                     MARGINS_MM, QPageLayout.Unit.Millimeter))
    number = issue.number or s["draft_mark"]
    writer.setTitle(f'{s["title"]} {number}')
    writer.setCreator(_software(calibration))
    footer = f'{s["cert_no"]} {issue.number or s["draft_number"]} · {_software(calibration)}'
    mark = s["not_accepted"] if get(calibration, "accepted") is not True else s["draft_mark"] if issue.draft else ""
    name = where or str(out)
    _paint(doc, writer, footer, mark, s, name)
    del writer  # closes the file
    try:
        check_pdf(out)   # Qt reports no failed write: a cut-short PDF stops here, before pypdf reads it
        attach(out, files)
    except OutputError as e:
        raise OutputError(name, e.problem) from None
    except OSError as e:
        raise OutputError(name, f"cannot write: {describe_os_error(e)}") from None


def default_attachments(cal: dict, out: Path) -> dict[str, bytes]:
    """The calibration and session files beside the certificate (the calibration as given
    when its file is not there)."""
    files: dict[str, bytes] = {}
    cal_file = out.parent / "calibration.json"
    files["calibration.json"] = (cal_file.read_bytes() if cal_file.is_file()
                                 else json.dumps(cal, ensure_ascii=False, indent=1).encode("utf-8"))
    name = get(cal, "session", "file")
    if isinstance(name, str) and name and (out.parent / name).is_file():
        files[name] = (out.parent / name).read_bytes()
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


def tolerance_for(cal: dict) -> dict[str, Any]:
    """The verification tolerance behind the decision rule: the probe-model profile the
    calibration was judged by (method.probe_model_profile in calibration.json), else the
    profile the probe model has today."""
    recorded = get(cal, "method", "probe_model_profile")
    if isinstance(recorded, dict) and isinstance(recorded.get("verification"), dict):
        v = recorded["verification"]
        return {"zenith_deg": v.get("zenith_deg"), "azimuth_deg": v.get("azimuth_deg"),
                "model": recorded.get("model"), "source": recorded.get("source")}
    from app.core.probe_model import load_profile

    prof = load_profile(get(cal, "probe", "model"))
    return {"zenith_deg": prof.verification_zenith_deg, "azimuth_deg": prof.verification_azimuth_deg,
            "model": prof.model, "source": prof.source}


def build_document(cal: dict, s: dict[str, str], issue: Issue = DRAFT, lab: dict[str, Any] | None = None,
                   attached: list[str] | None = None) -> QTextDocument:
    """The whole certificate as one QTextDocument, figures attached as image resources."""
    lab = lab if lab is not None else load_lab_settings().to_json()
    doc = QTextDocument()
    doc.setDefaultFont(_text_font(9))
    doc.setDocumentMargin(0)
    doc.setDefaultStyleSheet(sections.STYLESHEET)
    images: dict[str, QImage] = {
        "acc": figures.nonlinearity_figure(get(cal, "curves", "accelerometer"), s, s["fig_acc_title"]),
        "mag": figures.nonlinearity_figure(get(cal, "curves", "magnetometer"), s, s["fig_mag_title"]),
        "res": figures.residuals_figure(get(cal, "fit", "positions"), s),
    }
    urls = {k: f"inclical-fig://{k}.png" for k in images}
    sizes = {k: (img.width() / SCALE, img.height() / SCALE) for k, img in images.items()}
    for k, img in images.items():
        doc.addResource(QTextDocument.ResourceType.ImageResource, QUrl(urls[k]), img)
    accepted = get(cal, "accepted") is True
    due = recalibration_due(date_part(get(cal, "session", "started_utc")), lab.get("recalibration_interval_months"))
    html = "".join([
        sections.header(cal, s, issue.number),
        sections.status(cal, s, desk_sections.approval(issue, s) if accepted else ""),
        iso.laboratory(lab, s), iso.item(cal, s), iso.method(cal, s),
        iso.verification(cal, tolerance_for(cal), s), desk_sections.as_found(issue, s),
        desk_sections.drift(issue, str(get(cal, "probe", "model")), s),
        iso.uncertainty_statement(cal, s), iso.conditions(cal, s), iso.traceability(cal, s),
        sections.warnings(cal, s), iso.statements(cal, lab, s, due), iso.signatures(cal, lab, s),
        iso.annex_title(s), sections.coefficients(cal, s), sections.fit_quality(cal, s), iso.budget(cal, s),
        sections.figures(s, urls, sizes), iso.residual_table(cal, s), iso.data_files(cal, s, attached or []),
        iso.end(s),
    ])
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


def _software(cal: dict) -> str:
    return f"{get(cal, 'software', 'name') or 'inclical'} {get(cal, 'software', 'version') or ''}".strip()


def _paint(doc: QTextDocument, writer: QPdfWriter, footer: str, mark: str, s: dict[str, str], where: str) -> None:
    """Lay the document out on the writer's pages and paint each with its footer.

    `mark` (NOT ACCEPTED, DRAFT — not approved, or empty) is repeated in red on every page,
    so no single page of a rejected or unapproved calibration can pass for a certificate.
    """
    body = writer.pageLayout().paintRect(QPageLayout.Unit.Point)
    page = QSizeF(body.width(), body.height() - FOOTER_PT)
    doc.setPageSize(page)
    total = doc.pageCount()
    painter = QPainter()
    if not painter.begin(writer):
        raise InclicalError(f"{where}: cannot open the certificate for writing")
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
            painter.drawText(r, int(Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter),
                             s["page"].format(n=n + 1, total=total))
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

