"""U at other board temperatures (app/core/temperature_u.py), the certificate's statement of
the temperatures its U holds for: the same budget as the solver's summary, evaluated away from
T₀; the growth is the temperature coefficients' covariance; without temperature terms the
calibration's range only, and no figures made up for outside it."""

from __future__ import annotations

import dataclasses
import functools

import numpy as np
import pytest

from app.core.calibration import Calibration
from app.core.simulate import simulate_session
from app.core.solver import solve
from app.core.temperature_u import OFFSETS_C, at_temperature, statement


@functools.lru_cache(maxsize=2)
def _solved(family: str) -> Calibration:
    # drifting probe 4 keeps temperature terms in both triads, so every angle's U grows with
    # the board's temperature (probe 3's accelerometer keeps none since the slope-jump prior,
    # solver/select.py ACCEL_SLOPE_JUMP_RIDGE: its zenith U is the same at every temperature)
    session, _ = simulate_session(4, verification=True, family=family)
    return solve(session)


@pytest.fixture(scope="module")
def drifting() -> Calibration:
    cal = _solved("drifting")
    assert cal.temperature_terms and cal.reference_temperature_c is not None
    return cal


def test_at_t0_it_gives_the_solvers_recorded_summary_back(drifting):
    """The same budget on the same grid: at T₀ the recorded uncertainty.by_zenith, to rounding."""
    assert drifting.uncertainty is not None
    at_t0 = at_temperature(drifting, drifting.reference_temperature_c)
    recorded = drifting.uncertainty.summary["by_zenith"]
    assert [r.zenith_deg for r in at_t0.rows] == [z["zenith_deg"] for z in recorded]
    for mine, theirs in zip(at_t0.rows, recorded, strict=True):
        for q in ("zenith", "azimuth", "toolface"):
            assert getattr(mine, q) == pytest.approx(theirs[f"U_{q}_deg"], rel=1e-9), (mine.zenith_deg, q)


def test_u_grows_away_from_t0_on_both_sides(drifting):
    t0 = drifting.reference_temperature_c
    largest = {d: at_temperature(drifting, t0 + d).largest() for d in (-20.0, -10.0, 0.0, 10.0, 20.0)}
    for k in range(3):
        assert largest[-20.0][k] > largest[-10.0][k] > largest[0.0][k]
        assert largest[20.0][k] > largest[10.0][k] > largest[0.0][k]


def test_the_growth_is_the_temperature_coefficients_covariance(drifting):
    """With the covariance of the temperature coefficients taken out, U 20 °C away from T₀ is
    U at T₀ again (to what the bias and scale moved by the drift change of the other terms)."""
    b = drifting.uncertainty
    assert b is not None
    temp = np.array([(".bias_per_c." in p or ".scale_per_c." in p) for p in b.parameters])
    assert temp.sum() >= 3
    cov = b.covariance.copy()
    cov[temp, :] = 0.0
    cov[:, temp] = 0.0
    without = dataclasses.replace(drifting, uncertainty=dataclasses.replace(b, covariance=cov))
    t0 = drifting.reference_temperature_c
    base = at_temperature(drifting, t0).largest()
    far = at_temperature(without, t0 + 20.0).largest()
    grown = at_temperature(drifting, t0 + 20.0).largest()
    for k in range(3):
        assert far[k] == pytest.approx(base[k], rel=0.02)
        assert grown[k] > 1.5 * base[k]  # the share it takes out is most of U there


def test_the_statement_covers_the_range_and_the_temperatures_beyond(drifting):
    st = statement(drifting)
    t = drifting.temperature
    assert st is not None and t is not None and st.reference_c == drifting.reference_temperature_c
    temps = [a.temperature_c for a in st.table]
    assert temps[-1] is None  # a reading that reports no temperature, last
    shown = [x for x in temps if x is not None]
    assert shown == sorted(shown) and t.min_c in shown and t.max_c in shown and st.reference_c in shown
    for d in OFFSETS_C:
        assert any(abs(x - (st.reference_c + d)) < 1e-6 for x in shown)
    assert [a.in_range for a in st.table if a.temperature_c is not None] == [t.min_c <= x <= t.max_c for x in shown]
    # the range's U is no smaller than at any temperature in it, zenith by zenith
    assert st.range_rows is not None
    for a in st.table:
        if not a.in_range:
            continue
        for r, mine in zip(a.rows, st.range_rows, strict=True):
            for q in ("zenith", "azimuth", "toolface"):
                assert getattr(mine, q) >= getattr(r, q) - 1e-12


def test_without_temperature_terms_only_the_range_is_stated():
    cal = _solved("standard")
    assert not cal.temperature_terms and cal.temperature is not None
    st = statement(cal)
    assert st is not None
    assert (st.min_c, st.max_c) == (cal.temperature.min_c, cal.temperature.max_c)
    assert st.reference_c is None and st.range_rows is None and st.table == ()


def test_no_budget_no_statement():
    cal = dataclasses.replace(_solved("standard"), uncertainty=None)
    assert statement(cal) is None
