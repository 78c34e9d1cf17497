"""Does the stated uncertainty cover the real error? The part of bench_solver.py that checks it.

bench_solver.py prints this table after its accuracy tables (probes 101…); run alone it
checks the same on probes of other seeds, which nothing was tuned on:

    python tests/bench/uncertainty_check.py                 # 20 probes × 200 attitudes, every family
    python tests/bench/uncertainty_check.py --quick         # 4 probes × 100
    python tests/bench/uncertainty_check.py --first-seed 901 --family standard

For every held-out attitude the real error of each angle (against the simulator's truth) is
compared with the expanded uncertainty U (k = 2) the calibration states for that frame:
coverage is the fraction of attitudes with |error| ≤ U (target ≥ 95 %), padding the median
U over the 95th percentile of |error| (target ≤ 3: a U that covers by being huge fails too).

The worse stand has levelling, toolface-mark and limb errors WORSE times those of the
standard stand, and the budget of that run uses a stand profile scaled the same way — the
profile states what the stand is, the budget must then cover it.
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import sys
from pathlib import Path

import numpy as np

if __name__ == "__main__":
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
    sys.path.insert(0, str(Path(__file__).resolve().parent))

from app.core import angles as ang  # noqa: E402
from app.core.simulate import FAMILIES, Bench, simulate_session  # noqa: E402
from app.core.stand import StandProfile, default_profile  # noqa: E402

ANGLES = ("zenith", "azimuth", "toolface")
COVERAGE_TARGET = 0.95
PADDING_TARGET = 3.0
WORSE = 5.0
WORSE_COMPONENTS = ("level_horizontal_deg", "level_sweep_deg", "toolface_mark_deg", "limb_reading_deg")


#: the simulator's rough-stand family: levelling σ 0.03°, toolface marks σ 0.05° (10× standard).
#: The profile's one value for the marks is also the 180° mark's own error, which the
#: simulator draws σ 0.03°: the budget's toolface zero is 0.0559° against the 0.0522° drawn
#: (tests/core/test_toolface_zero.py), so it is not too narrow
ROUGH = {"level_horizontal_deg": 10.0, "level_sweep_deg": 10.0, "toolface_mark_deg": 10.0}


def profile_for(family: str) -> StandProfile:
    """The profile a lab would state for the stand of a simulator family."""
    if family == "rough-stand":
        return default_profile().scaled(ROUGH, name="rough stand profile")
    if family == "drifting":
        # a field drifting up to 0.3°/h over a two-hour session and use; a board whose axes
        # drift up to 1e-4 of the field per °C
        return default_profile().scaled(
            {"field_change_deg": 10.0, "temperature_coefficient_per_c": 3.3}, name="drifting-day profile"
        )
    return default_profile().scaled({}, name="default profile")


def worse_profile(family: str = "standard") -> StandProfile:
    """The profile of a family's stand made WORSE times as bad (WORSE_COMPONENTS)."""
    return profile_for(family).scaled({k: WORSE for k in WORSE_COMPONENTS}, name=f"stand ×{WORSE:g} worse")


def worse_bench(seed: int, family: str = "standard") -> Bench:
    """A family's bench of this seed on a stand WORSE times as badly set up and read."""
    bench = Bench.random(seed, family)
    s = bench.stand
    bench.stand = dataclasses.replace(
        s,
        level_horizontal_deg=WORSE * s.level_horizontal_deg,
        level_sweep_deg=WORSE * s.level_sweep_deg,
        mark90_deg=WORSE * s.mark90_deg,
        mark180_deg=WORSE * s.mark180_deg,
        limb_noise_deg=WORSE * s.limb_noise_deg,
    )
    return bench


def errors_and_u(
    cal, raw: np.ndarray, gt: np.ndarray, bt: np.ndarray, temp_c: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """|error| and U (N, 3) of zenith, azimuth, toolface at the held-out frames (at their
    board temperatures temp_c, as `apply` gets them in temp_c; None: without)."""
    i, a, t = cal.angles(raw, temp_c)
    i0, a0, t0 = ang.angles(gt, bt)
    e = np.abs(np.stack([i - i0, ang.wrap180(a - a0), ang.wrap180(t - t0)], 1))
    return e, cal.angle_uncertainty(raw, temp_c)


def summary(pairs: list[tuple[np.ndarray, np.ndarray]]) -> dict[str, tuple[float, float, float]]:
    """Per angle: (pooled coverage, padding, worst probe's coverage)."""
    e = np.concatenate([p[0] for p in pairs])
    u = np.concatenate([p[1] for p in pairs])
    out = {}
    for k, name in enumerate(ANGLES):
        ok = np.isfinite(e[:, k]) & np.isfinite(u[:, k])
        cover = float(np.mean(e[ok, k] <= u[ok, k]))
        pad = float(np.median(u[ok, k]) / np.percentile(e[ok, k], 95))
        worst = min(
            float(np.mean(pe[:, k][np.isfinite(pu[:, k])] <= pu[:, k][np.isfinite(pu[:, k])])) for pe, pu in pairs
        )
        out[name] = (cover, pad, worst)
    return out


def print_table(rows: dict[str, dict[str, tuple[float, float, float]]], n_probes: int, n_held: int) -> bool:
    """The coverage/padding table; True if every target is met."""
    print(f"Stated uncertainty U (k = 2) against the real error at {n_held} held-out attitudes × {n_probes} probes")
    print(
        f"  coverage: share of attitudes with |error| ≤ U (target ≥ {COVERAGE_TARGET:.0%}); "
        f"padding: median U / 95th percentile of |error| (target ≤ {PADDING_TARGET:g})"
    )
    hdr = (
        f"{'family (stand profile)':<40}"
        + "".join(f"{a + ' cover':>16}{a + ' pad':>13}" for a in ANGLES)
        + f"{'worst probe':>13}"
    )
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


def run(families: list[str], n_probes: int, n_held: int, first_seed: int, worse_all: bool) -> bool:
    """Coverage and padding per family (on its stand's profile) and on the worse stand."""
    from bench_solver import held_out  # the solver benchmark's held-out attitudes

    from app.core.solver import SolveOptions, solve

    rows: dict[str, list] = {}
    for family in families:
        runs = [(f"{family} ({profile_for(family).name})", profile_for(family), lambda s, f=family: Bench.random(s, f))]
        if family == "standard" or worse_all:
            worse = worse_profile(family)
            runs.append((f"{family} ({worse.name})", worse, lambda s, f=family: worse_bench(s, f)))
        for name, profile, make in runs:
            rows[name] = []
            for seed in range(first_seed, first_seed + n_probes):
                bench = make(seed)
                session, _ = simulate_session(seed, bench=bench)
                raw, gt, bt, temp = held_out(bench, n_held, seed, t0=48 * 60.0 + 600.0)
                cal = solve(session, SolveOptions(stand_profile=profile))
                e, u = errors_and_u(cal, raw, gt, bt, temp)
                rows[name].append((e, u))
                with np.errstate(invalid="ignore"):
                    cover = [float(np.mean((e[:, k] <= u[:, k])[np.isfinite(u[:, k])])) for k in range(3)]
                if min(cover) < 0.8:  # a probe far outside: say which, so it can be looked at
                    print(
                        f"    probe {seed}: coverage "
                        + ", ".join(f"{a} {c:.0%}" for a, c in zip(ANGLES, cover, strict=True))
                        + ("" if cal.accepted else " (not accepted)"),
                        flush=True,
                    )
            print(f"  {name}: {n_probes} probes done", flush=True)
    print(f"probes of seeds {first_seed}…{first_seed + n_probes - 1}")
    return print_table({k: summary(v) for k, v in rows.items()}, n_probes, n_held)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--probes", type=int, default=20)
    ap.add_argument("--heldout", type=int, default=200)
    ap.add_argument("--first-seed", type=int, default=501, help="seed of the first probe (bench_solver uses 101…)")
    ap.add_argument("--quick", action="store_true", help="4 probes, 100 attitudes per family")
    ap.add_argument("--family", action="append", choices=FAMILIES, help="only this family (repeatable)")
    ap.add_argument("--worse-all", action="store_true", help="the worse stand for every family, not only standard")
    a = ap.parse_args()
    if a.quick:
        a.probes, a.heldout = 4, 100
    return 0 if run(a.family or list(FAMILIES), a.probes, a.heldout, a.first_seed, a.worse_all) else 1


if __name__ == "__main__":
    sys.exit(main())
