"""Live plots of the six channels and of |g| and |b|, repainted on a timer from the ring buffer.

The page's timer calls `refresh(rows)`; nothing here runs per frame, so a 50 frames/s
stream costs one repaint every 80 ms whatever the rate.
"""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg
from PySide6.QtWidgets import QHBoxLayout, QWidget

CHANNEL_COLOURS = ("#d62728", "#2ca02c", "#1f77b4", "#ff7f0e", "#9467bd", "#17becf")
# seconds of history shown (the ring buffer may hold more)
SPAN_S = 10.0
PLOT_MIN_HEIGHT_PX = 110


class LivePlots(QWidget):
    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        # side by side: the capture page must fit a 720-line screen
        lay = QHBoxLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        self.channels = pg.PlotWidget(background="w")
        self.channels.setTitle(self.tr("Raw channels (counts)"), color="k", size="9pt")
        self.channels.addLegend(offset=(5, 2), colCount=6)  # one row along the top edge
        self.curves = [self.channels.plot(pen=pg.mkPen(c, width=1), name=n)
                       for c, n in zip(CHANNEL_COLOURS, ("ax", "ay", "az", "fx", "fy", "fz"), strict=True)]
        self.magnitudes = pg.PlotWidget(background="w")
        self.magnitudes.setTitle(self.tr("|g| and |b| (counts)"), color="k", size="9pt")
        self.magnitudes.addLegend(offset=(5, 2), colCount=2)
        self.g_curve = self.magnitudes.plot(pen=pg.mkPen("#444444", width=1), name="|g|")
        self.b_curve = self.magnitudes.plot(pen=pg.mkPen("#9467bd", width=1), name="|b|")
        for w in (self.channels, self.magnitudes):
            w.setLabel("bottom", self.tr("time, s"))
            w.showGrid(x=True, y=True, alpha=0.3)
            w.setMinimumHeight(PLOT_MIN_HEIGHT_PX)
            # a fixed time axis and thinned curves: one cheap repaint per refresh
            w.setXRange(-SPAN_S, 0.0, padding=0)
            w.enableAutoRange(x=False, y=True)
            w.setMouseEnabled(x=False, y=False)
            w.setDownsampling(auto=True, mode="peak")
            w.setClipToView(True)
            lay.addWidget(w)
        self.repaints = 0

    def refresh(self, rows: np.ndarray) -> None:
        """rows: (n, 9) t, ax … fz, |a|, |f| (oldest first)."""
        if len(rows) < 2:
            return
        rows = rows[rows[:, 0] >= rows[-1, 0] - SPAN_S]
        t = rows[:, 0] - rows[-1, 0]
        for k, curve in enumerate(self.curves):
            curve.setData(t, rows[:, 1 + k])
        self.g_curve.setData(t, rows[:, 7])
        self.b_curve.setData(t, rows[:, 8])
        self.repaints += 1
