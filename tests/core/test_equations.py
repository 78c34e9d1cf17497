"""Each equation of method.md, checked on numbers worked by hand."""

import numpy as np
import pytest

from app.core.model import Layout, TriadModel, apply_batch, basis
from app.core.solver import gradient as gd
from app.core.solver.data import PLANE_AXES


def test_eq2_normalised_projections_with_unit_diagonal():
    # bias (10, 20, 30), scale (100, 200, 400), g0..g5 = 0.01 … 0.06
    p = np.array([10, 20, 30, 100, 200, 400, 0.01, 0.02, 0.03, 0.04, 0.05, 0.06], float)
    raw = np.array([[110.0, 420.0, 830.0]])  # u = (1, 2, 2)
    v = apply_batch(p, raw, Layout())[0, 0]
    assert v == pytest.approx([1 + 0.01 * 2 + 0.02 * 2, 0.03 * 1 + 2 + 0.04 * 2, 0.05 * 1 + 0.06 * 2 + 2])


def test_eq5_printed_form_switches_x_on_y_and_y_z_on_x():
    lay = Layout("paper", 2)  # terms v^k·H(±w) for k = 0, 1, 2
    v = np.array([[0.5, -0.25, 0.8]])
    b = basis(v, lay)[0]  # (3 axes, 6 terms)
    # x switches on sign(y) < 0: only the H(−w) terms are live
    assert b[0] == pytest.approx([0, 1, 0, 0.5, 0, 0.25])
    # y and z switch on sign(x) > 0: only the H(+w) terms
    assert b[1] == pytest.approx([1, 0, -0.25, 0, 0.0625, 0])
    assert b[2] == pytest.approx([1, 0, 0.8, 0, 0.64, 0])


def test_eq5_well_posed_forms_leave_out_what_duplicates_bias_and_scale():
    own = Layout("own-sign", 3)
    assert own.term_names == ["|v|", "v^2·H(+v)", "v^2·H(-v)", "v^3·H(+v)", "v^3·H(-v)"]
    b = basis(np.array([[0.5, -0.5, 0.0]]), own)[0]
    assert b[0] == pytest.approx([0.5, 0.25, 0, 0.125, 0])
    assert b[1] == pytest.approx([0.5, 0, 0.25, 0, -0.125])
    assert b[2] == pytest.approx([0, 0, 0, 0, 0])
    # the printed form keeps only the jumps of k = 0 and 1 (sgn, v·sgn) and k ≥ 2
    assert Layout("printed", 2).term_names[:2] == ["sgn(w)", "v·sgn(w)"]
    # the blend is continuous across the switching plane where the printed form jumps
    eps = 1e-6
    for form, continuous in (("printed", False), ("blend", True)):
        lay = Layout(form, 2)
        m = TriadModel(lay, np.r_[np.zeros(3), np.ones(3), np.zeros(6), np.full(3 * lay.n_terms, 1e-3)])
        jump = m.apply(np.array([[0.5, eps, 0.3]]))[0, 0] - m.apply(np.array([[0.5, -eps, 0.3]]))[0, 0]
        assert (abs(jump) < 1e-6) == continuous


class _D:
    """A minimal stage-1 data set for the criteria."""

    def __init__(self, v):
        self.ra = v
        self.plane = np.repeat([0, 1, 2], 8)
        self.is_a = np.ones(24, bool)


def _circle_points():
    t = np.radians(np.arange(0, 360, 45))
    pts = []
    for (ia, ib), _ic in PLANE_AXES.values():
        for a in t:
            v = np.zeros(3)
            v[ia], v[ib] = np.cos(a), np.sin(a)
            pts.append(v)
    return np.array(pts)


def test_eq1_and_eq3_4_vanish_on_ideal_planes_and_see_each_condition():
    ideal = _D(_circle_points())
    unit = np.r_[np.zeros(3), np.ones(3), np.zeros(6)]
    assert gd._fs(unit[None], ideal)[0] == pytest.approx(0, abs=1e-12)
    assert gd._f0(unit[None], ideal, Layout(), 0.5)[0] == pytest.approx(0, abs=1e-12)
    # plane 2 (typo corrected): the in-plane pair is y, z and x is perpendicular
    pts = _circle_points()
    pts[16:, 0] = 0.1
    f = gd._f0(unit[None], _D(pts), Layout(), 0.5)[0]
    assert f == pytest.approx(8 * 0.5 * 0.1**2)
    pts = _circle_points()
    pts[16:, 1:] *= 1.1
    f = gd._f0(unit[None], _D(pts), Layout(), 0.5)[0]
    assert f == pytest.approx(8 * 0.5 * (1.21 - 1))


def test_eq6_azimuth_misfit_with_offset():
    from app.core import angles as ang

    inc, az, tf = np.array([60.0, 90.0]), np.array([45.0, 135.0]), np.array([10.0, 200.0])
    g, b = ang.vectors_from_angles(inc, az + 1.5, tf, 70.0)  # the stand is 1.5° off north

    class D:  # two stage-2 positions, as data.SolveData has them for eq. 6
        rm = b
        ref_az = az
        stage = np.array(["M", "M"])
        plane = np.array([-1, -1])
        nominal = np.column_stack([inc, az, tf])
        sweep_sign = None

    p = np.r_[np.zeros(3), np.ones(3), np.zeros(6), 0.0]
    band = np.ones(2, bool)
    assert gd._falpha(p[None], g, D, Layout(), band)[0] == pytest.approx(2 * 1.5**2)
    p[-1] = 1.5
    assert gd._falpha(p[None], g, D, Layout(), band)[0] == pytest.approx(0, abs=1e-12)
