"""The temperature coefficients held within the probe model's stated spread (solver/tprior.py):
in the fit, in the coupled refinement's Jacobian and in the uncertainty budget."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from app.core import angles as ang
from app.core import probe_model
from app.core.model import Layout, apply_batch
from app.core.simulate import Bench, random_attitudes, simulate_session
from app.core.solver import SolveOptions, accel, joint, lsq, mag, select, solve, tprior
from app.core.solver.data import prepare
from app.core.solver.jacobian import joint_jacobian
from app.core.solver.params import N_STAND
from app.core.solver.select import Candidate

#: a drifting-family probe (board +6 °C over the session) whose accelerometer terms the
#: F-test alone keeps (p < 1e-3) and one where it does not (p = 0.023), though they pay
#: (105 was that one, p = 0.002, until the accelerometer's slope-jump term was held,
#: select.ACCEL_SLOPE_JUMP_RIDGE: its fit without the terms got better, p = 6e-4)
SEED = 104
BORDERLINE = 115
SHIPPED = probe_model.load_profile("SIM-33")
WITHOUT = dataclasses.replace(SHIPPED, temperature=None)


def _solved(seed: int):
    bench = Bench.random(seed, "drifting")
    session, _ = simulate_session(seed, bench=bench)
    return (
        bench,
        session,
        solve(session, SolveOptions(probe_profile=SHIPPED)),
        solve(session, SolveOptions(probe_profile=WITHOUT)),
    )


@pytest.fixture(scope="module")
def warming():
    return _solved(SEED)


@pytest.fixture(scope="module")
def borderline():
    return _solved(BORDERLINE)


def _held_out(bench: Bench, seed: int, n: int = 200):
    """Frames at attitudes no position had, captured after the session: a warmer board."""
    att = random_attitudes(np.random.default_rng(10_000 + seed), n)
    raw, temp, gt, bt = [], [], [], []
    for k, c in enumerate(att):
        t = 48 * 60.0 + 600.0 + 15.0 * k
        w = bench.capture(c, t)
        raw.append(w[:, :6].mean(0))
        temp.append(float(w[:, 6].mean()))
        g, b = bench.true_vectors(c, t)
        gt.append(g)
        bt.append(b)
    return np.array(raw), np.array(temp), np.array(gt), np.array(bt)


def _max_errors(cal, raw, temp, gt, bt) -> np.ndarray:
    got = np.array(ang.angles(*cal.vectors(raw, temp)))
    want = np.array(ang.angles(gt, bt))
    e = np.abs(ang.wrap180(got - want))
    return np.nanmax(e, axis=1)  # zenith, azimuth, toolface


def test_a_borderline_term_held_by_the_prior_improves_the_angles_of_a_warmer_board(borderline):
    bench, _, with_prior, without = borderline
    # the F-test alone drops the accelerometer terms; held by the prior they are kept
    p_a = next(t.p_value for tri, t in without.method.selection.temperature if tri == "accelerometer" and t.p_value)
    assert select.TEMPERATURE_P <= p_a < select.TEMPERATURE_P_PRIOR
    assert not without.accel.layout.n_temp and with_prior.accel.layout.n_temp
    assert with_prior.method.coupled_refinement == without.method.coupled_refinement  # the terms differ, not the step
    raw, temp, gt, bt = _held_out(bench, BORDERLINE)
    assert temp.min() > with_prior.reference_temperature_c + 2.0  # warmer than the session's mean
    e_with, e_without = _max_errors(with_prior, raw, temp, gt, bt), _max_errors(without, raw, temp, gt, bt)
    # measured: zenith 0.0136° without the prior, 0.0094° with it; azimuth 0.065° and 0.055°;
    # toolface 0.030° and 0.022°
    assert e_with[2] < 0.8 * e_without[2], (e_with, e_without)
    assert e_with[0] < 0.8 * e_without[0] and e_with[1] < e_without[1], (e_with, e_without)
    # held within the class's spread
    spread = SHIPPED.temperature["accelerometer"]
    assert np.all(np.abs(with_prior.accel.scale_per_c) < 1.5 * spread.scale_ppm_per_c * 1e-6)


def test_the_calibration_records_the_spread_it_was_held_within(warming):
    _, _, with_prior, without = warming
    rec = with_prior.to_json()["method"]["probe_model_profile"]["temperature"]
    assert rec == {k: v.to_json() for k, v in SHIPPED.temperature.items()}
    assert "temperature" not in without.to_json()["method"]["probe_model_profile"]
    back = type(with_prior).from_json(with_prior.to_json())
    assert back.method.probe_model == with_prior.method.probe_model


def test_the_budget_states_the_posterior_narrower_than_the_fit_alone_and_than_the_prior(warming):
    _, _, with_prior, without = warming

    def sd(cal, name):
        b = cal.uncertainty
        i = b.parameters.index(name)
        return float(np.sqrt(b.covariance[i, i]))

    for triad, spread in (("accelerometer", SHIPPED.temperature["accelerometer"]),):
        for a in "xyz":
            s_with, s_without = sd(with_prior, f"{triad}.scale_per_c.{a}"), sd(without, f"{triad}.scale_per_c.{a}")
            assert s_with < s_without, (a, s_with, s_without)
            # never below what the positions and the class's spread together allow
            both = 1.0 / np.sqrt(1.0 / s_without**2 + 1.0 / (spread.scale_ppm_per_c * 1e-6) ** 2)
            assert s_with >= 0.9 * both, (a, s_with, both)
    # the shares still make up the expanded uncertainty (no component lost or counted twice)
    comps = with_prior.uncertainty.components
    for angle in ("zenith", "azimuth", "toolface"):
        total = np.sqrt(sum(c["contribution_deg"][angle] ** 2 for c in comps))
        u = with_prior.uncertainty.summary[f"{angle}_deg"]["U_rms"] / with_prior.uncertainty.k
        assert total == pytest.approx(u, rel=0.1), angle


def test_the_joint_jacobian_carries_the_prior_rows():
    """The coupled refinement's residuals with both triads' prior rows, against finite differences."""
    bench = Bench.random(SEED, "drifting")
    d = dataclasses.replace(prepare(simulate_session(SEED, bench=bench)[0]), time_h=None)
    x_init = accel.initial_solution(d)
    d = dataclasses.replace(
        d, temp_prior_a=tprior.prior(d, x_init[3:6], SHIPPED.temperature["accelerometer"], "accelerometer")
    )
    ca = Candidate(Layout("own-sign", 3, "bias+scale"), 0.03)
    cm = Candidate(Layout("own-sign", 2, "bias+scale"), 0.01)
    xa = accel.split(select.fit_accel(d, ca, x_init)[0], ca.layout)[0][0]
    g = apply_batch(xa, d.ra, ca.layout, d.dtemp)[0]
    band, cd = mag.band_mask(g), np.cos(np.radians(70.0))
    m0 = mag.initial(d, g, 70.0)
    d = dataclasses.replace(
        d, temp_prior_m=tprior.prior(d, m0[3:6], SHIPPED.temperature["magnetometer"], "magnetometer")
    )
    xm = select.fit_mag(d, g, cm, m0, band, cd)[0]
    x = np.concatenate([xa, xm])
    jac, groups, _ = joint_jacobian(x, d, ca.layout, ca.ridge, cm.layout, cm.ridge, band, cd)
    assert groups.count("temperature_prior_a") == 6 and groups.count("temperature_prior_m") == 6
    step = np.concatenate([accel.steps(ca.layout, xa), mag.steps(cm.layout, xm)])
    r = lambda q: joint.residuals(q, d, ca, cm, band, cd, fixed_stand=np.zeros(N_STAND))  # noqa: E731
    fd = lsq.jacobian(r, x, step)
    assert jac.shape == fd.shape
    assert np.abs(jac - fd).max() <= 1e-5 * np.abs(fd).max()
    # a prior row is the coefficient over its stated σ, times one position's σ
    k = groups.index("temperature_prior_a") + 3  # the x axis's scale coefficient
    assert jac[k].max() == pytest.approx(d.temp_prior_a.row_sigma / 30e-6)


def test_a_profile_without_the_section_fits_as_before(warming):
    """No prior: the F-test alone, at its strict level, and no prior rows anywhere."""
    _, session, _, without = warming
    d = prepare(session)
    assert d.temp_prior_a is None and d.temp_prior_m is None
    assert tprior.prior(d, np.full(3, 16000.0), None, "accelerometer") is None
    tried = [t for _, t in without.method.selection.temperature if t.p_value is not None]
    kept = [without.accel.layout.n_temp > 0, without.mag.layout.n_temp > 0]
    assert [t.p_value < select.TEMPERATURE_P for t in tried] == kept
