"""As found / as left: the verification positions of a new session computed with the
coefficients the probe had before (its earlier calibration) beside the new ones.

Angles and errors are formed as in the solver's verification table (app.core.solver.report):
mean raw frame of each position, the calibration's own Δα on the azimuth, azimuth only
inside the band where it is defined.
"""

from __future__ import annotations

import numpy as np

from app.core import angles as ang
from app.core.calibration import Calibration
from app.core.session import Session


def _errors(cal: Calibration, session: Session) -> dict[str, dict]:
    ver = session.by_stage("verification")
    if not ver:
        return {}
    raw = np.array([p.mean(session.columns) for p in ver]).reshape(-1, 6)
    # at each position's board temperature, for a calibration with temperature terms
    inc, az, _ = cal.angles(raw, np.array([p.mean_temperature(session.columns) for p in ver]))
    lo, hi = ang.AZIMUTH_BAND_DEG
    out = {}
    for k, p in enumerate(ver):
        rz, ra = p.reference.get("zenith_deg"), p.reference.get("azimuth_deg")
        ez = None if rz is None else round(float(inc[k] - rz), 4)
        ea = (
            round(float(ang.wrap180(az[k] - ra - cal.azimuth_offset_deg)), 4)
            if ra is not None and lo < inc[k] < hi
            else None
        )
        out[p.id] = {"zenith_deg": ez, "azimuth_deg": ea}
    return out


def as_found(earlier: Calibration, new: Calibration, session: Session) -> list[dict]:
    """Per verification position: reference, error as found (earlier coefficients) and as left."""
    before, after = _errors(earlier, session), _errors(new, session)
    rows = []
    for p in session.by_stage("verification"):
        rows.append(
            {
                "id": p.id,
                "reference": {
                    "zenith_deg": p.reference.get("zenith_deg"),
                    "azimuth_deg": p.reference.get("azimuth_deg"),
                },
                "as_found": before[p.id],
                "as_left": after[p.id],
            }
        )
    return rows
