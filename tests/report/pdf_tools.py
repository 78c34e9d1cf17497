"""pdftotext / pdftoppm / pdfinfo wrappers for the report tests (poppler-utils)."""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest


def need(tool: str) -> str:
    path = shutil.which(tool)
    if path is None:
        pytest.skip(f"{tool} (poppler-utils) is not installed")
    return path


def pdf_text(pdf: Path) -> str:
    """The PDF's text with runs of whitespace collapsed, so table cells read as one line."""
    out = subprocess.run(
        [need("pdftotext"), "-enc", "UTF-8", str(pdf), "-"], check=True, capture_output=True
    ).stdout.decode("utf-8")
    return re.sub(r"\s+", " ", out)


def pdf_layout_text(pdf: Path) -> str:
    """The PDF's text as laid out (pdftotext -layout): table cells apart by runs of spaces."""
    return subprocess.run(
        [need("pdftotext"), "-layout", "-enc", "UTF-8", str(pdf), "-"], check=True, capture_output=True
    ).stdout.decode("utf-8")


def page_count(pdf: Path) -> int:
    out = subprocess.run([need("pdfinfo"), str(pdf)], check=True, capture_output=True, text=True).stdout
    return int(re.search(r"^Pages:\s+(\d+)", out, re.M).group(1))


def render_page(pdf: Path, page: int, out_dir: Path, dpi: int = 60) -> Path:
    """One page as PNG (pdftoppm), the way a reviewer looks at the certificate."""
    stem = out_dir / f"{pdf.stem}-p{page}"
    subprocess.run(
        [
            need("pdftoppm"),
            "-r",
            str(dpi),
            "-png",
            "-f",
            str(page),
            "-l",
            str(page),
            "-singlefile",
            str(pdf),
            str(stem),
        ],
        check=True,
        capture_output=True,
    )
    return stem.with_suffix(".png")


def gray_pixels(png: Path) -> np.ndarray:
    """A PNG as a 2-D array of grey levels 0…255 (read with QtGui; no extra image library)."""
    from PySide6.QtGui import QImage

    img = QImage(str(png))
    assert not img.isNull(), f"{png} is not a readable image"
    img = img.convertToFormat(QImage.Format.Format_Grayscale8)
    buf = np.frombuffer(img.constBits(), np.uint8, count=img.sizeInBytes())
    return buf.reshape(img.height(), img.bytesPerLine())[:, : img.width()].copy()
