"""pdftotext for the registry tests: the text of each page of a certificate."""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import pytest


def pages(pdf: Path) -> list[str]:
    tool = shutil.which("pdftotext")
    if tool is None:
        pytest.skip("pdftotext (poppler-utils) is not installed")
    out = subprocess.run([tool, "-enc", "UTF-8", str(pdf), "-"], check=True, capture_output=True).stdout.decode()
    return [re.sub(r"\s+", " ", p) for p in out.split("\f") if p.strip()]
