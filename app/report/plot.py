"""A minimal offscreen plotting kit over QPainter: enough for the certificate's figures.

The report may not use widgets (pyqtgraph needs them), so the figures are drawn by hand.
All geometry is in points (1/72 in); the image is rendered at `SCALE` pixels per point so
the figures stay sharp when the PDF is printed.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from PySide6.QtCore import QPointF, QRectF, Qt
from PySide6.QtGui import QColor, QFont, QImage, QPainter, QPainterPath, QPen

SCALE = 4.0  # pixels per point: about 290 dpi on paper
FONT = "DejaVu Sans"  # installed with the app; covers Cyrillic and the symbols used
INK = QColor("#202020")
GRID = QColor("#d8d8d8")


def canvas(width_pt: float, height_pt: float) -> tuple[QImage, QPainter]:
    """A white image and a painter whose unit is one point; the caller must end() it."""
    img = QImage(int(width_pt * SCALE), int(height_pt * SCALE), QImage.Format.Format_RGB32)
    dpm = round(72 / 0.0254)  # 72 dpi: a font's point size is then one unit of the canvas
    img.setDotsPerMeterX(dpm)
    img.setDotsPerMeterY(dpm)
    img.fill(QColor("white"))
    p = QPainter(img)
    p.setRenderHint(QPainter.RenderHint.Antialiasing)
    p.setRenderHint(QPainter.RenderHint.TextAntialiasing)
    p.scale(SCALE, SCALE)
    return img, p


def font(size_pt: float, bold: bool = False) -> QFont:
    f = QFont(FONT)
    f.setPointSizeF(size_pt)
    f.setBold(bold)
    return f


def pen(color: QColor | str, width: float = 0.8, style: Qt.PenStyle = Qt.PenStyle.SolidLine) -> QPen:
    pn = QPen(QColor(color), width)
    pn.setStyle(style)
    pn.setCapStyle(Qt.PenCapStyle.FlatCap)
    return pn


def nice_ticks(lo: float, hi: float, target: int = 5) -> list[float]:
    """Round tick values (1, 2, 5 × 10^k steps) covering [lo, hi]."""
    if not (math.isfinite(lo) and math.isfinite(hi)) or hi <= lo:
        return [lo]
    raw = (hi - lo) / max(target, 1)
    mag = 10 ** math.floor(math.log10(raw))
    step = next(m * mag for m in (1, 2, 2.5, 5, 10) if m * mag >= raw)
    first = math.ceil(lo / step - 1e-9)
    last = math.floor(hi / step + 1e-9)
    return [k * step if k else 0.0 for k in range(first, last + 1)]


def tick_text(v: float, ticks: Sequence[float]) -> str:
    """A tick label with just enough decimals to tell the ticks apart."""
    step = abs(ticks[1] - ticks[0]) if len(ticks) > 1 else 1.0
    decimals = max(0, -math.floor(math.log10(step) + 1e-9)) if step > 0 else 0
    if step > 0 and abs(step * 10**decimals - round(step * 10**decimals)) > 1e-6:
        decimals += 1
    return f"{v:.{decimals}f}".replace("-", "−")


def padded_range(values: Sequence[float], symmetric: bool = False, floor: float = 1e-9) -> tuple[float, float]:
    """A data range with 10 % headroom; symmetric about zero when asked."""
    finite = [v for v in values if math.isfinite(v)]
    if not finite:
        return (-1.0, 1.0)
    lo, hi = min(finite + [0.0]), max(finite + [0.0])
    if symmetric:
        m = max(abs(lo), abs(hi), floor)
        return (-1.1 * m, 1.1 * m)
    span = max(hi - lo, floor)
    return (lo - 0.05 * span if lo < 0 else lo, hi + 0.1 * span)


class Axes:
    """A plot area mapping data (x, y) into a rectangle in points."""

    def __init__(self, p: QPainter, rect: QRectF, xr: tuple[float, float], yr: tuple[float, float]) -> None:
        self.p, self.r, self.xr, self.yr = p, rect, xr, yr

    def X(self, x: float) -> float:
        return self.r.left() + (x - self.xr[0]) / (self.xr[1] - self.xr[0]) * self.r.width()

    def Y(self, y: float, yr: tuple[float, float] | None = None) -> float:
        lo, hi = yr or self.yr
        return self.r.bottom() - (y - lo) / (hi - lo) * self.r.height()

    def grid_and_frame(
        self, xticks: Sequence[float] | None, yticks: Sequence[float], size: float = 6.5, ylabels: bool = True
    ) -> None:
        """Grid lines, tick labels and the frame; no x grid when xticks is None."""
        p, r = self.p, self.r
        p.setFont(font(size))
        for y in yticks:
            yy = self.Y(y)
            p.setPen(pen(INK if y == 0 else GRID, 0.6 if y == 0 else 0.4))
            p.drawLine(QPointF(r.left(), yy), QPointF(r.right(), yy))
            p.setPen(INK)
            if ylabels:
                p.drawText(
                    QRectF(r.left() - 40, yy - 5, 37, 10),
                    int(Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter),
                    tick_text(y, yticks),
                )
        for x in xticks or ():
            xx = self.X(x)
            p.setPen(pen(INK if x == 0 else GRID, 0.6 if x == 0 else 0.4))
            p.drawLine(QPointF(xx, r.top()), QPointF(xx, r.bottom()))
            p.setPen(INK)
            p.drawText(
                QRectF(xx - 20, r.bottom() + 2, 40, 9), int(Qt.AlignmentFlag.AlignHCenter), tick_text(x, xticks or ())
            )
        p.setPen(pen(INK, 0.7))
        p.setBrush(Qt.BrushStyle.NoBrush)
        p.drawRect(r)

    def polyline(
        self,
        xs: Sequence[float],
        ys: Sequence[float],
        color: str,
        width: float = 1.2,
        style: Qt.PenStyle = Qt.PenStyle.SolidLine,
    ) -> None:
        """A curve through the finite points, clipped to the plot area."""
        path = QPainterPath()
        started = False
        for x, y in zip(xs, ys, strict=True):
            if not (math.isfinite(x) and math.isfinite(y)):
                started = False
                continue
            pt = QPointF(self.X(x), self.Y(y))
            if started:
                path.lineTo(pt)
            else:
                path.moveTo(pt)
                started = True
        self.p.save()
        self.p.setClipRect(self.r)
        self.p.setPen(pen(color, width, style))
        self.p.setBrush(Qt.BrushStyle.NoBrush)
        self.p.drawPath(path)
        self.p.restore()


def rotated_text(p: QPainter, center: QPointF, text: str, size: float = 6.5, angle: float = -90.0) -> None:
    """Text centred on a point and rotated (for vertical axis titles)."""
    p.save()
    p.translate(center)
    p.rotate(angle)
    p.setFont(font(size))
    p.setPen(INK)
    p.drawText(QRectF(-80, -6, 160, 12), int(Qt.AlignmentFlag.AlignCenter), text)
    p.restore()


def legend(p: QPainter, x: float, y: float, items: Sequence[tuple[str, QPen | QColor]], size: float = 6.5) -> None:
    """A one-row legend starting at (x, y): a line sample for pens, a swatch for colours."""
    p.setFont(font(size))
    fm_w = p.fontMetrics()
    for label, style in items:
        if isinstance(style, QPen):
            p.setPen(style)
            p.drawLine(QPointF(x, y), QPointF(x + 16, y))
        else:
            p.setPen(Qt.PenStyle.NoPen)
            p.setBrush(style)
            p.drawRect(QRectF(x + 4, y - 3, 8, 6))
            p.setBrush(Qt.BrushStyle.NoBrush)
        p.setPen(INK)
        p.drawText(QPointF(x + 19, y + 2.3), label)
        x += 19 + fm_w.horizontalAdvance(label) + 14
