"""What the certificate states, read once and strictly from a typed `Calibration`.

app.core types the solver's sections (fit, method, verification, gate failures, the
budget's covariance); the parts it keeps as JSON objects — probe, session and site, the
budget's summary, components and stand profile — are read here into small dataclasses
with core's `Reader`. A field the certificate must state (ISO/IEC 17025 §7.8.2, §7.8.4:
the item's serial, who calibrated and when, U with its coverage factor, the session's
hash) that is missing or malformed raises `CertificateDataError` naming the file and the
JSON path: a certificate is never printed with a placeholder where data was lost.
Fields the standard lets be absent (customer, board, firmware, the site's coordinates)
are Optional here and printed as a translated "not given".
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from app.core import messages, temperature_u
from app.core.calibration import Calibration
from app.core.errors import SessionError
from app.core.lab import LabSettings
from app.core.results import ProbeModelTolerance, Reader
from app.core.temperature_u import TemperatureStatement

ISO_UTC = re.compile(r"^\d{4}-\d{2}-\d{2}")


class CertificateDataError(SessionError):
    """The calibration lacks what its certificate must state: names the file and JSON path.

    A SessionError (exit status 2: bad input, one line naming the file and field)."""

    def __init__(self, file: str, path: str, problem: str, code: str = "", params: dict | None = None) -> None:
        super().__init__(file, path, messages.text("cert_needs", {"problem": problem}, "en"))
        self.inner = (code, dict(params or {}), problem)  # why, as the reader said it (a code where it has one)
        self.code = "cert_needs"

    def text(self, lang: str = "en") -> str:
        code, params, problem = self.inner
        why = messages.text(code, params, lang) if code else problem
        return self._where() + messages.text("cert_needs", {"problem": why}, lang)


@dataclass(frozen=True)
class Probe:
    model: str
    serial: str
    board: str | None  # "where the probe reports it"
    firmware: str | None


@dataclass(frozen=True)
class Site:
    name: str | None
    stand: str | None
    latitude_deg: float | None
    longitude_deg: float | None
    total_field_nt: float | None
    dip_deg: float | None
    field_source: str | None


@dataclass(frozen=True)
class SessionFacts:
    file: str
    operator: str
    customer: str | None
    started_utc: str
    positions: int
    site: Site


@dataclass(frozen=True)
class ZenithU:
    """Expanded U (k = 2) of the three angles at one set zenith; None where undefined."""

    zenith_deg: float
    zenith: float | None
    azimuth: float | None
    toolface: float | None


@dataclass(frozen=True)
class Component:
    """One row of the uncertainty budget (value and u are None for the fit's Type A row)."""

    key: str
    type: str
    value: float | None
    distribution: str
    standard_uncertainty: float | None
    unit: str
    entered: str
    share: tuple[float | None, float | None, float | None]  # zenith, azimuth, toolface


@dataclass(frozen=True)
class Traceability:
    name: str
    stand_certificate: str | None
    quadrant_certificate: str | None
    lab_copy: bool  # a lab's own profile over the shipped default


@dataclass(frozen=True)
class BudgetFacts:
    k: float
    by_zenith: tuple[ZenithU, ...]
    u_azimuth_offset_deg: float
    u_dip_deg: float
    components: tuple[Component, ...]
    trace: Traceability


@dataclass(frozen=True)
class Facts:
    """The certificate's input: the calibration, the lab, and what was read from both."""

    cal: Calibration
    file: str
    lab: LabSettings
    probe: Probe
    session: SessionFacts
    created_utc: str
    session_sha256: str
    budget: BudgetFacts | None  # None: no budget (the paper's baseline), stated as such
    tolerance: ProbeModelTolerance
    #: the board temperatures U holds for, and U away from T₀ (None: no budget)
    temperature_u: TemperatureStatement | None = None


def _opt_text(r: Reader, key: str) -> str | None:
    return None if r.d.get(key) is None else r.text(key)


def _opt_num(r: Reader, key: str) -> float | None:
    return None if r.d.get(key) is None else r.number(key)


def _required_text(r: Reader, key: str) -> str:
    v = r.text(key)
    if not v.strip():
        raise r.coded(key, "empty_text")
    return v


def _utc(r: Reader, key: str) -> str:
    v = r.text(key)
    if not ISO_UTC.match(v):
        raise r.coded(key, "expected_utc_time", got=repr(v))
    return v


def _probe(cal: Calibration, file: str) -> Probe:
    r = Reader(cal.probe, "probe", file)
    return Probe(
        _required_text(r, "model"), _required_text(r, "serial"), _opt_text(r, "board"), _opt_text(r, "firmware")
    )


def _session(cal: Calibration, file: str) -> SessionFacts:
    r = Reader(cal.session, "session", file)
    st = r.sub("site")
    site = Site(
        _opt_text(st, "name"),
        _opt_text(st, "stand"),
        _opt_num(st, "latitude_deg"),
        _opt_num(st, "longitude_deg"),
        _opt_num(st, "total_field_nt"),
        _opt_num(st, "dip_deg"),
        _opt_text(st, "field_source"),
    )
    return SessionFacts(
        _required_text(r, "file"),
        _required_text(r, "operator"),
        _opt_text(r, "customer"),
        _utc(r, "started_utc"),
        r.integer("positions"),
        site,
    )


def _component(r: Reader) -> Component:
    share = r.sub("contribution_deg")
    return Component(
        r.text("key"),
        r.text("type"),
        r.opt_number("value"),
        r.text("distribution"),
        r.opt_number("standard_uncertainty"),
        r.text("unit"),
        r.text("entered"),
        (share.opt_number("zenith"), share.opt_number("azimuth"), share.opt_number("toolface")),
    )


def _budget(cal: Calibration, file: str) -> BudgetFacts | None:
    b = cal.uncertainty
    if b is None:
        return None
    present = {"components": b.components, "stand_profile": b.profile}
    r = Reader({**b.summary, **{k: v for k, v in present.items() if v}}, "uncertainty", file)
    rows = tuple(
        ZenithU(
            z.number("zenith_deg"),
            z.opt_number("U_zenith_deg"),
            z.opt_number("U_azimuth_deg"),
            z.opt_number("U_toolface_deg"),
        )
        for z in r.items("by_zenith")
    )
    if not rows:
        raise r.coded("by_zenith", "empty_by_zenith")
    comps = tuple(_component(c) for c in r.items("components"))
    if not comps:
        raise r.coded("components", "empty_components")
    p = r.sub("stand_profile")
    trace = Traceability(
        p.text("name"),
        _opt_text(p, "stand_certificate"),
        _opt_text(p, "quadrant_certificate"),
        len(p.texts("sources")) > 1,
    )
    return BudgetFacts(b.k, rows, r.number("azimuth_offset_deg"), r.number("dip_deg"), comps, trace)


def _check_verification_u(cal: Calibration, file: str) -> None:
    """With a budget, every defined verification error carries its U (k = 2): the results
    table states both (§7.8.4.1 a). The codec reads an absent U as undefined; here it is lost."""
    if cal.uncertainty is None:
        return
    for i, v in enumerate(cal.verification):
        for q, err, u in (
            ("zenith_deg", v.zenith_error_deg, v.u_zenith_error_deg),
            ("azimuth_deg", v.azimuth_error_deg, v.u_azimuth_error_deg),
        ):
            if err is not None and u is None:
                raise CertificateDataError(
                    file, f"verification[{i}].error_uncertainty.{q}", f"missing for the error of {v.id}"
                )


def _tolerance(cal: Calibration, probe: Probe) -> ProbeModelTolerance:
    """The verification tolerance behind the decision rule: the probe-model profile the
    calibration was judged by (method.probe_model_profile), else the model's profile today."""
    if cal.method.probe_model is not None:
        return cal.method.probe_model
    from app.core.probe_model import load_profile

    prof = load_profile(probe.model)
    return ProbeModelTolerance(prof.model, prof.source, prof.verification_zenith_deg, prof.verification_azimuth_deg)


def read_facts(cal: Calibration, lab: LabSettings, file: str = "<calibration>") -> Facts:
    """Everything the certificate prints beyond the typed sections; CertificateDataError
    names the first required field that is missing or malformed."""
    # Calibration.from_json reads these two as "" where absent: absent they are, for us
    top = Reader(
        {k: v for k, v in (("created_utc", cal.created_utc), ("session_sha256", cal.session_sha256)) if v}, "", file
    )
    try:
        probe = _probe(cal, file)
        _check_verification_u(cal, file)
        return Facts(
            cal,
            file,
            lab,
            probe,
            _session(cal, file),
            _utc(top, "created_utc"),
            top.text("session_sha256"),
            _budget(cal, file),
            _tolerance(cal, probe),
            temperature_u.statement(cal),
        )
    except CertificateDataError:
        raise
    except SessionError as e:
        raise CertificateDataError(e.file, e.path, e.problem, e.code, e.params) from None
