"""Workflow tests run without a display; no thread may outlive a test."""

from __future__ import annotations

import os

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

import threading  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import pytest  # noqa: E402
from PySide6.QtCore import QThreadPool  # noqa: E402

from app.workflow.controller import WorkflowController  # noqa: E402
from app.workflow.sources import BenchSource  # noqa: E402
from app.workflow.worker import live_workers  # noqa: E402
from wf_bench import Bench, details  # noqa: E402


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


@pytest.fixture
def bench(qapp, tmp_path: Path):
    clock = [0.0]
    src = BenchSource(seed=3, rate_hz=20.0, clock=lambda: clock[0])
    ctl = WorkflowController()
    ctl.attach_source(src, timer=False)
    ctl.connection_done()
    b = Bench(ctl, src, clock)
    ctl.new_session(details(dip_deg=src.bench.field.dip_deg), tmp_path / "s.session.json")
    b.run(3.0)     # the probe rests on the stand while the operator reads the first prompt
    yield b
    ctl.shutdown()
