import numpy as np
import pytest

from app.core import angles as ang
from app.core import plan


def test_plan_has_48_positions_in_order():
    p = plan.calibration_plan()
    assert [x.id for x in p[:8]] == [f"A0-{j}" for j in range(8)]
    assert [x.id for x in p[8:24]] == [f"A{k}-{j}" for k in (1, 2) for j in range(8)]
    assert [x.id for x in p[24:]] == [f"M-{k}" for k in range(24)]


@pytest.mark.parametrize(
    "k,att", [(0, (8, 45, 0)), (1, (8, 45, 90)), (2, (8, 135, 0)), (23, (120, 315, 90)), (8, (60, 45, 0))]
)
def test_stage2_order_zenith_then_azimuth_then_toolface(k, att):
    p = plan.stage2_position(k)
    assert (p.zenith_deg, p.azimuth_deg, p.toolface_deg) == att


def test_stage1_planes_keep_their_axis_perpendicular_to_gravity():
    for p in plan.calibration_plan()[:24]:
        g, _ = ang.vectors_from_angles(p.zenith_deg, p.azimuth_deg, p.toolface_deg)
        perp = {0: 2, 1: 1, 2: 0}[p.plane]
        assert abs(g[perp]) < 1e-12, p.id


def test_extreme_points_put_in_plane_axes_at_plus_minus_one():
    for plane, axes in ((0, (0, 1)), (1, (0, 2)), (2, (1, 2))):
        for j in (0, 2, 4, 6):
            p = plan.stage1_position(plane, j)
            g, _ = ang.vectors_from_angles(p.zenith_deg, p.azimuth_deg, p.toolface_deg)
            assert max(abs(g[axes[0]]), abs(g[axes[1]])) == pytest.approx(1.0)


def test_over_the_top_points_have_the_opposite_azimuth():
    p = plan.stage1_position(1, 6)
    assert (p.zenith_deg, p.azimuth_deg, p.toolface_deg) == (90.0, 225.0, 270.0)
    p = plan.stage1_position(2, 5)
    assert (p.zenith_deg, p.azimuth_deg, p.toolface_deg) == (135.0, 225.0, 0.0)


def test_verification_positions_are_not_calibration_positions():
    cal = {(p.zenith_deg, p.azimuth_deg, p.toolface_deg) for p in plan.calibration_plan()}
    ver = plan.verification_plan()
    assert ver and all((v.zenith_deg, v.azimuth_deg, v.toolface_deg) not in cal for v in ver)
    assert len({v.id for v in ver}) == len(ver)


def test_prompts_name_the_dials():
    assert "quadrant" in plan.prompt(plan.stage1_position(0, 3))
    assert "mark 180" in plan.prompt(plan.stage1_position(2, 1))
    assert "exactly 135" in plan.prompt(plan.stage2_position(2))
    assert np.isfinite(plan.stage1_position(1, 0).zenith_deg)
