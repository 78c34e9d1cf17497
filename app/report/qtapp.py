"""A QGuiApplication for offscreen rendering when the caller (CLI, tests) has none."""

from __future__ import annotations

import os
import sys

from PySide6.QtCore import QCoreApplication
from PySide6.QtGui import QGuiApplication

_app: QGuiApplication | None = None  # kept alive for the process: Qt must not lose it mid-render


def ensure_gui_app() -> QCoreApplication:
    """The running application, or a new QGuiApplication (offscreen when there is no display).

    A plain QCoreApplication cannot render fonts or images, so that case is an error rather
    than a crash inside Qt.

    Qt allows one application object per process, and widgets need a QApplication. So where
    the process has already loaded QtWidgets (an in-process `inclical gui` after a solve, the
    test runner with pytest-qt) the new one is a QApplication: a QGuiApplication made here would
    stay for the whole process and make every later window fail. `inclical solve` never loads
    QtWidgets and keeps the lighter QGuiApplication.
    """
    global _app
    app = QCoreApplication.instance()
    if app is not None:
        if not isinstance(app, QGuiApplication):
            raise RuntimeError("a QCoreApplication is running; the certificate needs a QGuiApplication")
        return app
    if not os.environ.get("DISPLAY") and not os.environ.get("WAYLAND_DISPLAY"):
        os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    widgets = sys.modules.get("PySide6.QtWidgets")  # used only when loaded already: the report never loads it
    _app = widgets.QApplication(["inclical-report"]) if widgets is not None else QGuiApplication(["inclical-report"])
    return _app
