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
from .budget import Budget
from .calibration_schema import FORMAT, VERSION, validate_calibration
from .errors import SessionError
from .model import TriadModel
from .results import Fit, GateFailure, Method, Noise, Notice, Reader, Temperature, VerificationPoint


def _software(r: Reader) -> dict[str, str]:
    sw = r.sub("software")
    return {"name": sw.text("name"), "version": sw.text("version")}


def utc_now() -> str:
    """The current time as calibration.json writes it (ISO 8601, seconds, Z)."""
    return _dt.datetime.now(_dt.UTC).strftime("%Y-%m-%dT%H:%M:%SZ")


@dataclass
class Calibration:
    """A solved calibration; the sections besides the coefficients are typed (results.py)."""

    probe: dict[str, Any]
    accel: TriadModel
    mag: TriadModel
    azimuth_offset_deg: float
    dip_deg: float
    method: Method
    fit: Fit
    noise: Noise
    uncertainty: Budget | None = None  # None: no budget (the paper's baseline)
    verification: tuple[VerificationPoint, ...] = ()
    gate_failures: tuple[GateFailure, ...] = ()
    #: the warnings, as codes with parameters (each view words them in its language)
    notices: tuple[Notice, ...] = ()
    temperature: Temperature | None = None  # None: the session has no temperature readings
    tolerances: dict[str, float] = field(default_factory=dict)  # the limits it was judged by (tolerances.json)
    session: dict[str, Any] = field(default_factory=dict)
    session_sha256: str = ""
    created_utc: str = field(default_factory=utc_now)
    #: the program that computed it (as read back: a reissue shows the original version)
    software: dict[str, str] = field(default_factory=lambda: {"name": SOFTWARE_NAME, "version": __version__})

    @property
    def accepted(self) -> bool:
        return not self.gate_failures

    @property
    def warnings(self) -> tuple[str, ...]:
        """The warnings in English, as calibration.json writes them for its readers."""
        return self.warning_texts("en")

    def warning_texts(self, lang: str = "en") -> tuple[str, ...]:
        """The warnings in `lang` (core/messages.py)."""
        return tuple(n.text(lang) for n in self.notices)

    @property
    def temperature_terms(self) -> bool:
        """Whether either triad corrects its bias/scale for the board temperature (model.py)."""
        return bool(self.accel.layout.n_temp or self.mag.layout.n_temp)

    @property
    def reference_temperature_c(self) -> float | None:
        """T₀ the temperature terms are about (the frames without a temperature are taken at it)."""
        for t in (self.accel, self.mag):
            if t.layout.n_temp:
                return t.reference_c
        return None

    def vectors(self, raw: np.ndarray, temp_c: np.ndarray | float | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Normalised gravity and field (N, 3) for raw frames (N, 6) at board temperatures
        temp_c (°C, (N,) or one for all); None or NaN: unknown, taken at the reference
        temperature (no temperature correction)."""
        raw = np.atleast_2d(np.asarray(raw, float))
        return self.accel.apply(raw[:, :3], temp_c), self.mag.apply(raw[:, 3:6], temp_c)

    def angles(
        self, raw: np.ndarray, temp_c: np.ndarray | float | None = None
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Zenith, magnetic azimuth, toolface (degrees; NaN where vertical) for raw frames."""
        g, b = self.vectors(raw, temp_c)
        return ang.angles(g, b)

    def angle_uncertainty(self, raw: np.ndarray, temp_c: np.ndarray | float | None = None) -> np.ndarray:
        """Expanded uncertainty U (k = 2), degrees (N, 3) of zenith, azimuth, toolface for raw
        frames (N, 6); NaN where the angle is undefined. SessionError if there is no budget.
        A frame without a temperature carries the uncorrected temperature drift as well."""
        from .solver.uncertainty import for_calibration

        if self.uncertainty is None:
            raise SessionError(
                "<calibration>",
                "uncertainty",
                "this calibration carries no uncertainty budget (solved by an older version "
                "or by the paper's gradient procedure)",
            )
        raw = np.atleast_2d(np.asarray(raw, float))
        t = None if temp_c is None else np.broadcast_to(np.asarray(temp_c, float), (len(raw),))
        return for_calibration(self.uncertainty, self.accel, self.mag, raw, t)

    def nonlinearity_curves(self) -> dict[str, Any]:
        return {"accelerometer": self.accel.nonlinearity_curves(), "magnetometer": self.mag.nonlinearity_curves()}

    def to_json(self) -> dict[str, Any]:
        return {
            "format": FORMAT,
            "version": VERSION,
            "accepted": self.accepted,
            "gate_failures": [f.to_json() for f in self.gate_failures],
            "warnings": list(self.warnings),
            "warning_codes": [n.to_json() for n in self.notices],
            "probe": self.probe,
            "session": self.session,
            "created_utc": self.created_utc,
            "method": self.method.to_json(),
            "accelerometer": self.accel.to_json(),
            "magnetometer": self.mag.to_json(),
            "azimuth_offset_deg": self.azimuth_offset_deg,
            "dip_deg": self.dip_deg,
            "fit": self.fit.to_json(),
            "uncertainty": self.uncertainty.to_json() if self.uncertainty is not None else {},
            "verification": [v.to_json() for v in self.verification],
            "temperature": self.temperature.to_json() if self.temperature is not None else {},
            "noise": self.noise.to_json(),
            "tolerances": dict(self.tolerances),
            "curves": self.nonlinearity_curves(),
            "session_sha256": self.session_sha256,
            "software": dict(self.software),
        }

    @classmethod
    def from_json(cls, d: Any, file: str = "<calibration>") -> Calibration:
        """Read a calibration document; SessionError names the file and field on anything wrong."""
        validate_calibration(d, file)
        triads = {key: TriadModel.from_json(d[key]) for key in ("accelerometer", "magnetometer")}
        r = Reader(d, "", file)
        budget = Budget.from_json(r.sub("uncertainty"))
        if budget is not None:
            want = len(triads["accelerometer"].params) + len(triads["magnetometer"].params) + 2
            if len(budget.parameters) != want:
                raise SessionError(
                    file,
                    "uncertainty.parameters",
                    f"{len(budget.parameters)} parameters, but the coefficients have {want}",
                )
        return cls(
            probe=d.get("probe", {}),
            accel=triads["accelerometer"],
            mag=triads["magnetometer"],
            azimuth_offset_deg=r.number("azimuth_offset_deg"),
            dip_deg=r.number("dip_deg"),
            method=Method.from_json(r.sub("method")),
            fit=Fit.from_json(r.sub("fit")),
            noise=Noise.from_json(r.sub("noise")),
            uncertainty=budget,
            verification=tuple(VerificationPoint.from_json(v) for v in r.items("verification")),
            gate_failures=tuple(GateFailure.from_json(g) for g in r.items("gate_failures")),
            notices=_notices(r),
            temperature=Temperature.from_json(r.sub("temperature")),
            tolerances=_tolerances(r),
            session=d.get("session", {}),
            session_sha256=d.get("session_sha256", ""),
            created_utc=d.get("created_utc", ""),
            software=_software(r),
        )


def _notices(r: Reader) -> tuple[Notice, ...]:
    """The warnings as codes; a file from before the codes has only their English text."""
    if "warning_codes" in r.d:
        return tuple(Notice.from_json(n) for n in r.items("warning_codes"))
    return tuple(Notice.legacy(w) for w in r.texts("warnings"))


def _tolerances(r: Reader) -> dict[str, float]:
    """The recorded limits: numbers by name; absent in files written before they were recorded."""
    if "tolerances" not in r.d:
        return {}
    t = r.sub("tolerances")
    return {k: t.number(k) for k in t.d}
