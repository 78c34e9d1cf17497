"""The uncertainty budget: analytic Jacobians against finite differences, the stand errors'
sensitivities against the simulator's stand, the stand profile, and the budget on file."""

import copy
import dataclasses
import json

import numpy as np
import pytest

from app.core import angles as ang
from app.core.calibration import Calibration
from app.core.errors import SessionError
from app.core.model import Layout, apply_batch
from app.core.simulate import Bench, StandTruth, simulate_session
from app.core.solver import SolveOptions, accel, joint, lsq, mag, select, solve
from app.core.solver.data import prepare
from app.core.solver.jacobian import joint_jacobian, model_jacobian
from app.core.solver.params import N_STAND
from app.core.solver.select import Candidate
from app.core.solver.uncertainty import angle_jacobians, invert, nuisance
from app.core.stand import COMPONENTS, default_profile, load_profile

#: the stand's fitted terms held at zero: the residuals the analytic Jacobian describes
NO_STAND = np.zeros(N_STAND)


@pytest.fixture(scope="module")
def data():
    session, _ = simulate_session(31)
    # the budget is over the calibration's own terms: no field drift fitted here
    return dataclasses.replace(prepare(session), time_h=None)


def _params(layout: Layout, scale: float, seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    p = np.zeros(layout.n_params)
    p[:3] = rng.normal(0, 100, 3)
    p[3:6] = scale * (1 + rng.normal(0, 0.02, 3))
    p[6:12] = rng.normal(0, 0.01, 6)
    p[12:] = rng.normal(0, 0.003, layout.n_params - 12)
    return p


@pytest.mark.parametrize("form,degree", [("none", 0), ("own-sign", 4), ("printed", 3), ("blend", 3), ("paper", 2)])
def test_model_jacobian_matches_finite_differences(data, form, degree):
    lay = Layout(form, degree)
    p = _params(lay, 16000.0)
    v, jac = model_jacobian(p, data.ra, lay)
    np.testing.assert_allclose(v, apply_batch(p, data.ra, lay)[0], rtol=0, atol=1e-12)
    fd = lsq.jacobian(lambda q: apply_batch(q, data.ra, lay).reshape(len(q), -1), p, accel.steps(lay, p))
    assert np.abs(jac.reshape(-1, lay.n_params) - fd).max() <= 1e-5 * np.abs(fd).max()


@pytest.mark.parametrize(
    "fa,fm", [(("own-sign", 4), ("own-sign", 3)), (("blend", 3), ("printed", 3)), (("none", 0), ("none", 0))]
)
def test_joint_residual_jacobian_matches_finite_differences(data, fa, fm):
    ca, cm = Candidate(Layout(*fa), 0.01), Candidate(Layout(*fm), 0.03)
    xa = accel.split(select.fit_accel(data, ca, accel.initial_solution(data))[0], ca.layout)[0][0]
    g = apply_batch(xa, data.ra, ca.layout)[0]
    band, cd = mag.band_mask(g), np.cos(np.radians(70.0))
    xm, _, _ = select.fit_mag(data, g, cm, mag.initial(data, g, 70.0), band, cd)
    x = np.concatenate([xa, xm])
    jac, groups, pos = joint_jacobian(x, data, ca.layout, ca.ridge, cm.layout, cm.ridge, band, cd)
    step = np.concatenate([accel.steps(ca.layout, xa), mag.steps(cm.layout, xm)])
    fd = lsq.jacobian(lambda q: joint.residuals(q, data, ca, cm, band, cd, fixed_stand=NO_STAND), x, step)
    assert jac.shape == fd.shape and len(groups) == len(pos) == len(jac)
    if cm.layout.form == "printed":
        # a finite step across the hard half-space switch is a jump, not a derivative: leave
        # out the rows of positions whose switching axis lies within the step of zero
        bm = apply_batch(xm[:-2], data.rm, cm.layout)[0]
        near = np.flatnonzero(np.abs(bm[:, 0]) < 1e-3)
        keep = ~np.isin(pos, near)
    else:
        keep = np.ones(len(jac), bool)
    assert np.abs(jac[keep] - fd[keep]).max() <= 1e-5 * np.abs(fd).max()


def test_angle_jacobians_match_finite_differences(data):
    la, lm = Layout("own-sign", 3), Layout("own-sign", 2)
    pa, pm = _params(la, 16000.0, 1), _params(lm, 20000.0, 2)
    g, b = ang.vectors_from_angles(
        np.array([20.0, 85.0, 150.0]), np.array([10.0, 200.0, 300.0]), np.array([30.0, 100.0, 250.0]), 70.0
    )
    raw = np.concatenate([invert(pa, la, g), invert(pm, lm, b)], 1)
    aj = angle_jacobians(pa, la, pm, lm, raw)
    x = np.concatenate([pa, pm, [0.0, 70.0]])
    h = np.full(len(x), 1e-7)
    h[[0, 1, 2, len(pa), len(pa) + 1, len(pa) + 2]] = 1e-3
    h[[3, 4, 5]] = 1e-3
    h[[len(pa) + 3, len(pa) + 4, len(pa) + 5]] = 1e-3

    def angles_of(q):
        return np.stack(
            ang.angles(
                apply_batch(q[: len(pa)], raw[:, :3], la)[0],
                apply_batch(q[len(pa) : len(pa) + len(pm)], raw[:, 3:], lm)[0],
            ),
            1,
        )

    a0 = angles_of(x)
    for k in range(len(x) - 2):
        xk = x.copy()
        xk[k] += h[k]
        fd = ang.wrap180(angles_of(xk) - a0) / h[k]
        np.testing.assert_allclose(
            aj.jp[:, :, k], fd, rtol=1e-3, atol=1e-6 * max(1.0, np.abs(fd).max()), err_msg=str(k)
        )


def _pair(**stand_error):
    """Sessions from one seed without and with one stand error (same noise draws), reduced."""

    def make(**kw):
        bench = Bench.random(41)
        bench.stand = StandTruth(
            delta_alpha_deg=bench.stand.delta_alpha_deg, limb_noise_deg=0.0, quadrant_noise_deg=0.0, **kw
        )
        bench.field = dataclasses.replace(bench.field, dec_var_deg=0.0, dip_var_deg=0.0, total_var_nt=0.0)
        return dataclasses.replace(prepare(simulate_session(41, bench=bench)[0]), time_h=None)

    return make(), make(**stand_error)


@pytest.mark.parametrize(
    "error,key,rows",
    [
        ("level_horizontal_deg", "level_horizontal_deg", "perp"),
        ("level_sweep_deg", "level_sweep_deg", "perp"),
        ("level_sweep_deg", "level_sweep_deg", "azimuth"),
        ("mark90_deg", "toolface_mark_deg:common", "perp"),
        ("mark180_deg", "toolface_mark_deg:180", "perp"),
    ],
)
def test_stand_error_sensitivity_predicts_what_the_simulated_stand_does(error, key, rows):
    """Data made with stand error z move the residuals by −N·z at fixed coefficients."""
    d0, d1 = _pair(**{error: 0.02})
    ca, cm = Candidate(Layout("own-sign", 3), 0.01), Candidate(Layout("own-sign", 2), 0.01)
    xa = accel.split(select.fit_accel(d0, ca, accel.initial_solution(d0))[0], ca.layout)[0][0]
    g = apply_batch(xa, d0.ra, ca.layout)[0]
    band, cd = mag.band_mask(g), np.cos(np.radians(d0.dip_deg))
    xm, _, _ = select.fit_mag(d0, g, cm, mag.initial(d0, g, d0.dip_deg), band, cd)
    x = np.concatenate([xa, xm])
    _, groups, _ = joint_jacobian(x, d0, ca.layout, ca.ridge, cm.layout, cm.ridge, band, cd)
    dr = (
        joint.residuals(x[None], d1, ca, cm, band, cd, fixed_stand=NO_STAND)[0]
        - joint.residuals(x[None], d0, ca, cm, band, cd, fixed_stand=NO_STAND)[0]
    )
    n = nuisance(d0, groups, x, ca.layout, band, cd)[key][:, 0]
    sel = np.array(groups) == rows
    if error == "mark90_deg":
        sel &= np.isin(np.arange(len(groups)) - groups.index("perp"), np.flatnonzero(d0.plane[d0.is_a] == 1))
    pred = -n[sel] * 0.02
    assert np.abs(pred).max() > 1e-6, "this error must move these residuals"
    assert np.abs(dr[sel] - pred).max() <= 0.1 * np.abs(pred).max(), (dr[sel], pred)


def test_default_profile_has_every_component_and_a_lab_copy_overrides_it(tmp_path, monkeypatch):
    base = default_profile()
    assert set(base.components) == set(COMPONENTS)
    monkeypatch.setenv("INCLICAL_CONFIG_DIR", str(tmp_path))
    assert load_profile().u("limb_reading_deg") == base.u("limb_reading_deg")
    (tmp_path / "stand_profile.json").write_text(
        json.dumps(
            {
                "name": "Stand 2",
                "stand_certificate": "C-17/2026",
                "components": {"limb_reading_deg": {"value": 0.05, "distribution": "rectangular"}},
            }
        )
    )
    lab = load_profile()
    assert lab.name == "Stand 2" and lab.stand_certificate == "C-17/2026"
    assert lab.u("limb_reading_deg") == pytest.approx(0.05 / np.sqrt(3))
    assert lab.u("quadrant_deg") == base.u("quadrant_deg")


@pytest.mark.parametrize(
    "doc,where",
    [
        ("{not json", "line 1"),
        ({"components": {"limb_reading_deg": {"value": -1}}}, "components.limb_reading_deg.value"),
        (
            {"components": {"limb_reading_deg": {"value": 0.1, "distribution": "triangular"}}},
            "components.limb_reading_deg.distribution",
        ),
        ({"components": {"limb_readings": {"value": 0.1}}}, "components.limb_readings"),
        ({"stand_certificate": 17}, "stand_certificate"),
        ({"format": "something.else"}, "format"),
    ],
)
def test_malformed_lab_profile_is_an_error_naming_file_and_field(tmp_path, monkeypatch, doc, where):
    monkeypatch.setenv("INCLICAL_CONFIG_DIR", str(tmp_path))
    f = tmp_path / "stand_profile.json"
    f.write_text(doc if isinstance(doc, str) else json.dumps(doc))
    with pytest.raises(SessionError) as e:
        load_profile()
    assert e.value.file == str(f) and e.value.path == where


@pytest.fixture(scope="module")
def solved():
    session, truth = simulate_session(33, verification=True)
    return session, solve(session)


def test_budget_lists_each_component_with_value_and_how_it_entered(solved):
    _, cal = solved
    u = cal.to_json()["uncertainty"]
    keys = [c["key"] for c in u["components"]]
    assert keys[:3] == ["fit", "reading_noise", "model_choice"] and set(keys[3:]) == set(COMPONENTS)
    prof = default_profile()
    for c in u["components"]:
        assert c["type"] in ("A", "B") and c["entered"]
        assert all(v >= 0 for v in c["contribution_deg"].values())
        if c["key"] in COMPONENTS:  # the stand profile's: its value as the profile states it
            assert c["type"] == "B" and c["value"] == prof.components[c["key"]].value
        elif c["key"] == "model_choice":  # evaluated from the candidates' fits, not stated
            assert c["type"] == "B" and c["value"] is None and c["standard_uncertainty"] >= 0
    assert u["coverage_factor"] == 2.0
    # azimuth uncertainty grows towards vertical; the expanded U is reported per zenith
    by = {r["zenith_deg"]: r for r in u["by_zenith"]}
    assert by[10.0]["U_azimuth_deg"] > 1.1 * by[90.0]["U_azimuth_deg"]
    assert by[170.0]["U_toolface_deg"] > 2 * by[90.0]["U_toolface_deg"]


def test_worse_stand_profile_gives_a_larger_stated_uncertainty(solved):
    """One estimator under two profiles: the coupled refinement is kept where held-out
    positions prefer it, and the profile's prior moves that choice (on this probe the
    default profile keeps the two-step solution, the worse one the coupled), so both
    solves take the coupled step here."""
    session, _ = solved
    cal = solve(session, SolveOptions(coupled=True))
    worse = default_profile().scaled({"level_sweep_deg": 5, "level_horizontal_deg": 5, "limb_reading_deg": 5})
    cal_w = solve(session, SolveOptions(stand_profile=worse, coupled=True))
    for k in ("zenith_deg", "azimuth_deg", "toolface_deg"):
        assert cal_w.uncertainty.summary[k]["U_rms"] > 1.2 * cal.uncertainty.summary[k]["U_rms"]


def test_budget_round_trips_through_the_file_and_gives_the_same_uncertainty(solved):
    session, cal = solved
    raw = session.means()
    back = Calibration.from_json(json.loads(json.dumps(cal.to_json())))
    u0, u1 = cal.angle_uncertainty(raw[:, :6]), back.angle_uncertainty(raw[:, :6])
    np.testing.assert_allclose(np.nan_to_num(u1), np.nan_to_num(u0), rtol=1e-4)
    assert np.isnan(u0).sum() == np.isnan(u1).sum()


def test_verification_rows_carry_the_expanded_uncertainty_of_reading_and_error(solved):
    _, cal = solved
    assert cal.verification
    for v in cal.verification:
        assert v.u_zenith_deg > 0 and v.u_toolface_deg > 0
        # the error's U adds the quadrant (zenith), the limb and Δα (azimuth) to the reading's
        assert v.u_zenith_error_deg > v.u_zenith_deg
        if v.azimuth_error_deg is not None:
            assert v.u_azimuth_error_deg > v.u_azimuth_deg


@pytest.mark.parametrize(
    "key,bad,where",
    [
        ("covariance", [[1.0]], "uncertainty.covariance"),
        ("parameters", "x", "uncertainty.parameters"),
        ("azimuth_direct_variance_deg2", -1.0, "uncertainty.azimuth_direct_variance_deg2"),
    ],
)
def test_malformed_budget_in_a_calibration_file_names_the_field(solved, key, bad, where):
    _, cal = solved
    doc = json.loads(json.dumps(cal.to_json()))
    doc["uncertainty"][key] = bad
    with pytest.raises(SessionError) as e:
        Calibration.from_json(doc, "cal.json")
    assert e.value.path == where and e.value.file == "cal.json"


def _solve_capturing_budget_inputs(session, monkeypatch, **opts):
    """Solve and keep the arguments the solver gave uncertainty.build (its optimum and data)."""
    from app.core.solver import uncertainty

    seen = []
    real = uncertainty.build

    def spy(*args, **kw):
        seen.append((args, kw))
        return real(*args, **kw)

    monkeypatch.setattr(uncertainty, "build", spy)
    cal = solve(session, SolveOptions(**opts))
    return cal, seen[-1]


def _limb_session(seed: int):
    bench = Bench.random(seed)
    bench.stand = dataclasses.replace(bench.stand, limb_noise_deg=0.0)
    return simulate_session(seed, bench=bench)[0]


def _coupled_fit(d, ca, cm):
    """The solver's stages for fixed models: two-step, then the coupled refinement."""
    xa = select.fit_accel(d, ca, accel.initial_solution(d))[0]
    g = apply_batch(accel.split(xa, ca.layout)[0], d.ra, ca.layout)[0]
    band, cd = mag.band_mask(g), np.cos(np.radians(d.dip_deg))
    xm = select.fit_mag(d, g, cm, mag.initial(d, g, d.dip_deg), band, cd)[0]
    xa, xm, _, _ = joint.fit(d, ca, cm, xa, xm, band, cd)
    return joint.core_vector(ca, cm, xa, xm), joint.fixed_terms(ca, cm, xa, xm), band, cd


def test_budget_response_to_limb_errors_predicts_a_re_fit():
    """Limb readings off by z move the coupled solution as the budget's estimator says:
    re-fitting the session with its limb references shifted changes toolface, zenith and
    azimuth as −E·Δr predicts (E with the residuals' curvature; see estimator)."""
    from app.core.solver import uncertainty

    session = _limb_session(102)
    shifted = copy.deepcopy(session)
    rng = np.random.default_rng(5)
    for p in shifted.positions:
        if p.stage != "verification":
            p.reference["azimuth_deg"] += rng.normal(0, 0.003)
    d0, d1 = (dataclasses.replace(prepare(s), time_h=None) for s in (session, shifted))
    # the models the solver picks for this session
    ca, cm = Candidate(Layout("own-sign", 4), 0.01), Candidate(Layout("own-sign", 2), 0.01)
    x0, held, band, cd = _coupled_fit(d0, ca, cm)
    x1, _, band1, _ = _coupled_fit(d1, ca, cm)
    assert np.array_equal(band, band1)
    dr = (
        joint.residuals(x0[None], d1, ca, cm, band, cd, **held)[0]
        - joint.residuals(x0[None], d0, ca, cm, band, cd, **held)[0]
    )
    x_aug = np.concatenate([x0, held["fixed_stand"]])
    dx = -uncertainty.estimator(x_aug, len(x0), d0, ca, cm, band, cd, True)[: len(x0)] @ dr
    g, b = ang.vectors_from_angles(
        np.array([15.0, 50.0, 90.0, 130.0]),
        np.array([0.0, 100.0, 200.0, 300.0]),
        np.array([30.0, 120.0, 210.0, 300.0]),
        70.0,
    )
    na, nml = ca.layout.n_params, cm.layout.n_params
    raw = np.concatenate([invert(x0[:na], ca.layout, g), invert(x0[na : na + nml], cm.layout, b)], 1)
    jp = angle_jacobians(x0[:na], ca.layout, x0[na : na + nml], cm.layout, raw).jp
    moved, pred = jp @ (x1 - x0), jp @ dx
    assert np.abs(moved[:, 2]).max() > 3e-4, "the limb shift must move the toolface in a coupled fit"
    for k in range(3):  # zenith, azimuth, toolface: within 10 % of the largest change of each
        assert np.abs(pred[:, k] - moved[:, k]).max() <= 0.1 * np.abs(moved[:, k]).max(), (k, pred, moved)


def test_a_stand_term_the_fit_estimates_is_not_added_again_as_type_b(monkeypatch):
    """The fit estimates plane 0's levelling and the sweep axis's tilt (accel.py; the limb
    azimuths are corrected for that tilt too), each held within the profile's value as a
    prior. A profile stating either 100× worse (0.3°) loosens the prior 100×: U stays within
    what the looser prior no longer tells the fit (+18 % for the tilt on this probe) and the
    component itself adds < 0.001° — a Type B of 0.3° added again on top of the fit would add
    about that much. The error both toolface marks share, which no fit can see, adds in full.
    The model-choice share is left out of the comparison: it follows which candidates tie,
    and a looser prior changes their scores; for the same reason every solve takes the
    coupled refinement (kept by held-out scores, which the prior moves too: on this probe
    the 100× tilt's solve kept it, the default one did not)."""
    from app.core.solver import hybrid

    monkeypatch.setattr(hybrid, "_model_choice", lambda *a, **k: (0.0, 0.0))
    session, _ = simulate_session(33)
    raw = session.means()[:, :6]
    base = default_profile()
    u0 = solve(session, SolveOptions(stand_profile=base, coupled=True)).angle_uncertainty(raw)
    for key in ("level_horizontal_deg", "level_sweep_deg"):
        cal = solve(session, SolveOptions(stand_profile=base.scaled({key: 100.0}), coupled=True))
        ratio = np.nanmedian(cal.angle_uncertainty(raw) / u0, axis=0)
        assert np.all(ratio > 0.8) and np.all(ratio < 1.3), (key, ratio)
        comp = next(c for c in cal.uncertainty.components if c["key"] == key)
        assert max(comp["contribution_deg"].values()) < 1e-3, (key, comp)
    worse_marks = solve(session, SolveOptions(stand_profile=base.scaled({"toolface_mark_deg": 100.0}), coupled=True))
    u_tf = worse_marks.angle_uncertainty(raw)[:, 2]
    assert np.nanmedian(u_tf / u0[:, 2]) > 20.0


def test_two_step_solution_has_no_limb_term_in_zenith_or_toolface(monkeypatch):
    """Without the coupled refinement the accelerometers never see an azimuth: the budget
    follows the estimator the solve used, so limb errors reach the azimuth only."""
    session = _limb_session(103)
    cal, _ = _solve_capturing_budget_inputs(session, monkeypatch, coupled=False)
    assert not cal.method.coupled_refinement
    limb = next(c for c in cal.uncertainty.components if c["key"] == "limb_reading_deg")["contribution_deg"]
    assert limb["zenith"] < 1e-6 and limb["toolface"] < 1e-6 and limb["azimuth"] > 1e-3


def test_a_fitted_field_drift_takes_up_the_change_of_the_field_and_the_verification_still_carries_it(monkeypatch):
    """A drifting field whose drift the solve fits: a profile stating the field's change 100×
    larger leaves U of the probe's azimuth as it is (the probe reads against the field of the
    moment, and the fitted drift takes up the change in the session), while U of the
    verification error — measured against the limb and the session's Δα — grows with it."""
    from app.core.solver import uncertainty

    session, _ = simulate_session(501, verification=True, family="drifting")
    cal, (args, kw) = _solve_capturing_budget_inputs(session, monkeypatch)
    assert cal.method.field_drift is not None and kw["fixed"]["fixed_drift"] is not None
    base = default_profile()

    def budget(profile):
        return uncertainty.build(*args[:6], profile, *args[7:], **kw)

    raw = session.means()[:, :6]
    b0, b1 = budget(base), budget(base.scaled({"field_change_deg": 100.0}))
    u0, u1 = (uncertainty.for_calibration(b, cal.accel, cal.mag, raw) for b in (b0, b1))
    np.testing.assert_allclose(u1, u0, rtol=1e-3)
    ver = np.array([p.samples[:, :6].mean(0) for p in session.positions if p.stage == "verification"])
    e0, e1 = (uncertainty.verification_uncertainty(b, cal.accel, cal.mag, ver)[1][:, 1] for b in (b0, b1))
    u_field = base.scaled({"field_change_deg": 100.0}).u("field_change_deg")
    assert np.all(e1 >= 2 * u_field) and np.all(e0 < 0.2 * e1)


#: a levelling error beyond the profile's 0.003°, small enough for the first-order response
SHIFT = 0.005


@pytest.mark.parametrize("term", ["level_horizontal_deg", "level_sweep_deg"])
def test_budget_response_to_a_stand_error_predicts_a_re_fit_that_holds_the_term_within_its_prior(term):
    """The fit holds each stand term within the profile (a prior), so a levelling error is only
    partly taken up by its term and the rest moves the coefficients. Re-fitting the same probe
    on a stand levelled SHIFT worse moves the fitted terms and the angles as the budget's
    estimator says (−E·Δr, the prior's rows in E): the budget's stand components carry what
    the prior holds back (plane 0's levelling: about a fifth of it on this probe)."""
    from app.core.solver import uncertainty

    benches = [Bench.random(104), Bench.random(104)]
    benches[1].stand = dataclasses.replace(benches[1].stand, **{term: getattr(benches[1].stand, term) + SHIFT})
    d0, d1 = (dataclasses.replace(prepare(simulate_session(104, bench=b)[0]), time_h=None) for b in benches)
    weight = accel.stand_prior_weights(d0, accel.initial_solution(d0)[3:6], default_profile())
    d0, d1 = (dataclasses.replace(d, stand_weight=weight) for d in (d0, d1))
    # the models the solver picks for this session
    ca, cm = Candidate(Layout("own-sign", 4), 0.01), Candidate(Layout("own-sign", 2), 0.01)
    x0, held, band, cd = _coupled_fit(d0, ca, cm)
    x1, held1, band1, _ = _coupled_fit(d1, ca, cm)
    assert np.array_equal(band, band1)
    x_aug = np.concatenate([x0, held["fixed_stand"]])
    n = len(x0)
    dr = uncertainty._residuals(x_aug, n, d1, ca, cm, band, cd) - uncertainty._residuals(x_aug, n, d0, ca, cm, band, cd)
    dx = -uncertainty.estimator(x_aug, n, d0, ca, cm, band, cd, True) @ dr
    np.testing.assert_allclose(dx[n:], held1["fixed_stand"] - held["fixed_stand"], rtol=0.05, atol=2e-8)
    g, b = ang.vectors_from_angles(
        np.array([15.0, 50.0, 90.0, 130.0]),
        np.array([0.0, 100.0, 200.0, 300.0]),
        np.array([30.0, 120.0, 210.0, 300.0]),
        70.0,
    )
    na, nml = ca.layout.n_params, cm.layout.n_params
    raw = np.concatenate([invert(x0[:na], ca.layout, g), invert(x0[na : na + nml], cm.layout, b)], 1)
    jp = angle_jacobians(x0[:na], ca.layout, x0[na : na + nml], cm.layout, raw).jp
    moved, pred = jp @ (x1 - x0), jp @ dx[:n]
    for k in range(3):  # zenith, azimuth, toolface: within 10 % of the largest change of each
        assert np.abs(pred[:, k] - moved[:, k]).max() <= 0.1 * np.abs(moved[:, k]).max(), (k, pred, moved)


def test_candidates_within_one_standard_error_of_the_best_score_are_tied():
    from app.core.solver import modelchoice

    # 144 held-out residuals: the RMS's standard error is 1/√288 ≈ 5.9 % of it
    assert modelchoice.tied([1.2, 1.0, 1.04, 1.07], 144) == [1, 2]
    assert modelchoice.tied([1.0, 1.2], 144) == [0]


def test_model_choice_variance_is_the_tied_candidates_difference_over_the_sphere():
    from app.core.solver import modelchoice

    lay = Layout()
    p = _params(lay, 1000.0)
    raw = invert(p, lay, modelchoice.sphere())
    assert modelchoice.spread_variance((lay, p), [(lay, p.copy())], raw) == pytest.approx(0.0, abs=1e-20)
    shifted = p.copy()
    shifted[0] += 0.5  # the x bias half a count off: x reads 0.5/scale_x lower everywhere
    var = modelchoice.spread_variance((lay, p), [(lay, p.copy()), (lay, shifted)], raw)
    assert var == pytest.approx((0.5 / p[3]) ** 2 / 3, rel=1e-3)


def test_a_probe_whose_candidates_tie_states_the_model_choice_in_its_budget(monkeypatch):
    """A nonlinear-family probe (seed 115) on which degree 3 and 4 score alike: the budget
    has a model-choice share, it is in U, and without it U would be smaller."""
    from app.core.solver import uncertainty

    session, _ = simulate_session(115, family="nonlinear")
    cal, (args, kw) = _solve_capturing_budget_inputs(session, monkeypatch)
    mc = next(c for c in cal.uncertainty.components if c["key"] == "model_choice")
    assert mc["standard_uncertainty"] > 0 and mc["contribution_deg"]["zenith"] > 0
    raw = session.means()[:, :6]
    without = uncertainty.build(*args, **{**kw, "model_choice": (0.0, 0.0)})
    u0 = uncertainty.for_calibration(without, cal.accel, cal.mag, raw)
    assert np.all(np.nan_to_num(cal.angle_uncertainty(raw)) >= np.nan_to_num(u0))
    assert np.nanmedian(cal.angle_uncertainty(raw)[:, 0] / u0[:, 0]) > 1.05
