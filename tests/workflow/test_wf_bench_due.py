"""When the bench calibration is solved again: only when what it is solved from changed.

The preliminary calibration is of stage 1 alone, so a stage-2 capture leaves it standing
(it used to be solved again after each of the 24, a second each in the headless replay);
a stage-1 redo solves it again; a new session starts from nothing. Qt-free.
"""

from __future__ import annotations

import numpy as np
from wf_bench import captured_session

from app.core.plan import STAGE_ACCEL, STAGE_MAG
from app.core.session import read_session, write_session
from app.workflow.bench import FULL, PRELIMINARY, BenchCalibration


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
        s.positions.append(p)                             # (the job would read the file; none starts)
        assert bench.due(s, path, 2 + k) is None          # a stage-2 capture: it stands
    assert bench.calibration is first and bench.basis == PRELIMINARY
    redo = s.positions[3]
    redo.samples = redo.samples + np.r_[np.full(6, 1.0), np.zeros(redo.samples.shape[1] - 6)]
    write_session(s, path)
    assert _solve(bench, s, path, 40) == PRELIMINARY and bench.calibration is not first   # a stage-1 redo
    s.positions.append([p for p in full.positions if p.stage == STAGE_MAG][23])
    write_session(s, path)
    assert _solve(bench, s, path, 41) == FULL              # the 48th: the full calibration
    bench.reset()
    assert bench.calibration is None and bench.basis == "" and _solve(bench, s, path, 41) == FULL
