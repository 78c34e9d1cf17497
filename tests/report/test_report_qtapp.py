"""The certificate's Qt application never stops a later window in the same process.

Qt allows one application object per process. A QGuiApplication made for the certificate
would stay for the process, and every widget after it would fail; in-process callers that
render a certificate and then open a window (the test runner, `inclical gui` after a solve)
need a QApplication from the start. `inclical solve` alone keeps the QGuiApplication."""

from __future__ import annotations

import subprocess
import sys


def _run(code: str) -> subprocess.CompletedProcess[str]:
    env_code = "import os; os.environ['QT_QPA_PLATFORM'] = 'offscreen'\n" + code
    return subprocess.run([sys.executable, "-c", env_code], capture_output=True, text=True, timeout=120)


def test_a_window_opens_after_the_report_made_the_application() -> None:
    out = _run(
        "import PySide6.QtWidgets as w\n"
        "from app.report.qtapp import ensure_gui_app\n"
        "app = ensure_gui_app()\n"
        "box = w.QMessageBox(w.QMessageBox.Icon.Information, 'title', 'text')\n"
        "box.show()\n"
        "print(type(app).__name__, box.isVisible())\n"
    )
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == ["QApplication", "True"]


def test_without_widgets_loaded_the_report_keeps_the_lighter_application() -> None:
    out = _run(
        "import sys\n"
        "from app.report.qtapp import ensure_gui_app\n"
        "app = ensure_gui_app()\n"
        "print(type(app).__name__, any('QtWidgets' in m for m in sys.modules))\n"
    )
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == ["QGuiApplication", "False"]
