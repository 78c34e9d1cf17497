"""`inclical gui`: the application object, languages, the window, and an orderly shutdown."""

from __future__ import annotations

import argparse
import logging
import os
import signal
import sys

from PySide6.QtCore import QCoreApplication, QTimer
from PySide6.QtGui import QIcon, QPixmap
from PySide6.QtWidgets import QApplication, QMessageBox

from ..core.errors import InclicalError
from ..resources import resource
from ..workflow.controller import WorkflowController
from .i18n import LANGUAGES, pick_language, ui_language
from .main_window import MainWindow, close_without_asking
from .settings import WorkstationSettings

log = logging.getLogger(__name__)


def _quit_on_signals(app: QCoreApplication) -> tuple[QTimer, dict]:
    """Ctrl-C / SIGTERM close the window in order (the session is already on disk).

    Python runs signal handlers only between bytecodes, so a slow no-op timer gives it the
    chance while Qt's loop waits. Returns the timer and the handlers to restore."""
    old = {sig: signal.signal(sig, lambda *_: close_without_asking()) for sig in (signal.SIGINT, signal.SIGTERM)}
    tick = QTimer(app)
    tick.timeout.connect(lambda: None)
    tick.start(200)
    return tick, old


def _no_display() -> bool:
    """True where Qt would abort for want of a screen (Linux without X/Wayland, no platform set)."""
    return (
        sys.platform.startswith("linux")
        and not os.environ.get("QT_QPA_PLATFORM")
        and not os.environ.get("DISPLAY")
        and not os.environ.get("WAYLAND_DISPLAY")
    )


# at exit, after the event loop: how long a background job may still take to end
EXIT_WAIT_S = 60.0
# after the first window is exposed: time for its first paint before --screenshot grabs it
SCREENSHOT_SETTLE_MS = 300


def _app_icon() -> QIcon:
    """The program's icon (resources/icons/inclical.svg) for every window and the task bar."""
    pixmap = QPixmap()
    if not pixmap.loadFromData(resource("icons", "inclical.svg").read_bytes(), "SVG"):
        log.error("the application icon resources/icons/inclical.svg cannot be read")
    return QIcon(pixmap)


def process_age_s() -> float | None:
    """Seconds since this process started (the bundle's unpacking included), Linux only."""
    try:
        with open("/proc/self/stat", encoding="ascii") as f:
            start_ticks = int(f.read().rsplit(")", 1)[1].split()[19])
        with open("/proc/uptime", encoding="ascii") as f:
            uptime = float(f.read().split()[0])
    except (OSError, ValueError, IndexError):
        return None
    return uptime - start_ticks / os.sysconf("SC_CLK_TCK")


def _report_first_window(app: QApplication, win: MainWindow, screenshot: str) -> None:
    """Say when the first window is on screen; save a picture of it and quit (smoke tests, manuals)."""
    poll = QTimer(app)

    def check() -> None:
        handle = win.windowHandle()
        if handle is None or not handle.isExposed():
            return
        poll.stop()
        age = process_age_s()
        if age is not None:
            print(f"inclical gui: first window after {age:.2f} s", file=sys.stderr)
        # what a standard button of Qt's own dialogs reads: the smoke test checks that the
        # bundle kept Qt's catalogues (qtbase_ru makes it "Отмена")
        box = QMessageBox(QMessageBox.Icon.Question, "", "", QMessageBox.StandardButton.Cancel)
        print(
            f"inclical gui: Qt's Cancel button reads {box.button(QMessageBox.StandardButton.Cancel).text()}",
            file=sys.stderr,
        )
        QTimer.singleShot(SCREENSHOT_SETTLE_MS, save)

    def save() -> None:
        if not win.grab().save(screenshot):
            log.error("cannot save the screenshot to %s", screenshot)
            app.exit(2)
            return
        close_without_asking()

    poll.timeout.connect(check)
    poll.start(10)


def _remembered_language(settings: WorkstationSettings) -> str | None:
    lang = settings.language()
    if lang is not None and lang not in LANGUAGES:
        log.warning(
            "%s: ui/language = %r is not one of %s; the system's language is used",
            settings.path,
            lang,
            ", ".join(LANGUAGES),
        )
        return None
    return lang


def _no_display_text(args: argparse.Namespace, commands: str) -> str:
    """Why the window cannot open, in the command line's language (core's catalogue: no Qt needed)."""
    from ..core import messages

    return messages.text("no_display", {"commands": commands}, getattr(args, "lang", None) or "en")


def run_gui(args: argparse.Namespace) -> int:
    if QApplication.instance() is None and _no_display():
        commands = "inclical solve, inclical replay --headless"
        print("inclical gui: " + _no_display_text(args, commands), file=sys.stderr)
        return 2
    existing = QApplication.instance()
    app = existing if isinstance(existing, QApplication) else QApplication(sys.argv[:1])
    app.setWindowIcon(_app_icon())
    settings = WorkstationSettings()
    lang = pick_language(getattr(args, "lang", None) or _remembered_language(settings))
    with ui_language(app, lang):
        return _open_workstation(app, args, settings, lang)


def _open_workstation(app: QApplication, args: argparse.Namespace, settings: WorkstationSettings, lang: str) -> int:
    """The workstation's window on `app`, in `lang`, until it closes."""
    ctl = WorkflowController(lang=lang)
    win = MainWindow(ctl, settings=settings)
    try:
        if getattr(args, "simulator", False):
            win.connect_page.sim.setChecked(True)
            win.open_source("simulator", None, args.baud)
            ctl.connection_done()
        elif getattr(args, "port", None):
            win.connect_page.serial.setChecked(True)
            win.connect_page.set_port(args.port)
            win.open_source("serial", args.port, args.baud)
            ctl.connection_done()
        session = getattr(args, "session", None)
        if session:
            if os.path.exists(session):
                ctl.open_session(session)
            else:
                win.details_page.choose_path(session)
    except InclicalError:
        ctl.shutdown()
        win.close()  # never shown: its log-dock handler leaves the package logger now, not at exit
        win.deleteLater()
        raise
    app.aboutToQuit.connect(ctl.shutdown)
    tick, old = _quit_on_signals(app)
    win.show()
    if getattr(args, "screenshot", None):
        _report_first_window(app, win, args.screenshot)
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


def run_desk(args: argparse.Namespace) -> int:
    """`inclical desk`: the supervisor's window (review page, registry browser)."""
    if QApplication.instance() is None and _no_display():
        print("inclical desk: " + _no_display_text(args, "inclical review, inclical registry"), file=sys.stderr)
        return 2
    app = QApplication.instance() or QApplication(sys.argv[:1])
    lang = pick_language(getattr(args, "lang", None))
    with ui_language(app, lang):
        return _open_desk(app, args, lang)


def _open_desk(app: QCoreApplication, args: argparse.Namespace, lang: str) -> int:
    """The supervisor's window on `app`, in `lang`, until it closes."""
    from .desk_window import DeskWindow

    win = DeskWindow(getattr(args, "registry", None), lang)
    if getattr(args, "outdir", None):
        win.open_folder(args.outdir)
    tick, old = _quit_on_signals(app)
    win.show()
    try:
        return int(app.exec())
    finally:
        tick.stop()
        for sig, handler in old.items():
            signal.signal(sig, handler)
