"""Magnetometers by direct measurement: azimuth against the limb (eq. 6) plus total field.

Residuals (all in units of the local total field):
- azimuth, at positions with 6.5° < I < 173.5°: (A′ − limb − Δα) · cos δ₀ (method.md note 5);
- total field |b| − 1 (note 6: the azimuth is blind to a common scale);
- dip b̂·ĝ − sin δ, δ fitted (constant dip over the session).
Parameters: the triad model, then (where the positions carry times) the field's drift —
Δα in °/h, δ in °/h and the total field in units per hour, about the session's mean time
(a disturbed day moves the declination by tenths of a degree while stage 2 is captured,
and a constant Δα would push that into the coefficients) — then Δα and δ in degrees.
The drift is kept only where its rates stand several standard errors from zero
(hybrid.py): over a short session they are barely determined and would only absorb noise.
"""

from __future__ import annotations

import numpy as np

from .. import angles as ang
from ..model import Layout, apply_batch
from ..results import FieldDrift
from .accel import linear_from_map, map_fit
from .data import SolveData, azimuth_reference, nominal_vectors
from .params import MagSlices


def band_mask(g: np.ndarray) -> np.ndarray:
    return ang.in_azimuth_band(ang.inclination(g))


def sweep_shift_deg(g: np.ndarray, sign: np.ndarray, tilt: np.ndarray | float) -> np.ndarray:
    """How far (°) a tilt of the zenith sweep axis turns the tool's azimuth from the limb's.

    The stand sweeps the tool about a horizontal axis square to the limb's azimuth; tilted
    by ε (rad) about that azimuth, it moves the tool axis sideways by ε·cos I, so the true
    azimuth is the limb's − ε·cot I (+ over the top, where the tool points the other way):
    0.2° at I = 8° for ε = 0.03°. g (…, N, 3), sign (N,), tilt scalar or (B,).
    """
    cot = g[..., 2] / np.maximum(np.hypot(g[..., 0], g[..., 1]), 1e-9)
    shift: np.ndarray = -np.degrees(np.asarray(tilt, float)).reshape(-1, 1) * sign * cot
    return shift


def residuals_from_vectors(
    b: np.ndarray,
    g: np.ndarray,
    d: SolveData,
    dalpha: np.ndarray,
    dip: np.ndarray,
    band: np.ndarray,
    cos_dip0: float,
    drift: np.ndarray | None = None,
    sweep_tilt: np.ndarray | None = None,
) -> np.ndarray:
    """(B, M): azimuth (band only), total field, dip — for b (B, N, 3) and g (B or 1, N, 3).

    drift (B, N_DRIFT): rates of Δα, δ and the total field per hour, about d.time_h = 0.
    sweep_tilt (B,): the sweep axis's tilt (rad); None takes d.sweep_tilt.
    """
    g = np.broadcast_to(g, b.shape)
    da = np.asarray(dalpha, float)[:, None]
    dp = np.asarray(dip, float)[:, None]
    tot: np.ndarray | float = 1.0
    if drift is not None and d.time_h is not None:
        h = d.time_h[None, :]
        da = da + drift[:, 0:1] * h
        dp = dp + drift[:, 1:2] * h
        tot = 1.0 + drift[:, 2:3] * h
    az = ang.azimuth(g[:, band], b[:, band])
    limb, sign = azimuth_reference(d, g)
    ref = limb[:, band] + np.broadcast_to(da, b.shape[:2])[:, band]
    tilt = d.sweep_tilt if sweep_tilt is None else sweep_tilt
    if sign is not None and np.any(np.asarray(tilt) != 0.0):
        ref = ref + sweep_shift_deg(g[:, band], sign[:, band], tilt)
    r_az = np.radians(ang.wrap180(az - ref)) * cos_dip0
    bn = np.linalg.norm(b, axis=-1)
    r_tot = bn - tot
    r_dip = np.sum(b * g, -1) / (bn * np.linalg.norm(g, axis=-1)) - np.sin(np.radians(dp))
    return np.concatenate([r_az, r_tot, r_dip], axis=1)


def residual_labels(d: SolveData, band: np.ndarray) -> list[tuple[str, str]]:
    return (
        [(d.ids[i], "azimuth") for i in np.flatnonzero(band)]
        + [(i, "total") for i in d.ids]
        + [(i, "dip") for i in d.ids]
    )


def fits_drift(d: SolveData) -> bool:
    """Whether a fit over d carries the drift: every position has a time."""
    return d.time_h is not None


def slices(layout: Layout, d: SolveData | None = None) -> MagSlices:
    return MagSlices.of(layout, fits_drift=d is not None and fits_drift(d))


def n_params(layout: Layout, d: SolveData | None = None) -> int:
    return slices(layout, d).size


def of_vector(layout: Layout, x: np.ndarray) -> MagSlices:
    """The slices of a magnetometer vector, told by its length (with or without the drift)."""
    with_drift = MagSlices.of(layout, fits_drift=True)
    return with_drift if np.shape(x)[-1] == with_drift.size else MagSlices.of(layout)


def residuals(
    params: np.ndarray,
    g: np.ndarray,
    d: SolveData,
    layout: Layout,
    band: np.ndarray,
    cos_dip0: float,
    fixed_drift: np.ndarray | None = None,
    sweep_tilt: np.ndarray | None = None,
) -> np.ndarray:
    """Residuals of fit vectors with or without the drift; fixed_drift (N_DRIFT,) applies to those without."""
    p = np.atleast_2d(params)
    sl = of_vector(layout, p)
    b = apply_batch(p[:, sl.triad.all], d.rm, layout, d.dtemp)
    drift = p[:, sl.drift] if sl.fits_drift else (None if fixed_drift is None else fixed_drift[None, :])
    return residuals_from_vectors(b, g, d, p[:, sl.dalpha], p[:, sl.dip], band, cos_dip0, drift, sweep_tilt)


def field_drift(layout: Layout, x: np.ndarray) -> FieldDrift | None:
    sl = of_vector(layout, x)
    if not sl.fits_drift:
        return None
    r = np.asarray(x, float)[sl.drift]
    return FieldDrift(round(float(r[0]), 4), round(float(r[1]), 4), round(float(r[2]), 6))


def steps(layout: Layout, x: np.ndarray) -> np.ndarray:
    sl = of_vector(layout, x)
    s = np.full(sl.size, 1e-7)
    s[sl.triad.bias] = 1e-3
    s[sl.triad.scale] = np.maximum(np.abs(x[sl.triad.scale]), 1.0) * 1e-7
    s[sl.triad.temperature][:3] = 1e-4  # counts/°C of the bias
    s[sl.angles] = 1e-5
    return s


def initial(d: SolveData, g: np.ndarray, dip0: float) -> np.ndarray:
    """Linear start from the plan's nominal field vectors, then Δα = 0 and the site's dip."""
    _, b_nom = nominal_vectors(d, dip0)
    # use the measured inclination/toolface, the limb azimuth: closer than the nominal plan
    inc, tf = ang.inclination(g), ang.toolface(g)
    _, b_att = ang.vectors_from_angles(inc, azimuth_reference(d, g)[0], tf, dip0)
    bias, s = map_fit(d.rm, b_att)
    return slices(Layout(), d).pack(linear_from_map(bias, s), 0.0, dip0)
