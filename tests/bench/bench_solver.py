"""Solver benchmark: accuracy at held-out attitudes and solve time, all methods side by side.

For each simulated probe (seeded, varied errors) a full 48-position session is simulated
and solved; then the same probe is measured at held-out attitudes (6.5° < I < 173.5°,
uniform over the sphere) that no solver has seen, and the calibrated angles are compared
with the truth. Methods: uncalibrated nominal coefficients, the paper's gradient descent,
ours without and with nonlinearity, and an oracle fitted to the exact attitudes of the
same 48 positions (the floor of the model class).

The toolface zero has one reference in a session: the stand's two toolface marks. An error
both marks share turns the tool frame the calibration defines, and no position shows it:
tests/core/test_toolface_zero.py proves that such a session is bit for bit the session of
a probe turned by that error in its housing on a stand with exact marks, so any solver
reads the toolface of one of the two off by it. The oracle fitted to the exact attitudes
does not have that error; the table therefore also shows "oracle in the marks' frame",
the same oracle fitted to the vectors as the frame the marks define sees them (turned by
their common error, marks_zero_deg), and scored against the truth like every other row.
Where the marks are off (rough-stand: σ 0.05°), the toolface ratio against that oracle is
the fair one; the target ratio is still stated against the oracle of exact attitudes.
There (STAND_FAMILIES) the table also has "ours on an exact stand": ours on the same probe,
field and operator with the levelling and the marks exact, at the same held-out frames —
what the stand costs ours — and the toolface coverage of the stated U is given again over
the law of the marks' common error (marks_law_coverage): one probe's common error decides
nearly all of its attitudes, so 20 probes are 20 draws of it.

The held-out frames carry their board temperature, as `apply` gets it in temp_c; ours is
also shown on the same frames without it (taken at the reference temperature). Where ours
fits temperature terms (model.py; selected per probe and triad), the oracle of that probe
fits the same terms to the exact attitudes: "oracle (exact attitudes)" is that oracle, the
one the ratio uses; "oracle, no temperature terms" is the oracle without them.

Every simulator family (app/core/simulate.py FAMILIES) is run; each family's table puts
ours beside that family's oracle, and the targets hold per family: the absolute ones and
ours within ORACLE_RATIO of the oracle (median of per-probe max errors).

    python tests/bench/bench_solver.py            # 20 probes × 200 attitudes per family
    python tests/bench/bench_solver.py --quick    # 4 probes × 100 per family, a smoke run
    python tests/bench/bench_solver.py --family large-offset --no-gradient
    python tests/bench/bench_solver.py --first-seed 901 --no-gradient   # fresh probes
    python tests/bench/bench_solver.py --family rough-stand --gradient-family rough-stand

The paper's gradient descent (app/core/solver/gradient.py) takes the session's data as ours
does (a swept position set past the vertical at the limb's azimuth + 180°); it runs on the
standard family unless --gradient-family names others (it takes ~13 CPU s per probe).
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # "on one core"
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import statistics  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from app.core import angles as ang  # noqa: E402
from app.core.model import Layout, TriadModel, apply_batch  # noqa: E402
from app.core.simulate import (  # noqa: E402
    FAMILIES,
    ROUGH_MARK_DEG,
    Bench,
    random_attitudes,
    simulate_session,
)
from app.core.solver import SolveOptions, accel, lsq, solve  # noqa: E402
from app.core.solver.data import prepare  # noqa: E402
from app.core.solver.params import TriadSlices  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
import uncertainty_check as uc  # noqa: E402

TARGETS = {"zenith": 0.03, "azimuth": 0.15, "toolface": 0.1}
ORACLE_RATIO = 1.6
AXES = ("zenith", "azimuth", "toolface")
RIDGE = 0.01
MARKS_ORACLE = "oracle in the marks' frame"
ORACLE = "oracle (exact attitudes)"
NO_TEMP_ORACLE = "oracle, no temperature terms"
NO_TEMP_C = "ours, frames without temp_c"
#: families whose stand is not the standard one: ours is also run on the same probe, field
#: and operator on an exact stand (levelling and marks without error), to show what the
#: stand costs
STAND_FAMILIES = {"rough-stand": ROUGH_MARK_DEG}
EXACT_STAND = "ours on an exact stand"
#: draws of the marks' common error per probe for the coverage over its law
MARKS_DRAWS = 200
PAPER = "paper (10 real BI-33): max zenith 0.053–0.151°, max azimuth 0.57–0.96°"


def held_out(bench: Bench, n: int, seed: int, t0: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(mean raw frames (n, 6), true g, true b, mean board temperature (n,)) at n attitudes."""
    rng = np.random.default_rng(10_000 + seed)
    att = random_attitudes(rng, n)
    raw, gt, bt, temp = [], [], [], []
    for k, c in enumerate(att):
        t = t0 + 15.0 * k
        w = bench.capture(c, t)  # the draws of bench.measure, and the window's temperature
        raw.append(w[:, :6].mean(axis=0))
        temp.append(w[:, 6].mean())
        g, b = bench.true_vectors(c, t)
        gt.append(g)
        bt.append(b)
    return np.array(raw), np.array(gt), np.array(bt), np.array(temp)


def errors(g: np.ndarray, b: np.ndarray, gt: np.ndarray, bt: np.ndarray) -> dict:
    i, a, t = ang.angles(g, b)
    i0, a0, t0 = ang.angles(gt, bt)
    e = {"zenith": np.abs(i - i0), "azimuth": np.abs(ang.wrap180(a - a0)), "toolface": np.abs(ang.wrap180(t - t0))}
    return {k: (float(np.nanmax(v)), float(np.sqrt(np.nanmean(v**2)))) for k, v in e.items()}


def marks_zero_deg(bench: Bench) -> float:
    """The error both toolface marks share: it turns the toolface zero that planes 1-2 define,
    and no position of a session shows it (the proof: tests/core/test_toolface_zero.py)."""
    return 0.5 * (bench.stand.mark90_deg + bench.stand.mark180_deg)


def marks_law_coverage(runs: list[tuple[np.ndarray, np.ndarray, float]], sigma_deg: float, seed: int) -> float:
    """Toolface coverage over the law of the marks' common error, from each probe's own run.

    runs: per probe, (signed toolface error, its U, the 90° mark's error) at the held-out
    frames. The toolface error of the same probe on marks whose common error is larger by Δ
    is its error less Δ, with the same U (the same session: tests/core/test_toolface_zero.py).
    So the 90° mark's error is redrawn (σ sigma_deg; the 180° mark keeps its offset from it)
    MARKS_DRAWS times per probe: one probe's common error decides nearly all of its
    attitudes at once, and 20 probes are 20 draws of it.
    """
    rng = np.random.default_rng(seed)
    hits, n = 0, 0
    for err, u, mark90 in runs:
        ok = np.isfinite(u) & np.isfinite(err)
        delta = rng.normal(0.0, sigma_deg, MARKS_DRAWS) - mark90
        hits += int(np.sum(np.abs(err[ok][None, :] - delta[:, None]) <= u[ok][None, :]))
        n += MARKS_DRAWS * int(ok.sum())
    return hits / n if n else float("nan")


def oracle(
    session, truth, bench, toolface_zero_deg: float = 0.0, temperature: tuple[str, str] = ("none", "none")
) -> tuple[TriadModel, TriadModel]:
    """Fit each triad to the exact vectors of the 48 positions (what perfect dials would give).

    toolface_zero_deg: the vectors as a tool frame turned by that much about its axis would
    see them (the frame the stand's marks define, marks_zero_deg), for the second oracle.
    temperature: the temperature terms (model.TEMPERATURE_FORMS) of the accelerometer and the
    magnetometer oracle, about the same reference temperature as ours.
    """
    d = prepare(session)
    a = np.radians(toolface_zero_deg)
    rz = np.array([[np.cos(a), -np.sin(a), 0.0], [np.sin(a), np.cos(a), 0.0], [0.0, 0.0, 1.0]])
    gt = np.array([rz @ truth.attitudes[i][0].T @ [0.0, 0.0, 1.0] for i in d.ids])
    bt = np.array([rz @ truth.attitudes[i][0].T @ bench.field.b_ned(truth.attitudes[i][1]) for i in d.ids])
    out = []
    for raw, vec, temp in ((d.ra, gt, temperature[0]), (d.rm, bt, temperature[1])):
        lay = Layout("own-sign", 3, temp)
        b0, s = accel.map_fit(raw, vec)
        x0 = np.zeros(lay.n_params)
        x0[:12] = accel.linear_from_map(b0, s)
        nl = TriadSlices(lay).nonlinearity

        def fun(p: np.ndarray, raw=raw, vec=vec, lay=lay, nl=nl) -> np.ndarray:
            r = (apply_batch(p, raw, lay, d.dtemp) - vec[None]).reshape(len(p), -1)
            return np.concatenate([r, RIDGE * p[:, nl]], 1)  # the same ridge as our candidates

        x, _, _ = lsq.fit(fun, x0, accel.steps(lay, x0))
        out.append(TriadModel(lay, x, reference_c=d.temp_ref if lay.n_temp else None))
    return out[0], out[1]


def run_family(
    family: str, n_probes: int, n_held: int, gradient: bool, first_seed: int = 101
) -> tuple[bool, dict, dict]:
    """One family's table; returns (all targets met, summary row)."""
    methods = (
        ["uncalibrated (nominal)"]
        + (["paper gradient descent"] if gradient else [])
        + ["ours, linear", "ours, with nonlinearity", NO_TEMP_C, ORACLE, NO_TEMP_ORACLE, MARKS_ORACLE]
        + ([EXACT_STAND] if family in STAND_FAMILIES else [])
    )
    res: dict[str, list[dict]] = {m: [] for m in methods}
    # CPU seconds of this single-threaded process: "on one core", and not inflated by
    # whatever else the machine runs; wall time is printed beside it
    times: dict[str, list[float]] = {"ours": [], "gradient": [], "ours_wall": []}
    print(f"family {family}:")
    # the stated uncertainty against the real error: this family on the profile of its stand,
    # and (standard family) the same probes on a stand WORSE times as bad whose profile says so
    profile = uc.profile_for(family)
    unc: dict[str, list] = {f"{family} ({profile.name})": []}
    if family == "standard":
        unc[f"standard ({uc.worse_profile().name})"] = []
    marks: list[float] = []
    toolface_and_u: list[tuple[np.ndarray, np.ndarray, float]] = []
    with_terms: list[bool] = []
    for k in range(n_probes):
        seed = first_seed + k
        bench = Bench.random(seed, family)
        session, truth = simulate_session(seed, bench=bench)
        raw, gt, bt, temp = held_out(bench, n_held, seed, t0=48 * 60.0 + 600.0)
        nominal = (TriadModel.nominal(16000.0), TriadModel.nominal(20000.0))
        res["uncalibrated (nominal)"].append(errors(nominal[0].apply(raw[:, :3]), nominal[1].apply(raw[:, 3:]), gt, bt))
        t, w = time.process_time(), time.perf_counter()
        cal = solve(session, SolveOptions(stand_profile=profile))
        times["ours"].append(time.process_time() - t)
        times["ours_wall"].append(time.perf_counter() - w)
        res["ours, with nonlinearity"].append(errors(*cal.vectors(raw, temp), gt, bt))
        res[NO_TEMP_C].append(errors(*cal.vectors(raw), gt, bt))
        unc[f"{family} ({profile.name})"].append(uc.errors_and_u(cal, raw, gt, bt, temp))
        if family == "standard":
            worse = uc.worse_bench(seed)
            w_session, _ = simulate_session(seed, bench=worse)
            w_raw, w_gt, w_bt, w_temp = held_out(worse, n_held, seed, t0=48 * 60.0 + 600.0)
            w_cal = solve(w_session, SolveOptions(stand_profile=uc.worse_profile()))
            unc[f"standard ({uc.worse_profile().name})"].append(uc.errors_and_u(w_cal, w_raw, w_gt, w_bt, w_temp))
        lin = solve(session, SolveOptions(nonlinearity=False))
        res["ours, linear"].append(errors(*lin.vectors(raw, temp), gt, bt))
        if gradient:
            t = time.process_time()
            gd = solve(session, SolveOptions(solver="gradient"))
            times["gradient"].append(time.process_time() - t)
            res["paper gradient descent"].append(errors(*gd.vectors(raw, temp), gt, bt))
        # the oracle's model class follows ours: the temperature terms ours fitted, per triad
        terms = (cal.accel.layout.temperature, cal.mag.layout.temperature)
        with_terms.append(terms != ("none", "none"))
        for name, kind in ((ORACLE, terms), (NO_TEMP_ORACLE, ("none", "none"))):
            oa, om = oracle(session, truth, bench, temperature=kind)
            res[name].append(errors(oa.apply(raw[:, :3], temp), om.apply(raw[:, 3:], temp), gt, bt))
        oa, om = oracle(session, truth, bench, marks_zero_deg(bench), temperature=terms)
        res[MARKS_ORACLE].append(errors(oa.apply(raw[:, :3], temp), om.apply(raw[:, 3:], temp), gt, bt))
        marks.append(abs(marks_zero_deg(bench)))
        if family in STAND_FAMILIES:
            exact = Bench.random(seed, family)  # the same draws, in the same order
            exact.stand = exact.stand.exact()
            e_session, _ = simulate_session(seed, bench=exact)
            e_cal = solve(e_session, SolveOptions(stand_profile=profile))
            res[EXACT_STAND].append(errors(*e_cal.vectors(raw, temp), gt, bt))  # the same held-out frames
            t_cal = cal.angles(raw, temp)[2]
            t_true = ang.angles(gt, bt)[2]
            u_tf = cal.angle_uncertainty(raw, temp)[:, 2]
            toolface_and_u.append((ang.wrap180(t_cal - t_true), u_tf, bench.stand.mark90_deg))
        e = res["ours, with nonlinearity"][-1]
        flags = "" if cal.accepted else "  NOT ACCEPTED: " + "; ".join(f.message for f in cal.gate_failures)
        if with_terms[-1]:
            flags += f"  temperature terms: accelerometer {terms[0]}, magnetometer {terms[1]}"
        print(
            f"  probe {seed}: ours max zenith {e['zenith'][0]:.3f}° azimuth {e['azimuth'][0]:.3f}° "
            f"toolface {e['toolface'][0]:.3f}°  ({times['ours'][-1]:.2f} s"
            + (f", gradient {times['gradient'][-1]:.1f} s)" if gradient else ")")
            + flags,
            flush=True,
        )

    print()
    print(
        f"Family {family}: accuracy at {n_held} held-out attitudes per probe, {n_probes} simulated probes "
        f"(6.5° < I < 173.5°); degrees"
    )
    print(f"  {PAPER}")
    hdr = (
        f"{'method':<28}"
        + "".join(f"{a + ' med-max':>17}" for a in AXES)
        + "".join(f"{a + ' worst':>16}" for a in AXES)
        + f"{'az RMS med':>12}"
    )
    print(hdr)
    print("-" * len(hdr))
    for m in methods:
        rows = res[m]
        med = [statistics.median(r[a][0] for r in rows) for a in AXES]
        worst = [max(r[a][0] for r in rows) for a in AXES]
        rms = statistics.median(r["azimuth"][1] for r in rows)
        print(
            f"{m:<28}" + "".join(f"{v:>17.4f}" for v in med) + "".join(f"{v:>16.4f}" for v in worst) + f"{rms:>12.4f}"
        )
    print()
    print(
        f"  temperature terms fitted on {sum(with_terms)} of {n_probes} probes; the ratios below are "
        f"against '{ORACLE}' (with the terms ours fitted, per probe and triad)"
    )
    ours = res["ours, with nonlinearity"]
    orc = res[ORACLE]
    ok = True
    summary = {}
    print(
        f"Targets, family {family} (median of per-probe max; worst probe within twice that; "
        f"median within {ORACLE_RATIO}× the oracle's):"
    )
    for a, lim in TARGETS.items():
        med = statistics.median(r[a][0] for r in ours)
        worst = max(r[a][0] for r in ours)
        med_o = statistics.median(r[a][0] for r in orc)
        ratio = med / med_o if med_o > 0 else float("inf")
        good = med <= lim and worst <= 2 * lim and ratio <= ORACLE_RATIO
        ok &= good
        med_nt = statistics.median(r[a][0] for r in res[NO_TEMP_ORACLE])
        summary[a] = (med, med_o, ratio, good, med_nt)
        print(
            f"  {a:<9} median {med:.4f}° (≤ {lim}°)  worst {worst:.4f}° (≤ {2 * lim}°)  "
            f"oracle {med_o:.4f}° → {ratio:.2f}× (≤ {ORACLE_RATIO})  {'MET' if good else 'MISSED'}"
        )
    # the fair toolface comparison where the marks are off: both sides carry the marks'
    # common error, which no session shows (tests/core/test_toolface_zero.py); not a target
    orm = res[MARKS_ORACLE]
    med_t, med_m = (statistics.median(r["toolface"][0] for r in rows) for rows in (ours, orm))
    ratio_m = med_t / med_m if med_m > 0 else float("inf")
    summary["toolface_marks"] = (med_t, med_m, ratio_m)
    if family in STAND_FAMILIES:
        summary["marks_law_coverage"] = marks_law_coverage(toolface_and_u, STAND_FAMILIES[family], first_seed)
    print(
        f"  toolface against '{MARKS_ORACLE}' (the oracle with the marks' common error, median "
        f"{statistics.median(marks):.4f}°, that no session shows): {med_t:.4f}° / {med_m:.4f}° → {ratio_m:.2f}×"
    )
    print()
    t_ours = statistics.median(times["ours"])
    t_ok = max(times["ours"]) < 1.0
    print(
        f"Solve time per 48-position session (CPU s, one thread): ours median {t_ours:.3f} s, "
        f"max {max(times['ours']):.3f} s  {'MET' if t_ok else 'MISSED'} (< 1 s); "
        f"wall median {statistics.median(times['ours_wall']):.3f} s"
    )
    ok &= t_ok
    if gradient:
        t_gd = statistics.median(times["gradient"])
        ratio = t_gd / t_ours
        acc_ok = all(
            statistics.median(r[a][0] for r in ours)
            <= statistics.median(r[a][0] for r in res["paper gradient descent"])
            for a in TARGETS
        )
        print(
            f"  paper gradient descent median {t_gd:.2f} CPU s → ours is {ratio:.0f}× faster "
            f"{'MET' if ratio >= 20 and acc_ok else 'MISSED'} (≥ 20× at equal or better accuracy)"
        )
        ok &= ratio >= 20 and acc_ok
    print()
    return ok, summary, unc


def run(
    families: list[str],
    n_probes: int,
    n_held: int,
    gradient: bool,
    first_seed: int = 101,
    gradient_families: tuple[str, ...] = ("standard",),
) -> int:
    ok = True
    summaries = {}
    coverage: dict[str, list] = {}
    for fam in families:
        # the paper's (slow) gradient descent is the baseline on the standard family unless asked
        good, summaries[fam], cov = run_family(fam, n_probes, n_held, gradient and fam in gradient_families, first_seed)
        coverage.update(cov)
        ok &= good
    print("Summary per family: median of per-probe max error, ours / oracle (degrees)")
    hdr = f"{'family':<14}" + "".join(f"{a:>26}" for a in AXES) + "  targets"
    print(hdr)
    print("-" * len(hdr))
    for fam, sm in summaries.items():
        cells = "".join(f"{f'{m:.4f} / {o:.4f} ({r:.2f}×)':>26}" for m, o, r, _, _ in (sm[a] for a in AXES))
        print(f"{fam:<14}" + cells + ("  MET" if all(sm[a][3] for a in AXES) else "  MISSED"))
    print(f"  the oracle above has the temperature terms ours fitted; '{NO_TEMP_ORACLE}', ours / that oracle:")
    for fam, sm in summaries.items():
        cells = "".join(f"{f'{m:.4f} / {o:.4f} ({m / o:.2f}×)':>26}" for m, _, _, _, o in (sm[a] for a in AXES))
        print(f"  {fam:<12}" + cells)
    print(f"  toolface, ours / '{MARKS_ORACLE}' (its toolface zero turned by the marks' common error):")
    for fam, sm in summaries.items():
        m, o, r = sm["toolface_marks"]
        print(f"  {fam:<12}" + " " * 52 + f"{f'{m:.4f} / {o:.4f} ({r:.2f}×)':>26}")
    print()
    ok &= uc.print_table({k: uc.summary(v) for k, v in coverage.items()}, n_probes, n_held)
    for fam, sm in summaries.items():
        if "marks_law_coverage" in sm:
            print(
                f"  {fam}: toolface coverage {sm['marks_law_coverage']:.1%} over the law of the marks' common "
                f"error (σ {STAND_FAMILIES[fam]}° of the 90° mark, {MARKS_DRAWS} draws per probe; not a target, "
                "the table's figure is one draw per probe)"
            )
    return 0 if ok else 1


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--probes", type=int, default=20)
    ap.add_argument("--heldout", type=int, default=200)
    ap.add_argument("--quick", action="store_true", help="4 probes, 100 attitudes per family")
    ap.add_argument("--no-gradient", action="store_true", help="skip the (slow) gradient-descent baseline")
    ap.add_argument(
        "--first-seed",
        type=int,
        default=101,
        help="probes are seeds FIRST-SEED, FIRST-SEED+1, …: other seeds check a result on fresh probes",
    )
    ap.add_argument(
        "--family", action="append", choices=FAMILIES, help="run only this simulator family (repeatable; default: all)"
    )
    ap.add_argument(
        "--gradient-family",
        action="append",
        choices=FAMILIES,
        help="run the paper's gradient descent beside ours on this family too (repeatable; default: standard only)",
    )
    a = ap.parse_args()
    if a.quick:
        a.probes, a.heldout = 4, 100
    gd_families = tuple(a.gradient_family or ("standard",))
    return run(a.family or list(FAMILIES), a.probes, a.heldout, not a.no_gradient, a.first_seed, gd_families)


if __name__ == "__main__":
    sys.exit(main())
