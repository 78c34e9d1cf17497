"""Workflow tests run without a display; no thread may outlive a test."""

from __future__ import annotations

import os

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

import threading  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import pytest  # noqa: E402
from PySide6.QtCore import QThreadPool  # noqa: E402

from app.workflow.controller import SessionDetails, WorkflowController  # noqa: E402
from app.workflow.sources import BenchSource, StandOperator  # noqa: E402
from app.workflow.worker import live_workers  # noqa: E402


@pytest.fixture(autouse=True)
def no_thread_left():
    """Fail a test that leaves a thread (a probe link, a solve worker) running.

    Python threads are checked directly; QThreads through the worker registry (threading
    only sees them as never-ending "dummy" entries) and the global thread pool.
    """
    before = set(threading.enumerate())
    yield
    deadline = time.monotonic() + 3.0
    while time.monotonic() < deadline:
        extra = [t for t in threading.enumerate() if t not in before and t.is_alive()
                 and not isinstance(t, threading._DummyThread)]
        if not extra and not live_workers() and QThreadPool.globalInstance().activeThreadCount() == 0:
            return
        time.sleep(0.02)
    pytest.fail(f"threads left running: {[t.name for t in extra]} workers: {live_workers()}")


class Bench:
    """A controller on a simulated probe whose clock the test turns by hand."""

    def __init__(self, ctl: WorkflowController, src: BenchSource, clock: list[float]) -> None:
        self.ctl = ctl
        self.src = src
        self.clock = clock
        self.operator = StandOperator(src, seed=11)

    def run(self, seconds: float, dt: float = 0.05) -> None:
        for _ in range(int(round(seconds / dt))):
            self.clock[0] += dt
            self.ctl.drain()

    def set_and_settle(self, pid: str | None = None) -> None:
        """Move the stand to the current (or given) position and wait until the window is still."""
        p = self.ctl.current if pid is None else self.ctl.planned(pid)
        q = self.operator.move_to(p)
        if q is not None and p.stage == "verification":
            self.ctl.set_quadrant(q)
        self.run(self.src.move_s + self.ctl.detector.config.window_s + 0.3)


def details(**kw) -> SessionDetails:
    d = SessionDetails(probe_model="SIM-33", probe_serial="0001", operator="Test operator", site_name="Lab",
                       latitude_deg=56.86, longitude_deg=35.9, dip_deg=None)
    for k, v in kw.items():
        setattr(d, k, v)
    return d


@pytest.fixture
def bench(qapp, tmp_path: Path):
    clock = [0.0]
    src = BenchSource(seed=3, rate_hz=20.0, clock=lambda: clock[0])
    ctl = WorkflowController()
    ctl.attach_source(src, timer=False)
    ctl.connection_done()
    b = Bench(ctl, src, clock)
    ctl.new_session(details(dip_deg=src.bench.field.dip_deg), tmp_path / "s.session.json")
    yield b
    ctl.shutdown()
