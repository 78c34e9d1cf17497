"""`inclical gui`: the application object, languages, the window, and an orderly shutdown."""

from __future__ import annotations

import argparse
import os
import sys

from PySide6.QtWidgets import QApplication

from ..core.errors import InclicalError
from ..workflow.controller import WorkflowController
from .i18n import install_translators, pick_language
from .main_window import MainWindow


def run_gui(args: argparse.Namespace) -> int:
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
    win.show()
    code = app.exec()
    ctl.shutdown()
    return int(code)
