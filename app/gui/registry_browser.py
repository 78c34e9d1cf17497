"""The registry browser: search by serial, date, operator, status; per probe its history,
the drift table and the drift plot. Thin over app.registry.browse (no Qt there)."""

from __future__ import annotations

import html
import logging
import math

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import Qt, Signal
from PySide6.QtGui import QBrush, QColor
from PySide6.QtWidgets import (
    QComboBox,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QPushButton,
    QSplitter,
    QTableWidget,
    QTableWidgetItem,
    QVBoxLayout,
    QWidget,
)

from ..core import messages
from ..core.errors import InclicalError
from ..registry import Registry, browse
from ..registry.drift import GROUPS
from . import absent
from .dates import utc_text
from .labels import WrappedLabel

log = logging.getLogger(__name__)


def plain(v: float, digits: int, sign: bool = False) -> str:
    """`digits` significant digits with a decimal point and never an exponent (the UI's one rule
    for numbers: "-0.00001435", not "-1.435e-05", in a column of decimals)."""
    text = np.format_float_positional(float(v), precision=digits, unique=False, fractional=False, trim="-")
    return ("+" + text if sign and not text.startswith("-") else text).replace("+-", "-")


GROUP_COLOURS = ("#d62728", "#ff7f0e", "#8c564b", "#1f77b4", "#2ca02c", "#17becf", "#9467bd", "#7f7f7f")
FLAG_BG = QColor("#fdecea")


class RegistryBrowser(QWidget):
    openFolder = Signal(str)  # a calibration folder to review (double-click)

    def __init__(self, registry: Registry | None, lang: str = "en", parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.registry = registry
        self.lang = lang  # the language errors of the registry are worded in
        self.rows: list[dict] = []
        self.history: browse.ProbeHistory | None = None
        self.gap_labels: list[pg.TextItem] = []  # the plot's notes where a point is missing
        outer = QVBoxLayout(self)
        bar = QHBoxLayout()
        self.serial = QLineEdit()
        self.serial.setPlaceholderText(self.tr("serial"))
        self.since = QLineEdit()
        self.since.setPlaceholderText(self.tr("from YYYY-MM-DD"))
        self.until = QLineEdit()
        self.until.setPlaceholderText(self.tr("to YYYY-MM-DD"))
        self.operator = QLineEdit()
        self.operator.setPlaceholderText(self.tr("operator"))
        self.status = QComboBox()
        self.statuses = [
            ("", self.tr("any status")),
            ("pending", self.tr("pending")),
            ("approved", self.tr("approved")),
            ("rejected", self.tr("rejected")),
            ("superseded", self.tr("superseded")),
        ]
        for _, text in self.statuses:
            self.status.addItem(text)
        self.search_button = QPushButton(self.tr("Search"))
        self.search_button.clicked.connect(self.search)
        for w in (self.serial, self.since, self.until, self.operator, self.status, self.search_button):
            bar.addWidget(w)
        outer.addLayout(bar)
        self.message = QLabel()
        self.message.setStyleSheet("color:#b00000;")
        self.message.setWordWrap(True)
        self.message.hide()
        outer.addWidget(self.message)

        split = QSplitter(Qt.Orientation.Vertical)
        self.table = QTableWidget()
        self.table.setEditTriggers(QTableWidget.EditTrigger.NoEditTriggers)
        self.table.setSelectionBehavior(QTableWidget.SelectionBehavior.SelectRows)
        self.table.setSelectionMode(QTableWidget.SelectionMode.SingleSelection)
        self.table.itemSelectionChanged.connect(self._selected)
        self.table.cellDoubleClicked.connect(self._open)
        split.addWidget(self.table)

        lower = QSplitter()
        self.plot = pg.PlotWidget(background="w")
        self.plot.setLabel("left", self.tr("change since the previous calibration / limit"))
        self.plot.setLabel("bottom", self.tr("calibration"))
        self.plot.showGrid(x=True, y=True, alpha=0.3)
        self.plot.setMinimumHeight(200)
        # until a probe is chosen the plot is empty: say how to fill it (its bare axes read 0.1 … 0.9)
        self.plot.setTitle(
            self.tr("Choose a calibration in the list to plot its probe's drift"), color="#555", size="10pt"
        )
        self.plot.hideAxis("bottom")
        self.plot.hideAxis("left")
        # the curves' names below the plot in their colours, wrapped to its width: a legend
        # inside it (eight names) covered the first calibrations' points
        self.plot_legend = WrappedLabel()
        self.plot_legend.setTextFormat(Qt.TextFormat.RichText)
        plot_box = QWidget()
        plot_lay = QVBoxLayout(plot_box)
        plot_lay.setContentsMargins(0, 0, 0, 0)
        plot_lay.addWidget(self.plot, 1)
        plot_lay.addWidget(self.plot_legend)
        self.table_drift = QTableWidget()
        self.table_drift.setEditTriggers(QTableWidget.EditTrigger.NoEditTriggers)
        lower.addWidget(plot_box)
        lower.addWidget(self.table_drift)
        lower.setStretchFactor(0, 3)
        lower.setStretchFactor(1, 2)
        lower.setSizes([700, 580])
        split.addWidget(lower)
        split.setStretchFactor(0, 1)
        split.setStretchFactor(1, 1)
        outer.addWidget(split, 1)
        self.group_names = {
            "accelerometer.bias": self.tr("accelerometer bias"),
            "accelerometer.scale": self.tr("accelerometer scale"),
            "accelerometer.nonorthogonality": self.tr("accelerometer non-orthogonality"),
            "magnetometer.bias": self.tr("magnetometer bias"),
            "magnetometer.scale": self.tr("magnetometer scale"),
            "magnetometer.nonorthogonality": self.tr("magnetometer non-orthogonality"),
            "verification.zenith_deg": self.tr("verification zenith error"),
            "verification.azimuth_deg": self.tr("verification azimuth error"),
        }

    def _error(self, text: str) -> None:
        self.message.setText(text)
        self.message.setVisible(bool(text))

    def search(self) -> None:
        if self.registry is None:
            self._error(self.tr("No registry is open."))
            return
        status = self.statuses[self.status.currentIndex()][0]
        try:
            self.rows = browse.search(
                self.registry,
                self.serial.text().strip(),
                status,
                self.since.text().strip(),
                self.until.text().strip(),
                self.operator.text().strip(),
            )
            states = {
                r["calibration_sha256"]: browse.files_state(self.registry, r["calibration_sha256"]) for r in self.rows
            }
        except InclicalError as e:
            log.info("registry browser: %s", e)
            self._error(messages.error_text(e, self.lang))
            return
        self._error("")
        words = {
            "pending": self.tr("pending"),
            "approved": self.tr("approved"),
            "rejected": self.tr("rejected"),
            "superseded": self.tr("superseded"),
        }
        files = {
            "ok": self.tr("unchanged"),
            "changed": self.tr("CHANGED: {0}"),
            "missing": self.tr("missing: {0}"),
            "absent": self.tr("not on this workstation"),
        }
        head = [
            self.tr("serial"),
            self.tr("model"),
            self.tr("status"),
            self.tr("certificate"),
            self.tr("calibrated (UTC)"),
            self.tr("operator"),
            self.tr("workstation"),
            self.tr("files"),
        ]
        t = self.table
        t.setColumnCount(len(head))
        t.setHorizontalHeaderLabels(head)
        t.setRowCount(len(self.rows))
        for i, r in enumerate(self.rows):
            state, file = states[r["calibration_sha256"]]
            cells = [
                r["serial"],
                r["model"],
                words.get(r["status"], r["status"]),
                r["certificate"]
                or (absent.certificate_pending() if r["status"] == "pending" else absent.certificate_none()),
                utc_text(r["created_utc"], zone=False),
                r["operator"],
                r["workstation"],
                files[state].format(file),
            ]
            for j, c in enumerate(cells):
                item = QTableWidgetItem(str(c))
                if state == "changed" or state == "missing":
                    item.setBackground(QBrush(FLAG_BG))
                t.setItem(i, j, item)
        t.horizontalHeader().setStretchLastSection(False)  # else a second search leaves it as wide as its text
        t.resizeColumnsToContents()
        t.horizontalHeader().setStretchLastSection(True)
        if self.rows:
            t.selectRow(len(self.rows) - 1)

    def _selected(self) -> None:
        rows = self.table.selectionModel().selectedRows()
        if not rows or self.registry is None:
            return
        r = self.rows[rows[0].row()]
        self.show_probe(r["serial"], r["model"])

    def _open(self, row: int, _col: int) -> None:
        self.openFolder.emit(self.rows[row]["folder"])

    def show_probe(self, serial: str, model: str | None = None) -> None:
        assert self.registry is not None
        try:
            self.history = h = browse.history(self.registry, serial, model)
        except InclicalError as e:
            self._error(messages.error_text(e, self.lang))
            return
        self.plot.clear()
        self.plot_legend.clear()
        self.table_drift.clear()
        if h is None:
            return
        self.plot.showAxis("bottom")
        self.plot.showAxis("left")
        self.plot.setTitle(
            self.tr("Drift of probe {0} #{1} over {2} calibrations").format(h.model, h.serial, len(h.records)),
            color="k",
            size="10pt",
        )
        x = list(range(1, len(h.records) + 1))
        gaps: dict[int, list[str]] = {}  # calibration number -> why a group has no point there
        shown = list(zip(GROUP_COLOURS, [g for g in GROUPS if g in h.limits], strict=False))
        self.plot_legend.setText(
            " &nbsp; ".join(
                f"<span style='color:{colour}'>■&nbsp;{html.escape(self.group_names.get(g, g)).replace(' ', '&nbsp;')}</span>"
                for colour, g in shown
            )
        )
        for colour, g in shown:
            ys = [math.nan if v is None else v for v in h.ratios(g)]
            self.plot.plot(
                x,
                ys,
                pen=pg.mkPen(colour, width=2),
                symbol="o",
                symbolSize=6,
                symbolBrush=colour,
                name=self.group_names.get(g, g),
                connect="finite",  # a missing point is a gap in the line, never a 0 ("no change")
            )
            for k, why in zip(x, h.missing(g), strict=True):
                if why is not None and self._gap_reason(why) not in gaps.setdefault(k, []):
                    gaps[k].append(self._gap_reason(why))
        self.gap_labels = []
        for i, (k, reasons) in enumerate(sorted((k, r) for k, r in gaps.items() if r)):
            # above the gap's place on the zero line, each a line higher than the one before so
            # neighbours do not overlap; the first and the last lean inwards so they are not cut
            lean = 0.0 if k == 1 and len(x) > 1 else 1.0 if k == len(x) and len(x) > 1 else 0.5
            label = pg.TextItem("× " + "; ".join(reasons), color="#606060", anchor=(lean, 1.0 + 1.2 * i))
            label.setPos(k, 0.0)
            self.plot.addItem(label)
            self.gap_labels.append(label)
        self.plot.addItem(
            pg.InfiniteLine(
                pos=1.0,
                angle=0,
                pen=pg.mkPen("#b00000", width=1, style=Qt.PenStyle.DashLine),
                label=self.tr("limit"),
                # its right end at the plot's right edge, above the line (centred there, half of
                # the word ran past the edge)
                labelOpts={"color": "#b00000", "position": 0.99, "anchors": [(1, 1), (1, 1)]},
            )
        )
        ax = self.plot.getAxis("bottom")
        ax.setTicks([[(k, f"{k}: {r.created_utc[:10]}") for k, r in zip(x, h.records, strict=True)]])
        self.plot.setXRange(0.7, len(x) + 0.3)
        self._drift_table(h)

    def _quantity(self, name: str) -> str:
        """`accelerometer.bias.x` in the operator's words: "accelerometers, bias x"."""
        if name == "azimuth_offset_deg":
            return self.tr("stand azimuth offset Δα, °")
        parts = name.split(".")
        words = {
            "accelerometer": self.tr("accelerometers"),
            "magnetometer": self.tr("magnetometers"),
            "verification": self.tr("verification error"),
            "bias": self.tr("bias"),
            "scale": self.tr("scale"),
            "nonorthogonality": self.tr("non-orthogonality"),
            "zenith_deg": self.tr("zenith, °"),
            "azimuth_deg": self.tr("azimuth, °"),
        }
        if not parts or parts[0] not in words:
            return name
        return words[parts[0]] + ", " + " ".join(words.get(p, p) for p in parts[1:])

    def _gap_reason(self, why: str) -> str:
        """Why the verification curves have no point at a calibration (drift.history's `missing`)."""
        return {
            "no_verification": absent.no_verification(),
            "previous_no_verification": self.tr("previous calibration without verification"),
            "not_defined": self.tr("no verification error defined"),
            "previous_not_defined": self.tr("previous calibration: no verification error defined"),
        }.get(why, why)

    @staticmethod
    def _no_verification(positions: int, quantity: str) -> str:
        """Why a calibration has no largest verification error: none was verified, or no
        position had that error defined (no quadrant reading; the azimuth of a vertical one)."""
        if not positions:
            return absent.no_verification()
        return absent.no_quadrant() if quantity == "zenith_deg" else absent.undefined_vertical()

    def _drift_table(self, h: browse.ProbeHistory) -> None:
        """Rows: each coefficient and the verification errors; per calibration its value and,
        from the second on, the change (red where beyond the limit)."""
        names = list(h.rows[0]["coefficients"]) + ["verification.zenith_deg", "verification.azimuth_deg"]
        t = self.table_drift
        head = [self.tr("quantity")]
        words = {
            "pending": self.tr("pending"),
            "approved": self.tr("approved"),
            "rejected": self.tr("rejected"),
            "superseded": self.tr("superseded"),
        }
        for k, r in enumerate(h.records, start=1):
            head.append(f"{k}: {r.certificate.label if r.certificate else words.get(r.status, r.status)}")
        t.setColumnCount(len(head))
        t.setHorizontalHeaderLabels(head)
        t.setRowCount(len(names))
        t.verticalHeader().hide()
        for i, name in enumerate(names):
            t.setItem(i, 0, QTableWidgetItem(self._quantity(name)))
            for k, row in enumerate(h.rows):
                if name.startswith("verification."):
                    quantity = name.split(".", 1)[1]
                    v = row["verification"].get(quantity)
                    text = self._no_verification(h.verification[k], quantity) if v is None else f"{v:.3f}°"
                else:
                    v = row["coefficients"].get(name)
                    text = absent.not_in_calibration() if v is None else plain(v, 5)
                ch = row["changes"].get(name)
                if ch is not None:
                    text += f"  (Δ {plain(ch, 2, sign=True)})"
                item = QTableWidgetItem(text)
                if any(f["quantity"] == name for f in row["flags"]):
                    item.setBackground(QBrush(FLAG_BG))
                    item.setForeground(QBrush(QColor("#b00000")))
                t.setItem(i, k + 1, item)
        t.resizeColumnsToContents()
