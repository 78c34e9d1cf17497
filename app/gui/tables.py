"""Table sizing shared by the views: no header or cell cut short, in either language."""

from __future__ import annotations

from PySide6.QtWidgets import QTableWidget


def fit_columns(table: QTableWidget) -> None:
    """Each column as wide as its header and its cells, and the table at least as wide as its
    columns: the layout gives it that room and its neighbour (a plot) the rest, so a longer
    Russian header widens the table instead of being cut at a fixed 100 px."""
    table.resizeColumnsToContents()
    rows = table.verticalHeader()
    width = (
        table.horizontalHeader().length()
        + (rows.sizeHint().width() if rows.isVisibleTo(table) else 0)
        + 2 * table.frameWidth()
        + table.verticalScrollBar().sizeHint().width()
    )
    table.setMinimumWidth(width)
