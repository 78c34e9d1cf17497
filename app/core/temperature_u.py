"""The expanded uncertainty U (k = 2) at board temperatures other than T₀, for the certificate.

The solver's summary of U (calibration.json, uncertainty.by_zenith) is taken at T₀, the
positions' mean temperature, where the temperature terms' own uncertainty adds nothing. A
frame at another temperature T carries the covariance of those coefficients (their Type A,
the posterior of the fit and the probe model's spread) through T − T₀ to the angles, so U
grows away from T₀. This evaluates the same budget, on the same attitude grid, at the probe's
counts for each attitude at T (Calibration.angle_uncertainty): no figure of its own. At T₀ it
gives the recorded summary back (tests/core/test_temperature_u.py).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .calibration import Calibration
from .model import N_LINEAR, TriadModel

#: temperatures shown beside the calibrated range, as offsets from T₀ (°C); a downhole probe
#: runs hotter than the bench more often than colder
OFFSETS_C = (-20.0, -10.0, 10.0, 20.0, 40.0)
#: points across the calibrated range at which its largest U is sought
RANGE_POINTS = 7


@dataclass(frozen=True)
class ZenithRow:
    """The largest U (k = 2) of each angle over azimuth and toolface at one zenith; None where undefined."""

    zenith_deg: float
    zenith: float | None
    azimuth: float | None
    toolface: float | None


@dataclass(frozen=True)
class AtTemperature:
    """U at one board temperature (None: a reading that reports none) by zenith."""

    temperature_c: float | None
    rows: tuple[ZenithRow, ...]
    in_range: bool  # within the calibration's own temperature range

    def largest(self) -> tuple[float | None, float | None, float | None]:
        """The largest U of zenith, azimuth and toolface over the zenith angles."""

        def top(vals: list[float | None]) -> float | None:
            got = [v for v in vals if v is not None]
            return max(got) if got else None

        return (
            top([r.zenith for r in self.rows]),
            top([r.azimuth for r in self.rows]),
            top([r.toolface for r in self.rows]),
        )


def _at(m: TriadModel, dt: float) -> np.ndarray:
    """The triad's parameters with its bias and scale moved to T₀ + dt (no temperature terms: as is)."""
    p = np.array(m.params, float)
    lay = m.layout
    if lay.n_temp:
        k0 = N_LINEAR + 3 * lay.n_terms
        p[0:3] = p[0:3] + p[k0 : k0 + 3] * dt
        if lay.n_temp > 1:
            p[3:6] = p[3:6] * (1.0 + p[k0 + 3 : k0 + 6] * dt)
    return p


def at_temperature(cal: Calibration, temp_c: float | None, in_range: bool = True) -> AtTemperature:
    """U by zenith (the solver's grid and zenith angles) for readings at board temperature
    `temp_c` (None: a reading without one). Needs a budget."""
    from . import angles as ang
    from .solver.uncertainty import BY_ZENITH_DEG, attitude_grid, invert

    t0 = cal.reference_temperature_c
    dt = 0.0 if temp_c is None or t0 is None else float(temp_c) - t0
    gv, bv = attitude_grid(cal.dip_deg)
    # the counts the probe gives for each attitude at that temperature
    raw = np.concatenate(
        [invert(_at(cal.accel, dt), cal.accel.layout, gv), invert(_at(cal.mag, dt), cal.mag.layout, bv)], 1
    )
    t = np.full(len(raw), np.nan if temp_c is None else float(temp_c))
    u = cal.angle_uncertainty(raw, t)
    inc = np.round(ang.inclination(gv), 6)

    def top(col: np.ndarray) -> float | None:
        col = col[np.isfinite(col)]
        return float(col.max()) if len(col) else None

    rows = tuple(ZenithRow(z, *(top(u[np.isclose(inc, z), k]) for k in range(3))) for z in BY_ZENITH_DEG)
    return AtTemperature(None if temp_c is None else float(temp_c), rows, in_range)


@dataclass(frozen=True)
class TemperatureStatement:
    """What the certificate says of U and the board temperature (None fields: not applicable)."""

    min_c: float | None  # the calibration's range (None: no temperature recorded)
    max_c: float | None
    reference_c: float | None  # T₀ where the calibration has temperature terms, else None
    range_rows: tuple[ZenithRow, ...] | None  # the largest U within the range, by zenith (terms only)
    table: tuple[AtTemperature, ...]  # by temperature, ascending, then the reading without one (terms only)


def statement(cal: Calibration) -> TemperatureStatement | None:
    """None without a budget. With temperature terms: U over the calibrated range (its largest
    at the range's ends and T₀, by zenith) and at temperatures beyond it; without: the range only."""
    if cal.uncertainty is None:
        return None
    t = cal.temperature
    lo, hi = (t.min_c, t.max_c) if t is not None else (None, None)
    t0 = cal.reference_temperature_c
    if t0 is None or lo is None or hi is None:
        return TemperatureStatement(lo, hi, None, None, ())
    temps = sorted({round(x, 6) for x in (lo, t0, hi, *(t0 + d for d in OFFSETS_C))})
    table = tuple(at_temperature(cal, x, lo - 1e-9 <= x <= hi + 1e-9) for x in temps)
    # the range's largest U: its ends, T₀ and points between (the variance is near quadratic
    # in T − T₀, so its largest lies at an end, but that is checked here, not assumed)
    inside = [a for a in table if a.in_range] + [
        at_temperature(cal, float(x)) for x in np.linspace(lo, hi, RANGE_POINTS)[1:-1]
    ]

    def worst(vals: list[float | None]) -> float | None:
        got = [v for v in vals if v is not None]
        return max(got) if got else None

    range_rows = tuple(
        ZenithRow(
            inside[0].rows[i].zenith_deg,
            worst([a.rows[i].zenith for a in inside]),
            worst([a.rows[i].azimuth for a in inside]),
            worst([a.rows[i].toolface for a in inside]),
        )
        for i in range(len(inside[0].rows))
    )
    return TemperatureStatement(lo, hi, t0, range_rows, table + (at_temperature(cal, None, False),))


__all__ = ["AtTemperature", "TemperatureStatement", "ZenithRow", "at_temperature", "statement", "OFFSETS_C"]
