"""Model order and regularisation chosen by K-fold cross-validation over positions.

method.md notes 2–4: the nonlinearity terms the data cannot tell apart are left out or
regularised (a ridge on the coefficients), and which form, degree and ridge weight are
used is decided on positions held out of the fit — never on the fit residual itself.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from scipy import special

from ..model import Layout
from ..results import TemperatureTrial, TriadMethod
from . import accel, fitjac, lsq, mag, tprior
from .data import SolveData
from .params import AccelSlices, MagSlices


@dataclass(frozen=True)
class Candidate:
    layout: Layout
    ridge: float = 0.0
    #: the ridge on the own-sign |v| term (the slope's jump at zero, ACCEL_SLOPE_JUMP_RIDGE);
    #: None: the same as on the other terms
    slope_jump_ridge: float | None = None

    def describe(self) -> str:
        return self.layout.describe() + (f", ridge {self.ridge:g}" if self.layout.n_terms else "")

    @property
    def ridges(self) -> np.ndarray:
        """(3 × terms,) the ridge row's weight of each nonlinearity coefficient, in the vector's order."""
        t = self.layout.n_terms
        r = np.full(3 * t, float(self.ridge))
        if t and self.slope_jump_ridge is not None and self.layout.form == "own-sign":
            r[0::t] = self.slope_jump_ridge  # "|v|" is each axis's first term (model.Layout.term_names)
        return r

    def method(self) -> TriadMethod:
        """How calibration.json's `method` records this choice."""
        return TriadMethod(
            self.layout.form,
            self.layout.degree,
            self.ridge,
            tuple(self.layout.term_names),
            temperature=self.layout.temperature,
            slope_jump_ridge=self.slope_jump_ridge if self.layout.n_terms else None,
        )


#: the accelerometer's own-sign ridge. Cross-validation cannot judge a ridge weight: every
#: held-out position sits at projections the others share (each axis at 0, ±0.71, ±1 in
#: stage 1), and the plane and norm conditions see an axis's error only along g, never
#: across it. A weak ridge fits those projections closer, so it wins the CV, and leaves
#: the curve free to bend between them. That bend is an error across g, so it is a
#: toolface error (measured: the two-step fit of seed 119 at ridge 0.01 read x 5.6e-4 g
#: high at x = −0.3 and right at 0, −0.7 and −1; toolface 0.11° at I = 170°). So the
#: ridge is fixed here and CV picks only the degree. Degree 2 is not offered for the same reason: with |v| and the
#: scale, a quadratic per half matches any curve at ±0.71 and ±1, so CV cannot tell it
#: from a cubic (where it chose it, seed 118, toolface 0.11° against 0.04° at 3–5).
#: Measured at bench_solver's held-out attitudes on seeds 101–120 and 901–920 (median of
#: the per-probe max over 40 probes, ours / oracle): toolface standard 1.55× → 1.45×,
#: nonlinear 1.50× → 1.42×; at degree 4 ridges of 0.05 and 0.1, and the old candidates at
#: a third or a tenth of their ridges, were all worse than 0.03 on seeds 101–120.
ACCEL_RIDGE = 0.03
#: the ridge on the accelerometer's own-sign |v| term, the jump of an axis's slope at zero.
#: At the projections the plan samples (0, ±0.71, ±1 in stage 1) the v² and v³ terms of the
#: same half reproduce |v| exactly, and the slope at zero, which alone tells them apart, is
#: what the plane and norm conditions never see (the norm is second order in an axis near
#: zero). So its size is the ridge's choice, and a uniform ridge picks it: |v| is the
#: cheapest term to bend a half at ±0.71. The bend it leaves is an error of the axis near
#: zero, where the tool is near the vertical (zenith there) or that axis horizontal: on the
#: rough stand ours read x and y 3–6e-4 steep about the vertical, the oracle 1–3e-4. An
#: analog sensing element's transfer curve is smooth through zero input — its sensitivity
#: does not jump as the input changes sign (what differs between the halves is the
#: curvature, the terms from v² up) — so the term is held ten times tighter than the
#: curvature: with ACCEL_RIDGE read as a prior of σ ≈ 1e-3 on a coefficient (the size of
#: a 0.2–0.5 % nonlinearity, given ≈ 3e-5 g of noise per position), a slope jump of ≈ 1e-4.
#: Measured with tests/bench/bench_solver.py, seeds 101–120 (median of the per-probe max,
#: zenith / azimuth / toolface, before → after): standard 0.0116 / 0.0562 / 0.0332° →
#: 0.0093 / 0.0545 / 0.0321°, large-offset 0.0125 / 0.0590 / 0.0342° → 0.0123 / 0.0560 /
#: 0.0308°, nonlinear 0.0179 / 0.0866 / 0.0492° → 0.0144 / 0.0724 / 0.0329°, rough-stand
#: 0.0138 / 0.0638 / 0.0546° → 0.0104 / 0.0527 / 0.0468°, drifting 0.0164 / 0.0831 /
#: 0.0461° → 0.0124 / 0.0673 / 0.0297°; rough-stand 901–920 0.0129 / 0.0696 / 0.0584° →
#: 0.0106 / 0.0558 / 0.0559°. 30 and 100 times tighter gave the same to 3 % (rough-stand
#: 101–112 and 901–920), three times 0.0127 / 0.0483 / 0.0544° against 0.0107 / 0.0550 /
#: 0.0548° (101–112)
ACCEL_SLOPE_JUMP_RIDGE = 10 * ACCEL_RIDGE
ACCEL_CANDIDATES = (
    Candidate(Layout()),
    Candidate(Layout("own-sign", 3), ACCEL_RIDGE, ACCEL_SLOPE_JUMP_RIDGE),
    Candidate(Layout("own-sign", 4), ACCEL_RIDGE, ACCEL_SLOPE_JUMP_RIDGE),
    Candidate(Layout("own-sign", 5), ACCEL_RIDGE, ACCEL_SLOPE_JUMP_RIDGE),
    Candidate(Layout("printed", 3), 0.01),
    Candidate(Layout("blend", 3), 0.01),
)
MAG_CANDIDATES = (
    Candidate(Layout()),
    Candidate(Layout("own-sign", 2), 0.01),
    Candidate(Layout("own-sign", 3), 0.01),
    Candidate(Layout("own-sign", 3), 0.03),
    Candidate(Layout("printed", 3), 0.01),
)
N_FOLDS = 6
#: the temperature terms tried on the chosen model of each triad (model.TEMPERATURE_FORMS).
#: Bias and scale together: on the drifting family (20 probes, seeds 101–120) trying the
#: bias term alone as well kept it where the scale's mattered too, and the angles were worse
#: (median max zenith 0.0193° against 0.0176°, toolface 0.060° against 0.056°)
TEMPERATURE_TRIALS = ("bias+scale",)
#: a temperature term is tried only where the positions' board temperatures span this much:
#: over less, a coefficient of the size real boards have (≲ 1 count/°C) moves a position's
#: mean by less than its noise, and it would only soak up the stand's terms and the drift
TEMPERATURE_MIN_SPAN_C = 2.0
#: and kept only where it lowers the fit's residual sum of squares beyond chance: the
#: F-test of the nested models (the term's coefficients all zero) at this p-value. Not by
#: cross-validation over positions: the planes' levelling terms take up most of a drift in
#: the held-out plane conditions (a plane's positions are captured one after another), so
#: the held-out RMS barely tells the term, while the angles of a warmer board do (measured:
#: tests/bench/bench_solver.py, family drifting; a term kept by held-out RMS was dropped on
#: half of the probes where it paid)
TEMPERATURE_P = 1e-3


def temperature_identifiable(d: SolveData) -> bool:
    """Whether the positions' board temperatures span enough to fit a temperature term."""
    t = d.temp[np.isfinite(d.temp)]
    return d.temp_ref is not None and t.size == d.n and float(np.ptp(t)) >= TEMPERATURE_MIN_SPAN_C


def folds(n: int, k: int = N_FOLDS, seed: int = 0) -> list[np.ndarray]:
    """Boolean masks of held-out positions; a fixed shuffle so planes and steps mix."""
    perm = np.random.default_rng(seed).permutation(n)
    return [np.isin(np.arange(n), perm[i::k]) for i in range(k)]


def _ridge_rows(p: np.ndarray, terms: slice, ridge: np.ndarray) -> np.ndarray:
    """The ridge on the nonlinearity coefficients (Candidate.ridges), as extra residual rows."""
    rows: np.ndarray = ridge * p[:, terms]
    return rows


def fit_accel(
    d: SolveData,
    cand: Candidate,
    x0: np.ndarray,
    cancel: Callable[[], bool] | None = None,
    max_nfev: int = 200,
    robust_scale: float | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Fit the triad and the stand's terms (AccelSlices); x0 may carry the stand's terms or not."""
    lay = cand.layout
    sl = AccelSlices.of(lay)
    x = np.zeros(sl.size)
    x[sl.triad.linear] = x0[sl.triad.linear]
    base = AccelSlices.of(lay.with_temperature("none"))
    if len(x0) == sl.size:
        x = x0.copy()
    elif len(x0) == sl.triad.size:
        x[sl.triad.all] = x0
    elif lay.n_temp and len(x0) in (base.size, base.triad.size):
        # the same model's fit without temperature terms: they start at zero
        x[base.triad.all] = x0[base.triad.all]
        if len(x0) == base.size:
            x[sl.stand] = x0[base.stand]

    def fun(p: np.ndarray) -> np.ndarray:
        parts = [accel.residuals(p, d, lay), accel.stand_prior_rows(p[:, sl.stand], d)]
        if lay.n_terms:
            parts.append(_ridge_rows(p, sl.triad.nonlinearity, cand.ridges))
        parts.append(tprior.rows(p, sl.triad.temperature, lay, d.temp_prior_a))
        return np.concatenate(parts, 1)

    def jac(p: np.ndarray) -> np.ndarray:
        return fitjac.accel_fit(p, d, lay, cand.ridges)

    return lsq.fit(fun, x, accel.steps(lay, x), cancel, max_nfev, robust_scale, fitjac.analytic(jac, lay))


def fit_mag(
    d: SolveData,
    g: np.ndarray,
    cand: Candidate,
    x0: np.ndarray,
    band: np.ndarray,
    cos_dip0: float,
    cancel: Callable[[], bool] | None = None,
    max_nfev: int = 200,
    robust_scale: float | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Fit the triad, the field's drift where d has times (mag.py), Δα and δ; x0 of any layout."""
    lay = cand.layout
    sl = mag.slices(lay, d)
    x = np.zeros(sl.size)
    x[sl.triad.linear] = x0[sl.triad.linear]
    x[sl.angles] = x0[MagSlices.angles_in(x0)]
    start = mag.of_vector(Layout(), x0)  # a linear start (mag.initial) may carry the drift
    if sl.fits_drift and start.fits_drift and len(x0) == start.size:
        x[sl.drift] = x0[start.drift]
    if len(x0) == len(x):
        x = x0.copy()
    elif lay.n_temp and len(x0) == mag.slices(lay.with_temperature("none"), d).size:
        # the same model's fit without temperature terms: they start at zero
        base = mag.slices(lay.with_temperature("none"), d)
        x[: base.triad.end] = x0[: base.triad.end]
        x[sl.triad.end :] = x0[base.triad.end :]
    g1 = g[None]

    def fun(p: np.ndarray) -> np.ndarray:
        parts = [mag.residuals(p, g1, d, lay, band, cos_dip0)]
        if lay.n_terms:
            parts.append(_ridge_rows(p, sl.triad.nonlinearity, cand.ridges))
        parts.append(tprior.rows(p, sl.triad.temperature, lay, d.temp_prior_m))
        return np.concatenate(parts, 1)

    def jac(p: np.ndarray) -> np.ndarray:
        return fitjac.mag_fit(p, g, d, lay, cand.ridges, band, cos_dip0)

    return lsq.fit(fun, x, mag.steps(lay, x), cancel, max_nfev, robust_scale, fitjac.analytic(jac, lay))


def cv_accel(d: SolveData, cand: Candidate, x_full: np.ndarray, cancel: Callable[[], bool] | None = None) -> float:
    """RMS of held-out plane and norm residuals (units of g)."""
    errs = []
    for held in folds(d.n):
        x, _, _ = fit_accel(d.subset(~held), cand, x_full, cancel, max_nfev=40)
        errs.append(accel.residuals(x[None], d.subset(held), cand.layout)[0])
    e = np.concatenate(errs)
    return float(np.sqrt(np.mean(e**2)))


def cv_mag(
    d: SolveData,
    g: np.ndarray,
    cand: Candidate,
    x_full: np.ndarray,
    band: np.ndarray,
    cos_dip0: float,
    cancel: Callable[[], bool] | None = None,
) -> float:
    """RMS of held-out azimuth (× cos δ), total-field and dip residuals (units of the field)."""
    errs = []
    for held in folds(d.n):
        x, _, _ = fit_mag(d.subset(~held), g[~held], cand, x_full, band[~held], cos_dip0, cancel, max_nfev=40)
        errs.append(mag.residuals(x[None], g[held][None], d.subset(held), cand.layout, band[held], cos_dip0)[0])
    e = np.concatenate(errs)
    return float(np.sqrt(np.mean(e**2)))


def with_temperature(cand: Candidate, temperature: str) -> Candidate:
    return Candidate(cand.layout.with_temperature(temperature), cand.ridge, cand.slope_jump_ridge)


#: where the probe model states the spread of the coefficients (tprior.py), a kept term is
#: fitted held within it, and kept at this looser p-value of the same F-test (of the fit
#: without the prior): the prior bounds what a term kept by chance can do, and a borderline
#: term of a warming board pays in the angles of a warmer frame. Measured with
#: tests/bench/bench_solver.py --family drifting (median over the probes of the per-probe
#: max error, zenith / azimuth / toolface): seeds 101–120 and 901–920 without a prior
#: 0.0160° / 0.0805° / 0.0460°, held and kept at p < 1e-3 0.0160° / 0.0800° / 0.0450°, at
#: p < 0.05 0.0150° / 0.0800° / 0.0400°, kept wherever the board spans enough 0.0145° /
#: 0.0775° / 0.0410°; fresh seeds 501–520, without a prior 0.0175° / 0.0700° / 0.0485°, at
#: p < 0.05 0.0155° / 0.0625° / 0.0420°. On a 6 °C warm-up of probes without any coefficient
#: (large-offset family, seeds 101–130) p < 0.05 left the medians as they were (0.0134° /
#: 0.0713° / 0.0389°) where "wherever" cost 5–8 % (seeds 101–110); one of the 30 (seed 125,
#: an accelerometer term at p = 0.01, its scale coefficient held at 46 ppm/°C) read 0.009°
#: zenith and 0.024° toolface worse
TEMPERATURE_P_PRIOR = 0.05


def temperature_trials(
    d: SolveData,
    base: Candidate,
    base_fit: tuple[np.ndarray, np.ndarray],
    fit: Callable[[Candidate, bool], tuple[np.ndarray, np.ndarray]],
    prior: bool = False,
) -> tuple[int, list[TemperatureTrial], list[np.ndarray]]:
    """The chosen model without and with each temperature term: (index of the kept one,
    the trials, their fit vectors). base_fit and fit(candidate, with_prior) give (fit
    vector, residuals); prior: whether the probe model holds this triad's coefficients.

    A term is kept where the F-test (of the fit without the prior) says its coefficients
    lower the residuals beyond chance: p < TEMPERATURE_P, or TEMPERATURE_P_PRIOR where a
    prior holds them; of two such, the more significant. The base (index 0) otherwise. A
    kept term's vector is then the fit with the prior.
    """
    x0, r0 = base_fit
    rss0 = float(r0 @ r0)
    trials = [TemperatureTrial(base.describe(), rss0, None)]
    xs = [x0]
    if not temperature_identifiable(d):
        return 0, trials, xs
    for form in TEMPERATURE_TRIALS:
        cand = with_temperature(base, form)
        x, r = fit(cand, False)
        rss = float(r @ r)
        q = len(x) - len(x0)
        dof = len(r) - len(x)
        f = ((rss0 - rss) / q) / (rss / dof) if rss > 0 and dof > 0 else 0.0
        # the F distribution's survival function from scipy.special: scipy.stats' import
        # alone cost the first solve of a process about half a second
        trials.append(TemperatureTrial(cand.describe(), rss, float(special.fdtrc(q, max(dof, 1), max(f, 0.0)))))
        xs.append(x)
    p = [t.p_value if t.p_value is not None else 1.0 for t in trials]
    best = min(range(1, len(trials)), key=lambda k: p[k])
    if p[best] >= (TEMPERATURE_P_PRIOR if prior else TEMPERATURE_P):
        return 0, trials, xs
    if prior:
        xs[best] = fit(with_temperature(base, TEMPERATURE_TRIALS[best - 1]), True)[0]
    return best, trials, xs
