"""The main window: the steps down the side, the current page, the probe-link log.

It only switches pages on the controller's stepChanged and turns the connect page's
choice into a FrameSource; everything else is the pages' and the controller's.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from typing import Any

from PySide6.QtCore import QEvent, QObject, QRect, QSize, Qt
from PySide6.QtGui import QAction, QCloseEvent, QKeySequence, QResizeEvent
from PySide6.QtWidgets import (
    QDockWidget,
    QFrame,
    QLabel,
    QListWidget,
    QListWidgetItem,
    QMainWindow,
    QMessageBox,
    QPlainTextEdit,
    QScrollArea,
    QSplitter,
    QStackedWidget,
    QWidget,
)

from .. import __version__
from ..workflow.controller import STEP_ORDER, Step, WorkflowController
from ..workflow.link import link_state_text
from ..workflow.sources import StandOperator, open_serial, open_simulator
from .logdock import detach, feed_widget
from .pages import CapturePage, ConnectPage, DetailsPage, ExportPage, Page, SolvePage
from .results import ResultsPage

# the window's size where the screen has room for it; smaller screens get their free area
PREFERRED_SIZE = (1280, 860)
TITLE_BAR_PX = 40
# below this free screen height the log dock starts hidden, so the capture page fits whole
LOG_SHOWN_FROM_SCREEN_HEIGHT = 900

# (source, stand operator or None) for a connect-page choice: kind, port, baud
SourceFactory = Callable[[str, str | None, int], tuple[Any, Any]]


def default_source_factory(kind: str, port: str | None, baud: int) -> tuple[Any, Any]:
    if kind == "simulator":
        src = open_simulator()
        return src, StandOperator(src)
    assert port is not None
    return open_serial(port, baud), None


class _PageHolder(QWidget):
    """Holds the page stack in the scroll area at the viewport's size, never below the pages'
    minimum. (Given the stack itself, the scroll area would size it by height-for-width — the
    preferred height of the word-wrapped labels — and scroll where everything fits.)"""

    def __init__(self, stack: QStackedWidget) -> None:
        super().__init__()
        self._stack = stack
        stack.setParent(self)
        stack.installEventFilter(self)

    def minimumSizeHint(self) -> QSize:  # noqa: N802 - Qt override
        return self._stack.minimumSizeHint()

    def sizeHint(self) -> QSize:  # noqa: N802 - Qt override
        return self._stack.minimumSizeHint()

    def resizeEvent(self, event: QResizeEvent) -> None:  # noqa: N802 - Qt override
        self._stack.setGeometry(self.rect())
        super().resizeEvent(event)

    def eventFilter(self, watched: QObject, event: QEvent) -> bool:  # noqa: N802 - Qt override
        if watched is self._stack and event.type() == QEvent.Type.LayoutRequest:
            self.updateGeometry()  # a page's minimum changed: the scroll area re-measures
        return False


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
        # the pages scroll where a small screen (1280x720, 1366x768 at 150 %) is shorter than
        # a page: nothing is cut off, and the window's own minimum height stays small
        self.page_scroll = QScrollArea()
        self.page_scroll.setWidgetResizable(True)
        self.page_scroll.setFrameShape(QFrame.Shape.NoFrame)
        self.page_scroll.setWidget(_PageHolder(self.stack))
        split = QSplitter()
        split.addWidget(self.steps)
        split.addWidget(self.page_scroll)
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
                         QDockWidget.DockWidgetFeature.DockWidgetFloatable |
                         QDockWidget.DockWidgetFeature.DockWidgetClosable)
        self.addDockWidget(Qt.DockWidgetArea.BottomDockWidgetArea, dock)
        self.log_dock = dock
        self._build_menus()
        self.link_label = QLabel()
        self.statusBar().addPermanentWidget(self.link_label)
        ctl.logMessage.connect(self.log.appendPlainText)
        self._log_handler = feed_widget(self.log)  # warnings and errors of every thread, the traceback in the file
        ctl.stepChanged.connect(self._on_step)
        ctl.linkStateChanged.connect(self._on_link)
        self._current: Page | None = None
        self._on_step(ctl.step.value)
        self._on_link(ctl.link_state.value)
        self._fit_to_screen()

    def _build_menus(self) -> None:
        """File (quit), View (the log, which folds away on a short screen), Help (about)."""
        bar = self.menuBar()
        file_menu = bar.addMenu(self.tr("&File"))
        quit_action = QAction(self.tr("&Quit"), self)
        quit_action.setShortcut(QKeySequence.StandardKey.Quit)
        quit_action.setShortcutContext(Qt.ShortcutContext.ApplicationShortcut)
        quit_action.triggered.connect(self.close)
        file_menu.addAction(quit_action)
        view_menu = bar.addMenu(self.tr("&View"))
        log_action = self.log_dock.toggleViewAction()
        log_action.setText(self.tr("Probe link &log"))
        log_action.setShortcut(QKeySequence("Ctrl+L"))
        view_menu.addAction(log_action)
        help_menu = bar.addMenu(self.tr("&Help"))
        about = QAction(self.tr("&About inclical"), self)
        about.triggered.connect(self._about)
        help_menu.addAction(about)

    def _about(self) -> None:
        QMessageBox.about(self, self.tr("About inclical"),
                          self.tr("inclical {0}\nCalibration workstation for inclinometer probes "
                                  "(hybrid method).").format(__version__))

    def _fit_to_screen(self) -> None:
        screen = self.screen()
        if screen is not None:
            self.fit_to(screen.availableGeometry())
        else:
            self.resize(*PREFERRED_SIZE)

    def fit_to(self, free: QRect) -> None:
        """Open at 1280x860 or the screen's free area, whichever is smaller; on a short screen
        the log starts folded away (View ▸ Probe link log, Ctrl+L, brings it back)."""
        width, height = PREFERRED_SIZE
        # leave room for the title bar the window manager adds
        self.resize(min(width, free.width()), min(height, free.height() - TITLE_BAR_PX))
        self.log_dock.setVisible(free.height() >= LOG_SHOWN_FROM_SCREEN_HEIGHT)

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


