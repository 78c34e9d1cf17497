"""Our solver: the hybrid method as well-posed least squares, validated at every choice.

1. initial solution (eq. 1) from the extreme points;
2. preliminary fits that find misplaced positions (quality gates) and set them aside;
3. accelerometer model chosen by cross-validation (form, degree, ridge) on eq. 3–4;
4. magnetometer model chosen the same way on eq. 6 plus total field and dip;
5. coupled refinement of both triads, kept only if held-out positions say it helps;
6. covariance, propagated angle uncertainty, per-position fit table, verification.

Board temperature is in every frame (INC ASCII v1 `temp`, the session's `temp_c`). The
method takes the sensors as compensated (method.md), but a board that warms during the
session drifts: measured on the drifting family (10 probes, board +5…8 °C, seeds 501–510),
removing the simulator's temperature coefficients takes our median max errors (zenith,
azimuth, toolface) from 0.022°, 0.132°, 0.075° to 0.015°, 0.084°, 0.047°. So after steps 3
and 4 each triad's chosen model is fitted again with temperature terms (bias and scale per
axis about the positions' mean temperature, model.py) where the positions span enough
temperature, and kept only where an F-test says they lower the residuals beyond chance
(select.temperature_trials; a looser level where a prior holds them, below). The warming follows the plan's order, so the planes'
levelling terms and the field's drift take up part of it: the test is on the fit itself,
not on held-out plane conditions, which the levelling terms make blind to it. A frame
without a temperature is taken at the reference (formats.md: `temp_c` may be empty).
Where the probe model's profile states the class's spread of the coefficients, the kept
terms are held within it (tprior.py): 48 positions over a few °C determine the scale's
coefficients poorly, and one fitted loosely turns the toolface of a warmer frame.
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from dataclasses import replace
from typing import Any

import numpy as np

from .. import angles as ang
from ..calibration import Calibration
from ..errors import SolveError
from ..model import Layout, TriadModel, apply_batch
from ..probe_model import ProbeModelProfile
from ..probe_model import load_profile as load_probe_profile
from ..results import CandidateScore, CoupledScores, GateFailure, Method, Selection
from ..stand import StandProfile, load_profile
from . import accel, gates, joint, lsq, mag, modelchoice, robust, select, tprior, uncertainty
from .data import SolveData
from .params import TriadSlices
from .report import Solution, finish

log = logging.getLogger(__name__)
Progress = Callable[[float, str], None]
#: residual sizes beyond which the preliminary fits stop listening (Cauchy loss): a
#: misplaced position must not drag the others along, or it could not be singled out
ROBUST_ACCEL = 3e-4
ROBUST_MAG = 1e-3
#: a drift rate of the field is kept only this many standard errors from zero
DRIFT_SIGNIFICANCE = 4.0
#: the magnetometer model the drift is tested under (the preliminary fits' flexible one)
DRIFT_TEST_MODEL = select.Candidate(Layout("own-sign", 3), 0.01)


def _prelim_accel(
    d: SolveData, tol: dict[str, Any], cancel: Callable[[], bool] | None, x_init: np.ndarray | None = None
) -> tuple[SolveData, list[GateFailure], np.ndarray]:
    """Fit a flexible model robustly, set aside positions that stand far above the rest.

    The model must be flexible enough that a strongly nonlinear probe's extreme points are
    not mistaken for misplaced ones (0.5 % nonlinearity of high order leaves ~1.5e-3 g at
    ±1 under a degree-2 model). x_init: d's initial solution (accel.initial_solution) if the
    caller has it; returned is that of the positions kept, made again only where some were
    set aside (each costs ~30 evaluations from the extreme points).
    """
    cand = select.Candidate(Layout("own-sign", 4), 0.01)
    failures: list[GateFailure] = []
    # gross slips first, judged by a fit that trusts no single position (robust.py): the
    # flexible fit below, started from the extreme points, would blame the neighbours
    if x_init is None:
        x_init = accel.initial_solution(d, cancel)
    gross = robust.gross_slips(d, tol, cancel, x_init)
    if len(gross) > int(tol["max_outliers"]):
        raise SolveError.coded(
            "misplaced positions", "too_many_slips", [s.pid for s in gross], ids=[s.pid for s in gross]
        )
    failures += [s.failure() for s in gross]
    x0: np.ndarray | None = x_init
    if gross:
        slipped = {s.pid for s in gross}
        d = d.subset(np.array([i not in slipped for i in d.ids]))
        x0 = None
    for _ in range(int(tol["max_outliers"]) + 1 - len(gross)):
        if x0 is None:  # the initial solution of the positions left
            x0 = accel.initial_solution(d, cancel)
        x, r, _ = select.fit_accel(d, cand, x0, cancel, robust_scale=ROBUST_ACCEL)
        labels = accel.residual_labels(d)
        worst = gates.worst_position(
            gates.per_position_max(labels, r[: len(labels)]), tol["accel_outlier_floor_g"], tol["outlier_sigma"]
        )
        if worst is None:
            return d, failures, x0
        pid, val = worst
        i = d.ids.index(pid)
        if d.stage[i] == "A":
            g = apply_batch(accel.split(x, cand.layout)[0], d.ra[i : i + 1], cand.layout)[0, 0]
            failures.append(
                robust.Slip(pid, int(d.plane[i]), robust.out_of_plane_deg(g, int(d.plane[i])), val).failure()
            )
        else:
            failures.append(GateFailure.coded("misplaced position", "gravity_magnitude", (pid,), id=pid, off=val))
        d = d.subset(np.array([i != pid for i in d.ids]))
        x0 = None
    ids = [f.positions[0] for f in failures]
    raise SolveError.coded("misplaced positions", "too_many_slips", ids, ids=ids)


def _prelim_mag(
    d: SolveData, g: np.ndarray, dip0: float, tol: dict[str, Any], cancel: Callable[[], bool] | None
) -> tuple[np.ndarray, list[gates.GateFailure]]:
    """Same for the magnetometer conditions; returns a keep-mask over d."""
    cand = select.Candidate(Layout("own-sign", 3), 0.01)
    keep = np.ones(d.n, bool)
    failures: list[gates.GateFailure] = []
    cd = np.cos(np.radians(dip0))
    for _ in range(int(tol["max_outliers"]) + 1):
        dk, gk = d.subset(keep), g[keep]
        band = mag.band_mask(gk)
        x0 = mag.initial(dk, gk, dip0)
        x, r, _ = select.fit_mag(dk, gk, cand, x0, band, cd, cancel, robust_scale=ROBUST_MAG)
        labels = mag.residual_labels(dk, band)
        rr = r[: len(labels)]
        az_deg = {
            pid: float(np.degrees(abs(float(v)) / cd)) for (pid, k), v in zip(labels, rr, strict=True) if k == "azimuth"
        }
        # near vertical the azimuth answers every error of gravity's direction 1/sin I
        # times louder; judge it as if the tool lay at 30° or more, report it as it is
        sin_i = dict(zip(dk.ids, np.sin(np.radians(ang.inclination(gk))), strict=True))
        az_eff = {pid: v * min(1.0, sin_i[pid] / 0.5) for pid, v in az_deg.items()}
        field = gates.per_position_max(labels, rr, {"total", "dip"})
        w_az = gates.worst_position(az_eff, tol["azimuth_outlier_floor_deg"], tol["outlier_sigma"])
        if w_az is not None:
            w_az = (w_az[0], az_deg[w_az[0]])
        w_f = gates.worst_position(field, tol["mag_outlier_floor"], tol["outlier_sigma"])
        if w_az is None and w_f is None:
            return keep, failures
        if w_az is not None:
            pid, val = w_az
            failures.append(GateFailure.coded("misplaced position", "limb_misfit", (pid,), id=pid, misfit=val))
        else:
            assert w_f is not None  # both None returned above
            pid, val = w_f
            failures.append(GateFailure.coded("misplaced position", "field_misfit", (pid,), id=pid, off=val))
        keep &= np.array([i != pid for i in d.ids])
    ids = [f.positions[0] for f in failures]
    raise SolveError.coded("misplaced positions", "too_many_limb", ids, ids=ids)


def _with_sweep_tilt(d: SolveData, xa: np.ndarray, ca: select.Candidate) -> SolveData:
    """d with the sweep axis's tilt the accelerometer fit xa found (mag.sweep_shift_deg)."""
    stand = accel.split(xa, ca.layout)[1]
    return d if stand is None else replace(d, sweep_tilt=float(accel.sweep_tilt(stand)[0]))


def _model_choice(
    d: SolveData,
    g_all: np.ndarray,
    band: np.ndarray,
    cd: float,
    accel_candidates: tuple[select.Candidate, ...],
    scores_a: list[tuple[float, int, np.ndarray]],
    ka: int,
    mag_candidates: tuple[select.Candidate, ...],
    scores_m: list[tuple[float, int, np.ndarray]],
    km: int,
) -> tuple[float, float]:
    """Per-axis variance of each triad's model choice (modelchoice.py), from the candidates'
    fits to the same data (the selection's own)."""
    sphere = modelchoice.sphere()
    tri_a = [accel.split(x, c.layout)[0][0] for (_, _, x), c in zip(scores_a, accel_candidates, strict=True)]
    n_a = accel.residuals(scores_a[ka][2][None], d, accel_candidates[ka].layout).shape[1]
    raw_a = uncertainty.invert(tri_a[ka], accel_candidates[ka].layout, sphere)
    var_a, ties_a = modelchoice.triad_term(accel_candidates, [s for s, _, _ in scores_a], tri_a, ka, n_a, raw_a)
    tri_m = [x[mag.of_vector(c.layout, x).triad.all] for (_, _, x), c in zip(scores_m, mag_candidates, strict=True)]
    xm = scores_m[km][2]
    n_m = mag.residuals(xm[None], g_all[None], d, mag_candidates[km].layout, band, cd).shape[1]
    raw_m = uncertainty.invert(tri_m[km], mag_candidates[km].layout, sphere)
    var_m, ties_m = modelchoice.triad_term(mag_candidates, [s for s, _, _ in scores_m], tri_m, km, n_m, raw_m)
    log.info(
        "model choice: accelerometer ties %s (u %.2g), magnetometer ties %s (u %.2g)",
        [accel_candidates[k].describe() for k in ties_a],
        np.sqrt(var_a),
        [mag_candidates[k].describe() for k in ties_m],
        np.sqrt(var_m),
    )
    return var_a, var_m


def solve_hybrid(
    d: SolveData,
    probe: dict[str, Any],
    progress: Progress,
    cancel: Callable[[], bool] | None,
    coupled: bool | None = None,
    accel_candidates: tuple[select.Candidate, ...] = select.ACCEL_CANDIDATES,
    mag_candidates: tuple[select.Candidate, ...] = select.MAG_CANDIDATES,
    profile: StandProfile | None = None,
    probe_profile: ProbeModelProfile | None = None,
) -> Calibration:
    """Our calibration of d. profile: the stand's (None: the default one); probe_profile: the
    probe model's (None: the shipped one of probe["model"]) — its tolerances judge the
    verification, its temperature section (if any) holds the temperature coefficients."""
    tol = gates.tolerances()
    probe_prof = probe_profile or load_probe_profile(probe.get("model"))
    temperature = probe_prof.temperature or {}
    dip0 = d.dip_deg if d.dip_deg is not None else 72.0
    cd = np.cos(np.radians(dip0))
    progress(0.02, "initial solution")
    x_init = accel.initial_solution(d, cancel)
    if not np.all(np.isfinite(x_init)) or np.any(np.abs(x_init[TriadSlices(Layout()).scale]) < 1.0):
        raise SolveError.coded("initial solution", "no_span")
    # the stand's terms are held within what the lab's profile says of its stand (accel.py),
    # the temperature coefficients within what the probe model's says of its class (tprior.py)
    scale_a = x_init[TriadSlices(Layout()).scale]
    d = replace(
        d,
        stand_weight=accel.stand_prior_weights(d, scale_a, profile or load_profile()),
        temp_prior_a=tprior.prior(d, scale_a, temperature.get("accelerometer"), "accelerometer"),
    )
    d_full = d
    d, failures, x_init = _prelim_accel(d, tol, cancel, x_init)

    progress(0.08, "accelerometer model selection")
    scores_a = []
    for k, cand in enumerate(accel_candidates):
        x, _, _ = select.fit_accel(d, cand, x_init, cancel)
        scores_a.append((select.cv_accel(d, cand, x, cancel), k, x))
        progress(0.08 + 0.35 * (k + 1) / len(accel_candidates), f"accelerometer model {cand.describe()}")
    score_a, ka, xa = min(scores_a, key=lambda s: s[0])
    ca = accel_candidates[ka]

    def trial_a(c: select.Candidate, with_prior: bool = True) -> tuple[np.ndarray, np.ndarray]:
        x, r, _ = select.fit_accel(d if with_prior else replace(d, temp_prior_a=None), c, xa, cancel)
        return x, r

    kt, temp_a, xs = select.temperature_trials(d, ca, trial_a(ca), trial_a, d.temp_prior_a is not None)
    if kt:
        ca, xa = select.with_temperature(ca, select.TEMPERATURE_TRIALS[kt - 1]), xs[kt]
    log.info("accelerometer temperature terms: %s", "; ".join(f"{t.model} p={t.p_value}" for t in temp_a))
    g_all = apply_batch(accel.split(xa, ca.layout)[0], d.ra, ca.layout, d.dtemp)[0]
    d = _with_sweep_tilt(d, xa, ca)

    keep, mfail = _prelim_mag(d, g_all, dip0, tol, cancel)
    failures += mfail
    if not keep.all():
        d = d.subset(keep)
        xa, _, _ = select.fit_accel(d, ca, xa, cancel)
        g_all = apply_batch(accel.split(xa, ca.layout)[0], d.ra, ca.layout, d.dtemp)[0]
        d = _with_sweep_tilt(d, xa, ca)
    band = mag.band_mask(g_all)
    if band.sum() < 8:
        raise SolveError.coded(
            "azimuth coverage",
            "azimuth_coverage",
            n=int(band.sum()),
            lo=ang.AZIMUTH_BAND_DEG[0],
            hi=ang.AZIMUTH_BAND_DEG[1],
            need=8,
        )

    progress(0.45, "magnetometer model selection")
    m_init = mag.initial(d, g_all, dip0)
    if mag.fits_drift(d):
        # the field's drift stays in only where the data tell it: a rate several standard
        # errors from zero (over a short session it is noise, and stage 2's zenith groups
        # following one another in time would let it soak up other errors)
        x_d, r_d, j_d = select.fit_mag(d, g_all, DRIFT_TEST_MODEL, m_init, band, cd, cancel)
        sl_d = mag.of_vector(DRIFT_TEST_MODEL.layout, x_d)
        sd = np.sqrt(np.maximum(np.diag(lsq.covariance(j_d, r_d))[sl_d.drift], 1e-30))
        z = np.abs(x_d[sl_d.drift]) / sd
        log.info("field drift %s, %s standard errors from zero", np.round(x_d[sl_d.drift], 4), np.round(z, 1))
        if not np.any(z >= DRIFT_SIGNIFICANCE):
            d = replace(d, time_h=None, ver_time_h=None)
            m_init = mag.initial(d, g_all, dip0)
    d = replace(
        d,
        temp_prior_m=tprior.prior(
            d, m_init[TriadSlices(Layout()).scale], temperature.get("magnetometer"), "magnetometer"
        ),
    )
    scores_m = []
    for k, cand in enumerate(mag_candidates):
        x, _, _ = select.fit_mag(d, g_all, cand, m_init, band, cd, cancel)
        scores_m.append((select.cv_mag(d, g_all, cand, x, band, cd, cancel), k, x))
        progress(0.45 + 0.3 * (k + 1) / len(mag_candidates), f"magnetometer model {cand.describe()}")
    score_m, km, xm = min(scores_m, key=lambda s: s[0])
    cm = mag_candidates[km]
    model_choice = _model_choice(d, g_all, band, cd, accel_candidates, scores_a, ka, mag_candidates, scores_m, km)

    def trial_m(c: select.Candidate, with_prior: bool = True) -> tuple[np.ndarray, np.ndarray]:
        x, r, _ = select.fit_mag(d if with_prior else replace(d, temp_prior_m=None), g_all, c, xm, band, cd, cancel)
        return x, r

    kt, temp_m, xs = select.temperature_trials(d, cm, trial_m(cm), trial_m, d.temp_prior_m is not None)
    if kt:
        cm, xm = select.with_temperature(cm, select.TEMPERATURE_TRIALS[kt - 1]), xs[kt]
    log.info("magnetometer temperature terms: %s", "; ".join(f"{t.model} p={t.p_value}" for t in temp_m))

    xa_two, xm_two, g_two = xa, xm, g_all
    progress(0.78, "coupled refinement")
    score_two = score_joint = None
    use_joint = False
    if coupled is not False:
        score_two, score_joint = joint.heldout_scores(d, ca, cm, xa, xm, cd, cancel)
        use_joint = coupled is True or score_joint < score_two
    if use_joint:
        xa, xm, _, _ = joint.fit(d, ca, cm, xa, xm, band, cd, cancel)
    # the fit table and the verification take the limb's azimuths as the final fit does
    d_full = _with_sweep_tilt(d_full, xa, ca)

    method = Method(
        name="hybrid",
        solver="Levenberg–Marquardt least squares on signed residuals with analytic Jacobians (the robust "
        "preliminary fits: trust-region; the printed form: trust-region, batched finite-difference Jacobian); "
        "analytic Jacobian for the uncertainty budget",
        accelerometer=ca.method(),
        magnetometer=cm.method(),
        coupled_refinement=bool(use_joint),
        selection=Selection(
            criterion=f"{select.N_FOLDS}-fold cross-validation over positions (held-out residual RMS)",
            accelerometer=tuple(
                CandidateScore(c.describe(), s) for (s, _, _), c in zip(scores_a, accel_candidates, strict=True)
            ),
            magnetometer=tuple(
                CandidateScore(c.describe(), s) for (s, _, _), c in zip(scores_m, mag_candidates, strict=True)
            ),
            coupled=CoupledScores(score_two, score_joint),
            temperature=tuple(
                (triad, t)
                for triad, trials in (("accelerometer", temp_a), ("magnetometer", temp_m))
                if len(trials) > 1
                for t in trials
            ),
        ),
        azimuth_band_deg=ang.AZIMUTH_BAND_DEG,
        stand_errors=accel.stand_errors(accel.split(xa, ca.layout)[1]),
        field_drift=mag.field_drift(cm.layout, xm),
    )
    progress(0.95, "fit report")
    ms = mag.of_vector(cm.layout, xm)
    t = d_full.temp[np.isfinite(d_full.temp)]
    # the fit's residuals understate how the model predicts positions it has not seen: the
    # Type A scatter of each triad is taken from its cross-validated residual RMS where larger
    fit_a = float(np.sqrt(np.mean(accel.residuals(xa_two[None], d, ca.layout)[0] ** 2)))
    fit_m = float(np.sqrt(np.mean(mag.residuals(xm_two[None], g_two[None], d, cm.layout, band, cd)[0] ** 2)))
    cv_ratio = (max(1.0, score_a / fit_a), max(1.0, score_m / fit_m))
    # the budget is over the calibration's own terms; the stand's terms and the field's
    # drift are held at their fitted values there (joint.core_vector)
    tri_a, stand = accel.split(xa, ca.layout)
    drift = xm[ms.drift] if ms.fits_drift else None
    budget = uncertainty.build(
        joint.core_vector(ca, cm, xa, xm),
        d,
        ca,
        cm,
        band,
        cd,
        profile or load_profile(),
        float(t.max() - t.min()) if t.size else 0.0,
        float(xm[ms.dip]),
        cv_ratio,
        fixed=joint.fixed_terms(ca, cm, xa, xm),
        coupled=use_joint,
        model_choice=model_choice,
    )
    sol = Solution(
        accel=TriadModel(ca.layout, tri_a[0], reference_c=d.temp_ref if ca.layout.n_temp else None),
        mag=TriadModel(cm.layout, xm[ms.triad.all], reference_c=d.temp_ref if cm.layout.n_temp else None),
        dalpha_deg=float(xm[ms.dalpha]),
        dip_deg=float(xm[ms.dip]),
        method=method,
        used=frozenset(d.ids),
        failures=tuple(failures),
        cos_dip0=cd,
        budget=budget,
        stand=None if stand is None else stand[0],
        drift=drift,
    )
    cal = finish(d_full, sol, probe, tol, probe_prof)
    progress(1.0, "done")
    return cal
