"""The paper's gradient-descent baseline sees the session as ours does.

Rough-stand probe 913: the operator set A1-0 7.2° past the vertical and A2-4 6.6° past
it, both inside the azimuth band, so their tools point away from the limb's azimuth. Ours
takes them at the limb's azimuth + 180° (data.beyond_vertical); the baseline, compared
with ours side by side in tests/bench/bench_solver.py, must take them so too, or the
comparison measures the data's reading rather than the method.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from app.core import angles as ang
from app.core.model import Layout
from app.core.simulate import Bench, random_attitudes, simulate_session
from app.core.solver import SolveOptions, gradient, solve
from app.core.solver.data import prepare
from app.core.solver.mag import band_mask


def _probe_913():
    bench = Bench.random(913, "rough-stand")
    session, truth = simulate_session(913, bench=bench)
    return bench, session, truth


def test_the_papers_azimuth_criterion_takes_a_position_past_the_vertical_at_the_opposite_azimuth() -> None:
    bench, session, truth = _probe_913()
    d = prepare(session)
    g = np.array([truth.attitudes[i][0].T @ [0.0, 0.0, 1.0] for i in d.ids])
    b = np.array([truth.attitudes[i][0].T @ truth.field.b_ned(truth.attitudes[i][1]) for i in d.ids])
    band = band_mask(g)
    assert band[d.ids.index("A1-0")] and band[d.ids.index("A2-4")]
    # a magnetometer that reads the true field exactly, and the stand's true Δα: eq. 6 is
    # left with the limb's noise, the field's variation and the sweep axis's tilt only
    exact = dataclasses.replace(d, rm=b)
    lay = Layout()
    p = np.zeros(lay.n_params + 1)
    p[3:6] = 1.0
    p[-1] = bench.stand.delta_alpha_deg
    f_alpha = float(gradient._falpha(p[None], g, exact, lay, band)[0])
    per_position = f_alpha / int(band.sum())
    assert per_position < 0.1**2, f"mean squared azimuth misfit {per_position:.3g} deg² at the exact field"


def test_the_gradient_baseline_calibrates_a_probe_set_past_the_vertical(monkeypatch) -> None:
    """Taken at the limb's reading, the two positions' 180° pulled the baseline's azimuth
    82° off at held-out attitudes (86° with the shortened iterations below)."""
    monkeypatch.setattr(gradient, "Q_CHOICES", (1e-3,))
    monkeypatch.setattr(gradient, "NL_LIMITS", (300,))
    monkeypatch.setattr(gradient, "LINEAR_ITER", 1500)
    monkeypatch.setattr(gradient, "MAG_ITER", (400, 400))
    bench, session, _ = _probe_913()
    cal = solve(session, SolveOptions(solver="gradient"))
    att = random_attitudes(np.random.default_rng(9), 100)
    raw = np.array([bench.measure(c, 5000.0 + 15.0 * k) for k, c in enumerate(att)])
    tv = [bench.true_vectors(c, 5000.0 + 15.0 * k) for k, c in enumerate(att)]
    az = ang.azimuth(*cal.vectors(raw))
    az0 = ang.azimuth(np.array([v[0] for v in tv]), np.array([v[1] for v in tv]))
    worst = float(np.max(np.abs(ang.wrap180(az - az0))))
    assert worst < 10.0, f"baseline's worst held-out azimuth error {worst:.1f}°"
    rows = {p.id: p for p in cal.fit.positions}
    for pid in ("A1-0", "A2-4"):
        assert rows[pid].azimuth_residual_deg is not None
        assert abs(rows[pid].azimuth_residual_deg) < 10.0, (pid, rows[pid].azimuth_residual_deg)
