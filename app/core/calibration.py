"""The result of a solve: coefficients, Δα, fit, uncertainty, verification; JSON I/O.

`Calibration.angles(raw)` is what `inclical apply` and the workstation's live readout use,
so a calibration file read back gives exactly the angles the solver reported.
"""

from __future__ import annotations

import datetime as _dt
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .. import SOFTWARE_NAME, __version__
from . import angles as ang
from .errors import SessionError, check_format
from .model import TriadModel

FORMAT = "inclical.calibration"
VERSION = 1


@dataclass
class Calibration:
    probe: dict
    accel: TriadModel
    mag: TriadModel
    azimuth_offset_deg: float
    dip_deg: float
    method: dict = field(default_factory=dict)
    fit: dict = field(default_factory=dict)
    uncertainty: dict = field(default_factory=dict)
    verification: list = field(default_factory=list)
    gate_failures: list = field(default_factory=list)   # GateFailure
    warnings: list = field(default_factory=list)
    temperature: dict = field(default_factory=dict)
    noise: dict = field(default_factory=dict)
    session: dict = field(default_factory=dict)
    session_sha256: str = ""
    created_utc: str = field(default_factory=lambda: _dt.datetime.now(_dt.UTC).strftime("%Y-%m-%dT%H:%M:%SZ"))

    @property
    def accepted(self) -> bool:
        return not self.gate_failures

    def vectors(self, raw: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Normalised gravity and field (N, 3) for raw frames (N, 6)."""
        raw = np.atleast_2d(np.asarray(raw, float))
        return self.accel.apply(raw[:, :3]), self.mag.apply(raw[:, 3:6])

    def angles(self, raw: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Zenith, magnetic azimuth, toolface (degrees; NaN where vertical) for raw frames."""
        g, b = self.vectors(raw)
        return ang.angles(g, b)

    def nonlinearity_curves(self) -> dict:
        return {"accelerometer": self.accel.nonlinearity_curves(), "magnetometer": self.mag.nonlinearity_curves()}

    def to_json(self) -> dict:
        return {
            "format": FORMAT,
            "version": VERSION,
            "accepted": self.accepted,
            "gate_failures": [f.to_json() if hasattr(f, "to_json") else f for f in self.gate_failures],
            "warnings": list(self.warnings),
            "probe": self.probe,
            "session": self.session,
            "created_utc": self.created_utc,
            "method": self.method,
            "accelerometer": self.accel.to_json(),
            "magnetometer": self.mag.to_json(),
            "azimuth_offset_deg": self.azimuth_offset_deg,
            "dip_deg": self.dip_deg,
            "fit": self.fit,
            "uncertainty": self.uncertainty,
            "verification": self.verification,
            "temperature": self.temperature,
            "noise": self.noise,
            "curves": self.nonlinearity_curves(),
            "session_sha256": self.session_sha256,
            "software": {"name": SOFTWARE_NAME, "version": __version__},
        }

    @classmethod
    def from_json(cls, d: Any, file: str = "<calibration>") -> Calibration:
        """Read a calibration document; SessionError names the file and field on anything wrong."""
        if not isinstance(d, dict):
            raise SessionError(file, "$", "expected a JSON object")
        check_format(d, FORMAT, VERSION, file)
        triads = {}
        for key in ("accelerometer", "magnetometer"):
            t = d.get(key)
            if not isinstance(t, dict):
                raise SessionError(file, key, "expected an object with the triad's coefficients")
            for sub, n in (("bias", 3), ("scale", 3), ("nonorthogonality", 6)):
                v = t.get(sub)
                if not (isinstance(v, list) and len(v) == n and all(isinstance(x, (int, float)) and not isinstance(x, bool)
                                                                    and np.isfinite(x) for x in v)):
                    raise SessionError(file, f"{key}.{sub}", f"expected {n} finite numbers")
            if any(abs(s) < 1e-9 for s in t["scale"]):
                raise SessionError(file, f"{key}.scale", "a scale factor of zero cannot be applied")
            try:
                triads[key] = TriadModel.from_json(t)
            except (ValueError, KeyError, TypeError) as e:
                raise SessionError(file, f"{key}.nonlinearity", f"malformed ({e})") from None
        off = d.get("azimuth_offset_deg", 0.0)
        return cls(probe=d.get("probe", {}), accel=triads["accelerometer"], mag=triads["magnetometer"],
                   azimuth_offset_deg=float(off or 0.0), dip_deg=float(d.get("dip_deg") or 0.0),
                   method=d.get("method", {}), fit=d.get("fit", {}), uncertainty=d.get("uncertainty", {}),
                   verification=d.get("verification", []),
                   gate_failures=list(d.get("gate_failures", [])), warnings=d.get("warnings", []),
                   temperature=d.get("temperature", {}), noise=d.get("noise", {}), session=d.get("session", {}),
                   session_sha256=d.get("session_sha256", ""), created_utc=d.get("created_utc", ""))
