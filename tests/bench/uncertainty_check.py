"""Does the stated uncertainty cover the real error? The part of bench_solver.py that checks it.

For every held-out attitude the real error of each angle (against the simulator's truth) is
compared with the expanded uncertainty U (k = 2) the calibration states for that frame:
coverage is the fraction of attitudes with |error| ≤ U (target ≥ 95 %), padding the median
U over the 95th percentile of |error| (target ≤ 3: a U that covers by being huge fails too).

The worse stand has levelling, toolface-mark and limb errors WORSE times those of the
standard stand, and the budget of that run uses a stand profile scaled the same way — the
profile states what the stand is, the budget must then cover it.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from app.core import angles as ang
from app.core.simulate import Bench
from app.core.stand import StandProfile, default_profile

ANGLES = ("zenith", "azimuth", "toolface")
COVERAGE_TARGET = 0.95
PADDING_TARGET = 3.0
WORSE = 5.0
WORSE_COMPONENTS = ("level_horizontal_deg", "level_sweep_deg", "toolface_mark_deg", "limb_reading_deg")


#: the simulator's rough-stand family: levelling σ 0.03°, toolface marks σ 0.05° (10× standard)
ROUGH = {"level_horizontal_deg": 10.0, "level_sweep_deg": 10.0, "toolface_mark_deg": 10.0}


def profile_for(family: str) -> StandProfile:
    """The profile a lab would state for the stand of a simulator family."""
    if family == "rough-stand":
        return default_profile().scaled(ROUGH, name="rough stand profile")
    if family == "drifting":
        # a field drifting up to 0.3°/h over a two-hour session and use; a board whose axes
        # drift up to 1e-4 of the field per °C
        return default_profile().scaled({"field_change_deg": 10.0, "temperature_coefficient_per_c": 3.3},
                                        name="drifting-day profile")
    return default_profile().scaled({}, name="default profile")


def worse_profile() -> StandProfile:
    return default_profile().scaled({k: WORSE for k in WORSE_COMPONENTS}, name=f"stand ×{WORSE:g} worse")


def worse_bench(seed: int) -> Bench:
    """The standard bench of this seed on a stand WORSE times as badly set up and read."""
    bench = Bench.random(seed)
    s = bench.stand
    bench.stand = dataclasses.replace(
        s, level_horizontal_deg=WORSE * s.level_horizontal_deg, level_sweep_deg=WORSE * s.level_sweep_deg,
        mark90_deg=WORSE * s.mark90_deg, mark180_deg=WORSE * s.mark180_deg, limb_noise_deg=WORSE * s.limb_noise_deg)
    return bench


def errors_and_u(cal, raw: np.ndarray, gt: np.ndarray, bt: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """|error| and U (N, 3) of zenith, azimuth, toolface at the held-out frames."""
    i, a, t = cal.angles(raw)
    i0, a0, t0 = ang.angles(gt, bt)
    e = np.abs(np.stack([i - i0, ang.wrap180(a - a0), ang.wrap180(t - t0)], 1))
    return e, cal.angle_uncertainty(raw)


def summary(pairs: list[tuple[np.ndarray, np.ndarray]]) -> dict[str, tuple[float, float, float]]:
    """Per angle: (pooled coverage, padding, worst probe's coverage)."""
    e = np.concatenate([p[0] for p in pairs])
    u = np.concatenate([p[1] for p in pairs])
    out = {}
    for k, name in enumerate(ANGLES):
        ok = np.isfinite(e[:, k]) & np.isfinite(u[:, k])
        cover = float(np.mean(e[ok, k] <= u[ok, k]))
        pad = float(np.median(u[ok, k]) / np.percentile(e[ok, k], 95))
        worst = min(float(np.mean(pe[:, k][np.isfinite(pu[:, k])] <= pu[:, k][np.isfinite(pu[:, k])]))
                    for pe, pu in pairs)
        out[name] = (cover, pad, worst)
    return out


def print_table(rows: dict[str, dict[str, tuple[float, float, float]]], n_probes: int, n_held: int) -> bool:
    """The coverage/padding table; True if every target is met."""
    print(f"Stated uncertainty U (k = 2) against the real error at {n_held} held-out attitudes × {n_probes} probes")
    print(f"  coverage: share of attitudes with |error| ≤ U (target ≥ {COVERAGE_TARGET:.0%}); "
          f"padding: median U / 95th percentile of |error| (target ≤ {PADDING_TARGET:g})")
    hdr = f"{'family (stand profile)':<40}" + "".join(f"{a + ' cover':>16}{a + ' pad':>13}" for a in ANGLES) + f"{'worst probe':>13}"
    print(hdr)
    print("-" * len(hdr))
    ok = True
    for stand, r in rows.items():
        cells = ""
        for a in ANGLES:
            cover, pad, _ = r[a]
            good = cover >= COVERAGE_TARGET and pad <= PADDING_TARGET
            ok &= good
            cells += f"{cover:>15.1%}{' ' if cover >= COVERAGE_TARGET else '!'}"
            cells += f"{pad:>12.2f}{' ' if pad <= PADDING_TARGET else '!'}"
        worst = min(r[a][2] for a in ANGLES)
        print(f"{stand:<40}{cells}{worst:>12.1%}")
    print(f"  {'MET' if ok else 'MISSED'} (! marks a missed target)")
    return ok
