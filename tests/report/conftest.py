"""Report tests render offscreen: no display is needed (or used) to write certificates."""

from __future__ import annotations

import os

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
