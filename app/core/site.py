"""The site's geomagnetic field from the World Magnetic Model, and the check of what was entered.

pygeomag ships the WMM coefficients, so no download is needed; without the package the
model is simply absent (None) and nothing is checked against it. The solver refuses a
site dip whose sign contradicts the model (−85° typed for 85° would turn every azimuth by
≈180° through Δα) and warns when the entered dip or total field is far from the model.
"""

from __future__ import annotations

import datetime as _dt
import logging
from dataclasses import dataclass
from typing import Any

from .errors import SessionError
from .results import Notice

log = logging.getLogger(__name__)

#: entered dip further than this from the model's: a warning (local anomalies are a few tenths)
DIP_WARN_DEG = 3.0
#: below this model dip (near the magnetic equator) the sign says nothing
DIP_SIGN_MIN_DEG = 10.0
#: entered total field further than this fraction from the model's: a warning
FIELD_WARN_FRACTION = 0.05


@dataclass(frozen=True)
class SiteField:
    total_field_nt: float
    dip_deg: float
    declination_deg: float
    model: str
    #: the years the model's coefficients are made for (WMM: five); beyond them it extrapolates
    span: tuple[float, float] | None = None
    release: str = ""  # the model's own name, e.g. WMM-2025

    def covers(self, date: _dt.date) -> bool:
        """True where `date` lies within the model's span (or the span is not known)."""
        return self.span is None or self.span[0] <= decimal_year(date) <= self.span[1]


def decimal_year(d: _dt.date) -> float:
    start = _dt.date(d.year, 1, 1)
    days = (_dt.date(d.year + 1, 1, 1) - start).days
    return d.year + (d - start).days / days


def site_field(latitude_deg: float, longitude_deg: float, date: _dt.date, altitude_km: float = 0.0) -> SiteField | None:
    """Total field, dip and declination at the site, or None if no model is available."""
    try:
        from pygeomag import GeoMag
    except ImportError:
        log.warning("pygeomag is not installed: no field look-up")
        return None
    if not (-90.0 <= latitude_deg <= 90.0 and -180.0 <= longitude_deg <= 360.0):
        raise ValueError(
            f"latitude must be within ±90° and longitude between -180° and 360°, got {latitude_deg}, {longitude_deg}"
        )
    try:
        model = GeoMag()
        r = model.calculate(
            glat=latitude_deg,
            glon=longitude_deg,
            alt=altitude_km,
            time=decimal_year(date),
            allow_date_outside_lifespan=True,
        )
    except Exception:  # noqa: BLE001 - the package's own zone warnings and errors: no value, not a crash
        log.exception("geomagnetic model failed at %s, %s", latitude_deg, longitude_deg)
        return None
    lo, hi = (float(y) for y in model.life_span)
    return SiteField(
        total_field_nt=float(r.f),
        dip_deg=float(r.i),
        declination_deg=float(r.d),
        model="WMM",
        span=(lo, hi),
        release=str(model.model),
    )


def session_date(started_utc: str) -> _dt.date:
    """The session's date from its started_utc (today when it is absent or unreadable)."""
    try:
        return _dt.date.fromisoformat(str(started_utc)[:10])
    except ValueError:
        return _dt.datetime.now(_dt.UTC).date()


def check_site(site: dict[str, Any], started_utc: str, file: str, simulated: bool = False) -> list[Notice]:
    """Compare the entered dip and total field with the model; warnings, or SessionError.

    A dip of the wrong sign (the model's |dip| ≥ DIP_SIGN_MIN_DEG) is refused naming
    site.dip_deg, the entered and the model's value. Types and ranges are the session
    schema's (app.core.session); this is the physics on top. A simulated session's field is
    drawn at random, not taken from the model at its coordinates: only the sign is checked.
    """
    lat, lon = site.get("latitude_deg"), site.get("longitude_deg")
    dip, tot = site.get("dip_deg"), site.get("total_field_nt")
    if lat is None or lon is None or (dip is None and tot is None):
        return []
    date = session_date(started_utc)
    model = site_field(float(lat), float(lon), date)
    if model is None:
        return []
    where = {"model": model.model, "lat": float(lat), "lon": float(lon), "date": date.isoformat()}
    warnings = []
    if dip is not None:
        dip = float(dip)
        if abs(model.dip_deg) >= DIP_SIGN_MIN_DEG and dip * model.dip_deg < 0:
            raise SessionError.coded(file, "site.dip_deg", "site_dip_sign", dip=dip, model_dip=model.dip_deg, **where)
        if abs(dip - model.dip_deg) > DIP_WARN_DEG and not simulated:
            warnings.append(
                Notice.of("site_dip", dip=dip, diff=abs(dip - model.dip_deg), model_dip=model.dip_deg, **where)
            )
    if tot is not None and not simulated:
        tot = float(tot)
        if abs(tot - model.total_field_nt) > FIELD_WARN_FRACTION * model.total_field_nt:
            warnings.append(
                Notice.of(
                    "site_field",
                    total=tot,
                    percent=100 * abs(tot / model.total_field_nt - 1),
                    model_total=model.total_field_nt,
                    **where,
                )
            )
    return warnings
