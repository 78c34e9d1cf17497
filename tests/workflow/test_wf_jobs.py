"""The job runner: one background job at a time, its result or cancellation by signal on
the owner's thread, and a stop that holds the caller a bounded time."""

from __future__ import annotations

import threading
import time

from app.core.errors import SolveCancelled
from app.workflow.jobs import JobRunner


def _sleeper(seconds: float, ran: list, *, honour_cancel: bool = True):
    def job(progress, cancel):
        ran.append(threading.current_thread())
        t0 = time.monotonic()
        while time.monotonic() - t0 < seconds:
            if honour_cancel and cancel():
                raise SolveCancelled()
            time.sleep(0.01)
        progress(1.0, "slept")
        return seconds

    return job


def test_a_job_runs_in_its_thread_and_its_result_comes_back(qapp, qtbot):
    r = JobRunner()
    ran, got, progress = [], [], []
    r.succeeded.connect(lambda kind, res: got.append((kind, res, threading.current_thread())))
    r.progress.connect(lambda kind, f, m: progress.append((kind, f, m)))
    with qtbot.waitSignal(r.succeeded, timeout=5000):
        assert r.start("solve", _sleeper(0.2, ran))
        assert r.running("solve") and not r.running("export")
        assert not r.start("export", _sleeper(0.0, ran))  # one at a time
    assert got == [("solve", 0.2, threading.main_thread())] and ran[0] is not threading.main_thread()
    assert progress == [("solve", 1.0, "slept")] and len(ran) == 1
    qtbot.waitUntil(lambda: not r.running(), timeout=2000)


def test_cancel_ends_a_job_that_looks_at_its_flag(qapp, qtbot):
    r = JobRunner()
    ran: list = []
    r.start("solve", _sleeper(20.0, ran))
    qtbot.waitUntil(lambda: bool(ran), timeout=2000)
    with qtbot.waitSignal(r.cancelled, timeout=2000) as sig:
        r.cancel()
    assert sig.args == ["solve"]
    qtbot.waitUntil(lambda: not r.running(), timeout=2000)


def test_shutdown_waits_a_bounded_time_for_a_job_that_ignores_cancel(qapp, qtbot):
    r = JobRunner()
    ran: list = []
    r.start("export", _sleeper(1.0, ran, honour_cancel=False))
    qtbot.waitUntil(lambda: bool(ran), timeout=2000)
    t0 = time.monotonic()
    assert r.shutdown(timeout_s=0.1) is False
    assert time.monotonic() - t0 < 0.6  # not the job's whole second
    qtbot.waitUntil(lambda: not r.running(), timeout=5000)  # it ends on its own


def test_a_result_still_queued_keeps_its_job_running_and_is_never_taken_for_the_next(qapp, qtbot):
    """A bench calibration whose thread has ended but whose result is not yet delivered must
    not let a solve start and then receive the bench's result under the solve's name."""
    r = JobRunner()
    got: list = []
    r.succeeded.connect(lambda kind, res: got.append((kind, res)))
    ran: list = []
    assert r.start("bench", _sleeper(0.0, ran))
    w = r._worker
    assert w is not None and w.wait(2000)  # the thread is done, its signal still queued
    assert r.running("bench") and not r.start("solve", _sleeper(0.0, ran))
    qtbot.waitUntil(lambda: bool(got), timeout=2000)
    assert got == [("bench", 0.0)] and not r.running()
    with qtbot.waitSignal(r.succeeded, timeout=2000):
        assert r.start("solve", _sleeper(0.0, ran))
    assert got[-1] == ("solve", 0.0)
    qtbot.waitUntil(lambda: not r.running(), timeout=2000)
