"""Analytic Jacobians of the triad model, the fit residuals and the angles.

The model v′ = M·(raw − b)/s + N(v) is linear in the non-orthogonality g and in the
nonlinearity coefficients c, and rational in b and s; all its derivatives are written out
here so the coefficient covariance needs no finite differences (those stay in the tests as
the oracle this module is checked against). Residual and angle derivatives follow by the
chain rule through the calibrated vectors.

Shapes: N frames, P parameters; a Jacobian of vectors is (N, 3, P).
"""

from __future__ import annotations

import numpy as np

from ..model import BLEND_BAND, N_LINEAR, PRINTED_SWITCH, Layout
from . import tprior
from .data import PLANE_AXES, SolveData

DEG = 180.0 / np.pi


def _basis_derivs(v: np.ndarray, layout: Layout) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """Per basis term: (column, ∂column/∂v_own, ∂column/∂w_switch), each (N, 3)."""
    f, n = layout.form, layout.degree
    zero = np.zeros_like(v)
    if layout.n_terms == 0:
        return []
    if f == "own-sign":
        vp, vn = np.maximum(v, 0.0), np.minimum(v, 0.0)
        out = [(vp - vn, np.sign(v), zero)]
        pp, pn = vp, vn  # the powers k − 1, multiplied up as model._columns does
        for k in range(2, n + 1):
            out.append((pp * vp, k * pp, zero))
            out.append((pn * vn, k * pn, zero))
            pp, pn = out[-2][0], out[-1][0]
        return out
    w = v[:, list(PRINTED_SWITCH)]
    if f == "blend":
        t = np.tanh(w / BLEND_BAND)
        hp = 0.5 * (1.0 + t)
        dh = 0.5 * (1.0 - t * t) / BLEND_BAND
    else:
        hp = np.where(w > 0, 1.0, np.where(w < 0, 0.0, 0.5))
        dh = zero
    hn = 1.0 - hp
    out = []
    if f in ("printed", "blend"):
        sg = hp - hn
        out += [(sg, zero, 2 * dh), (v * sg, sg, 2 * v * dh)]
        k0 = 2
    else:
        out += [(hp, zero, dh), (hn, zero, -dh)]
        k0 = 1
    for k in range(k0, n + 1):
        vk, dvk = v**k, k * v ** (k - 1)
        out += [(vk * hp, dvk * hp, vk * dh), (vk * hn, dvk * hn, -vk * dh)]
    return out


def model_jacobian(
    params: np.ndarray, raw: np.ndarray, layout: Layout, dt: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Calibrated vectors v′ (N, 3) and ∂v′/∂params (N, 3, P) for one parameter vector.

    dt (N,): the frames' temperatures minus the reference (model.apply_batch); None: at it.
    """
    p = np.asarray(params, float)
    raw = np.atleast_2d(np.asarray(raw, float))
    n = len(raw)
    t = layout.n_terms
    nt = layout.n_temp
    h = np.zeros(n) if dt is None else np.asarray(dt, float)
    k0 = N_LINEAR + 3 * t
    kb = p[k0 : k0 + 3] if nt else np.zeros(3)
    ks = p[k0 + 3 : k0 + 6] if nt > 1 else np.zeros(3)
    g = p[6:12]
    bias = p[0:3] + kb * h[:, None]  # (N, 3): the bias and scale at each frame's temperature
    grow = 1.0 + ks * h[:, None]
    scale = p[3:6] * grow
    m = np.array([[1.0, g[0], g[1]], [g[2], 1.0, g[3]], [g[4], g[5], 1.0]])
    u = (raw - bias) / scale
    v = u @ m.T
    jl = np.zeros((n, 3, N_LINEAR))
    jl[:, :, 0:3] = -m[None, :, :] / scale[:, None, :]
    jl[:, :, 3:6] = -m[None, :, :] * (u / p[3:6])[:, None, :]
    jl[:, 0, 6], jl[:, 0, 7] = u[:, 1], u[:, 2]
    jl[:, 1, 8], jl[:, 1, 9] = u[:, 0], u[:, 2]
    jl[:, 2, 10], jl[:, 2, 11] = u[:, 0], u[:, 1]
    # ∂/∂k_b = ∂/∂bias · (T − T₀); ∂/∂k_s: the scale grows by s·(T − T₀), ∂u/∂k_s = −u·h/(1 + k_s·h)
    jt = [jl[:, :, 0:3] * h[:, None, None]][:nt]
    if nt > 1:
        jt.append(-m[None, :, :] * (u * h[:, None] / grow)[:, None, :])
    jlt = np.concatenate([jl, *jt], axis=2) if jt else jl
    if t == 0:
        return v, jlt
    c = p[N_LINEAR:k0].reshape(3, t)
    terms = _basis_derivs(v, layout)
    out = v.copy()
    for k, (col, _, _) in enumerate(terms):
        out += col * c[:, k]
    cols = np.stack([col for col, _, _ in terms], -1)  # (N, 3, T)
    # ∂v′/∂v is the identity plus, per axis a, its own term's slope on the diagonal and the
    # switching axis's (printed, blend) at (a, PRINTED_SWITCH[a]): applied row by row, not
    # as an (N, 3, 3) product (the fits evaluate this at every iteration)
    own = np.sum(np.stack([d_own for _, d_own, _ in terms], -1) * c, -1)  # (N, 3)
    chained = jlt * (1.0 + own)[:, :, None]
    if layout.form != "own-sign":
        sw = np.sum(np.stack([d_sw for _, _, d_sw in terms], -1) * c, -1)
        chained = chained + sw[:, :, None] * jlt[:, list(PRINTED_SWITCH), :]
    jn = np.zeros((n, 3, 3, t))
    axes = np.arange(3)
    jn[:, axes, axes, :] = cols  # ∂v′_a/∂c[a, k] = column k of axis a
    return out, np.concatenate([chained[:, :, :N_LINEAR], jn.reshape(n, 3, 3 * t), chained[:, :, N_LINEAR:]], axis=2)


# ---- angle gradients (degrees per unit of the vector components) ----


def inclination_grad(g: np.ndarray) -> np.ndarray:
    """∂I/∂g (N, 3), degrees."""
    gx, gy, gz = g[:, 0], g[:, 1], g[:, 2]
    h = np.hypot(gx, gy)
    n2 = h * h + gz * gz
    hs = np.where(h > 0, h, np.inf)
    return DEG * np.stack([gz * gx / (hs * n2), gz * gy / (hs * n2), -h / n2], -1)


def toolface_grad(g: np.ndarray) -> np.ndarray:
    """∂T/∂g (N, 3), degrees; unbounded at vertical, where the toolface is undefined."""
    gx, gy = g[:, 0], g[:, 1]
    h2 = gx * gx + gy * gy
    return DEG * np.stack([gy / h2, -gx / h2, np.zeros_like(gx)], -1)


def azimuth_grad(g: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(∂A/∂g, ∂A/∂b), each (N, 3), degrees, for the ISCWSA azimuth of angles.azimuth."""
    gx, gy, gz = g[:, 0], g[:, 1], g[:, 2]
    bx, by, bz = b[:, 0], b[:, 1], b[:, 2]
    gn = np.linalg.norm(g, axis=1)
    h2 = gx * gx + gy * gy
    cross = gx * by - gy * bx
    num = cross * gn
    den = bz * h2 - gz * (gx * bx + gy * by)
    dnum_g = np.stack([by * gn + cross * gx / gn, -bx * gn + cross * gy / gn, cross * gz / gn], -1)
    dnum_b = np.stack([-gy * gn, gx * gn, np.zeros_like(gx)], -1)
    dden_g = np.stack([2 * bz * gx - gz * bx, 2 * bz * gy - gz * by, -(gx * bx + gy * by)], -1)
    dden_b = np.stack([-gz * gx, -gz * gy, h2], -1)
    q = (num * num + den * den)[:, None]
    return (
        DEG * (den[:, None] * dnum_g - num[:, None] * dden_g) / q,
        DEG * (den[:, None] * dnum_b - num[:, None] * dden_b) / q,
    )


def dip_grad(g: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """∂(b̂·ĝ)/∂g and ∂(b̂·ĝ)/∂b, each (N, 3): the sine of the dip seen by the probe."""
    gn = np.linalg.norm(g, axis=1)[:, None]
    bn = np.linalg.norm(b, axis=1)[:, None]
    s = np.sum(g * b, 1)[:, None] / (gn * bn)
    return b / (gn * bn) - s * g / gn**2, g / (gn * bn) - s * b / bn**2


# ---- the joint residuals of joint.residuals, row for row ----


def joint_jacobian(
    p: np.ndarray,
    d: SolveData,
    la: Layout,
    ridge_a: float | np.ndarray,
    lm: Layout,
    ridge_m: float | np.ndarray,
    band: np.ndarray,
    cos_dip0: float,
) -> tuple[np.ndarray, list[str], np.ndarray]:
    """∂r/∂p (M, P) of joint.residuals (accel rows, mag rows, ridge rows, temperature prior rows),
    each row's group and the index of the position each row belongs to (−1 for the rows
    that carry no data).

    Groups: 'norm', 'perp', 'sphere' (accelerometer), 'azimuth', 'total', 'dip'
    (magnetometer), 'ridge' (the regularisation rows, which carry no data),
    'temperature_prior_a' and 'temperature_prior_m' (each triad's temperature coefficients
    held within the probe model's spread, tprior.py).
    """
    na, nml = la.n_params, lm.n_params
    pa, pm = p[:na], p[na:]
    g, jg = model_jacobian(pa, d.ra, la, d.dtemp)
    b, jb = model_jacobian(pm[:nml], d.rm, lm, d.dtemp)
    P = len(p)
    a = np.flatnonzero(d.is_a)
    mi = np.flatnonzero(~d.is_a)
    rows: list[np.ndarray] = []
    groups: list[str] = []

    def acc_rows(vec_grad: np.ndarray, idx: np.ndarray) -> np.ndarray:
        r = np.zeros((len(idx), P))
        r[:, :na] = np.einsum("nk,nkp->np", vec_grad, jg[idx])
        return r

    ia = np.array([PLANE_AXES[int(q)][0][0] for q in d.plane[a]], int)
    ib = np.array([PLANE_AXES[int(q)][0][1] for q in d.plane[a]], int)
    ic = np.array([PLANE_AXES[int(q)][1] for q in d.plane[a]], int)
    ga = g[a]
    k = np.arange(len(a))
    hyp = np.hypot(ga[k, ia], ga[k, ib])
    grad = np.zeros((len(a), 3))
    grad[k, ia] = ga[k, ia] / hyp
    grad[k, ib] = ga[k, ib] / hyp
    rows.append(acc_rows(grad, a))
    groups += ["norm"] * len(a)
    grad = np.zeros((len(a), 3))
    grad[k, ic] = 1.0
    rows.append(acc_rows(grad, a))
    groups += ["perp"] * len(a)
    gm = g[mi]
    rows.append(acc_rows(gm / np.linalg.norm(gm, axis=1)[:, None], mi))
    groups += ["sphere"] * len(mi)

    bi = np.flatnonzero(band)
    dag, dab = azimuth_grad(g[bi], b[bi])
    r = np.zeros((len(bi), P))
    f = cos_dip0 / DEG
    r[:, :na] = f * np.einsum("nk,nkp->np", dag, jg[bi])
    r[:, na : na + nml] = f * np.einsum("nk,nkp->np", dab, jb[bi])
    r[:, na + nml] = -f
    rows.append(r)
    groups += ["azimuth"] * len(bi)
    r = np.zeros((d.n, P))
    r[:, na : na + nml] = np.einsum("nk,nkp->np", b / np.linalg.norm(b, axis=1)[:, None], jb)
    rows.append(r)
    groups += ["total"] * d.n
    ddg, ddb = dip_grad(g, b)
    r = np.zeros((d.n, P))
    r[:, :na] = np.einsum("nk,nkp->np", ddg, jg)
    r[:, na : na + nml] = np.einsum("nk,nkp->np", ddb, jb)
    r[:, na + nml + 1] = -np.cos(np.radians(pm[-1])) / DEG
    rows.append(r)
    groups += ["dip"] * d.n
    for lay, ridge, off in ((la, ridge_a, 0), (lm, ridge_m, na)):
        if lay.n_terms:
            r = np.zeros((3 * lay.n_terms, P))
            r[np.arange(3 * lay.n_terms), off + N_LINEAR + np.arange(3 * lay.n_terms)] = ridge
            rows.append(r)
            groups += ["ridge"] * (3 * lay.n_terms)
    for lay, w, off, name in ((la, d.temp_prior_a, 0, "a"), (lm, d.temp_prior_m, na, "m")):
        jt = tprior.jacobian(lay, w)
        if len(jt):
            r = np.zeros((len(jt), P))
            k0 = off + N_LINEAR + 3 * lay.n_terms
            r[:, k0 : k0 + len(jt)] = jt
            rows.append(r)
            groups += [f"temperature_prior_{name}"] * len(jt)
    pos = np.concatenate(
        [
            a,
            a,
            mi,
            bi,
            np.arange(d.n),
            np.arange(d.n),
            np.full(len(groups) - 2 * len(a) - len(mi) - len(bi) - 2 * d.n, -1),
        ]
    )
    return np.concatenate(rows, 0), groups, pos
