"""Write the calibration certificate as an A4 PDF (the entry point of app.report).

Layout: QTextDocument in points. The writer's page is A4 with margins in millimetres; the
document's page size is the writer's paint rectangle in points (less a footer strip), so
1 layout unit prints as 1 pt whatever the writer's resolution. Pages are painted one by one
so each gets a footer with the certificate number and "page n of N".
"""

from __future__ import annotations

from pathlib import Path

from PySide6.QtCore import QMarginsF, QPointF, QRectF, QSizeF, Qt, QUrl
from PySide6.QtGui import QColor, QFont, QImage, QPageLayout, QPageSize, QPainter, QPdfWriter, QTextDocument

from app.core.errors import InclicalError

from . import desk_sections, figures, sections
from .issue import DRAFT, Issue
from .plot import FONT, SCALE
from .qtapp import ensure_gui_app
from .strings import strings_for
from .values import get

MARGINS_MM = QMarginsF(15.0, 12.0, 15.0, 10.0)  # left, top, right, bottom
FOOTER_PT = 16.0
RESOLUTION_DPI = 600  # the writer's device resolution; layout does not depend on it


def write_certificate(calibration: dict, path: str | Path, lang: str = "en", issue: Issue = DRAFT) -> None:
    """Write `calibration` (decoded calibration.json) as a PDF certificate at `path`.

    `issue` is its approval state: the default, a draft, has no number and "DRAFT — not
    approved" on every page; a final one (from `inclical review --approve`) its number.

    Raises InclicalError for an unknown language or a path that cannot be written, so the
    CLI exits 2 with one line instead of Qt silently producing nothing.
    """
    s = strings_for(lang)
    if not isinstance(calibration, dict):
        raise InclicalError("certificate: the calibration is not a JSON object")
    out = Path(path)
    existed = out.exists()
    _check_writable(out)
    try:
        ensure_gui_app()
        doc = build_document(calibration, s, issue)
        writer = QPdfWriter(str(out))
        writer.setResolution(RESOLUTION_DPI)
        writer.setPageLayout(QPageLayout(QPageSize(QPageSize.PageSizeId.A4), QPageLayout.Orientation.Portrait,
                                         MARGINS_MM, QPageLayout.Unit.Millimeter))
        number = issue.number or s["draft_mark"]
        writer.setTitle(f'{s["title"]} {number}')
        writer.setCreator(_software(calibration))
        footer = f'{s["cert_no"]} {issue.number or s["draft_number"]} · {_software(calibration)}'
        mark = s["not_accepted"] if get(calibration, "accepted") is not True else s["draft_mark"] if issue.draft else ""
        _paint(doc, writer, footer, mark, s, str(out))
        del writer  # closes the file
        if out.stat().st_size == 0:
            raise InclicalError(f"{out}: the certificate could not be written")
    except BaseException:
        if not existed:  # leave no half-written certificate that looks issued
            out.unlink(missing_ok=True)
        raise


def _check_writable(out: Path) -> None:
    """Fail early with the path named: QPdfWriter only warns on stderr when it cannot open."""
    if out.is_dir():
        raise InclicalError(f"{out}: is a directory, not a certificate file name")
    parent = out.parent if str(out.parent) else Path(".")
    if not parent.is_dir():
        raise InclicalError(f"{out}: the folder {parent} does not exist")
    try:
        with open(out, "ab"):
            pass
    except OSError as e:
        raise InclicalError(f"{out}: cannot write the certificate ({e.strerror or e})") from None


def build_document(cal: dict, s: dict[str, str], issue: Issue = DRAFT) -> QTextDocument:
    """The whole certificate as one QTextDocument, figures attached as image resources."""
    doc = QTextDocument()
    doc.setDefaultFont(_text_font(9))
    doc.setDocumentMargin(0)
    doc.setDefaultStyleSheet(sections.STYLESHEET)
    images: dict[str, QImage] = {
        "acc": figures.nonlinearity_figure(get(cal, "curves", "accelerometer"), s),
        "mag": figures.nonlinearity_figure(get(cal, "curves", "magnetometer"), s),
        "res": figures.residuals_figure(get(cal, "fit", "positions"), s),
    }
    urls = {k: f"inclical-fig://{k}.png" for k in images}
    sizes = {k: (img.width() / SCALE, img.height() / SCALE) for k, img in images.items()}
    for k, img in images.items():
        doc.addResource(QTextDocument.ResourceType.ImageResource, QUrl(urls[k]), img)
    html = "".join([
        sections.header(cal, s, issue.number), sections.status(cal, s, desk_sections.approval(issue, s) if get(cal, "accepted") is True else ""),
        sections.identity(cal, s), sections.method(cal, s),
        sections.coefficients(cal, s), sections.fit_quality(cal, s), sections.uncertainty(cal, s),
        sections.verification(cal, s), desk_sections.as_found(issue, s),
        desk_sections.drift(issue, str(get(cal, "probe", "model")), s), sections.warnings(cal, s),
        sections.figures(s, urls, sizes),
        sections.closing(cal, s),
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

