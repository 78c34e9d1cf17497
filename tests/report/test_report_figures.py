"""The figures draw the data they are given: curves where the curves are, red where suspect."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from calibration_fixture import solved
from PySide6.QtGui import QImage

from app.report import figures
from app.report.plot import SCALE, nice_ticks
from app.report.qtapp import ensure_gui_app
from app.report.strings import EN


@pytest.fixture(scope="module", autouse=True)
def _app() -> None:
    ensure_gui_app()


def _rgb(img: QImage) -> np.ndarray:
    img = img.convertToFormat(QImage.Format.Format_RGB888)
    buf = np.frombuffer(img.constBits(), np.uint8, count=img.sizeInBytes())
    rows = buf.reshape(img.height(), img.bytesPerLine())[:, : img.width() * 3]
    return rows.reshape(img.height(), img.width(), 3).copy()  # copy: the buffer dies with img


def _mask(rgb: np.ndarray, hex_color: str, tol: int = 40) -> np.ndarray:
    c = np.array([int(hex_color[i : i + 2], 16) for i in (1, 3, 5)])
    return np.abs(rgb.astype(int) - c).sum(-1) < tol


def _panel_x(rgb: np.ndarray) -> np.ndarray:
    """The left third of a nonlinearity figure (axis x), above the legend row."""
    h, w, _ = rgb.shape
    return rgb[: int(h * 0.8), : w // 3]


def test_nonlinearity_curve_follows_its_data() -> None:
    still = {"positive": [[0.0, 0.5, 1.0], [0.0, 0.0, 0.0]], "negative": [[-1.0, 0.0], [0.0, 0.0]]}
    ramp = {
        "x": {"positive": [[0.0, 0.5, 1.0], [0.0, 0.002, 0.004]], "negative": [[-1.0, 0.0], [0.0, 0.0]]},
        "y": still,
        "z": still,
    }
    flat = {"x": still, "y": still, "z": still}
    rows_ramp = np.nonzero(_mask(_panel_x(_rgb(figures.nonlinearity_figure(ramp, EN))), figures.POS_COLOR).any(1))[0]
    rows_flat = np.nonzero(_mask(_panel_x(_rgb(figures.nonlinearity_figure(flat, EN))), figures.POS_COLOR).any(1))[0]
    plot_h = (figures.NL_HEIGHT_PT - 48) * SCALE  # 48 pt: the panel's top and bottom margins
    assert rows_ramp.size and rows_flat.size
    assert np.ptp(rows_flat) < 0.05 * plot_h  # a flat line stays on one row band
    assert np.ptp(rows_ramp) > 0.3 * plot_h  # a ramp to the scale's top spans the panel


def test_nonlinearity_figure_without_curves_draws_no_curve() -> None:
    rgb = _rgb(figures.nonlinearity_figure(None, EN))
    assert not _mask(rgb[: int(rgb.shape[0] * 0.8)], figures.POS_COLOR).any()  # only the legend has the colour
    assert (rgb < 128).any()  # frames and labels are there


def test_fixture_curves_use_both_half_spaces() -> None:
    rgb = _rgb(figures.nonlinearity_figure(solved().accel.nonlinearity_curves(), EN))
    top = rgb[: int(rgb.shape[0] * 0.8)]
    assert _mask(top, figures.POS_COLOR).sum() > 200 and _mask(top, figures.NEG_COLOR).sum() > 200


def test_residuals_mark_suspect_positions_in_red() -> None:
    positions = solved().fit.positions
    assert not any(p.suspect for p in positions)  # the demo's fit names none: mark one
    marked = _rgb(figures.residuals_figure([dataclasses.replace(p, suspect=p.id == "A1-3") for p in positions], EN))
    clean = _rgb(figures.residuals_figure(positions, EN))
    legend_rows = int(14 * SCALE)  # the legend swatch is red in both
    assert _mask(marked[legend_rows:], figures.SUSPECT_COLOR).sum() > 100
    assert _mask(clean[legend_rows:], figures.SUSPECT_COLOR).sum() == 0


def test_residuals_figure_leaves_out_what_was_not_computed() -> None:
    """Near vertical a position has no azimuth residual: it gets no dot, and the figure is drawn."""
    positions = solved().fit.positions
    assert any(p.azimuth_residual_deg is None for p in positions)
    img = figures.residuals_figure(positions, EN)
    assert not img.isNull() and (_rgb(img) < 128).any()


@pytest.mark.parametrize("lo,hi", [(-0.55, 0.55), (0.0, 2.31), (-3e-4, 3e-4), (-1.05, 1.05)])
def test_nice_ticks_are_round_and_cover_the_range(lo: float, hi: float) -> None:
    ticks = nice_ticks(lo, hi, target=4)
    assert 2 <= len(ticks) <= 9
    assert ticks[0] >= lo - 1e-12 and ticks[-1] <= hi + 1e-12
    steps = np.diff(ticks)
    assert np.allclose(steps, steps[0])
    mantissa = steps[0] / 10 ** np.floor(np.log10(steps[0]))
    assert any(np.isclose(mantissa, m) for m in (1, 2, 2.5, 5))
