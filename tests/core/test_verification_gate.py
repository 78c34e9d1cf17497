"""Verification beyond the probe model's tolerance fails the calibration until it is redone."""

import json

import pytest

from app.cli import main
from app.core import probe_model
from app.core.probe_model import ProfileError, read_profile
from app.core.session import Position, write_session
from app.core.simulate import simulate_session
from app.core.solver import solve


def _session_with_bad_quadrant(seed=31, family="standard", err=0.49):
    session, _ = simulate_session(seed, verification=True, family=family)
    v = session.by_stage("verification")[2]
    good = v
    bad = Position(**{**v.__dict__, "reference": {**v.reference, "zenith_deg": v.reference["zenith_deg"] + err}})
    session.put(bad)
    return session, good


@pytest.mark.parametrize("family", ["standard", "large-offset"])
def test_verification_far_beyond_tolerance_fails_and_names_the_position(family):
    session, good = _session_with_bad_quadrant(family=family)
    cal = solve(session)
    assert not cal.accepted
    fails = [f for f in cal.gate_failures if f.gate == "verification"]
    assert [f.positions for f in fails] == [(good.id,)]
    msg = fails[0].message
    err = float(msg.split("zenith error ")[1].split("°")[0])
    assert err == pytest.approx(-0.49, abs=0.03)  # the quadrant read 0.49° high
    assert "±0.1°" in msg and "SIM-33" in msg


def test_redoing_the_verification_position_accepts_the_calibration():
    session, good = _session_with_bad_quadrant()
    assert not solve(session).accepted
    session.put(good)  # the operator redoes it: the new capture replaces the old
    cal = solve(session)
    assert cal.accepted, [f.message for f in cal.gate_failures]
    assert cal.to_json()["method"]["probe_model_profile"]["verification"] == {"zenith_deg": 0.1, "azimuth_deg": 0.5}
    assert cal.method.probe_model.model == "SIM-33"


def test_solve_command_exits_3_without_a_certificate(tmp_path, capsys):
    session, good = _session_with_bad_quadrant()
    path = tmp_path / "s.session.json"
    write_session(session, path)
    out = tmp_path / "out"
    assert main(["solve", str(path), "-o", str(out)]) == 3
    err = capsys.readouterr().err
    assert f"verification {good.id}" in err and f"[{good.id}]" in err
    assert not (out / "certificate.pdf").exists()
    doc = json.loads((out / "calibration.json").read_text())
    assert doc["accepted"] is False


def _profile(tmp_path, doc):
    f = tmp_path / "X-1.json"
    f.write_text(doc if isinstance(doc, str) else json.dumps(doc), encoding="utf-8")
    return f


GOOD = {
    "format": "inclical.probe_model",
    "version": 1,
    "model": "X-1",
    "verification": {"zenith_deg": 0.05, "azimuth_deg": 0.3},
}


def test_a_profile_is_read_with_its_tolerances(tmp_path):
    p = read_profile(_profile(tmp_path, GOOD))
    assert (p.model, p.verification_zenith_deg, p.verification_azimuth_deg) == ("X-1", 0.05, 0.3)


@pytest.mark.parametrize(
    "doc, field",
    [
        ({**GOOD, "verification": {"zenith_deg": -1, "azimuth_deg": 0.3}}, "verification.zenith_deg"),
        ({**GOOD, "verification": {"zenith_deg": 0.1}}, "verification.azimuth_deg"),
        ({**GOOD, "verification": {"zenith_deg": "0.1", "azimuth_deg": 0.3}}, "verification.zenith_deg"),
        ({**GOOD, "format": "something"}, "format"),
        ({**GOOD, "model": ""}, "model"),
        ("{not json", "line 1"),
    ],
)
def test_a_malformed_profile_names_the_file_and_field(tmp_path, doc, field):
    f = _profile(tmp_path, doc)
    with pytest.raises(ProfileError) as e:
        read_profile(f)
    assert str(f) in str(e.value) and field in str(e.value)


def test_shipped_profiles_are_well_formed_and_unknown_models_use_the_default():
    assert probe_model.load_profile("SIM-33").source.endswith("SIM-33.json")
    d = probe_model.load_profile("NO-SUCH-MODEL")
    assert d.source.endswith("default.json") and d.model == "*"


def test_a_malformed_shipped_profile_stops_the_solve_with_exit_2(tmp_path, monkeypatch, capsys):
    bad = tmp_path / "probe_models"
    bad.mkdir()
    (bad / "default.json").write_text(json.dumps({**GOOD, "model": "*", "verification": {"zenith_deg": 0}}))
    (bad / "SIM-33.json").write_text(json.dumps({**GOOD, "model": "SIM-33", "verification": {"zenith_deg": 0}}))
    monkeypatch.setattr(probe_model, "_root", lambda: bad)
    probe_model.load_profile.cache_clear()
    try:
        session, _ = simulate_session(32)
        path = tmp_path / "s.json"
        write_session(session, path)
        assert main(["solve", str(path), "-o", str(tmp_path / "out")]) == 2
        err = capsys.readouterr().err
        assert "SIM-33.json" in err and "verification.zenith_deg" in err
        assert not (tmp_path / "out" / "calibration.json").exists()
    finally:
        probe_model.load_profile.cache_clear()
