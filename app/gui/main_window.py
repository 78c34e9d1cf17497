"""The main window: the steps down the side, the current page, the probe-link log.

It only switches pages on the controller's stepChanged and turns the connect page's
choice into a FrameSource; everything else is the pages' and the controller's.
"""

from __future__ import annotations

import logging
import os
from collections.abc import Callable
from pathlib import Path
from typing import Any

from PySide6.QtCore import QEvent, QObject, QRect, QSize, Qt
from PySide6.QtGui import QAction, QActionGroup, QCloseEvent, QGuiApplication, QKeySequence, QResizeEvent
from PySide6.QtWidgets import (
    QApplication,
    QDockWidget,
    QFileDialog,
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
from ..core import messages
from ..core.errors import InclicalError
from ..core.userconfig import data_dir
from ..logs import log_file
from ..workflow.capture import CaptureRefused
from ..workflow.controller import STEP_ORDER, Step, WorkflowController
from ..workflow.details import new_session_path
from ..workflow.link import link_state_text
from ..workflow.sources import StandOperator, open_serial, open_simulator
from .folders import folder_problem, tell_unwritable
from .i18n import LANGUAGES
from .logdock import detach, feed_widget
from .manual import ManualDialog
from .pages import CapturePage, ConnectPage, DetailsPage, ExportPage, Page, SolvePage
from .results import ResultsPage
from .settings import WorkstationSettings

log = logging.getLogger(__name__)

# the window's size where the screen has room for it; smaller screens get their free area
PREFERRED_SIZE = (1280, 860)
TITLE_BAR_PX = 40
# below this free screen height the log dock starts hidden, so the capture page fits whole
LOG_SHOWN_FROM_SCREEN_HEIGHT = 900

# the languages' names in the View ▸ Language menu, each in its own language
LANGUAGE_NAMES = {"en": "English", "ru": "Русский"}
RECORDING_SUFFIX = ".inclrec"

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
    # False where quitting is not the operator's choice (a signal, --screenshot, a test's teardown)
    ask_before_quit = True

    def __init__(
        self,
        ctl: WorkflowController,
        *,
        source_factory: SourceFactory | None = None,
        work_dir: str | None = None,
        settings: WorkstationSettings | None = None,
    ) -> None:
        super().__init__()
        self.ctl = ctl
        self._factory = source_factory or default_source_factory
        self.settings = settings if settings is not None else WorkstationSettings()
        # where sessions and calibration folders go unless the operator chose (and we remember)
        # others: the platform's data folder, or work_dir (a test's temporary folder)
        base = Path(work_dir) if work_dir else data_dir()
        sessions_dir = self.settings.text("folders/sessions") or str(base / "sessions")
        calibrations_dir = self.settings.text("folders/calibrations") or str(base / "calibrations")
        self._exported_revision: int | None = None
        self._settings_problem_told = False
        self._base_title = self.tr("inclical — inclinometer calibration")
        self.setWindowTitle(self._base_title)
        self.steps = QListWidget()
        self.steps.setMinimumWidth(170)
        self.steps.setMaximumWidth(220)
        self.steps.setFocusPolicy(Qt.FocusPolicy.NoFocus)
        names = {
            Step.CONNECT: self.tr("1. Probe connection"),
            Step.DETAILS: self.tr("2. Session details"),
            Step.CAPTURE: self.tr("3. Positions"),
            Step.SOLVE: self.tr("4. Solve"),
            Step.RESULTS: self.tr("5. Results"),
            Step.EXPORT: self.tr("6. Export"),
        }
        for s in STEP_ORDER:
            it = QListWidgetItem(names[s])
            it.setFlags(Qt.ItemFlag.ItemIsEnabled)
            self.steps.addItem(it)
        self.stack = QStackedWidget()
        self.connect_page = ConnectPage(ctl, self.open_source)
        self.details_page = DetailsPage(ctl, sessions_dir)
        self.capture_page = CapturePage(ctl)
        self.solve_page = SolvePage(ctl)
        self.results_page = ResultsPage(ctl)
        self.export_page = ExportPage(ctl, calibrations_dir)
        self.pages: dict[Step, Page] = {}
        for page in (
            self.connect_page,
            self.details_page,
            self.capture_page,
            self.solve_page,
            self.results_page,
            self.export_page,
        ):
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
        split.setChildrenCollapsible(False)
        # the step list as wide as it may be, the rest for the page (not a strip of nothing between)
        split.setSizes([self.steps.maximumWidth(), PREFERRED_SIZE[0]])
        self.setCentralWidget(split)
        self.log = QPlainTextEdit()
        self.log.setReadOnly(True)
        self.log.setMaximumBlockCount(2000)
        self.log.setMaximumHeight(130)
        dock = QDockWidget(self.tr("Probe link log"), self)
        dock.setObjectName("log")
        dock.setWidget(self.log)
        dock.setFeatures(
            QDockWidget.DockWidgetFeature.DockWidgetMovable
            | QDockWidget.DockWidgetFeature.DockWidgetFloatable
            | QDockWidget.DockWidgetFeature.DockWidgetClosable
        )
        self.addDockWidget(Qt.DockWidgetArea.BottomDockWidgetArea, dock)
        self.log_dock = dock
        self._manual: ManualDialog | None = None
        self._build_menus()
        self.link_label = QLabel()
        self.statusBar().addPermanentWidget(self.link_label)
        ctl.logMessage.connect(self.log.appendPlainText)
        self._log_handler = feed_widget(self.log)  # warnings and errors of every thread, the traceback in the file
        ctl.stepChanged.connect(self._on_step)
        ctl.linkStateChanged.connect(self._on_link)
        ctl.sessionChanged.connect(self._on_session)
        ctl.exportFinished.connect(lambda _o, _c: setattr(self, "_exported_revision", ctl.positions.revision))
        self._current: Page | None = None
        self._on_step(ctl.step.value)
        self._on_link(ctl.link_state.value)
        self._fit_to_screen()
        self._restore()

    # ------------------------------------------------------------- remembered
    def _restore(self) -> None:
        """Put back what the last run left: port, operator, stand, site, window geometry."""
        st = self.settings
        c, d = self.connect_page, self.details_page
        if st.text("connect/kind") == "simulator":
            c.sim.setChecked(True)
        port = st.text("connect/port")
        if port:
            c.set_port(port)
        baud = st.text("connect/baud")
        if baud and c.baud.findText(baud) >= 0:
            c.baud.setCurrentText(baud)
        for key, field in (("details/operator", d.operator), ("details/stand", d.stand), ("details/site", d.site)):
            value = st.text(key)
            if value:
                field.setText(value)
        for key, spin in (("details/latitude_deg", d.lat), ("details/longitude_deg", d.lon)):
            number = st.number(key)
            if number is not None and spin.minimum() <= number <= spin.maximum():
                spin.setValue(number)
        geometry = st.geometry()
        if geometry is not None and not self.restoreGeometry(geometry):
            log.warning("%s: window/geometry cannot be restored; the window opens at its default size", st.path)

    def remember(self) -> None:
        """Write what the next run starts from (also after connecting and starting a session)."""
        st = self.settings
        c, d = self.connect_page, self.details_page
        st.set("connect/kind", "simulator" if c.sim.isChecked() else "serial")
        st.set("connect/port", c.port_text())
        st.set("connect/baud", c.baud.currentText())
        st.set("details/operator", d.operator.text().strip())
        st.set("details/stand", d.stand.text().strip())
        st.set("details/site", d.site.text().strip())
        st.set("details/latitude_deg", repr(d.lat.value()))
        st.set("details/longitude_deg", repr(d.lon.value()))
        st.set("folders/sessions", d.sessions_dir)
        st.set("folders/calibrations", self.export_page.outdir.text().strip())
        st.set("window/geometry", self.saveGeometry())
        problem = st.save()
        if problem and not self._settings_problem_told:
            self._settings_problem_told = True
            self.statusBar().showMessage(self.tr("Settings not saved: {0}").format(problem), 15000)

    # ------------------------------------------------------------------ menus
    def _build_menus(self) -> None:
        """File (new, open, recent, quit), View (the log, which folds away on a short screen; the
        language), Help (the manual on F1, about)."""
        bar = self.menuBar()
        file_menu = bar.addMenu(self.tr("&File"))
        self.new_action = QAction(self.tr("&New session"), self)
        self.new_action.setShortcut(QKeySequence.StandardKey.New)
        self.new_action.triggered.connect(self.new_session)
        file_menu.addAction(self.new_action)
        self.open_action = QAction(self.tr("&Open a session or recording…"), self)
        self.open_action.setShortcut(QKeySequence.StandardKey.Open)
        self.open_action.triggered.connect(self._open_dialog)
        file_menu.addAction(self.open_action)
        self.recent_menu = file_menu.addMenu(self.tr("Open &recent"))
        self.recent_menu.aboutToShow.connect(self._fill_recent)
        self._fill_recent()
        file_menu.addSeparator()
        quit_action = QAction(self.tr("&Quit"), self)
        quit_action.setShortcut(QKeySequence("Ctrl+Q"))
        quit_action.setShortcutContext(Qt.ShortcutContext.ApplicationShortcut)
        quit_action.triggered.connect(self.close)
        file_menu.addAction(quit_action)
        self.quit_action = quit_action
        view_menu = bar.addMenu(self.tr("&View"))
        log_action = self.log_dock.toggleViewAction()
        log_action.setText(self.tr("Probe link &log"))
        log_action.setShortcut(QKeySequence("Ctrl+L"))
        view_menu.addAction(log_action)
        lang_menu = view_menu.addMenu(self.tr("&Language"))
        group = QActionGroup(self)
        self.language_actions: dict[str, QAction] = {}
        for code in LANGUAGES:
            a = QAction(LANGUAGE_NAMES[code], self, checkable=True)
            a.setChecked(code == self.ctl.lang)
            a.triggered.connect(lambda _on=False, c=code: self.choose_language(c))
            group.addAction(a)
            lang_menu.addAction(a)
            self.language_actions[code] = a
        help_menu = bar.addMenu(self.tr("&Help"))
        manual = QAction(self.tr("&Manual"), self)
        manual.setShortcut(QKeySequence(Qt.Key.Key_F1))
        manual.setShortcutContext(Qt.ShortcutContext.ApplicationShortcut)
        manual.triggered.connect(self.show_manual)
        help_menu.addAction(manual)
        self.manual_action = manual
        about = QAction(self.tr("&About inclical"), self)
        about.triggered.connect(self._about)
        help_menu.addAction(about)

    def _about(self) -> None:
        logf = log_file()
        QMessageBox.about(
            self,
            self.tr("About inclical"),
            self.tr("inclical {0}\nCalibration workstation for inclinometer probes (hybrid method).").format(
                __version__
            )
            + "\n\n"
            + self.tr("Settings: {0}\nSessions: {1}\nCalibrations: {2}\nLog: {3}").format(
                self.settings.path,
                self.details_page.sessions_dir,
                self.export_page.outdir.text(),
                logf if logf else self.tr("none"),
            ),
        )

    def show_manual(self) -> ManualDialog:
        """Help ▸ Manual (F1): the operator's manual shipped with the program, in its language."""
        if self._manual is None:
            self._manual = ManualDialog(self.ctl.lang, self)
        self._manual.show()
        self._manual.raise_()
        return self._manual

    def choose_language(self, code: str) -> None:
        """View ▸ Language: remembered; the window shows it from the next start."""
        self.settings.set("ui/language", code)
        self.remember()
        if code != self.ctl.lang:
            self.statusBar().showMessage(
                self.tr("The workstation speaks {0} from its next start.").format(LANGUAGE_NAMES[code]), 15000
            )

    def _fill_recent(self) -> None:
        menu = self.recent_menu
        menu.clear()
        recent = self.settings.recent_sessions()
        for path in recent:
            a = menu.addAction(path)
            a.triggered.connect(lambda _on=False, p=path: self.open_path(p))
        if recent:
            menu.addSeparator()
            menu.addAction(self.tr("Clear the list"), self._clear_recent)
        else:
            menu.addAction(self.tr("(none yet)")).setEnabled(False)

    def _clear_recent(self) -> None:
        self.settings.clear_recent()
        self.remember()

    # ------------------------------------------------------------ file actions
    def new_session(self) -> None:
        """File ▸ New: the open session stays on disk; the details page asks for the next probe."""
        try:
            self.ctl.start_over()
        except CaptureRefused as e:
            QMessageBox.information(self, self.tr("New session"), str(e))
            return
        self._exported_revision = None
        self.details_page.clear_for_new_session()

    def _open_dialog(self) -> None:
        fn, _ = QFileDialog.getOpenFileName(
            self,
            self.tr("Open a session or recording"),
            self.details_page.sessions_dir,
            self.tr(
                "Sessions and recordings (*.session.json *.json *.inclrec);;Sessions (*.session.json *.json);;"
                "Recordings (*.inclrec)"
            ),
        )
        if fn:
            self.open_path(fn)

    def open_path(self, path: str) -> bool:
        """Open a session (resumed at its first missing position) or replay a recording into a new one."""
        if self.ctl.solve_running or self.ctl.export_running:
            QMessageBox.information(
                self,
                self.tr("Open"),
                self.tr("Wait for the solve or export to end (or cancel it) before opening another session."),
            )
            return False
        if not os.path.exists(path):
            self.settings.remove_recent(path)
            QMessageBox.warning(
                self,
                self.tr("Open"),
                self.tr("{0} is not there any more (moved or deleted); it is taken off the recent list.").format(path),
            )
            return False
        if path.endswith(RECORDING_SUFFIX):
            return self.open_recording(path)
        try:
            self.ctl.open_session(path)
        except InclicalError as e:
            log.warning("cannot open the session %s: %s", path, e)
            QMessageBox.warning(self, self.tr("Cannot open the session"), messages.error_text(e, self.ctl.lang))
            return False
        return True

    def open_recording(self, path: str) -> bool:
        """Drive the wizard from a recording (as `inclical replay`) into a new session file; the
        probe link it had is closed, the solve and export are the operator's."""
        from ..probe.recording import read_recording
        from ..workflow.replay import replay_to_session

        try:
            rec = read_recording(path)
        except InclicalError as e:
            log.warning("cannot open the recording %s: %s", path, e)
            QMessageBox.warning(self, self.tr("Cannot open the recording"), messages.error_text(e, self.ctl.lang))
            return False
        probe = rec.header.get("probe") or {}
        target = new_session_path(
            self.details_page.sessions_dir,
            str(probe.get("serial") or "replay"),
            str(rec.header.get("started_utc") or "")[:10],
        )
        problem = folder_problem(target.parent)
        if problem:
            tell_unwritable(self, target.parent, problem)
            return False
        self.ctl.close_session()
        QGuiApplication.setOverrideCursor(Qt.CursorShape.WaitCursor)
        try:
            _ctl, where = replay_to_session(rec, target, self.ctl)
        except (InclicalError, CaptureRefused) as e:
            log.warning("cannot replay %s: %s", path, e)
            QMessageBox.warning(self, self.tr("Cannot replay the recording"), messages.error_text(e, self.ctl.lang))
            return False
        finally:
            QGuiApplication.restoreOverrideCursor()
            self.ctl.detach_source()  # the recording's stand-in link; connect a probe to capture more
        if where:
            QMessageBox.information(
                self,
                self.tr("Recording replayed"),
                self.tr("{0}\n\nThe captures so far are in {1}; connect the probe to capture the rest.").format(
                    where, target
                ),
            )
        else:
            self.statusBar().showMessage(self.tr("Replayed {0} into {1}.").format(path, target), 15000)
        return True

    def _on_session(self) -> None:
        path = self.ctl.session_path
        if path is None or self.ctl.session is None:
            self.setWindowTitle(self._base_title)
            self.setWindowFilePath("")
            return
        self.setWindowTitle(self.tr("{0} — inclical").format(path.name))
        self.setWindowFilePath(str(path))
        recent = self.settings.recent_sessions()
        if not recent or recent[0] != str(path.resolve()):
            self.settings.add_recent(path)
            self.remember()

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
        self.remember()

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

    # ---------------------------------------------------------------- quitting
    def mid_session(self) -> bool:
        """A session open and not exported since its last capture, or a solve or export running."""
        ctl = self.ctl
        if ctl.solve_running or ctl.export_running:
            return True
        return ctl.session is not None and self._exported_revision != ctl.positions.revision

    def quit_question(self) -> QMessageBox:
        """The question before quitting mid-session: the captures are safe, say so."""
        ctl = self.ctl
        name = ctl.session_path.name if ctl.session_path is not None else ""
        captured, planned = ctl.positions.captured_count(), len(ctl.plan)
        question = (
            self.tr("Quit before the export of the session {0}?").format(name)
            if ctl.calibration_complete()
            else self.tr("Quit in the middle of the session {0} ({1} of {2} positions captured)?").format(
                name, captured, planned
            )
        )
        box = QMessageBox(QMessageBox.Icon.Question, self.tr("Quit inclical?"), question, parent=self)
        info = self.tr(
            "Every capture is already saved in the session file; File ▸ Open recent resumes it at the "
            "first missing position."
        )
        if ctl.solve_running:
            info += " " + self.tr("The solve running now is cancelled; solve again after resuming.")
        elif ctl.export_running:
            info += " " + self.tr("The export running now is cancelled; export again after resuming.")
        box.setInformativeText(info)
        box.setObjectName("quit-question")
        self.quit_button = box.addButton(self.tr("Quit"), QMessageBox.ButtonRole.AcceptRole)
        stay = box.addButton(QMessageBox.StandardButton.Cancel)
        box.setDefaultButton(self.quit_button)
        box.setEscapeButton(stay)
        return box

    def closeEvent(self, event: QCloseEvent) -> None:  # noqa: N802 - Qt override
        if self.ask_before_quit and self.mid_session():
            box = self.quit_question()
            box.exec()
            if box.clickedButton() is not self.quit_button:
                event.ignore()
                return
        self.remember()
        if self._manual is not None:
            self._manual.close()
        self.ctl.shutdown()
        if self._current is not None:
            self._current.left()  # its live refresh stops: a closed window a caller keeps must not go on ticking
        detach(self._log_handler)
        super().closeEvent(event)


def close_without_asking() -> None:
    """Close every window now (a signal, a screenshot run): the captures are on disk already."""
    for w in QApplication.topLevelWidgets():
        if isinstance(w, MainWindow):
            w.ask_before_quit = False
    QApplication.closeAllWindows()
