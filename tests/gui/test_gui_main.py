"""`inclical gui` wiring: --simulator connects the in-process probe, --session resumes,
a bad --port is a one-line error (exit 2), and closing stops every thread."""

from __future__ import annotations

import argparse

import pytest
from PySide6.QtWidgets import QApplication

from app import cli
from app.core.session import write_session
from app.core.simulate import simulate_session
from app.gui import main as gui_main


@pytest.fixture
def windows(monkeypatch, qapp):
    """Run run_gui without blocking: exec() pumps events briefly, records the window, returns 0."""
    seen = {}

    def fake_exec():
        for _ in range(20):
            qapp.processEvents()
        seen["win"] = next(
            w for w in QApplication.topLevelWidgets() if w.objectName() == "" and hasattr(w, "ctl") and w.isVisible()
        )
        seen["step"] = seen["win"].ctl.step.value
        seen["win"].close()
        return 0

    monkeypatch.setattr(qapp, "exec", fake_exec)
    return seen


def test_gui_simulator_starts_on_the_details_page(windows):
    code = gui_main.run_gui(argparse.Namespace(simulator=True, port=None, baud=115200, lang="en", session=None))
    assert code == 0 and windows["step"] == "details"
    assert windows["win"].ctl.source is None  # closed and joined at the end


def test_gui_session_resumes_it(windows, tmp_path):
    s, _ = simulate_session(2)
    s.positions = s.positions[:5]
    path = tmp_path / "half.session.json"
    write_session(s, path)
    code = gui_main.run_gui(argparse.Namespace(simulator=True, port=None, baud=115200, lang="en", session=str(path)))
    assert code == 0 and windows["step"] == "capture"
    assert windows["win"].ctl.current.id == "A0-5"


def test_gui_with_a_missing_port_is_exit_2(capsys, qapp):
    code = cli.main(["gui", "--port", "/dev/does-not-exist-inclical", "--lang", "en"])
    err = capsys.readouterr().err
    assert code == 2 and "does-not-exist-inclical" in err and "Traceback" not in err


@pytest.mark.slow
def test_gui_without_a_display_says_so_instead_of_aborting():
    import os
    import subprocess
    import sys
    from pathlib import Path

    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM")}
    r = subprocess.run(
        [sys.executable, "-m", "app.cli", "gui", "--simulator"],
        capture_output=True,
        text=True,
        env=env,
        cwd=Path(__file__).resolve().parents[2],
        timeout=120,
    )
    assert r.returncode == 2
    assert "no display" in r.stderr and "headless" in r.stderr
