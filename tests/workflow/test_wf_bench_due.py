"""When the bench calibration is solved again: only when what it is solved from changed.

The preliminary calibration is of stage 1 alone, so a stage-2 capture leaves it standing
(it used to be solved again after each of the 24, a second each in the headless replay);
a stage-1 redo solves it again; a new session starts from nothing. The operator's solve waits for a running one to stop.
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np
from calibration_fixture import solved
from wf_bench import Bench, captured_session

from app.core.errors import SolveCancelled
from app.core.plan import STAGE_ACCEL, STAGE_MAG
from app.core.session import read_session, write_session
from app.probe.simprobe import SteppedProbeSource
from app.workflow.bench import FULL, PRELIMINARY, BenchCalibration
from app.workflow.controller import Step, WorkflowController


def _solve(bench: BenchCalibration, session, path, revision: int) -> str | None:
    job = bench.due(session, path, revision)
    if job is None:
        return None
    bench.started(revision)
    bench.accept(job(lambda f, m: None, lambda: False))
    return bench.basis


def test_the_preliminary_calibration_is_solved_again_only_when_stage1_changes(tmp_path):
    whole = captured_session(tmp_path / "full.session.json", seed=5, verification=False)
    full, s = read_session(whole), read_session(whole)
    path = tmp_path / "s.session.json"
    s.positions = [p for p in full.positions if p.stage == STAGE_ACCEL]
    write_session(s, path)
    bench = BenchCalibration()
    assert _solve(bench, s, path, 1) == PRELIMINARY
    first = bench.calibration
    for k, p in enumerate([p for p in full.positions if p.stage == STAGE_MAG][:23]):
        s.positions.append(p)  # (the job would read the file; none starts)
        assert bench.due(s, path, 2 + k) is None  # a stage-2 capture: it stands
    assert bench.calibration is first and bench.basis == PRELIMINARY
    redo = s.positions[3]
    redo.samples = redo.samples + np.r_[np.full(6, 1.0), np.zeros(redo.samples.shape[1] - 6)]
    write_session(s, path)
    assert _solve(bench, s, path, 40) == PRELIMINARY and bench.calibration is not first  # a stage-1 redo
    s.positions.append([p for p in full.positions if p.stage == STAGE_MAG][23])
    write_session(s, path)
    assert _solve(bench, s, path, 41) == FULL  # the 48th: the full calibration
    bench.reset()
    assert bench.calibration is None and bench.basis == "" and _solve(bench, s, path, 41) == FULL


def test_the_operators_solve_waits_for_a_running_bench_calibration_to_stop(tmp_path, qapp, qtbot):
    """The 48th capture starts the full bench calibration in the worker; the operator's solve
    pressed meanwhile cancels it and runs as soon as it has stopped."""
    calls: list[str] = []

    def slow(session, progress, cancel):
        calls.append("bench" if not calls else "solve")
        t_end = time.monotonic() + 10.0
        while len(calls) == 1 and time.monotonic() < t_end:  # the bench's: until cancelled
            if cancel():
                raise SolveCancelled()
            time.sleep(0.01)
        return dataclasses.replace(solved(), probe=dict(session.probe))

    clock = [0.0]
    src = SteppedProbeSource(seed=6, rate_hz=20.0, clock=lambda: clock[0])
    ctl = WorkflowController(solve_fn=slow)
    ctl.attach_source(src, timer=False)
    ctl.connection_done()
    b = Bench(ctl, src, clock)
    try:
        whole = read_session(captured_session(tmp_path / "full.session.json", seed=6, verification=True))
        whole.positions = [p for p in whole.positions if p.id != "M-23" and p.stage != "verification"]
        write_session(whole, tmp_path / "s.session.json")
        ctl.open_session(tmp_path / "s.session.json")
        b.run(2.0)
        qtbot.waitUntil(lambda: ctl.bench.basis == "preliminary", timeout=10000)  # stage 1 is in
        assert ctl.current is not None and ctl.current.id == "M-23"
        b.set_and_settle()
        ctl.capture()  # the 48th: the full bench calibration
        assert ctl.step == Step.CAPTURE and ctl.current.id == "V-0"
        qtbot.waitUntil(lambda: b.run(0.1) or calls == ["bench"], timeout=5000)
        with qtbot.waitSignal(ctl.solveFinished, timeout=15000):
            ctl.start_solve()
            assert ctl.step == Step.SOLVE
        assert calls == ["bench", "solve"] and ctl.step == Step.RESULTS and ctl.calibration is not None
    finally:
        ctl.shutdown()
