"""Quality gates (method.md note 9): name a misplaced position rather than absorb it.

A position whose residual stands far above the rest — against a robust spread of all
residuals and an absolute floor — is reported by id as probably misplaced, removed from
the fit, and the search repeated. Limits live in resources/tolerances.json.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from ..results import GateFailure

_TOL_FILE = Path(__file__).resolve().parents[3] / "resources" / "tolerances.json"

DEFAULT_TOLERANCES = {
    "outlier_sigma": 10.0,
    "accel_outlier_floor_g": 1.0e-3,
    "mag_outlier_floor": 3.0e-3,
    "azimuth_outlier_floor_deg": 0.5,
    "plane_rms_limit_g": 5.0e-4,
    "mag_rms_limit": 2.0e-3,
    "max_outliers": 4,
    "temperature_range_warn_c": 5.0,
    "verification_zenith_deg": 0.1,
    "verification_azimuth_deg": 0.5,
}


__all__ = ["GateFailure", "tolerances", "robust_sigma", "worst_position", "per_position_max"]


def tolerances() -> dict:
    tol = dict(DEFAULT_TOLERANCES)
    try:
        tol.update(json.loads(_TOL_FILE.read_text(encoding="utf-8")))
    except (OSError, ValueError):
        pass
    return tol


def robust_sigma(r: np.ndarray) -> float:
    r = np.asarray(r, float)
    r = r[np.isfinite(r)]
    if r.size == 0:
        return 0.0
    return float(1.4826 * np.median(np.abs(r - np.median(r))))


def worst_position(per_position: dict[str, float], floor: float, sigma_mult: float) -> tuple[str, float] | None:
    """The position whose residual exceeds both the floor and sigma_mult robust sigmas."""
    if not per_position:
        return None
    ids = list(per_position)
    vals = np.array([per_position[i] for i in ids])
    s = robust_sigma(np.concatenate([vals, -vals]))
    limit = max(floor, sigma_mult * s)
    k = int(np.argmax(vals))
    return (ids[k], float(vals[k])) if vals[k] > limit else None


def per_position_max(labels: list[tuple[str, str]], resid: np.ndarray, kinds: set[str] | None = None
                     ) -> dict[str, float]:
    out: dict[str, float] = {}
    for (pid, kind), r in zip(labels, resid, strict=True):
        if kinds is None or kind in kinds:
            out[pid] = max(out.get(pid, 0.0), abs(float(r)))
    return out
