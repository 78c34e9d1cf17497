"""The uncertainty budget of a calibration (GUM, JCGM 100: first-order propagation).

Everything goes through one linear map, the response of the estimator the solve used
(`estimator`): Δx = −E·Δr, how the solution moves when the data move the residuals by Δr.
E comes from the optimum's own condition, on equilibrated columns (nothing of the fit is
cut away), and it follows the solve: the coupled refinement's one fit, or the two-step
solution (accelerometers first, then the magnetometers at their gravity).

Type A — the scatter of the fit: the sandwich E Σ Eᵀ (JCGM 100 §5.1, the residuals'
variance Σ per kind of condition: plane norm, perpendicular, |g|, azimuth, |b|, dip; the
ridge rows with their triad's, so that the covariance carries the ridge's shrinkage).

Type B — the stand and the day, values from the stand profile. The stand errors enter the
fit's conditions (a levelling error makes a plane's perpendicular projection non-zero, a
toolface mark error mixes an in-plane axis into it, a limb error shifts an azimuth), so
their effect on the coefficients is E applied to how they move the residuals:
Δx = E N z, N the residuals' sensitivity to the stand error z. The field's change over the
session and the stability of the limb zero are Δα changing across the session: through the
fit (a ramp of the azimuth conditions), and in the verification's reference azimuth — not in
the probe's own azimuth, which is taken against the field of the moment (the held-out truth
of tests/bench is too). The temperature coefficient times the session's temperature range
enters as a bias of each axis.

Stand terms the fit estimates are not counted twice. The solver fits the planes' levelling
offsets and the marks' 90° error (accel.py; the limb azimuths are corrected for the sweep
axis's tilt too), and the field's drift where it is significant (mag.py). Those are
parameters of E here: the coefficients' covariance is marginal over them (their own fitted
uncertainty, and its correlation with the coefficients, is in Type A). The fit holds each
stand term within the profile's value, a prior row per term (accel.stand_prior_rows), and E
carries those rows as the fit did: a stand error is then taken up by its term only in part
(in full where the data determine the term well, hardly where they do not), and what the
prior holds back moves the coefficients through E — that is its Type B term (levelling of
plane 0, sweep tilt, the 180° mark), computed from the profile's value, not an error added
again on top of the fit's own estimate of it. The prior rows carry no scatter in Type A: the
stand error they stand for is that Type B. The error both marks share (the toolface zero),
which no fit can see, and a change of Δα where no drift is fitted, reach the coefficients
in full (JCGM 100 §3.2.4: a recognised systematic effect is corrected, and the uncertainty
of the correction is what remains; method.md "Uncertainty": the covariance from the
Jacobian at the optimum).

The temperature coefficients, where the probe model states their spread (tprior.py), are
held within it by prior rows the same way, and E carries those rows as the fit did. Their
Type A variance is that of the coefficient itself drawn from the stated spread (weight ×
σ_p, squared): the sandwich is then the coefficients' posterior covariance — what the
positions tell of them and what the class's spread leaves where they tell little — and a
frame's T − T₀ carries it to the angles.

All of it is then propagated per attitude through the analytic angle gradients: the
uncertainty of zenith, azimuth and toolface depends on where the probe points (azimuth and
toolface grow as 1/sin of the zenith towards vertical).
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .. import angles as ang
from ..budget import AngleJacobians, Budget
from ..model import N_LINEAR, Layout, TriadModel, apply_batch
from ..stand import StandProfile
from . import accel, joint
from .data import PLANE_AXES, SolveData, azimuth_reference
from .jacobian import DEG, azimuth_grad, inclination_grad, joint_jacobian, model_jacobian, toolface_grad
from .params import N_STAND
from .select import Candidate

ACCEL_GROUPS = ("norm", "perp", "sphere")
#: the rows that carry no data: the ridge, the stand's and the temperature coefficients' priors
NO_DATA = ("ridge", "stand_prior", "temperature_prior_a", "temperature_prior_m")
MAG_GROUPS = ("azimuth", "total", "dip")
ANGLES = ("zenith", "azimuth", "toolface")
BY_ZENITH_DEG = (10.0, 30.0, 60.0, 90.0, 120.0, 150.0, 170.0)
#: how each budget component enters (a code the views translate) and its English text
ENTERED = {
    "fit_covariance": "coefficient covariance of the fit (residual scatter of each kind of condition)",
    "plane0_perpendicular": "perpendicular residuals of plane 0, through the fit — which fits plane 0's levelling "
    "held within this value (a prior): the share the prior holds back reaches the coefficients; the fitted "
    "term's own uncertainty is in the fit covariance",
    "sweep_tilt": "perpendicular residuals of planes 1 and 2 and the azimuth residuals (the tilt turns the limb "
    "azimuths), through the fit — which fits the tilt held within this value (a prior): the share the prior holds "
    "back reaches the coefficients",
    "toolface_marks": "perpendicular residuals of planes 1 and 2 (a roll about the tool axis): once common to "
    "both marks (the dial's zero, which no fit can see), and once for the 180° mark alone (fitted as the error "
    "of the marks' 90°, held within this value: the share the prior holds back), through the fit",
    "limb_residuals": "each azimuth residual independently, through the fit; and the verification reference azimuth",
    "verification_zenith": "the verification reference zenith only",
    "azimuth_direct": "the azimuth directly (sensitivity 1)",
    "session_drift": "the azimuth conditions as a change of Δα across the session, through the fit (taken up "
    "where the fit estimates the field's drift); and the verification reference azimuth",
    "bias_per_axis": "a bias of each axis of both triads, of a reading averaged as long as a stand position",
    "model_choice": "a bias of each axis of a triad: how far the vectors of the model candidates that the "
    "cross-validation cannot tell apart from the chosen one (within one standard error of its score) lie from "
    "the chosen one's, RMS over the sphere",
    "temperature": "each axis's counts drift with the board temperature during the session (through the fit), "
    "and a bias of each axis in use: coefficient × the session's temperature range",
}


def invert(params: np.ndarray, layout: Layout, v: np.ndarray, iterations: int = 4) -> np.ndarray:
    """Raw counts (N, 3) that the model maps to v (N, 3) — fixed-point on the forward model."""
    bias, scale, g = params[0:3], params[3:6], params[6:12]
    m = np.array([[1, g[0], g[1]], [g[2], 1, g[3]], [g[4], g[5], 1]])
    minv = np.linalg.inv(m)
    raw: NDArray[np.float64] = bias + scale * (v @ minv.T)
    for _ in range(iterations):
        err = apply_batch(params, raw, layout)[0] - v
        raw = raw - scale * (err @ minv.T)
    return raw


def attitude_grid(dip_deg: float, inclinations: tuple[float, ...] = BY_ZENITH_DEG) -> tuple[np.ndarray, np.ndarray]:
    inc = np.array(inclinations)
    az = np.arange(0.0, 360.0, 45.0)
    tf = np.arange(0.0, 360.0, 45.0)
    ii, aa, tt = (x.ravel() for x in np.meshgrid(inc, az, tf, indexing="ij"))
    return ang.vectors_from_angles(ii, aa, tt, dip_deg)


def parameter_names(la: Layout, lm: Layout) -> list[str]:
    out = []
    for triad, lay in (("accelerometer", la), ("magnetometer", lm)):
        out += [f"{triad}.bias.{a}" for a in "xyz"] + [f"{triad}.scale.{a}" for a in "xyz"]
        out += [f"{triad}.g{i}" for i in range(6)]
        out += [f"{triad}.c.{a}.{t}" for a in "xyz" for t in lay.term_names]
        out += [f"{triad}.{k}.{a}" for k in ("bias_per_c", "scale_per_c")[: lay.n_temp] for a in "xyz"]
    return out + ["azimuth_offset_deg", "dip_deg"]


def angle_jacobians(
    pa: np.ndarray,
    la: Layout,
    pm: np.ndarray,
    lm: Layout,
    raw: np.ndarray,
    temp_offsets: tuple[np.ndarray | None, np.ndarray | None] = (None, None),
) -> AngleJacobians:
    """Angles and their analytic derivatives for raw frames (N, 6); temp_offsets: each triad's
    T − T₀ of the frames (None: at the reference — model.apply_batch)."""
    raw = np.atleast_2d(raw)
    g, jg = model_jacobian(pa, raw[:, :3], la, temp_offsets[0])
    b, jb = model_jacobian(pm, raw[:, 3:6], lm, temp_offsets[1])
    inc, az, tf = ang.angles(g, b)
    with np.errstate(divide="ignore", invalid="ignore"):
        di, dt = inclination_grad(g), toolface_grad(g)
        dag, dab = azimuth_grad(g, b)
    na, nm = len(pa), len(pm)
    n = len(raw)
    jp = np.zeros((n, 3, na + nm + 2))
    jp[:, 0, :na] = np.einsum("nk,nkp->np", di, jg)
    jp[:, 1, :na] = np.einsum("nk,nkp->np", dag, jg)
    jp[:, 1, na : na + nm] = np.einsum("nk,nkp->np", dab, jb)
    jp[:, 2, :na] = np.einsum("nk,nkp->np", dt, jg)
    zero = np.zeros_like(di)
    return AngleJacobians(inc, az, tf, jp, np.stack([di, dag, dt], 1), np.stack([zero, dab, zero], 1))


def nuisance(
    d: SolveData, groups: list[str], x: np.ndarray, la: Layout, band: np.ndarray, cos_dip0: float
) -> dict[str, np.ndarray]:
    """Per stand error z (degrees), ∂r/∂z (rows, columns) of the residuals corrected for it.

    Data made with a stand error z move the residuals by −N·z at fixed coefficients
    (tests/core/test_uncertainty.py checks this against the simulator's stand).
    """
    g = apply_batch(x[: la.n_params], d.ra, la, d.dtemp)[0]
    rows = len(groups)
    a = np.flatnonzero(d.is_a)
    perp0 = groups.index("perp")
    az0 = groups.index("azimuth")
    bi = np.flatnonzero(band)
    cd = cos_dip0
    out: dict[str, np.ndarray] = {}
    lev_h = np.zeros((rows, 1))
    sweep = np.zeros((rows, 1))
    mark1 = np.zeros((rows, 1))
    mark2 = np.zeros((rows, 1))
    for k, i in enumerate(a):
        plane = int(d.plane[i])
        r = perp0 + k
        if plane == 0:
            lev_h[r, 0] = 1.0 / DEG  # g_z = −ε: tool axis tilted out of the horizontal
        else:
            sweep[r, 0] = -1.0 / DEG  # the sweep axis, perpendicular to g, rises by ε
            # a roll μ of the tool about its axis mixes −μ·g_x into g_y (plane 1) and μ·g_y
            # into g_x (plane 2); the marks share the dial's zero (a common roll) and each
            # has its own error
            roll = g[i, 0] / DEG if plane == 1 else -g[i, 1] / DEG
            mark1[r, 0] = roll
            if plane == 2:
                mark2[r, 0] = roll
    inc = ang.inclination(g)
    limb = np.zeros((rows, len(bi)))
    _, side = azimuth_reference(d, g)  # −1 where the tool points away from the limb's azimuth
    for k, i in enumerate(bi):
        r = az0 + k
        over_top = side is not None and side[i] < 0
        if d.stage[i] == "M" or (d.stage[i] == "A" and int(d.plane[i]) > 0):
            # a tilt ε about the limb direction moves the true azimuth by −ε·cos I·cos(A−a)/sin I
            sweep[r, 0] = (
                cd / DEG * np.cos(np.radians(inc[i])) / np.sin(np.radians(inc[i])) * (-1.0 if over_top else 1.0)
            )
        limb[r, k] = -cd / DEG
    out["level_horizontal_deg"] = lev_h
    out["level_sweep_deg"] = sweep
    out["toolface_mark_deg:common"] = mark1
    out["toolface_mark_deg:180"] = mark2
    out["limb_reading_deg"] = limb
    # Δα changing across the session (the limb zero's stability, the field's declination):
    # a ramp from −z at the first position to +z at the last, in time where the positions
    # carry it (else in capture order, the positions' order)
    t = d.time_h if d.time_h is not None else np.arange(d.n, dtype=float)
    span = float(np.ptp(t)) if d.n > 1 else 0.0
    tau = 2.0 * (t - 0.5 * (t.max() + t.min())) / span if span > 0 else np.zeros(d.n)
    ramp = np.zeros((rows, 1))
    ramp[az0 : az0 + len(bi), 0] = -cd / DEG * tau[bi]
    out["azimuth_zero_deg"] = ramp
    out["field_change_deg"] = ramp
    return out


def fitted_columns(
    d: SolveData, groups: list[str], x: np.ndarray, la: Layout, band: np.ndarray, cos_dip0: float, fits_drift: bool
) -> np.ndarray:
    """∂r/∂(the fit's nuisance terms) (rows, K): the stand's four terms (accel.py: the planes'
    levelling offsets t0, t1, t2 and the marks' β), then the field's three drift rates where
    the solve fitted them (mag.py). The budget carries them as parameters of the fit so that
    the coefficients' covariance is marginal over them, as in the fit that estimated them."""
    g = apply_batch(x[: la.n_params], d.ra, la, d.dtemp)[0]
    a = np.flatnonzero(d.is_a)
    perp0 = groups.index("perp")
    cols = np.zeros((len(groups), N_STAND + (3 if fits_drift else 0)))
    for k, i in enumerate(a):
        plane = int(d.plane[i])
        cols[perp0 + k, plane] = -1.0
        if plane > 0:
            cols[perp0 + k, 3] = g[i, PLANE_AXES[plane][0][0]]
    bi = np.flatnonzero(band)
    _, side = azimuth_reference(d, g)
    if side is not None and len(bi):
        # the sweep axis's tilt (t1 + t2)/2 turns the limb azimuths it sweeps (mag.sweep_shift_deg)
        az0 = groups.index("azimuth")
        cot = g[bi, 2] / np.maximum(np.hypot(g[bi, 0], g[bi, 1]), 1e-9)
        cols[az0 : az0 + len(bi), 1] = cols[az0 : az0 + len(bi), 2] = 0.5 * cos_dip0 * side[bi] * cot
    if fits_drift and d.time_h is not None:
        h = d.time_h
        bi = np.flatnonzero(band)
        az0, tot0, dip0 = groups.index("azimuth"), groups.index("total"), groups.index("dip")
        cols[az0 : az0 + len(bi), N_STAND] = -cos_dip0 / DEG * h[bi]
        cols[tot0 : tot0 + d.n, N_STAND + 2] = -h
        dip = float(x[-1])
        cols[dip0 : dip0 + d.n, N_STAND + 1] = -np.cos(np.radians(dip)) / DEG * h
    return cols


def _augmented_jacobian(
    x_aug: np.ndarray, n_core: int, d: SolveData, ca: Candidate, cm: Candidate, band: np.ndarray, cos_dip0: float
) -> tuple[np.ndarray, list[str], np.ndarray]:
    """(∂r/∂x_aug, groups, row positions) over x_aug = [core vector, stand's terms, drift rates]."""
    jc, groups, pos = joint_jacobian(x_aug[:n_core], d, ca.layout, ca.ridges, cm.layout, cm.ridges, band, cos_dip0)
    cols = fitted_columns(d, groups, x_aug[:n_core], ca.layout, band, cos_dip0, len(x_aug) > n_core + N_STAND)
    jac = np.concatenate([jc, cols], 1)
    prior = stand_prior_jacobian(d, jac.shape[1], n_core)
    if len(prior):
        jac = np.concatenate([jac, prior], 0)
        groups = groups + ["stand_prior"] * len(prior)
        pos = np.concatenate([pos, np.full(len(prior), -1)])
    return jac, groups, pos


def stand_prior_jacobian(d: SolveData, n_cols: int, n_core: int) -> np.ndarray:
    """∂/∂x_aug (rows, n_cols) of the stand terms' prior rows (accel.stand_prior_rows), which
    the fit solved with: (0, n_cols) where it had none. They carry no data (no scatter of
    their own): they make the estimator hold each fitted stand term within the profile, so
    that a stand error reaches the coefficients by what the prior holds back of it."""
    if d.stand_weight is None:
        return np.zeros((0, n_cols))
    out = np.zeros((N_STAND, n_cols))
    eye = np.eye(N_STAND)
    out[:, n_core : n_core + N_STAND] = accel.stand_prior_rows(eye, d).T
    return out


def _residuals(
    x_aug: np.ndarray, n_core: int, d: SolveData, ca: Candidate, cm: Candidate, band: np.ndarray, cos_dip0: float
) -> np.ndarray:
    drift = x_aug[n_core + N_STAND :] if len(x_aug) > n_core + N_STAND else None
    dd = d if drift is not None else replace(d, time_h=None)
    r: NDArray[np.float64] = joint.residuals(
        x_aug[None, :n_core],
        dd,
        ca,
        cm,
        band,
        cos_dip0,
        fixed_drift=drift,
        fixed_stand=x_aug[n_core : n_core + N_STAND],
    )[0]
    prior = accel.stand_prior_rows(x_aug[n_core : n_core + N_STAND], d)[0]
    return np.concatenate([r, prior])


def estimator(
    x_aug: np.ndarray,
    n_core: int,
    d: SolveData,
    ca: Candidate,
    cm: Candidate,
    band: np.ndarray,
    cos_dip0: float,
    coupled: bool,
) -> np.ndarray:
    """E (P_aug, rows): how the solution moves, Δx = −E·Δr, when the data move the residuals
    by Δr — the linear response of the estimator the solve actually used, at its optimum.

    The optimum satisfies (J ⊙ M)ᵀ r(x) = 0, M saying which residuals each parameter is
    fitted to: all of them for the coupled refinement; for the two-step solution the
    accelerometer conditions (and ridge) for the accelerometer coefficients and the stand's
    terms, the magnetometer conditions for the rest, at the accelerometers' gravity. To first
    order Δx = −((J ⊙ M)ᵀ J)⁻¹ (J ⊙ M)ᵀ Δr (for the coupled fit the familiar (JᵀJ)⁻¹Jᵀ).

    The columns are equilibrated before the solve: unscaled, JᵀJ spans 13 decades (biases in
    counts beside nonlinearity coefficients of order one), and a pseudo-inverse cut at 1e-12
    of its largest eigenvalue dropped a real direction of the fit (an axis's scale against its
    nonlinearity terms). The budget then missed most of the toolface's response to the limb
    readings and to the fit's own scatter (tests/core/test_uncertainty.py checks E against
    re-fitting a session whose limb readings are shifted).
    """
    na = ca.layout.n_params
    jac, groups, _ = _augmented_jacobian(x_aug, n_core, d, ca, cm, band, cos_dip0)
    jm = jac
    if not coupled:
        grp = np.array(groups)
        accel_rows = np.isin(grp, ACCEL_GROUPS)
        ridge = np.flatnonzero(grp == "ridge")
        accel_rows[ridge[: 3 * ca.layout.n_terms]] = True
        accel_rows[grp == "stand_prior"] = True  # the accelerometer fit holds the stand's terms
        accel_rows[grp == "temperature_prior_a"] = True  # and its temperature coefficients
        accel_par = np.zeros(jac.shape[1], bool)
        accel_par[:na] = True
        accel_par[n_core : n_core + N_STAND] = True
        # accelerometer rows × accelerometer terms, magnetometer rows × the rest
        jm = np.where(np.equal.outer(accel_rows, accel_par), jac, 0.0)
    col = np.linalg.norm(jac, axis=0)
    col = np.where(col > 0, col, 1.0)
    k = (jm / col).T @ (jac / col)
    return np.linalg.lstsq(k, (jm / col).T, rcond=1e-13)[0] / col[:, None]


def temperature_nuisance(
    d: SolveData,
    jac: np.ndarray,
    row_pos: np.ndarray,
    x: np.ndarray,
    na: int,
    fitted: tuple[bool, bool] = (False, False),
) -> dict[str, np.ndarray]:
    """A residual temperature coefficient z (unit field per °C) on one axis shifts that axis's
    raw counts at position k by z·s·(T_k − T̄): as a bias change, ∂r/∂z = J_bias·s·(T_k − T̄).

    fitted: whether the accelerometer / magnetometer carry temperature terms. There the
    fitted coefficient d bias/dT takes such a drift up whole (its column is this one over s):
    what is left of it is the coefficient's own uncertainty, in the fit covariance, so the
    triad has no entry here.
    """
    t = d.temp
    if not np.isfinite(t).any():
        return {}
    dt = np.where(row_pos >= 0, t[np.clip(row_pos, 0, None)] - np.nanmean(t), 0.0)
    dt = np.nan_to_num(dt)
    out = {}
    for triad, off, has_terms in (("a", 0, fitted[0]), ("m", na, fitted[1])):
        if has_terms:
            continue
        for ax in range(3):
            col = off + ax
            out[f"temperature_coefficient_per_c:{triad}{ax}"] = (jac[:, col] * x[off + 3 + ax] * dt)[:, None]
    return out


def fitted_drift_var(params: np.ndarray, layout: Layout, span_c: float) -> float:
    """Variance (unit field², mean over the axes) of the drift a triad's fitted temperature
    terms would correct, for a frame whose temperature is unknown: anywhere within the
    session's range of T₀ (rectangular, half-width span_c). 0 without temperature terms."""
    if not layout.n_temp:
        return 0.0
    m = TriadModel(layout, params)
    per_c = np.hypot(m.bias_per_c / np.abs(m.scale), m.scale_per_c)
    return float(np.mean(per_c**2)) * span_c**2 / 3.0


def reading_noise(d: SolveData, pa: np.ndarray, pm: np.ndarray) -> tuple[float, float]:
    """Standard uncertainty of one reading averaged like a stand position (the median sample
    spread inside the positions over √samples), in units of the field, per triad."""
    n = float(np.median(d.n_samples)) if d.n else 1.0
    out = []
    for cols, params in ((slice(0, 3), pa), (slice(3, 6), pm)):
        sd = np.nanmedian(d.noise[:, cols], 0) if np.isfinite(d.noise[:, cols]).any() else np.zeros(3)
        out.append(float(np.sqrt(np.mean((sd / np.abs(params[3:6])) ** 2)) / np.sqrt(max(n, 1.0))))
    return out[0], out[1]


def build(
    x: np.ndarray,
    d: SolveData,
    ca: Candidate,
    cm: Candidate,
    band: np.ndarray,
    cos_dip0: float,
    profile: StandProfile,
    temperature_range_c: float,
    dip_deg: float,
    cv_ratio: tuple[float, float] = (1.0, 1.0),
    fixed: dict[str, np.ndarray | None] | None = None,
    coupled: bool = True,
    model_choice: tuple[float, float] = (0.0, 0.0),
) -> Budget:
    """The budget at the final parameters x = [accel, mag, Δα, δ] of the joint residuals.

    fixed: the stand's terms and the field's drift the fit found (joint.fixed_terms): the
    budget carries them as parameters of the fit (see the module's docstring); without them
    the stand's terms are taken as zero and no drift. coupled: whether the solution is the
    coupled refinement's (one fit of both triads) or the two-step one. model_choice: the
    per-axis variance (unit field²) of each triad's model choice (modelchoice.py).
    """
    la, lm = ca.layout, cm.layout
    na, nml = la.n_params, lm.n_params
    held = fixed if fixed is not None else {"fixed_stand": np.zeros(N_STAND), "fixed_drift": None}
    drift = held.get("fixed_drift")
    x_aug = np.concatenate([x, held["fixed_stand"], [] if drift is None else drift])
    n_core = len(x)
    r = _residuals(x_aug, n_core, d, ca, cm, band, cos_dip0)
    jac, groups, row_pos = _augmented_jacobian(x_aug, n_core, d, ca, cm, band, cos_dip0)
    grp = np.array(groups)
    data = ~np.isin(grp, NO_DATA)
    # residual variance of each kind of condition, corrected for the degrees of freedom its
    # triad's coefficients take out (accelerometer conditions: accelerometer coefficients)
    s2 = np.zeros(len(grp))
    n_drift = jac.shape[1] - n_core - N_STAND
    for kinds, n_par in ((ACCEL_GROUPS, na + N_STAND), (MAG_GROUPS, nml + 2 + n_drift)):
        rows = np.isin(grp, kinds)
        m_t = int(rows.sum())
        for gname in kinds:
            sel = grp == gname
            if sel.any():
                s2[sel] = float(np.sum(r[sel] ** 2)) / sel.sum() * m_t / max(m_t - n_par, 1)
    s2[np.isin(grp, ACCEL_GROUPS)] *= cv_ratio[0] ** 2
    s2[np.isin(grp, MAG_GROUPS)] *= cv_ratio[1] ** 2
    # the ridge rows are a prior on the nonlinearity coefficients, weighted in the fit like
    # the triad's own conditions: their scatter is that triad's, so the covariance also
    # carries the shrinkage the ridge leaves in the coefficients
    ra = data & np.isin(grp, ACCEL_GROUPS)
    rm = data & ~np.isin(grp, ACCEL_GROUPS)
    ridge = np.flatnonzero(grp == "ridge")
    n_ridge_a = 3 * la.n_terms
    s2[ridge[:n_ridge_a]] = np.mean(s2[ra])
    s2[ridge[n_ridge_a:]] = np.mean(s2[rm])
    # the temperature prior rows (tprior.py) scatter as the coefficient would, drawn from the
    # probe model's spread (weight × σ_p): the sandwich is then the posterior covariance of the
    # coefficients, what the positions tell of them and what the class's spread leaves
    for name, pr in (("temperature_prior_a", d.temp_prior_a), ("temperature_prior_m", d.temp_prior_m)):
        if pr is not None:
            s2[grp == name] = pr.row_sigma**2
    e_full = estimator(x_aug, n_core, d, ca, cm, band, cos_dip0, coupled)
    e = e_full[:n_core]  # (P, rows): Δx = −E·Δr
    # Type A: the sandwich E Σ Eᵀ over every row (data and ridge), marginal over the
    # stand's and the drift's terms the fit estimated alongside
    cov_a = (e * s2[None, :]) @ e.T
    nuis = nuisance(d, groups, x, la, band, cos_dip0)
    nuis.update(temperature_nuisance(d, jac[:, :n_core], row_pos, x, na, (la.n_temp > 0, lm.n_temp > 0)))
    cov_b: dict[str, np.ndarray] = {}
    for key, nmat in nuis.items():
        comp = key.split(":")[0]
        s = e @ nmat
        cov_b[key] = profile.u(comp) ** 2 * (s @ s.T)
    cov = cov_a + sum(cov_b.values())
    # the probe's azimuth is taken against the field of the moment, so a change of Δα is no
    # error of it beyond what it did to the fit (cov_b); the verification's error is taken
    # against the limb and the session's Δα, so there it adds in full (reference_u)
    u_zero, u_field = profile.u("azimuth_zero_deg"), profile.u("field_change_deg")
    direct = 0.0
    # in use, a residual coefficient of the profile's size drifts each axis by up to the
    # session's range; a triad with temperature terms corrects the drift of a frame whose
    # temperature is given (what is left is its coefficients' covariance, through the frame's
    # T − T₀) and, for a frame without one, leaves the fitted drift over that range uncorrected
    span = max(temperature_range_c, 0.0)
    u_temp = profile.u("temperature_coefficient_per_c") * span
    u_fix = tuple(0.0 if lay.n_temp else u_temp for lay in (la, lm))
    noise = reading_noise(d, x[:na], x[na : na + nml])
    mc = (max(float(model_choice[0]), 0.0), max(float(model_choice[1]), 0.0))
    bias = (u_fix[0] ** 2 + noise[0] ** 2 + mc[0], u_fix[1] ** 2 + noise[1] ** 2 + mc[1])
    t_bias = (
        fitted_drift_var(x[:na], la, span),
        fitted_drift_var(x[na : na + nml], lm, span),
    )
    ref = {
        "zenith_deg": profile.u("quadrant_deg"),
        "azimuth_deg": float(np.sqrt(profile.u("limb_reading_deg") ** 2 + u_zero**2 + u_field**2)),
    }
    budget = Budget(
        parameter_names(la, lm),
        cov,
        direct,
        bias,
        ref,
        profile=profile.to_json(),
        temperature_range_c=float(temperature_range_c),
        temperature_bias_var=t_bias,
    )

    # per attitude over a grid, and each component's share of it
    gv, bv = attitude_grid(dip_deg)
    raw = np.concatenate([invert(x[:na], la, gv), invert(x[na : na + nml], lm, bv)], 1)
    aj = angle_jacobians(x[:na], la, x[na : na + nml], lm, raw)
    big_u = budget.expanded(aj)
    summary: dict[str, Any] = {}
    for k, name in enumerate(ANGLES):
        col = big_u[:, k]
        summary[f"{name}_deg"] = {"U_rms": float(np.sqrt(np.nanmean(col**2))), "U_max": float(np.nanmax(col))}
    inc_grid = np.round(ang.inclination(gv), 6)
    summary["by_zenith"] = [
        {
            "zenith_deg": z,
            **{f"U_{name}_deg": float(np.nanmax(big_u[np.isclose(inc_grid, z), k])) for k, name in enumerate(ANGLES)},
        }
        for z in BY_ZENITH_DEG
    ]
    summary["azimuth_offset_deg"] = float(np.sqrt(max(cov[na + nml, na + nml], 0.0)))
    summary["dip_deg"] = float(np.sqrt(max(cov[na + nml + 1, na + nml + 1], 0.0)))
    budget.summary = summary

    zero_c = np.zeros_like(cov)
    no_bias = (0.0, 0.0)

    def share(
        cov_k: np.ndarray | None, direct_k: float = 0.0, bias_k: tuple[float, float] = no_bias
    ) -> dict[str, float]:
        v = budget.variances(aj, zero_c if cov_k is None else cov_k, direct_k, bias_k)
        return {name: float(np.sqrt(np.nanmean(v[:, k]))) for k, name in enumerate(ANGLES)}

    comps: list[dict[str, Any]] = [
        {
            "key": "fit",
            "type": "A",
            "value": None,
            "distribution": "normal",
            "standard_uncertainty": None,
            "unit": "",
            "entered": "fit_covariance",
            "contribution_deg": share(cov_a),
        },
        {
            "key": "reading_noise",
            "type": "A",
            "value": None,
            "distribution": "normal",
            "standard_uncertainty": float(max(noise)),
            "unit": "of the unit field",
            "entered": "bias_per_axis",
            "contribution_deg": share(None, 0.0, (noise[0] ** 2, noise[1] ** 2)),
        },
        {
            "key": "model_choice",
            "type": "B",
            "value": None,
            "distribution": "normal",
            "standard_uncertainty": float(np.sqrt(max(mc))),
            "unit": "of the unit field",
            "entered": "model_choice",
            "contribution_deg": share(None, 0.0, mc),
        },
    ]
    mark = cov_b["toolface_mark_deg:common"] + cov_b["toolface_mark_deg:180"]
    entered = {
        "limb_reading_deg": ("limb_residuals", cov_b["limb_reading_deg"]),
        "quadrant_deg": ("verification_zenith", None),
        "level_horizontal_deg": ("plane0_perpendicular", cov_b["level_horizontal_deg"]),
        "level_sweep_deg": ("sweep_tilt", cov_b["level_sweep_deg"]),
        "toolface_mark_deg": ("toolface_marks", mark),
        "azimuth_zero_deg": ("session_drift", cov_b["azimuth_zero_deg"]),
        "field_change_deg": ("session_drift", cov_b["field_change_deg"]),
        "temperature_coefficient_per_c": ("temperature", None),
    }
    for key, (how, cov_k) in entered.items():
        c = profile.components[key]
        if key == "temperature_coefficient_per_c":
            cov_t = sum((v for kk, v in cov_b.items() if kk.startswith(key)), zero_c)
            contrib = share(cov_t, 0.0, (u_fix[0] ** 2, u_fix[1] ** 2))
        else:
            contrib = share(cov_k)
        comps.append(
            {
                "key": key,
                "type": "B",
                "value": c.value,
                "distribution": c.distribution,
                "standard_uncertainty": c.standard,
                "unit": "1/°C" if key.endswith("per_c") else "°",
                "entered": how,
                "contribution_deg": contrib,
            }
        )
    budget.components = comps
    return budget


def _frame_jacobians(accel: TriadModel, mag: TriadModel, raw: np.ndarray, temp_c: np.ndarray | None) -> AngleJacobians:
    raw = np.atleast_2d(raw)
    n = len(raw)
    dt = (accel.temperature_offsets(temp_c, n), mag.temperature_offsets(temp_c, n))
    return angle_jacobians(accel.params, accel.layout, mag.params, mag.layout, raw, dt)


def for_calibration(
    budget: Budget, accel: TriadModel, mag: TriadModel, raw: np.ndarray, temp_c: np.ndarray | None = None
) -> np.ndarray:
    """Expanded U (N, 3) of zenith, azimuth, toolface for raw frames (N, 6) at temperatures
    temp_c (N,) (None or NaN: unknown — see Budget.variances for what that adds)."""
    return budget.expanded(_frame_jacobians(accel, mag, raw, temp_c), _unknown_temp(raw, temp_c))


def _unknown_temp(raw: np.ndarray, temp_c: np.ndarray | None) -> np.ndarray:
    n = len(np.atleast_2d(raw))
    if temp_c is None:
        return np.ones(n, bool)
    out: NDArray[np.bool_] = ~np.isfinite(np.broadcast_to(np.asarray(temp_c, float), (n,)))
    return out


def verification_uncertainty(
    budget: Budget, accel: TriadModel, mag: TriadModel, raw: np.ndarray, temp_c: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """(U of the measured angles (V, 3), U of the errors against the references (V, 2)).

    The azimuth error is measured − limb − Δα, so its derivative carries −1 on Δα and the
    limb reading's own uncertainty; the zenith error carries the quadrant's.
    """
    aj = _frame_jacobians(accel, mag, raw, temp_c)
    var = budget.variances(aj)
    ia = budget.parameters.index("azimuth_offset_deg")
    aj.jp[:, 1, ia] = -1.0
    var_e = budget.variances(aj)
    ez = var[:, 0] + budget.reference_u.get("zenith_deg", 0.0) ** 2
    ea = var_e[:, 1] + budget.reference_u.get("azimuth_deg", 0.0) ** 2
    return budget.k * np.sqrt(var), budget.k * np.sqrt(np.stack([ez, ea], 1))


__all__ = ["Budget", "build", "for_calibration", "verification_uncertainty", "invert", "attitude_grid", "N_LINEAR"]
