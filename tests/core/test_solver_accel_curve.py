"""Gravity's direction between the projections the plan samples (select.ACCEL_RIDGE).

Stage 1 shows each accelerometer axis only at 0, ±0.71 and ±1, and the plane and norm
conditions see an error of the calibrated vector only along g. A fitted curve that bends
between those projections passes every condition of the session and the cross-validation
over positions, yet turns gravity's direction: a toolface error, 1/sin I times larger near
vertical. With the ridge the cross-validation preferred (0.01, on 102 and 110) or the
degree it preferred (2, on 118) these probes' gravity was 0.033–0.037° off somewhere on
the sphere; with the fixed ridge 0.020–0.025°. The simulator's truth is the
reference: noise-free counts of the probe at every direction, which no solve has seen.
"""

from __future__ import annotations

import numpy as np
import pytest

from app.core.simulate import Bench, simulate_session
from app.core.solver import solve

#: largest angle (degrees) between calibrated and true gravity over the sphere
DIRECTION_LIMIT_DEG = 0.028


def _sphere(n: int = 2000) -> np.ndarray:
    """n directions spread evenly over the sphere (a Fibonacci lattice)."""
    k = np.arange(n) + 0.5
    z = 1.0 - 2.0 * k / n
    phi = np.pi * (1.0 + 5.0**0.5) * k
    r = np.sqrt(1.0 - z**2)
    return np.column_stack([r * np.cos(phi), r * np.sin(phi), z])


@pytest.mark.parametrize("seed", [102, 110, 118])
def test_gravity_direction_holds_between_the_sampled_projections(seed):
    bench = Bench.random(seed)
    session, _ = simulate_session(seed, bench=bench)
    cal = solve(session)
    ti = session.columns.index("temp_c")
    temp = float(np.mean([p.samples[:, ti].mean() for p in session.positions]))
    truth = _sphere()
    g = cal.accel.apply(bench.probe.accel.counts(truth, temp))
    g /= np.linalg.norm(g, axis=1, keepdims=True)
    off = np.degrees(np.arccos(np.clip(np.sum(g * truth, axis=1), -1.0, 1.0)))
    assert off.max() < DIRECTION_LIMIT_DEG, (
        f"probe {seed}: gravity {off.max():.4f}° off at {np.round(truth[np.argmax(off)], 2)} "
        f"({cal.accel.layout.describe()}, ridge {cal.method.accelerometer.ridge})"
    )
