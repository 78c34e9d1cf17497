"""The capture page restyles a widget only when the state its colour shows changes.

Setting a style sheet makes Qt parse it and re-polish the widget and its children; the page
used to set one on every progress cell and on the stability line at every refresh (some
11,000 calls a calibration, ~190 per captured position).
"""

from __future__ import annotations

import pytest
from PySide6.QtGui import QColor
from PySide6.QtWidgets import QWidget

from app.gui.progress_grid import STATUS_COLOURS


@pytest.fixture
def style_sheets_set(monkeypatch) -> list[str]:
    """Every QWidget.setStyleSheet call made from Python, by widget class."""
    calls: list[str] = []
    original = QWidget.setStyleSheet

    def counting(self, sheet: str) -> None:
        calls.append(type(self).__name__)
        original(self, sheet)

    monkeypatch.setattr(QWidget, "setStyleSheet", counting)
    return calls


def _fill(widget: QWidget) -> str:
    """The colour a cell is painted in, left of its text and inside its border."""
    img = widget.grab().toImage()
    return QColor(img.pixel(4, img.height() // 2)).name()


@pytest.mark.gui
def test_a_capture_run_sets_a_few_style_sheets_per_position_not_hundreds(gui, style_sheets_set):
    gui.start_session()
    before = len(style_sheets_set)
    positions = 8
    gui.capture_next(positions)
    during = style_sheets_set[before:]
    # the stability line turns amber (moving) and green (still) once per position
    assert len(during) <= 3 * positions, (len(during), sorted(set(during)))
    cp = gui.win.capture_page
    # the probe rests: a second of readout refreshes changes nothing, so restyles nothing
    resting = len(style_sheets_set)
    for _ in range(10):
        cp.refresh_live()
        cp.refresh_position()
    assert len(style_sheets_set) == resting
    # and the colours still say what the plan says
    cells = cp.grid.cells
    assert _fill(cells["A0-0"]) == STATUS_COLOURS["done"]
    assert _fill(cells["M-0"]) == STATUS_COLOURS["missing"]
    assert cp.stability.styleSheet() == "color:#107010;"  # still: green
    gui.ctl.redo("A0-1")
    assert cells["A0-1"].property("current") is True
    assert _fill(cells["A0-1"]) == STATUS_COLOURS["done"]


@pytest.mark.gui
def test_a_redone_and_a_suspect_cell_take_their_colours(gui):
    gui.start_session()
    grid = gui.win.capture_page.grid
    ids = list(grid.cells)
    grid.set_status({ids[0]: "redone", ids[1]: "suspect", ids[2]: "done"}, ids[3])
    assert [_fill(grid.cells[i]) for i in ids[:4]] == [
        STATUS_COLOURS["redone"],
        STATUS_COLOURS["suspect"],
        STATUS_COLOURS["done"],
        STATUS_COLOURS["missing"],
    ]
