"""Quality gates (method.md note 9): name a misplaced position rather than absorb it.

A position whose residual stands far above the rest — against a robust spread of all
residuals and an absolute floor — is reported by id as probably misplaced, removed from
the fit, and the search repeated. Limits live in resources/tolerances.json.
"""

from __future__ import annotations

import json
import math

import numpy as np

from ...resources import TOLERANCES, resource
from ..errors import SessionError
from ..results import GateFailure
from ..validate import show

# Every field tolerances.json must have: the limits live in the file only, and a file that
# misses one, misspells one or gives a non-number is an error naming the file and the field.
TOLERANCE_FIELDS: dict[str, type] = {
    "outlier_sigma": float,  # robust sigmas above which a position is an outlier
    "accel_outlier_floor_g": float,  # ... and never below these absolute floors
    "mag_outlier_floor": float,
    "azimuth_outlier_floor_deg": float,
    "plane_rms_limit_g": float,  # gates: stage-1 plane residual RMS, magnetometer RMS
    "mag_rms_limit": float,
    "max_outliers": int,  # positions the gates may remove before giving up
    "temperature_range_warn_c": float,  # warnings
}
# verification tolerances belong to the probe model: resources/probe_models/ (app/core/probe_model.py)


__all__ = [
    "GateFailure",
    "TOLERANCE_FIELDS",
    "tolerances",
    "parse_tolerances",
    "robust_sigma",
    "worst_position",
    "per_position_max",
]


def tolerances() -> dict[str, float]:
    """The limits the quality gates judge by, from resources/tolerances.json."""
    node = resource(*TOLERANCES)
    return parse_tolerances(node.read_text(encoding="utf-8"), str(node))


def parse_tolerances(text: str, file: str) -> dict[str, float]:
    """The tolerances of `file`; a SessionError worded from a code (any language) names the field."""
    try:
        doc = json.loads(text)
    except json.JSONDecodeError as e:
        raise SessionError.coded(file, "", "not_json", line=e.lineno, column=e.colno, detail=e.msg) from None
    if not isinstance(doc, dict):
        raise SessionError.coded(file, "$", "expected_what", what="a JSON object of named limits", got=show(doc))
    unknown = sorted(set(doc) - set(TOLERANCE_FIELDS))
    if unknown:
        raise SessionError.coded(file, unknown[0], "tolerance_unknown", known=", ".join(TOLERANCE_FIELDS))
    out: dict[str, float] = {}
    for name, kind in TOLERANCE_FIELDS.items():
        if name not in doc:
            raise SessionError.coded(file, name, "missing")
        v = doc[name]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v < 0:
            raise SessionError.coded(file, name, "tolerance_negative", got=repr(v))
        if kind is int and v != int(v):
            raise SessionError.coded(file, name, "tolerance_whole", got=repr(v))
        out[name] = int(v) if kind is int else float(v)
    return out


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


def per_position_max(
    labels: list[tuple[str, str]], resid: np.ndarray, kinds: set[str] | None = None
) -> dict[str, float]:
    out: dict[str, float] = {}
    for (pid, kind), r in zip(labels, resid, strict=True):
        if kinds is None or kind in kinds:
            out[pid] = max(out.get(pid, 0.0), abs(float(r)))
    return out
