"""The supervisor's review page: a solved calibration folder as the certificate shows it
(every table and figure), the raw positions behind it, drift flags, and the decision.

A thin view: the checks, numbering and rendering are app.registry and app.desk; the page
only shows their results and passes the supervisor's name and comment.
"""

from __future__ import annotations

import json
import logging
from pathlib import Path

import numpy as np
from PySide6.QtCore import Qt, Signal
from PySide6.QtWidgets import (
    QFileDialog,
    QFormLayout,
    QGroupBox,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QPlainTextEdit,
    QPushButton,
    QSplitter,
    QTableWidget,
    QTableWidgetItem,
    QTabWidget,
    QTextBrowser,
    QVBoxLayout,
    QWidget,
)

from ..core import messages
from ..core.calibration import Calibration
from ..core.errors import InclicalError
from ..registry import Registry
from ..registry.folder import CALIBRATION, SESSION, CalibrationFolder
from ..registry.records import CalibrationRecord
from . import absent
from .dates import utc_text

log = logging.getLogger(__name__)

RED = "color:#b00000;"
# the drift flags' box shows this many lines and scrolls for the rest
FLAG_LINES = 5
GREEN = "color:#1b5e20;"


class ReviewPage(QWidget):
    decided = Signal(str)  # the calibration's SHA-256 after a decision (the browser refreshes)

    def __init__(self, registry: Registry | None, lang: str = "en", parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.registry = registry
        self.lang = lang
        self.folder: CalibrationFolder | None = None
        self.record: CalibrationRecord | None = None
        outer = QVBoxLayout(self)
        top = QHBoxLayout()
        self.open_button = QPushButton(self.tr("Open calibration folder…"))
        self.open_button.clicked.connect(self._choose)
        self.path = QLabel(self.tr("No calibration open"))
        top.addWidget(self.open_button)
        top.addWidget(self.path, 1)
        outer.addLayout(top)
        self.state = QLabel()
        f = self.state.font()
        f.setBold(True)
        f.setPointSize(f.pointSize() + 2)
        self.state.setFont(f)
        self.state.setWordWrap(True)
        outer.addWidget(self.state)
        # the drift flags, one a line, in a box of a few lines that scrolls: as one wrapped
        # paragraph 25 flags took a third of a 720-line screen from the certificate
        self.flags = QPlainTextEdit()
        self.flags.setReadOnly(True)
        self.flags.setStyleSheet("QPlainTextEdit { color:#b00000; }")
        self.flags.setLineWrapMode(QPlainTextEdit.LineWrapMode.WidgetWidth)
        self.flags.setMaximumHeight(self.flags.fontMetrics().lineSpacing() * FLAG_LINES + 12)
        self.flags.hide()
        outer.addWidget(self.flags)

        split = QSplitter()
        self.tabs = QTabWidget()
        self.certificate = QTextBrowser()
        self.certificate.setOpenLinks(False)
        self.positions = QTableWidget()
        self.positions.setEditTriggers(QTableWidget.EditTrigger.NoEditTriggers)
        self.tabs.addTab(self.certificate, self.tr("Certificate"))
        self.tabs.addTab(self.positions, self.tr("Raw positions"))
        split.addWidget(self.tabs)

        box = QGroupBox(self.tr("Decision"))
        form = QFormLayout(box)
        self.by = QLineEdit()
        self.by.setPlaceholderText(self.tr("your name"))
        self.comment = QPlainTextEdit()
        self.comment.setPlaceholderText(self.tr("comment (required to reject), or the reason of a re-issue"))
        self.comment.setMaximumHeight(90)
        form.addRow(self.tr("Supervisor"), self.by)
        form.addRow(self.tr("Comment"), self.comment)
        self.approve_button = QPushButton(self.tr("Approve and number"))
        self.reject_button = QPushButton(self.tr("Reject"))
        self.reissue_button = QPushButton(self.tr("Re-issue with a new number"))
        for b, slot in (
            (self.approve_button, self._approve),
            (self.reject_button, self._reject),
            (self.reissue_button, self._reissue),
        ):
            b.clicked.connect(slot)
            form.addRow(b)
        self.result = QLabel()
        self.result.setWordWrap(True)
        # just under the buttons it is about, not centred in the box's free height
        self.result.setAlignment(Qt.AlignmentFlag.AlignLeft | Qt.AlignmentFlag.AlignTop)
        form.addRow(self.result)
        box.setMaximumWidth(330)
        split.addWidget(box)
        split.setStretchFactor(0, 1)
        outer.addWidget(split, 1)
        self._buttons()

    # -- opening ---------------------------------------------------------------------------

    def _choose(self) -> None:
        d = QFileDialog.getExistingDirectory(self, self.tr("Calibration folder"))
        if d:
            self.open_folder(d)

    def open_folder(self, path: str | Path) -> bool:
        """Show a folder; False (with the reason on the page) when it cannot be reviewed."""
        from ..registry.review import locate, sync

        self.folder, self.record = CalibrationFolder(path), None
        self.path.setText(str(path))
        self.result.clear()
        self.flags.hide()
        try:
            cal = self.folder.calibration()
            self._show_document(cal, None)
        except InclicalError as e:
            return self._refuse(messages.error_text(e, self.lang))
        self._show_positions(cal)
        if self.registry is None:
            return self._refuse(self.tr("No registry: the calibration can be read but not reviewed."))
        try:
            if self.folder.pending() is not None:
                sync(self.registry, self.folder)
            self.record = locate(self.registry, self.folder)
        except InclicalError as e:
            log.info("review page: %s", e)
            return self._refuse(messages.error_text(e, self.lang))
        self._show_record()
        return True

    def _refuse(self, text: str) -> bool:
        self.state.setText(text)
        self.state.setStyleSheet(RED)
        self._buttons()
        return False

    def _show_record(self) -> None:
        rec = self.record
        assert rec is not None and self.folder is not None
        cert = rec.certificate
        words = {"pending": self.tr("Pending review"), "approved": self.tr("Approved"), "rejected": self.tr("Rejected")}
        text = f"{words.get(rec.status, rec.status)} — {rec.model} #{rec.serial}, {utc_text(rec.created_utc)}"
        if cert is not None:
            text += " — " + self.tr("certificate {0}, approved by {1}").format(cert.label, cert.approved_by)
        self.state.setText(text)
        self.state.setStyleSheet(GREEN if rec.status == "approved" else RED if rec.status == "rejected" else "")
        flags = rec.drift_flags or []
        if flags:
            limit = self.tr("limit")
            items = [
                f"{messages.quantity_name(f['quantity'], self.lang)} {f['change']:+.3g} ({limit} {f['limit']:.3g})"
                for f in flags
            ]
            head = self.tr("Beyond the probe model's limits since the previous calibration ({0}):").format(len(items))
            self.flags.setPlainText("\n".join([head, *("  • " + i for i in items)]))
            self.flags.show()
        from ..desk import issue_for

        self._show_document(self.folder.calibration(), issue_for(cert, self._assessment(), None))
        self._buttons()

    def _assessment(self):
        from ..registry.review import Assessment, assess

        rec, folder = self.record, self.folder
        assert rec is not None and folder is not None and self.registry is not None
        a = assess(self.registry, folder.calibration(), folder.read_bytes(SESSION), rec.sha256)
        return Assessment(
            a.earlier,
            rec.as_found if rec.as_found is not None else a.as_found,
            list(rec.drift_flags if rec.drift_flags is not None else a.flags),
        )

    def _show_document(self, cal: Calibration, issue) -> None:
        from ..report.certificate import build_document
        from ..report.issue import DRAFT
        from ..report.strings import strings_for

        assert self.folder is not None
        self._document = build_document(
            cal, strings_for(self.lang), issue or DRAFT, source=str(self.folder.file(CALIBRATION))
        )
        self.certificate.setDocument(self._document)

    def _show_positions(self, cal: Calibration) -> None:
        """Every captured position: what was asked, what the stand read, the mean raw frame
        and the fit's residual — the data behind the certificate's tables."""
        assert self.folder is not None
        t = self.positions
        try:
            session = json.loads(self.folder.read_bytes(SESSION).decode("utf-8"))
        except (InclicalError, UnicodeDecodeError, json.JSONDecodeError) as e:
            t.setRowCount(0)
            self.result.setText(messages.error_text(e, self.lang))
            return
        fit = {p.id: p for p in cal.fit.positions}
        cols = session.get("columns") or []
        head = [
            self.tr("position"),
            self.tr("stage"),
            self.tr("zenith (nominal)"),
            self.tr("limb azimuth"),
            self.tr("quadrant zenith"),
            self.tr("frames"),
            "ax",
            "ay",
            "az",
            "fx",
            "fy",
            "fz",
            self.tr("residual, ×10⁻³"),
            self.tr("suspect"),
        ]
        t.setColumnCount(len(head))
        t.setHorizontalHeaderLabels(head)
        stages = {
            "accelerometer": self.tr("accelerometers"),
            "magnetometer": self.tr("magnetometers"),
            "verification": self.tr("verification"),
        }
        rows = session.get("positions") or []
        t.setRowCount(len(rows))
        for i, p in enumerate(rows):
            s = np.asarray(p.get("samples") or [], float)
            mean = [
                s[:, cols.index(c)].mean() if len(s) and c in cols else float("nan")
                for c in ("ax", "ay", "az", "fx", "fy", "fz")
            ]
            f = fit.get(p.get("id"))
            ref = p.get("reference") or {}
            no_channel = absent.no_frames() if not len(s) else absent.not_recorded()
            cells = [
                p.get("id") or absent.not_given(),
                stages.get(p.get("stage"), p.get("stage") or absent.not_given()),
                _num((p.get("nominal") or {}).get("zenith_deg"), ".1f", absent.not_given()),
                _num(ref.get("azimuth_deg"), ".2f", absent.not_read()),
                _num(ref.get("zenith_deg"), ".3f", absent.not_read()),
                str(len(s)),
                *[_num(m, ".1f", no_channel) for m in mean],
                # in 10⁻³ of the unit field, as the certificate's residuals (it read "8.70e-05")
                _num(1e3 * f.residual if f and f.residual is not None else None, ".3f", absent.not_fitted()),
                self.tr("yes") if f is not None and f.suspect else self.tr("no"),
            ]
            for j, c in enumerate(cells):
                t.setItem(i, j, QTableWidgetItem(str(c)))
        t.resizeColumnsToContents()

    # -- deciding --------------------------------------------------------------------------

    def _buttons(self) -> None:
        st = self.record.status if self.record else None
        self.approve_button.setEnabled(st == "pending")
        self.reject_button.setEnabled(st == "pending")
        self.reissue_button.setEnabled(st == "approved")

    def _decide(self, what: str) -> None:
        from .. import desk

        if self.record is None or self.folder is None or self.registry is None:
            return
        by, text = self.by.text().strip(), self.comment.toPlainText().strip()
        if not by:  # asked in the page's words (the desk's own check named the option --by)
            self.result.setText(self.tr("Enter your name as the supervisor first."))
            self.result.setStyleSheet(RED)
            self.by.setFocus()
            return
        try:
            if what == "approve":
                out = desk.approve(self.registry, self.folder.path, by, text or None, self.lang)
                msg = self.tr("Approved: certificate {0}").format(out.certificate.label if out.certificate else "")
            elif what == "reject":
                if not text:
                    self.result.setText(self.tr("Say why in the comment to reject."))
                    self.result.setStyleSheet(RED)
                    return
                out = desk.reject(self.registry, self.folder.path, by, text)
                msg = self.tr("Rejected.")
            else:
                if not text:
                    self.result.setText(self.tr("Give the reason of the re-issue in the comment."))
                    self.result.setStyleSheet(RED)
                    return
                out = desk.reissue(self.registry, self.folder.path, by, text, self.lang)
                msg = self.tr("Re-issued: certificate {0} replaces {1}").format(
                    out.certificate.label if out.certificate else "",
                    out.certificate.supersedes if out.certificate else "",
                )
        except InclicalError as e:
            log.info("review page: %s refused: %s", what, e)
            self.result.setText(messages.error_text(e, self.lang))
            self.result.setStyleSheet(RED)
            return
        self.result.setText(msg)
        self.result.setStyleSheet(GREEN)
        self.record = out.record
        self._show_record()
        self.decided.emit(out.record.sha256)

    def _approve(self) -> None:
        self._decide("approve")

    def _reject(self) -> None:
        self._decide("reject")

    def _reissue(self) -> None:
        self._decide("reissue")


def _num(v, spec: str, why_not: str) -> str:
    """A number as `spec` formats it, or `why_not` (words saying why there is none)."""
    try:
        x = float(v)
    except (TypeError, ValueError):
        return why_not
    return why_not if not np.isfinite(x) else format(x, spec)


__all__ = ["ReviewPage", "CALIBRATION"]
