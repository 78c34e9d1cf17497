"""Export what was reviewed: the export writes the calibration the results page shows, a
capture after the solve makes the results stale (and the export waits for a new solve),
and solving the same session twice gives the same calibration.json byte for byte."""

from __future__ import annotations

import hashlib
import json

import pytest
from wf_bench import captured_session

from app.export import export, solve_file
from app.workflow.controller import CaptureRefused, Step


@pytest.fixture(scope="module")
def session_file(tmp_path_factory):
    return captured_session(tmp_path_factory.mktemp("s") / "full.session.json", seed=1)


def test_two_solves_of_one_session_write_identical_files(session_file, tmp_path, qapp):
    a, b = solve_file(session_file), solve_file(session_file)
    assert a.accepted and b.accepted
    export(a, tmp_path / "a")
    export(b, tmp_path / "b")
    ja, jb = (tmp_path / "a" / "calibration.json").read_bytes(), (tmp_path / "b" / "calibration.json").read_bytes()
    assert ja == jb
    doc = json.loads(ja)
    assert doc["session_sha256"] == hashlib.sha256(session_file.read_bytes()).hexdigest()
    # created_utc is the time of the session's newest capture, not the solve's clock
    sdoc = json.loads(session_file.read_text())
    times = [p["captured_utc"] for p in sdoc["positions"] if p.get("captured_utc")]
    assert doc["created_utc"] == (max(times) if times else sdoc["started_utc"])


def test_export_writes_the_calibration_the_results_page_shows(bench, session_file, tmp_path):
    c = bench.ctl
    c.open_session(session_file)
    c.solve_blocking()
    assert c.step == Step.RESULTS and c.calibration is not None and not c.results_stale
    shown = c.calibration.to_json()
    assert c.export_blocking(tmp_path / "out") == 0
    written = json.loads((tmp_path / "out" / "calibration.json").read_text())
    for key in ("accelerometer", "magnetometer", "azimuth_offset_deg", "fit", "verification", "accepted"):
        assert key in shown and written[key] == json.loads(json.dumps(shown[key])), key
    assert written["session_sha256"] == c.solved.session_sha256
    assert (tmp_path / "out" / "certificate.pdf").stat().st_size > 1000


def test_a_redo_after_the_solve_makes_the_results_stale_and_refuses_the_export(bench, session_file, tmp_path):
    c = bench.ctl
    path = tmp_path / "redo.session.json"
    path.write_bytes(session_file.read_bytes())
    c.open_session(path)
    c.solve_blocking()
    solved_sha = c.solved.session_sha256
    c.go_export()
    c.back()
    c.redo("A0-0")
    bench.set_and_settle()
    c.capture()
    assert c.results_stale and c.step == Step.SOLVE
    assert hashlib.sha256(path.read_bytes()).hexdigest() != solved_sha  # the file did change
    for refused in (c.go_export, lambda: c.start_export(tmp_path / "x"), lambda: c.export_blocking(tmp_path / "x")):
        with pytest.raises(CaptureRefused, match="solve again"):
            refused()
    assert not (tmp_path / "x").exists()
    c.solve_blocking()
    assert not c.results_stale and c.solved.session_sha256 == hashlib.sha256(path.read_bytes()).hexdigest()
    assert c.export_blocking(tmp_path / "y") in (0, 3)
