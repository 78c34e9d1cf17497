"""Coupled refinement (method.md note 7): both triads, Δα and δ in one least-squares fit.

The two-step solution fixes gravity before the magnetometers see it; here the azimuth,
dip and total-field conditions also pull on the accelerometer coefficients. It starts
from the two-step solution with bounded steps (a few LM evaluations) and is kept only
where cross-validation says it predicts held-out positions better.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ..model import apply_batch
from . import accel, lsq, mag
from .data import SolveData
from .params import JointSlices
from .select import Candidate, folds


def residuals(p: np.ndarray, d: SolveData, ca: Candidate, cm: Candidate, band: np.ndarray, cos_dip0: float,
              mag_weight: float = 1.0) -> np.ndarray:
    p = np.atleast_2d(p)
    js = JointSlices.of(ca.layout, cm.layout)
    g = apply_batch(p[:, js.accel.all], d.ra, ca.layout)
    ra = accel.residuals_from_vectors(g, d)
    rm = mag.residuals(p[:, js.mag_vector], g, d, cm.layout, band, cos_dip0) * mag_weight
    parts = [ra, rm]
    if ca.layout.n_terms:
        parts.append(ca.ridge * p[:, js.accel.nonlinearity])
    if cm.layout.n_terms:
        parts.append(cm.ridge * p[:, js.mag.triad.nonlinearity])
    return np.concatenate(parts, 1)


def fit(d: SolveData, ca: Candidate, cm: Candidate, xa: np.ndarray, xm: np.ndarray, band: np.ndarray,
        cos_dip0: float, cancel: Callable[[], bool] | None = None, max_nfev: int = 60
        ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    js = JointSlices.of(ca.layout, cm.layout)
    x0 = js.pack(xa, xm)
    step = js.pack(accel.steps(ca.layout, xa), mag.steps(cm.layout, xm))
    x, r, j = lsq.fit(lambda p: residuals(p, d, ca, cm, band, cos_dip0), x0, step, cancel, max_nfev)
    return x[js.accel.all], x[js.mag_vector], r, j


def heldout_scores(d: SolveData, ca: Candidate, cm: Candidate, xa: np.ndarray, xm: np.ndarray,
                   cos_dip0: float, cancel: Callable[[], bool] | None = None) -> tuple[float, float]:
    """RMS of held-out accel + mag residuals without and with the coupled step.

    Both are scored on the same folds; the coupled fit of a fold starts from that fold's
    two-step fit, so the comparison isolates what the coupling adds.
    """
    from .select import fit_accel, fit_mag

    two, coupled = [], []
    for held in folds(d.n, seed=1):
        tr, te = d.subset(~held), d.subset(held)
        a, _, _ = fit_accel(tr, ca, xa, cancel, max_nfev=40)
        g = apply_batch(a, tr.ra, ca.layout)[0]
        band = mag.band_mask(g)
        m, _, _ = fit_mag(tr, g, cm, xm, band, cos_dip0, cancel, max_nfev=40)
        ja, jm, _, _ = fit(tr, ca, cm, a, m, band, cos_dip0, cancel, max_nfev=30)
        for (pa, pm), out in (((a, m), two), ((ja, jm), coupled)):
            gt = apply_batch(pa, te.ra, ca.layout)
            ra = accel.residuals_from_vectors(gt, te)[0]
            rm = mag.residuals(pm[None], gt, te, cm.layout, mag.band_mask(gt[0]), cos_dip0)[0]
            out.append(np.concatenate([ra, rm]))
    rms = lambda e: float(np.sqrt(np.mean(np.concatenate(e) ** 2)))  # noqa: E731
    return rms(two), rms(coupled)
