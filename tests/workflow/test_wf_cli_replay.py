"""`inclical replay --headless` as automation runs it: its own process, no Qt app beforehand."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from simrec import make_recording

from app.core.plan import N_CALIBRATION_POSITIONS

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.slow
def test_replay_command_in_a_fresh_process_issues_the_certificate(tmp_path):
    rec = make_recording(tmp_path / "r.inclrec", seed=3)
    out = tmp_path / "out"
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    env.pop("QT_QPA_PLATFORM", None)  # the command must manage headless Qt by itself
    r = subprocess.run(
        [sys.executable, "-m", "app.cli", "replay", str(rec), "--headless", "-o", str(out)],
        capture_output=True,
        text=True,
        cwd=ROOT,
        env=env,
        timeout=300,
    )
    assert r.returncode == 0, r.stderr
    assert "Traceback" not in r.stderr
    cal = json.loads((out / "calibration.json").read_text())
    assert cal["accepted"] is True
    assert (out / "certificate.pdf").read_bytes()[:4] == b"%PDF"
    assert len(json.loads((out / "session.json").read_text())["positions"]) == N_CALIBRATION_POSITIONS
