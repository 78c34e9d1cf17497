"""Where a solve's CPU time goes: seconds per stage and per model candidate, per family.

The stages are told by the solver's own progress messages (hybrid.py), so nothing is
patched: each row is the CPU time between one message and the next. A profile, not a
target (the target is bench_solver.py's: < 1 CPU s per 48-position session).

    python tests/bench/profile_solver.py                      # 5 probes per family
    python tests/bench/profile_solver.py --probes 3 --family drifting
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # one core, as bench_solver.py
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import statistics  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from app.core.simulate import FAMILIES, Bench, simulate_session  # noqa: E402
from app.core.solver import solve  # noqa: E402

#: the interval that ends at a progress message, in words (candidates are named as sent)
ENDS = {
    "initial solution": "prepare, sensor checks",
    "accelerometer model selection": "initial solution, misplaced positions (accelerometer)",
    "magnetometer model selection": "accel. temperature trial, misplaced positions (mag.)",
    "coupled refinement": "model-choice share, mag. temperature trial",
    "fit report": "coupled refinement: 6 held-out folds, coupled fit",
    "done": "uncertainty budget, fit table, verification",
}


def stage(message: str, first_mag: bool) -> str:
    for prefix, name in (("accelerometer model ", "accel. candidate "), ("magnetometer model ", "mag. candidate ")):
        if message.startswith(prefix) and message not in ENDS:
            extra = " (+ drift test)" if first_mag and name.startswith("mag") else ""
            return name + message[len(prefix) :] + extra
    return ENDS.get(message, message)


def profile(family: str, seeds: range) -> tuple[list[float], dict[str, list[float]]]:
    """(CPU s per solve, {stage: CPU s per solve}) over the seeds."""
    totals: list[float] = []
    per: dict[str, list[float]] = {}
    for seed in seeds:
        session, _ = simulate_session(seed, bench=Bench.random(seed, family))
        marks: list[tuple[float, str]] = []
        t0 = time.process_time()
        solve(session, progress=lambda _f, m, marks=marks: marks.append((time.process_time(), m)))
        totals.append(time.process_time() - t0)
        prev, seen_mag = t0, False
        for t, m in marks:
            first_mag = m.startswith("magnetometer model ") and m not in ENDS and not seen_mag
            seen_mag |= first_mag
            per.setdefault(stage(m, first_mag), []).append(t - prev)
            prev = t
    return totals, per


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--probes", type=int, default=5)
    ap.add_argument("--first-seed", type=int, default=101)
    ap.add_argument("--family", action="append", choices=FAMILIES, help="repeatable; default: all")
    a = ap.parse_args()
    seeds = range(a.first_seed, a.first_seed + a.probes)
    # the solver's modules are imported by the first solve; not a stage of any session
    warm, _ = simulate_session(1)
    solve(warm)
    for fam in a.family or list(FAMILIES):
        totals, per = profile(fam, seeds)
        print(
            f"family {fam}: {len(seeds)} probes from seed {a.first_seed}, CPU s per solve: "
            f"median {statistics.median(totals):.3f}, max {max(totals):.3f}"
        )
        for name, v in per.items():
            print(f"  {name:<58}{statistics.mean(v):>8.3f}{max(v):>8.3f} max")
        print()
    return 0


if __name__ == "__main__":
    sys.exit(main())
