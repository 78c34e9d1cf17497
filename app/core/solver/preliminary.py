"""A preliminary calibration from stage 1 alone: what the bench checks stage 2 against.

Issue 7 point 1. Once the 24 stage-1 positions are in, the accelerometers follow from
their plane conditions (eq. 3–4) and the magnetometers from the same 24 attitudes — the
limb at one precise setting, the over-the-top points at the opposite azimuth, zeniths over
the whole sphere: enough for offsets, scales and misalignment. A limb set 5° wrong at a
stage-2 position is then seen at the bench, before the capture. Fixed small models (no
cross-validation) keep it to a fraction of a second; slipped stage-1 positions are named
and left out as in the full solve.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

import numpy as np

from .. import angles as ang
from ..calibration import Calibration
from ..model import Layout, TriadModel, apply_batch
from ..results import Method, Selection
from ..session import Session
from . import accel, gates, mag, select
from .data import prepare
from .hybrid import ROBUST_MAG, _prelim_accel
from .report import Solution, finish

PRELIM_ACCEL = select.Candidate(Layout("own-sign", 3), 0.01)
PRELIM_MAG = select.Candidate(Layout())
NAME = "preliminary"


def solve_preliminary(
    session: Session, cancel: Callable[[], bool] | None = None, file: str = "<session>"
) -> Calibration:
    """Calibrate from the stage-1 positions of a session (any stage-2 ones are ignored).

    Raises SessionError where a plane has fewer than 6 positions, SolveError where the
    positions do not span the axes.
    """
    d = prepare(session, file, min_stage2=0)
    d = d.subset(d.is_a)
    d = replace(d, time_h=None, ver_time_h=None, ver_ids=[], ver_raw=np.zeros((0, 6)), ver_ref=np.zeros((0, 2)))
    tol = gates.tolerances()
    dip0 = d.dip_deg if d.dip_deg is not None else 72.0
    cd = float(np.cos(np.radians(dip0)))
    d_all = d
    d, failures, x_init = _prelim_accel(d, tol, cancel)
    xa, _, _ = select.fit_accel(d, PRELIM_ACCEL, x_init, cancel)
    tri_a, stand = accel.split(xa, PRELIM_ACCEL.layout)
    g = apply_batch(tri_a, d.ra, PRELIM_ACCEL.layout)[0]
    band = mag.band_mask(g)
    xm, _, _ = select.fit_mag(d, g, PRELIM_MAG, mag.initial(d, g, dip0), band, cd, cancel, robust_scale=ROBUST_MAG)
    sm = mag.of_vector(PRELIM_MAG.layout, xm)
    method = Method(
        name=NAME,
        solver="stage 1 only: the plane conditions, then the limb azimuths of the same 24 attitudes",
        accelerometer=PRELIM_ACCEL.method(),
        magnetometer=PRELIM_MAG.method(),
        coupled_refinement=False,
        selection=Selection(criterion="fixed models (a bench check, not a certificate)"),
        azimuth_band_deg=ang.AZIMUTH_BAND_DEG,
        stand_errors=accel.stand_errors(stand),
    )
    sol = Solution(
        accel=TriadModel(PRELIM_ACCEL.layout, tri_a[0]),
        mag=TriadModel(PRELIM_MAG.layout, xm[sm.triad.all]),
        dalpha_deg=float(xm[sm.dalpha]),
        dip_deg=float(xm[sm.dip]),
        method=method,
        used=frozenset(d.ids),
        failures=tuple(failures),
        cos_dip0=cd,
        stand=None if stand is None else stand[0],
    )
    return finish(d_all, sol, dict(session.probe), tol)
