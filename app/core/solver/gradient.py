"""The paper's own procedure, kept faithful as the reference baseline (method.md).

Steepest descent with a backtracking line search on the absolute criteria as printed:
eq. 1 (Fs) for the start, eq. 3–4 (F0, weight q) for bias/scale/non-orthogonality, then
the printed nonlinearity (eq. 5, every k = 0…n in both half-spaces, from zero) on F0;
magnetometers by eq. 6 (Fα) over the positions inside the azimuth band, with Δα. The
accelerometer iteration limits are chosen, as the paper did, by the azimuth misfit Fα.
Gradients are central differences evaluated in one batch. Δα takes the sign of
conventions.md (true magnetic azimuth = limb + Δα), so the residual of eq. 6 is written
α′ − α − Δα here; the printed α − α′ − Δα would return −Δα.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from .. import angles as ang
from ..calibration import Calibration
from ..errors import SolveCancelled
from ..model import N_LINEAR, Layout, TriadModel, apply_batch
from . import accel, gates, mag
from .data import PLANE_AXES, SolveData
from .report import finish

#: the paper leaves q open; it is chosen here, like the iteration limits, by the azimuth misfit.
#: (With q near 0.5 the squared perpendicular term is negligible beside the absolute norm term
#: and the planes' orientation is lost: 0.6° zenith errors on simulated probes.)
Q_CHOICES = (1e-2, 1e-3, 1e-4)
NL_DEGREE = 3
NL_LIMITS = (500, 2000)     # candidate iteration limits of the nonlinearity step
LINEAR_ITER = 3000
MAG_ITER = (800, 1200)      # linear terms + Δα, then everything


def descend(f: Callable[[np.ndarray], np.ndarray], x0: np.ndarray, scale: np.ndarray, max_iter: int,
            cancel: Callable[[], bool] | None = None, free: np.ndarray | None = None,
            checkpoints: tuple[int, ...] = ()) -> tuple[np.ndarray, list[np.ndarray]]:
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
        grad[idx] = (fv[: len(idx)] - fv[len(idx):]) / (2 * h)      # d f / d θ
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
    return np.sum(np.abs(np.sum(v**2, -1) - 1), 1)


def _falpha(p: np.ndarray, g: np.ndarray, d: SolveData, layout: Layout, band: np.ndarray) -> np.ndarray:
    """Fα = Σ (α − α′ − Δα)² in degrees² over the positions inside the azimuth band (eq. 6)."""
    b = apply_batch(p[:, :-1], d.rm[band], layout)
    az = ang.azimuth(np.broadcast_to(g[band], b.shape), b)
    return np.sum(ang.wrap180(d.ref_az[band][None] - az + p[:, -1:]) ** 2, 1)


def _param_scale(layout: Layout, x: np.ndarray) -> np.ndarray:
    s = np.full(layout.n_params, 1e-3)
    s[0:3] = np.abs(x[3:6])
    s[3:6] = np.abs(x[3:6])
    s[6:12] = 1.0
    return s


def _mag_fit(d: SolveData, g: np.ndarray, cancel) -> tuple[np.ndarray, float, np.ndarray]:
    lay = Layout("paper", NL_DEGREE)
    band = mag.band_mask(g)
    lo, hi = d.rm.min(0), d.rm.max(0)
    x = np.zeros(lay.n_params + 1)
    x[0:3] = (lo + hi) / 2
    x[3:6] = (hi - lo) / 2
    sc = np.concatenate([_param_scale(lay, x[:-1]), [1.0]])
    f = lambda p: _falpha(p, g, d, lay, band)  # noqa: E731
    free = np.ones_like(x, bool)
    free[N_LINEAR:-1] = False
    x, _ = descend(f, x, sc, MAG_ITER[0], cancel, free)                  # linear terms and Δα
    x, _ = descend(f, x, sc, MAG_ITER[1], cancel)                        # then everything
    return x, float(f(x[None])[0]), band


def solve_gradient(d: SolveData, probe: dict, progress, cancel) -> Calibration:
    tol = gates.tolerances()
    lin = Layout()
    lay = Layout("paper", NL_DEGREE)
    progress(0.02, "initial solution (eq. 1)")
    x0 = accel.initial(d)
    x0, _ = descend(lambda p: _fs(p, d), x0, _param_scale(lin, x0), LINEAR_ITER // 3, cancel)
    best = None
    trials = []
    n_runs = len(Q_CHOICES) * len(NL_LIMITS)
    for qi, q in enumerate(Q_CHOICES):
        progress(0.05 + 0.9 * qi / len(Q_CHOICES), f"accelerometers (eq. 3–4), q = {q:g}")
        xl, _ = descend(lambda p, q=q: _f0(p, d, lin, q), x0, _param_scale(lin, x0), LINEAR_ITER, cancel)
        xa = np.zeros(lay.n_params)
        xa[:N_LINEAR] = xl
        free = np.zeros(lay.n_params, bool)
        free[N_LINEAR:] = True
        _, snaps = descend(lambda p, q=q: _f0(p, d, lay, q), xa, _param_scale(lay, xa), max(NL_LIMITS), cancel, free,
                           checkpoints=NL_LIMITS)
        for li, xa_k in enumerate(snaps):
            progress(0.05 + 0.9 * (qi * len(NL_LIMITS) + li + 1) / n_runs, f"magnetometers (eq. 6), q = {q:g}")
            g = apply_batch(xa_k, d.ra, lay)[0]
            xm, fa, _ = _mag_fit(d, g, cancel)
            trials.append({"q": q, "nonlinearity_iterations": NL_LIMITS[li], "F_alpha_deg2": fa})
            if best is None or fa < best[0]:
                best = (fa, xa_k, xm, q, NL_LIMITS[li])
    fa, xa, xm, q, limit = best
    method = {
        "name": "paper-gradient",
        "solver": "steepest descent with backtracking line search on the absolute criteria (eq. 1, 3-4, 6)",
        "accelerometer": {"form": "paper", "degree": NL_DEGREE, "ridge": 0.0, "terms": lay.term_names, "q": q,
                          "nonlinearity_iterations": limit},
        "magnetometer": {"form": "paper", "degree": NL_DEGREE, "ridge": 0.0, "terms": lay.term_names},
        "coupled_refinement": False,
        "selection": {"criterion": "q and the nonlinearity iteration limit by the azimuth misfit Fα",
                      "trials": trials},
        "azimuth_band_deg": list(ang.AZIMUTH_BAND_DEG),
    }
    g = apply_batch(xa, d.ra, lay)[0]
    b = apply_batch(xm[:-1], d.rm, lay)[0]
    dip = float(np.median(ang.dip(g, b)))
    cal = finish(d, set(d.ids), probe, TriadModel(lay, xa), TriadModel(lay, xm[:-1]), float(xm[-1]), dip,
                 method, None, lay.n_params, [], tol, np.cos(np.radians(dip)))
    progress(1.0, "done")
    return cal
