"""The paper's own procedure, kept faithful as the reference baseline (method.md).

Steepest descent with a backtracking line search on the absolute criteria as printed:
eq. 1 (Fs) for the start, eq. 3–4 (F0, weight q) for bias/scale/non-orthogonality, then
the printed nonlinearity (eq. 5, every k = 0…n in both half-spaces, from zero) on F0;
magnetometers by eq. 6 (Fα) over the positions inside the azimuth band, with Δα. The
accelerometer iteration limits are chosen, as the paper did, by the azimuth misfit Fα.
Gradients are central differences evaluated in one batch. Δα takes the sign of
conventions.md (true magnetic azimuth = limb + Δα), so the residual of eq. 6 is written
α′ − α − Δα here; the printed α − α′ − Δα would return −Δα.

The baseline sees the same data as ours, taken the same way: a plane-1/2 position the
operator set past the vertical is taken at the limb's azimuth + 180° (data.azimuth_reference,
told by gravity across the tool), so a side-by-side comparison differs in the method only.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .. import angles as ang
from ..calibration import Calibration
from ..errors import SolveCancelled
from ..model import Layout, TriadModel, apply_batch
from ..results import GradientTrial, Method, Selection, TriadMethod
from . import accel, gates, mag
from .data import PLANE_AXES, SolveData, azimuth_reference
from .params import MagSlices, TriadSlices
from .report import Solution, finish

#: the paper leaves q open; it is chosen here, like the iteration limits, by the azimuth misfit.
#: (With q near 0.5 the squared perpendicular term is negligible beside the absolute norm term
#: and the planes' orientation is lost: 0.6° zenith errors on simulated probes.)
Q_CHOICES = (1e-2, 1e-3, 1e-4)
NL_DEGREE = 3
NL_LIMITS = (500, 2000)  # candidate iteration limits of the nonlinearity step
LINEAR_ITER = 3000
MAG_ITER = (800, 1200)  # linear terms + Δα, then everything


def descend(
    f: Callable[[np.ndarray], np.ndarray],
    x0: np.ndarray,
    scale: np.ndarray,
    max_iter: int,
    cancel: Callable[[], bool] | None = None,
    free: np.ndarray | None = None,
    checkpoints: tuple[int, ...] = (),
) -> tuple[np.ndarray, list[np.ndarray]]:
    """Steepest descent on f (batched: (B, P) -> (B,)) in scaled coordinates θ = x / scale."""
    x = np.asarray(x0, float).copy()
    free = np.ones_like(x, bool) if free is None else free
    idx = np.flatnonzero(free)
    h = 1e-7
    step = 1e-3
    fx = float(f(x[None])[0])
    snaps = []
    for it in range(1, max_iter + 1):
        if cancel is not None and it % 50 == 0 and cancel():
            raise SolveCancelled()
        pert = np.zeros((2 * len(idx), len(x)))
        pert[np.arange(len(idx)), idx] = h * scale[idx]
        pert[len(idx) + np.arange(len(idx)), idx] = -h * scale[idx]
        fv = f(x[None] + pert)
        grad = np.zeros_like(x)
        grad[idx] = (fv[: len(idx)] - fv[len(idx) :]) / (2 * h)  # d f / d θ
        gn = np.linalg.norm(grad)
        if gn == 0 or not np.isfinite(gn):
            break
        direction = -grad / gn * scale
        # backtracking line search along the steepest direction (several step sizes at once)
        trial = step * np.array([4.0, 2.0, 1.0, 0.5, 0.25, 0.1, 0.03, 0.01])
        ft = f(x[None] + trial[:, None] * direction[None])
        k = int(np.argmin(ft))
        if ft[k] < fx:
            x = x + trial[k] * direction
            improvement = fx - ft[k]
            fx = float(ft[k])
            step = trial[k]
            if improvement < 1e-13 * max(fx, 1e-30):
                break
        else:
            step *= 0.1
            if step < 1e-12:
                break
        if it in checkpoints:
            snaps.append(x.copy())
    while len(snaps) < len(checkpoints):
        snaps.append(x.copy())
    return x, snaps


def _f0(p: np.ndarray, d: SolveData, layout: Layout, q: float) -> np.ndarray:
    """F0 = Σ q|in-plane norm² − 1| + (1 − q)·perp² over the stage-1 points (eq. 3–4)."""
    a = np.flatnonzero(d.is_a)
    v = apply_batch(p, d.ra[a], layout)
    out = np.zeros(v.shape[0])
    for plane, ((ia, ib), ic) in PLANE_AXES.items():
        m = d.plane[a] == plane
        vv = v[:, m]
        out += np.sum(q * np.abs(vv[..., ia] ** 2 + vv[..., ib] ** 2 - 1) + (1 - q) * vv[..., ic] ** 2, 1)
    return out


def _fs(p: np.ndarray, d: SolveData) -> np.ndarray:
    """Fs = Σ | |v|² − 1 | over the stage-1 points (eq. 1)."""
    v = apply_batch(p, d.ra[d.is_a], Layout())
    fs: NDArray[np.float64] = np.sum(np.abs(np.sum(v**2, -1) - 1), 1)
    return fs


def _mag_slices(layout: Layout) -> MagSlices:
    """The paper fits Δα beside the magnetometer coefficients, not the dip."""
    return MagSlices.of(layout, fits_dip=False)


def _falpha(p: np.ndarray, g: np.ndarray, d: SolveData, layout: Layout, band: np.ndarray) -> np.ndarray:
    """Fα = Σ (α − α′ − Δα)² in degrees² over the positions inside the azimuth band (eq. 6);
    α is the limb's reading, + 180° at a position gravity g finds past the vertical."""
    sl = _mag_slices(layout)
    b = apply_batch(p[:, sl.triad.all], d.rm[band], layout)
    az = ang.azimuth(np.broadcast_to(g[band], b.shape), b)
    ref = azimuth_reference(d, g)[0][band]
    fa: NDArray[np.float64] = np.sum(ang.wrap180(ref[None] - az + p[:, sl.dalpha, None]) ** 2, 1)
    return fa


def _param_scale(layout: Layout, x: np.ndarray) -> np.ndarray:
    sl = TriadSlices(layout)
    s = np.full(sl.size, 1e-3)
    s[sl.bias] = np.abs(x[sl.scale])
    s[sl.scale] = np.abs(x[sl.scale])
    s[sl.nonorthogonality] = 1.0
    return s


def _mag_fit(d: SolveData, g: np.ndarray, cancel: Callable[[], bool] | None) -> tuple[np.ndarray, float, np.ndarray]:
    lay = Layout("paper", NL_DEGREE)
    sl = _mag_slices(lay)
    band = mag.band_mask(g)
    lo, hi = d.rm.min(0), d.rm.max(0)
    x = np.zeros(sl.size)
    x[sl.triad.bias] = (lo + hi) / 2
    x[sl.triad.scale] = (hi - lo) / 2
    sc = sl.pack(_param_scale(lay, x[sl.triad.all]), 1.0)

    def f(p: np.ndarray) -> np.ndarray:
        return _falpha(p, g, d, lay, band)

    free = np.ones_like(x, bool)
    free[sl.triad.nonlinearity] = False
    x, _ = descend(f, x, sc, MAG_ITER[0], cancel, free)  # linear terms and Δα
    x, _ = descend(f, x, sc, MAG_ITER[1], cancel)  # then everything
    return x, float(f(x[None])[0]), band


def solve_gradient(
    d: SolveData, probe: dict[str, Any], progress: Callable[[float, str], None], cancel: Callable[[], bool] | None
) -> Calibration:
    tol = gates.tolerances()
    lin = Layout()
    lay = Layout("paper", NL_DEGREE)
    progress(0.02, "initial solution (eq. 1)")
    x0 = accel.initial(d)
    x0, _ = descend(lambda p: _fs(p, d), x0, _param_scale(lin, x0), LINEAR_ITER // 3, cancel)
    best: tuple[float, np.ndarray, np.ndarray, float, int] | None = None
    trials: list[GradientTrial] = []
    n_runs = len(Q_CHOICES) * len(NL_LIMITS)
    for qi, q in enumerate(Q_CHOICES):
        progress(0.05 + 0.9 * qi / len(Q_CHOICES), f"accelerometers (eq. 3–4), q = {q:g}")
        xl, _ = descend(functools.partial(_f0, d=d, layout=lin, q=q), x0, _param_scale(lin, x0), LINEAR_ITER, cancel)
        sa = TriadSlices(lay)
        xa = np.zeros(sa.size)
        xa[sa.linear] = xl
        free = np.zeros(sa.size, bool)
        free[sa.nonlinearity] = True
        _, snaps = descend(
            functools.partial(_f0, d=d, layout=lay, q=q),
            xa,
            _param_scale(lay, xa),
            max(NL_LIMITS),
            cancel,
            free,
            checkpoints=NL_LIMITS,
        )
        for li, xa_k in enumerate(snaps):
            progress(0.05 + 0.9 * (qi * len(NL_LIMITS) + li + 1) / n_runs, f"magnetometers (eq. 6), q = {q:g}")
            g = apply_batch(xa_k, d.ra, lay)[0]
            xm, fa, _ = _mag_fit(d, g, cancel)
            trials.append(GradientTrial(q, NL_LIMITS[li], fa))
            if best is None or fa < best[0]:
                best = (fa, xa_k, xm, q, NL_LIMITS[li])
    assert best is not None  # Q_CHOICES and NL_LIMITS are not empty
    fa, xa, xm, q, limit = best
    terms = tuple(lay.term_names)
    method = Method(
        name="paper-gradient",
        solver="steepest descent with backtracking line search on the absolute criteria (eq. 1, 3-4, 6)",
        accelerometer=TriadMethod("paper", NL_DEGREE, 0.0, terms, q=q, nonlinearity_iterations=limit),
        magnetometer=TriadMethod("paper", NL_DEGREE, 0.0, terms),
        coupled_refinement=False,
        selection=Selection("q and the nonlinearity iteration limit by the azimuth misfit Fα", trials=tuple(trials)),
        azimuth_band_deg=ang.AZIMUTH_BAND_DEG,
    )
    sm = _mag_slices(lay)
    g = apply_batch(xa, d.ra, lay)[0]
    b = apply_batch(xm[sm.triad.all], d.rm, lay)[0]
    dip = float(np.median(ang.dip(g, b)))
    sol = Solution(
        accel=TriadModel(lay, xa),
        mag=TriadModel(lay, xm[sm.triad.all]),
        dalpha_deg=float(xm[sm.dalpha]),
        dip_deg=dip,
        method=method,
        used=frozenset(d.ids),
        cos_dip0=float(np.cos(np.radians(dip))),
    )
    cal = finish(d, sol, probe, tol)
    progress(1.0, "done")
    return cal
