"""The temperature terms held within what the probe model states of its class (a prior).

A warming board lets the fit see a triad's temperature coefficients (model.py: d bias/dT
and the relative d scale/dT per axis, about T₀), but 48 positions over a few °C determine
the scale's poorly: on the drifting family the accelerometers' stated σ was 25–55 ppm/°C
against coefficients of ±30 ppm/°C, and a coefficient fitted that loosely, extrapolated to
a frame warmer than the session, turns the toolface. The probe-model profile states the
class's typical spread (probe_model.TemperatureSpread); each coefficient gets a prior row
coefficient × σ_r/σ_p, σ_p the profile's figure in the coefficient's units and σ_r the
standard deviation of one position's mean (a MAP estimate, as the stand's terms get from
the stand profile, accel.stand_prior_weights). The fit then follows the positions where
they determine a coefficient and otherwise keeps it near zero, within the class's spread.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..model import Layout
from ..probe_model import TemperatureSpread
from .data import SolveData

#: the channels of each triad in SolveData.noise
CHANNELS = {"accelerometer": slice(0, 3), "magnetometer": slice(3, 6)}


def position_sigma(d: SolveData, scale: np.ndarray, triad: str) -> float | None:
    """σ (unit field) of one position's mean reading: the median over positions and axes of the
    sample spread over √samples; None where the session gives no sample noise."""
    rows = d.is_a if triad == "accelerometer" else np.ones(d.n, bool)
    per_pos = d.noise[rows, CHANNELS[triad]] / np.sqrt(d.n_samples[rows])[:, None]
    per_pos = per_pos / np.abs(np.asarray(scale, float))[None, :]
    per_pos = per_pos[np.isfinite(per_pos).all(axis=1)]
    if not per_pos.size:
        return None
    s = float(np.median(per_pos))
    return s if s > 0.0 else None


@dataclass(frozen=True)
class Prior:
    """One triad's prior rows: weight (6,) of [d bias/dT (counts/°C) × 3, d scale/dT / scale
    (1/°C) × 3], and row_sigma, the σ of each row's value were the coefficient drawn from
    the stated spread (weight × σ_p; the uncertainty budget gives the rows that scatter)."""

    weight: np.ndarray
    row_sigma: float


def prior(d: SolveData, scale: np.ndarray, spread: TemperatureSpread | None, triad: str) -> Prior | None:
    """The prior of a triad whose scale (counts per unit field) is about `scale`; None where
    there is none (no spread stated, or no sample noise to weigh it by)."""
    if spread is None:
        return None
    sigma_r = position_sigma(d, scale, triad)
    if sigma_r is None:
        return None
    sig_bias = spread.bias_ppm_per_c * 1e-6 * np.abs(np.asarray(scale, float))  # counts/°C
    sig_scale = np.full(3, spread.scale_ppm_per_c * 1e-6)
    w: NDArray[np.float64] = sigma_r / np.concatenate([sig_bias, sig_scale])
    return Prior(w, sigma_r)


def rows(p: np.ndarray, temperature: slice, layout: Layout, pr: Prior | None) -> np.ndarray:
    """(B, 3·n_temp) prior rows of fit vectors p (B, P) whose temperature coefficients sit at
    `temperature`; (B, 0) for a layout without them or without a prior."""
    p = np.atleast_2d(p)
    if pr is None or not layout.n_temp:
        return p[:, :0]
    out: NDArray[np.float64] = p[:, temperature] * pr.weight[None, : 3 * layout.n_temp]
    return out


def jacobian(layout: Layout, pr: Prior | None) -> np.ndarray:
    """(3·n_temp, 3·n_temp) ∂rows/∂(the temperature coefficients): diagonal, the weights."""
    if pr is None or not layout.n_temp:
        return np.zeros((0, 0))
    out: NDArray[np.float64] = np.diag(pr.weight[: 3 * layout.n_temp])
    return out
