"""The workflow layer is QtCore only: importing all of it never loads QtWidgets."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

WORKFLOW = Path(__file__).resolve().parents[2] / "app" / "workflow"


def test_workflow_modules_do_not_import_qtwidgets():
    mods = sorted(p.stem for p in WORKFLOW.glob("*.py") if p.stem != "__init__")
    code = (
        "import sys\n"
        + "".join(f"import app.workflow.{m}\n" for m in mods)
        + "bad = [m for m in sys.modules if m.startswith(('PySide6.QtWidgets', 'PySide6.QtGui', 'pyqtgraph'))]\n"
        "print(bad); sys.exit(1 if bad else 0)\n"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    assert len(mods) >= 6
    for p in WORKFLOW.glob("*.py"):
        assert "QtWidgets" not in p.read_text(), p
