"""The site's geomagnetic field for a date, from the World Magnetic Model if it is installed.

pygeomag ships the WMM coefficients, so no download is needed. The values only prefill the
session form; the operator can always type the lab's own, and without the package the
form simply starts empty.
"""

from __future__ import annotations

import datetime as _dt
import logging
from dataclasses import dataclass

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class SiteField:
    total_field_nt: float
    dip_deg: float
    declination_deg: float
    model: str


def decimal_year(d: _dt.date) -> float:
    start = _dt.date(d.year, 1, 1)
    days = (_dt.date(d.year + 1, 1, 1) - start).days
    return d.year + (d - start).days / days


def site_field(latitude_deg: float, longitude_deg: float, date: _dt.date,
               altitude_km: float = 0.0) -> SiteField | None:
    """Total field, dip and declination at the site, or None if no model is available."""
    try:
        from pygeomag import GeoMag
    except ImportError:
        log.warning("pygeomag is not installed: no field look-up")
        return None
    if not (-90.0 <= latitude_deg <= 90.0 and -180.0 <= longitude_deg <= 360.0):
        raise ValueError(f"latitude must be within ±90° and longitude between -180° and 360°, "
                         f"got {latitude_deg}, {longitude_deg}")
    try:
        r = GeoMag().calculate(glat=latitude_deg, glon=longitude_deg, alt=altitude_km,
                               time=decimal_year(date), allow_date_outside_lifespan=True)
    except Exception:  # noqa: BLE001 - the package's own zone warnings and errors: no value, not a crash
        log.exception("geomagnetic model failed at %s, %s", latitude_deg, longitude_deg)
        return None
    return SiteField(total_field_nt=float(r.f), dip_deg=float(r.i), declination_deg=float(r.d), model="WMM")
