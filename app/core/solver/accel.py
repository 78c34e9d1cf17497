"""Accelerometers: the plane conditions of eq. 3–4 as least squares on signed residuals.

Stage-1 points must lie in their rotation plane (the perpendicular projection is zero)
on the unit circle (the in-plane norm is one); stage-2 points only on the unit sphere.
Residuals are in units of g, so a perpendicular residual of 1e-4 is a 0.0057° tilt.

The stand itself is not perfect, and two of its errors are visible in the data, so the
fit carries them as four nuisance terms after the triad's (params.AccelSlices):

- the levelling of each plane: the quadrant's error for plane 0 and the tilt of the sweep
  axis for planes 1–2 put a constant component t_p of g on the axis that should be
  perpendicular (the other planes, where that axis sweeps ±1, fix its bias);
- the error of the 90° between the two toolface marks: with the frame taken halfway
  between the marks, plane 1's condition becomes y + β·x = 0 and plane 2's x + β·y = 0
  (β half the error; plane 0's circle fixes the x–y angle, so β is not a misalignment).

A common error of both marks is a rotation of the toolface zero and stays unobservable:
the marks define it.

Free, the levelling terms open a near-null direction of the fit: a bias of an axis, a
response bent so that the shift is undone wherever that axis is far from zero, and the
levelling offset of the plane where it is zero together leave every residual as it was —
the axis's reading about zero (the horizontal zenith, the toolface near vertical) is then
set by the ridge alone. The stand profile states how far the stand can be off, so each
term gets a prior row (stand_prior_weights): the fit estimates the stand where the data
tell it and otherwise keeps it within what the profile allows.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray

from ..model import Layout, apply_batch
from ..results import StandErrors
from ..stand import StandProfile
from . import lsq
from .data import SolveData, nominal_vectors
from .params import AccelSlices, TriadSlices


def _plane_index(d: SolveData) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    return d.plane_rows


def n_params(layout: Layout) -> int:
    """Length of an accelerometer fit vector: the triad's parameters, then the stand's."""
    return AccelSlices.of(layout).size


def residuals_from_vectors(v: np.ndarray, d: SolveData, stand: np.ndarray | None = None) -> np.ndarray:
    """(B, M) residuals for calibrated vectors v (B, N, 3): in-plane norm, perpendicular, |g|−1.

    stand (B, N_STAND), when given, holds the planes' levelling offsets and the marks' β.
    """
    a, ia, ib, ic, m = _plane_index(d)
    va = v[:, a, :]
    r = np.arange(len(a))
    rn = np.hypot(va[:, r, ia], va[:, r, ib]) - 1.0
    rp = va[:, r, ic]
    if stand is not None:
        st = np.atleast_2d(stand)
        plane = d.plane[a].astype(int)
        # plane 1: y + β·x, plane 2: x + β·y — the first in-plane axis is x resp. y
        rp = rp - st[:, plane] + st[:, 3:4] * va[:, r, ia] * (plane > 0)
    rm = np.linalg.norm(v[:, m, :], axis=-1) - 1.0
    return np.concatenate([rn, rp, rm], axis=1)


def stand_prior_weights(d: SolveData, scale: np.ndarray, profile: StandProfile) -> np.ndarray | None:
    """Weights (N_STAND,) of the stand terms' prior rows: σ of one position's mean over the
    profile's σ of the term (a MAP estimate); None where the session gives no sample noise.

    The levelling terms are sin of the tilt (≈ radians) of the quadrant (plane 0) and of
    the sweep axis (planes 1–2); β is half the error of the 90° between the marks, so its
    σ is half that of the 180° mark alone.
    """
    a = d.is_a
    per_pos = d.noise[a, :3] / np.sqrt(d.n_samples[a])[:, None] / np.abs(np.asarray(scale, float))[None, :]
    per_pos = per_pos[np.isfinite(per_pos).all(axis=1)]
    if not per_pos.size:
        return None
    sigma_r = float(np.median(per_pos))
    sigma_p = np.radians(
        [
            profile.u("level_horizontal_deg"),
            profile.u("level_sweep_deg"),
            SWEEP_TIE_DEG,
            profile.u("toolface_mark_deg") / 2.0,
        ]
    )
    if not sigma_r > 0.0 or np.any(sigma_p <= 0.0):
        return None
    return sigma_r / sigma_p


#: planes 1 and 2 are swept about one axis, so their levelling terms are one tilt: the
#: prior holds their difference within this (a tie, not a statement about the stand)
SWEEP_TIE_DEG = 1e-4


def sweep_tilt(stand: np.ndarray) -> np.ndarray:
    """(B,) the zenith sweep axis's tilt (rad) from stand terms (B, N_STAND): planes 1 and 2
    are swept about the same axis, so both levelling terms are that tilt."""
    st = np.atleast_2d(np.asarray(stand, float))
    out: np.ndarray = 0.5 * (st[:, 1] + st[:, 2])
    return out


def stand_prior_rows(stand: np.ndarray, d: SolveData) -> np.ndarray:
    """(B, N_STAND) prior rows for stand terms (B, N_STAND), or (B, 0) where d carries no prior:
    plane 0's levelling, the sweep axis's tilt, the difference of planes 1–2's terms (the tie), β."""
    st = np.atleast_2d(stand)
    if d.stand_weight is None:
        return st[:, :0]
    terms = np.column_stack([st[:, 0], sweep_tilt(st), 0.5 * (st[:, 1] - st[:, 2]), st[:, 3]])
    rows: np.ndarray = terms * d.stand_weight[None, :]
    return rows


def residual_labels(d: SolveData) -> list[tuple[str, str]]:
    """(position id, kind) of each residual, in residuals_from_vectors order."""
    a, _, _, _, m = _plane_index(d)
    return [(d.ids[i], "norm") for i in a] + [(d.ids[i], "perp") for i in a] + [(d.ids[i], "norm") for i in m]


def split(params: np.ndarray, layout: Layout) -> tuple[np.ndarray, np.ndarray | None]:
    """(triad parameters, stand terms or None) of fit vectors (B, P) with or without the stand."""
    p = np.atleast_2d(params)
    sl = AccelSlices.of(layout)
    return p[:, sl.triad.all], (p[:, sl.stand] if p.shape[1] == sl.size else None)


def residuals(params: np.ndarray, d: SolveData, layout: Layout) -> np.ndarray:
    """Residuals for fit vectors with (n_params) or without (layout.n_params) the stand's terms."""
    tri, stand = split(params, layout)
    return residuals_from_vectors(apply_batch(tri, d.ra, layout, d.dtemp), d, stand)


def stand_errors(stand: np.ndarray | None) -> StandErrors | None:
    """The fitted stand errors in the words of a lab: degrees of levelling and of the marks."""
    if stand is None:
        return None
    st = np.asarray(stand, float).ravel()
    tilt = np.degrees(np.arcsin(np.clip(st[:3], -1.0, 1.0)))
    return StandErrors(
        (round(float(tilt[0]), 4), round(float(tilt[1]), 4), round(float(tilt[2]), 4)),
        round(float(np.degrees(-2.0 * st[3])), 4),
    )


def steps(layout: Layout, x: np.ndarray) -> np.ndarray:
    """Finite-difference steps for a fit vector x (with or without the stand's terms)."""
    sl = TriadSlices(layout)
    s = np.full(len(x), 1e-7)
    s[sl.bias] = 1e-3
    s[sl.scale] = np.maximum(np.abs(x[sl.scale]), 1.0) * 1e-7
    s[sl.temperature][:3] = 1e-4  # counts/°C of the bias (a frame is a few °C from T₀)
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
    # an axis that read the same up and down (the probe never turned) has no scale to start
    # from: NaN, which lsq.fit refuses as "no start" instead of dividing by the zero
    scale[scale == 0.0] = np.nan
    return np.concatenate([bias, scale, np.zeros(6)])


def initial_solution(d: SolveData, cancel: Callable[[], bool] | None = None) -> np.ndarray:
    """Eq. 1 in its well-posed form: |v| = 1 at the stage-1 points, linear terms only."""
    x0 = initial(d)
    a = d.is_a
    ra = d.ra[a]
    lay = Layout()

    def fun(p: np.ndarray) -> np.ndarray:
        r: NDArray[np.float64] = np.linalg.norm(apply_batch(p, ra, lay), axis=-1) - 1.0
        return r

    x, _, _ = lsq.fit(fun, x0, steps(lay, x0), cancel)
    return x
