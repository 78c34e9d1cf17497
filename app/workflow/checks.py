"""The position check at the bench, as good as what is known at each stage (issue 7 point 1).

- Before any calibration: only what the raw accelerometers can tell — zenith and toolface
  (raw offsets and scale errors of a few percent move them by a few degrees) — never the
  raw azimuth, which a magnetometer offset of 15 % of the field moves by 30°.
- With the preliminary calibration (stage 1 solved) or the full one: tight tolerances on
  what the stand sets precisely — plane 0's zenith (levelled with the quadrant), the
  toolface marks of planes 1–2, the azimuth limb everywhere — so that a limb set 5° wrong
  is caught before the capture. What the operator sets only roughly (the sweep dial, the
  stage-2 zeniths and toolfaces) keeps the raw check's wide tolerances.
- In stage 1, as soon as a few positions of the plane are in: the rough fit of that plane
  (app.core.plane_fit), with or without a calibration. A plane-0 zenith or a plane-1/2
  toolface mark set wrong puts the reading out of the plane by about the slip.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..core import angles as ang
from ..core.plan import STAGE_ACCEL, PlannedPosition
from ..core.plane_fit import AGREE_DEG, PlaneFit
from ..core.session import COLUMNS
from ..probe.stability import PositionCheck, position_check

#: tight tolerances with a calibration (degrees at 30° or more from vertical; wider nearer it)
TIGHT_ZENITH_DEG = 1.0
TIGHT_TOOLFACE_DEG = 2.0
TIGHT_AZIMUTH_DEG = 2.0
#: what the operator sets only roughly: the raw check's tolerances
ROUGH_ZENITH_DEG = 10.0
ROUGH_TOOLFACE_DEG = 15.0
#: azimuth and toolface are not judged this close to vertical
VERTICAL_DEG = 5.0
#: a stage-1 reading further out of its plane's rough fit is a slip (degrees)
PLANE_TOL_DEG = AGREE_DEG
#: the board temperature's column in a capture window
TEMP_COLUMN = COLUMNS.index("temp_c")


def raw_check(raw: np.ndarray, p: PlannedPosition) -> PositionCheck:
    """Zenith and toolface from the raw accelerometers; the raw azimuth is not judged."""
    c = position_check(raw, p, zenith_tol_deg=ROUGH_ZENITH_DEG, toolface_tol_deg=ROUGH_TOOLFACE_DEG)
    problems = tuple(x for x in c.problems if not x.startswith("azimuth"))
    errors = {**c.errors, "azimuth": None}
    message = "; ".join(problems) if problems else c.message
    return PositionCheck(not problems, c.measured, c.expected, errors, problems, message)


def _widened(tol: float, zenith_deg: float) -> float:
    """A tolerance on azimuth or toolface, 1/sin I wider below 30° from vertical."""
    s = max(abs(np.sin(np.radians(zenith_deg))), 1e-3)
    return min(90.0, max(tol, tol * 0.5 / s))


def window_temperature(rows: np.ndarray) -> float | None:
    """The mean board temperature (°C) of a window (n, 8) in session column order; None where
    no frame of it carries one."""
    if not len(rows):
        return None
    t = np.asarray(rows, float)[:, TEMP_COLUMN]
    t = t[np.isfinite(t)]
    return float(t.mean()) if t.size else None


def calibrated_check(raw: np.ndarray, p: PlannedPosition, cal: Any, temp_c: float | None = None) -> PositionCheck:
    """The check against a (preliminary or full) calibration: tight where the stand is precise.

    temp_c: the board temperature of the reading (°C), for a calibration's temperature terms;
    None: unknown, taken at the calibration's reference temperature."""
    inc, az, tf = (float(v[0]) for v in cal.angles(np.asarray(raw, float).reshape(1, 6), temp_c))
    z_exp, t_exp = float(p.zenith_deg), float(p.toolface_deg)
    # the limb reads magnetic azimuth − Δα: compare like with like
    a_exp = float(p.azimuth_deg) + float(getattr(cal, "azimuth_offset_deg", 0.0) or 0.0)
    precise_zenith = p.stage == STAGE_ACCEL and p.plane == 0
    precise_toolface = p.stage == STAGE_ACCEL and p.plane in (1, 2)
    errors: dict[str, float | None] = {"zenith": inc - z_exp, "azimuth": None, "toolface": None}
    problems: list[str] = []
    ztol = TIGHT_ZENITH_DEG if precise_zenith else ROUGH_ZENITH_DEG
    if abs(inc - z_exp) > ztol:
        problems.append(f"zenith {inc - z_exp:+.1f}° off (reads {inc:.1f}°, expected {z_exp:g}°)")
    inclined = VERTICAL_DEG < z_exp < 180 - VERTICAL_DEG and VERTICAL_DEG < inc < 180 - VERTICAL_DEG
    if inclined and np.isfinite(tf):
        err = float(ang.wrap180(tf - t_exp))
        errors["toolface"] = err
        tol = _widened(TIGHT_TOOLFACE_DEG if precise_toolface else ROUGH_TOOLFACE_DEG, min(inc, z_exp))
        if abs(err) > tol:
            problems.append(f"toolface {err:+.1f}° off (reads {tf % 360:.1f}°, expected {t_exp % 360:g}°)")
    if inclined and np.isfinite(az):
        err = float(ang.wrap180(az - a_exp))
        errors["azimuth"] = err
        if abs(err) > _widened(TIGHT_AZIMUTH_DEG, min(inc, z_exp)):
            problems.append(
                f"azimuth {err:+.1f}° off the limb setting (reads {az % 360:.1f}°, expected {a_exp % 360:.1f}° with Δα)"
            )
    measured = (inc, az if np.isfinite(az) else None, tf if np.isfinite(tf) else None)
    message = f"{p.id}: " + ("; ".join(problems) if problems else f"position OK (zenith {inc:.2f}°)")
    return PositionCheck(not problems, measured, (z_exp, a_exp, t_exp), errors, tuple(problems), message)


def plane_check(raw: np.ndarray, p: PlannedPosition, c: PositionCheck, plane: PlaneFit) -> PositionCheck:
    """`c` with the rough fit of p's stage-1 plane judged too: out of it by more than
    PLANE_TOL_DEG is a slip (a zenith in plane 0, a toolface mark in planes 1–2)."""
    off = float(plane.off_plane_deg(np.asarray(raw, float)[:3])[0])
    errors = {**c.errors, "out_of_plane": off}
    if abs(off) <= PLANE_TOL_DEG:
        return PositionCheck(c.ok, c.measured, c.expected, errors, c.problems, c.message)
    what = "zenith" if p.plane == 0 else "toolface mark"
    problems = (*c.problems, f"out of plane {p.plane} by {off:+.1f}° (the {what})")
    return PositionCheck(False, c.measured, c.expected, errors, problems, f"{p.id}: " + "; ".join(problems))


def bench_check(
    raw: np.ndarray, p: PlannedPosition, cal: Any | None, plane: PlaneFit | None = None, temp_c: float | None = None
) -> PositionCheck:
    """The check the wizard runs: against the best calibration known (at the reading's board
    temperature temp_c, where given), else on raw data; in stage 1 also against the rough
    fit of the position's plane once there is one."""
    c = raw_check(raw, p) if cal is None else calibrated_check(raw, p, cal, temp_c)
    if plane is not None and p.stage == STAGE_ACCEL:
        c = plane_check(raw, p, c, plane)
    return c


__all__ = ["PLANE_TOL_DEG", "bench_check", "calibrated_check", "plane_check", "raw_check", "window_temperature"]
