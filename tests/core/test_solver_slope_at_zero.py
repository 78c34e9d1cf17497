"""The accelerometer's axes are right about zero: no slope jump the plan cannot see.

The own-sign model's |v| term changes an axis's slope at zero input. At the projections
the plan samples (0, ±0.71, ±1) the v² and v³ terms reproduce it, and the plane and norm
conditions never see the slope at zero, so a uniform ridge chose it and left the x and
y axes 3–6e-4 too steep or too flat about the vertical: a zenith error that grows with
sin I away from it, and an azimuth error near the vertical through it (rough-stand
probes 103, 104; 911, 914). select.ACCEL_SLOPE_JUMP_RIDGE holds that term (an analog
sensor's sensitivity does not jump as its input changes sign).
"""

from __future__ import annotations

import numpy as np
import pytest

from app.core import angles as ang
from app.core.simulate import Bench, simulate_session
from app.core.solver import SolveOptions, solve
from app.core.stand import default_profile

ROUGH = {"level_horizontal_deg": 10.0, "level_sweep_deg": 10.0, "toolface_mark_deg": 10.0}
#: half and 60 % of the issue-2 targets (zenith 0.03°, azimuth 0.15°) near the vertical,
#: where the slope error at zero shows most
ZENITH_NEAR_VERTICAL_DEG = 0.015
AZIMUTH_NEAR_VERTICAL_DEG = 0.09


def _near_vertical(from_rad: float = 0.0) -> np.ndarray:
    """Inclinations (°) uniform over the sphere from from_rad to 30° off the vertical, bit
    down and bit up."""
    rng = np.random.default_rng(3)
    inc = np.degrees(np.arccos(rng.uniform(np.cos(np.radians(30.0)), np.cos(from_rad), 300)))
    return np.concatenate([inc, 180.0 - inc])


def _calibrated(seed: int):
    bench = Bench.random(seed, "rough-stand")
    session, _ = simulate_session(seed, bench=bench)
    return bench, solve(session, SolveOptions(stand_profile=default_profile().scaled(ROUGH)))


@pytest.mark.parametrize("seed", [103, 104])
def test_zenith_near_the_vertical_holds_on_both_sides_of_each_axis(seed: int) -> None:
    """Noise-free frames within 30° of the vertical (bit down and bit up, every toolface):
    the calibration's own error there, which grew with the slope error at zero (0.022° and
    0.033° before)."""
    bench, cal = _calibrated(seed)
    inc = _near_vertical()
    rng = np.random.default_rng(4)
    att = ang.tool_to_ned(inc, rng.uniform(0, 360, inc.size), rng.uniform(0, 360, inc.size))
    g = np.array([c.T @ [0.0, 0.0, 1.0] for c in att])
    raw = bench.probe.accel.counts(g, 22.0)
    err = np.abs(ang.inclination(cal.accel.apply(raw)) - inc)
    assert err.max() < ZENITH_NEAR_VERTICAL_DEG, f"max zenith error {err.max():.4f}° within 30° of the vertical"


@pytest.mark.parametrize("seed", [911, 914])
def test_azimuth_near_the_vertical_does_not_carry_the_slope_error(seed: int) -> None:
    """Noise-free frames at 6.5°–30° from the vertical, where the azimuth answers an error
    of gravity across the tool 1/sin I times over (0.14° and 0.15° before on these probes)."""
    bench, cal = _calibrated(seed)
    assert cal.accepted, [f.message for f in cal.gate_failures]
    inc = _near_vertical(np.radians(6.5))
    rng = np.random.default_rng(4)
    att = ang.tool_to_ned(inc, rng.uniform(0, 360, inc.size), rng.uniform(0, 360, inc.size))
    g = np.array([c.T @ [0.0, 0.0, 1.0] for c in att])
    b = np.array([c.T @ bench.field.b_ned(3000.0) for c in att])
    raw = np.column_stack([bench.probe.accel.counts(g, 22.0), bench.probe.mag.counts(b, 22.0)])
    err = np.abs(ang.wrap180(ang.azimuth(*cal.vectors(raw)) - ang.azimuth(g, b)))
    assert err.max() < AZIMUTH_NEAR_VERTICAL_DEG, f"max azimuth error {err.max():.4f}° at 6.5°–30° from the vertical"


def test_calibration_json_records_the_slope_jump_ridge_and_reads_it_back() -> None:
    from app.core.calibration import Calibration
    from app.core.solver.select import ACCEL_SLOPE_JUMP_RIDGE

    _, cal = _calibrated(103)
    doc = cal.to_json()
    assert cal.accel.layout.form == "own-sign"
    assert doc["method"]["accelerometer"]["slope_jump_ridge"] == ACCEL_SLOPE_JUMP_RIDGE
    assert "slope_jump_ridge" not in doc["method"]["magnetometer"]  # held as the other terms there
    assert Calibration.from_json(doc).method.accelerometer.slope_jump_ridge == ACCEL_SLOPE_JUMP_RIDGE
