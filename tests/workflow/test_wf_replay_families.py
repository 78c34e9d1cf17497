"""Full calibrations as recordings, for probes of every simulator family (issue 7 point 5).

Each recording is a simulated operator walking the 48 positions — motion, settling, hand
tremor, garbage lines and frames dropped on the wire — replayed headless through the
wizard: in auto mode (no capture events) every position must be captured at its first
still window with no warning; with capture events the operator's choices are replayed.
"""

from __future__ import annotations

import json

import pytest
from simrec import make_recording

from app import cli
from app.core.families import FAMILIES
from app.core.plan import calibration_plan
from app.core.session import read_session
from app.core.simulate import OperatorSlip

N_CAL = len(calibration_plan())


def _replay(rec, out):
    code = cli.main(["replay", str(rec), "--headless", "-o", str(out)])
    return code, read_session(out / "session.json")


@pytest.mark.parametrize("family", FAMILIES)
def test_auto_replay_captures_every_position_without_a_warning(family, tmp_path, qapp, capsys):
    rec = make_recording(tmp_path / "r.inclrec", seed=80 + FAMILIES.index(family), family=family, drop_every=5)
    code, s = _replay(rec, tmp_path / "out")
    cal = [p for p in s.positions if p.stage in ("accelerometer", "magnetometer")]
    warned = [p.id for p in cal if not p.extra["check"]["ok"] or p.extra.get("override_reason")]
    print(
        f"{family}: {sum(bool(p.extra.get('auto_capture')) for p in cal)} of {N_CAL} positions captured "
        f"in auto mode, {len(warned)} with a warning"
    )
    assert len(cal) == N_CAL and all(p.extra.get("auto_capture") for p in cal)
    assert warned == []
    assert code == 0, capsys.readouterr().err
    doc = json.loads((tmp_path / "out" / "calibration.json").read_text())
    assert doc["accepted"] is True


@pytest.mark.parametrize("family", FAMILIES)
def test_replay_with_capture_events_calibrates(family, tmp_path, qapp, capsys):
    rec = make_recording(
        tmp_path / "r.inclrec", seed=90 + FAMILIES.index(family), family=family, events=True, drop_every=4
    )
    code, s = _replay(rec, tmp_path / "out")
    assert code == 0, capsys.readouterr().err
    assert [p.id for p in s.positions][:N_CAL] == [p.id for p in calibration_plan()]
    assert all(p.extra.get("replayed") for p in s.positions)


def test_a_recorded_stage2_limb_slip_ends_with_that_position_named(tmp_path, qapp, capsys):
    """Replayed as the operator captured it (events), the solve names the slipped position."""
    rec = make_recording(
        tmp_path / "r.inclrec", seed=91, family="large-offset", events=True, slips={"M-17": OperatorSlip("limb", 5.0)}
    )
    code, _ = _replay(rec, tmp_path / "out")
    assert code == 3
    doc = json.loads((tmp_path / "out" / "calibration.json").read_text())
    named = [f["positions"] for f in doc["gate_failures"]]
    assert named[0] == ["M-17"] and len(named) <= 2, named
    assert not (tmp_path / "out" / "certificate.pdf").exists()


@pytest.mark.parametrize(
    ("pid", "slip"),
    [("M-10", OperatorSlip("limb", 5.0)), ("A1-6", OperatorSlip("toolface", 6.0))],
    ids=["stage-2 limb", "plane-1 toolface mark"],
)
def test_in_auto_mode_a_slip_is_caught_at_the_bench(pid, slip, tmp_path, qapp, capsys):
    """Without events the wizard's check refuses the slipped position — the preliminary
    calibration at a stage-2 one, the rough fit of its plane at a stage-1 one — so the
    recording ends there, naming it."""
    rec = make_recording(tmp_path / "r.inclrec", seed=92, family="large-offset", slips={pid: slip})
    code = cli.main(["replay", str(rec), "--headless", "-o", str(tmp_path / "out")])
    assert code == 3
    err = capsys.readouterr().err
    assert f"next missing: {pid}" in err
