"""Turn a fitted model into a Calibration: fit table, gates, uncertainty, verification."""

from __future__ import annotations

import logging

import numpy as np

from .. import angles as ang
from ..calibration import Calibration
from ..model import TriadModel
from . import gates, uncertainty
from .data import PLANE_AXES, SolveData

log = logging.getLogger(__name__)


def _r(x: float | None, n: int = 6) -> float | None:
    return None if x is None or not np.isfinite(x) else round(float(x), n)


def finish(d: SolveData, used: set[str], probe: dict, am: TriadModel, mm: TriadModel, dalpha: float, dip: float,
           method: dict, cov_full: np.ndarray | None, na: int, failures: list, tol: dict, cos_dip0: float
           ) -> Calibration:
    g = am.apply(d.ra)
    b = mm.apply(d.rm)
    inc, az, tf = ang.angles(g, b)
    lo, hi = ang.AZIMUTH_BAND_DEG
    rows = []
    plane_res: dict[int, list[float]] = {0: [], 1: [], 2: []}
    az_res, tot_res, dip_res = [], [], []
    suspects = {p for f in failures for p in getattr(f, "positions", [])}
    for i, pid in enumerate(d.ids):
        gi, bi = g[i], b[i]
        if d.stage[i] == "A":
            (ia, ib), ic = PLANE_AXES[int(d.plane[i])]
            rn = float(np.hypot(gi[ia], gi[ib]) - 1.0)
            rp = float(gi[ic])
            res_a = float(np.hypot(rn, rp))
            if pid in used:
                plane_res[int(d.plane[i])] += [rn, rp]
        else:
            res_a = float(np.linalg.norm(gi) - 1.0)
        in_band = lo < inc[i] < hi
        r_az = float(ang.wrap180(az[i] - d.ref_az[i] - dalpha)) if in_band else None
        r_tot = float(np.linalg.norm(bi) - 1.0)
        r_dip = float(ang.dip(gi, bi) - dip)
        if pid in used:
            if r_az is not None:
                az_res.append(r_az)
            tot_res.append(r_tot)
            dip_res.append(r_dip)
        rows.append({
            "id": pid, "stage": "accelerometer" if d.stage[i] == "A" else "magnetometer",
            "residual": _r(abs(res_a) + abs(r_tot)), "accelerometer_residual": _r(res_a),
            "azimuth_residual_deg": _r(r_az, 4), "total_field_residual": _r(r_tot),
            "dip_residual_deg": _r(r_dip, 4),
            "zenith_deg": _r(inc[i], 4), "azimuth_deg": _r(az[i], 4) if in_band else None,
            "toolface_deg": _r(tf[i], 4), "limb_deg": _r(d.ref_az[i], 4),
            "suspect": pid in suspects, "used": pid in used,
            "noise_counts": [_r(x, 3) for x in d.noise[i]], "temp_c": _r(d.temp[i], 2),
        })
    rms = lambda v: float(np.sqrt(np.mean(np.square(v)))) if len(v) else float("nan")  # noqa: E731
    by_plane = {str(k): rms(v) for k, v in plane_res.items()}
    all_plane = [x for v in plane_res.values() for x in v]
    fit = {
        "accelerometer": {"rms": rms(all_plane), "by_plane": by_plane, "units": "g"},
        "magnetometer": {"rms_azimuth_deg": rms(az_res), "rms_total_field": rms(tot_res), "rms_dip_deg": rms(dip_res)},
        "positions": rows,
        "excluded": sorted(set(d.ids) - used),
    }
    failures = list(failures)
    for k, v in by_plane.items():
        if v > tol["plane_rms_limit_g"]:
            failures.append(gates.GateFailure(
                "plane residual", f"stage-1 plane {k} residual RMS {v:.2e} g exceeds {tol['plane_rms_limit_g']:.1e} g",
                [p for p in d.ids if p.startswith(f"A{k}-")]))
    mag_rms = float(np.sqrt(np.mean(np.square(np.radians(az_res) * cos_dip0)))) if az_res else float("inf")
    if not mag_rms <= tol["mag_rms_limit"]:
        failures.append(gates.GateFailure("magnetometer residual",
                                          f"azimuth residual RMS {rms(az_res):.3f}° is beyond the limit", []))

    unc: dict = {}
    if cov_full is not None:
        nm = len(mm.params)
        idx = np.r_[0:na, na:na + nm]
        try:
            unc = uncertainty.propagate(am.params, am.layout, mm.params, mm.layout,
                                        cov_full[np.ix_(idx, idx)], dip)
            unc["azimuth_offset_deg"] = float(np.sqrt(max(cov_full[na + nm, na + nm], 0.0)))
            unc["dip_deg"] = float(np.sqrt(max(cov_full[na + nm + 1, na + nm + 1], 0.0)))
        except (np.linalg.LinAlgError, ValueError) as e:
            log.warning("no uncertainty: the covariance cannot be propagated (%s)", e)
            unc = {}

    ver = []
    if len(d.ver_ids):
        vi, va, vt = ang.angles(am.apply(d.ver_raw[:, :3]), mm.apply(d.ver_raw[:, 3:]))
        for k, pid in enumerate(d.ver_ids):
            rz, ra = d.ver_ref[k]
            ez = float(vi[k] - rz) if np.isfinite(rz) else None
            in_band = lo < vi[k] < hi
            ea = float(ang.wrap180(va[k] - ra - dalpha)) if in_band and np.isfinite(ra) else None
            ver.append({"id": pid,
                        "reference": {"zenith_deg": _r(rz, 4), "azimuth_deg": _r(ra, 4)},
                        "computed": {"zenith_deg": _r(vi[k], 4), "azimuth_deg": _r(va[k], 4),
                                     "toolface_deg": _r(vt[k], 4)},
                        "error": {"zenith_deg": _r(ez, 4), "azimuth_deg": _r(ea, 4)}})
    warnings = []
    t = d.temp[np.isfinite(d.temp)]
    temp = {}
    if t.size:
        temp = {"min_c": float(t.min()), "max_c": float(t.max()), "range_c": float(t.max() - t.min())}
        if temp["range_c"] > tol["temperature_range_warn_c"]:
            warnings.append(f"board temperature changed by {temp['range_c']:.1f} °C during the session "
                            f"(limit {tol['temperature_range_warn_c']:.1f} °C): coefficients may carry a drift")
    for v in ver:
        ez, ea = v["error"]["zenith_deg"], v["error"]["azimuth_deg"]
        if ez is not None and abs(ez) > tol["verification_zenith_deg"]:
            warnings.append(f"verification {v['id']}: zenith error {ez:+.3f}° beyond ±{tol['verification_zenith_deg']}°")
        if ea is not None and abs(ea) > tol["verification_azimuth_deg"]:
            warnings.append(f"verification {v['id']}: azimuth error {ea:+.3f}° beyond ±{tol['verification_azimuth_deg']}°")
    noise = {"accelerometer_counts": [float(x) for x in np.nanmedian(d.noise[:, :3], 0)],
             "magnetometer_counts": [float(x) for x in np.nanmedian(d.noise[:, 3:], 0)]}
    return Calibration(probe=probe, accel=am, mag=mm, azimuth_offset_deg=dalpha, dip_deg=dip, method=method,
                       fit=fit, uncertainty=unc, verification=ver, gate_failures=failures, warnings=warnings,
                       temperature=temp, noise=noise)
