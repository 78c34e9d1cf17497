"""The fits' Levenberg–Marquardt (lsq.levenberg_marquardt) reaches the optimum scipy's
trust-region method reaches on the same problems: every candidate model of both triads, from
the start the solver gives it and, for the cross-validation folds, from the full fit."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from fit_capture import captured_fit
from scipy.optimize import least_squares

from app.core.model import apply_batch
from app.core.simulate import Bench, simulate_session
from app.core.solver import accel, lsq, mag, select
from app.core.solver.data import SolveData, prepare
from app.core.stand import load_profile


@pytest.fixture(scope="module")
def data() -> SolveData:
    session, _ = simulate_session(41, bench=Bench.random(41, "nonlinear"))
    d = prepare(session)
    x0 = accel.initial_solution(d)
    return dataclasses.replace(d, stand_weight=accel.stand_prior_weights(d, x0[3:6], load_profile()))


def _problem(monkeypatch: pytest.MonkeyPatch, call) -> tuple:
    """(residual function of x, Jacobian of x, start) that a fit hands to lsq.fit."""
    fun, x0, analytic = captured_fit(monkeypatch, call)
    return (lambda x: fun(x[None])[0]), analytic, x0


def _same_optimum(f, jac, x0: np.ndarray, max_nfev: int = 200) -> None:
    x, r, j = lsq.levenberg_marquardt(f, jac, x0, max_nfev)
    ref = least_squares(f, x0, jac=jac, method="trf", x_scale="jac", xtol=lsq.XTOL, ftol=lsq.FTOL, gtol=lsq.GTOL)
    cost, cost_ref = float(r @ r), float(ref.fun @ ref.fun)
    assert cost <= cost_ref * (1 + 1e-9)
    # each coefficient within a small part of its own standard error
    sd = np.sqrt(np.diag(lsq.covariance(ref.jac, ref.fun)))
    assert np.max(np.abs(x - ref.x) / sd) < 1e-3
    assert np.allclose(j, jac(x)) and np.allclose(r, f(x))


@pytest.mark.parametrize("cand", [c for c in select.ACCEL_CANDIDATES if c.layout.form != "printed"], ids=str)
def test_accelerometer_fits_reach_scipys_optimum(data, monkeypatch, cand):
    f, jac, x0 = _problem(monkeypatch, lambda: select.fit_accel(data, cand, accel.initial_solution(data)))
    _same_optimum(f, jac, x0)
    x_full, _, _ = select.fit_accel(data, cand, x0)
    held = select.folds(data.n)[2]
    f, jac, x0 = _problem(monkeypatch, lambda: select.fit_accel(data.subset(~held), cand, x_full, max_nfev=40))
    _same_optimum(f, jac, x0, 40)


@pytest.mark.parametrize("cand", [c for c in select.MAG_CANDIDATES if c.layout.form != "printed"], ids=str)
def test_magnetometer_fits_reach_scipys_optimum(data, monkeypatch, cand):
    ca = select.ACCEL_CANDIDATES[2]
    xa, _, _ = select.fit_accel(data, ca, accel.initial_solution(data))
    g = apply_batch(accel.split(xa, ca.layout)[0], data.ra, ca.layout)[0]
    band = mag.band_mask(g)
    cd = float(np.cos(np.radians(72.0)))
    f, jac, x0 = _problem(monkeypatch, lambda: select.fit_mag(data, g, cand, mag.initial(data, g, 72.0), band, cd))
    _same_optimum(f, jac, x0)


def test_a_fit_stops_at_max_nfev_evaluations_and_otherwise_solves_a_curved_valley():
    calls = []

    def f(x):  # Rosenbrock's valley: many damped steps from (−1.2, 1) to (1, 1)
        calls.append(1)
        return np.array([10.0 * (x[1] - x[0] ** 2), 1.0 - x[0]])

    def jac(x):
        return np.array([[-20.0 * x[0], 10.0], [-1.0, 0.0]])

    lsq.levenberg_marquardt(f, jac, np.array([-1.2, 1.0]), max_nfev=7)
    assert len(calls) == 7
    x, r, _ = lsq.levenberg_marquardt(f, jac, np.array([-1.2, 1.0]), max_nfev=200)
    assert np.allclose(x, [1.0, 1.0], atol=1e-8) and float(r @ r) < 1e-20
