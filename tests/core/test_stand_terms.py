"""The stand's errors as the solver models them agree with the stand the simulator builds.

A tilted zenith sweep axis turns the azimuth of every position swept on it (stage 2,
planes 1–2, verification) by −ε·cot I; the solver corrects the limb's azimuths by it
(mag.sweep_shift_deg) with the tilt its accelerometer fit finds in planes 1–2.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from app.core import angles as ang
from app.core.simulate import Bench, simulate_session
from app.core.solver import SolveOptions, solve
from app.core.solver.data import prepare
from app.core.solver.mag import sweep_shift_deg
from app.core.stand import default_profile

ROUGH = {"level_horizontal_deg": 10.0, "level_sweep_deg": 10.0, "toolface_mark_deg": 10.0}


def _bench_with_sweep_tilt(seed: int, tilt_deg: float) -> Bench:
    """A rough-stand bench whose only azimuth error is the sweep axis's tilt."""
    bench = Bench.random(seed, "rough-stand")
    bench.stand = dataclasses.replace(bench.stand, level_sweep_deg=tilt_deg, delta_alpha_deg=0.0, limb_noise_deg=0.0)
    bench.field = dataclasses.replace(bench.field, dec_var_deg=0.0)
    return bench


@pytest.mark.parametrize("tilt_deg", [0.05, -0.03])
def test_sweep_tilt_turns_the_limb_azimuth_as_the_stand_does(tilt_deg: float) -> None:
    session, truth = simulate_session(31, bench=_bench_with_sweep_tilt(31, tilt_deg))
    d = prepare(session)
    g = np.array([truth.attitudes[i][0].T @ [0.0, 0.0, 1.0] for i in d.ids])
    b = np.array([truth.attitudes[i][0].T @ truth.field.b_ned(truth.attitudes[i][1]) for i in d.ids])
    inc = ang.inclination(g)
    band = (inc > 6.5) & (inc < 173.5)
    true_shift = ang.wrap180(ang.azimuth(g, b) - d.ref_az)[band]
    model = sweep_shift_deg(g, d.sweep_sign, np.radians(tilt_deg))[0][band]
    # the near-vertical stage-2 positions turn by tenths of a degree; the model has them to 1 %
    assert np.max(np.abs(true_shift)) > 5 * abs(tilt_deg)
    np.testing.assert_allclose(model, true_shift, atol=0.01 * np.max(np.abs(true_shift)))


def test_a_tilted_sweep_axis_is_fitted_and_leaves_no_azimuth_error() -> None:
    """0.05° of sweep tilt moves the 8° positions' azimuths by 0.36°; calibrated, the probe
    still reads held-out azimuths as well as on a level stand."""
    from app.core.simulate import random_attitudes

    profile = default_profile().scaled(ROUGH, name="rough stand")
    worst = {}
    for tilt in (0.0, 0.05):
        bench = _bench_with_sweep_tilt(32, tilt)
        session, _ = simulate_session(32, bench=bench)
        cal = solve(session, SolveOptions(stand_profile=profile))
        assert cal.method.stand_errors.plane_level_deg[1] == pytest.approx(tilt, abs=0.01)
        att = random_attitudes(np.random.default_rng(5), 100)
        raw = np.array([bench.measure(c, 4000.0) for c in att])
        gb = [bench.true_vectors(c, 4000.0) for c in att]
        _, a0, _ = ang.angles(np.array([x[0] for x in gb]), np.array([x[1] for x in gb]))
        _, a, _ = cal.angles(raw)
        worst[tilt] = float(np.nanmax(np.abs(ang.wrap180(a - a0))))
    assert worst[0.05] < 1.5 * worst[0.0] + 0.02, worst


def test_a_swept_position_set_past_the_vertical_is_taken_at_the_opposite_azimuth() -> None:
    """Rough-stand probe 913: the operator set A1-0 7.2° past the vertical (ψ = −7.2°) and
    A2-4 6.6° past it, both inside the azimuth band, so their tools point away from the
    limb's azimuth. Taken at the limb's reading the calibration was rejected (azimuth RMS
    20°); gravity across the tool says which side of the vertical each one is on."""
    from app.core.simulate import random_attitudes
    from app.core.solver.data import beyond_vertical

    bench = Bench.random(913, "rough-stand")
    session, truth = simulate_session(913, bench=bench)
    d = prepare(session)
    g = np.array([truth.attitudes[i][0].T @ [0.0, 0.0, 1.0] for i in d.ids])
    b = np.array([truth.attitudes[i][0].T @ truth.field.b_ned(truth.attitudes[i][1]) for i in d.ids])
    # the truth: the tool's azimuth half a turn from the limb's (Δα and the tilt are small)
    off = np.abs(ang.wrap180(ang.azimuth(g, b) - d.ref_az - bench.stand.delta_alpha_deg)) > 90.0
    swept = (d.stage == "A") & (d.plane > 0)
    past = [i for i, f in zip(d.ids, off & swept, strict=True) if f]
    assert {"A1-0", "A2-4"} <= set(past)
    assert [i for i, f in zip(d.ids, beyond_vertical(d, g), strict=True) if f] == past

    cal = solve(session, SolveOptions(stand_profile=default_profile().scaled(ROUGH)))
    assert cal.accepted, [f.message for f in cal.gate_failures]
    rows = {p.id: p for p in cal.fit.positions}
    for pid in ("A1-0", "A2-4"):
        assert rows[pid].azimuth_residual_deg is not None
        assert abs(rows[pid].azimuth_residual_deg) < 0.5, pid
    att = random_attitudes(np.random.default_rng(9), 100)
    raw = np.array([bench.measure(c, 5000.0 + 15.0 * k) for k, c in enumerate(att)])
    tv = [bench.true_vectors(c, 5000.0 + 15.0 * k) for k, c in enumerate(att)]
    az = ang.azimuth(*cal.vectors(raw))
    az0 = ang.azimuth(np.array([v[0] for v in tv]), np.array([v[1] for v in tv]))
    assert np.max(np.abs(ang.wrap180(az - az0))) < 0.15
