"""What a solve found besides the coefficients, typed: fit, method, uncertainty, verification.

Each class has one JSON codec: `to_json()` writes the layout of calibration.json
(`../shared/docs/formats.md`; the keys are the ones the file has always had) and
`from_json(d, path)` reads it back, raising `SessionError` naming the JSON path of the first
missing or malformed field. A value that may genuinely be absent (an azimuth at a vertical
position, a verification without a zenith reference) is an Optional here and `null` there;
anything else missing is an error, never a silent default.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from . import messages
from .errors import SessionError

JSON = dict[str, Any]


class Reader:
    """Typed access to one decoded JSON object, naming `file` and the JSON path on errors."""

    def __init__(self, d: Any, path: str, file: str = "<calibration>") -> None:
        if not isinstance(d, dict):
            raise SessionError.coded(file, path or "$", "expected_object")
        self.d: dict[str, Any] = d
        self.path = path
        self.file = file

    def where(self, key: str | int) -> str:
        if isinstance(key, int):
            return f"{self.path}[{key}]"
        return f"{self.path}.{key}" if self.path else key

    def fail(self, key: str | int, problem: str) -> SessionError:
        return SessionError(self.file, self.where(key), problem)

    def coded(self, key: str | int, code: str, **params: Any) -> SessionError:
        """fail() with the problem as a code (core/messages.py), worded in each view's language."""
        return SessionError.coded(self.file, self.where(key), code, **params)

    def raw(self, key: str) -> Any:
        if key not in self.d:
            raise self.coded(key, "missing")
        return self.d[key]

    def sub(self, key: str) -> Reader:
        return Reader(self.raw(key), self.where(key), self.file)

    def items(self, key: str) -> list[Reader]:
        v = self.raw(key)
        if not isinstance(v, list):
            raise self.coded(key, "expected_list")
        return [Reader(x, f"{self.where(key)}[{i}]", self.file) for i, x in enumerate(v)]

    def number(self, key: str) -> float:
        v = self.raw(key)
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise self.coded(key, "expected_number", got=repr(v))
        return float(v)

    def opt_number(self, key: str) -> float | None:
        return None if self.raw(key) is None else self.number(key)

    def integer(self, key: str) -> int:
        v = self.raw(key)
        if isinstance(v, bool) or not isinstance(v, int):
            raise self.coded(key, "expected_integer", got=repr(v))
        return v

    def text(self, key: str) -> str:
        v = self.raw(key)
        if not isinstance(v, str):
            raise self.coded(key, "expected_string", got=repr(v))
        return v

    def flag(self, key: str) -> bool:
        v = self.raw(key)
        if not isinstance(v, bool):
            raise self.coded(key, "expected_flag", got=repr(v))
        return v

    def texts(self, key: str) -> tuple[str, ...]:
        v = self.raw(key)
        if not (isinstance(v, list) and all(isinstance(x, str) for x in v)):
            raise self.coded(key, "expected_strings")
        return tuple(v)

    def numbers(self, key: str, n: int | None = None, optional: bool = False) -> tuple[float, ...]:
        """A list of numbers (exactly n when given); `optional` lets entries be null (NaN here)."""
        v = self.raw(key)
        ok = (
            isinstance(v, list)
            and (n is None or len(v) == n)
            and all((optional and x is None) or (isinstance(x, (int, float)) and not isinstance(x, bool)) for x in v)
        )
        if not ok:
            raise self.coded(key, "expected_numbers", n=n) if n is not None else self.coded(key, "expected_number_list")
        return tuple(math.nan if x is None else float(x) for x in v)


def _opt_json(x: float) -> float | None:
    """NaN (an entry the solver could not compute) as JSON null."""
    return None if math.isnan(x) else x


def _opt_triple(v: tuple[float, float, float]) -> list[float] | None:
    """A per-channel triple, or null where it could not be estimated (one sample per position)."""
    return None if any(math.isnan(x) for x in v) else list(v)


# ------------------------------------------------------------------ gate failures

Params = tuple[tuple[str, Any], ...]


def _params(kw: dict[str, Any]) -> Params:
    """Parameters as an immutable tuple of pairs: lists become tuples, numpy scalars numbers."""

    def plain(v: Any) -> Any:
        if isinstance(v, (list, tuple)):
            return tuple(plain(x) for x in v)
        return v.item() if hasattr(v, "item") and not isinstance(v, (str, bytes)) else v

    return tuple((k, plain(v)) for k, v in kw.items())


def _params_json(params: Params) -> JSON:
    return {k: list(v) if isinstance(v, tuple) else v for k, v in params}


def _read_params(r: Reader) -> Params:
    params = r.raw("params")
    if not isinstance(params, dict):
        raise r.coded("params", "expected_object")
    return _params(params)


@dataclass(frozen=True)
class GateFailure:
    """A failed quality gate: which, why, and the positions it names (may be none).

    `code` and `params` say why for each view to format in its own language
    (core/messages.py); `message` is the English text, written for readers of the file. A
    failure read from an older file may have no code: its message is shown as written.
    """

    gate: str
    message: str
    positions: tuple[str, ...] = ()
    code: str = ""
    params: Params = ()

    @classmethod
    def coded(cls, gate: str, code: str, positions: tuple[str, ...] = (), **params: Any) -> GateFailure:
        """A failure whose English message is made from its code (the two cannot disagree)."""
        p = _params(params)
        return cls(gate, messages.text(code, dict(p), "en"), tuple(positions), code, p)

    def text(self, lang: str = "en") -> str:
        """Why, in `lang`."""
        return messages.text(self.code, dict(self.params), lang) if self.code else self.message

    def line(self, lang: str = "en") -> str:
        """ "gate: why [positions]" in `lang`."""
        return messages.failure_line(self.gate, self.code, dict(self.params), self.message, self.positions, lang)

    def to_json(self) -> JSON:
        d: JSON = {"gate": self.gate, "message": self.message, "positions": list(self.positions)}
        if self.code:
            d["code"] = self.code
            d["params"] = _params_json(self.params)
        return d

    @classmethod
    def from_json(cls, r: Reader) -> GateFailure:
        code = r.text("code") if "code" in r.d else ""
        params = _read_params(r) if "params" in r.d else ()
        return cls(r.text("gate"), r.text("message"), r.texts("positions"), code, params)


@dataclass(frozen=True)
class Notice:
    """A warning as a code and its parameters (calibration.json `warning_codes`)."""

    code: str
    params: Params = ()

    @classmethod
    def of(cls, code: str, **params: Any) -> Notice:
        return cls(code, _params(params))

    @classmethod
    def legacy(cls, text: str) -> Notice:
        """A warning of an older file that recorded only its English text."""
        return cls("text", (("text", text),))

    def text(self, lang: str = "en") -> str:
        return messages.text(self.code, dict(self.params), lang)

    def to_json(self) -> JSON:
        return {"code": self.code, "params": _params_json(self.params)}

    @classmethod
    def from_json(cls, r: Reader) -> Notice:
        return cls(r.text("code"), _read_params(r))


# ------------------------------------------------------------------ verification


@dataclass(frozen=True)
class VerificationPoint:
    """One verification position: the stand's reference, the computed angles, the errors,
    and their expanded uncertainties U (k = 2) from the calibration's budget.

    None means "not defined there": no zenith reading at the stand, an azimuth or toolface
    of a vertical attitude, the error of an undefined angle, a calibration without a budget.
    """

    id: str
    reference_zenith_deg: float | None
    reference_azimuth_deg: float | None
    zenith_deg: float | None
    azimuth_deg: float | None
    toolface_deg: float | None
    zenith_error_deg: float | None
    azimuth_error_deg: float | None
    u_zenith_deg: float | None = None  # U of the reading
    u_azimuth_deg: float | None = None
    u_toolface_deg: float | None = None
    u_zenith_error_deg: float | None = None  # U of the error: the reading's and the reference's
    u_azimuth_error_deg: float | None = None

    def to_json(self) -> JSON:
        return {
            "id": self.id,
            # formats.md lists toolface beside zenith and azimuth; the stand measures no
            # toolface at a verification position (conventions.md: quadrant and limb only),
            # so its reference and error are null, not a nominal passed off as a reading
            "reference": {
                "zenith_deg": self.reference_zenith_deg,
                "azimuth_deg": self.reference_azimuth_deg,
                "toolface_deg": None,
            },
            "computed": {
                "zenith_deg": self.zenith_deg,
                "azimuth_deg": self.azimuth_deg,
                "toolface_deg": self.toolface_deg,
            },
            "error": {"zenith_deg": self.zenith_error_deg, "azimuth_deg": self.azimuth_error_deg, "toolface_deg": None},
            "uncertainty": {
                "zenith_deg": self.u_zenith_deg,
                "azimuth_deg": self.u_azimuth_deg,
                "toolface_deg": self.u_toolface_deg,
            },
            "error_uncertainty": {"zenith_deg": self.u_zenith_error_deg, "azimuth_deg": self.u_azimuth_error_deg},
        }

    @classmethod
    def from_json(cls, r: Reader) -> VerificationPoint:
        ref, comp, err = r.sub("reference"), r.sub("computed"), r.sub("error")
        u = r.sub("uncertainty") if "uncertainty" in r.d else None
        ue = r.sub("error_uncertainty") if "error_uncertainty" in r.d else None
        return cls(
            r.text("id"),
            ref.opt_number("zenith_deg"),
            ref.opt_number("azimuth_deg"),
            comp.opt_number("zenith_deg"),
            comp.opt_number("azimuth_deg"),
            comp.opt_number("toolface_deg"),
            err.opt_number("zenith_deg"),
            err.opt_number("azimuth_deg"),
            *(
                (u.opt_number("zenith_deg"), u.opt_number("azimuth_deg"), u.opt_number("toolface_deg"))
                if u is not None
                else (None, None, None)
            ),
            *((ue.opt_number("zenith_deg"), ue.opt_number("azimuth_deg")) if ue is not None else (None, None)),
        )


def max_abs(values: list[float | None]) -> float | None:
    """The largest |value| among the defined ones; None when none is defined."""
    defined = [abs(v) for v in values if v is not None]
    return max(defined) if defined else None


# ------------------------------------------------------------------ fit


@dataclass(frozen=True)
class FitPosition:
    """One calibration position's row of the fit table (residuals in units of g / field)."""

    id: str
    stage: str  # "accelerometer" | "magnetometer"
    residual: float | None  # |accelerometer| + |total field| residual
    accelerometer_residual: float | None
    azimuth_residual_deg: float | None  # None outside the azimuth band
    total_field_residual: float | None
    dip_residual_deg: float | None
    zenith_deg: float | None
    azimuth_deg: float | None  # None outside the azimuth band
    toolface_deg: float | None  # None where vertical
    limb_deg: float | None
    suspect: bool  # named by a quality gate
    used: bool  # kept in the final fit
    noise_counts: tuple[float | None, ...]  # sample standard deviation per channel
    temp_c: float | None

    def to_json(self) -> JSON:
        return {
            "id": self.id,
            "stage": self.stage,
            "residual": self.residual,
            "accelerometer_residual": self.accelerometer_residual,
            "azimuth_residual_deg": self.azimuth_residual_deg,
            "total_field_residual": self.total_field_residual,
            "dip_residual_deg": self.dip_residual_deg,
            "zenith_deg": self.zenith_deg,
            "azimuth_deg": self.azimuth_deg,
            "toolface_deg": self.toolface_deg,
            "limb_deg": self.limb_deg,
            "suspect": self.suspect,
            "used": self.used,
            "noise_counts": list(self.noise_counts),
            "temp_c": self.temp_c,
        }

    @classmethod
    def from_json(cls, r: Reader) -> FitPosition:
        noise = tuple(_opt_json(x) for x in r.numbers("noise_counts", optional=True))
        return cls(
            r.text("id"),
            r.text("stage"),
            r.opt_number("residual"),
            r.opt_number("accelerometer_residual"),
            r.opt_number("azimuth_residual_deg"),
            r.opt_number("total_field_residual"),
            r.opt_number("dip_residual_deg"),
            r.opt_number("zenith_deg"),
            r.opt_number("azimuth_deg"),
            r.opt_number("toolface_deg"),
            r.opt_number("limb_deg"),
            r.flag("suspect"),
            r.flag("used"),
            noise,
            r.opt_number("temp_c"),
        )


@dataclass(frozen=True)
class AccelFit:
    """Stage-1 residual RMS over the used positions, overall and per plane 0, 1, 2."""

    rms: float
    by_plane: tuple[float, float, float]
    units: str = "g"

    def to_json(self) -> JSON:
        return {"rms": self.rms, "by_plane": {str(k): v for k, v in enumerate(self.by_plane)}, "units": self.units}

    @classmethod
    def from_json(cls, r: Reader) -> AccelFit:
        bp = r.sub("by_plane")
        return cls(r.number("rms"), (bp.number("0"), bp.number("1"), bp.number("2")), r.text("units"))


@dataclass(frozen=True)
class MagFit:
    """Magnetometer residual RMS: azimuth against the limb, total field, dip."""

    rms_azimuth_deg: float
    rms_total_field: float
    rms_dip_deg: float

    def to_json(self) -> JSON:
        return {
            "rms_azimuth_deg": self.rms_azimuth_deg,
            "rms_total_field": self.rms_total_field,
            "rms_dip_deg": self.rms_dip_deg,
        }

    @classmethod
    def from_json(cls, r: Reader) -> MagFit:
        return cls(r.number("rms_azimuth_deg"), r.number("rms_total_field"), r.number("rms_dip_deg"))


@dataclass(frozen=True)
class Fit:
    """The fit report: summary per triad, a row per calibration position, those left out."""

    accelerometer: AccelFit
    magnetometer: MagFit
    positions: tuple[FitPosition, ...]
    excluded: tuple[str, ...] = ()

    @property
    def suspects(self) -> list[str]:
        return [p.id for p in self.positions if p.suspect]

    def to_json(self) -> JSON:
        return {
            "accelerometer": self.accelerometer.to_json(),
            "magnetometer": self.magnetometer.to_json(),
            "positions": [p.to_json() for p in self.positions],
            "excluded": list(self.excluded),
        }

    @classmethod
    def from_json(cls, r: Reader) -> Fit:
        return cls(
            AccelFit.from_json(r.sub("accelerometer")),
            MagFit.from_json(r.sub("magnetometer")),
            tuple(FitPosition.from_json(p) for p in r.items("positions")),
            r.texts("excluded"),
        )


# ------------------------------------------------------------------ method


@dataclass(frozen=True)
class TriadMethod:
    """The nonlinearity model chosen for one triad (the paper's baseline adds q and its limit)."""

    form: str
    degree: int
    ridge: float
    terms: tuple[str, ...]
    q: float | None = None  # gradient baseline: weight of eq. 3–4
    nonlinearity_iterations: int | None = None  # gradient baseline: chosen iteration limit
    temperature: str = "none"  # the temperature terms (model.TEMPERATURE_FORMS)
    #: the ridge on the own-sign |v| term where it is not `ridge` (solver/select.py)
    slope_jump_ridge: float | None = None

    def to_json(self) -> JSON:
        d: JSON = {"form": self.form, "degree": self.degree, "ridge": self.ridge, "terms": list(self.terms)}
        d["temperature"] = self.temperature
        if self.slope_jump_ridge is not None:
            d["slope_jump_ridge"] = self.slope_jump_ridge
        if self.q is not None:
            d["q"] = self.q
        if self.nonlinearity_iterations is not None:
            d["nonlinearity_iterations"] = self.nonlinearity_iterations
        return d

    @classmethod
    def from_json(cls, r: Reader) -> TriadMethod:
        q = r.number("q") if "q" in r.d else None
        it = r.integer("nonlinearity_iterations") if "nonlinearity_iterations" in r.d else None
        temp = r.text("temperature") if "temperature" in r.d else "none"  # files from before the terms
        jump = r.number("slope_jump_ridge") if "slope_jump_ridge" in r.d else None  # files from before it
        return cls(r.text("form"), r.integer("degree"), r.number("ridge"), r.texts("terms"), q, it, temp, jump)


@dataclass(frozen=True)
class TemperatureTrial:
    """A triad's chosen model without or with a temperature term: the fit's residual sum of
    squares and, for a term, the F-test's p-value against the model without (None there)."""

    model: str
    rss: float
    p_value: float | None

    def to_json(self) -> JSON:
        return {"model": self.model, "rss": self.rss, "p_value": self.p_value}

    @classmethod
    def from_json(cls, r: Reader) -> TemperatureTrial:
        return cls(r.text("model"), r.number("rss"), r.number("p_value") if r.raw("p_value") is not None else None)


@dataclass(frozen=True)
class CandidateScore:
    """A model candidate and its cross-validated (held-out) residual RMS."""

    model: str
    cv_rms: float

    def to_json(self) -> JSON:
        return {"model": self.model, "cv_rms": self.cv_rms}

    @classmethod
    def from_json(cls, r: Reader) -> CandidateScore:
        return cls(r.text("model"), r.number("cv_rms"))


@dataclass(frozen=True)
class CoupledScores:
    """Held-out RMS without and with the coupled refinement (None where it was not scored)."""

    two_step_cv_rms: float | None
    joint_cv_rms: float | None

    def to_json(self) -> JSON:
        return {"two_step_cv_rms": self.two_step_cv_rms, "joint_cv_rms": self.joint_cv_rms}

    @classmethod
    def from_json(cls, r: Reader) -> CoupledScores:
        return cls(r.opt_number("two_step_cv_rms"), r.opt_number("joint_cv_rms"))


@dataclass(frozen=True)
class GradientTrial:
    """One (q, iteration limit) run of the paper's procedure and its azimuth misfit Fα."""

    q: float
    nonlinearity_iterations: int
    f_alpha_deg2: float

    def to_json(self) -> JSON:
        return {"q": self.q, "nonlinearity_iterations": self.nonlinearity_iterations, "F_alpha_deg2": self.f_alpha_deg2}

    @classmethod
    def from_json(cls, r: Reader) -> GradientTrial:
        return cls(r.number("q"), r.integer("nonlinearity_iterations"), r.number("F_alpha_deg2"))


@dataclass(frozen=True)
class Selection:
    """How the model was chosen: our cross-validation scores, or the baseline's trials."""

    criterion: str
    accelerometer: tuple[CandidateScore, ...] = ()
    magnetometer: tuple[CandidateScore, ...] = ()
    coupled: CoupledScores | None = None
    trials: tuple[GradientTrial, ...] = ()
    #: per triad, the chosen model without and with temperature terms, where they were tried
    temperature: tuple[tuple[str, TemperatureTrial], ...] = ()

    def to_json(self) -> JSON:
        d: JSON = {"criterion": self.criterion}
        if self.accelerometer or self.magnetometer or self.coupled is not None:
            d["accelerometer"] = [c.to_json() for c in self.accelerometer]
            d["magnetometer"] = [c.to_json() for c in self.magnetometer]
        if self.coupled is not None:
            d["coupled"] = self.coupled.to_json()
        if self.temperature:
            d["temperature"] = [{"triad": triad, **t.to_json()} for triad, t in self.temperature]
        if self.trials:
            d["trials"] = [t.to_json() for t in self.trials]
        return d

    @classmethod
    def from_json(cls, r: Reader) -> Selection:
        def scores(key: str) -> tuple[CandidateScore, ...]:
            return tuple(CandidateScore.from_json(x) for x in r.items(key)) if key in r.d else ()

        coupled = CoupledScores.from_json(r.sub("coupled")) if "coupled" in r.d else None
        trials = tuple(GradientTrial.from_json(x) for x in r.items("trials")) if "trials" in r.d else ()
        temp = (
            tuple((x.text("triad"), TemperatureTrial.from_json(x)) for x in r.items("temperature"))
            if "temperature" in r.d
            else ()
        )
        return cls(r.text("criterion"), scores("accelerometer"), scores("magnetometer"), coupled, trials, temp)


@dataclass(frozen=True)
class StandErrors:
    """The stand's errors the accelerometer fit found (nuisance terms, not applied to the probe)."""

    plane_level_deg: tuple[float, float, float]  # gravity's constant tilt out of planes 0, 1, 2
    toolface_marks_90_error_deg: float  # (180° mark − 90° mark) − 90°

    def to_json(self) -> JSON:
        return {
            "plane_level_deg": list(self.plane_level_deg),
            "toolface_marks_90_error_deg": self.toolface_marks_90_error_deg,
        }

    @classmethod
    def from_json(cls, r: Reader) -> StandErrors:
        a, b, c = r.numbers("plane_level_deg", 3)
        return cls((a, b, c), r.number("toolface_marks_90_error_deg"))


@dataclass(frozen=True)
class FieldDrift:
    """The field's drift over the session the magnetometer fit found (the day's, not the probe's)."""

    azimuth_offset_deg_per_h: float
    dip_deg_per_h: float
    total_field_per_h: float

    def to_json(self) -> JSON:
        return {
            "azimuth_offset_deg_per_h": self.azimuth_offset_deg_per_h,
            "dip_deg_per_h": self.dip_deg_per_h,
            "total_field_per_h": self.total_field_per_h,
        }

    @classmethod
    def from_json(cls, r: Reader) -> FieldDrift:
        return cls(r.number("azimuth_offset_deg_per_h"), r.number("dip_deg_per_h"), r.number("total_field_per_h"))


@dataclass(frozen=True)
class ProbeModelTolerance:
    """Which probe-model profile set the verification tolerances (app/core/probe_model.py),
    and the spread of the temperature coefficients it stated (the solver's prior on them)."""

    model: str
    source: str
    verification_zenith_deg: float
    verification_azimuth_deg: float
    #: per triad: (bias ppm of the unit field per °C, scale ppm per °C), 1σ; None: not stated
    temperature: tuple[tuple[str, float, float], ...] | None = None

    def to_json(self) -> JSON:
        d: JSON = {
            "model": self.model,
            "source": self.source,
            "verification": {"zenith_deg": self.verification_zenith_deg, "azimuth_deg": self.verification_azimuth_deg},
        }
        if self.temperature is not None:
            d["temperature"] = {t: {"bias_ppm_per_c": b, "scale_ppm_per_c": s} for t, b, s in self.temperature}
        return d

    @classmethod
    def from_json(cls, r: Reader) -> ProbeModelTolerance:
        v = r.sub("verification")
        temp = None
        if "temperature" in r.d:  # absent in files from before the prior, and where none was stated
            t = r.sub("temperature")
            temp = tuple(
                (k, t.sub(k).number("bias_ppm_per_c"), t.sub(k).number("scale_ppm_per_c")) for k in sorted(t.d)
            )
        return cls(r.text("model"), r.text("source"), v.number("zenith_deg"), v.number("azimuth_deg"), temp)


@dataclass(frozen=True)
class Method:
    """Which solver and which models produced the coefficients, and why those models."""

    name: str  # "hybrid" | "paper-gradient"
    solver: str
    accelerometer: TriadMethod
    magnetometer: TriadMethod
    coupled_refinement: bool
    selection: Selection
    azimuth_band_deg: tuple[float, float]
    stand_errors: StandErrors | None = None  # written only where fitted
    field_drift: FieldDrift | None = None
    probe_model: ProbeModelTolerance | None = None

    def to_json(self) -> JSON:
        out: JSON = {
            "name": self.name,
            "solver": self.solver,
            "accelerometer": self.accelerometer.to_json(),
            "magnetometer": self.magnetometer.to_json(),
            "coupled_refinement": self.coupled_refinement,
            "selection": self.selection.to_json(),
            "azimuth_band_deg": list(self.azimuth_band_deg),
        }
        for key, v in (
            ("stand_errors_fitted", self.stand_errors),
            ("field_drift_fitted", self.field_drift),
            ("probe_model_profile", self.probe_model),
        ):
            if v is not None:
                out[key] = v.to_json()
        return out

    @classmethod
    def from_json(cls, r: Reader) -> Method:
        lo, hi = r.numbers("azimuth_band_deg", 2)
        return cls(
            r.text("name"),
            r.text("solver"),
            TriadMethod.from_json(r.sub("accelerometer")),
            TriadMethod.from_json(r.sub("magnetometer")),
            r.flag("coupled_refinement"),
            Selection.from_json(r.sub("selection")),
            (lo, hi),
            StandErrors.from_json(r.sub("stand_errors_fitted")) if "stand_errors_fitted" in r.d else None,
            FieldDrift.from_json(r.sub("field_drift_fitted")) if "field_drift_fitted" in r.d else None,
            ProbeModelTolerance.from_json(r.sub("probe_model_profile")) if "probe_model_profile" in r.d else None,
        )


# ------------------------------------------------------------------ temperature and noise


@dataclass(frozen=True)
class Temperature:
    """Board temperature over the session, °C."""

    min_c: float
    max_c: float
    range_c: float

    def to_json(self) -> JSON:
        return {"min_c": self.min_c, "max_c": self.max_c, "range_c": self.range_c}

    @classmethod
    def from_json(cls, r: Reader) -> Temperature | None:
        """None for the empty object of a session without temperature readings."""
        if not r.d:
            return None
        return cls(r.number("min_c"), r.number("max_c"), r.number("range_c"))


@dataclass(frozen=True)
class Noise:
    """Median over positions of each channel's sample standard deviation, counts."""

    accelerometer_counts: tuple[float, float, float]
    magnetometer_counts: tuple[float, float, float]

    def to_json(self) -> JSON:
        return {
            "accelerometer_counts": _opt_triple(self.accelerometer_counts),
            "magnetometer_counts": _opt_triple(self.magnetometer_counts),
        }

    @classmethod
    def from_json(cls, r: Reader) -> Noise:
        nan3 = (math.nan, math.nan, math.nan)
        a = nan3 if r.raw("accelerometer_counts") is None else r.numbers("accelerometer_counts", 3, optional=True)
        m = nan3 if r.raw("magnetometer_counts") is None else r.numbers("magnetometer_counts", 3, optional=True)
        return cls((a[0], a[1], a[2]), (m[0], m[1], m[2]))
