"""Magnetometers by direct measurement: azimuth against the limb (eq. 6) plus total field.

Residuals (all in units of the local total field):
- azimuth, at positions with 6.5° < I < 173.5°: (A′ − limb − Δα) · cos δ₀ (method.md note 5);
- total field |b| − 1 (note 6: the azimuth is blind to a common scale);
- dip b̂·ĝ − sin δ, δ fitted (constant dip over the session).
Parameters: the triad model, then Δα and δ in degrees.
"""

from __future__ import annotations

import numpy as np

from .. import angles as ang
from ..model import Layout, apply_batch
from .accel import linear_from_map, map_fit
from .data import SolveData, nominal_vectors
from .params import MagSlices, TriadSlices


def band_mask(g: np.ndarray) -> np.ndarray:
    return ang.in_azimuth_band(ang.inclination(g))


def residuals_from_vectors(b: np.ndarray, g: np.ndarray, d: SolveData, dalpha: np.ndarray, dip: np.ndarray,
                           band: np.ndarray, cos_dip0: float) -> np.ndarray:
    """(B, M): azimuth (band only), total field, dip — for b (B, N, 3) and g (B or 1, N, 3)."""
    g = np.broadcast_to(g, b.shape)
    az = ang.azimuth(g[:, band], b[:, band])
    r_az = np.radians(ang.wrap180(az - d.ref_az[None, band] - dalpha[:, None])) * cos_dip0
    bn = np.linalg.norm(b, axis=-1)
    r_tot = bn - 1.0
    r_dip = np.sum(b * g, -1) / (bn * np.linalg.norm(g, axis=-1)) - np.sin(np.radians(dip))[:, None]
    return np.concatenate([r_az, r_tot, r_dip], axis=1)


def residual_labels(d: SolveData, band: np.ndarray) -> list[tuple[str, str]]:
    return ([(d.ids[i], "azimuth") for i in np.flatnonzero(band)] + [(i, "total") for i in d.ids]
            + [(i, "dip") for i in d.ids])


def n_params(layout: Layout) -> int:
    return MagSlices.of(layout).size


def residuals(params: np.ndarray, g: np.ndarray, d: SolveData, layout: Layout, band: np.ndarray,
              cos_dip0: float) -> np.ndarray:
    p = np.atleast_2d(params)
    sl = MagSlices.of(layout)
    b = apply_batch(p[:, sl.triad.all], d.rm, layout)
    return residuals_from_vectors(b, g, d, p[:, sl.dalpha], p[:, sl.dip], band, cos_dip0)


def steps(layout: Layout, x: np.ndarray) -> np.ndarray:
    sl = MagSlices.of(layout)
    s = np.full(sl.size, 1e-7)
    s[sl.triad.bias] = 1e-3
    s[sl.triad.scale] = np.maximum(np.abs(x[sl.triad.scale]), 1.0) * 1e-7
    s[sl.angles] = 1e-5
    return s


def initial(d: SolveData, g: np.ndarray, dip0: float) -> np.ndarray:
    """Linear start from the plan's nominal field vectors, then Δα = 0 and the site's dip."""
    _, b_nom = nominal_vectors(d, dip0)
    # use the measured inclination/toolface, the limb azimuth: closer than the nominal plan
    inc, tf = ang.inclination(g), ang.toolface(g)
    _, b_att = ang.vectors_from_angles(inc, d.ref_az, tf, dip0)
    bias, s = map_fit(d.rm, b_att)
    return MagSlices(TriadSlices(Layout())).pack(linear_from_map(bias, s), 0.0, dip0)
