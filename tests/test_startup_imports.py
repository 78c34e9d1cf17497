"""The workstation starts without the heavy parts of scipy (issue 10, point 8).

scipy.stats alone added about a second to every start; the solver's scipy.optimize is
loaded when a solve begins. The start-up time itself is measured in tests/bench/bench_gui.py.
"""

from __future__ import annotations

import json
import subprocess
import sys

HEAVY = ("scipy.stats", "scipy.optimize", "scipy.spatial", "app.core.solver")


def test_the_gui_modules_load_without_scipy_stats_or_the_solver(tmp_path):
    code = (
        "import json, sys\n"
        "import app.cli, app.gui.main, app.gui.main_window\n"
        f"print(json.dumps([m for m in {HEAVY!r} if m in sys.modules]))\n"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=tmp_path, timeout=120)
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout) == []
