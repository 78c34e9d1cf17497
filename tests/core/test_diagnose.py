"""Sensor faults named by their sensor, channel and positions — before the fit, the same on every run."""

from __future__ import annotations

import json

import numpy as np
import pytest

from app.cli import main
from app.core.diagnose import diagnose
from app.core.families import FAMILIES
from app.core.session import SENSOR_COLUMNS
from app.core.simulate import simulate_session


@pytest.fixture(autouse=True)
def _qt(qapp):
    """solve renders the certificate in-process: one QApplication for the whole test run."""
    return qapp


def _faulty(fault) -> object:
    session, _ = simulate_session(5, verification=True)
    for p in session.positions:
        fault(p.samples)
    return session


def _solve(tmp_path, session, capsys) -> tuple[int, str, dict]:
    s = tmp_path / "s.session.json"
    s.write_text(session.dumps(), encoding="utf-8")
    code = main(["solve", str(s), "-o", str(tmp_path / "out")])
    err = capsys.readouterr().err
    assert "Traceback" not in err
    return code, err, json.loads((tmp_path / "out" / "calibration.json").read_text())


def _col(name: str) -> int:
    return SENSOR_COLUMNS.index(name)


def test_a_dead_magnetometer_channel_is_named_not_a_traceback(tmp_path, capsys):
    session = _faulty(lambda s: s.__setitem__((slice(None), _col("fy")), 0.0))
    code, err, cal = _solve(tmp_path, session, capsys)
    assert code == 3 and not (tmp_path / "out" / "certificate.pdf").exists()
    assert [f["gate"] for f in cal["gate_failures"]] == ["magnetometer dead"]
    assert "magnetometer channel fy is dead: it reads 0 counts at every position" in err
    assert "accelerometer" not in cal["gate_failures"][0]["message"]


def test_a_magnetometer_fault_is_not_reported_as_an_accelerometer_failure(tmp_path, capsys):
    rng = np.random.default_rng(1)

    def gain_jumps(s):  # the magnetometer's gain changes from position to position
        s[:, 3:6] *= rng.normal(1.0, 0.05)

    code, err, cal = _solve(tmp_path, _faulty(gain_jumps), capsys)
    assert code == 3
    gates = [f["gate"] for f in cal["gate_failures"]]
    assert gates == ["magnetometer magnitude"], gates
    assert "misplaced" not in err and "plane" not in err
    assert "magnetometer: the magnitude of the field varies" in err


def test_a_stuck_magnetometer_channel_names_its_positions(tmp_path, capsys):
    session, _ = simulate_session(5, verification=True)
    stuck = [p.id for p in session.positions[30:34]]
    for p in session.positions[30:34]:
        p.samples[:, _col("fx")] = p.samples[0, _col("fx")]
    code, err, cal = _solve(tmp_path, session, capsys)
    assert code == 3
    f = cal["gate_failures"][0]
    assert f["gate"] == "magnetometer stuck" and f["positions"] == stuck
    assert "magnetometer channel fx is stuck at 4 positions" in err


def test_a_clipped_accelerometer_is_named_not_a_misplaced_position(tmp_path, capsys):
    session = _faulty(lambda s: s.__setitem__((slice(None), 0), np.clip(s[:, 0], -14000, 14000)))
    code, err, cal = _solve(tmp_path, session, capsys)
    assert code == 3
    gates = [f["gate"] for f in cal["gate_failures"]]
    assert gates == ["accelerometer clipped", "accelerometer clipped"], gates  # at +14000 and at -14000
    assert "accelerometer channel ax is clipped at +14000 counts" in err
    assert "accelerometer channel ax is clipped at -14000 counts" in err
    assert "misplaced" not in err
    clipped = set(cal["gate_failures"][0]["positions"]) | set(cal["gate_failures"][1]["positions"])
    assert clipped and all(p.startswith(("A0-", "A1-", "M-", "V-")) for p in clipped)


def test_swapped_magnetometer_channels_are_refused_not_calibrated_with_absurd_terms(tmp_path, capsys):
    session = _faulty(lambda s: s.__setitem__((slice(None), [3, 4]), s[:, [4, 3]]))
    code, err, cal = _solve(tmp_path, session, capsys)
    assert code == 3
    assert [f["gate"] for f in cal["gate_failures"]] == ["magnetometer swapped"]
    assert "magnetometer channels fx and fy appear swapped" in err


def test_swapped_accelerometer_channels_are_named(tmp_path, capsys):
    session = _faulty(lambda s: s.__setitem__((slice(None), [0, 1]), s[:, [1, 0]]))
    code, err, cal = _solve(tmp_path, session, capsys)
    assert code == 3 and cal["gate_failures"][0]["gate"] == "accelerometer swapped"
    assert "accelerometer channels ax and ay appear swapped" in err


def test_a_flipped_channel_is_calibrated_with_a_warning(tmp_path, capsys):
    session = _faulty(lambda s: s.__setitem__((slice(None), 5), -s[:, 5]))
    code, err, cal = _solve(tmp_path, session, capsys)
    assert code == 0 and cal["accepted"]
    assert any("magnetometer channel fz reads with the opposite sign" in w for w in cal["warnings"])
    assert cal["magnetometer"]["scale"][2] < 0


def test_the_same_faulty_session_gives_the_same_message_on_every_run(tmp_path, capsys):
    session = _faulty(lambda s: s.__setitem__((slice(None), 0), np.clip(s[:, 0], -14000, 14000)))
    runs = []
    for k in range(3):
        d = tmp_path / str(k)
        d.mkdir()
        code, err, cal = _solve(d, session, capsys)
        runs.append((code, err.replace(str(d), "<dir>"), cal["gate_failures"]))
    assert runs[0] == runs[1] == runs[2]
    assert [diagnose(session)] * 2 == [diagnose(session), diagnose(session)]


@pytest.mark.parametrize("family", FAMILIES)
def test_healthy_probes_of_every_family_have_no_findings(family):
    for seed in (1, 2, 3):
        session, _ = simulate_session(seed, verification=True, family=family)
        assert diagnose(session, session.site.get("dip_deg")) == [], (family, seed)


def test_a_probe_that_never_moved_is_left_to_the_solver_check():
    session, _ = simulate_session(5)
    for p in session.positions:
        p.samples[:, :6] = session.positions[0].samples[:, :6].mean(0).round()
    assert [f for f in diagnose(session) if f.kind == "dead"] == []
