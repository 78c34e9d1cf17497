"""GUI tests run offscreen; the root conftest gives each test its own folders and fails one that
leaves a thread, window or timer; here: a window on a hand-turned simulator."""

from __future__ import annotations

import os

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

from pathlib import Path  # noqa: E402

import pytest  # noqa: E402

from app.core.session import write_session  # noqa: E402
from app.core.simulate import simulate_session  # noqa: E402
from app.gui.main_window import MainWindow  # noqa: E402
from app.probe.simprobe import SteppedProbeSource  # noqa: E402
from app.workflow.controller import WorkflowController  # noqa: E402
from app.workflow.sources import StandOperator  # noqa: E402


@pytest.fixture(autouse=True)
def no_quit_question(monkeypatch):
    """Windows a test leaves open are closed by pytest-qt after it, mid-session as often as not:
    they must not stop there to ask (test_gui_first_run turns the question on where it tests it)."""
    monkeypatch.setattr(MainWindow, "ask_before_quit", False)


class Gui:
    """The main window on a simulated probe whose clock the test turns."""

    def __init__(self, qtbot, tmp_path: Path) -> None:
        self.clock = [0.0]
        self.src = SteppedProbeSource(seed=3, rate_hz=20.0, clock=lambda: self.clock[0])
        self.operator = StandOperator(self.src, seed=11)
        self.ctl = WorkflowController()
        self.win = MainWindow(
            self.ctl, source_factory=lambda k, p, b: (self.src, self.operator), work_dir=str(tmp_path)
        )
        qtbot.addWidget(self.win)
        self.win.show()

    def run(self, seconds: float, dt: float = 0.05) -> None:
        for _ in range(int(round(seconds / dt))):
            self.clock[0] += dt
            self.ctl.drain()
        self.win.capture_page.refresh_live()

    def settle(self) -> None:
        rest = max(0.0, self.src.probe.settled_at - self.src.probe.t)
        self.run(rest + self.ctl.detector.config.settle_s + 0.3)

    def capture_next(self, n: int) -> None:
        """As the operator: move the stand to the asked position, wait, press Capture; n times."""
        for _ in range(n):
            self.ctl.move_stand()
            self.settle()
            assert self.win.capture_page.capture_btn.isEnabled(), self.win.capture_page.stability.text()
            self.win.capture_page.capture_btn.click()

    def start_session(self) -> None:
        w = self.win
        w.connect_page.sim.setChecked(True)
        w.connect_page.connect_btn.click()
        self.run(3.0)  # the probe rests on the stand while the operator fills in the details
        w.connect_page.next_btn.click()
        w.details_page.start_btn.click()
        assert w.stack.currentWidget() is w.capture_page, w.details_page.message.text()

    def resume_captured_session(self, path: Path) -> None:
        """Open a session with every position captured, as the details page's Resume does."""
        w = self.win
        w.connect_page.sim.setChecked(True)
        w.connect_page.connect_btn.click()
        self.run(3.0)  # the probe rests on the stand
        w.connect_page.next_btn.click()
        w.details_page.resume(str(path))
        assert w.stack.currentWidget() is w.solve_page, w.details_page.message.text()


@pytest.fixture
def captured_session(tmp_path) -> Path:
    """A session file with every position captured (simulated probe and stand, verification
    included): where a test about solving, results or export starts, instead of the plan."""
    path = tmp_path / "full.session.json"
    session, _truth = simulate_session(2, verification=True)
    write_session(session, path)
    return path


@pytest.fixture
def gui(qtbot, tmp_path):
    g = Gui(qtbot, tmp_path)
    yield g
    g.ctl.shutdown()
