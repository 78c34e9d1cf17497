"""Least squares: our Levenberg–Marquardt where the fit has an analytic Jacobian (fitjac.py);
scipy's trust-region method for the robust (Cauchy) fits, and with a batched forward-difference
Jacobian (one numpy call per Jacobian) where there is no analytic one.

Not scipy's MINPACK wrapper ("lm"): with scipy 1.17 it returned different last bits for the
same inputs depending on the heap (one demo session gave four different calibrations in four
processes), which breaks "the same session gives the same calibration". "trf" and
levenberg_marquardt below are numpy throughout and repeatable. levenberg_marquardt reaches
the optimum "trf" reaches (tests/core/test_lsq.py) at a fraction of its cost on these small
problems; on the solver benchmark (seeds 101–120, every family) each table is the same to
every printed digit."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import least_squares

from ..errors import SolveCancelled, SolveError

BatchFun = Callable[[np.ndarray], np.ndarray]  # (B, P) -> (B, M)
#: the fits' stopping tolerances: the step (scaled), the cost's relative decrease, the gradient
XTOL, FTOL, GTOL = 1e-10, 1e-12, 1e-12


def fit(
    fun: BatchFun,
    x0: np.ndarray,
    step: np.ndarray,
    cancel: Callable[[], bool] | None = None,
    max_nfev: int = 200,
    robust_scale: float | None = None,
    analytic: Callable[[np.ndarray], np.ndarray] | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Minimise ‖fun(x)‖² (or a Cauchy loss beyond robust_scale); returns (x, residuals, Jacobian).

    analytic: x (P,) → ∂fun/∂x (M, P), where the caller has it (fitjac.py); otherwise the
    Jacobian is forward differences with the given steps. A non-finite start (e.g. a zero
    scale from data that do not span the axes) is a SolveError rather than a numerical
    exception.
    """
    step = np.asarray(step, float)

    def f(x: np.ndarray) -> np.ndarray:
        if cancel is not None and cancel():
            raise SolveCancelled()
        row: NDArray[np.float64] = fun(x[None])[0]
        return row

    def jac(x: np.ndarray) -> np.ndarray:
        return jacobian(fun, x, step) if analytic is None else analytic(x)

    x0 = np.asarray(x0, float)
    if not np.all(np.isfinite(x0)) or not np.all(np.isfinite(fun(x0[None])[0])):
        raise SolveError.coded("fit", "no_start")
    if analytic is not None and robust_scale is None:
        return levenberg_marquardt(f, analytic, x0, max_nfev)
    res = least_squares(f, x0, jac=jac, method="trf", x_scale="jac", max_nfev=max_nfev, xtol=XTOL, ftol=FTOL, gtol=GTOL)
    if robust_scale is not None:
        # graduated: start from the least-squares fit and tighten the Cauchy scale step by
        # step; started cold at a small scale every residual looks like an outlier and the
        # fit stalls far from the answer
        for mult in (30.0, 5.0, 1.0):
            res = least_squares(
                f,
                res.x,
                jac=jac,
                method="trf",
                loss="cauchy",
                f_scale=robust_scale * mult,
                max_nfev=max_nfev,
                x_scale="jac",
            )
    return res.x, res.fun, res.jac


def jacobian(fun: BatchFun, x: np.ndarray, step: np.ndarray) -> np.ndarray:
    """Forward-difference Jacobian (M, P), all perturbations evaluated in one batch."""
    xs = np.vstack([x[None], x[None] + np.diag(step)])
    fx = fun(xs)
    jac: NDArray[np.float64] = ((fx[1:] - fx[0]) / step[:, None]).T
    return jac


def covariance(jac: np.ndarray, resid: np.ndarray) -> np.ndarray:
    """Coefficient covariance σ²(JᵀJ)⁻¹ with σ² the residual variance (pseudo-inverse)."""
    m, n = jac.shape
    dof = max(m - n, 1)
    s2 = float(resid @ resid) / dof
    u, s, vt = np.linalg.svd(jac, full_matrices=False)
    tol = s.max() * max(m, n) * np.finfo(float).eps * 1e3
    inv = np.where(s > tol, 1.0 / np.where(s > tol, s, 1.0) ** 2, 0.0)
    cov: NDArray[np.float64] = s2 * (vt.T * inv) @ vt
    return cov


def levenberg_marquardt(
    f: Callable[[np.ndarray], np.ndarray],
    jac: Callable[[np.ndarray], np.ndarray],
    x0: np.ndarray,
    max_nfev: int = 200,
    xtol: float = XTOL,
    ftol: float = FTOL,
    gtol: float = GTOL,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Minimise ½‖f(x)‖² with an analytic Jacobian: Levenberg–Marquardt on columns scaled by
    the Jacobian's norms (never shrinking, as MINPACK scales them), the damped step from the
    scaled normal equations, the damping adapted by the gain ratio (Nielsen 1999). Stops, as
    scipy's trust-region method with the same tolerances does, when the scaled gradient, the
    relative decrease of the cost or the scaled step is that small, or after max_nfev
    evaluations. Returns (x, residuals, Jacobian) at the solution.

    The fits' problems are small (≤ 250 rows, ≤ 70 columns), so scipy's per-call checks and
    its SVD of the Jacobian at every iteration were most of a fit's time; the same optimum
    here costs one Cholesky factorisation of a P×P matrix per step.
    """
    x = np.array(x0, float)
    r = f(x)
    nfev = 1
    cost = 0.5 * float(r @ r)
    j = jac(x)
    d = np.linalg.norm(j, axis=0)
    d = np.where(d > 0, d, 1.0)
    lam = 1e-6  # the fits start near their optimum (warm starts): nearly Gauss–Newton
    nu = 2.0
    while nfev < max_nfev:
        js = j / d
        g = js.T @ r
        if np.max(np.abs(g)) < gtol:
            break
        a = js.T @ js
        dg = np.arange(len(x))
        a[dg, dg] += lam
        try:
            h = np.linalg.solve(a, -g)
        except np.linalg.LinAlgError:
            lam *= nu
            nu *= 2.0
            continue
        step = h / d
        x_new = x + step
        r_new = f(x_new)
        nfev += 1
        cost_new = 0.5 * float(r_new @ r_new) if np.all(np.isfinite(r_new)) else np.inf
        predicted = 0.5 * float(h @ (lam * h - g))
        actual = cost - cost_new
        small_step = float(np.linalg.norm(h)) < xtol * (xtol + float(np.linalg.norm(d * x)))
        if actual > 0.0 and predicted > 0.0:
            rho = actual / predicted
            x, r, cost_old, cost = x_new, r_new, cost, cost_new
            j = jac(x)
            d = np.maximum(d, np.linalg.norm(j, axis=0))
            lam *= max(1.0 / 3.0, 1.0 - (2.0 * rho - 1.0) ** 3)
            nu = 2.0
            if actual < ftol * cost_old or small_step:
                break
        else:
            if small_step:
                break
            lam *= nu
            nu *= 2.0
    return x, r, j
