"""A drawing of the probe on the stand: the asked attitude beside the live one.

Three views, each with the asked attitude dashed grey and the live one in colour: the
zenith plane (side view, down is down), the azimuth limb (top view, north up) and the
toolface dial (looking downhole, high side up).
"""

from __future__ import annotations

import math

from PySide6.QtCore import QPointF, QRectF, Qt
from PySide6.QtGui import QColor, QFont, QPainter, QPen
from PySide6.QtWidgets import QSizePolicy, QWidget

ASKED = QColor(120, 120, 120)
LIVE = QColor(20, 110, 200)


class ProbeView(QWidget):
    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.asked: tuple[float, float, float] | None = None
        self.live: tuple[float, float, float] | None = None
        self.setMinimumSize(420, 160)
        self.setSizePolicy(QSizePolicy.Policy.Expanding, QSizePolicy.Policy.Preferred)

    def set_attitudes(self, asked: tuple[float, float, float] | None, live: tuple[float, float, float] | None) -> None:
        if asked != self.asked or live != self.live:
            self.asked, self.live = asked, live
            self.update()

    def titles(self) -> tuple[str, str, str]:
        return self.tr("Zenith (side view)"), self.tr("Azimuth (top view)"), self.tr("Toolface (looking downhole)")

    def title_font(self) -> QFont:
        """The views' titles and the dials' labels: a point smaller than the page's text."""
        f = QFont(self.font())
        f.setPointSize(max(7, f.pointSize() - 1))
        return f

    def paintEvent(self, _event: object) -> None:  # noqa: N802 - Qt override
        p = QPainter(self)
        p.setRenderHint(QPainter.RenderHint.Antialiasing)
        p.fillRect(self.rect(), QColor(250, 250, 250))
        w = self.width() / 3.0
        p.setFont(self.title_font())  # once: the three titles alike (it shrank with each view)
        for k, title in enumerate(self.titles()):
            box = QRectF(k * w + 6, 22, w - 12, self.height() - 28)
            p.setPen(QPen(QColor(60, 60, 60)))
            p.drawText(QRectF(k * w, 2, w, 18), Qt.AlignmentFlag.AlignCenter, title)
            side = min(box.width(), box.height())
            sq = QRectF(box.center().x() - side / 2, box.center().y() - side / 2, side, side)
            (self._zenith, self._azimuth, self._toolface)[k](p, sq)
        p.end()

    @staticmethod
    def _pen(color: QColor, dashed: bool, width: float = 3.0) -> QPen:
        pen = QPen(color, width)
        if dashed:
            pen.setStyle(Qt.PenStyle.DashLine)
        return pen

    def _each(self) -> list[tuple[tuple[float, float, float], QColor, bool]]:
        out = []
        if self.asked is not None:
            out.append((self.asked, ASKED, True))
        if self.live is not None and all(math.isfinite(v) for v in self.live[:1]):
            out.append((self.live, LIVE, False))
        return out

    def _zenith(self, p: QPainter, r: QRectF) -> None:
        c = QPointF(r.center().x(), r.top() + r.height() * 0.5)
        rad = r.width() * 0.45
        p.setPen(QPen(QColor(200, 200, 200), 1))
        p.drawLine(QPointF(c.x(), r.top()), QPointF(c.x(), r.bottom()))  # plumb line
        p.drawLine(QPointF(r.left(), c.y()), QPointF(r.right(), c.y()))  # horizontal
        for att, col, dashed in self._each():
            z = math.radians(att[0])
            end = QPointF(c.x() + rad * math.sin(z), c.y() + rad * math.cos(z))  # down is +y on screen
            p.setPen(self._pen(col, dashed, 6.0 if not dashed else 3.0))
            p.drawLine(c, end)
            p.setBrush(col)
            p.drawEllipse(end, 4, 4)
            p.setBrush(Qt.BrushStyle.NoBrush)

    def _dial(self, p: QPainter, r: QRectF, label: str) -> tuple[QPointF, float]:
        c = QPointF(r.center().x(), r.center().y() + 7)  # room above the ring for its label
        rad = r.width() * 0.40
        p.setPen(QPen(QColor(180, 180, 180), 1.5))
        p.drawEllipse(c, rad, rad)
        for deg in range(0, 360, 45):
            a = math.radians(deg)
            p.drawLine(
                QPointF(c.x() + 0.9 * rad * math.sin(a), c.y() - 0.9 * rad * math.cos(a)),
                QPointF(c.x() + rad * math.sin(a), c.y() - rad * math.cos(a)),
            )
        p.setPen(QPen(QColor(90, 90, 90)))
        p.drawText(self.dial_label_rect(c, rad), Qt.AlignmentFlag.AlignCenter, label)
        return c, rad

    @staticmethod
    def dial_label_rect(c: QPointF, rad: float) -> QRectF:
        """Where a dial's "N" / "high side" goes: above its ring, clear of the ring and of a
        needle at 0° (drawn across the ring's top it was struck through and hidden by the needle)."""
        return QRectF(c.x() - 60, c.y() - rad - 16, 120, 14)

    def _azimuth(self, p: QPainter, r: QRectF) -> None:
        c, rad = self._dial(p, r, self.tr("N"))
        for att, col, dashed in self._each():
            if not math.isfinite(att[1]) or not 3.0 < att[0] < 177.0:
                continue  # azimuth undefined near vertical
            a = math.radians(att[1])
            p.setPen(self._pen(col, dashed))
            p.drawLine(c, QPointF(c.x() + 0.85 * rad * math.sin(a), c.y() - 0.85 * rad * math.cos(a)))

    def _toolface(self, p: QPainter, r: QRectF) -> None:
        c, rad = self._dial(p, r, self.tr("high side"))
        for att, col, dashed in self._each():
            if not math.isfinite(att[2]) or not 3.0 < att[0] < 177.0:
                continue
            a = math.radians(att[2])
            tip = QPointF(c.x() + 0.85 * rad * math.sin(a), c.y() - 0.85 * rad * math.cos(a))
            p.setPen(self._pen(col, dashed))
            p.drawLine(c, tip)
            p.setBrush(col)
            p.drawEllipse(tip, 4, 4)
            p.setBrush(Qt.BrushStyle.NoBrush)
