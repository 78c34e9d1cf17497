"""Page breaks the certificate's HTML cannot express: a section heading is never the last
thing on a page, and no line of text is cut in two by the page foot.

QTextDocument has no keep-with-next. So, once the document is laid out on its pages, each
heading whose following block starts on a later page gets "page break before" and the layout
is redone, until nothing moves. Headings are the blocks with a heading level (sections._h
writes <h3>, the decision rule <h4>).

Table rows are not handled here: Qt moves a cell line that would cross the page foot to the
next page (repeating a <thead>), and a block break inside a cell moves only that cell (or,
on every cell, the row two pages on). The certificate keeps its rows to one line instead
(word-boundary wrapping, column widths that fit: certificate.py, iso.py).
"""

from __future__ import annotations

import logging

from PySide6.QtGui import QTextBlock, QTextCursor, QTextDocument, QTextFormat

log = logging.getLogger(__name__)

#: each pass moves one heading to a later page; a certificate has far fewer
MAX_PASSES = 40


def _page_of(doc: QTextDocument, block: QTextBlock) -> int:
    top = doc.documentLayout().blockBoundingRect(block).top()
    return int(max(top, 0.0) // doc.pageSize().height())


def _has_break(block: QTextBlock) -> bool:
    return bool(block.blockFormat().pageBreakPolicy() & QTextFormat.PageBreakFlag.PageBreak_AlwaysBefore)


def _orphan_heading(doc: QTextDocument) -> QTextBlock | None:
    """The first heading whose following content starts on a later page."""
    block = doc.begin()
    while block.isValid():
        nxt = block.next()
        if (
            block.blockFormat().headingLevel() > 0
            and nxt.isValid()
            and not _has_break(block)
            and _page_of(doc, nxt) > _page_of(doc, block)
        ):
            return block
        block = nxt
    return None


def _straddling_block(doc: QTextDocument) -> tuple[QTextBlock, float] | None:
    """The first block outside tables whose first line crosses a page boundary (Qt leaves
    the first paragraph after a table that ends at the page foot cut in two)."""
    page_h, lay = doc.pageSize().height(), doc.documentLayout()
    block = doc.begin()
    while block.isValid():
        layout = block.layout()
        if (
            layout is not None
            and layout.lineCount()
            and QTextCursor(block).currentTable() is None
            and not _has_break(block)
        ):
            line = layout.lineAt(0)
            top = lay.blockBoundingRect(block).top() + line.y()
            if int(top // page_h) != int((top + line.height() - 0.5) // page_h):
                return block, (top // page_h + 1) * page_h - top
        block = block.next()
    return None


def keep_headings_with_next(doc: QTextDocument) -> int:
    """Move each heading left at a page foot to the next page; returns how many moved.

    The document's page size must be set (the certificate's _paint does it first).
    """
    for moved in range(MAX_PASSES):
        doc.documentLayout().documentSize()  # lays out what the last change moved
        heading = _orphan_heading(doc)
        cut = _straddling_block(doc) if heading is None else None
        if cut is not None:
            # a page break here would skip a whole page (Qt breaks after the table as well):
            # a top margin that reaches the boundary moves the line to the next page's top
            block, gap = cut
            fmt = block.blockFormat()
            fmt.setTopMargin(fmt.topMargin() + gap + 0.5)
            QTextCursor(block).setBlockFormat(fmt)
            continue
        if heading is None:
            log.debug("certificate pagination: %d headings moved to a later page", moved)
            return moved
        fmt = heading.blockFormat()
        fmt.setPageBreakPolicy(QTextFormat.PageBreakFlag.PageBreak_AlwaysBefore)
        QTextCursor(heading).setBlockFormat(fmt)
    log.warning("certificate pagination: still moving headings after %d passes", MAX_PASSES)
    return MAX_PASSES
