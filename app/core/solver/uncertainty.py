"""Coefficient covariance propagated to zenith, azimuth and toolface (method.md note 8).

The covariance is σ²(JᵀJ)⁻¹ at the optimum (σ² the residual variance). For a grid of
attitudes across the azimuth band, raw counts are synthesised by inverting the fitted
model, the angles' Jacobian with respect to the coefficients is taken by finite
differences, and the 1σ angle uncertainty is √diag(J C Jᵀ).
"""

from __future__ import annotations

import numpy as np

from .. import angles as ang
from ..model import Layout, apply_batch


def invert(params: np.ndarray, layout: Layout, v: np.ndarray, iterations: int = 4) -> np.ndarray:
    """Raw counts (N, 3) that the model maps to v (N, 3) — fixed-point on the forward model."""
    bias, scale, g = params[0:3], params[3:6], params[6:12]
    m = np.array([[1, g[0], g[1]], [g[2], 1, g[3]], [g[4], g[5], 1]])
    minv = np.linalg.inv(m)
    raw = bias + scale * (v @ minv.T)
    for _ in range(iterations):
        err = apply_batch(params, raw, layout)[0] - v
        raw = raw - scale * (err @ minv.T)
    return raw


def attitude_grid(dip_deg: float) -> tuple[np.ndarray, np.ndarray]:
    inc = np.array([10.0, 30.0, 60.0, 90.0, 120.0, 150.0, 170.0])
    az = np.arange(0.0, 360.0, 45.0)
    tf = np.arange(0.0, 360.0, 90.0)
    ii, aa, tt = (x.ravel() for x in np.meshgrid(inc, az, tf, indexing="ij"))
    return ang.vectors_from_angles(ii, aa, tt, dip_deg)


def propagate(xa: np.ndarray, la: Layout, xm: np.ndarray, lm: Layout, cov: np.ndarray, dip_deg: float) -> dict:
    """1σ angle uncertainty (rms and max over the grid). cov is over [xa, xm(no Δα, δ)]."""
    g, b = attitude_grid(dip_deg)
    raw_a = invert(xa, la, g)
    raw_m = invert(xm, lm, b)
    x = np.concatenate([xa, xm])
    na = len(xa)
    step = np.maximum(np.abs(x) * 1e-6, 1e-8)
    xs = np.vstack([x[None], x[None] + np.diag(step)])
    ga = apply_batch(xs[:, :na], raw_a, la)
    bm = apply_batch(xs[:, na:], raw_m, lm)
    inc = ang.inclination(ga)
    az = ang.azimuth(ga, bm)
    tf = ang.toolface(ga)
    out = {}
    for name, a in (("zenith_deg", inc), ("azimuth_deg", az), ("toolface_deg", tf)):
        j = ang.wrap180(a[1:] - a[0]) / step[:, None]    # (P, G)
        var = np.einsum("pg,pq,qg->g", j, cov, j)
        sd = np.sqrt(np.maximum(var, 0.0))
        out[name] = {"rms": float(np.sqrt(np.mean(sd**2))), "max": float(sd.max())}
    out["coverage"] = "1 sigma"
    return out
