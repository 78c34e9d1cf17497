import numpy as np
import pytest

from app.core import angles as ang


def test_worked_vector_60_30_45():
    g, b = ang.vectors_from_angles(60, 30, 45, 72)
    np.testing.assert_allclose(g, [-0.612372, -0.612372, 0.5], atol=1e-6)
    np.testing.assert_allclose(b, [-0.378530, -0.597038, 0.707291], atol=1e-6)
    i, a, t = ang.angles(g, b)
    assert i == pytest.approx(60) and a == pytest.approx(30) and t == pytest.approx(45)


def test_worked_vector_horizontal_north():
    g, b = ang.vectors_from_angles(90, 0, 90, 72)
    np.testing.assert_allclose(g, [-1, 0, 0], atol=1e-12)
    np.testing.assert_allclose(b, [-0.951057, 0, 0.309017], atol=1e-6)
    i, a, t = ang.angles(g, b)
    assert (i, a, t) == (pytest.approx(90), pytest.approx(0, abs=1e-9), pytest.approx(90))


def test_random_round_trip():
    rng = np.random.default_rng(7)
    inc = rng.uniform(0.5, 179.5, 2000)
    az = rng.uniform(0, 360, 2000)
    tf = rng.uniform(0, 360, 2000)
    dip = rng.uniform(-85, 85, 2000)
    c = ang.tool_to_ned(inc, az, tf)
    # a proper rotation
    np.testing.assert_allclose(np.einsum("nji,njk->nik", c, c), np.broadcast_to(np.eye(3), c.shape), atol=1e-12)
    np.testing.assert_allclose(np.linalg.det(c), 1.0, atol=1e-12)
    g, b = ang.vectors_from_angles(inc, az, tf, dip)
    i2, a2, t2 = ang.angles(3.7 * g, 0.4 * b)  # lengths do not matter
    np.testing.assert_allclose(i2, inc, atol=1e-9)
    np.testing.assert_allclose(ang.wrap180(a2 - az), 0, atol=1e-7)
    np.testing.assert_allclose(ang.wrap180(t2 - tf), 0, atol=1e-7)


def test_vertical_leaves_azimuth_and_toolface_undefined():
    g, b = ang.vectors_from_angles([0.0, 180.0, 5.0], 30, 40)
    i, a, t = ang.angles(g, b)
    assert np.isnan(a[:2]).all() and np.isnan(t[:2]).all()
    assert np.isfinite(a[2]) and np.isfinite(t[2])


def test_gravity_formula_of_conventions():
    g, _ = ang.vectors_from_angles(37.0, 200.0, 123.0)
    si, st, ct = np.sin(np.radians(37)), np.sin(np.radians(123)), np.cos(np.radians(123))
    np.testing.assert_allclose(g, [-si * st, -si * ct, np.cos(np.radians(37))], atol=1e-12)


def test_dip_seen_by_the_probe():
    g, b = ang.vectors_from_angles(47, 123, 321, 68.5)
    assert float(ang.dip(g, b)) == pytest.approx(68.5)
