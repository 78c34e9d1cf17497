"""The log dock's feed: warnings and errors of any thread, shown on the GUI thread.

A logging handler may be called on a worker or probe-link thread; it only formats the
record and emits a Qt signal. The signal's receiver is the dock's text widget, which lives
on the GUI thread, so Qt queues the call there: no widget is touched from another thread.
"""

from __future__ import annotations

import logging

from PySide6.QtCore import QCoreApplication, QObject, Signal
from PySide6.QtWidgets import QPlainTextEdit

from ..logs import ROOT

DOCK_LEVEL = logging.WARNING  # the dock is for the operator: info stays in the file
DOCK_FORMAT = "%(asctime)s %(levelname)s: %(message)s"


def level_word(levelno: int) -> str:
    """A record's level as the dock names it, in the UI's language (the log file keeps WARNING/ERROR)."""
    if levelno >= logging.CRITICAL:
        return QCoreApplication.translate("LogDock", "CRITICAL")
    if levelno >= logging.ERROR:
        return QCoreApplication.translate("LogDock", "ERROR")
    if levelno >= logging.WARNING:
        return QCoreApplication.translate("LogDock", "WARNING")
    return QCoreApplication.translate("LogDock", "INFO")


def traceback_note() -> str:
    """Said after a record that carries a traceback: the dock shows its first line only."""
    return QCoreApplication.translate("LogDock", "(traceback in the log file)")


class _Bridge(QObject):
    text = Signal(str)


class DockLogHandler(logging.Handler):
    """Emits each formatted record through a signal (the first line; the traceback is in the file)."""

    def __init__(self, level: int = DOCK_LEVEL) -> None:
        super().__init__(level)
        self.bridge = _Bridge()
        self.setFormatter(logging.Formatter(DOCK_FORMAT, datefmt="%H:%M:%S"))

    def format(self, record: logging.LogRecord) -> str:
        """The record's first line; the level word and the note on the traceback in the UI's
        language, the message itself as it was logged (English, as in the log file)."""
        when = self.formatter.formatTime(record, "%H:%M:%S") if self.formatter else ""
        message = record.getMessage()
        first = message.splitlines()[0] if message else ""
        line = f"{when} {level_word(record.levelno)}: {first}"
        return line + (" " + traceback_note() if record.exc_info else "")

    def emit(self, record: logging.LogRecord) -> None:
        try:
            self.bridge.text.emit(self.format(record))
        except RuntimeError:  # the bridge's C++ side is gone (window closed at exit): nothing to show on
            self.handleError(record)


def feed_widget(widget: QPlainTextEdit, level: int = DOCK_LEVEL) -> DockLogHandler:
    """Install a handler on the package logger that appends to `widget`; removed with the widget."""
    handler = DockLogHandler(level)
    handler.bridge.text.connect(widget.appendPlainText)
    logger = logging.getLogger(ROOT)
    if logger.getEffectiveLevel() > level:
        logger.setLevel(level)  # without setup_logging (tests, embedding) the level would hide warnings
    logger.addHandler(handler)
    widget.destroyed.connect(lambda *_: detach(handler))
    return handler


def detach(handler: DockLogHandler) -> None:
    logging.getLogger(ROOT).removeHandler(handler)
