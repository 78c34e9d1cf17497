"""Answering a modal dialog from inside a GUI test.

A module of its own, not the conftest: test modules that import `conftest` by name get
whichever conftest pytest loaded last (tests/probe's when tests/gui and tests/probe run in one
process), so a helper a test imports lives in a module whose name is unique in tests/.
"""

from __future__ import annotations


def answer_next_dialog(qtbot, button_text: str | None = None, seen: list | None = None) -> None:
    """Answer the next modal dialog when it opens: press the button with this text (the default
    button if None), after noting the dialog's text in `seen`."""
    from PySide6.QtCore import QTimer
    from PySide6.QtWidgets import QApplication, QMessageBox

    def answer() -> None:
        box = QApplication.activeModalWidget()
        if not isinstance(box, QMessageBox):
            QTimer.singleShot(10, answer)
            return
        if seen is not None:
            seen.append((box.objectName(), box.windowTitle(), box.text(), box.informativeText()))
        buttons = [b for b in box.buttons() if button_text is None or b.text().replace("&", "") == button_text]
        (box.defaultButton() if button_text is None and box.defaultButton() else buttons[0]).click()

    QTimer.singleShot(0, answer)
