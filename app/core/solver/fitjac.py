"""Analytic Jacobians of the fits' own residuals, row for row as the fits build them.

The fits (select.fit_accel, select.fit_mag, joint.fit) minimise residuals that are smooth
functions of the coefficients through the calibrated vectors (jacobian.model_jacobian), so
their derivatives follow by the chain rule. Finite differences took (P + 1) evaluations of
the residuals per iteration — over a third of a solve's time; these take one pass. The
stand's terms, the field's drift, Δα, δ and the sweep axis's tilt in the limb azimuths are
all written out; tests/core/test_fit_jacobians.py checks every function against central
differences of the residuals it differentiates.

Not for the printed form: its half-space switches by a step (model.py), so its analytic
derivative ignores the jump where a frame lies within a finite-difference step of the
switch, and the fit would take another path than the finite differences do — measured: the
held-out RMS of the printed accelerometer candidate moved by up to 67 % on seeds 101–103.
Its fits keep the finite differences and give what they gave.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ..model import Layout
from . import accel, mag, tprior
from .data import SolveData, azimuth_reference
from .jacobian import DEG, azimuth_grad, dip_grad, model_jacobian
from .params import N_STAND, AccelSlices, JointSlices


def _accel_rows(v: np.ndarray, jv: np.ndarray, stand: np.ndarray, d: SolveData) -> tuple[np.ndarray, np.ndarray]:
    """(∂r/∂triad (M, Pt), ∂r/∂stand (M, N_STAND)) of accel.residuals_from_vectors' rows."""
    a, ia, ib, ic, m = d.plane_rows
    k = np.arange(len(a))
    va, ja = v[a], jv[a]
    hyp = np.hypot(va[k, ia], va[k, ib])
    on = (d.plane[a] > 0).astype(float)
    rn = (va[k, ia] / hyp)[:, None] * ja[k, ia] + (va[k, ib] / hyp)[:, None] * ja[k, ib]
    rp = ja[k, ic] + (stand[3] * on)[:, None] * ja[k, ia]
    vm = v[m]
    rm = np.sum((vm / np.linalg.norm(vm, axis=1)[:, None])[:, :, None] * jv[m], axis=1)
    st = np.zeros((2 * len(a) + len(m), N_STAND))
    st[len(a) + k, d.plane[a].astype(int)] = -1.0
    st[len(a) + k, 3] = va[k, ia] * on
    return np.concatenate([rn, rp, rm], 0), st


def _prior_block(d: SolveData) -> np.ndarray:
    """∂(accel.stand_prior_rows)/∂stand (rows, N_STAND): the rows are linear in the terms."""
    return accel.stand_prior_rows(np.eye(N_STAND), d).T


def accel_fit(x: np.ndarray, d: SolveData, layout: Layout, ridge: float | np.ndarray) -> np.ndarray:
    """∂r/∂x (M, P) of select.fit_accel's residuals: plane conditions, stand prior, ridge,
    temperature prior."""
    sl = AccelSlices.of(layout)
    v, jv = model_jacobian(x[sl.triad.all], d.ra, layout, d.dtemp)
    tri, st = _accel_rows(v, jv, x[sl.stand], d)
    prior = _prior_block(d)
    nr = 3 * layout.n_terms
    tp = tprior.jacobian(layout, d.temp_prior_a)
    out = np.zeros((len(tri) + len(prior) + nr + len(tp), sl.size))
    out[: len(tri), sl.triad.all] = tri
    out[: len(tri), sl.stand] = st
    out[len(tri) : len(tri) + len(prior), sl.stand] = prior
    if nr:
        out[len(tri) + len(prior) + np.arange(nr), sl.triad.nonlinearity.start + np.arange(nr)] = ridge
    if len(tp):
        out[len(tri) + len(prior) + nr :, sl.triad.temperature] = tp
    return out


def _mag_rows(
    b: np.ndarray,
    jb: np.ndarray,
    g: np.ndarray,
    d: SolveData,
    band: np.ndarray,
    cos_dip0: float,
    dip: float,
    drift: np.ndarray | None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Of mag.residuals_from_vectors' rows [azimuth (band), total, dip] at fixed g:
    (∂r/∂triad, ∂r/∂[Δα, δ] (M, 2), ∂r/∂drift (M, 3)); the drift's columns are zero where
    the rates are not fitted (drift None)."""
    f = cos_dip0 / DEG
    bi = np.flatnonzero(band)
    _, dab = azimuth_grad(g[bi], b[bi])
    r_az = f * np.sum(dab[:, :, None] * jb[bi], axis=1)
    r_tot = np.sum((b / np.linalg.norm(b, axis=1)[:, None])[:, :, None] * jb, axis=1)
    _, ddb = dip_grad(g, b)
    r_dip = np.sum(ddb[:, :, None] * jb, axis=1)
    n, nb = len(b), len(bi)
    ang = np.zeros((nb + 2 * n, 2))
    rates = np.zeros((nb + 2 * n, 3))
    h = d.time_h if drift is not None and d.time_h is not None else None
    dp = dip + (0.0 if h is None or drift is None else float(drift[1]) * h)
    ang[:nb, 0] = -f
    ang[nb + n :, 1] = -np.cos(np.radians(dp)) / DEG
    if h is not None:
        rates[:nb, 0] = -f * h[bi]
        rates[nb : nb + n, 2] = -h
        rates[nb + n :, 1] = -np.cos(np.radians(dp)) / DEG * h
    return np.concatenate([r_az, r_tot, r_dip], 0), ang, rates


def mag_fit(
    x: np.ndarray,
    g: np.ndarray,
    d: SolveData,
    layout: Layout,
    ridge: float | np.ndarray,
    band: np.ndarray,
    cos_dip0: float,
) -> np.ndarray:
    """∂r/∂x (M, P) of select.fit_mag's residuals at the given gravity g (N, 3)."""
    sl = mag.of_vector(layout, x)
    b, jb = model_jacobian(x[sl.triad.all], d.rm, layout, d.dtemp)
    drift = x[sl.drift] if sl.fits_drift else None
    tri, ang, rates = _mag_rows(b, jb, g, d, band, cos_dip0, float(x[sl.dip]), drift)
    nr = 3 * layout.n_terms
    tp = tprior.jacobian(layout, d.temp_prior_m)
    out = np.zeros((len(tri) + nr + len(tp), sl.size))
    out[: len(tri), sl.triad.all] = tri
    out[: len(tri), sl.angles] = ang
    if sl.fits_drift:
        out[: len(tri), sl.drift] = rates
    if nr:
        out[len(tri) + np.arange(nr), sl.triad.nonlinearity.start + np.arange(nr)] = ridge
    if len(tp):
        out[len(tri) + nr :, sl.triad.temperature] = tp
    return out


def joint_fit(
    x: np.ndarray,
    d: SolveData,
    la: Layout,
    ridge_a: float | np.ndarray,
    lm: Layout,
    ridge_m: float | np.ndarray,
    band: np.ndarray,
    cos_dip0: float,
    fixed_drift: np.ndarray | None = None,
) -> np.ndarray:
    """∂r/∂x (M, P) of joint.residuals with the stand's terms in the vector (mag_weight 1):
    the accelerometer rows, the magnetometer rows at the accelerometers' gravity (which the
    azimuth, the dip and the sweep tilt's turn of the limb azimuths depend on), the stand
    prior, both ridges and both triads' temperature priors."""
    js = JointSlices.of(la, lm, fits_stand=True, fits_drift=fixed_drift is None and mag.fits_drift(d))
    g, jg = model_jacobian(x[js.accel.triad.all], d.ra, la, d.dtemp)
    b, jb = model_jacobian(x[js.mag.triad.all], d.rm, lm, d.dtemp)
    stand = x[js.accel.stand]
    tri_a, st_a = _accel_rows(g, jg, stand, d)
    ms = js.mag
    drift = x[ms.drift] if ms.fits_drift else fixed_drift
    tri_m, ang, rates = _mag_rows(b, jb, g, d, band, cos_dip0, float(x[ms.dip]), drift)
    # the magnetometer rows' dependence on gravity: azimuth and dip, and the limb azimuths'
    # sweep shift −tilt·sign·cot I (mag.sweep_shift_deg), which turns with g and the tilt
    f = cos_dip0 / DEG
    bi = np.flatnonzero(band)
    n, nb = d.n, len(bi)
    dag, _ = azimuth_grad(g[bi], b[bi])
    grad_az = dag
    st_m = np.zeros((len(tri_m), N_STAND))
    if d.sweep_sign is not None:
        gb = g[bi]
        hh = np.hypot(gb[:, 0], gb[:, 1])
        big = hh > 1e-9
        hs = np.maximum(hh, 1e-9)
        cot = gb[:, 2] / hs
        tilt = 0.5 * (stand[1] + stand[2])
        side = azimuth_reference(d, g)[1]  # d.sweep_sign, turned where past the vertical
        assert side is not None  # d.sweep_sign is not None
        sign = side[bi]
        dcot = np.zeros((nb, 3))
        dcot[:, 0] = np.where(big, -gb[:, 2] * gb[:, 0] / hs**3, 0.0)
        dcot[:, 1] = np.where(big, -gb[:, 2] * gb[:, 1] / hs**3, 0.0)
        dcot[:, 2] = 1.0 / hs
        # r_az = f·(A − ref), ref ∋ −DEG·tilt·sign·cot: ∂r/∂g gains f·DEG·tilt·sign·∂cot/∂g
        grad_az = dag + (DEG * tilt * sign)[:, None] * dcot
        st_m[:nb, 1] = st_m[:nb, 2] = f * DEG * sign * cot * 0.5
    ddg, _ = dip_grad(g, b)
    mg = np.zeros((len(tri_m), jg.shape[2]))
    mg[:nb] = f * np.sum(grad_az[:, :, None] * jg[bi], axis=1)
    mg[nb + n :] = np.sum(ddg[:, :, None] * jg, axis=1)
    prior = _prior_block(d)
    rows_a, rows_m = len(tri_a), len(tri_m)
    nra, nrm = 3 * la.n_terms, 3 * lm.n_terms
    tpa, tpm = tprior.jacobian(la, d.temp_prior_a), tprior.jacobian(lm, d.temp_prior_m)
    out = np.zeros((rows_a + rows_m + len(prior) + nra + nrm + len(tpa) + len(tpm), js.size))
    out[:rows_a, js.accel.triad.all] = tri_a
    out[:rows_a, js.accel.stand] = st_a
    m0 = rows_a
    out[m0 : m0 + rows_m, js.accel.triad.all] = mg
    out[m0 : m0 + rows_m, js.accel.stand] = st_m
    out[m0 : m0 + rows_m, js.mag.triad.all] = tri_m
    out[m0 : m0 + rows_m, ms.angles] = ang
    if ms.fits_drift:
        out[m0 : m0 + rows_m, ms.drift] = rates
    r0 = m0 + rows_m
    out[r0 : r0 + len(prior), js.accel.stand] = prior
    r0 += len(prior)
    if nra:
        out[r0 + np.arange(nra), js.accel.triad.nonlinearity.start + np.arange(nra)] = ridge_a
    if nrm:
        out[r0 + nra + np.arange(nrm), js.mag.triad.nonlinearity.start + np.arange(nrm)] = ridge_m
    r0 += nra + nrm
    if len(tpa):  # the temperature coefficients' prior rows (tprior.py)
        out[r0 : r0 + len(tpa), js.accel.triad.temperature] = tpa
    if len(tpm):
        out[r0 + len(tpa) :, js.mag.triad.temperature] = tpm
    return out


Jacobian = Callable[[np.ndarray], np.ndarray]


def analytic(jac: Jacobian, *layouts: Layout) -> Jacobian | None:
    """jac where every triad's model is smooth, None (finite differences) where one is of
    the printed form (the module's docstring)."""
    return None if any(lay.form == "printed" for lay in layouts) else jac
