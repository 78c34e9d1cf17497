"""A word-wrapped label that keeps all its lines when a layout is short of room.

QLabel's minimum height for wrapped text is worked out for a width it guesses, not the width
it has, so on a 720-line screen a layout squeezed such labels and cut lines off (the
verification prompt, a two-line position warning). Here the minimum is the height the text
needs at the label's own width: the page scrolls instead, and nothing is clipped.
"""

from __future__ import annotations

from PySide6.QtCore import QSize
from PySide6.QtGui import QResizeEvent
from PySide6.QtWidgets import QLabel, QWidget


class WrappedLabel(QLabel):
    def __init__(self, text: str = "", parent: QWidget | None = None) -> None:
        super().__init__(text, parent)
        self.setWordWrap(True)

    def minimumSizeHint(self) -> QSize:  # noqa: N802 - Qt override
        hint = super().minimumSizeHint()
        if self.text() and self.width() > 0:
            hint.setHeight(max(hint.height(), self.heightForWidth(self.width())))
        return hint

    def resizeEvent(self, event: QResizeEvent) -> None:  # noqa: N802 - Qt override
        super().resizeEvent(event)
        if event.size().width() != event.oldSize().width():
            self.updateGeometry()  # another width, another number of lines: the layout asks again
