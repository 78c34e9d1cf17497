"""The bench position check applies a calibration at the board temperature of the reading,
so a calibration's temperature terms are used live, as `apply` uses them."""

from __future__ import annotations

import numpy as np
import pytest
from test_wf_bench_check import PLAN
from wf_bench import Bench

from app.core.session import write_session
from app.core.simulate import Bench as SimBench
from app.core.simulate import simulate_session
from app.core.solver import solve
from app.probe.simprobe import SimulatedProbe, SteppedProbeSource
from app.workflow.checks import bench_check, window_temperature
from app.workflow.controller import WorkflowController
from app.workflow.sources import StandOperator

#: a drifting-family probe (board +6 °C over the session) whose calibration keeps temperature terms
SEED = 104


@pytest.fixture(scope="module")
def warm():
    bench = SimBench.random(SEED, "drifting")
    session, _ = simulate_session(SEED, bench=bench)
    cal = solve(session)
    assert cal.accel.layout.n_temp and cal.mag.layout.n_temp
    return bench, session, cal


def test_window_temperature_is_the_mean_of_the_frames_that_carry_one():
    rows = np.zeros((4, 8))
    rows[:, 6] = [30.0, np.nan, 32.0, np.nan]
    assert window_temperature(rows) == pytest.approx(31.0)
    rows[:, 6] = np.nan
    assert window_temperature(rows) is None
    assert window_temperature(np.zeros((0, 8))) is None


def test_the_check_reads_a_warm_board_through_the_temperature_terms(warm):
    bench, _, cal = warm
    p = PLAN["M-12"]
    c, _ = bench.stand.attitude(p, bench.rng)
    win = bench.capture(c, 7200.0)  # two hours in: warmer than every position of the session
    t = window_temperature(win)
    assert t is not None and t > cal.reference_temperature_c + 2.0
    raw = win[:, :6].mean(axis=0)
    check = bench_check(raw, p, cal, None, t)
    at_t = [float(v[0]) for v in cal.angles(raw[None], t)]
    at_ref = [float(v[0]) for v in cal.angles(raw[None])]
    np.testing.assert_allclose(check.measured, at_t, atol=1e-9)
    # what the temperature terms change is visible in what the check reports
    assert abs(check.measured[1] - at_ref[1]) > 0.005


def test_the_wizard_checks_a_live_reading_at_its_board_temperature(tmp_path, qapp, monkeypatch, warm):
    bench, session, cal = warm
    path = tmp_path / "s.session.json"
    write_session(session, path)
    clock = [0.0]
    # the session's probe on the link, its board 8 °C warmer than the calibration's reference
    probe = SimulatedProbe(SEED, 20.0, truth=bench.probe, field=bench.field, temp0_c=cal.reference_temperature_c + 8)
    src = SteppedProbeSource(probe, clock=lambda: clock[0])
    ctl = WorkflowController()
    ctl.bench.synchronous = True
    ctl.attach_source(src, timer=False)
    ctl.connection_done()
    ctl.open_session(path)
    monkeypatch.setattr(ctl, "checking_calibration", lambda: (cal, "calibration"))
    b = Bench(ctl, src, clock)
    b.operator = StandOperator(src, bench=bench, seed=SEED + 1)
    try:
        ctl.goto("M-12")
        b.set_and_settle("M-12")
        assert ctl.check is not None
        win = ctl.detector.window()
        t = window_temperature(win)
        assert t is not None and t > cal.reference_temperature_c + 5.0
        raw = win[:, :6].mean(axis=0)
        at_t = [float(v[0]) for v in cal.angles(raw[None], t)]
        at_ref = [float(v[0]) for v in cal.angles(raw[None])]
        np.testing.assert_allclose(ctl.check.measured, at_t, atol=1e-9)
        assert abs(ctl.check.measured[1] - at_ref[1]) > 0.005
    finally:
        ctl.shutdown()
