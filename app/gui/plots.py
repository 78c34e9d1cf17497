"""Live plots of the six channels and of |g| and |b|, repainted on a timer from the ring buffer.

The page's timer calls `refresh(rows)`; nothing here runs per frame, so a 50 frames/s
stream costs one repaint every 80 ms whatever the rate.
"""

from __future__ import annotations

import html
from collections.abc import Iterable

import numpy as np
import pyqtgraph as pg
from PySide6.QtWidgets import QHBoxLayout, QWidget

CHANNEL_COLOURS = ("#d62728", "#2ca02c", "#1f77b4", "#ff7f0e", "#9467bd", "#17becf")
# seconds of history shown (the ring buffer may hold more)
SPAN_S = 10.0
PLOT_MIN_HEIGHT_PX = 110
G_COLOUR, B_COLOUR = "#444444", "#9467bd"


def titled(title: str, names: Iterable[tuple[str, str]]) -> str:
    """A plot title and, below it, its curves' names, each in its curve's colour (rich text)."""
    keys = " ".join(f"<b><span style='color:{colour}'>{html.escape(name)}</span></b>" for name, colour in names)
    return f"{html.escape(title)}<br>{keys}"


class LivePlots(QWidget):
    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        # side by side: the capture page must fit a 720-line screen
        lay = QHBoxLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        # the legend is in the title, in the curves' colours: above the plot, it never covers a
        # curve and is never cut off by a narrow plot (a legend inside one did both)
        self.channels = pg.PlotWidget(background="w")
        names = ("ax", "ay", "az", "fx", "fy", "fz")
        self.channels.setTitle(
            titled(self.tr("Raw channels (counts)"), zip(names, CHANNEL_COLOURS, strict=True)), color="k", size="9pt"
        )
        self.curves = [
            self.channels.plot(pen=pg.mkPen(c, width=1), name=n) for c, n in zip(CHANNEL_COLOURS, names, strict=True)
        ]
        self.magnitudes = pg.PlotWidget(background="w")
        self.magnitudes.setTitle(
            titled(self.tr("|g| and |b| (counts)"), (("|g|", G_COLOUR), ("|b|", B_COLOUR))), color="k", size="9pt"
        )
        self.g_curve = self.magnitudes.plot(pen=pg.mkPen(G_COLOUR, width=1), name="|g|")
        self.b_curve = self.magnitudes.plot(pen=pg.mkPen(B_COLOUR, width=1), name="|b|")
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
