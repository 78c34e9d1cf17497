"""A QGuiApplication for offscreen rendering when the caller (CLI, tests) has none."""

from __future__ import annotations

import os

from PySide6.QtCore import QCoreApplication
from PySide6.QtGui import QGuiApplication

_app: QGuiApplication | None = None  # kept alive for the process: Qt must not lose it mid-render


def ensure_gui_app() -> QCoreApplication:
    """The running application, or a new QGuiApplication (offscreen when there is no display).

    A plain QCoreApplication cannot render fonts or images, so that case is an error rather
    than a crash inside Qt.
    """
    global _app
    app = QCoreApplication.instance()
    if app is not None:
        if not isinstance(app, QGuiApplication):
            raise RuntimeError("a QCoreApplication is running; the certificate needs a QGuiApplication")
        return app
    if not os.environ.get("DISPLAY") and not os.environ.get("WAYLAND_DISPLAY"):
        os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    _app = QGuiApplication(["inclical-report"])
    return _app
