"""The main window: the steps down the side, the current page, the probe-link log.

It only switches pages on the controller's stepChanged and turns the connect page's
choice into a FrameSource; everything else is the pages' and the controller's.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from typing import Any

from PySide6.QtCore import Qt
from PySide6.QtGui import QCloseEvent
from PySide6.QtWidgets import (
    QDockWidget,
    QLabel,
    QListWidget,
    QListWidgetItem,
    QMainWindow,
    QPlainTextEdit,
    QSplitter,
    QStackedWidget,
)

from ..workflow.controller import STEP_ORDER, Step, WorkflowController
from ..workflow.link import link_state_text
from ..workflow.sources import StandOperator, open_serial, open_simulator
from .logdock import detach, feed_widget
from .pages import CapturePage, ConnectPage, DetailsPage, ExportPage, Page, SolvePage
from .results import ResultsPage

# (source, stand operator or None) for a connect-page choice: kind, port, baud
SourceFactory = Callable[[str, str | None, int], tuple[Any, Any]]


def default_source_factory(kind: str, port: str | None, baud: int) -> tuple[Any, Any]:
    if kind == "simulator":
        src = open_simulator()
        return src, StandOperator(src)
    assert port is not None
    return open_serial(port, baud), None


class MainWindow(QMainWindow):
    def __init__(self, ctl: WorkflowController, *, source_factory: SourceFactory | None = None,
                 work_dir: str | None = None) -> None:
        super().__init__()
        self.ctl = ctl
        self._factory = source_factory or default_source_factory
        work_dir = work_dir or os.getcwd()
        self.setWindowTitle(self.tr("inclical — inclinometer calibration"))
        self.steps = QListWidget()
        self.steps.setMinimumWidth(170)
        self.steps.setMaximumWidth(220)
        self.steps.setFocusPolicy(Qt.FocusPolicy.NoFocus)
        names = {Step.CONNECT: self.tr("1. Probe connection"), Step.DETAILS: self.tr("2. Session details"),
                 Step.CAPTURE: self.tr("3. Positions"), Step.SOLVE: self.tr("4. Solve"),
                 Step.RESULTS: self.tr("5. Results"), Step.EXPORT: self.tr("6. Export")}
        for s in STEP_ORDER:
            it = QListWidgetItem(names[s])
            it.setFlags(Qt.ItemFlag.ItemIsEnabled)
            self.steps.addItem(it)
        self.stack = QStackedWidget()
        self.connect_page = ConnectPage(ctl, self.open_source)
        self.details_page = DetailsPage(ctl, work_dir)
        self.capture_page = CapturePage(ctl)
        self.solve_page = SolvePage(ctl)
        self.results_page = ResultsPage(ctl)
        self.export_page = ExportPage(ctl, work_dir)
        self.pages: dict[Step, Page] = {}
        for page in (self.connect_page, self.details_page, self.capture_page, self.solve_page,
                     self.results_page, self.export_page):
            self.stack.addWidget(page)
            self.pages[page.step] = page
        split = QSplitter()
        split.addWidget(self.steps)
        split.addWidget(self.stack)
        split.setStretchFactor(1, 1)
        self.setCentralWidget(split)
        self.log = QPlainTextEdit()
        self.log.setReadOnly(True)
        self.log.setMaximumBlockCount(2000)
        self.log.setMaximumHeight(130)
        dock = QDockWidget(self.tr("Probe link log"), self)
        dock.setObjectName("log")
        dock.setWidget(self.log)
        dock.setFeatures(QDockWidget.DockWidgetFeature.DockWidgetMovable |
                         QDockWidget.DockWidgetFeature.DockWidgetFloatable)
        self.addDockWidget(Qt.DockWidgetArea.BottomDockWidgetArea, dock)
        self.link_label = QLabel()
        self.statusBar().addPermanentWidget(self.link_label)
        ctl.logMessage.connect(self.log.appendPlainText)
        self._log_handler = feed_widget(self.log)  # warnings and errors of every thread, the traceback in the file
        ctl.stepChanged.connect(self._on_step)
        ctl.linkStateChanged.connect(self._on_link)
        self._current: Page | None = None
        self._on_step(ctl.step.value)
        self._on_link(ctl.link_state.value)
        self.resize(1280, 900)

    def open_source(self, kind: str, port: str | None, baud: int) -> None:
        src, op = self._factory(kind, port, baud)
        self.ctl.attach_source(src, stand_operator=op)
        if kind == "simulator":
            self._prefill_simulator(src)

    def _prefill_simulator(self, src: Any) -> None:
        d = self.details_page
        probe = getattr(src, "probe", None)
        truth = getattr(probe, "truth", None) or getattr(getattr(src, "bench", None), "probe", None)
        if not d.model.text():
            d.model.setText(getattr(truth, "model", "SIM-33"))
            d.serial.setText(getattr(truth, "serial", "0001"))
        if not d.operator.text():
            d.operator.setText(self.tr("Simulator operator"))

    def _on_step(self, value: str) -> None:
        step = Step(value)
        page = self.pages[step]
        if self._current is not None and self._current is not page:
            self._current.left()
        self.stack.setCurrentWidget(page)
        self._current = page
        page.entered()
        for i, s in enumerate(STEP_ORDER):
            it = self.steps.item(i)
            f = it.font()
            f.setBold(s == step)
            it.setFont(f)
        self.steps.setCurrentRow(STEP_ORDER.index(step))

    def _on_link(self, state: str) -> None:
        self.link_label.setText(self.tr("Probe: {0}").format(link_state_text(state)))

    def closeEvent(self, event: QCloseEvent) -> None:  # noqa: N802 - Qt override
        self.ctl.shutdown()
        detach(self._log_handler)
        super().closeEvent(event)


