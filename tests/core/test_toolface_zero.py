"""The error both toolface marks share is invisible to every solver: a proof in the simulator.

Planes 1 and 2 are the only positions whose toolface the stand fixes (the 90° and 180°
marks). Plane 0 and stage 2 are set by eye (the operator lands a few degrees off, and the
session records only the plan's toolface); verification references zenith and azimuth only.
The simulator builds an attitude as C(I, A, T) = C(I, A, 0)·Rz(T), so marks that are both δ
off give C(ψ, A, m + δ) = C(ψ, A, m)·Rz(δ), the sweep axis's tilt and the over-the-top
points included. The probe sees only the tool-frame vectors Cᵀg and Cᵀb.

So the session of probe P on that stand is, bit for bit, the session of a probe P′ whose
sensor block is turned by −δ about its long axis in the housing, on a stand whose marks are δ
better, with an operator whose by-eye toolfaces (plane 0, stage 2, verification) landed δ
differently — within the scatter the operator has anyway. The tests build both from the
simulator's parts and check that the two sessions are the same file, and that the one
calibration of them reads the toolface of P exactly δ off where it reads that of P′ right:
whatever the solver, the toolface zero is the marks' (tests/bench/bench_solver.py compares
ours with an oracle in that frame for this reason).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from app.core import angles as ang
from app.core.plan import STAGE_ACCEL, PlannedPosition
from app.core.simulate import Bench, StandTruth, TriadTruth, random_attitudes, simulate_session
from app.core.solver import SolveOptions, solve
from app.core.stand import default_profile

DOWN = np.array([0.0, 0.0, 1.0])
#: the rough stand's profile, as tests/bench/uncertainty_check.py states it (10× the default)
ROUGH = {"level_horizontal_deg": 10.0, "level_sweep_deg": 10.0, "toolface_mark_deg": 10.0}


def _rz(deg: float) -> np.ndarray:
    """Rotation about the tool axis: C(I, A, T + deg) = C(I, A, T)·_rz(deg) (angles.tool_to_ned)."""
    a = np.radians(deg)
    return np.array([[np.cos(a), -np.sin(a), 0.0], [np.sin(a), np.cos(a), 0.0], [0.0, 0.0, 1.0]])


@dataclasses.dataclass
class TurnedTriad(TriadTruth):
    """The same sensors with the block turned in the housing: they sense `turn`·e where e
    is the tool-frame vector (every later stage — mixing, both nonlinearities — unchanged)."""

    turn: np.ndarray = dataclasses.field(default_factory=lambda: np.eye(3))

    def sensed(self, e: np.ndarray) -> np.ndarray:
        return super().sensed(np.einsum("ij,...j->...i", self.turn, np.asarray(e, float)))


@dataclasses.dataclass
class ByEyeToolfacesTurned(StandTruth):
    """A stand whose operator sets every toolface no mark fixes `turn_deg` further round."""

    turn_deg: float = 0.0

    def attitude(self, p: PlannedPosition, rng: np.random.Generator) -> tuple[np.ndarray, float]:
        c, limb = super().attitude(p, rng)
        if p.stage == STAGE_ACCEL and p.plane in (1, 2):
            return c, limb  # set on a mark: this stand's marks carry the difference
        return c @ _rz(self.turn_deg), limb


def _turned(triad: TriadTruth, deg: float) -> TurnedTriad:
    fields = {f.name: getattr(triad, f.name) for f in dataclasses.fields(triad)}
    return TurnedTriad(**fields, turn=_rz(deg))


def _twin_benches(seed: int, family: str, marks: tuple[float, float] | None) -> tuple[Bench, Bench, float]:
    """(bench of P on its stand, bench of P′ on the stand whose marks are δ better, δ).

    marks: the two marks' errors to give the first stand (None: the family's own); δ is
    their mean, so the second stand keeps only the error of the 90° between them, ±half.
    """
    p_bench = Bench.random(seed, family)
    if marks is not None:
        p_bench.stand = dataclasses.replace(p_bench.stand, mark90_deg=marks[0], mark180_deg=marks[1])
    s = p_bench.stand
    delta = 0.5 * (s.mark90_deg + s.mark180_deg)
    q_bench = Bench.random(seed, family)  # the same draws, in the same order
    q_bench.probe = dataclasses.replace(
        p_bench.probe, accel=_turned(p_bench.probe.accel, -delta), mag=_turned(p_bench.probe.mag, -delta)
    )
    fields = {f.name: getattr(s, f.name) for f in dataclasses.fields(s)}
    fields.update(mark90_deg=s.mark90_deg - delta, mark180_deg=s.mark180_deg - delta)
    q_bench.stand = ByEyeToolfacesTurned(**fields, turn_deg=-delta)
    return p_bench, q_bench, delta


CASES = [
    # the benchmark's probe 113: its marks share 0.1265°, the rough-stand toolface cell's worst
    pytest.param(113, "rough-stand", None, id="rough-stand-113"),
    # marks 0.1° off together on an otherwise standard stand: P′'s stand has exact marks
    pytest.param(7, "standard", (0.1, 0.1), id="standard-marks-both-0.1"),
    # nonlinearity before the axes mix turns with the block too
    pytest.param(11, "nonlinear", (-0.08, -0.05), id="nonlinear"),
]


@pytest.mark.parametrize(("seed", "family", "marks"), CASES)
def test_marks_common_error_gives_the_same_session_as_a_probe_turned_in_its_housing(seed, family, marks):
    p_bench, q_bench, delta = _twin_benches(seed, family, marks)
    assert abs(delta) > 0.05
    p_session, p_truth = simulate_session(seed, bench=p_bench)
    q_session, q_truth = simulate_session(seed, bench=q_bench)

    plane_of = {pos.id: (pos.stage, pos.plane) for pos in p_session.positions}
    for pid, (c_p, _) in p_truth.attitudes.items():
        c_q = q_truth.attitudes[pid][0]
        stage, plane = plane_of[pid]
        if stage == STAGE_ACCEL and plane in (1, 2):
            # set on the marks: P's stand is P′'s stand turned by δ about the tool axis
            np.testing.assert_allclose(c_p, c_q @ _rz(delta), atol=1e-13, err_msg=pid)
        else:
            # set by eye: the same zenith and azimuth, a toolface δ less — which no reference records
            g_p, g_q = c_p.T @ DOWN, c_q.T @ DOWN
            b_p, b_q = (c.T @ p_bench.field.b_ned(0.0) for c in (c_p, c_q))
            i_p, a_p, t_p = ang.angles(g_p[None], b_p[None])
            i_q, a_q, t_q = ang.angles(g_q[None], b_q[None])
            assert i_q == pytest.approx(i_p, abs=1e-10), pid
            assert ang.wrap180(a_q - a_p) == pytest.approx(0.0, abs=1e-9), pid
            assert ang.wrap180(t_p - t_q) == pytest.approx(delta, abs=1e-9), pid

    # the two sessions are the same file: every sample, reference, nominal and header
    assert p_session.dumps() == q_session.dumps()
    for a, b in zip(p_session.positions, q_session.positions, strict=True):
        assert np.array_equal(a.samples, b.samples), a.id


@pytest.mark.parametrize(("seed", "family", "marks"), CASES[:2])
def test_one_calibration_reads_the_probe_on_the_marks_off_by_their_common_error(seed, family, marks):
    p_bench, q_bench, delta = _twin_benches(seed, family, marks)
    p_session, _ = simulate_session(seed, bench=p_bench)
    q_session, _ = simulate_session(seed, bench=q_bench)
    assert p_session.dumps() == q_session.dumps()  # so the solver cannot tell them apart
    profile = default_profile()
    if family == "rough-stand":
        profile = profile.scaled(ROUGH)
    cal = solve(p_session, SolveOptions(stand_profile=profile))

    # held-out attitudes of the same physical sensor block: P at C, P′ at C·Rz(−δ)
    att = random_attitudes(np.random.default_rng(seed + 500), 120)
    err = {}
    for name, bench, turn in (("P", p_bench, 0.0), ("P'", q_bench, -delta)):
        raw, gt, bt = [], [], []
        for k, c in enumerate(att):
            c_k = c @ _rz(turn)
            raw.append(bench.measure(c_k, 4000.0 + 15.0 * k))
            g, b = bench.true_vectors(c_k, 4000.0 + 15.0 * k)
            gt.append(g)
            bt.append(b)
        raw_a = np.array(raw)
        err[name] = (raw_a, *(np.asarray(x) for x in _signed_errors(cal, raw_a, np.array(gt), np.array(bt))))
    raw_p, zen_p, az_p, tf_p = err["P"]
    raw_q, zen_q, az_q, tf_q = err["P'"]
    np.testing.assert_array_equal(raw_p, raw_q)  # the same readings of both
    np.testing.assert_allclose(zen_p, zen_q, atol=1e-9)
    np.testing.assert_allclose(az_p, az_q, atol=1e-9)
    # the toolface of P is read exactly δ off where that of P′ is read
    np.testing.assert_allclose(tf_p, tf_q - delta, atol=1e-9)
    # and P′, on marks without a common error, is read right: P's whole toolface error is δ
    assert abs(float(np.median(tf_q))) < 0.2 * abs(delta)
    assert float(np.median(tf_p)) == pytest.approx(-delta, abs=0.2 * abs(delta))


def _signed_errors(cal, raw: np.ndarray, gt: np.ndarray, bt: np.ndarray) -> tuple[np.ndarray, ...]:
    """Calibrated minus true zenith, azimuth, toolface (degrees) at raw frames (n, 6)."""
    i, a, t = ang.angles(*cal.vectors(raw))
    i0, a0, t0 = ang.angles(gt, bt)
    return i - i0, ang.wrap180(a - a0), ang.wrap180(t - t0)


def test_budget_states_the_rough_stands_toolface_zero_no_narrower_than_the_simulator_draws_it():
    """The marks' share of the toolface U is the spread of the toolface zero: the error both
    marks share in full, the 180° mark's own error in half (the fit takes the other half as
    the marks' 90° error). On the rough stand's profile (0.05° for both) that is 0.0559°;
    the simulator draws the 90° mark σ 0.05° and the 180° mark 0.03° beyond it, a zero of
    σ 0.0522° — so the budget is not too narrow, and not padded (within 10 %)."""
    rng = np.random.default_rng(2026)
    zeros = []
    for _ in range(20000):
        s = StandTruth.rough(rng)
        zeros.append(0.5 * (s.mark90_deg + s.mark180_deg))
    drawn = float(np.std(zeros))

    bench = Bench.random(113, "rough-stand")
    session, _ = simulate_session(113, bench=bench)
    profile = default_profile().scaled(ROUGH)
    cal = solve(session, SolveOptions(stand_profile=profile))
    assert cal.uncertainty is not None
    share = next(c for c in cal.uncertainty.components if c["key"] == "toolface_mark_deg")["contribution_deg"]
    u = profile.u("toolface_mark_deg")
    assert share["toolface"] == pytest.approx(np.hypot(u, u / 2.0), rel=0.01)
    assert drawn <= share["toolface"] <= 1.1 * drawn
