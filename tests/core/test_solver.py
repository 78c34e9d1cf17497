"""The solver on simulated sessions whose truth is known."""

import numpy as np
import pytest

from app.core import angles as ang
from app.core.errors import SolveCancelled, SolveError
from app.core.session import Position
from app.core.simulate import Bench, random_attitudes, simulate_session
from app.core.solver import SolveOptions, solve


def _held_out(bench, n=120, seed=0):
    rng = np.random.default_rng(500 + seed)
    att = random_attitudes(rng, n)
    raw = np.array([bench.measure(c, 4000.0 + 10 * k) for k, c in enumerate(att)])
    gb = [bench.true_vectors(c, 4000.0 + 10 * k) for k, c in enumerate(att)]
    return raw, np.array([g for g, _ in gb]), np.array([b for _, b in gb])


def _max_errors(cal, raw, gt, bt):
    i, a, t = cal.angles(raw)
    i0, a0, t0 = ang.angles(gt, bt)
    return (np.nanmax(np.abs(i - i0)), np.nanmax(np.abs(ang.wrap180(a - a0))), np.nanmax(np.abs(ang.wrap180(t - t0))))


@pytest.fixture(scope="module", params=[21, 22])
def solved(request):
    seed = request.param
    bench = Bench.random(seed)
    session, truth = simulate_session(seed, verification=True, bench=bench)
    progress = []
    cal = solve(session, progress=lambda f, m: progress.append((f, m)))
    return bench, session, truth, cal, progress


def test_angles_at_held_out_attitudes_within_stated_tolerance(solved):
    bench, _, _, cal, _ = solved
    ez, ea, et = _max_errors(cal, *_held_out(bench))
    # the benchmark's targets are 0.03 / 0.15 / 0.1 (median); per probe we allow the worst-probe bound
    assert ez < 0.06 and ea < 0.3 and et < 0.2, (ez, ea, et)


def test_azimuth_offset_and_dip_are_recovered(solved):
    bench, _, truth, cal, _ = solved
    assert cal.azimuth_offset_deg == pytest.approx(truth.stand.delta_alpha_deg, abs=0.05)
    assert cal.dip_deg == pytest.approx(truth.field.dip_deg, abs=0.05)
    assert cal.accepted and not cal.gate_failures


def test_recovered_coefficients_map_the_truth(solved):
    """The fitted accelerometer model inverts the true sensor response to ~1e-4 g."""
    bench, _, _, cal, _ = solved
    rng = np.random.default_rng(3)
    g = ang.vectors_from_angles(rng.uniform(10, 170, 300), rng.uniform(0, 360, 300), rng.uniform(0, 360, 300))[0]
    raw = bench.probe.accel.counts(g, 22.5)
    err = np.linalg.norm(cal.accel.apply(raw) - g, axis=1)
    assert np.max(err) < 1.5e-3 and np.median(err) < 4e-4
    # the nonlinearity found has the size of the simulated one (0.2–0.5 % of range)
    curves = cal.nonlinearity_curves()["accelerometer"]
    peak = max(max(abs(y) for y in c["positive"][1] + c["negative"][1]) for c in curves.values())
    assert 1e-3 < peak < 1e-2


def test_verification_and_uncertainty_are_reported(solved):
    _, session, _, cal, progress = solved
    assert [v.id for v in cal.verification] == [p.id for p in session.by_stage("verification")]
    ez = [abs(v.zenith_error_deg) for v in cal.verification if v.zenith_error_deg is not None]
    assert len(ez) == len(cal.verification) and max(ez) < 0.08
    u = cal.uncertainty
    # expanded (k = 2) over the attitude grid; the azimuth's worst is near vertical
    assert u is not None
    (_, z_max), (_, a_max) = u.spread("zenith"), u.spread("azimuth")
    assert z_max is not None and a_max is not None and 0 < z_max < 0.05 and 0 < a_max < 0.5
    fr = [f for f, _ in progress]
    assert fr == sorted(fr) and fr[-1] == 1.0


def test_json_round_trip_gives_the_same_angles(solved):
    from app.core.calibration import Calibration

    bench, session, _, cal, _ = solved
    raw = session.means()
    back = Calibration.from_json(cal.to_json())
    np.testing.assert_allclose(np.nan_to_num(back.angles(raw)), np.nan_to_num(cal.angles(raw)), atol=1e-9)
    # the typed sections read back as they were written: one codec each way
    assert back.to_json() == cal.to_json()
    assert (back.fit, back.method, back.uncertainty, back.verification) == (
        cal.fit,
        cal.method,
        cal.uncertainty,
        cal.verification,
    )


def test_nonlinearity_improves_on_the_linear_model():
    bench = Bench.random(23)
    session, _ = simulate_session(23, bench=bench)
    data = _held_out(bench, 80, 1)
    full = _max_errors(solve(session), *data)
    lin = _max_errors(solve(session, SolveOptions(nonlinearity=False)), *data)
    assert full[0] < lin[0] / 2 and full[1] < lin[1]


def _misplace(session, pid, **changes):
    p = session.position(pid)
    session.put(Position(**{**p.__dict__, **changes}))


def test_a_position_at_the_wrong_toolface_mark_is_named():
    bench = Bench.random(24)
    session, _ = simulate_session(24, bench=bench)
    # the operator set A1-3 at toolface mark 180° instead of 90°: take its frames from A2-3
    _misplace(session, "A1-3", samples=session.position("A2-3").samples.copy())
    cal = solve(session)
    assert not cal.accepted
    assert any("A1-3" in f.positions and "A1-3" in f.message for f in cal.gate_failures)
    assert [r for r in cal.fit.positions if r.id == "A1-3"][0].suspect


def test_a_position_at_the_wrong_limb_azimuth_is_named():
    bench = Bench.random(25)
    session, _ = simulate_session(25, bench=bench)
    p = session.position("M-13")
    _misplace(session, "M-13", reference={**p.reference, "azimuth_deg": p.reference["azimuth_deg"] + 90.0})
    cal = solve(session)
    assert not cal.accepted
    assert [f.positions for f in cal.gate_failures] == [("M-13",)]
    assert "azimuth" in cal.gate_failures[0].message


def test_a_session_where_the_probe_never_moved_cannot_be_calibrated():
    session, _ = simulate_session(26)
    still = session.positions[0].samples
    for p in list(session.positions):
        _misplace(session, p.id, samples=still.copy())
    with pytest.raises(SolveError) as info:
        solve(session)  # no RuntimeWarning on the way (pyproject: an error from app code)
    assert info.value.code == "no_start" and "do the positions span the sensor axes?" in str(info.value)


def test_cancel_stops_the_solver():
    session, _ = simulate_session(27)
    calls = []

    def cancel():
        calls.append(1)
        return len(calls) > 20

    with pytest.raises(SolveCancelled):
        solve(session, cancel=cancel)


def test_paper_gradient_baseline_runs_and_calibrates(monkeypatch):
    from app.core.solver import gradient

    monkeypatch.setattr(gradient, "Q_CHOICES", (1e-3,))
    monkeypatch.setattr(gradient, "NL_LIMITS", (300,))
    monkeypatch.setattr(gradient, "LINEAR_ITER", 1500)
    monkeypatch.setattr(gradient, "MAG_ITER", (400, 400))
    bench = Bench.random(28)
    session, _ = simulate_session(28, bench=bench)
    cal = solve(session, SolveOptions(solver="gradient"))
    assert cal.method.name == "paper-gradient" and cal.method.accelerometer.form == "paper"
    assert cal.uncertainty is None  # the baseline has no covariance: no uncertainty, deliberately
    ez, ea, _ = _max_errors(cal, *_held_out(bench, 60, 2))
    assert ez < 0.5 and ea < 10  # far from ours, but a calibration (uncalibrated is ~2° / ~20°)
