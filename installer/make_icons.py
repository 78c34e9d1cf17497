"""Render the application icon (resources/icons/inclical.svg) to the PNG sizes a desktop
uses and to a Windows .ico, into a build folder — the pictures are built, never committed.

Usage: python installer/make_icons.py OUTDIR
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

SIZES = (16, 24, 32, 48, 64, 128, 256)


def main(argv: list[str]) -> int:
    if len(argv) != 1:
        print(__doc__, file=sys.stderr)
        return 2
    out = Path(argv[0])
    out.mkdir(parents=True, exist_ok=True)
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    from PySide6.QtCore import Qt
    from PySide6.QtGui import QGuiApplication, QImage, QPainter
    from PySide6.QtSvg import QSvgRenderer

    _app = QGuiApplication([])
    svg = Path(__file__).resolve().parent.parent / "resources" / "icons" / "inclical.svg"
    renderer = QSvgRenderer(str(svg))
    if not renderer.isValid():
        print(f"make_icons: {svg}: not a valid SVG", file=sys.stderr)
        return 1
    for size in SIZES:
        img = QImage(size, size, QImage.Format.Format_ARGB32)
        img.fill(Qt.GlobalColor.transparent)
        painter = QPainter(img)
        painter.setRenderHint(QPainter.RenderHint.Antialiasing)
        renderer.render(painter)
        painter.end()
        if not img.save(str(out / f"inclical-{size}.png")):
            print(f"make_icons: cannot write {out / f'inclical-{size}.png'}", file=sys.stderr)
            return 1
        if size == 256 and not img.save(str(out / "inclical.ico")):
            print(f"make_icons: cannot write {out / 'inclical.ico'} (Qt's ico image plugin missing?)",
                  file=sys.stderr)
            return 1
    print(f"icons: {', '.join(str(s) for s in SIZES)} px and inclical.ico in {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
