"""Results: acceptance and the reasons per position, nonlinearity curves per axis and
half-space (the paper's Fig. 2 and 3), residuals per position, verification errors, Δα.

Everything is read from the Calibration the controller holds; a failed gate names its
positions and offers to redo them.
"""

from __future__ import annotations

import logging

import numpy as np
import pyqtgraph as pg
from PySide6.QtWidgets import (
    QGridLayout,
    QHBoxLayout,
    QLabel,
    QPushButton,
    QTableWidget,
    QTableWidgetItem,
    QTabWidget,
    QVBoxLayout,
    QWidget,
)

from ..core import messages
from ..core.calibration import Calibration
from ..core.results import VerificationPoint, max_abs
from ..workflow.capture import CaptureRefused
from ..workflow.controller import Step, WorkflowController
from . import absent
from .pages import Page
from .plots import titled
from .tables import fit_columns

log = logging.getLogger(__name__)

HALF_COLOURS = {"positive": "#1f77b4", "negative": "#d62728"}
# verification bars (their names are in the plot's title, in these colours)
VERIFY_COLOURS = {"zenith": "#1f77b4", "azimuth": "#ff7f0e"}
# residual bars: suspect positions (named by the solver) stand out, as in the progress grid
RESIDUAL_COLOURS = {False: "#3d85c6", True: "#e69138"}
# residuals are plotted in units of 10⁻³ of the unit field (the certificate's Fig. 3)
RESIDUAL_SCALE = 1e3


def _plot(title: str, xlabel: str, ylabel: str) -> pg.PlotWidget:
    w = pg.PlotWidget(background="w")
    w.setTitle(title, color="k", size="9pt")
    w.setLabel("bottom", xlabel)
    w.setLabel("left", ylabel)
    w.showGrid(x=True, y=True, alpha=0.3)
    w.getAxis("left").enableAutoSIPrefix(False)  # "0.2 %" reads better than "200 (x0.001)"
    w.setMinimumHeight(160)
    return w


class ResultsPage(Page):
    step = Step.RESULTS

    def __init__(self, ctl: WorkflowController, parent: QWidget | None = None) -> None:
        super().__init__(ctl, parent)
        self.title.setText(self.tr("Results"))
        self.verdict = QLabel()
        f = self.verdict.font()
        f.setPointSize(f.pointSize() + 2)
        f.setBold(True)
        self.verdict.setFont(f)
        self.outer.addWidget(self.verdict)
        self.stale = QLabel(
            self.tr(
                "Stale: positions were captured after this solve. These results do not "
                "include them; solve again before the export."
            )
        )
        self.stale.setWordWrap(True)
        self.stale.setStyleSheet("color:#b00000; font-weight:bold;")
        self.stale.hide()
        self.outer.addWidget(self.stale)
        self.tabs = QTabWidget()
        self.outer.addWidget(self.tabs, 1)
        # summary
        summary = QWidget()
        sl = QVBoxLayout(summary)
        self.figures = QLabel()
        self.figures.setWordWrap(True)
        sl.addWidget(self.figures)
        self.reasons = QTableWidget(0, 2)
        self.reasons.setHorizontalHeaderLabels([self.tr("Position"), self.tr("Reason")])
        self.reasons.horizontalHeader().setStretchLastSection(True)
        sl.addWidget(self.reasons, 1)
        self.no_reasons = QLabel(self.tr("No position was flagged by the quality gates."))
        sl.addWidget(self.no_reasons)
        self.redo_btn = QPushButton(self.tr("Redo these positions"))
        sl.addWidget(self.redo_btn)
        sl.addStretch(1)  # the room goes to the reasons when there are any (see _summary)
        self._summary_layout = sl
        self.tabs.addTab(summary, self.tr("Summary"))
        # nonlinearity
        self.nl_plots: dict[str, dict[str, pg.PlotWidget]] = {}
        for triad, name in (
            ("accelerometer", self.tr("Accelerometer nonlinearity")),
            ("magnetometer", self.tr("Magnetometer nonlinearity")),
        ):
            tab = QWidget()
            grid = QGridLayout(tab)
            self.nl_plots[triad] = {}
            for k, axis in enumerate("xyz"):
                # the half-spaces' names in the title, in their curves' colours (as the live plots):
                # a legend inside the plot covered the curves' ends and ran past a narrow plot's edge
                w = _plot("", self.tr("normalised projection"), self.tr("correction, %"))
                w.setTitle(
                    titled(
                        self.tr("{0} axis").format(axis),
                        ((self.half_names()[h], HALF_COLOURS[h]) for h in ("positive", "negative")),
                    ),
                    color="k",
                    size="9pt",
                )
                grid.addWidget(w, 0, k)
                self.nl_plots[triad][axis] = w
            self.tabs.addTab(tab, name)
        # residuals
        # ×10⁻³ of the unit field, as on the certificate: the raw values gave ticks like "8e-05"
        self.res_plot = _plot("", self.tr("position (plan order)"), self.tr("residual, ×10⁻³ of the unit field"))
        self.res_plot.setTitle(
            titled(
                self.tr("Residual per position"),
                ((self.tr("fitted"), RESIDUAL_COLOURS[False]), (self.tr("suspect"), RESIDUAL_COLOURS[True])),
            ),
            color="k",
            size="9pt",
        )
        self.tabs.addTab(self.res_plot, self.tr("Residuals"))
        # verification
        ver = QWidget()
        vl = QHBoxLayout(ver)
        self.ver_plot = _plot("", self.tr("verification position"), self.tr("error, °"))
        self.ver_plot.setTitle(
            titled(
                self.tr("Verification errors"),
                (
                    (self.tr("zenith", "plot legend"), VERIFY_COLOURS["zenith"]),
                    (self.tr("azimuth", "plot legend"), VERIFY_COLOURS["azimuth"]),
                ),
            ),
            color="k",
            size="9pt",
        )
        self.ver_table = QTableWidget(0, 3)
        self.ver_table.setEditTriggers(QTableWidget.EditTrigger.NoEditTriggers)
        # two lines each: a header as wide as its numbers, in Russian too
        self.ver_table.setHorizontalHeaderLabels(
            [self.tr("Position"), self.tr("Zenith\nerror, °"), self.tr("Azimuth\nerror, °")]
        )
        fit_columns(self.ver_table)
        vl.addWidget(self.ver_plot, 1)
        vl.addWidget(self.ver_table)
        self.tabs.addTab(ver, self.tr("Verification"))
        row = QHBoxLayout()
        self.back_btn = QPushButton(self.tr("Back"))
        self.export_btn = QPushButton(self.tr("Next: export"))
        row.addWidget(self.back_btn)
        row.addStretch(1)
        row.addWidget(self.export_btn)
        self.outer.addLayout(row)
        self.back_btn.clicked.connect(ctl.back)
        self.export_btn.clicked.connect(self.go_export)
        self.outer.addWidget(self.message)
        self.redo_btn.clicked.connect(self.redo_suspects)
        ctl.sessionChanged.connect(self.show_stale)
        self.tabs.currentChanged.connect(self._render_tab)
        self._dirty: set[int] = set()

    def half_names(self) -> dict[str, str]:
        """The half-spaces as the certificate's figures name them."""
        return {"positive": self.tr("half-space +"), "negative": self.tr("half-space −")}

    def redo_suspects(self) -> None:
        ids = [p.id for p in self.ctl.plan if p.id in self.ctl.suspects]
        if ids:
            self.ctl.redo_positions(ids)

    def entered(self) -> None:
        self.show_error("")
        self.show_calibration()

    def show_stale(self) -> None:
        """Say so when the session changed after the solve; the export waits for a new one."""
        stale = self.ctl.results_stale
        self.stale.setVisible(stale)
        self.export_btn.setEnabled(self.ctl.calibration is not None and not stale)

    def go_export(self) -> None:
        try:
            self.ctl.go_export()
        except CaptureRefused as e:
            self.show_error(str(e))

    def show_calibration(self) -> None:
        """Verdict and summary now; each plot tab when it is first shown (keeps the loop free)."""
        cal = self.ctl.calibration
        if cal is None:
            return
        self.verdict.setText(
            self.tr("Calibration accepted") if cal.accepted else self.tr("The calibration failed its quality gates")
        )
        self.verdict.setStyleSheet("color:#107010;" if cal.accepted else "color:#b00000;")
        self._summary(cal)
        self.show_stale()
        self._dirty = set(range(1, self.tabs.count()))
        self._render_tab(self.tabs.currentIndex())

    def _render_tab(self, index: int) -> None:
        cal = self.ctl.calibration
        if index not in self._dirty or cal is None:
            return
        self._dirty.discard(index)
        if index in (1, 2):
            self._nonlinearity(cal, "accelerometer" if index == 1 else "magnetometer")
        elif index == 3:
            self._residuals(cal)
        elif index == 4:
            self._verification(cal)

    def _summary(self, cal: Calibration) -> None:
        lines = [
            self.tr("Stand azimuth offset Δα: {0:+.3f}°").format(cal.azimuth_offset_deg),
            self.tr("Fitted dip: {0:.3f}°").format(cal.dip_deg),
        ]
        unc = cal.uncertainty
        if unc is not None:  # None: a solver without a budget (the paper's baseline)
            for key, name in (
                ("zenith", self.tr("zenith")),
                ("azimuth", self.tr("azimuth")),
                ("toolface", self.tr("toolface")),
            ):
                u_rms, _ = unc.spread(key)
                if u_rms is not None:
                    lines.append(
                        self.tr("Expanded uncertainty of the {0} (k = 2, rms over attitudes): {1:.3f}°").format(
                            name, float(u_rms)
                        )
                    )
        ver = cal.verification
        if ver:
            ez = max_abs([v.zenith_error_deg for v in ver])
            ea = max_abs([v.azimuth_error_deg for v in ver])
            no_limb = all(v.reference_azimuth_deg is None for v in ver)
            lines.append(
                self.tr("Verification: max |zenith error| {0}, max |azimuth error| {1} ({2} positions)").format(
                    absent.no_quadrant() if ez is None else f"{ez:.3f}°",
                    (absent.no_limb() if no_limb else absent.undefined_vertical()) if ea is None else f"{ea:.3f}°",
                    len(ver),
                )
            )
        for w in cal.warning_texts(self.ctl.lang):
            lines.append(self.tr("Warning: {0}").format(w))
        self.figures.setText("\n".join(lines))
        sus = self.ctl.suspects
        rows = [(pid, r) for pid in [p.id for p in self.ctl.plan] if pid in sus for r in sus[pid]]
        for g in cal.gate_failures:
            if not g.positions:
                rows.append(
                    (
                        absent.whole_calibration(),
                        f"{messages.gate_name(g.gate, self.ctl.lang)}: {g.text(self.ctl.lang)}",
                    )
                )
        self.reasons.setRowCount(len(rows))
        for r, (pid, text) in enumerate(rows):
            self.reasons.setItem(r, 0, QTableWidgetItem(pid))
            self.reasons.setItem(r, 1, QTableWidgetItem(text))
        self.reasons.resizeColumnToContents(0)  # "whole calibration" on one line
        self.redo_btn.setEnabled(bool(sus))
        self.reasons.setVisible(bool(rows))
        self.redo_btn.setVisible(bool(rows))
        self.no_reasons.setVisible(not rows)
        sl = self._summary_layout
        sl.setStretch(sl.count() - 1, 0 if rows else 1)

    def _nonlinearity(self, cal: Calibration, triad: str) -> None:
        try:
            curves = cal.nonlinearity_curves()
        except Exception:  # noqa: BLE001 - a drawing bug must not take the results page down
            log.exception("nonlinearity curves of the %s cannot be drawn", triad)
            curves = {}
        names = self.half_names()
        for axis, w in self.nl_plots[triad].items():
            w.clear()
            for half, (xs, ys) in (curves.get(triad, {}).get(axis, {}) or {}).items():
                w.plot(
                    np.asarray(xs, float),
                    100.0 * np.asarray(ys, float),
                    pen=pg.mkPen(HALF_COLOURS.get(half, "k"), width=2),
                    name=names.get(half, half),
                )

    def _residuals(self, cal: Calibration) -> None:
        self.res_plot.clear()
        pos = cal.fit.positions
        if not pos:
            return
        vals = np.array([np.nan if p.residual is None else RESIDUAL_SCALE * abs(p.residual) for p in pos])
        colours = [pg.mkBrush(RESIDUAL_COLOURS[bool(p.suspect)]) for p in pos]
        self.res_plot.addItem(
            pg.BarGraphItem(x=np.arange(len(vals)), height=np.nan_to_num(vals), width=0.8, brushes=colours)
        )
        ax = self.res_plot.getAxis("bottom")
        ax.setTicks([[(k, p.id) for k, p in enumerate(pos) if k % 4 == 0]])

    def _verification(self, cal: Calibration) -> None:
        ver = cal.verification
        self.ver_plot.clear()
        self.ver_table.setRowCount(len(ver))
        if not ver:
            return
        # NaN where an error is undefined (no reference zenith, azimuth of a vertical attitude)
        ez = np.array([np.nan if v.zenith_error_deg is None else v.zenith_error_deg for v in ver])
        ea = np.array([np.nan if v.azimuth_error_deg is None else v.azimuth_error_deg for v in ver])
        x = np.arange(len(ver))
        for dx, errors, colour in ((-0.2, ez, VERIFY_COLOURS["zenith"]), (0.2, ea, VERIFY_COLOURS["azimuth"])):
            defined = np.isfinite(errors)  # no bar where the error is undefined (a zero bar would claim 0°)
            self.ver_plot.addItem(pg.BarGraphItem(x=x[defined] + dx, height=errors[defined], width=0.4, brush=colour))
        self.ver_plot.getAxis("bottom").setTicks([[(k, v.id) for k, v in enumerate(ver)]])
        for r, v in enumerate(ver):
            self.ver_table.setItem(r, 0, QTableWidgetItem(v.id))
            self.ver_table.setItem(r, 1, QTableWidgetItem(_error_text(v.zenith_error_deg, absent.no_quadrant())))
            self.ver_table.setItem(r, 2, QTableWidgetItem(_error_text(v.azimuth_error_deg, _why_no_azimuth_error(v))))
        fit_columns(self.ver_table)


def _error_text(error: float | None, why_not: str) -> str:
    return why_not if error is None else f"{error:+.3f}"


def _why_no_azimuth_error(v: VerificationPoint) -> str:
    """No limb reading, or (the usual case) an attitude outside the azimuth band: vertical."""
    return absent.no_limb() if v.reference_azimuth_deg is None else absent.undefined_vertical()
