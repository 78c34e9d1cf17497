"""Misplaced positions are named right on probes of every family, whichever position slipped.

Each test sets one position wrong the way an operator does (simulate.OperatorSlip) and
checks that the solver names that position first (at most one other beside it), says how
far off it looks, and calibrates without it.
"""

import pytest

from app.core.errors import SolveError
from app.core.families import FAMILIES
from app.core.simulate import OperatorSlip, simulate_session
from app.core.solver import solve


def _solve_with(family, seed, pid, slip):
    session, _ = simulate_session(seed, family=family, slips={pid: slip})
    try:
        cal = solve(session)
    except SolveError as e:  # pragma: no cover - shown in the assertion below
        pytest.fail(f"{family}: solve gave up: {e}")
    named = [list(f.positions) for f in cal.gate_failures if f.gate == "misplaced position"]
    return cal, named


def _assert_named(cal, named, pid, size_text):
    assert named and named[0] == [pid], named
    assert len(named) <= 2, named  # the slipped position and at most one other
    first = [f for f in cal.gate_failures if f.positions == (pid,)][0]
    assert size_text in first.message, first.message  # how large the slip looks
    assert not cal.accepted
    assert pid in cal.fit.excluded  # solved without it
    row = [r for r in cal.fit.positions if r.id == pid][0]
    assert row.suspect and not row.used


@pytest.mark.parametrize("family", FAMILIES)
def test_plane0_zenith_slip_of_25_degrees_is_named(family):
    seed = 400 + FAMILIES.index(family)
    pid = f"A0-{(1, 3, 5, 7, 1)[FAMILIES.index(family)]}"
    cal, named = _solve_with(family, seed, pid, OperatorSlip("zenith", 25.0))
    _assert_named(cal, named, pid, "out of the plane")
    msg = cal.gate_failures[0].message
    deg = float(msg.split("gravity lies ")[1].split("°")[0])
    assert 24.0 < deg < 26.0 and "zenith" in msg


@pytest.mark.parametrize("family", FAMILIES)
def test_plane1_or_2_toolface_slip_of_45_degrees_is_named(family):
    k = FAMILIES.index(family)
    pid = ("A1-3", "A2-1", "A1-5", "A2-7", "A2-3")[k]
    cal, named = _solve_with(family, 410 + k, pid, OperatorSlip("toolface", 45.0))
    _assert_named(cal, named, pid, "toolface mark")


@pytest.mark.parametrize("family", FAMILIES)
def test_a_slipped_extreme_point_of_the_initial_solution_is_named(family):
    """j = 0, 2, 4, 6 set the initial solution's biases and scales; none may hide a slip."""
    k = FAMILIES.index(family)
    cases = [
        ("A0-0", OperatorSlip("zenith", 25.0)),
        ("A1-2", OperatorSlip("toolface", 45.0)),
        ("A2-4", OperatorSlip("tilt", 8.0)),
        ("A0-6", OperatorSlip("zenith", -25.0)),
        ("A2-0", OperatorSlip("tilt", -8.0)),
        ("A1-6", OperatorSlip("toolface", -45.0)),
    ]
    for pid, slip in (cases[k], cases[(k + 3) % len(cases)]):
        cal, named = _solve_with(family, 420 + k, pid, slip)
        _assert_named(cal, named, pid, "out of the plane")


@pytest.mark.parametrize("family", FAMILIES)
@pytest.mark.parametrize("deg", [5.0, -20.0])
def test_stage2_limb_slip_is_named_with_its_size(family, deg):
    k = FAMILIES.index(family)
    pid = f"M-{(9, 12, 14, 18, 21)[k]}"  # zenith 60° or 120°: inside the azimuth band
    cal, named = _solve_with(family, 430 + k, pid, OperatorSlip("limb", deg))
    _assert_named(cal, named, pid, "azimuth misfit")
    msg = [f for f in cal.gate_failures if f.positions == (pid,)][0].message
    seen = float(msg.split("azimuth misfit ")[1].split("°")[0])
    assert abs(seen - abs(deg)) < 0.5


@pytest.mark.parametrize("family", FAMILIES)
def test_clean_sessions_raise_no_misplaced_flags(family):
    for seed in (440, 441, 442):
        session, _ = simulate_session(seed, family=family)
        cal = solve(session)
        assert [f.message for f in cal.gate_failures] == [], (family, seed)
        assert not cal.fit.excluded


def test_two_slips_are_both_named_and_nothing_else():
    slips = {"A0-2": OperatorSlip("zenith", 25.0), "A2-5": OperatorSlip("toolface", 45.0)}
    session, _ = simulate_session(450, family="large-offset", slips=slips)
    cal = solve(session)
    named = sorted(p for f in cal.gate_failures for p in f.positions)
    assert named == ["A0-2", "A2-5"]


def test_fitted_stand_errors_match_the_rough_stand():
    """The levelling and the marks' 90° are fitted, not absorbed into the probe's coefficients.

    The fit holds the stand's terms within what the stand profile states (accel.py), so the
    lab states this stand as what it is: ten times the default's levelling and marks. One
    sweep axis serves planes 1 and 2, so both show its tilt."""
    from app.core.simulate import Bench
    from app.core.solver import SolveOptions
    from app.core.stand import default_profile

    rough = default_profile().scaled(
        {"level_horizontal_deg": 10.0, "level_sweep_deg": 10.0, "toolface_mark_deg": 10.0}, name="rough stand"
    )
    bench = Bench.random(460, "rough-stand")
    session, _ = simulate_session(460, bench=bench)
    cal = solve(session, SolveOptions(stand_profile=rough))
    st = cal.method.stand_errors
    true_90 = bench.stand.mark180_deg - bench.stand.mark90_deg
    assert st.toolface_marks_90_error_deg == pytest.approx(true_90, abs=0.01)
    assert st.plane_level_deg[0] == pytest.approx(-bench.stand.level_horizontal_deg, abs=0.01)
    assert st.plane_level_deg[1] == pytest.approx(bench.stand.level_sweep_deg, abs=0.01)
    assert st.plane_level_deg[2] == pytest.approx(bench.stand.level_sweep_deg, abs=0.01)
    assert cal.to_json()["method"]["stand_errors_fitted"]["plane_level_deg"] == list(st.plane_level_deg)
