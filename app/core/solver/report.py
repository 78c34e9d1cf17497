"""Turn a fitted model into a Calibration: fit table, gates, uncertainty, verification."""

from __future__ import annotations

import logging
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from .. import angles as ang
from ..budget import Budget
from ..calibration import Calibration
from ..model import TriadModel
from ..plan import calibration_plan
from ..probe_model import ProbeModelProfile, load_profile
from ..results import (
    AccelFit,
    Fit,
    FitPosition,
    GateFailure,
    MagFit,
    Method,
    Noise,
    Notice,
    ProbeModelTolerance,
    Temperature,
    VerificationPoint,
)
from . import mag, uncertainty
from .data import PLANE_AXES, SolveData, azimuth_reference
from .params import JointSlices

log = logging.getLogger(__name__)


def _r(x: float | None, n: int = 6) -> float | None:
    return None if x is None or not np.isfinite(x) else round(float(x), n)


def _rms(v: list[float]) -> float:
    """Root mean square; NaN for no values (a plane or band with no used position)."""
    return float(np.sqrt(np.mean(np.square(v)))) if len(v) else float("nan")


@dataclass(frozen=True)
class Solution:
    """What a solver found, before the fit report: the models, Δα, δ and how it got there."""

    accel: TriadModel
    mag: TriadModel
    dalpha_deg: float
    dip_deg: float
    method: Method
    used: frozenset[str]  # positions kept in the final fit
    failures: tuple[GateFailure, ...] = ()  # gates that already failed (misplaced positions)
    cos_dip0: float = 1.0  # cos δ₀ that weighted the azimuth residuals
    budget: Budget | None = None  # the uncertainty budget (None: the paper's baseline)
    stand: np.ndarray | None = None  # the stand's fitted terms (params.N_STAND), if fitted
    drift: np.ndarray | None = None  # the field's fitted drift (params.N_DRIFT), if fitted

    @property
    def slices(self) -> JointSlices:
        return JointSlices.of(
            self.accel.layout, self.mag.layout, fits_stand=self.stand is not None, fits_drift=self.drift is not None
        )

    def dalpha_at(self, time_h: np.ndarray | None, k: int) -> float:
        """Δα at the time of position k (the drift, where fitted, about the session's mean time)."""
        if self.drift is None or time_h is None:
            return self.dalpha_deg
        return self.dalpha_deg + float(self.drift[0]) * float(time_h[k])


def noise_summary(noise: np.ndarray) -> Noise:
    """Median per-channel noise over the positions with two samples or more (counts); NaN,
    written as null ("not estimable"), where no position has them."""

    def med(x: np.ndarray) -> tuple[float, float, float]:
        ok = np.isfinite(x).all(axis=1)
        m = np.median(x[ok], 0) if ok.any() else np.full(3, np.nan)
        return float(m[0]), float(m[1]), float(m[2])

    return Noise(med(noise[:, :3]), med(noise[:, 3:]))


def finish(
    d: SolveData,
    sol: Solution,
    probe: dict[str, Any],
    tol: dict[str, Any],
    probe_profile: ProbeModelProfile | None = None,
) -> Calibration:
    """The Calibration of a solution: fit table, remaining gates, uncertainty, verification.

    probe_profile: the probe model's tolerances (None: the shipped profile of probe["model"])."""
    am, mm, dalpha, dip, used = sol.accel, sol.mag, sol.dalpha_deg, sol.dip_deg, sol.used
    cos_dip0, budget = sol.cos_dip0, sol.budget
    failures = list(sol.failures)  # the gates below add theirs
    g = am.apply(d.ra, d.temp)
    b = mm.apply(d.rm, d.temp)
    inc, az, tf = ang.angles(g, b)
    lo, hi = ang.AZIMUTH_BAND_DEG
    rows = []
    plane_res: dict[int, list[float]] = {0: [], 1: [], 2: []}
    az_res, tot_res, dip_res = [], [], []
    suspects = {p for f in failures for p in f.positions}
    # the limb's azimuth as the fit took it: +180° past the vertical (data.beyond_vertical),
    # turned by the sweep axis's tilt (mag.sweep_shift_deg)
    limb, sign = azimuth_reference(d, g)
    sweep = mag.sweep_shift_deg(g, sign, d.sweep_tilt)[0] if sign is not None else np.zeros(len(d.ids))
    for i, pid in enumerate(d.ids):
        gi, bi = g[i], b[i]
        if d.stage[i] == "A":
            (ia, ib), ic = PLANE_AXES[int(d.plane[i])]
            rn = float(np.hypot(gi[ia], gi[ib]) - 1.0)
            rp = float(gi[ic])
            if sol.stand is not None:  # the condition the fit used (accel.residuals_from_vectors)
                p_ = int(d.plane[i])
                rp = rp - float(sol.stand[p_]) + (float(sol.stand[3]) * float(gi[ia]) if p_ > 0 else 0.0)
            res_a = float(np.hypot(rn, rp))
            if pid in used:
                plane_res[int(d.plane[i])] += [rn, rp]
        else:
            res_a = float(np.linalg.norm(gi) - 1.0)
        in_band = lo < inc[i] < hi
        r_az = float(ang.wrap180(az[i] - limb[i] - sol.dalpha_at(d.time_h, i) - sweep[i])) if in_band else None
        h_i = float(d.time_h[i]) if d.time_h is not None and sol.drift is not None else 0.0
        dr = sol.drift if sol.drift is not None else np.zeros(3)
        r_tot = float(np.linalg.norm(bi) - 1.0 - float(dr[2]) * h_i)
        r_dip = float(ang.dip(gi, bi) - dip - float(dr[1]) * h_i)
        if pid in used:
            if r_az is not None:
                az_res.append(r_az)
            tot_res.append(r_tot)
            dip_res.append(r_dip)
        rows.append(
            FitPosition(
                id=pid,
                stage="accelerometer" if d.stage[i] == "A" else "magnetometer",
                residual=_r(abs(res_a) + abs(r_tot)),
                accelerometer_residual=_r(res_a),
                azimuth_residual_deg=_r(r_az, 4),
                total_field_residual=_r(r_tot),
                dip_residual_deg=_r(r_dip, 4),
                zenith_deg=_r(inc[i], 4),
                azimuth_deg=_r(az[i], 4) if in_band else None,
                toolface_deg=_r(tf[i], 4),
                limb_deg=_r(d.ref_az[i], 4),
                suspect=pid in suspects,
                used=pid in used,
                noise_counts=tuple(_r(x, 3) for x in d.noise[i]),
                temp_c=_r(d.temp[i], 2),
            )
        )
    by_plane = (_rms(plane_res[0]), _rms(plane_res[1]), _rms(plane_res[2]))
    all_plane = [x for v in plane_res.values() for x in v]
    fit = Fit(
        accelerometer=AccelFit(_rms(all_plane), by_plane, "g"),
        magnetometer=MagFit(_rms(az_res), _rms(tot_res), _rms(dip_res)),
        positions=tuple(rows),
        excluded=tuple(sorted(set(d.ids) - used)),
    )
    for k, plane_rms in enumerate(by_plane):
        if plane_rms > tol["plane_rms_limit_g"]:
            failures.append(
                GateFailure.coded(
                    "plane residual",
                    "plane_residual",
                    tuple(p for p in d.ids if p.startswith(f"A{k}-")),
                    plane=k,
                    rms=plane_rms,
                    limit=tol["plane_rms_limit_g"],
                )
            )
    mag_rms = float(np.sqrt(np.mean(np.square(np.radians(az_res) * cos_dip0)))) if az_res else float("inf")
    if not mag_rms <= tol["mag_rms_limit"]:
        failures.append(GateFailure.coded("magnetometer residual", "magnetometer_residual", rms_deg=_rms(az_res)))

    ver = []
    if len(d.ver_ids):
        vt_c = d.ver_temp
        vi, va, vt = ang.angles(am.apply(d.ver_raw[:, :3], vt_c), mm.apply(d.ver_raw[:, 3:], vt_c))
        if budget is not None:
            u_meas, u_err = uncertainty.verification_uncertainty(budget, am, mm, d.ver_raw, vt_c)
        else:
            u_meas, u_err = np.full((len(d.ver_ids), 3), np.nan), np.full((len(d.ver_ids), 2), np.nan)
        for k, pid in enumerate(d.ver_ids):
            rz, ra = d.ver_ref[k]
            ez = float(vi[k] - rz) if np.isfinite(rz) else None
            in_band = lo < vi[k] < hi
            ea = (
                float(ang.wrap180(va[k] - ra - sol.dalpha_at(d.ver_time_h, k))) if in_band and np.isfinite(ra) else None
            )
            ver.append(
                VerificationPoint(
                    id=pid,
                    reference_zenith_deg=_r(rz, 4),
                    reference_azimuth_deg=_r(ra, 4),
                    zenith_deg=_r(vi[k], 4),
                    azimuth_deg=_r(va[k], 4),
                    toolface_deg=_r(vt[k], 4),
                    zenith_error_deg=_r(ez, 4),
                    azimuth_error_deg=_r(ea, 4),
                    u_zenith_deg=_r(u_meas[k, 0], 4),
                    u_azimuth_deg=_r(u_meas[k, 1], 4),
                    u_toolface_deg=_r(u_meas[k, 2], 4),
                    u_zenith_error_deg=_r(u_err[k, 0], 4) if ez is not None else None,
                    u_azimuth_error_deg=_r(u_err[k, 1], 4) if ea is not None else None,
                )
            )
    notices: list[Notice] = []
    t = d.temp[np.isfinite(d.temp)]
    temp: Temperature | None = None
    if t.size:
        temp = Temperature(float(t.min()), float(t.max()), float(t.max() - t.min()))
        if temp.range_c > tol["temperature_range_warn_c"]:
            # a triad with temperature terms has the drift in its model (the certificate shows
            # db/dT and ds/dT): the warning names only a triad without them
            bare = [name for name, m in (("accelerometer", am), ("magnetometer", mm)) if not m.layout.n_temp]
            code = "temperature_range" if len(bare) == 2 else f"temperature_range_{bare[0]}" if bare else ""
            if code:
                notices.append(Notice.of(code, range_c=temp.range_c, limit_c=tol["temperature_range_warn_c"]))
    # verification beyond the probe model's tolerance fails the calibration (no certificate)
    # until the operator redoes that position; the tolerance is the model's, not ours
    prof = probe_profile or load_profile(probe.get("model") if isinstance(probe, dict) else None)
    method = replace(
        sol.method,
        probe_model=ProbeModelTolerance(
            prof.model,
            prof.source,
            prof.verification_zenith_deg,
            prof.verification_azimuth_deg,
            None
            if prof.temperature is None
            else tuple((k, v.bias_ppm_per_c, v.scale_ppm_per_c) for k, v in prof.temperature.items()),
        ),
    )
    for v in ver:
        ez, ea = v.zenith_error_deg, v.azimuth_error_deg
        bad_z = ez is not None and abs(ez) > prof.verification_zenith_deg
        bad_a = ea is not None and abs(ea) > prof.verification_azimuth_deg
        if bad_z or bad_a:
            code = (
                "verification_both" if bad_z and bad_a else "verification_zenith" if bad_z else "verification_azimuth"
            )
            failures.append(
                GateFailure.coded(
                    "verification",
                    code,
                    (v.id,),
                    id=v.id,
                    zenith_error=ez,
                    zenith_limit=prof.verification_zenith_deg,
                    azimuth_error=ea,
                    azimuth_limit=prof.verification_azimuth_deg,
                    model=prof.model,
                    source=prof.source,
                )
            )
    # a session short of the plan (a crash, a killed capture) is solved from what it holds: said
    planned = [q.id for q in calibration_plan()]
    missing = [q for q in planned if q not in set(d.ids)]
    if missing:
        notices.append(
            Notice.of("positions_missing", have=len(planned) - len(missing), total=len(planned), missing=missing)
        )
    noise = noise_summary(d.noise)
    if not np.isfinite(noise.accelerometer_counts).any():
        notices.append(Notice.of("single_sample_noise"))
    return Calibration(
        probe=probe,
        accel=am,
        mag=mm,
        azimuth_offset_deg=dalpha,
        dip_deg=dip,
        method=method,
        fit=fit,
        uncertainty=budget,
        verification=tuple(ver),
        gate_failures=tuple(failures),
        notices=tuple(notices),
        temperature=temp,
        noise=noise,
        tolerances=dict(tol),
    )
