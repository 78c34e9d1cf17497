"""Least squares with an analytic Jacobian where the fit has one (fitjac.py), else a batched
forward-difference one (one numpy call per Jacobian).

The fits use scipy's trust-region method ("trf", steps scaled by the Jacobian's columns,
as MINPACK's Levenberg–Marquardt scales them) rather than its MINPACK wrapper ("lm"): with
scipy 1.17 "lm" returned different last bits for the same inputs depending on the heap
(one demo session gave four different calibrations in four processes), which breaks
"the same session gives the same calibration". "trf" is numpy throughout and
repeatable; on the solver benchmark the accuracy is the same to every printed digit.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import least_squares

from ..errors import SolveCancelled, SolveError

BatchFun = Callable[[np.ndarray], np.ndarray]  # (B, P) -> (B, M)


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
    res = least_squares(
        f, x0, jac=jac, method="trf", x_scale="jac", max_nfev=max_nfev, xtol=1e-10, ftol=1e-12, gtol=1e-12
    )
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
