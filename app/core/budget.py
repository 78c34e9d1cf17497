"""The uncertainty budget a calibration carries (GUM, JCGM 100), as data: what
calibration.json records under "uncertainty" and what `apply --uncertainty` evaluates.

The solver builds it (solver/uncertainty.py); this module only holds it, reads and writes it,
and turns the angle Jacobians of some frames into variances — so the calibration file
reader needs nothing of the solver.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .results import Reader

K = 2.0


@dataclass
class AngleJacobians:
    """∂(zenith, azimuth, toolface)/∂params (N, 3, P) at N frames, plus ∂/∂g and ∂/∂b for biases."""

    inc: np.ndarray
    az: np.ndarray
    tf: np.ndarray
    jp: np.ndarray  # (N, 3, P) over [accel params, mag params, Δα, δ]
    dg: np.ndarray  # (N, 3, 3): angle × g component
    db: np.ndarray  # (N, 3, 3): angle × b component


@dataclass(eq=False)
class Budget:
    """What calibration.json records under "uncertainty" and what `apply --uncertainty` uses."""

    parameters: list[str]
    covariance: np.ndarray  # combined (Type A + B) over `parameters`
    direct_azimuth_var: float  # deg², enters the azimuth directly
    bias_var: tuple[float, float]  # (accelerometer, magnetometer), unit field²
    reference_u: dict[str, float]  # standard u of the verification references, deg
    components: list[dict[str, Any]] = field(default_factory=list)
    summary: dict[str, Any] = field(default_factory=dict)
    profile: dict[str, Any] = field(default_factory=dict)
    temperature_range_c: float = 0.0
    k: float = K
    #: (accelerometer, magnetometer) bias variance, unit field², added for a frame whose board
    #: temperature is unknown where the calibration has temperature terms: it is then taken at
    #: the reference, and the fitted drift over the session's range is left uncorrected
    temperature_bias_var: tuple[float, float] = (0.0, 0.0)

    def __eq__(self, other: object) -> bool:
        """Equal when they write the same JSON (the covariance compared element by element)."""
        return isinstance(other, Budget) and self.to_json() == other.to_json()

    # equal by value but mutable (numpy covariance inside): unhashable, as a dict is; mypy types
    # __hash__ as a method, so the None that says so needs the ignore
    __hash__ = None  # type: ignore[assignment]

    def spread(self, angle: str) -> tuple[float | None, float | None]:
        """(RMS, max) of the expanded U of 'zenith', 'azimuth' or 'toolface' over the attitude grid."""
        s = self.summary.get(f"{angle}_deg") or {}
        return s.get("U_rms"), s.get("U_max")

    def variances(
        self,
        aj: AngleJacobians,
        cov: np.ndarray | None = None,
        direct: float | None = None,
        bias: tuple[float, float] | None = None,
        unknown_temp: np.ndarray | None = None,
    ) -> np.ndarray:
        """Variance (N, 3) of zenith, azimuth, toolface; NaN where the angle is undefined.

        unknown_temp (N,): frames without a board temperature (temperature_bias_var added).
        """
        c = self.covariance if cov is None else cov
        # Jᵀ C J per frame and angle through one matrix product: the three-operand einsum
        # loops over both parameter indices in C without BLAS (a tenth of a solve's time)
        var = np.sum((aj.jp @ c) * aj.jp, -1)
        ba, bm = self.bias_var if bias is None else bias
        var = var + ba * np.sum(aj.dg**2, -1) + bm * np.sum(aj.db**2, -1)
        if unknown_temp is not None and any(self.temperature_bias_var):
            ta, tm = self.temperature_bias_var
            extra = ta * np.sum(aj.dg**2, -1) + tm * np.sum(aj.db**2, -1)
            var = var + np.where(np.asarray(unknown_temp, bool)[:, None], extra, 0.0)
        var[:, 1] += self.direct_azimuth_var if direct is None else direct
        defined = np.stack([np.isfinite(aj.inc), np.isfinite(aj.az), np.isfinite(aj.tf)], 1)
        return np.where(defined & np.isfinite(var), np.maximum(var, 0.0), np.nan)

    def expanded(self, aj: AngleJacobians, unknown_temp: np.ndarray | None = None) -> np.ndarray:
        """Expanded uncertainty U = k·u (N, 3), degrees; NaN where the angle is undefined."""
        u: NDArray[np.float64] = self.k * np.sqrt(self.variances(aj, unknown_temp=unknown_temp))
        return u

    def to_json(self) -> dict[str, Any]:
        return {
            "method": "GUM (JCGM 100:2008), first-order propagation; Type A from the fit, Type B from the stand profile",
            "coverage_factor": self.k,
            "coverage": f"expanded uncertainty U = k·u, k = {self.k:g} (about 95 %)",
            "stand_profile": self.profile,
            "temperature_range_c": self.temperature_range_c,
            "components": self.components,
            **self.summary,
            "reference_standard_deg": dict(self.reference_u),
            "parameters": list(self.parameters),
            "covariance": self.covariance.tolist(),
            "azimuth_direct_variance_deg2": self.direct_azimuth_var,
            "bias_variance": {"accelerometer": self.bias_var[0], "magnetometer": self.bias_var[1]},
            "temperature_bias_variance": {
                "accelerometer": self.temperature_bias_var[0],
                "magnetometer": self.temperature_bias_var[1],
            },
        }

    @classmethod
    def from_json(cls, r: Reader) -> Budget | None:
        """The budget of a calibration file; None for an empty one (no budget: the paper's
        baseline). Anything else malformed is a SessionError naming the JSON path."""
        d = r.d
        if not d:
            return None
        names = list(r.texts("parameters"))
        try:
            c = np.asarray(r.raw("covariance"), float)
        except (TypeError, ValueError):
            raise r.coded("covariance", "expected_square_matrix", n=len(names)) from None
        if c.shape != (len(names), len(names)) or not np.all(np.isfinite(c)):
            raise r.coded("covariance", "expected_square_matrix", n=len(names))

        def num(rr: Reader, key: str) -> float:
            v = rr.number(key)
            if not math.isfinite(v) or v < 0:
                raise rr.coded(key, "expected_finite_min", lo=0, unit="", or_null="", got=repr(v))
            return v

        bias = r.sub("bias_variance")
        ref = r.sub("reference_standard_deg")
        # absent in files written before the temperature terms: nothing to add
        tb = r.sub("temperature_bias_variance") if "temperature_bias_variance" in d else None
        t_bias = (num(tb, "accelerometer"), num(tb, "magnetometer")) if tb is not None else (0.0, 0.0)
        summary: dict[str, Any] = {
            k: d[k]
            for k in ("zenith_deg", "azimuth_deg", "toolface_deg", "by_zenith", "azimuth_offset_deg", "dip_deg")
            if k in d
        }
        return cls(
            names,
            c,
            num(r, "azimuth_direct_variance_deg2"),
            (num(bias, "accelerometer"), num(bias, "magnetometer")),
            {k: num(ref, k) for k in ("zenith_deg", "azimuth_deg")},
            components=list(d.get("components") or []),
            summary=summary,
            profile=d.get("stand_profile") or {},
            temperature_range_c=num(r, "temperature_range_c"),
            k=num(r, "coverage_factor"),
            temperature_bias_var=t_bias,
        )
