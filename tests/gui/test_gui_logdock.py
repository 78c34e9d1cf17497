"""The log dock shows warnings of any thread on the GUI thread; a failed job's traceback reaches the log."""

from __future__ import annotations

import logging
import threading

from PySide6.QtCore import QThread

from app.gui.logdock import feed_widget
from app.workflow.worker import Worker


def test_a_warning_from_a_worker_thread_appears_in_the_dock(gui, qtbot):
    log = gui.win.log
    seen_on: list[QThread] = []
    log.textChanged.connect(lambda: seen_on.append(QThread.currentThread()))

    t = threading.Thread(
        target=lambda: logging.getLogger("app.probe.link").warning("probe link lost: COM9 gone"), name="link-thread"
    )
    t.start()
    t.join(5)
    qtbot.waitUntil(lambda: "probe link lost: COM9 gone" in log.toPlainText(), timeout=5000)
    line = next(x for x in log.toPlainText().splitlines() if "COM9" in x)
    assert "WARNING" in line
    assert seen_on and all(th is log.thread() for th in seen_on)  # appended on the widget's (GUI) thread


def test_info_records_stay_out_of_the_dock(gui, qtbot):
    logging.getLogger("app.workflow").info("routine detail 77")
    logging.getLogger("app.workflow").error("visible problem 78")
    qtbot.waitUntil(lambda: "visible problem 78" in gui.win.log.toPlainText(), timeout=5000)
    assert "routine detail 77" not in gui.win.log.toPlainText()


def test_a_closed_window_no_longer_receives_records(gui, qtbot):
    gui.win.close()
    before = gui.win.log.toPlainText()
    logging.getLogger("app.x").warning("after close 79")
    qtbot.wait(50)
    assert "after close 79" not in gui.win.log.toPlainText() and gui.win.log.toPlainText() == before


def test_a_failed_job_logs_its_traceback_and_the_owner_gets_the_error(qtbot, caplog):
    def job(progress, cancel):
        raise ZeroDivisionError("solver bug 4321")

    w = Worker(job)
    with qtbot.waitSignal(w.failed, timeout=10000) as sig:
        w.start()
    assert w.wait(10000)
    assert isinstance(sig.args[0], ZeroDivisionError)
    rec = next(r for r in caplog.records if r.name == "app.workflow.worker")
    assert rec.levelno == logging.ERROR and rec.exc_info and "solver bug 4321" in str(rec.exc_info[1])


def test_the_dock_says_where_the_traceback_is(qtbot):
    from PySide6.QtWidgets import QPlainTextEdit

    box = QPlainTextEdit()
    qtbot.addWidget(box)
    handler = feed_widget(box)
    try:
        try:
            raise ValueError("bad thing 80")
        except ValueError:
            logging.getLogger("app.gui").exception("drawing failed")
        qtbot.waitUntil(lambda: "drawing failed" in box.toPlainText(), timeout=5000)
        text = box.toPlainText()
        assert "traceback in the log file" in text and "Traceback" not in text
    finally:
        logging.getLogger("app").removeHandler(handler)


def test_the_dock_speaks_russian_around_the_logged_message(qtbot):
    """The level and the note on the traceback are ours, so they follow the UI's language;
    the message itself stays as it was logged (the log file's English)."""
    from PySide6.QtCore import QCoreApplication, QLocale
    from PySide6.QtWidgets import QPlainTextEdit

    from app.gui.i18n import install_translators

    app = QCoreApplication.instance()
    locale_before = QLocale()  # the locale the test run had: put back, not a fixed one
    translators = install_translators(app, "ru")
    box = QPlainTextEdit()
    qtbot.addWidget(box)
    handler = feed_widget(box)
    try:
        try:
            raise ValueError("bad thing 81")
        except ValueError:
            logging.getLogger("app.gui").exception("drawing failed 81")
        logging.getLogger("app.gui").warning("port gone 82")
        qtbot.waitUntil(lambda: "port gone 82" in box.toPlainText(), timeout=5000)
        lines = box.toPlainText().splitlines()
        failed = next(x for x in lines if "drawing failed 81" in x)
        assert " ОШИБКА: drawing failed 81 (трассировка — в файле журнала)" in failed, failed
        assert " ПРЕДУПРЕЖДЕНИЕ: port gone 82" in next(x for x in lines if "port gone 82" in x)
        assert "traceback" not in failed and "ERROR" not in failed
    finally:
        logging.getLogger("app").removeHandler(handler)
        for t in translators:
            app.removeTranslator(t)
        QLocale.setDefault(locale_before)
