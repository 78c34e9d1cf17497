"""The solver's view of a session: mean frames per position and what is known of each."""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from .. import angles as ang
from ..errors import SessionError
from ..plan import STAGE_ACCEL, STAGE_MAG, STAGE_VERIFY, calibration_plan
from ..session import ADC_LIMIT, SENSOR_COLUMNS, Position, Session

if TYPE_CHECKING:
    from .tprior import Prior

#: stage-1 plane p: (in-plane axes, axis perpendicular to g)
PLANE_AXES = {0: ((0, 1), 2), 1: ((0, 2), 1), 2: ((1, 2), 0)}


@dataclass
class SolveData:
    """Arrays over the calibration positions (stage 1 then stage 2, session order)."""

    ids: list[str]
    stage: np.ndarray  # 'A' / 'M'
    plane: np.ndarray  # 0, 1, 2 for stage 1, -1 otherwise
    ra: np.ndarray  # (N, 3) mean accelerometer counts
    rm: np.ndarray  # (N, 3) mean magnetometer counts
    ref_az: np.ndarray  # (N,) limb reading, degrees
    nominal: np.ndarray  # (N, 3) nominal zenith, azimuth, toolface
    noise: np.ndarray  # (N, 6) sample standard deviation per channel (counts)
    n_samples: np.ndarray  # (N,)
    temp: np.ndarray  # (N,) mean board temperature (nan if absent)
    dip_deg: float | None  # site dip when the session gives one
    ver_ids: list[str]
    ver_raw: np.ndarray  # (V, 6) verification mean frames
    ver_ref: np.ndarray  # (V, 2) reference zenith (quadrant), limb azimuth
    time_h: np.ndarray | None = None  # (N,) mid-capture time, hours from the calibration's mean
    ver_time_h: np.ndarray | None = None  # (V,) the same for the verification positions
    #: (N_STAND,) weights of the stand terms' prior rows (accel.stand_prior_rows); None: no prior
    stand_weight: np.ndarray | None = None
    #: (N,) how the tilt of the zenith sweep axis turns a position's azimuth (mag.sweep_shift_deg):
    #: +1 swept with the tool toward the limb's azimuth, −1 over the top, 0 not on the sweep (plane 0)
    sweep_sign: np.ndarray | None = None
    #: that tilt (rad) as the accelerometer fit found it (planes 1–2's levelling), for the
    #: magnetometer fits that take gravity as given
    sweep_tilt: float = 0.0
    #: the temperature terms' reference T₀ (°C): the mean over the calibration positions; None
    #: where no position has a temperature
    temp_ref: float | None = None
    ver_temp: np.ndarray | None = None  # (V,) mean board temperature of the verification positions
    #: each triad's temperature-coefficient prior (tprior.Prior); None: no prior
    temp_prior_a: Prior | None = None
    temp_prior_m: Prior | None = None

    def subset(self, keep: np.ndarray) -> SolveData:
        k = np.asarray(keep)
        return SolveData(
            ids=[i for i, m in zip(self.ids, k, strict=True) if m],
            stage=self.stage[k],
            plane=self.plane[k],
            ra=self.ra[k],
            rm=self.rm[k],
            ref_az=self.ref_az[k],
            nominal=self.nominal[k],
            noise=self.noise[k],
            n_samples=self.n_samples[k],
            temp=self.temp[k],
            dip_deg=self.dip_deg,
            ver_ids=self.ver_ids,
            ver_raw=self.ver_raw,
            ver_ref=self.ver_ref,
            time_h=None if self.time_h is None else self.time_h[k],
            ver_time_h=self.ver_time_h,
            stand_weight=self.stand_weight,
            sweep_sign=None if self.sweep_sign is None else self.sweep_sign[k],
            sweep_tilt=self.sweep_tilt,
            temp_ref=self.temp_ref,
            ver_temp=self.ver_temp,
            temp_prior_a=self.temp_prior_a,
            temp_prior_m=self.temp_prior_m,
        )

    @property
    def is_a(self) -> np.ndarray:
        a: NDArray[np.bool_] = self.stage == "A"
        return a

    @functools.cached_property
    def plane_rows(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(stage-1 rows, their two in-plane axes, their perpendicular axis, stage-2 rows): the
        index arrays of the plane conditions, made once (every residual evaluation uses them)."""
        a = np.flatnonzero(self.is_a)
        ia = np.array([PLANE_AXES[int(p)][0][0] for p in self.plane[a]], int)
        ib = np.array([PLANE_AXES[int(p)][0][1] for p in self.plane[a]], int)
        ic = np.array([PLANE_AXES[int(p)][1] for p in self.plane[a]], int)
        return a, ia, ib, ic, np.flatnonzero(~self.is_a)

    @property
    def n(self) -> int:
        return len(self.ids)

    @property
    def dtemp(self) -> np.ndarray:
        """(N,) T − T₀ of each position, 0 where it has no temperature (the temperature terms')."""
        return _offsets(self.temp, self.temp_ref)

    @property
    def ver_dtemp(self) -> np.ndarray:
        """(V,) the same for the verification positions."""
        t = self.ver_temp if self.ver_temp is not None else np.full(len(self.ver_ids), np.nan)
        return _offsets(t, self.temp_ref)


def _offsets(t: np.ndarray, ref: float | None) -> NDArray[np.float64]:
    if ref is None:
        return np.zeros(len(t))
    out: NDArray[np.float64] = np.where(np.isfinite(t), t - ref, 0.0)
    return out


def prepare(session: Session, file: str = "<session>", min_stage2: int = 12) -> SolveData:
    """Check that a session can be calibrated and reduce it to the solver's arrays.

    min_stage2: the magnetometer positions needed (0 for the preliminary calibration).

    Raises SessionError for data that are unusable as given (a missing stage-1 plane,
    saturated channels) and SolveError where the session is simply too thin.
    """
    cols = session.columns
    idx = [cols.index(c) for c in SENSOR_COLUMNS]
    ti = cols.index("temp_c") if "temp_c" in cols else None
    rows = []
    for i, p in enumerate(session.positions):
        s = p.samples[:, idx]
        sat = np.abs(s) >= ADC_LIMIT
        if sat.any():
            j, c = np.argwhere(sat)[0]
            raise SessionError.coded(
                file,
                f"positions[{i}].samples[{j}]",
                "saturated",
                channel=SENSOR_COLUMNS[c],
                id=p.id,
                value=float(s[j, c]),
                limit=ADC_LIMIT,
            )
        rows.append((i, p, s))
    cal = [(i, p, s) for i, p, s in rows if p.stage in (STAGE_ACCEL, STAGE_MAG)]
    ver = [(i, p, s) for i, p, s in rows if p.stage == STAGE_VERIFY]
    # what an unfinished session (a crash, a killed process) lacks of the plan, for the messages
    planned = [q.id for q in calibration_plan()]
    held = {p.id for _, p, _ in cal}
    unfinished = {
        "have_all": sum(1 for q in planned if q in held),
        "total": len(planned),
        "missing_all": [q for q in planned if q not in held],
    }
    for plane in range(3):
        # a stage-1 position always has its step (the session schema and the plan set it)
        have = sorted(p.step for _, p, _ in cal if p.stage == STAGE_ACCEL and p.plane == plane and p.step is not None)
        if len(have) < 6:
            missing = [f"A{plane}-{j}" for j in range(8) if j not in have]
            raise SessionError.coded(
                file, "positions", "plane_incomplete", plane=plane, have=len(have), missing=list(missing), **unfinished
            )
    n_mag = sum(1 for _, p, _ in cal if p.stage == STAGE_MAG)
    if n_mag < min_stage2:
        raise SessionError.coded(file, "positions", "stage2_incomplete", have=n_mag, **unfinished)

    def temp_of(p: Position) -> float:
        if ti is None:
            return float("nan")
        t = p.samples[:, ti]
        t = t[np.isfinite(t)]
        return float(t.mean()) if t.size else float("nan")

    site_dip = session.site.get("dip_deg") if isinstance(session.site, dict) else None
    tcol = cols.index("t_s") if "t_s" in cols else None

    def time_of(p: Position) -> float:
        if tcol is None:
            return float("nan")
        t = p.samples[:, tcol]
        t = t[np.isfinite(t)]
        return float(t.mean()) if t.size else float("nan")

    temps = np.array([temp_of(p) for _, p, _ in cal])
    t_cal = np.array([time_of(p) for _, p, _ in cal]) / 3600.0
    t_ver = np.array([time_of(p) for _, p, _ in ver]) / 3600.0
    # the field's drift is fitted only where every position has a time (hours from their mean)
    times_known = bool(np.all(np.isfinite(t_cal))) and np.ptp(t_cal) > 0
    t0 = float(np.mean(t_cal)) if times_known else 0.0
    return SolveData(
        ids=[p.id for _, p, _ in cal],
        stage=np.array(["A" if p.stage == STAGE_ACCEL else "M" for _, p, _ in cal]),
        plane=np.array([p.plane if p.stage == STAGE_ACCEL else -1 for _, p, _ in cal]),
        ra=np.array([s[:, :3].mean(0) for _, _, s in cal]),
        rm=np.array([s[:, 3:].mean(0) for _, _, s in cal]),
        ref_az=np.array([_limb(p) for _, p, _ in cal]),
        nominal=np.array(
            [[p.nominal["zenith_deg"], p.nominal["azimuth_deg"], p.nominal["toolface_deg"]] for _, p, _ in cal]
        ),
        noise=np.array([s.std(0, ddof=1) if len(s) > 1 else np.full(6, np.nan) for _, _, s in cal]),
        n_samples=np.array([len(s) for _, _, s in cal]),
        temp=temps,
        dip_deg=float(site_dip) if site_dip is not None else None,
        ver_ids=[p.id for _, p, _ in ver],
        ver_raw=np.array([s.mean(0) for _, _, s in ver]).reshape(-1, 6),
        ver_ref=np.array(
            [
                [
                    np.nan if p.reference.get("zenith_deg") is None else p.reference["zenith_deg"],
                    p.reference.get("azimuth_deg", np.nan),
                ]
                for _, p, _ in ver
            ],
            float,
        ).reshape(-1, 2),
        time_h=t_cal - t0 if times_known else None,
        ver_time_h=np.nan_to_num(t_ver - t0) if times_known else None,
        sweep_sign=np.array([_sweep_sign(p) for _, p, _ in cal], float),
        temp_ref=round(float(np.mean(temps[np.isfinite(temps)])), 2) if np.isfinite(temps).any() else None,
        ver_temp=np.array([temp_of(p) for _, p, _ in ver]),
    )


def _limb(p: Position) -> float:
    """The limb reading of a position; the plan's nominal azimuth where none was entered."""
    az = p.reference.get("azimuth_deg")
    return float(az if az is not None else p.nominal["azimuth_deg"])


def _sweep_sign(p: Position) -> float:
    """SolveData.sweep_sign of a position: plane 0 lies on the quadrant, not on the sweep;
    planes 1–2 past ψ = 180° point the tool away from the limb's azimuth (conventions.md)."""
    if p.stage == STAGE_ACCEL:
        if p.plane == 0:
            return 0.0
        return -1.0 if 45.0 * (p.step or 0) > 180.0 else 1.0
    return 1.0


def beyond_vertical(d: SolveData, g: np.ndarray) -> np.ndarray:
    """(…, N) True at a plane-1 or plane-2 position that lies past the vertical from the side
    its plan puts it on, for gravity g (…, N, 3): the operator set ψ a little below 0° or
    past 180°. Its tool then points away from the limb's azimuth (+180°, and over the top
    for the sweep's tilt: conventions.md). On the rough stand's operator (σ 3°, up to 7.5°)
    such a point reaches the azimuth band (I > 6.5°, method.md note 5) with its azimuth 180°
    off. The mark fixes the toolface, so the side is told by gravity across the tool against
    the plan's toolface: sin I on the plan's side, −sin I past the vertical."""
    t = np.radians(d.nominal[:, 2])
    across = -g[..., 0] * np.sin(t) - g[..., 1] * np.cos(t)
    out: np.ndarray = (d.stage == "A") & (d.plane > 0) & (across < 0.0)
    return out


def azimuth_reference(d: SolveData, g: np.ndarray) -> tuple[np.ndarray, np.ndarray | None]:
    """(limb azimuths (…, N), sweep signs (…, N) or None) of the positions as gravity g
    (…, N, 3) finds them: a position past the vertical (beyond_vertical) turned by 180°."""
    far = beyond_vertical(d, g)
    ref: np.ndarray = d.ref_az + 180.0 * far
    sign = None if d.sweep_sign is None else np.where(far, -d.sweep_sign, d.sweep_sign)
    return ref, sign


def nominal_vectors(d: SolveData, dip_deg: float) -> tuple[np.ndarray, np.ndarray]:
    """Gravity and field the plan says each position should show (Δα taken as 0)."""
    return ang.vectors_from_angles(d.nominal[:, 0], d.ref_az, d.nominal[:, 2], dip_deg)
