"""Headless replay: auto mode, recorded operator events, a short recording, bad input, and
a calibration as good as `inclical solve` on the equivalent simulated session."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from simrec import make_recording

from app import cli
from app.core import angles as ang
from app.core.plan import N_CALIBRATION_POSITIONS, full_plan, verification_plan
from app.core.session import read_session
from app.core.simulate import Bench, simulate_session
from app.core.solver import solve
from app.probe.simprobe import SimulatedProbe


@pytest.fixture(scope="module")
def full_recording(tmp_path_factory) -> Path:
    return make_recording(tmp_path_factory.mktemp("rec") / "full.inclrec", seed=4)


def test_auto_mode_replay_calibrates_through_export(full_recording, tmp_path, capsys, qapp):
    out = tmp_path / "out"
    code = cli.main(["replay", str(full_recording), "--headless", "-o", str(out)])
    assert code == 0, capsys.readouterr().err
    doc = json.loads((out / "calibration.json").read_text())
    assert doc["accepted"] is True
    assert (out / "certificate.pdf").stat().st_size > 1000
    s = read_session(out / "session.json")
    assert [p.id for p in s.positions] == [p.id for p in full_plan(verification=False)]
    assert all(p.extra.get("auto_capture") for p in s.positions)
    assert all(p.extra["check"]["ok"] for p in s.positions)


def test_capture_events_replay_the_operators_choices(tmp_path, qapp):
    plan = full_plan(verification=False) + verification_plan(3)
    rec = make_recording(tmp_path / "ev.inclrec", seed=6, positions=plan, events=True)
    out = tmp_path / "out"
    code = cli.main(["replay", str(rec), "--headless", "-o", str(out)])
    assert code == 0
    s = read_session(out / "session.json")
    assert [p.id for p in s.positions] == [p.id for p in plan]
    events = [json.loads(line.split("\t#", 1)[1]) for line in rec.read_text().splitlines() if "\t#" in line]
    for ev in events:
        pos = s.position(ev["position"])
        assert pos.extra.get("replayed") is True
        assert pos.reference["azimuth_deg"] == ev["reference"]["azimuth_deg"]
        if "zenith_deg" in ev["reference"]:
            assert pos.reference["zenith_deg"] == ev["reference"]["zenith_deg"]
    doc = json.loads((out / "calibration.json").read_text())
    assert [v["id"] for v in doc["verification"]] == ["V-0", "V-1", "V-2"]


def test_a_recording_that_ends_early_says_where_and_exits_3(full_recording, tmp_path, capsys, qapp):
    lines = full_recording.read_text().splitlines()
    short = tmp_path / "short.inclrec"
    short.write_text("\n".join(lines[: len(lines) // 2]) + "\n")
    code = cli.main(["replay", str(short), "--headless", "-o", str(tmp_path / "out")])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 3
    assert len(err) == 1 and str(short) in err[0] and "ends at t=" in err[0] and "next missing: " in err[0]
    assert not (tmp_path / "out" / "calibration.json").exists()
    # nothing captured is lost: the partial session is there to look at
    assert 10 < len(read_session(tmp_path / "out" / "session.json").positions) < N_CALIBRATION_POSITIONS


@pytest.mark.parametrize(
    "text, where",
    [
        ("", "line 1"),
        ('{"format": "something.else", "version": 1, "protocol": "INC ASCII v1"}\n', "format"),
        ('{"format": "inclical.recording", "version": 1, "protocol": "INC ASCII v1"}\n1.0\t#{"event": 3}\n', "line 2"),
    ],
)
def test_a_bad_recording_is_exit_2_naming_file_and_place(text, where, tmp_path, capsys, qapp):
    bad = tmp_path / "bad.inclrec"
    bad.write_text(text)
    code = cli.main(["replay", str(bad), "--headless", "-o", str(tmp_path / "out")])
    err = capsys.readouterr().err
    assert code == 2 and str(bad) in err and where in err and "Traceback" not in err


def test_unknown_position_in_a_capture_event_is_bad_input(tmp_path, capsys, qapp):
    rec = make_recording(tmp_path / "r.inclrec", seed=2, positions=full_plan(False)[:2], events=True)
    text = rec.read_text().replace('"position": "A0-1"', '"position": "Q-9"')
    rec.write_text(text)
    code = cli.main(["replay", str(rec), "--headless", "-o", str(tmp_path / "out")])
    err = capsys.readouterr().err
    assert code == 2 and "Q-9" in err and "line " in err


def _held_out_errors(cal, truth, field) -> tuple[float, float]:
    """Max zenith and azimuth error of a calibration at 300 attitudes it never saw (truth model)."""
    rng = np.random.default_rng(0)
    n = 300
    inc = np.degrees(np.arccos(rng.uniform(-0.98, 0.98, n)))
    az, tf = rng.uniform(0, 360, n), rng.uniform(0, 360, n)
    c = ang.tool_to_ned(inc, az, tf)
    g = np.einsum("nji,j->ni", c, [0.0, 0.0, 1.0])
    b = np.einsum("nji,j->ni", c, field.b_ned(0.0))
    raw = np.column_stack([truth.accel.counts(g, 22.0), truth.mag.counts(b, 22.0)])
    i2, a2, _t2 = cal.angles(raw)
    band = ang.in_azimuth_band(inc)
    return float(np.max(np.abs(i2 - inc))), float(np.max(np.abs((a2 - az + 180) % 360 - 180)[band]))


def test_replay_is_as_good_as_solve_on_the_equivalent_session(full_recording, tmp_path, qapp):
    seed = 4  # the recording's probe: SimulatedProbe(4) is Bench.random(4)'s probe and field
    code = cli.main(["replay", str(full_recording), "--headless", "-o", str(tmp_path / "r")])
    assert code == 0
    cal_replay = solve(read_session(tmp_path / "r" / "session.json"))
    session, _truth = simulate_session(seed)
    cal_solve = solve(session)
    sp, bench = SimulatedProbe(seed), Bench.random(seed)
    assert np.allclose(sp.truth.mag.scale, bench.probe.mag.scale)
    ez_r, ea_r = _held_out_errors(cal_replay, sp.truth, sp.field)
    ez_s, ea_s = _held_out_errors(cal_solve, bench.probe, bench.field)
    # The solver's held-out error varies by a factor of a few between sessions that differ only
    # in noise and operator draws, so "as good as" is: within twice solve's error, or inside
    # the paper's best figures (zenith 0.053°, azimuth 0.57°), whichever is looser.
    assert cal_replay.accepted and cal_solve.accepted
    assert ez_r <= max(2 * ez_s, 0.05) and ea_r <= max(2 * ea_s, 0.3), (ez_r, ea_r, ez_s, ea_s)


def test_a_russian_replay_says_where_it_ended_in_russian(full_recording, tmp_path, capsys, qapp):
    from PySide6.QtCore import QCoreApplication

    lines = full_recording.read_text().splitlines()
    short = tmp_path / "short.inclrec"
    short.write_text("\n".join(lines[: len(lines) // 2]) + "\n")
    code = cli.main(["replay", str(short), "--headless", "-o", str(tmp_path / "out"), "--lang", "ru"])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 3 and len(err) == 1, err
    assert (
        err[0].startswith(f"inclical replay: {short}: запись кончается на t=") and "следующее недостающее: " in err[0]
    )
    # the catalogue was for that command only: this process still speaks English
    assert QCoreApplication.translate("Workflow", "Solve first.") == "Solve first."
