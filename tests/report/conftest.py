"""Report tests render offscreen: no display is needed (or used) to write certificates."""

from __future__ import annotations

import copy
import os

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

import pytest  # noqa: E402
from calibration_fixture import calibration  # noqa: E402


@pytest.fixture
def cal() -> dict:
    """A fresh, accepted calibration dict (tests may mutate it)."""
    return copy.deepcopy(calibration())
