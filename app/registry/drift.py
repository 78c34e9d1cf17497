"""Drift of one probe across its calibrations: every coefficient, the verification errors,
and the changes beyond the probe model's limits (resources/drift_limits.json).

Changes are taken between consecutive calibrations (the certificate's question: what
moved since the probe was last calibrated) and kept in the units the limits use: bias as
a fraction of full scale, scale relative, non-orthogonality in radians, errors in degrees.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

from app.core.calibration import Calibration
from app.core.results import VerificationPoint, max_abs
from app.resources import resource

from .errors import RegistryError
from .readjson import read_object

log = logging.getLogger(__name__)

TRIADS = ("accelerometer", "magnetometer")
AXES = ("x", "y", "z")
LIMITS_FILE = "drift_limits.json"
GROUPS = tuple(f"{t}.{k}" for t in TRIADS for k in ("bias", "scale", "nonorthogonality")) + (
    "verification.zenith_deg",
    "verification.azimuth_deg",
)


#: the names a limits table may hold: each group's change, and the largest error as found
LIMIT_NAMES = GROUPS + ("as_found.zenith_deg", "as_found.azimuth_deg")


@lru_cache(maxsize=1)
def _limits_doc() -> dict:
    src = resource(LIMITS_FILE)
    doc = read_object(src, "drift_limits_unreadable", "drift_limits_table")
    _check_limits(doc, str(src))
    return doc


def _check_limits(doc: object, src: str) -> None:
    """RegistryError naming the file and the entry of a limits document that cannot be used."""
    if not isinstance(doc, dict):
        raise RegistryError.said("drift_limits_table", file=src, where="$")
    if not isinstance(doc.get("default"), dict):
        raise RegistryError.said("drift_limits_table", file=src, where="default")
    models = doc.get("models")
    if models is not None and not isinstance(models, dict):
        raise RegistryError.said("drift_limits_models", file=src, where="models")
    tables = [("default", doc["default"])] + [(f"models.{m}", t) for m, t in (models or {}).items()]
    for where, table in tables:
        if table is None:
            continue
        if not isinstance(table, dict):
            raise RegistryError.said("drift_limits_table", file=src, where=where)
        for k, v in table.items():
            if k not in LIMIT_NAMES:
                raise RegistryError.said(
                    "drift_limit_unknown", file=src, where=f"{where}.{k}", known=", ".join(LIMIT_NAMES)
                )
            if not isinstance(v, (int, float)) or isinstance(v, bool) or not v > 0 or not math.isfinite(v):
                raise RegistryError.said("drift_limit_value", file=src, where=f"{where}.{k}", got=repr(v))


def limits_for(model: str) -> dict[str, float]:
    """The limits of a probe model: its own entries over the default ones."""
    doc = _limits_doc()
    return {**doc["default"], **((doc.get("models") or {}).get(model) or {})}


def coefficients(cal: Calibration) -> dict[str, float]:
    """The named coefficients of a calibration (bias/scale per axis, g0…g5, Δα)."""
    out: dict[str, float] = {}
    for t, tri in zip(TRIADS, (cal.accel, cal.mag), strict=True):
        for k, values in (("bias", tri.bias), ("scale", tri.scale)):
            for a, v in zip(AXES, values, strict=True):
                out[f"{t}.{k}.{a}"] = float(v)
        for i, v in enumerate(tri.nonorthogonality):
            out[f"{t}.nonorthogonality.g{i}"] = float(v)
    out["azimuth_offset_deg"] = cal.azimuth_offset_deg
    return out


def max_abs_errors(rows: Sequence[VerificationPoint]) -> dict[str, float | None]:
    """Largest |zenith| and |azimuth| error of the verification positions (None where there are none)."""
    return {
        "zenith_deg": max_abs([v.zenith_error_deg for v in rows]),
        "azimuth_deg": max_abs([v.azimuth_error_deg for v in rows]),
    }


def max_abs_as_found(rows: Sequence[dict] | None) -> dict[str, float | None]:
    """Largest |zenith| and |azimuth| error as found (asfound.as_found rows; None where there are none)."""
    return {q: max_abs([r["as_found"][q] for r in rows or []]) for q in ("zenith_deg", "azimuth_deg")}


def changes(prev: Calibration, cal: Calibration) -> dict[str, float]:
    """Change of every coefficient and of the verification errors, in the limits' units."""
    a, b = coefficients(prev), coefficients(cal)
    out: dict[str, float] = {}
    for name, v in b.items():
        if ".bias." in name:
            scale = a[name.replace(".bias.", ".scale.")]
            out[name] = (v - a[name]) / abs(scale) if scale else math.inf
        elif ".scale." in name:
            out[name] = (v - a[name]) / abs(a[name]) if a[name] else math.inf
        else:
            out[name] = v - a[name]
    ea, eb = max_abs_errors(prev.verification), max_abs_errors(cal.verification)
    for q in ("zenith_deg", "azimuth_deg"):
        before, after = ea[q], eb[q]
        if before is not None and after is not None:
            out[f"verification.{q}"] = after - before
    return out


def group_of(name: str) -> str:
    """`accelerometer.bias.x` → `accelerometer.bias`: the key of its limit."""
    parts = name.split(".")
    return ".".join(parts[:2]) if parts[0] in TRIADS else name


@dataclass(frozen=True)
class Flag:
    quantity: str
    change: float
    limit: float

    def to_json(self) -> dict[str, Any]:
        return {"quantity": self.quantity, "change": self.change, "limit": self.limit}


def flags(prev: Calibration | None, cal: Calibration, model: str, as_found: list[dict] | None = None) -> list[Flag]:
    """What changed beyond the model's limits since `prev` (and an as-found beyond tolerance)."""
    lim = limits_for(model)
    out: list[Flag] = []
    if prev is not None:
        for name, ch in changes(prev, cal).items():
            limit = lim.get(group_of(name))
            if limit is not None and not abs(ch) <= limit:
                out.append(Flag(name, ch, limit))
    found = max_abs_as_found(as_found)
    for q in ("zenith_deg", "azimuth_deg"):
        limit, worst = lim.get(f"as_found.{q}"), found[q]
        if limit is not None and worst is not None and worst > limit:
            out.append(Flag(f"as_found.{q}", worst, limit))
    return out


def _verification_ratio(
    i: int, cals: list[Calibration], group: str, ch: dict[str, float], limit: float
) -> tuple[float | None, str | None]:
    """The plot's y of a verification group and, where there is none, why: a calibration
    recorded without verification positions has no error to compare, which is not a change of 0."""
    quantity = group.split(".", 1)[1]
    here = max_abs_errors(cals[i].verification)[quantity]
    if here is None:
        return None, "no_verification" if not cals[i].verification else "not_defined"
    if i == 0:
        return 0.0, None
    if max_abs_errors(cals[i - 1].verification)[quantity] is None:
        return None, "previous_no_verification" if not cals[i - 1].verification else "previous_not_defined"
    return abs(ch[group]) / limit, None


def history(cals: list[Calibration], model: str) -> list[dict[str, Any]]:
    """One row per calibration, oldest first: its coefficients, its verification errors, the
    changes since the one before and the flags among them (the drift table).

    `ratio` is the drift plot's y per limit group: the largest |change| as a fraction of its
    limit (0 for the first calibration, the reference). A verification group's ratio is None
    where this calibration or the one before has no verification error to compare, with the
    reason in `missing` (no_verification, previous_no_verification, not_defined,
    previous_not_defined): the plot shows a gap there, not a 0 that would read "no change".
    """
    lim = limits_for(model)
    rows = []
    for i, cal in enumerate(cals):
        ch = changes(cals[i - 1], cal) if i else {}
        ratio: dict[str, float | None] = {}
        missing: dict[str, str] = {}
        for g in GROUPS:
            if g not in lim:
                continue
            if g.startswith("verification."):
                ratio[g], why = _verification_ratio(i, cals, g, ch, lim[g])
                if why is not None:
                    missing[g] = why
            else:
                ratio[g] = max((abs(v) / lim[g] for n, v in ch.items() if group_of(n) == g), default=0.0)
        rows.append(
            {
                "created_utc": cal.created_utc,
                "coefficients": coefficients(cal),
                "verification": max_abs_errors(cal.verification),
                "changes": ch,
                "flags": [f.to_json() for f in flags(cals[i - 1] if i else None, cal, model)],
                "ratio": ratio,
                "missing": missing,
            }
        )
    return rows
