"""The workstation's main window on its results page for a calibration, at the 1280×720 a
bench PC gives it: what the results tests look at, made one way."""

from __future__ import annotations

from PySide6.QtCore import QRect


def results_window(qtbot, lang: str, cal, session):
    """(controller, window) showing `cal`, solved from `session` as it is (not stale)."""
    from app.export import Solved
    from app.gui.main_window import MainWindow
    from app.workflow.controller import WorkflowController

    ctl = WorkflowController(lang=lang)
    win = MainWindow(ctl)
    qtbot.addWidget(win)
    win.fit_to(QRect(0, 0, 1280, 720))
    win.show()
    ctl.solved = Solved(cal, None, "s.json", "0" * 64, dict(session.probe))
    ctl.positions.suspects = ctl._suspects_of(cal)
    ctl._solved_revision = ctl.positions.revision
    win.stack.setCurrentWidget(win.results_page)
    win.results_page.show_calibration()
    return ctl, win
