"""The simulator families: each spans the error it is named for, seeded and reproducible."""

import numpy as np
import pytest

from app.cli import main
from app.core import angles as ang
from app.core.families import FAMILIES
from app.core.session import read_session
from app.core.simulate import Bench, simulate_session


def _samples(session):
    return np.concatenate([p.samples for p in session.positions])


@pytest.mark.parametrize("family", FAMILIES)
def test_a_family_is_reproducible_from_its_seed(family):
    a, _ = simulate_session(7, family=family)
    b, _ = simulate_session(7, family=family)
    c, _ = simulate_session(8, family=family)
    assert np.array_equal(_samples(a), _samples(b))
    assert not np.array_equal(_samples(a), _samples(c))
    assert a.extra["simulated"] == ({"seed": 7} if family == "standard" else {"seed": 7, "family": family})


def test_families_differ_from_each_other_for_one_seed():
    raws = {f: _samples(simulate_session(3, family=f)[0])[:, :6] for f in FAMILIES}
    for i, f in enumerate(FAMILIES):
        for g in FAMILIES[i + 1 :]:
            assert not np.allclose(raws[f], raws[g]), (f, g)


def test_large_offset_family_reaches_a_quarter_of_the_field_and_2_degrees():
    mag_off, acc_off, scale_spread, tilt = [], [], [], []
    for seed in range(20):
        p = Bench.random(seed, "large-offset").probe
        mag_off.append(np.abs(p.mag.bias) / p.mag.scale)
        acc_off.append(np.abs(p.accel.bias) / p.accel.scale)
        scale_spread.append(np.ptp(p.mag.scale) / p.mag.scale.mean())
        tilt.append(np.degrees(np.arccos(np.clip(np.diag(p.mag.axes), -1, 1))))
    mag_off, acc_off, tilt = np.array(mag_off), np.array(acc_off), np.array(tilt)
    assert mag_off.max() <= 0.25 * 1.06 and mag_off.max() > 0.2  # 25 % of the field (scale ±5 %)
    assert acc_off.max() <= 0.05 * 1.06 and acc_off.max() > 0.04
    assert max(scale_spread) <= 0.10 and max(scale_spread) > 0.06
    assert tilt.max() <= 2.0 + 1e-9 and tilt.min() >= 0.5 - 1e-9


def test_nonlinear_family_bends_before_and_after_the_axes_mix_with_coupling():
    t = Bench.random(4, "nonlinear").probe.accel
    assert t.pre_nl_pos is not None and t.coupling is not None and np.abs(t.coupling).max() <= 3e-4
    # different highest order in the two half-spaces of every axis
    top = lambda c: [max([k for k, v in zip((2, 3, 4, 5), row, strict=True) if v != 0], default=0) for row in c]  # noqa: E731
    assert all(a != b for a, b in zip(top(t.nl_pos), top(t.nl_neg), strict=True))
    assert all(a != b for a, b in zip(top(t.pre_nl_pos), top(t.pre_nl_neg), strict=True))
    assert 0.001 < t.nonlinearity_max() < 0.01


def test_rough_stand_family_has_larger_levelling_and_mark_errors():
    std = [Bench.random(s).stand for s in range(30)]
    rough = [Bench.random(s, "rough-stand").stand for s in range(30)]
    spread = lambda st, k: np.std([getattr(x, k) for x in st])  # noqa: E731
    for k in ("level_horizontal_deg", "level_sweep_deg", "mark90_deg"):
        assert spread(rough, k) > 4 * spread(std, k), k


def test_drifting_family_warms_the_board_and_moves_the_field():
    b = Bench.random(5, "drifting")
    session, _ = simulate_session(5, bench=b)
    temp = np.concatenate([p.samples[:, 6] for p in session.positions])
    assert 4.0 < temp.max() - temp.min() < 9.0
    assert b.probe.accel.tempco_scale is not None and b.probe.mag.tempco_scale is not None
    dec0 = np.degrees(np.arctan2(*b.field.b_ned(0.0)[[1, 0]]))
    dec1 = np.degrees(np.arctan2(*b.field.b_ned(3600.0)[[1, 0]]))
    assert 0.08 < abs(dec1 - dec0) < 0.35


def test_standard_family_is_the_default_and_unchanged_in_kind():
    a, truth = simulate_session(11)
    b, _ = simulate_session(11, family="standard")
    assert np.array_equal(_samples(a), _samples(b))
    assert np.abs(truth.probe.mag.bias).max() <= 800 and truth.stand.operator_deg == 2.0
    inc = ang.inclination(np.array([truth.attitudes["A0-0"][0].T @ [0, 0, 1.0]]))
    assert abs(inc[0] - 90) < 0.05


def test_unknown_family_is_refused_with_the_known_ones():
    with pytest.raises(ValueError, match="large-offset"):
        Bench.random(1, "no-such")


def test_simulate_command_writes_the_family(tmp_path, capsys):
    out = tmp_path / "s.json"
    assert main(["simulate", "-o", str(out), "--seed", "3", "--family", "large-offset"]) == 0
    s = read_session(out)
    assert s.extra["simulated"]["family"] == "large-offset"
    assert "family large-offset" in capsys.readouterr().out
    assert main(["simulate", "-o", str(out), "--family", "bogus"]) == 2  # a usage error: a status, in-process too
    assert "bogus" in capsys.readouterr().err
