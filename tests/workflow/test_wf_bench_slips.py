"""Every slip kind is caught at the bench, with the right position named (issue 7 point 1).

The wizard on a simulated probe of each family: a plane-0 zenith, a plane-1/2 toolface
mark, an extreme point of the initial solution (j = 0, 2, 4, 6) set a few degrees wrong —
too little for the raw check — is refused before the capture once the plane's other
positions give a rough fit, with the position and the size of the slip in the warning;
a slipped position captured before that is named as soon as its plane has a fit. (The
stage-2 limb set 5° wrong: test_wf_bench_check, test_wf_bench_probe.)
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
from wf_bench import Bench

from app.core import angles as ang
from app.core.families import FAMILIES
from app.core.plan import calibration_plan
from app.core.session import write_session
from app.core.simulate import Bench as SimBench
from app.core.simulate import OperatorSlip, simulate_session
from app.probe.simprobe import SimulatedProbe, SteppedProbeSource
from app.workflow.capture import CaptureRefused
from app.workflow.controller import WorkflowController
from app.workflow.sources import StandOperator

PLAN = {p.id: p for p in calibration_plan()}


def _wizard_with(tmp_path, seed: int, family: str, captured: list[str], slips: dict[str, OperatorSlip] | None = None):
    """The wizard on the probe of (seed, family), its session holding `captured` (stage 1)."""
    bench = SimBench.random(seed, family)
    session, _ = simulate_session(seed, bench=bench, slips=slips)
    session.positions = [p for p in session.positions if p.id in captured]
    path = tmp_path / "s.session.json"
    write_session(session, path)
    clock = [0.0]
    src = SteppedProbeSource(SimulatedProbe(seed, 20.0, truth=bench.probe, field=bench.field), clock=lambda: clock[0])
    ctl = WorkflowController()
    said: list[str] = []
    ctl.logMessage.connect(said.append)
    ctl.attach_source(src, timer=False)
    ctl.connection_done()
    ctl.open_session(path)
    b = Bench(ctl, src, clock)
    b.operator = StandOperator(src, bench=bench, seed=seed + 1)
    b.run(2.0)  # the probe rests on the stand while the operator reads the prompt
    return ctl, b, bench, said


def _set_slipped(b: Bench, bench: SimBench, pid: str, slip: OperatorSlip) -> None:
    """Set the stand as the operator would, with the slip on top, and wait until still."""
    p = b.ctl.planned(pid)
    c, _ = bench.stand.attitude(p, b.operator.rng)
    c = slip.apply(c, p.plane if p.plane is not None else -1)
    g = c.T @ np.array([0.0, 0.0, 1.0])
    b.src.probe.command_attitude(
        float(ang.inclination(g)), float(np.degrees(np.arctan2(c[1, 2], c[0, 2])) % 360), float(ang.toolface(g))
    )
    b.settle()
    _until_still(b)


def _until_still(b: Bench, deadline_s: float = 5.0) -> None:
    """Turn the clock on until the detector has a still window (at most `deadline_s` more)."""
    t_end = b.clock[0] + deadline_s
    while not b.ctl.detector.still and b.clock[0] < t_end:
        b.run(0.25)
    assert b.ctl.detector.still, b.ctl.detector.reason


def _out_of_plane_deg(pid: str, slip: OperatorSlip) -> float:
    """How far a slip puts gravity out of its stage-1 plane: a zenith or tilt slip by its
    angle, a toolface mark by its angle times the sine of the zenith (none when vertical)."""
    if slip.kind != "toolface":
        return abs(slip.deg)
    zenith = PLAN[pid].zenith_deg
    return math.degrees(math.asin(abs(math.sin(math.radians(slip.deg)) * math.sin(math.radians(zenith)))))


def _plane(plane: int, but: str) -> list[str]:
    return [f"A{plane}-{j}" for j in range(8) if f"A{plane}-{j}" != but]


# (kind, position, slip): plane-0 zenith, plane-1/2 toolface marks, extreme points
SLIPS = [
    ("plane-0 zenith", "A0-3", OperatorSlip("zenith", 4.0)),
    ("plane-1 toolface", "A1-5", OperatorSlip("toolface", 6.0)),
    ("plane-2 toolface", "A2-3", OperatorSlip("toolface", -6.0)),
    ("extreme point, plane 0", "A0-4", OperatorSlip("zenith", -4.0)),
    ("extreme point, plane 2", "A2-6", OperatorSlip("tilt", 5.0)),
]


@pytest.mark.parametrize("family", FAMILIES)
@pytest.mark.parametrize(("kind", "pid", "slip"), SLIPS, ids=[s[0] for s in SLIPS])
def test_a_stage1_slip_is_refused_at_the_bench_naming_the_position_and_size(tmp_path, qapp, family, kind, pid, slip):
    seed = 600 + 7 * FAMILIES.index(family) + SLIPS.index((kind, pid, slip))
    plane = int(pid[1])
    ctl, b, bench, _ = _wizard_with(tmp_path, seed, family, _plane(plane, pid))
    try:
        ctl.goto(pid)
        _set_slipped(b, bench, pid, slip)
        assert ctl.check is not None and not ctl.check.ok, (kind, family)
        size = _out_of_plane_deg(pid, slip)
        assert abs(ctl.check.errors["out_of_plane"]) == pytest.approx(size, abs=0.5), (kind, family)
        warning = ctl.check_warning()  # the position and the size of the slip
        said_size = re.search(r"gravity lies (\d+\.\d)° out of the plane", warning)
        assert warning.startswith(f"{pid}:") and said_size, warning
        assert float(said_size.group(1)) == pytest.approx(size, abs=0.5), warning
        with pytest.raises(CaptureRefused, match=pid):
            ctl.capture()
        b.set_and_settle(pid)  # set right: no warning, captured
        _until_still(b)
        assert ctl.check is not None and ctl.check.ok, ctl.check.message
        ctl.capture()
        assert ctl.session.position(pid).extra["check"]["ok"] and ctl.suspects == {}
    finally:
        ctl.shutdown()


@pytest.mark.parametrize("family", ["large-offset", "rough-stand"])
def test_a_slip_captured_before_its_plane_had_a_fit_is_named_once_it_has(tmp_path, qapp, family):
    """A0-1 set 4° off in zenith is among the plane's first positions: nothing to judge it
    by yet. As soon as four others of plane 0 agree on a plane, it is named, with its size."""
    seed = 650 + FAMILIES.index(family)
    ctl, b, _, said = _wizard_with(
        tmp_path, seed, family, ["A0-0", "A0-1", "A0-2"], slips={"A0-1": OperatorSlip("zenith", 4.0)}
    )
    try:
        assert ctl.current is not None and ctl.current.id == "A0-3"
        b.set_and_settle()
        _until_still(b)
        ctl.capture()  # 3 good + the slip: no plane agreed on yet
        assert "A0-1" not in ctl.suspects
        b.set_and_settle()
        _until_still(b)
        ctl.capture()  # A0-4: four good ones agree, A0-1 is out
        assert list(ctl.suspects) == ["A0-1"], ctl.suspects
        named = [m for m in said if m.startswith("Bench check: A0-1 lies")]
        size = re.search(r"lies (\d+\.\d)° out of plane 0", named[0]) if named else None
        assert size and float(size.group(1)) == pytest.approx(4.0, abs=0.8), said
    finally:
        ctl.shutdown()
