"""The fits' analytic Jacobians (solver/fitjac.py) against central differences of the very
residual functions the fits minimise, for every candidate model, with and without the
stand's terms, the field's drift, temperature terms and the sweep axis's tilt.

A wrong column would not fail a fit loudly: the fit would stop at a point where the wrong
gradient vanishes, a little off the optimum. So each column is compared here, at the start
the fit is given and at a point away from it."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from fit_capture import captured_fit

from app.core import probe_model
from app.core.model import apply_batch
from app.core.simulate import Bench, simulate_session
from app.core.solver import accel, joint, mag, select, tprior
from app.core.solver.data import SolveData, prepare
from app.core.stand import load_profile


def _data(family: str, seed: int, drift: bool) -> SolveData:
    session, _ = simulate_session(seed, bench=Bench.random(seed, family))
    d = prepare(session)
    x0 = accel.initial_solution(d)
    d = dataclasses.replace(d, stand_weight=accel.stand_prior_weights(d, x0[3:6], load_profile()))
    if family == "drifting":  # the temperature coefficients held by the probe model's prior (tprior.py)
        spread = probe_model.load_profile("SIM-33").temperature
        assert spread is not None
        d = dataclasses.replace(
            d,
            temp_prior_a=tprior.prior(d, x0[3:6], spread["accelerometer"], "accelerometer"),
            temp_prior_m=tprior.prior(d, np.full(3, 20000.0), spread["magnetometer"], "magnetometer"),
        )
    return d if drift else dataclasses.replace(d, time_h=None, ver_time_h=None)


@pytest.fixture(scope="module")
def sessions() -> dict[str, SolveData]:
    return {
        "standard": _data("standard", 31, drift=False),
        "drifting": _data("drifting", 32, drift=True),  # times, and a warming board
    }


def _smooth(analytic, *layouts) -> bool:
    """Whether the fit has an analytic Jacobian to check: every model but the printed form's
    (fitjac.py), which keeps the finite differences its fits were made with."""
    printed = any(lay.form == "printed" for lay in layouts)
    assert (analytic is None) == printed, "printed: finite differences; the others: analytic"
    return not printed


def _central(fun, x: np.ndarray, step: np.ndarray) -> np.ndarray:
    n = len(x)
    f = fun(np.vstack([x + np.diag(step), x - np.diag(step)]))
    return ((f[:n] - f[n:]) / (2.0 * step[:, None])).T


def _differences(fun, x: np.ndarray, step: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(central differences (M, P), where they are no derivative (M, P)). The printed form
    switches its half-space by a step (model.py): where a frame's switching axis is within a
    step of zero, the difference over one step and over ten disagree far beyond their O(h²)
    error, and there is no derivative to compare with."""
    c1, c10 = _central(fun, x, step), _central(fun, x, 10.0 * step)
    scale = np.maximum(np.abs(c1).max(axis=0), 1e-12)
    return c1, np.abs(c1 - c10) > 1e-6 * scale


def _compare(fun, analytic, x: np.ndarray, step: np.ndarray) -> None:
    ja, (jn, jump) = analytic(x), _differences(fun, x, step)
    assert ja.shape == jn.shape
    assert jump.any(axis=1).mean() <= 0.04, "a switch in more rows than a few frames have"
    # per column, against the column's size (biases in counts beside unit coefficients)
    scale = np.maximum(np.abs(jn).max(axis=0), 1e-12)
    err = np.where(jump, 0.0, np.abs(ja - jn)).max(axis=0) / scale
    assert err.max() < 2e-5, f"columns {np.flatnonzero(err >= 2e-5).tolist()} off by {err.max():.2e}"


def _away(x: np.ndarray, step: np.ndarray, seed: int) -> np.ndarray:
    """A point off the start, by some hundreds of steps in every coefficient."""
    return x + np.random.default_rng(seed).normal(0.0, 300.0, len(x)) * step


@pytest.mark.parametrize("name", ["standard", "drifting"])
@pytest.mark.parametrize("cand", select.ACCEL_CANDIDATES, ids=lambda c: c.describe())
def test_accelerometer_fit_jacobian_matches_central_differences(sessions, monkeypatch, name, cand):
    d = sessions[name]
    if name == "drifting":
        cand = select.with_temperature(cand, "bias+scale")
    x_init = accel.initial_solution(d)
    fun, x0, analytic = captured_fit(monkeypatch, lambda: select.fit_accel(d, cand, x_init))
    if not _smooth(analytic, cand.layout):
        return
    step = accel.steps(cand.layout, x0)
    x0[-4:] = [2e-4, -3e-4, 1e-4, 5e-4]  # stand terms away from zero: β couples x into y
    for x in (x0, _away(x0, accel.steps(cand.layout, x0), 1)):
        _compare(fun, analytic, x, step)


def _gravity(d: SolveData) -> np.ndarray:
    xa, _, _ = select.fit_accel(d, select.ACCEL_CANDIDATES[1], accel.initial_solution(d))
    return apply_batch(accel.split(xa, select.ACCEL_CANDIDATES[1].layout)[0], d.ra, select.ACCEL_CANDIDATES[1].layout)[
        0
    ]


@pytest.mark.parametrize("name", ["standard", "drifting"])
@pytest.mark.parametrize("cand", select.MAG_CANDIDATES, ids=lambda c: c.describe())
def test_magnetometer_fit_jacobian_matches_central_differences(sessions, monkeypatch, name, cand):
    d = dataclasses.replace(sessions[name], sweep_tilt=4e-4)
    if name == "drifting":
        cand = select.with_temperature(cand, "bias+scale")
    g = _gravity(d)
    band = mag.band_mask(g)
    cd = float(np.cos(np.radians(72.0)))
    fun, x0, analytic = captured_fit(monkeypatch, lambda: select.fit_mag(d, g, cand, mag.initial(d, g, 72.0), band, cd))
    if not _smooth(analytic, cand.layout):
        return
    assert mag.of_vector(cand.layout, x0).fits_drift == (name == "drifting")
    step = mag.steps(cand.layout, x0)
    for x in (x0, _away(x0, mag.steps(cand.layout, x0), 2)):
        _compare(fun, analytic, x, step)


@pytest.mark.parametrize("name", ["standard", "drifting"])
@pytest.mark.parametrize(
    "ca,cm",
    [
        (select.ACCEL_CANDIDATES[0], select.MAG_CANDIDATES[0]),
        (select.ACCEL_CANDIDATES[3], select.MAG_CANDIDATES[2]),
        (select.ACCEL_CANDIDATES[4], select.MAG_CANDIDATES[4]),
        (select.ACCEL_CANDIDATES[5], select.MAG_CANDIDATES[1]),
    ],
    ids=lambda c: c.describe(),
)
def test_coupled_fit_jacobian_matches_central_differences(sessions, monkeypatch, name, ca, cm):
    """The coupled fit's magnetometer rows depend on gravity (azimuth, dip) and on the
    sweep axis's tilt, which turns the limb azimuths (mag.sweep_shift_deg)."""
    d = sessions[name]
    if name == "drifting":  # temperature terms and their prior rows in both triads
        ca, cm = select.with_temperature(ca, "bias+scale"), select.with_temperature(cm, "bias+scale")
    xa, _, _ = select.fit_accel(d, ca, accel.initial_solution(d))
    xa[-3:-1] = [6e-4, 5e-4]  # a sweep tilt of ~0.03°: the limb azimuths turn with it
    g = apply_batch(accel.split(xa, ca.layout)[0], d.ra, ca.layout, d.dtemp)[0]
    band = mag.band_mask(g)
    cd = float(np.cos(np.radians(72.0)))
    xm, _, _ = select.fit_mag(d, g, cm, mag.initial(d, g, 72.0), band, cd)
    fun, x0, analytic = captured_fit(monkeypatch, lambda: joint.fit(d, ca, cm, xa, xm, band, cd))
    if not _smooth(analytic, ca.layout, cm.layout):
        return
    step = np.concatenate([accel.steps(ca.layout, xa), mag.steps(cm.layout, x0[len(xa) :])])
    for x in (x0, _away(x0, step, 3)):
        _compare(fun, analytic, x, step)
