"""`inclical gui`: the application object, languages, the window, and an orderly shutdown."""

from __future__ import annotations

import argparse
import os
import signal
import sys

from PySide6.QtCore import QCoreApplication, QTimer
from PySide6.QtWidgets import QApplication

from ..core.errors import InclicalError
from ..workflow.controller import WorkflowController
from .i18n import install_translators, pick_language
from .main_window import MainWindow


def _quit_on_signals(app: QCoreApplication) -> tuple[QTimer, dict]:
    """Ctrl-C / SIGTERM close the window in order (the session is already on disk).

    Python runs signal handlers only between bytecodes, so a slow no-op timer gives it the
    chance while Qt's loop waits. Returns the timer and the handlers to restore."""
    old = {sig: signal.signal(sig, lambda *_: QApplication.closeAllWindows()) for sig in (signal.SIGINT, signal.SIGTERM)}
    tick = QTimer(app)
    tick.timeout.connect(lambda: None)
    tick.start(200)
    return tick, old


def _no_display() -> bool:
    """True where Qt would abort for want of a screen (Linux without X/Wayland, no platform set)."""
    return (sys.platform.startswith("linux") and not os.environ.get("QT_QPA_PLATFORM")
            and not os.environ.get("DISPLAY") and not os.environ.get("WAYLAND_DISPLAY"))


# at exit, after the event loop: how long a background job may still take to end
EXIT_WAIT_S = 60.0


def run_gui(args: argparse.Namespace) -> int:
    if QApplication.instance() is None and _no_display():
        print("inclical gui: no display (DISPLAY and WAYLAND_DISPLAY are unset): start it on a desktop or "
              "under Xvfb, or use the headless commands (inclical solve, inclical replay --headless)",
              file=sys.stderr)
        return 2
    app = QApplication.instance() or QApplication(sys.argv[:1])
    lang = pick_language(getattr(args, "lang", None))
    _keep = install_translators(app, lang)
    ctl = WorkflowController(lang=lang)
    win = MainWindow(ctl, work_dir=os.getcwd())
    try:
        if getattr(args, "simulator", False):
            win.connect_page.sim.setChecked(True)
            win.open_source("simulator", None, args.baud)
            ctl.connection_done()
        elif getattr(args, "port", None):
            win.connect_page.port.setText(args.port)
            win.open_source("serial", args.port, args.baud)
            ctl.connection_done()
        session = getattr(args, "session", None)
        if session:
            if os.path.exists(session):
                ctl.open_session(session)
            else:
                win.details_page.path.setText(session)
    except InclicalError:
        ctl.shutdown()
        raise
    app.aboutToQuit.connect(ctl.shutdown)
    tick, old = _quit_on_signals(app)
    win.show()
    try:
        code = app.exec()
    finally:
        tick.stop()
        for sig, handler in old.items():
            signal.signal(sig, handler)
        # the window is gone: a job that ignored its cancel may finish now (a QThread must not
        # outlive the application), without holding any visible window
        ctl.shutdown(wait_s=EXIT_WAIT_S)
    return int(code)
