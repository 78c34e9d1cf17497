"""The position plan of conventions.md: ids, nominal attitudes, stand settings, prompts.

Stage 1 (A<plane>-<step>): 24 positions in three perpendicular planes for the
accelerometers. Stage 2 (M-<k>): 24 positions at three zeniths × four limb azimuths × two
toolfaces for the magnetometers. Verification (V-<k>): attitudes used by neither.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

STAGE_ACCEL = "accelerometer"
STAGE_MAG = "magnetometer"
STAGE_VERIFY = "verification"

SWEEP_STEPS_DEG = tuple(45.0 * j for j in range(8))
MAG_ZENITHS_DEG = (8.0, 60.0, 120.0)
MAG_AZIMUTHS_DEG = (45.0, 135.0, 225.0, 315.0)
MAG_TOOLFACES_DEG = (0.0, 90.0)
DEFAULT_STAGE1_AZIMUTH_DEG = 45.0


@dataclass(frozen=True)
class PlannedPosition:
    """One position of the plan: what the operator sets and what the probe should see."""

    id: str
    stage: str
    plane: int | None
    step: int | None
    zenith_deg: float
    azimuth_deg: float
    toolface_deg: float
    #: what the stand's dials show: sweep angle ψ, toolface mark, azimuth limb
    dials: dict[str, Any] = field(default_factory=dict, compare=False)
    #: True where the limb reading is a precise reference (all positions here)
    azimuth_is_reference: bool = True

    @property
    def nominal(self) -> dict[str, Any]:
        return {"zenith_deg": self.zenith_deg, "azimuth_deg": self.azimuth_deg, "toolface_deg": self.toolface_deg}


def _wrap360(a: float) -> float:
    return a % 360.0


def stage1_position(plane: int, step: int, limb_deg: float = DEFAULT_STAGE1_AZIMUTH_DEG) -> PlannedPosition:
    """Nominal attitude of A<plane>-<step> (conventions.md, stage 1 table)."""
    psi = SWEEP_STEPS_DEG[step]
    if plane == 0:
        inc, az, tf = 90.0, limb_deg, psi
        dials = {"sweep_deg": psi, "toolface_mark_deg": None, "azimuth_limb_deg": limb_deg, "setup": "horizontal"}
    elif plane in (1, 2):
        mark = 90.0 if plane == 1 else 180.0
        if psi <= 180.0:
            inc, az, tf = psi, limb_deg, mark
        else:
            inc, az, tf = 360.0 - psi, limb_deg + 180.0, (mark + 180.0)
        dials = {"sweep_deg": psi, "toolface_mark_deg": mark, "azimuth_limb_deg": limb_deg, "setup": "zenith-plane"}
    else:
        raise ValueError(f"plane must be 0, 1 or 2, not {plane}")
    return PlannedPosition(
        id=f"A{plane}-{step}",
        stage=STAGE_ACCEL,
        plane=plane,
        step=step,
        zenith_deg=inc,
        azimuth_deg=_wrap360(az),
        toolface_deg=_wrap360(tf),
        dials=dials,
    )


def stage2_position(k: int) -> PlannedPosition:
    """Nominal attitude of M-<k>: zenith outermost, then azimuth, then toolface."""
    if not 0 <= k < 24:
        raise ValueError(f"magnetometer position index must be 0…23, not {k}")
    zi, rest = divmod(k, 8)
    ai, ti = divmod(rest, 2)
    inc, az, tf = MAG_ZENITHS_DEG[zi], MAG_AZIMUTHS_DEG[ai], MAG_TOOLFACES_DEG[ti]
    dials = {"sweep_deg": inc, "toolface_mark_deg": tf, "azimuth_limb_deg": az, "setup": "zenith-plane"}
    return PlannedPosition(
        id=f"M-{k}", stage=STAGE_MAG, plane=None, step=k, zenith_deg=inc, azimuth_deg=az, toolface_deg=tf, dials=dials
    )


#: Verification attitudes (zenith, limb azimuth, toolface): none is a calibration position.
VERIFICATION_ATTITUDES = (
    (20.0, 0.0, 45.0),
    (20.0, 180.0, 225.0),
    (35.0, 90.0, 135.0),
    (35.0, 270.0, 315.0),
    (50.0, 20.0, 270.0),
    (75.0, 160.0, 30.0),
    (90.0, 100.0, 200.0),
    (90.0, 290.0, 100.0),
    (105.0, 250.0, 160.0),
    (135.0, 340.0, 300.0),
    (150.0, 200.0, 60.0),
    (165.0, 70.0, 240.0),
)


def verification_position(k: int) -> PlannedPosition:
    inc, az, tf = VERIFICATION_ATTITUDES[k]
    dials = {"sweep_deg": inc, "toolface_mark_deg": tf, "azimuth_limb_deg": az, "setup": "zenith-plane"}
    return PlannedPosition(
        id=f"V-{k}",
        stage=STAGE_VERIFY,
        plane=None,
        step=k,
        zenith_deg=inc,
        azimuth_deg=az,
        toolface_deg=tf,
        dials=dials,
    )


def calibration_plan(stage1_limb_deg: float = DEFAULT_STAGE1_AZIMUTH_DEG) -> list[PlannedPosition]:
    """The 48 calibration positions in plan order."""
    s1 = [stage1_position(p, j, stage1_limb_deg) for p in range(3) for j in range(8)]
    return s1 + [stage2_position(k) for k in range(24)]


#: how many positions the calibration itself takes (stage 1 and stage 2)
N_CALIBRATION_POSITIONS = len(calibration_plan())


def verification_plan(count: int | None = None) -> list[PlannedPosition]:
    n = len(VERIFICATION_ATTITUDES) if count is None else min(count, len(VERIFICATION_ATTITUDES))
    return [verification_position(k) for k in range(n)]


def full_plan(verification: bool = True, stage1_limb_deg: float = DEFAULT_STAGE1_AZIMUTH_DEG) -> list[PlannedPosition]:
    return calibration_plan(stage1_limb_deg) + (verification_plan() if verification else [])


def reference_azimuth(p: PlannedPosition) -> float:
    """The limb reading stored as reference.azimuth_deg (limb + 180° over the top)."""
    return p.azimuth_deg


def prompt(p: PlannedPosition) -> str:
    """One-line operator instruction in English (the GUI translates its own copy)."""
    d = p.dials
    if p.stage == STAGE_ACCEL and p.plane == 0:
        return (
            f"Tool horizontal (set with the quadrant), azimuth limb {d['azimuth_limb_deg']:.0f}°; "
            f"rotate about the tool axis to toolface ≈ {d['sweep_deg']:.0f}°"
        )
    if p.stage == STAGE_ACCEL:
        return (
            f"Toolface mark {d['toolface_mark_deg']:.0f}°, azimuth limb {d['azimuth_limb_deg']:.0f}°; "
            f"sweep the zenith dial to ≈ {d['sweep_deg']:.0f}°"
        )
    return f"Zenith ≈ {p.zenith_deg:.0f}°, azimuth limb exactly {p.azimuth_deg:.0f}°, toolface ≈ {p.toolface_deg:.0f}°"
