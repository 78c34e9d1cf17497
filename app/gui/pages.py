"""The wizard's pages. Each is a thin view: it reads the controller and calls its methods.

Pages refresh from the controller on its signals and on one UI timer (100 ms) while
visible; they never look at frames, files or threads themselves.
"""

from __future__ import annotations

import datetime as _dt
import errno
import logging
import math
import os
import sys
from collections.abc import Callable
from typing import Any

from PySide6.QtCore import QCoreApplication, Qt, QTimer
from PySide6.QtWidgets import (
    QCheckBox,
    QComboBox,
    QDoubleSpinBox,
    QFileDialog,
    QFormLayout,
    QGridLayout,
    QGroupBox,
    QHBoxLayout,
    QInputDialog,
    QLabel,
    QLineEdit,
    QPlainTextEdit,
    QProgressBar,
    QPushButton,
    QRadioButton,
    QVBoxLayout,
    QWidget,
)

from ..core import messages
from ..core.errors import InclicalError
from ..core.plan import STAGE_ACCEL, STAGE_MAG, STAGE_VERIFY, PlannedPosition
from ..probe.link import PortInfo, list_ports
from ..workflow.capture import CaptureRefused
from ..workflow.controller import Step, WorkflowController
from ..workflow.details import SessionDetails, new_session_path
from ..workflow.link import link_state_text
from . import absent
from .folders import folder_problem, tell_unwritable
from .keys import bind_keys
from .labels import WrappedLabel
from .plots import LivePlots
from .probe_view import ProbeView
from .progress_grid import ProgressGrid

log = logging.getLogger(__name__)

UI_REFRESH_MS = 100


def _fmt_angle(v: float, undefined: str) -> str:
    return undefined if not math.isfinite(v) else f"{v:.1f}°"


class Page(QWidget):
    """Base: a title, a body, and the controller."""

    step: Step

    def __init__(self, ctl: WorkflowController, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.ctl = ctl
        self.outer = QVBoxLayout(self)
        self.title = QLabel()
        f = self.title.font()
        f.setPointSize(f.pointSize() + 4)
        f.setBold(True)
        self.title.setFont(f)
        self.outer.addWidget(self.title)
        self.message = WrappedLabel()
        self.message.setStyleSheet("color:#b00000;")
        self.message.hide()

    def show_error(self, text: str) -> None:
        if text:
            log.info("%s: %s", type(self).__name__, text)  # what the operator was told, for the log file
        self.message.setText(text)
        self.message.setVisible(bool(text))

    def entered(self) -> None:
        """Called when the page becomes the current one."""

    def left(self) -> None:
        """Called when another page becomes current."""


# ----------------------------------------------------------------------------- connect
def port_hint(error: str, port: str, platform: str = sys.platform) -> str:
    """What to do about a port that cannot be opened, when the reason says more than the error."""
    if os.strerror(errno.EACCES) in error or "Access is denied" in error or "PermissionError" in error:
        if platform.startswith("linux"):
            return QCoreApplication.translate(
                "ConnectPage",
                "Your user may not open {0}. On Linux serial ports belong to the dialout group; "
                "add yourself to it once with\n    sudo usermod -aG dialout $USER\nthen log out and in again "
                "(or restart the PC) and press Connect.",
            ).format(port)
        return QCoreApplication.translate(
            "ConnectPage",
            "{0} is held by another program (a terminal, another workstation) or your user may not "
            "open it: close the other program and press Connect.",
        ).format(port)
    if os.strerror(errno.EBUSY) in error:
        return QCoreApplication.translate(
            "ConnectPage", "{0} is in use by another program: close it and press Connect."
        ).format(port)
    if os.strerror(errno.ENOENT) in error:
        return QCoreApplication.translate(
            "ConnectPage", "No such port: is the probe's cable plugged in? Press Refresh to list the ports present now."
        )
    return ""


class ConnectPage(Page):
    step = Step.CONNECT

    def __init__(
        self,
        ctl: WorkflowController,
        open_source: Callable[[str, str | None, int], None],
        parent: QWidget | None = None,
    ) -> None:
        super().__init__(ctl, parent)
        self._open_source = open_source
        self.title.setText(self.tr("Connect the probe"))
        intro = QLabel(
            self.tr(
                "Connect the probe's cable to the workstation, choose its port and press "
                "Connect. Without a probe, use the built-in simulator."
            )
        )
        intro.setWordWrap(True)
        self.outer.addWidget(intro)
        box = QGroupBox(self.tr("Probe link"))
        form = QFormLayout(box)
        self.sim = QRadioButton(self.tr("Probe simulator (in this program)"))
        self.serial = QRadioButton(self.tr("Serial port"))
        self.serial.setChecked(True)
        # the ports present now, and any pyserial URL or device path typed by hand
        self.port = QComboBox()
        self.port.setEditable(True)
        self.port.setInsertPolicy(QComboBox.InsertPolicy.NoInsert)
        self.port.setMinimumContentsLength(24)
        self.port.setSizeAdjustPolicy(QComboBox.SizeAdjustPolicy.AdjustToMinimumContentsLengthWithIcon)
        line = self.port.lineEdit()
        assert line is not None
        line.setPlaceholderText(self.tr("e.g. /dev/ttyUSB0, COM3 or socket://127.0.0.1:7000"))
        self.refresh_ports_btn = QPushButton(self.tr("Refresh"))
        self.refresh_ports_btn.setToolTip(self.tr("List the serial ports present now (after plugging in the cable)"))
        port_row = QHBoxLayout()
        port_row.addWidget(self.port, 1)
        port_row.addWidget(self.refresh_ports_btn)
        self.port_info = QLabel()
        self.port_info.setWordWrap(True)
        self.port_info.setStyleSheet("color:#555;")
        self.baud = QComboBox()
        for rate in (9600, 19200, 38400, 57600, 115200, 230400):
            self.baud.addItem(str(rate), rate)
        self.baud.setCurrentText("115200")
        form.addRow(self.sim)
        form.addRow(self.serial)
        form.addRow(self.tr("Port:"), port_row)
        form.addRow("", self.port_info)
        form.addRow(self.tr("Baud rate:"), self.baud)
        self.outer.addWidget(box)
        row = QHBoxLayout()
        self.connect_btn = QPushButton(self.tr("Connect"))
        self.disconnect_btn = QPushButton(self.tr("Disconnect"))
        self.next_btn = QPushButton(self.tr("Next: session details"))
        for b in (self.connect_btn, self.disconnect_btn, self.next_btn):
            row.addWidget(b)
        row.addStretch(1)
        self.outer.addLayout(row)
        self.state = QLabel()
        self.outer.addWidget(self.state)
        self.message.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)  # the command copies
        self.outer.addWidget(self.message)
        self.outer.addStretch(1)
        self.connect_btn.clicked.connect(self._connect)
        self.disconnect_btn.clicked.connect(self.ctl.detach_source)
        self.next_btn.clicked.connect(self._next)
        self.refresh_ports_btn.clicked.connect(self.refresh_ports)
        self.port.currentTextChanged.connect(self._show_port_info)
        self.port.currentTextChanged.connect(lambda _t: self.serial.setChecked(True) if _t else None)
        ctl.linkStateChanged.connect(lambda _s: self.refresh())
        self._ports: list[PortInfo] = []
        self.refresh_ports()
        self.refresh()

    def port_text(self) -> str:
        return self.port.currentText().strip()

    def set_port(self, text: str) -> None:
        self.port.setEditText(text)

    def refresh_ports(self) -> None:
        """Fill the list with the serial ports present now; what was typed stays."""
        typed = self.port_text()
        try:
            self._ports = list_ports()
        except (OSError, RuntimeError) as e:  # a platform whose port enumeration fails
            log.exception("cannot list the serial ports")
            self._ports = []
            why = messages.os_error(e, self.ctl.lang) if isinstance(e, OSError) else str(e)
            self.port_info.setText(self.tr("Cannot list the serial ports: {0}").format(why))
            return
        self.port.blockSignals(True)
        self.port.clear()
        for p in self._ports:
            self.port.addItem(p.device, p.device)
            self.port.setItemData(self.port.count() - 1, p.description, Qt.ItemDataRole.ToolTipRole)
        # nothing typed or remembered, and one adapter plugged in (not a board's bare UART): that one
        adapters = [p for p in self._ports if p.hwid and p.hwid != "n/a"]
        self.port.setEditText(typed or (adapters[0].device if len(adapters) == 1 else ""))
        self.port.blockSignals(False)
        self._show_port_info(self.port_text())

    def _show_port_info(self, text: str) -> None:
        known = next((p for p in self._ports if p.device == text.strip()), None)
        if known is not None:
            self.port_info.setText(known.description if known.description != "n/a" else known.hwid)
        elif not self._ports:
            self.port_info.setText(
                self.tr(
                    "No serial port found: plug in the probe's adapter and press Refresh, "
                    "or type a device path or URL (socket://HOST:PORT)."
                )
            )
        else:
            self.port_info.setText(
                self.tr("{0} serial port(s) found; open the list to choose.").format(len(self._ports))
            )

    def _connect(self) -> None:
        self.show_error("")
        kind = "simulator" if self.sim.isChecked() else "serial"
        port = self.port_text() or None
        if kind == "serial" and not port:
            self.show_error(self.tr("Enter the serial port (or choose the simulator)."))
            return
        try:
            self._open_source(kind, port, int(self.baud.currentData()))
        except (InclicalError, OSError, ValueError) as e:
            log.warning("cannot open the probe link %s: %s", port, e)
            text = self.tr("Cannot open the probe link: {0}").format(messages.error_text(e, self.ctl.lang))
            hint = port_hint(str(e), port or "")
            self.show_error(text + ("\n" + hint if hint else ""))
        self.refresh()

    def _next(self) -> None:
        try:
            self.ctl.connection_done()
        except CaptureRefused as e:
            self.show_error(str(e))

    def refresh(self) -> None:
        st = self.ctl.link_state.value
        self.state.setText(self.tr("Link state: {0}").format(link_state_text(st)))
        self.next_btn.setEnabled(self.ctl.source is not None)
        self.disconnect_btn.setEnabled(self.ctl.source is not None)


# ----------------------------------------------------------------------------- details
class DetailsPage(Page):
    step = Step.DETAILS

    def __init__(self, ctl: WorkflowController, default_dir: str, parent: QWidget | None = None) -> None:
        super().__init__(ctl, parent)
        self.title.setText(self.tr("Session details"))
        grid = QHBoxLayout()
        probe = QGroupBox(self.tr("Probe and operator"))
        pf = QFormLayout(probe)
        self.model = QLineEdit()
        self.serial = QLineEdit()
        self.operator = QLineEdit()
        self.stand = QLineEdit()
        pf.addRow(self.tr("Probe model:"), self.model)
        pf.addRow(self.tr("Serial number:"), self.serial)
        pf.addRow(self.tr("Operator:"), self.operator)
        pf.addRow(self.tr("Stand:"), self.stand)
        self.limb = _spin(0, 359.9, 1, 45.0, "°")
        pf.addRow(self.tr("Stage 1 azimuth limb:"), self.limb)
        self.verify = QCheckBox(self.tr("Verification positions after stage 2"))
        self.verify.setChecked(True)
        pf.addRow(self.verify)
        site = QGroupBox(self.tr("Site and geomagnetic field"))
        sf = QFormLayout(site)
        self.site = QLineEdit()
        self.lat = _spin(-90, 90, 4, 56.86, "°")
        self.lon = _spin(-180, 180, 4, 35.90, "°")
        self.date = QLineEdit(SessionDetails().date)
        self.total = _spin(0, 100000, 1, 0.0, " " + self.tr("nT"))
        self.dip = _spin(-90, 90, 3, 0.0, "°")
        self.decl = _spin(-180, 180, 3, 0.0, "°")
        for w in (self.total, self.dip, self.decl):
            w.setSpecialValueText(self.tr("not set"))
            w.setMinimum(w.minimum() - 1 if w is not self.total else 0)
        self.total.setMinimum(0)
        self.dip.setMinimum(-91)
        self.decl.setMinimum(-181)
        self.dip.setValue(-91)
        self.decl.setValue(-181)
        self.lookup_btn = QPushButton(self.tr("From the geomagnetic model"))
        self.lookup_note = QLabel()
        self.lookup_note.setWordWrap(True)
        sf.addRow(self.tr("Site:"), self.site)
        sf.addRow(self.tr("Latitude:"), self.lat)
        sf.addRow(self.tr("Longitude:"), self.lon)
        sf.addRow(self.tr("Date (YYYY-MM-DD):"), self.date)
        sf.addRow(self.tr("Total field:"), self.total)
        sf.addRow(self.tr("Dip:"), self.dip)
        sf.addRow(self.tr("Declination:"), self.decl)
        sf.addRow(self.lookup_btn)
        sf.addRow(self.lookup_note)
        grid.addWidget(probe)
        grid.addWidget(site)
        self.outer.addLayout(grid)
        frow = QHBoxLayout()
        # the session file: a new name per probe and day (serial, date, counter) in the sessions
        # folder, until the operator types or browses to a file of their own
        self.sessions_dir = default_dir
        self._path_chosen = False
        self.path = QLineEdit()
        self.path.setToolTip(
            self.tr(
                "Every capture is written to this file at once; a new file per probe and "
                "day (serial, date, counter) unless you choose one"
            )
        )
        browse = QPushButton(self.tr("Browse…"))
        frow.addWidget(QLabel(self.tr("Session file:")))
        frow.addWidget(self.path, 1)
        frow.addWidget(browse)
        self.outer.addLayout(frow)
        row = QHBoxLayout()
        self.back_btn = QPushButton(self.tr("Back"))
        self.resume_btn = QPushButton(self.tr("Open and resume…"))
        self.start_btn = QPushButton(self.tr("Start the calibration"))
        row.addWidget(self.back_btn)
        row.addStretch(1)
        row.addWidget(self.resume_btn)
        row.addWidget(self.start_btn)
        self.outer.addLayout(row)
        self.outer.addWidget(self.message)
        self.outer.addStretch(1)
        browse.clicked.connect(self._browse)
        self.lookup_btn.clicked.connect(self.lookup)
        self.back_btn.clicked.connect(ctl.back)
        self.start_btn.clicked.connect(self.start)
        self.resume_btn.clicked.connect(self._resume_dialog)
        self.path.textEdited.connect(lambda _t: setattr(self, "_path_chosen", True))
        self.serial.textChanged.connect(lambda _t: self.suggest_path())
        self.date.textChanged.connect(lambda _t: self.suggest_path())
        self._set_tooltips()
        self.suggest_path()

    def _set_tooltips(self) -> None:
        """What each stand and site value means, and its unit."""
        tips = (
            (
                self.limb,
                self.tr(
                    "The azimuth limb's setting for every stage 1 (accelerometer) position, in degrees; "
                    "the plan's default is 45°"
                ),
            ),
            (self.stand, self.tr("The calibration stand's name or inventory number (printed on the certificate)")),
            (
                self.lat,
                self.tr("The site's geographic latitude in degrees, north positive (for the geomagnetic model)"),
            ),
            (
                self.lon,
                self.tr("The site's geographic longitude in degrees, east positive (for the geomagnetic model)"),
            ),
            (
                self.total,
                self.tr(
                    "Magnitude of the Earth's magnetic field at the stand, in nanotesla (nT); the "
                    "magnetometers are scaled to it"
                ),
            ),
            (
                self.dip,
                self.tr(
                    "Magnetic dip (inclination): the field's angle below the horizontal, in degrees; "
                    "positive in the northern hemisphere"
                ),
            ),
            (
                self.decl,
                self.tr("Magnetic declination: the angle from true north to magnetic north, in degrees, east positive"),
            ),
        )
        for widget, tip in tips:
            widget.setToolTip(tip)

    def set_sessions_dir(self, folder: str) -> None:
        self.sessions_dir = folder
        self.suggest_path()

    def suggest_path(self) -> None:
        """The next free session file name for this serial and date, unless one was chosen."""
        if self._path_chosen:
            return
        self.path.setText(str(new_session_path(self.sessions_dir, self.serial.text(), self.date.text().strip())))

    def choose_path(self, path: str) -> None:
        """A session file the operator chose (Browse, --session): kept as it is."""
        self._path_chosen = True
        self.path.setText(path)

    def clear_for_new_session(self) -> None:
        """File ▸ New: the next probe. The operator, stand and site stay; the probe and file go."""
        self.serial.clear()
        self.date.setText(SessionDetails().date)
        self._path_chosen = False
        self.suggest_path()
        self.show_error("")

    def details(self) -> SessionDetails:
        def opt(w: QDoubleSpinBox) -> float | None:
            return None if w.value() == w.minimum() else float(w.value())

        return SessionDetails(
            probe_model=self.model.text(),
            probe_serial=self.serial.text(),
            operator=self.operator.text(),
            stand=self.stand.text(),
            site_name=self.site.text(),
            latitude_deg=self.lat.value(),
            longitude_deg=self.lon.value(),
            date=self.date.text().strip(),
            total_field_nt=opt(self.total),
            dip_deg=opt(self.dip),
            declination_deg=opt(self.decl),
            stage1_limb_deg=self.limb.value(),
            verification=self.verify.isChecked(),
        )

    def lookup(self) -> None:
        date = self.date.text().strip()
        try:
            _dt.date.fromisoformat(date)
        except ValueError:
            self.lookup_note.setText(self.tr("Cannot look up the field: {0} is not a date YYYY-MM-DD.").format(date))
            return
        try:
            f = self.ctl.lookup_field(self.lat.value(), self.lon.value(), date)
        except ValueError as e:  # coordinates off the globe (the spin boxes keep them on it)
            log.warning("field lookup for %s: %s", date, e)
            self.lookup_note.setText(self.tr("Cannot look up the field: {0}").format(str(e)))
            return
        if f is None:
            self.lookup_note.setText(self.tr("No geomagnetic model is installed; enter the lab's values."))
            return
        self.total.setValue(round(f.total_field_nt, 1))
        self.dip.setValue(round(f.dip_deg, 3))
        self.decl.setValue(round(f.declination_deg, 3))
        self.lookup_note.setText(
            self.tr("Values from {0} for {1}; edit them if the lab has better ones.").format(
                f.model, self.date.text().strip()
            )
        )

    def _browse(self) -> None:
        fn, _ = QFileDialog.getSaveFileName(
            self, self.tr("Session file"), self.path.text(), self.tr("Sessions (*.session.json *.json)")
        )
        if fn:
            self.sessions_dir = os.path.dirname(fn)  # remembered: the next probe's session goes there too
            self.choose_path(fn)

    def start(self) -> None:
        self.show_error("")
        d = self.details()
        problems = d.problems()
        if problems:
            self.show_error("\n".join(problems))
            return
        self.suggest_path()  # a file of this name may have appeared since (another workstation)
        path = self.path.text().strip()
        folder = os.path.dirname(os.path.abspath(path))
        problem = folder_problem(folder)
        if problem:
            self.show_error(self.tr("Cannot write the session file: {0}").format(problem))
            tell_unwritable(self, folder, problem)
            return
        try:
            self.ctl.new_session(d, path)
        except InclicalError as e:
            self.show_error(messages.error_text(e, self.ctl.lang))
        except OSError as e:  # the folder went away or turned read-only between the check and the write
            log.exception("cannot start the session %s", path)
            problem = messages.os_error(e, self.ctl.lang)
            self.show_error(self.tr("Cannot write the session file: {0}").format(problem))
            tell_unwritable(self, folder, problem)

    def resume(self, path: str) -> None:
        self.show_error("")
        try:
            self.ctl.open_session(path)
        except InclicalError as e:
            self.show_error(self.tr("Cannot resume: {0}").format(messages.error_text(e, self.ctl.lang)))

    def _resume_dialog(self) -> None:
        fn, _ = QFileDialog.getOpenFileName(
            self,
            self.tr("Open a session"),
            os.path.dirname(self.path.text()),
            self.tr("Sessions (*.session.json *.json)"),
        )
        if fn:
            self.resume(fn)

    def entered(self) -> None:
        d = self.ctl.details
        if self.dip.value() == self.dip.minimum() and self.total.value() == self.total.minimum():
            self.lookup()  # prefill from the model; every value stays editable
        if self.ctl.session is not None:
            self.model.setText(d.probe_model)
            self.serial.setText(d.probe_serial)
            self.operator.setText(d.operator)
            if self.ctl.session_path is not None:
                self.choose_path(str(self.ctl.session_path))  # the open session's file, not a new name


def _spin(lo: float, hi: float, decimals: int, value: float, suffix: str) -> QDoubleSpinBox:
    s = QDoubleSpinBox()
    s.setRange(lo, hi)
    s.setDecimals(decimals)
    s.setValue(value)
    s.setSuffix(suffix)
    return s


# ----------------------------------------------------------------------------- capture
class CapturePage(Page):
    step = Step.CAPTURE

    def __init__(self, ctl: WorkflowController, parent: QWidget | None = None) -> None:
        super().__init__(ctl, parent)
        top = QHBoxLayout()
        left = QVBoxLayout()
        self.setup = WrappedLabel()
        dials = QGroupBox(self.tr("Set the stand"))
        df = QFormLayout(dials)
        self.dial_zenith = QLabel()
        self.dial_limb = QLabel()
        self.dial_mark = QLabel()
        for w in (self.dial_zenith, self.dial_limb, self.dial_mark):
            f = w.font()
            f.setPointSize(f.pointSize() + 3)
            f.setBold(True)
            w.setFont(f)
        df.addRow(self.setup)
        df.addRow(self.tr("Zenith / sweep dial:"), self.dial_zenith)
        df.addRow(self.tr("Azimuth limb:"), self.dial_limb)
        df.addRow(self.tr("Toolface mark:"), self.dial_mark)
        dial_tips = (
            (
                self.dial_zenith,
                self.tr(
                    "Zenith angle to set on the stand's zenith (sweep) dial, in degrees: 0° is the "
                    "probe pointing straight down, 90° horizontal"
                ),
            ),
            (
                self.dial_limb,
                self.tr(
                    "Azimuth to set on the stand's azimuth limb, in degrees from the limb's zero; set "
                    "it precisely — the magnetometer calibration relies on it"
                ),
            ),
            (
                self.dial_mark,
                self.tr("Toolface (rotation of the probe about its own axis) to set on the toolface mark, in degrees"),
            ),
        )
        for widget, tip in dial_tips:
            widget.setToolTip(tip)
            label = df.labelForField(widget)
            if label is not None:
                label.setToolTip(tip)
        left.addWidget(dials)
        readout = QGroupBox(self.tr("Live readout"))
        rf = QGridLayout(readout)
        self.live_zenith = QLabel()
        self.live_azimuth = QLabel()
        self.live_toolface = QLabel()
        self.live_temp = QLabel()
        self.live_note = WrappedLabel()
        live_rows = (
            (
                self.tr("Zenith:"),
                self.live_zenith,
                self.tr("The probe's zenith angle now, from its accelerometers, in degrees (0° = vertical, down)"),
            ),
            (
                self.tr("Azimuth:"),
                self.live_azimuth,
                self.tr(
                    "The probe's magnetic azimuth now, in degrees clockwise from magnetic north; undefined "
                    "when the probe is vertical"
                ),
            ),
            (
                self.tr("Toolface:"),
                self.live_toolface,
                self.tr("The probe's rotation about its axis now, in degrees; undefined when the probe is vertical"),
            ),
            (self.tr("Temperature:"), self.live_temp, self.tr("The probe's internal temperature, in °C")),
        )
        # two readings a row (zenith, azimuth / toolface, temperature): the values are short, and
        # on a 720-line screen the rows saved keep the page whole at the verification positions
        for k, (name, w, tip) in enumerate(live_rows):
            label = QLabel(name)
            label.setToolTip(tip)
            w.setToolTip(tip)
            rf.addWidget(label, k // 2, 2 * (k % 2))
            rf.addWidget(w, k // 2, 2 * (k % 2) + 1)
        rf.setColumnStretch(1, 1)
        rf.setColumnStretch(3, 1)
        rf.addWidget(self.live_note, 2, 0, 1, 4)
        left.addWidget(readout)
        top.addLayout(left, 2)
        right = QVBoxLayout()
        self.view = ProbeView()
        legend = QLabel(self.tr("dashed grey: asked · blue: live"))
        legend.setStyleSheet("color:#555;")
        right.addWidget(self.view, 1)
        right.addWidget(legend)
        top.addLayout(right, 3)
        self.outer.addLayout(top)
        self.stability = QLabel()
        f = self.stability.font()
        f.setBold(True)
        self.stability.setFont(f)
        self.warning = WrappedLabel()
        self.warning.setStyleSheet("color:#a05000;")
        self.outer.addWidget(self.stability)
        self.outer.addWidget(self.warning)
        self.quadrant_label = QLabel(self.tr("Zenith on the quadrant:"))
        self.quadrant = _spin(-1, 180, 2, -1, "°")
        self.quadrant.setSpecialValueText(self.tr("enter"))
        self.quadrant.setToolTip(
            self.tr(
                "The zenith angle read on the quadrant (the reference level) at this verification position, in degrees"
            )
        )
        buttons = QHBoxLayout()
        self.back_btn = QPushButton(self.tr("Back"))
        self.move_btn = QPushButton(self.tr("Move the stand (simulator)"))
        self.capture_btn = QPushButton(self.tr("Capture"))
        self.capture_btn.setDefault(True)
        self.override_btn = QPushButton(self.tr("Capture anyway…"))
        self.redo_btn = QPushButton(self.tr("Redo the last capture"))
        self.skip_btn = QPushButton(self.tr("Skip"))
        self.finish_btn = QPushButton(self.tr("Finish: go to solve"))
        self.auto = QCheckBox(self.tr("Capture automatically when still"))
        for b in (self.move_btn, self.capture_btn, self.override_btn):
            buttons.addWidget(b)
        buttons.addWidget(self.auto)
        buttons.addStretch(1)
        self.outer.addLayout(buttons)
        nav = QHBoxLayout()
        for b in (self.back_btn, self.redo_btn, self.skip_btn, self.finish_btn):
            nav.addWidget(b)
        nav.addStretch(1)
        # the quadrant's reading (verification positions only) at the end of the navigation row,
        # not on a row of its own: a 720-line screen has no row to spare there
        nav.addWidget(self.quadrant_label)
        nav.addWidget(self.quadrant)
        self.outer.addLayout(nav)
        self.outer.addWidget(self.message)
        bottom = QHBoxLayout()
        self.grid = ProgressGrid()
        bottom.addWidget(self.grid)
        self.plots = LivePlots()
        bottom.addWidget(self.plots, 1)
        self.outer.addLayout(bottom, 1)
        self._last_captured: str | None = None
        self.timer = QTimer(self)
        self.timer.setInterval(UI_REFRESH_MS)
        self.timer.timeout.connect(self.refresh_live)
        self.back_btn.clicked.connect(self._back)
        self.move_btn.clicked.connect(ctl.move_stand)
        self.capture_btn.clicked.connect(self.capture)
        self.override_btn.clicked.connect(self.capture_override)
        self.redo_btn.clicked.connect(self._redo_last)
        self.skip_btn.clicked.connect(ctl.next_position)
        self.finish_btn.clicked.connect(self._finish)
        self.auto.toggled.connect(lambda on: setattr(ctl, "auto_capture", bool(on)))
        self.quadrant.valueChanged.connect(self._quadrant)
        self.shortcuts = [
            sc
            for button, action in (
                (self.capture_btn, "capture"),
                (self.override_btn, "override"),
                (self.redo_btn, "redo"),
                (self.skip_btn, "skip"),
                (self.move_btn, "move"),
                (self.finish_btn, "finish"),
            )
            for sc in bind_keys(self, button, action)
        ]
        self.grid.positionClicked.connect(self._cell)
        ctl.positionChanged.connect(lambda _p: self.refresh_position())
        ctl.sessionChanged.connect(self.refresh_position)
        ctl.stillChanged.connect(lambda _s: self.refresh_live())
        ctl.linkStateChanged.connect(lambda _s: self.refresh_live())
        ctl.captured.connect(self._on_captured)
        ctl.captureFailed.connect(self.show_error)  # an auto-capture whose write failed, too

    # reading the controller ----------------------------------------------------
    def refresh_position(self) -> None:
        ctl = self.ctl
        p = ctl.current
        self.grid.set_plan([q.id for q in ctl.plan])
        self.grid.set_status({q.id: ctl.status(q.id) for q in ctl.plan}, p.id if p else None)
        if p is None:
            return
        same = [q for q in ctl.plan if q.stage == p.stage]
        n = same.index(p) + 1
        stage = {
            STAGE_ACCEL: self.tr("Stage 1 — accelerometers"),
            STAGE_MAG: self.tr("Stage 2 — magnetometers"),
            STAGE_VERIFY: self.tr("Verification"),
        }[p.stage]
        self.title.setText(self.tr("{0}: position {1} ({2} of {3})").format(stage, p.id, n, len(same)))
        self.setup.setText(self._setup_text(p))
        d = p.dials
        if p.stage == STAGE_ACCEL and p.plane == 0:
            self.dial_zenith.setText(self.tr("90° (horizontal, by the quadrant)"))
        else:
            self.dial_zenith.setText(f"{d.get('sweep_deg', p.zenith_deg):.0f}°")
        limb = d.get("azimuth_limb_deg", p.azimuth_deg)
        self.dial_limb.setText(self.tr("{0:.0f}° (precisely)").format(limb))
        mark = d.get("toolface_mark_deg")
        if p.stage == STAGE_ACCEL and p.plane == 0:
            self.dial_mark.setText(self.tr("rotate to ≈ {0:.0f}°").format(p.toolface_deg))
        else:
            self.dial_mark.setText(f"{mark:.0f}°" if mark is not None else absent.no_mark())
        verify = p.stage == STAGE_VERIFY
        self.quadrant_label.setVisible(verify)
        self.quadrant.setVisible(verify)
        self.quadrant.blockSignals(True)
        self.quadrant.setValue(ctl.quadrant_zenith if ctl.quadrant_zenith is not None else -1)
        self.quadrant.blockSignals(False)
        self.move_btn.setVisible(ctl.stand_operator is not None)
        self.redo_btn.setEnabled(self._last_captured is not None)
        self.finish_btn.setEnabled(ctl.calibration_complete())
        self.refresh_live()

    def _setup_text(self, p: PlannedPosition) -> str:
        if p.stage == STAGE_ACCEL and p.plane == 0:
            return self.tr(
                "Tool horizontal (set it with the quadrant). Rotate the tool about its axis to the toolface below."
            )
        if p.stage == STAGE_ACCEL:
            return self.tr(
                "Toolface mark {0:.0f}°; sweep the zenith dial in the zenith plane to the value below."
            ).format(p.dials.get("toolface_mark_deg") or 0.0)
        if p.stage == STAGE_MAG:
            return self.tr("Set the zenith, then the azimuth limb precisely, then the toolface mark.")
        return self.tr(
            "A position not used for calibration: set it, then read the zenith on the quadrant and enter it below."
        )

    def refresh_live(self) -> None:
        ctl = self.ctl
        lv = ctl.live
        # no zenith: no frames yet; azimuth and toolface of a vertical attitude are undefined
        missing = absent.no_frames() if not math.isfinite(lv.zenith_deg) else absent.undefined_vertical()
        vertical = lv.vertical and math.isfinite(lv.zenith_deg)
        # with the link down the last frames' angles are not the probe's now: say so, not them
        stale = not ctl.link_ok and math.isfinite(lv.zenith_deg)
        if stale:
            for w in (self.live_zenith, self.live_azimuth, self.live_toolface, self.live_temp):
                w.setText(absent.no_link())
        else:
            self.live_zenith.setText(_fmt_angle(lv.zenith_deg, missing))
            self.live_azimuth.setText(missing if vertical else _fmt_angle(lv.azimuth_deg, missing))
            self.live_toolface.setText(missing if vertical else _fmt_angle(lv.toolface_deg, missing))
            no_temp = absent.not_reported() if lv.frames else absent.no_frames()
            self.live_temp.setText(no_temp if lv.temp_c is None else f"{lv.temp_c:.2f} °C")
        self.live_note.setText(
            self.tr("Readout from the preliminary calibration (stage 1).")
            if lv.basis == "preliminary"
            else self.tr("Calibrated readout.")
            if lv.calibrated
            else self.tr("Rough readout (not yet calibrated): a few degrees off is normal.")
        )
        p = ctl.current
        asked = (p.zenith_deg, p.azimuth_deg, p.toolface_deg) if p else None
        live = (lv.zenith_deg, lv.azimuth_deg, lv.toolface_deg) if math.isfinite(lv.zenith_deg) and not stale else None
        self.view.set_attitudes(asked, live)
        if not ctl.link_ok:
            self.stability.setText(
                self.tr("Probe link {0} — capture waits; everything captured is saved.").format(
                    link_state_text(ctl.link_state.value)
                )
            )
            self._stability_colour("#b00000")
        elif ctl.detector.still and ctl.positions.blockers():
            # still, but the session waits for something (the quadrant's reading): say what
            self.stability.setText(self.tr("Still. {0}").format(ctl.positions.blockers()[0]))
            self._stability_colour("#a05000")
        elif ctl.detector.still and ctl.check is not None and not ctl.check.ok:
            # still, but not where it was asked: never "ready" beside a disabled Capture button
            self.stability.setText(self.tr("Still, but not at the asked position — see below"))
            self._stability_colour("#a05000")
        elif ctl.detector.still:
            self.stability.setText(self.tr("Still — ready to capture"))
            self._stability_colour("#107010")
        else:
            self.stability.setText(self.tr("Moving — wait until the probe is still"))
            self._stability_colour("#a05000")
        self.warning.setText(ctl.check_warning())
        q = -1.0 if ctl.quadrant_zenith is None else ctl.quadrant_zenith  # the simulator may have read it
        if self.quadrant.isVisible() and abs(self.quadrant.value() - q) > 1e-9 and not self.quadrant.hasFocus():
            self.quadrant.blockSignals(True)
            self.quadrant.setValue(q)
            self.quadrant.blockSignals(False)
        check = ctl.check
        can = ctl.can_capture() and check is not None  # no check yet: nothing to judge by
        ok = check is not None and check.ok
        self.capture_btn.setEnabled(can and ok)
        self.override_btn.setEnabled(can and not ok)
        self.plots.refresh(ctl.ring.view())

    def _stability_colour(self, colour: str) -> None:
        """Restyle the stability line only when its colour changes: the readout refreshes ten
        times a second, and each style sheet set is parsed and re-polished anew."""
        css = f"color:{colour};"
        if self.stability.styleSheet() != css:
            self.stability.setStyleSheet(css)

    # acting on it ----------------------------------------------------------------
    def capture(self) -> None:
        self.show_error("")
        try:
            self.ctl.capture()
        except CaptureRefused as e:
            self.show_error(str(e))

    def capture_override(self, reason: str | None = None) -> None:
        if not reason:
            reason, ok = QInputDialog.getText(
                self,
                self.tr("Capture anyway"),
                self.tr("The position check failed. Why capture anyway? (stored with the position)"),
            )
            if not ok:
                return
        if not (reason or "").strip():
            self.show_error(self.tr("A reason is needed to override the position check."))
            return
        try:
            self.ctl.capture(override_reason=reason)
            self.show_error("")
        except CaptureRefused as e:
            self.show_error(str(e))

    def _on_captured(self, pid: str) -> None:
        self._last_captured = pid
        self.refresh_position()

    def _redo_last(self) -> None:
        if self._last_captured:
            self.ctl.redo(self._last_captured)

    def _cell(self, pid: str) -> None:
        self.show_error("")
        self.ctl.redo(pid) if self.ctl.status(pid) != "missing" else self.ctl.goto(pid)

    def _back(self) -> None:
        self.show_error("")
        self.ctl.back()

    def _finish(self) -> None:
        try:
            self.ctl.finish_capture()
        except CaptureRefused as e:
            self.show_error(str(e))

    def _quadrant(self, v: float) -> None:
        self.ctl.set_quadrant(None if v < 0 else float(v))
        self.refresh_live()

    def entered(self) -> None:
        self.refresh_position()
        self.timer.start()

    def left(self) -> None:
        self.timer.stop()


# ----------------------------------------------------------------------------- solve
class SolvePage(Page):
    step = Step.SOLVE

    def __init__(self, ctl: WorkflowController, parent: QWidget | None = None) -> None:
        super().__init__(ctl, parent)
        self.title.setText(self.tr("Solve"))
        self.summary = QLabel()
        self.summary.setWordWrap(True)
        self.outer.addWidget(self.summary)
        self.progress = QProgressBar()
        self.progress.setRange(0, 1000)
        self.status = QLabel()
        self.outer.addWidget(self.progress)
        self.outer.addWidget(self.status)
        row = QHBoxLayout()
        self.back_btn = QPushButton(self.tr("Back"))
        self.solve_btn = QPushButton(self.tr("Solve"))
        self.cancel_btn = QPushButton(self.tr("Cancel"))
        self.results_btn = QPushButton(self.tr("Results"))
        for b in (self.back_btn, self.solve_btn, self.cancel_btn, self.results_btn):
            row.addWidget(b)
        row.addStretch(1)
        self.outer.addLayout(row)
        self.outer.addWidget(self.message)
        self.outer.addStretch(1)
        self.back_btn.clicked.connect(ctl.back)
        self.solve_btn.clicked.connect(self.solve)
        self.cancel_btn.clicked.connect(ctl.cancel_solve)
        self.results_btn.clicked.connect(ctl.show_results)
        ctl.solveStarted.connect(self.refresh)
        ctl.solveProgress.connect(self._progress)
        ctl.solveCancelled.connect(self._cancelled)
        ctl.solveFailed.connect(self._failed)
        ctl.solveFinished.connect(lambda _c: self.refresh())

    def solve(self) -> None:
        self.show_error("")
        self.progress.setValue(0)
        try:
            self.ctl.start_solve()
        except CaptureRefused as e:
            self.show_error(str(e))
        self.refresh()

    def _progress(self, fraction: float, message: str) -> None:
        self.progress.setValue(int(round(1000 * max(0.0, min(1.0, fraction)))))
        self.status.setText(self.stage_text(message))

    def stage_text(self, message: str) -> str:
        """The solver's stage (it reports in English, as its log does) in the UI's language."""
        stages = [
            ("initial solution", self.tr("Initial solution")),
            ("accelerometer", self.tr("Choosing the accelerometer model")),
            ("magnetometer", self.tr("Choosing the magnetometer model")),
            ("coupled refinement", self.tr("Coupled refinement of both triads")),
            ("fit report", self.tr("Fit report and uncertainty budget")),
            ("done", self.tr("Done")),
        ]
        for prefix, text in stages:
            if message.startswith(prefix):
                return text
        return self.tr("Solving…")

    def _cancelled(self) -> None:
        self.status.setText(self.tr("Cancelled. Nothing was changed; you can solve again."))
        self.refresh()

    def _failed(self, msg: str) -> None:
        self.show_error(self.tr("The solve failed: {0}").format(msg))
        self.refresh()

    def refresh(self) -> None:
        ctl = self.ctl
        s = ctl.session
        n = len(s.positions) if s else 0
        nv = len(s.by_stage(STAGE_VERIFY)) if s else 0
        self.summary.setText(
            self.tr(
                "{0} positions captured ({1} for verification). The solver fits the "
                "accelerometers, the magnetometers and the stand's azimuth offset Δα; it "
                "runs in the background and can be cancelled."
            ).format(n, nv)
        )
        running = ctl.solve_running
        self.solve_btn.setEnabled(not running and ctl.calibration_complete())
        self.cancel_btn.setEnabled(running)
        self.back_btn.setEnabled(not running)
        self.results_btn.setEnabled(not running and ctl.calibration is not None)

    def entered(self) -> None:
        self.refresh()


# ----------------------------------------------------------------------------- export
class ExportPage(Page):
    step = Step.EXPORT

    def __init__(self, ctl: WorkflowController, default_dir: str, parent: QWidget | None = None) -> None:
        super().__init__(ctl, parent)
        self.title.setText(self.tr("Export"))
        intro = QLabel(
            self.tr(
                "Writes calibration.json into a new folder of its own (serial, date, counter) under "
                "the folder below; when the calibration is accepted, also the session and the draft "
                "certificate (certificate.pdf), and registers it for the supervisor's approval."
            )
        )
        intro.setWordWrap(True)
        self.outer.addWidget(intro)
        row = QHBoxLayout()
        self.outdir = QLineEdit(default_dir)
        browse = QPushButton(self.tr("Browse…"))
        row.addWidget(QLabel(self.tr("Calibrations folder:")))
        row.addWidget(self.outdir, 1)
        row.addWidget(browse)
        self.outer.addLayout(row)
        brow = QHBoxLayout()
        self.back_btn = QPushButton(self.tr("Back"))
        self.export_btn = QPushButton(self.tr("Export"))
        brow.addWidget(self.back_btn)
        brow.addWidget(self.export_btn)
        brow.addStretch(1)
        self.outer.addLayout(brow)
        self.status = QLabel()
        self.status.setWordWrap(True)
        self.outer.addWidget(self.status)
        self.files = QPlainTextEdit()
        self.files.setReadOnly(True)
        self.files.setMaximumHeight(120)
        self.outer.addWidget(self.files)
        self.outer.addWidget(self.message)
        self.outer.addStretch(1)
        browse.clicked.connect(self._browse)
        self.back_btn.clicked.connect(ctl.back)
        self.export_btn.clicked.connect(self.export)
        ctl.exportFinished.connect(self._done)
        ctl.exportFailed.connect(self._failed)
        self.registered: Any = None  # app.desk.Registered of the last export

    def _browse(self) -> None:
        d = QFileDialog.getExistingDirectory(self, self.tr("Export folder"), self.outdir.text())
        if d:
            self.outdir.setText(d)

    def export(self) -> None:
        """Export into a new folder of its own: an earlier export is never overwritten."""
        from ..registry.folder import new_calibration_folder

        self.show_error("")
        try:
            solved = self.ctl.solved
            if solved is None or self.ctl.results_stale:
                self.ctl.go_export()  # refuses with the reason
            assert solved is not None
        except CaptureRefused as e:
            self._failed(str(e))
            return
        root = self.outdir.text().strip()
        problem = folder_problem(root)
        if problem:
            self._failed(problem)
            tell_unwritable(self, root, problem)
            return
        try:
            created = getattr(solved.calibration, "created_utc", "") if solved.calibration is not None else ""
            folder = new_calibration_folder(root, str(solved.probe.get("serial", "")), created)
        except InclicalError as e:
            self._failed(messages.error_text(e, self.ctl.lang))
            return
        self.status.setText(self.tr("Exporting…"))
        self.export_btn.setEnabled(False)
        try:
            self.ctl.start_export(str(folder))
        except CaptureRefused as e:
            folder.rmdir()
            self._failed(str(e))

    def _done(self, outdir: str, code: int) -> None:
        self.export_btn.setEnabled(True)
        if code == 0:
            self.status.setText(self.tr("Done: the calibration and its certificate are in {0}.").format(outdir))
            self._register(outdir)
        else:
            self.status.setText(
                self.tr(
                    "calibration.json is in {0}, marked not accepted; no certificate was "
                    "issued (the quality gates failed)."
                ).format(outdir)
            )
        try:
            self.files.setPlainText("\n".join(sorted(os.listdir(outdir))))
        except OSError as e:
            log.warning("cannot list %s: %s", outdir, e.strerror or e)

    def _register(self, outdir: str) -> None:
        """Record the exported folder as pending review (app.desk, as `inclical solve` does)."""
        from ..desk import register_after_solve

        if self.ctl.session_path is None:
            return
        try:
            done = register_after_solve(outdir, self.ctl.session_path, None, self.ctl.lang)
        except InclicalError as e:
            log.warning("export: %s not registered: %s", outdir, e)
            self.show_error(self.tr("Not registered: {0}").format(messages.error_text(e, self.ctl.lang)))
            return
        if done.pending:
            self.show_error(
                self.tr(
                    "The registry is out of reach ({0}); the registration is pending: run "
                    "inclical registry sync {1} when it is back."
                ).format(done.reason_text(self.ctl.lang), outdir)
            )
        else:
            self.status.setText(self.status.text() + " " + self.tr("Registered as pending review."))
        self.registered = done

    def _failed(self, msg: str) -> None:
        self.export_btn.setEnabled(True)
        self.status.setText("")
        self.show_error(self.tr("Export failed: {0}").format(msg))
