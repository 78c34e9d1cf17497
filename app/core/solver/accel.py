"""Accelerometers: the plane conditions of eq. 3–4 as least squares on signed residuals.

Stage-1 points must lie in their rotation plane (the perpendicular projection is zero)
on the unit circle (the in-plane norm is one); stage-2 points only on the unit sphere.
Residuals are in units of g, so a perpendicular residual of 1e-4 is a 0.0057° tilt.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ..model import Layout, apply_batch
from . import lsq
from .data import PLANE_AXES, SolveData, nominal_vectors
from .params import TriadSlices


def _plane_index(d: SolveData) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    a = np.flatnonzero(d.is_a)
    ia = np.array([PLANE_AXES[int(p)][0][0] for p in d.plane[a]], int)
    ib = np.array([PLANE_AXES[int(p)][0][1] for p in d.plane[a]], int)
    ic = np.array([PLANE_AXES[int(p)][1] for p in d.plane[a]], int)
    return a, ia, ib, ic, np.flatnonzero(~d.is_a)


def residuals_from_vectors(v: np.ndarray, d: SolveData) -> np.ndarray:
    """(B, M) residuals for calibrated vectors v (B, N, 3): in-plane norm, perpendicular, |g|−1."""
    a, ia, ib, ic, m = _plane_index(d)
    va = v[:, a, :]
    r = np.arange(len(a))
    rn = np.hypot(va[:, r, ia], va[:, r, ib]) - 1.0
    rp = va[:, r, ic]
    rm = np.linalg.norm(v[:, m, :], axis=-1) - 1.0
    return np.concatenate([rn, rp, rm], axis=1)


def residual_labels(d: SolveData) -> list[tuple[str, str]]:
    """(position id, kind) of each residual, in residuals_from_vectors order."""
    a, _, _, _, m = _plane_index(d)
    return ([(d.ids[i], "norm") for i in a] + [(d.ids[i], "perp") for i in a]
            + [(d.ids[i], "norm") for i in m])


def residuals(params: np.ndarray, d: SolveData, layout: Layout) -> np.ndarray:
    return residuals_from_vectors(apply_batch(params, d.ra, layout), d)


def steps(layout: Layout, x: np.ndarray) -> np.ndarray:
    sl = TriadSlices(layout)
    s = np.full(sl.size, 1e-7)
    s[sl.bias] = 1e-3
    s[sl.scale] = np.maximum(np.abs(x[sl.scale]), 1.0) * 1e-7
    return s


def linear_from_map(bias: np.ndarray, s: np.ndarray) -> np.ndarray:
    """Linear parameters (12,) from raw ≈ bias + S·v: scale and unit-diagonal mixing M = S⁻¹·diag(s)."""
    inv = np.linalg.inv(s)
    scale = 1.0 / np.diag(inv)
    m = inv * scale[None, :]
    g = np.array([m[0, 1], m[0, 2], m[1, 0], m[1, 2], m[2, 0], m[2, 1]])
    return np.concatenate([bias, scale, g])


def map_fit(raw: np.ndarray, vec: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Least-squares raw ≈ bias + S·vec; returns (bias, S)."""
    a = np.column_stack([np.ones(len(vec)), vec])
    coef, *_ = np.linalg.lstsq(a, raw, rcond=None)
    return coef[0], coef[1:].T


def initial(d: SolveData) -> np.ndarray:
    """The paper's start: bias and scale from the extreme points (j = 0, 2, 4, 6), mixing 0.

    Where a plane lacks an extreme point, a linear fit to the plan's nominal attitudes
    stands in (the operator's few degrees do not matter for a start).
    """
    g_nom, _ = nominal_vectors(d, 72.0)
    bias, scale = np.zeros(3), np.zeros(3)
    a = d.is_a
    for ax in range(3):
        pos = a & (g_nom[:, ax] > 0.9)
        neg = a & (g_nom[:, ax] < -0.9)
        if not pos.any() or not neg.any():
            b, s = map_fit(d.ra[a], g_nom[a])
            return linear_from_map(b, s)
        hi, lo = d.ra[pos, ax].mean(), d.ra[neg, ax].mean()
        bias[ax], scale[ax] = (hi + lo) / 2, (hi - lo) / 2
    return np.concatenate([bias, scale, np.zeros(6)])


def initial_solution(d: SolveData, cancel: Callable[[], bool] | None = None) -> np.ndarray:
    """Eq. 1 in its well-posed form: |v| = 1 at the stage-1 points, linear terms only."""
    x0 = initial(d)
    a = d.is_a
    ra = d.ra[a]
    lay = Layout()

    def fun(p: np.ndarray) -> np.ndarray:
        return np.linalg.norm(apply_batch(p, ra, lay), axis=-1) - 1.0

    x, _, _ = lsq.fit(fun, x0, steps(lay, x0), cancel)
    return x
