"""The capture session without Qt: plan order, saving, refusal, redo that keeps the old
capture, the way back to the solve page, and the revision that makes results stale."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from app.core.errors import SessionError
from app.core.filelock import SessionLocked
from app.core.session import read_session
from app.probe.stability import PositionCheck
from app.workflow.capture import CaptureRefused, CaptureSession
from app.workflow.details import SessionDetails

OK = PositionCheck(
    True, (90.0, 45.0, 0.0), (90.0, 45.0, 0.0), {"zenith": 0.1, "azimuth": None, "toolface": None}, (), "position OK"
)
WRONG = PositionCheck(
    False,
    (90.0, 45.0, 180.0),
    (90.0, 45.0, 0.0),
    {"zenith": 0.0, "azimuth": 0.0, "toolface": 180.0},
    ("toolface looks like 180°, expected 0°",),
    "toolface looks like 180°, expected 0°",
)


def _details() -> SessionDetails:
    return SessionDetails(probe_model="SIM-33", probe_serial="0001", operator="Test operator")


def _window(level: float) -> np.ndarray:
    rows = np.zeros((40, 8))
    rows[:, :6] = level
    rows[:, 7] = np.arange(40) / 20.0
    return rows


def test_the_capture_session_imports_no_qt():
    code = (
        "import sys, app.workflow.capture, app.workflow.details, app.workflow.stillness\n"
        "sys.exit(1 if any(m.startswith('PySide6') for m in sys.modules) else 0)"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr


def test_capture_saves_each_position_and_walks_the_plan(tmp_path):
    s = CaptureSession()
    s.new(_details(), tmp_path / "a.json")
    assert s.current.id == s.plan[0].id and s.missing()[0] == s.plan[0].id
    pos = s.capture(_window(100.0), OK)
    assert pos.id == s.plan[0].id and s.next_after_capture(after_solve=False) == s.plan[1].id
    saved = json.loads((tmp_path / "a.json").read_text())
    assert [p["id"] for p in saved["positions"]] == [s.plan[0].id]
    assert saved["positions"][0]["check"]["ok"] is True and len(saved["positions"][0]["samples"]) == 40


def test_a_failed_check_is_refused_without_a_reason_and_kept_with_one(tmp_path):
    s = CaptureSession()
    s.new(_details(), tmp_path / "a.json")
    with pytest.raises(CaptureRefused, match="reason"):
        s.capture(_window(1.0), WRONG, "  ")
    assert read_session(tmp_path / "a.json").positions == []
    s.capture(_window(1.0), WRONG, "dial slipped")
    p = read_session(tmp_path / "a.json").positions[0]
    assert p.extra["override_reason"] == "dial slipped" and p.extra["check"]["ok"] is False


def test_a_redo_keeps_the_old_capture_bumps_the_revision_and_goes_back_to_solve(tmp_path):
    s = CaptureSession()
    s.new(_details(), tmp_path / "a.json")
    calib = [p for p in s.plan if p.stage != "verification"]
    for p in calib:
        s.goto(p.id)
        s.capture(_window(1.0), OK)
    assert s.calibration_complete()
    solved_at = s.revision
    first = s.plan[0].id
    assert s.queue_redo([first, calib[3].id]) == first
    s.capture(_window(2.0), OK)
    assert s.revision != solved_at  # a calibration solved before is stale now
    assert s.next_after_capture(after_solve=True) == calib[3].id
    s.goto(calib[3].id)
    s.capture(_window(3.0), OK)
    assert s.next_after_capture(after_solve=True) is None  # the set is whole: back to the solve page
    doc = json.loads((tmp_path / "a.json").read_text())
    assert [p["id"] for p in doc["superseded"]] == [first, calib[3].id]
    assert doc["superseded"][0]["samples"][0][0] == 1.0
    assert s.status(first) == "redone" and s.status(calib[1].id) == "done"


def test_new_refuses_a_file_that_holds_captures_and_open_resumes_it(tmp_path):
    s = CaptureSession()
    s.new(_details(), tmp_path / "a.json")
    s.capture(_window(1.0), OK)
    with pytest.raises(SessionError, match="open it to resume"):
        CaptureSession().new(_details(), tmp_path / "a.json")
    again = CaptureSession()
    with pytest.raises(SessionLocked):  # still open in `s`
        again.open(tmp_path / "a.json")
    s.close()
    again.open(tmp_path / "a.json")
    assert again.current.id == again.plan[1].id and again.details.probe_serial == "0001"


def test_verification_needs_the_quadrant_and_it_must_be_a_zenith(tmp_path):
    s = CaptureSession()
    s.new(_details(), tmp_path / "a.json")
    v = next(p for p in s.plan if p.stage == "verification")
    s.goto(v.id)
    assert any("quadrant" in b for b in s.blockers())
    with pytest.raises(CaptureRefused):
        s.set_quadrant(190.0)
    s.set_quadrant(35.2)
    assert s.blockers() == []
    assert s.capture(_window(1.0), OK).reference["zenith_deg"] == 35.2
