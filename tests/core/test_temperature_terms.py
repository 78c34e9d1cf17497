"""Temperature terms (model.py): fitted on a warming probe, applied with and without temp_c,
and calibration files from before them still load and apply."""

from __future__ import annotations

import contextlib
import csv
import dataclasses
import io
import json

import numpy as np
import pytest

from app.cli import main
from app.core.calibration import Calibration
from app.core.model import Layout, TriadModel, apply_batch
from app.core.probe_model import load_profile
from app.core.simulate import Bench, simulate_session
from app.core.solver import SolveOptions, lsq, solve, uncertainty
from app.core.solver.accel import steps
from app.core.solver.jacobian import model_jacobian

#: a drifting-family probe whose board warms by 6 °C over the session; both triads keep the terms
WARM_SEED = 104


@pytest.fixture(scope="module")
def warming():
    bench = Bench.random(WARM_SEED, "drifting")
    session, _ = simulate_session(WARM_SEED, bench=bench)
    return bench, session, solve(session)


def _sd(cal: Calibration, name: str) -> float:
    b = cal.uncertainty
    assert b is not None
    i = b.parameters.index(name)
    return float(np.sqrt(b.covariance[i, i]))


def test_a_warming_probe_gets_temperature_terms_that_recover_the_simulators_coefficients(warming):
    bench, _, cal = warming
    assert (cal.accel.layout.temperature, cal.mag.layout.temperature) == ("bias+scale", "bias+scale")
    assert cal.method.magnetometer.temperature == "bias+scale"
    for triad, model, truth in (
        ("accelerometer", cal.accel, bench.probe.accel),
        ("magnetometer", cal.mag, bench.probe.mag),
    ):
        for k, a in enumerate("xyz"):
            sd_b = _sd(cal, f"{triad}.bias_per_c.{a}")
            sd_s = _sd(cal, f"{triad}.scale_per_c.{a}")
            assert abs(model.bias_per_c[k] - truth.tempco[k]) <= 2.5 * sd_b, (triad, a)
            assert abs(model.scale_per_c[k] - truth.tempco_scale[k]) <= 2.5 * sd_s, (triad, a)
    # the magnetometer's bias coefficients of this probe (±1.7 counts/°C on x and y) are found, not zero
    for k in range(2):
        assert abs(cal.mag.bias_per_c[k] - bench.probe.mag.tempco[k]) < 0.5 * abs(bench.probe.mag.tempco[k])
    # the reference is the calibration positions' mean board temperature
    assert cal.reference_temperature_c == pytest.approx(
        np.mean([p.samples[:, 6].mean() for p in warming[1].positions if p.stage != "verification"]), abs=0.01
    )


def test_no_terms_where_the_board_barely_warms_or_its_sensors_do_not_drift():
    session, _ = simulate_session(3)  # standard family: 1.5 °C warm-up, ~1.2 °C over the positions
    cal = solve(session)
    assert not cal.temperature_terms
    assert not cal.method.selection.temperature  # not even tried
    bench = Bench.random(WARM_SEED, "drifting")
    for t in (bench.probe.accel, bench.probe.mag):  # the same warming, sensors without a coefficient
        t.tempco, t.tempco_scale = np.zeros(3), None
    session, _ = simulate_session(WARM_SEED, bench=bench)
    cal = solve(session)
    assert not cal.temperature_terms
    tried = [t for _, t in cal.method.selection.temperature if t.p_value is not None]
    assert len(tried) == 2 and all(t.p_value > 1e-3 for t in tried)


def test_the_temperature_terms_correct_frames_at_their_board_temperature(warming):
    from app.core import angles as ang
    from app.core.simulate import random_attitudes

    bench, _, cal = warming
    att = random_attitudes(np.random.default_rng(5), 40)
    raw, temp, gt, bt = [], [], [], []
    for k, c in enumerate(att):
        t = 3600.0 + 60.0 * k  # later than the session: the board is warmer than at most positions
        w = bench.capture(c, t)
        raw.append(w[:, :6].mean(0))
        temp.append(float(w[:, 6].mean()))
        g, b = bench.true_vectors(c, t)
        gt.append(g)
        bt.append(b)
    raw_a = np.array(raw)
    _, a0, _ = ang.angles(np.array(gt), np.array(bt))
    rms = {}
    for key, tc in (("at temperature", np.array(temp)), ("at the reference", None)):
        _, a, _ = cal.angles(raw_a, tc)
        rms[key] = float(np.sqrt(np.nanmean(ang.wrap180(a - a0) ** 2)))
    # at its temperature the azimuth is closer to the truth than with the frame taken at the
    # reference (measured: 0.031° against 0.049° RMS)
    assert rms["at temperature"] < 0.8 * rms["at the reference"], rms
    # no temperature (NaN) is the reference temperature: the same as none given
    np.testing.assert_array_equal(cal.vectors(raw_a[:1], np.nan)[0], cal.vectors(raw_a[:1])[0])
    np.testing.assert_allclose(cal.vectors(raw_a[:1], cal.reference_temperature_c)[1], cal.vectors(raw_a[:1])[1])


def _apply(cal_path, frames_path) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main(["apply", str(cal_path), str(frames_path), "--uncertainty"])
    return code, out.getvalue(), err.getvalue()


def test_apply_uses_temp_c_and_takes_empty_cells_at_the_reference_saying_so_once(warming, tmp_path):
    bench, session, cal = warming
    path = tmp_path / "calibration.json"
    path.write_text(json.dumps(cal.to_json()))
    ver = [p for p in session.positions if p.stage != "verification"][-6:]
    means = [p.samples[:, :7].mean(0) for p in ver]
    frames = tmp_path / "frames.csv"
    rows = ["ax,ay,az,fx,fy,fz,temp_c"] + [",".join(f"{x:.3f}" for x in m[:6]) + f",{m[6]:.2f}" for m in means]
    rows += [",".join(f"{x:.3f}" for x in m[:6]) + "," for m in means]  # the same frames, temp_c empty
    frames.write_text("\n".join(rows) + "\n")
    code, out, err = _apply(path, frames)
    assert code == 0, err
    got = [[float(v) for v in r.values()] for r in csv.DictReader(io.StringIO(out))]
    assert len(got) == 12
    with_t, without = np.array(got[:6]), np.array(got[6:])
    raw = np.array([np.round(m[:6], 3) for m in means])
    inc, az, tf = cal.angles(raw, np.round([m[6] for m in means], 2))
    np.testing.assert_allclose(with_t[:, 0], np.round(inc, 4), atol=1.5e-4)
    inc0, az0, _ = cal.angles(raw)
    np.testing.assert_allclose(without[:, 0], np.round(inc0, 4), atol=1.5e-4)
    np.testing.assert_allclose(without[:, 1], np.round(az0, 4), atol=1.5e-4)
    assert np.max(np.abs(with_t[:, 1] - without[:, 1])) > 1e-3  # the correction is there
    # a frame without a temperature states the larger uncertainty (the drift left uncorrected)
    assert np.all(without[:, 4] > with_t[:, 4])
    notes = [line for line in err.splitlines() if "no temp_c" in line]
    assert len(notes) == 1 and "6 of 12 frames" in notes[0] and f"{cal.reference_temperature_c:.2f} °C" in notes[0]


def test_a_calibration_file_from_before_the_temperature_terms_loads_and_applies(tmp_path):
    session, _ = simulate_session(2)
    cal = solve(session)
    doc = cal.to_json()
    # what a file of the previous version holds: no temperature model anywhere
    for triad in ("accelerometer", "magnetometer"):
        assert "temperature" not in doc[triad]
        del doc["method"][triad]["temperature"]
    del doc["uncertainty"]["temperature_bias_variance"]
    path = tmp_path / "old.json"
    path.write_text(json.dumps(doc))
    old = Calibration.from_json(json.loads(path.read_text()), str(path))
    assert not old.temperature_terms and old.method.accelerometer.temperature == "none"
    raw = session.positions[30].samples[:, :6].mean(0)
    np.testing.assert_array_equal(old.angles(raw, 35.0), cal.angles(raw))
    frames = tmp_path / "frames.csv"
    frames.write_text("ax,ay,az,fx,fy,fz,temp_c\n" + ",".join(f"{x:.3f}" for x in raw) + ",\n")
    code, out, err = _apply(path, frames)
    assert code == 0 and "no temp_c" not in err and len(out.splitlines()) == 2


def test_a_temperature_section_round_trips_and_a_malformed_one_is_named(warming, tmp_path):
    _, _, cal = warming
    doc = json.loads(json.dumps(cal.to_json()))
    back = Calibration.from_json(doc)
    raw = np.array([[100.0, -16000.0, 300.0, 9000.0, 5000.0, 15000.0]])
    for temp in (None, 20.0, 31.5):
        np.testing.assert_array_equal(back.angles(raw, temp), cal.angles(raw, temp))
    doc["magnetometer"]["temperature"]["bias_per_c"] = [1.0, None, 2.0]
    from app.core.errors import SessionError

    with pytest.raises(SessionError, match=r"magnetometer\.temperature\.bias_per_c\[1\]"):
        Calibration.from_json(doc, "cal.json")


@pytest.mark.parametrize("form", ["bias", "bias+scale"])
def test_the_analytic_jacobian_carries_the_temperature_terms(form):
    rng = np.random.default_rng(1)
    lay = Layout("own-sign", 3, form)
    p = np.zeros(lay.n_params)
    p[0:3], p[3:6], p[6:12] = rng.normal(0, 300, 3), 16000 * (1 + rng.normal(0, 0.03, 3)), rng.normal(0, 0.01, 6)
    k0 = 12 + 3 * lay.n_terms  # the temperature coefficients follow the nonlinearity's
    p[12:k0] = rng.normal(0, 0.01, k0 - 12)
    p[k0 : k0 + 3] = rng.normal(0, 0.5, 3)  # counts/°C
    if form == "bias+scale":
        p[k0 + 3 :] = rng.normal(0, 3e-5, 3)
    raw = rng.normal(0, 16000, (20, 3))
    dt = rng.uniform(-4, 4, 20)
    v, jac = model_jacobian(p, raw, lay, dt)
    np.testing.assert_allclose(v, apply_batch(p, raw, lay, dt)[0], atol=1e-12)
    fd = lsq.jacobian(lambda q: apply_batch(q, raw, lay, dt).reshape(len(q), -1), p, steps(lay, p))
    np.testing.assert_allclose(jac.reshape(-1, lay.n_params), fd, rtol=1e-4, atol=2e-7)
    # the budget names them, after the nonlinearity's
    names = uncertainty.parameter_names(lay, Layout())
    assert names[lay.n_params - 3 :][:3] == [
        f"accelerometer.{'scale' if form == 'bias+scale' else 'bias'}_per_c.{a}" for a in "xyz"
    ]
    assert TriadModel(lay, p, reference_c=20.0).bias_per_c.tolist() == p[k0 : k0 + 3].tolist()


@pytest.mark.parametrize("lang", ["en", "ru"])
def test_the_certificate_lists_the_temperature_coefficients_and_their_reference(warming, lang):
    from app.report.sections import _triad_table
    from app.report.strings import STRINGS

    _, _, cal = warming
    s = STRINGS[lang]
    html = _triad_table(cal.mag, "magnetometer", s)
    assert s["bias_per_c_short"] in html and s["scale_per_c_short"] in html
    assert f"{cal.mag.bias_per_c[0]:+.3f}" in html and f"{cal.mag.scale_per_c[1] * 1e6:+.1f}" in html
    assert f"{cal.mag.reference_c:.2f} °C" in html
    session, _ = simulate_session(2)
    plain = _triad_table(solve(session).mag, "magnetometer", s)  # no terms: no such rows
    assert s["bias_per_c_short"] not in plain


def _codes(cal: Calibration) -> list[str]:
    return [n.code for n in cal.notices if n.code.startswith("temperature_range")]


def test_a_warming_beyond_the_limit_is_no_warning_where_both_triads_model_it():
    session, _ = simulate_session(WARM_SEED, verification=True, family="drifting")
    cal = solve(session)
    assert cal.temperature is not None and cal.temperature.range_c > 5.0  # beyond the default 5 °C
    assert cal.accel.layout.n_temp and cal.mag.layout.n_temp
    assert _codes(cal) == []


def test_a_warming_no_triad_models_is_still_a_warning():
    """The same swing on a probe with no temperature coefficient: without the probe model's
    prior no term is kept, and the session's range beyond the limit is said. Held by the
    prior, a term kept at its looser level (select.TEMPERATURE_P_PRIOR) stays within the
    class's spread, and the warning names the triad that has none."""
    session, _ = simulate_session(7)
    for k, p in enumerate(session.positions):
        for row in p.samples:
            row[6] += 6.0 * k / (len(session.positions) - 1)  # the board reads 6 °C warmer by the end
    shipped = load_profile("SIM-33")
    cal = solve(session, SolveOptions(probe_profile=dataclasses.replace(shipped, temperature=None)))
    assert not cal.accel.layout.n_temp and not cal.mag.layout.n_temp
    assert _codes(cal) == ["temperature_range"]
    assert "may carry a drift" in cal.warnings[[n.code for n in cal.notices].index("temperature_range")]
    held = solve(session)
    assert held.method.probe_model.temperature is not None
    bare = [name for name, m in (("accelerometer", held.accel), ("magnetometer", held.mag)) if not m.layout.n_temp]
    assert bare  # measured: the magnetometer keeps a term (p = 0.002), the accelerometer none (p = 0.49)
    assert _codes(held) == ["temperature_range" if len(bare) == 2 else f"temperature_range_{bare[0]}"]
    for name, m in (("accelerometer", held.accel), ("magnetometer", held.mag)):
        if m.layout.n_temp:
            spread = shipped.temperature[name]
            assert np.all(np.abs(m.scale_per_c) < spread.scale_ppm_per_c * 1e-6), (name, m.scale_per_c)
            assert np.all(np.abs(m.bias_per_c) < spread.bias_ppm_per_c * 1e-6 * np.abs(m.scale)), (name, m.bias_per_c)
