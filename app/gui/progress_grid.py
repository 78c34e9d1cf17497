"""Progress through the plan at a glance: one cell per position, coloured by its status.

Missing grey, done green, redone blue, suspect (named by the solver) orange; the current
position is outlined. Clicking a captured cell asks to redo it.

The colours are one style sheet on the grid keyed by each cell's `status` and `current`
properties: a refresh re-polishes only the cells whose state changed (restyling every cell on
every refresh cost some ten thousand style-sheet parses per calibration).
"""

from __future__ import annotations

from PySide6.QtCore import Signal
from PySide6.QtWidgets import QGridLayout, QLabel, QPushButton, QWidget

STATUS_COLOURS = {"missing": "#e0e0e0", "done": "#7cc576", "redone": "#6fa8dc", "suspect": "#f6b26b"}
CELL_STYLE = (
    "QPushButton { border:1px solid #999; font-size:8pt; }"
    + "".join(f'QPushButton[status="{st}"] {{ background:{c}; }}' for st, c in STATUS_COLOURS.items())
    + 'QPushButton[current="true"] { border:2px solid #000; }'
)


class ProgressGrid(QWidget):
    positionClicked = Signal(str)

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self._grid = QGridLayout(self)
        self._grid.setSpacing(2)
        self._grid.setContentsMargins(0, 0, 0, 0)
        self.cells: dict[str, QPushButton] = {}
        self._labels: list[QLabel] = []
        self.setStyleSheet(CELL_STYLE)

    def set_plan(self, ids: list[str]) -> None:
        if list(self.cells) == ids:
            return
        for w in list(self.cells.values()) + self._labels:
            self._grid.removeWidget(w)
            w.deleteLater()
        self.cells.clear()
        self._labels = []
        rows = {"A0": 0, "A1": 1, "A2": 2, "M": 3, "V": 6}
        names = {
            0: self.tr("A plane 0"),
            1: self.tr("A plane 1"),
            2: self.tr("A plane 2"),
            3: self.tr("Magnetometers"),
            6: self.tr("Verification"),
        }
        for r, text in names.items():
            if r == 6 and not any(i.startswith("V-") for i in ids):
                continue
            lab = QLabel(text)
            self._grid.addWidget(lab, r, 0)
            self._labels.append(lab)
        for pid in ids:
            head, _, num = pid.partition("-")
            k = int(num)
            row = rows["M" if head == "M" else "V" if head == "V" else head]
            col = k % 8 if head in ("M",) else k % 8
            row += k // 8 if head in ("M", "V") else 0
            b = QPushButton(pid)
            b.setFixedSize(46, 22)
            b.clicked.connect(lambda _=False, p=pid: self.positionClicked.emit(p))
            self._grid.addWidget(b, row, 1 + col)
            self.cells[pid] = b

    def set_status(self, statuses: dict[str, str], current: str | None) -> None:
        for pid, b in self.cells.items():
            st, now = statuses.get(pid, "missing"), pid == current
            if b.property("status") == st and b.property("current") == now:
                continue
            b.setProperty("status", st)
            b.setProperty("current", now)
            b.style().unpolish(b)  # the grid's style sheet reads the properties anew
            b.style().polish(b)
