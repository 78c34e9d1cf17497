"""Position checks that mean something at every stage (issue 7 point 1).

Before any calibration only the raw accelerometers are judged; from the preliminary
calibration (stage 1 solved) on, the limb is judged tightly, so a limb set 5° wrong at a
stage-2 position is caught before the capture — on probes of every family.
"""

from __future__ import annotations

import numpy as np
import pytest
from wf_bench import Bench

from app.core import angles as ang
from app.core.families import FAMILIES
from app.core.plan import STAGE_ACCEL, STAGE_MAG, calibration_plan
from app.core.session import Session, write_session
from app.core.simulate import Bench as SimBench
from app.core.simulate import OperatorSlip, simulate_session
from app.core.solver.preliminary import solve_preliminary
from app.probe.simprobe import SimulatedProbe, SteppedProbeSource
from app.probe.stability import position_check
from app.workflow.checks import bench_check, calibrated_check, raw_check
from app.workflow.controller import WorkflowController
from app.workflow.sources import StandOperator

PLAN = {p.id: p for p in calibration_plan()}


def _stage1_only(session: Session) -> Session:
    session.positions = [p for p in session.positions if p.stage == STAGE_ACCEL]
    return session


def _measure(bench: SimBench, pid: str, slip: OperatorSlip | None = None, t: float = 3000.0) -> np.ndarray:
    p = PLAN[pid]
    c, _ = bench.stand.attitude(p, bench.rng)
    if slip is not None:
        c = slip.apply(c, p.plane if p.plane is not None else -1)
    return bench.measure(c, t)


def test_before_any_calibration_the_raw_azimuth_is_never_judged():
    """A magnetometer offset of a quarter of the field moves the raw azimuth by tens of
    degrees; the raw check must not stall the wizard on it (zenith and toolface still count)."""
    bench = SimBench.random(7, "large-offset")
    raws = {pid: _measure(bench, pid) for pid in PLAN}
    assert all(raw_check(r, PLAN[pid]).ok for pid, r in raws.items())
    # the old check, which judged the raw azimuth, refuses some of these good positions
    assert sum(not position_check(r, PLAN[pid]).ok for pid, r in raws.items()) > 0
    # a toolface mark 45° off is still seen on raw data
    assert not raw_check(_measure(bench, "A1-3", OperatorSlip("toolface", 45.0)), PLAN["A1-3"]).ok


@pytest.mark.parametrize("family", FAMILIES)
def test_the_preliminary_calibration_catches_a_5_degree_limb_slip_with_its_size(family):
    seed = 60 + FAMILIES.index(family)
    bench = SimBench.random(seed, family)
    session, _ = simulate_session(seed, bench=bench)
    cal = solve_preliminary(_stage1_only(session))
    assert cal.method.name == "preliminary" and not cal.gate_failures
    stage2 = [pid for pid, p in PLAN.items() if p.stage == STAGE_MAG]
    # no false warning at any stage-2 position set right
    bad = [pid for pid in stage2 if not calibrated_check(_measure(bench, pid), PLAN[pid], cal).ok]
    assert bad == []
    for pid in ("M-9", "M-20"):  # zenith 60° and 120°
        c = calibrated_check(_measure(bench, pid, OperatorSlip("limb", 5.0)), PLAN[pid], cal)
        assert not c.ok and pid in c.message
        assert c.errors["azimuth"] == pytest.approx(5.0, abs=0.6)


def test_a_stage1_slip_is_named_by_the_preliminary_calibration():
    session, _ = simulate_session(71, family="large-offset", slips={"A2-2": OperatorSlip("toolface", 45.0)})
    cal = solve_preliminary(_stage1_only(session))
    assert [f.positions for f in cal.gate_failures if f.gate == "misplaced position"] == [("A2-2",)]


def _controller_on_stage1(tmp_path, qapp, seed):
    """A controller that has stage 1 captured (from the simulator of the probe it is attached to)."""
    bench = SimBench.random(seed)
    session, _ = simulate_session(seed, bench=bench)
    path = tmp_path / "s.session.json"
    write_session(_stage1_only(session), path)
    clock = [0.0]
    src = SteppedProbeSource(SimulatedProbe(seed, 20.0), clock=lambda: clock[0])
    ctl = WorkflowController()
    ctl.bench.synchronous = True
    ctl.attach_source(src, timer=False)
    ctl.connection_done()
    ctl.open_session(path)
    b = Bench(ctl, src, clock)
    b.operator = StandOperator(src, bench=bench, seed=seed + 1)
    return ctl, b, bench


def _set_slipped(b: Bench, bench: SimBench, pid: str, slip: OperatorSlip) -> None:
    p = b.ctl.planned(pid)
    c, _ = bench.stand.attitude(p, b.operator.rng)
    c = slip.apply(c, -1)
    g = c.T @ np.array([0.0, 0.0, 1.0])
    b.src.probe.command_attitude(
        float(ang.inclination(g)), float(np.degrees(np.arctan2(c[1, 2], c[0, 2])) % 360), float(ang.toolface(g))
    )
    b.settle()


def test_the_wizard_refuses_a_stage2_capture_with_the_limb_5_degrees_off(tmp_path, qapp):
    ctl, b, bench = _controller_on_stage1(tmp_path, qapp, seed=4)
    try:
        b.run(1.0)
        assert ctl.bench.basis == "preliminary" and ctl.live.basis == "preliminary"
        ctl.goto("M-12")
        _set_slipped(b, bench, "M-12", OperatorSlip("limb", 5.0))
        assert ctl.check is not None and not ctl.check.ok
        assert "M-12" in ctl.check.message and "azimuth +" in ctl.check.message
        assert ctl.check.errors["azimuth"] == pytest.approx(5.0, abs=0.6)  # the size of the slip
        assert "azimuth" in ctl.check_warning()
        with pytest.raises(Exception, match="azimuth"):
            ctl.capture()
        b.set_and_settle("M-12")  # the limb set right: no warning, captured
        assert ctl.check is not None and ctl.check.ok, ctl.check.message
        ctl.capture()
        assert ctl.session.position("M-12") is not None
    finally:
        ctl.shutdown()


def test_bench_check_uses_raw_data_until_a_calibration_exists():
    bench = SimBench.random(8, "large-offset")
    raw = _measure(bench, "M-14")
    assert bench_check(raw, PLAN["M-14"], None).errors["azimuth"] is None
