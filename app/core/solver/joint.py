"""Coupled refinement (method.md note 7): both triads, Δα and δ in one least-squares fit.

The two-step solution fixes gravity before the magnetometers see it; here the azimuth,
dip and total-field conditions also pull on the accelerometer coefficients. It starts
from the two-step solution with bounded steps (a few LM evaluations) and is kept only
where cross-validation says it predicts held-out positions better.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

import numpy as np
from numpy.typing import NDArray

from ..model import apply_batch
from . import accel, fitjac, lsq, mag, tprior
from .data import SolveData
from .params import N_STAND, JointSlices, MagSlices
from .select import Candidate, folds


def slices(d: SolveData, ca: Candidate, cm: Candidate) -> JointSlices:
    """The joint vector over d: accelerometers with the stand's terms, magnetometers with the drift if d has times."""
    return JointSlices.of(ca.layout, cm.layout, fits_stand=True, fits_drift=mag.fits_drift(d))


def residuals(
    p: np.ndarray,
    d: SolveData,
    ca: Candidate,
    cm: Candidate,
    band: np.ndarray,
    cos_dip0: float,
    mag_weight: float = 1.0,
    fixed_drift: np.ndarray | None = None,
    fixed_stand: np.ndarray | None = None,
) -> np.ndarray:
    """Residuals of joint vectors. A vector carries the stand's terms unless fixed_stand is
    given, and the field's drift where d has times unless fixed_drift is given."""
    p = np.atleast_2d(p)
    js = JointSlices.of(
        ca.layout, cm.layout, fits_stand=fixed_stand is None, fits_drift=fixed_drift is None and mag.fits_drift(d)
    )
    g = apply_batch(p[:, js.accel.triad.all], d.ra, ca.layout, d.dtemp)
    stand = p[:, js.accel.stand] if fixed_stand is None else np.atleast_2d(fixed_stand)
    ra = accel.residuals_from_vectors(g, d, stand)
    rm = (
        mag.residuals(p[:, js.mag_vector], g, d, cm.layout, band, cos_dip0, fixed_drift, accel.sweep_tilt(stand))
        * mag_weight
    )
    parts = [ra, rm]
    if fixed_stand is None:
        parts.append(accel.stand_prior_rows(stand, d))
    if ca.layout.n_terms:
        parts.append(ca.ridges * p[:, js.accel.triad.nonlinearity])
    if cm.layout.n_terms:
        parts.append(cm.ridges * p[:, js.mag.triad.nonlinearity])
    parts.append(tprior.rows(p, js.accel.triad.temperature, ca.layout, d.temp_prior_a))
    parts.append(tprior.rows(p, js.mag.triad.temperature, cm.layout, d.temp_prior_m))
    return np.concatenate(parts, 1)


def core_vector(ca: Candidate, cm: Candidate, xa: np.ndarray, xm: np.ndarray) -> np.ndarray:
    """[accelerometer triad, magnetometer triad, Δα, δ]: the calibration's own terms, without
    the stand's and the drift's (JointSlices.of(ca.layout, cm.layout))."""
    tri_a, _ = accel.split(xa, ca.layout)
    sm = mag.of_vector(cm.layout, xm)
    return np.concatenate([tri_a[0], xm[sm.triad.all], xm[sm.angles]])


def fixed_terms(ca: Candidate, cm: Candidate, xa: np.ndarray, xm: np.ndarray) -> dict[str, np.ndarray | None]:
    """The stand's terms and the drift of a solution, as residuals(..., **fixed) takes them
    for its core_vector."""
    _, stand = accel.split(xa, ca.layout)
    sm = mag.of_vector(cm.layout, xm)
    return {
        "fixed_stand": np.zeros(N_STAND) if stand is None else stand[0],
        "fixed_drift": xm[sm.drift] if sm.fits_drift else None,
    }


def fit(
    d: SolveData,
    ca: Candidate,
    cm: Candidate,
    xa: np.ndarray,
    xm: np.ndarray,
    band: np.ndarray,
    cos_dip0: float,
    cancel: Callable[[], bool] | None = None,
    max_nfev: int = 60,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Both triads together from the two-step solution (xa with the stand's terms, xm of any layout).

    The field's drift, where xm carries it, is held at its two-step value: free here it is
    confounded with the accelerometer terms (stage 2's zenith groups follow one another in
    time). Returns the refined xa, xm (same layouts as given), residuals and Jacobian.
    """
    sm = mag.of_vector(cm.layout, xm)
    fixed = xm[sm.drift] if sm.fits_drift else None
    xm_free = np.concatenate([xm[sm.triad.all], xm[sm.angles]]) if fixed is not None else xm
    js = JointSlices.of(ca.layout, cm.layout, fits_stand=True, fits_drift=False)
    x0 = js.pack(xa, xm_free)
    step = js.pack(accel.steps(ca.layout, xa), mag.steps(cm.layout, xm_free))
    x, r, j = lsq.fit(
        lambda p: residuals(p, d, ca, cm, band, cos_dip0, fixed_drift=fixed),
        x0,
        step,
        cancel,
        max_nfev,
        analytic=fitjac.analytic(
            lambda p: fitjac.joint_fit(p, d, ca.layout, ca.ridges, cm.layout, cm.ridges, band, cos_dip0, fixed),
            ca.layout,
            cm.layout,
        ),
    )
    xm_out = x[js.mag_vector]
    if fixed is not None:
        ms = MagSlices.of(cm.layout)
        xm_out = sm.pack(xm_out[ms.triad.all], float(xm_out[ms.dalpha]), float(xm_out[ms.dip]), fixed)
    return x[js.accel.all], xm_out, r, j


def heldout_scores(
    d: SolveData,
    ca: Candidate,
    cm: Candidate,
    xa: np.ndarray,
    xm: np.ndarray,
    cos_dip0: float,
    cancel: Callable[[], bool] | None = None,
) -> tuple[float, float]:
    """RMS of held-out accel + mag residuals without and with the coupled step.

    Both are scored on the same folds; the coupled fit of a fold starts from that fold's
    two-step fit, so the comparison isolates what the coupling adds.
    """
    from .select import fit_accel, fit_mag

    two: list[NDArray[np.float64]] = []
    coupled: list[NDArray[np.float64]] = []
    for held in folds(d.n, seed=1):
        tr, te = d.subset(~held), d.subset(held)
        a, _, _ = fit_accel(tr, ca, xa, cancel, max_nfev=40)
        st_a = accel.split(a, ca.layout)[1]
        if st_a is not None:
            tr = replace(tr, sweep_tilt=float(accel.sweep_tilt(st_a)[0]))
        g = apply_batch(accel.split(a, ca.layout)[0], tr.ra, ca.layout, tr.dtemp)[0]
        band = mag.band_mask(g)
        m, _, _ = fit_mag(tr, g, cm, xm, band, cos_dip0, cancel, max_nfev=40)
        ja, jm, _, _ = fit(tr, ca, cm, a, m, band, cos_dip0, cancel, max_nfev=30)
        for (pa, pm), out in (((a, m), two), ((ja, jm), coupled)):
            tri, stand = accel.split(pa, ca.layout)
            gt = apply_batch(tri, te.ra, ca.layout, te.dtemp)
            ra = accel.residuals_from_vectors(gt, te, stand)[0]
            rm = mag.residuals(
                pm[None],
                gt,
                te,
                cm.layout,
                mag.band_mask(gt[0]),
                cos_dip0,
                sweep_tilt=None if stand is None else accel.sweep_tilt(stand),
            )[0]
            out.append(np.concatenate([ra, rm]))

    def rms(e: list[NDArray[np.float64]]) -> float:
        return float(np.sqrt(np.mean(np.concatenate(e) ** 2)))

    return rms(two), rms(coupled)
