"""The certificate's figures: nonlinearity curves per triad (the paper's Fig. 2 and 3) and
residuals per position.

They take the triads' nonlinearity curves (`TriadModel.nonlinearity_curves`, what
calibration.json records as `curves`) and the typed fit positions, so they draw exactly
what the solver found.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

from PySide6.QtCore import QPointF, QRectF, Qt
from PySide6.QtGui import QColor, QImage

from app.core.results import FitPosition

from .plot import INK, Axes, canvas, font, legend, nice_ticks, padded_range, pen, rotated_text

#: per axis ("x", "y", "z"), per half ("positive", "negative"): (projections, corrections)
Curves = Mapping[str, Mapping[str, Sequence[Sequence[float]]]]

WIDTH_PT = 510.0  # the A4 text width at 15 mm margins, less a little air
NL_HEIGHT_PT = 140.0
RES_HEIGHT_PT = 190.0
POS_COLOR = "#1f5fa8"
NEG_COLOR = "#d0661b"
ACC_COLOR = "#5b86b8"
MAG_COLOR = "#4f9a6a"
SUSPECT_COLOR = "#c62828"


def _curve(half: Sequence[Sequence[float]] | None) -> tuple[list[float], list[float]]:
    """(xs, ys) as two equal-length float lists (ys in % of the unit field), finite points only."""
    if half is None:
        return [], []
    xs, ys = half
    pts = [(float(x), 100.0 * float(y)) for x, y in zip(xs, ys, strict=True) if math.isfinite(x) and math.isfinite(y)]
    return [x for x, _ in pts], [y for _, y in pts]


def nonlinearity_figure(triad_curves: Curves | None, s: dict[str, str], triad: str = "") -> QImage:
    """Three panels (x, y, z) sharing one correction scale so the axes compare at a glance;
    each panel titled with its triad and axis, so a figure read alone says what it shows."""
    img, p = canvas(WIDTH_PT, NL_HEIGHT_PT)
    curves = {
        ax: {h: _curve(triad_curves[ax][h] if triad_curves is not None else None) for h in ("positive", "negative")}
        for ax in "xyz"
    }
    all_y = [y for ax in curves.values() for _, ys in ax.values() for y in ys]
    yr = padded_range(all_y, symmetric=True, floor=0.01)
    yticks = nice_ticks(*yr, target=4)
    left, gap, top, bottom = 44.0, 20.0, 14.0, 34.0
    w = (WIDTH_PT - left - 2 * gap - 4) / 3
    xticks = [-1.0, -0.5, 0.0, 0.5, 1.0]
    for i, ax in enumerate("xyz"):
        r = QRectF(left + i * (w + gap), top, w, NL_HEIGHT_PT - top - bottom)
        a = Axes(p, r, (-1.05, 1.05), yr)
        a.grid_and_frame(xticks, yticks, size=6.0, ylabels=i == 0)  # shared scale: label it once
        p.setFont(font(7.5, bold=True))
        p.setPen(INK)
        p.drawText(
            QRectF(r.left(), 1, r.width(), 12), int(Qt.AlignmentFlag.AlignCenter), f"{triad}: {ax}" if triad else ax
        )
        pos, neg = curves[ax]["positive"], curves[ax]["negative"]
        if not pos[0] and not neg[0]:
            p.setFont(font(7))
            p.drawText(r, int(Qt.AlignmentFlag.AlignCenter), s["no_curve"])
        a.polyline(*pos, POS_COLOR, 1.3)
        a.polyline(*neg, NEG_COLOR, 1.3, Qt.PenStyle.DashLine)
        p.setFont(font(6.0))
        p.drawText(QRectF(r.left(), r.bottom() + 10, r.width(), 9), int(Qt.AlignmentFlag.AlignCenter), s["x_proj"])
    rotated_text(p, QPointF(9, top + (NL_HEIGHT_PT - top - bottom) / 2), s["y_corr"], 6.5)
    legend(
        p,
        left,
        NL_HEIGHT_PT - 6,
        [(s["half_pos"], pen(POS_COLOR, 1.3)), (s["half_neg"], pen(NEG_COLOR, 1.3, Qt.PenStyle.DashLine))],
    )
    p.end()
    return img


def residuals_figure(rows: Sequence[FitPosition], s: dict[str, str]) -> QImage:
    """Per position in plan order: bars of the combined residual (×10⁻³ of the unit field)
    above, dots of the azimuth residual below; a misplaced position is the odd one out."""
    img, p = canvas(WIDTH_PT, RES_HEIGHT_PT)
    n = max(len(rows), 1)
    res = [abs(q.residual or 0.0) * 1e3 for q in rows]  # None: not computed there, no bar
    az = [q.azimuth_residual_deg for q in rows]
    left, right, top, bottom, gap = 44.0, 6.0, 16.0, 30.0, 6.0
    plot_h = RES_HEIGHT_PT - top - bottom - gap
    r_bar = QRectF(left, top, WIDTH_PT - left - right, plot_h * 0.58)
    r_az = QRectF(left, r_bar.bottom() + gap, r_bar.width(), plot_h * 0.42)
    bw = r_bar.width() / n
    colors = [SUSPECT_COLOR if q.suspect else (MAG_COLOR if q.stage == "magnetometer" else ACC_COLOR) for q in rows]

    yr = (0.0, padded_range(res or [1.0], floor=1e-3)[1])
    bars = Axes(p, r_bar, (0.0, float(n)), yr)
    bars.grid_and_frame(None, nice_ticks(*yr, target=4))
    for i, (v, color) in enumerate(zip(res, colors, strict=True)):
        y = bars.Y(v)
        p.fillRect(QRectF(r_bar.left() + (i + 0.18) * bw, y, 0.64 * bw, r_bar.bottom() - y), QColor(color))
    rotated_text(p, QPointF(9, r_bar.center().y()), s["res_axis"], 6.0)

    finite = [abs(v) for v in az if v is not None]
    m = max(max(finite, default=0.0), 1e-3) * 1.15
    dots = Axes(p, r_az, (0.0, float(n)), (-m, m))
    dots.grid_and_frame(None, nice_ticks(-m, m, target=4))
    for i, (a, color) in enumerate(zip(az, colors, strict=True)):
        if a is None:  # near vertical: no azimuth, nothing to plot
            continue
        x = r_az.left() + (i + 0.5) * bw
        p.setPen(pen(color, 0.7))
        p.drawLine(QPointF(x, dots.Y(0)), QPointF(x, dots.Y(a)))
        p.setPen(Qt.PenStyle.NoPen)
        p.setBrush(QColor(color))
        p.drawEllipse(QPointF(x, dots.Y(a)), 1.8, 1.8)
    rotated_text(p, QPointF(9, r_az.center().y()), s["az_axis"], 6.0)

    p.setFont(font(4.8))
    p.setPen(INK)
    for i, q in enumerate(rows):  # position ids under the plots, rotated to fit 48+ of them
        p.save()
        p.translate(r_az.left() + (i + 0.5) * bw + 1.7, r_az.bottom() + 2)
        p.rotate(-90)
        p.drawText(QRectF(-26, -4, 26, 8), int(Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter), q.id)
        p.restore()
    legend(
        p,
        left,
        7,
        [
            (s["stage_acc"], QColor(ACC_COLOR)),
            (s["stage_mag"], QColor(MAG_COLOR)),
            (s["suspect_short"], QColor(SUSPECT_COLOR)),
        ],
    )
    p.end()
    return img
