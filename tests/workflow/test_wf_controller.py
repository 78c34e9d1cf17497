"""The wizard controller: capture rules, saving, redo, back, resume, faults, solve, cancel."""

from __future__ import annotations

import dataclasses
import json
import threading
import time

import pytest
from calibration_fixture import solved
from wf_bench import captured_session, details

from app.core import messages
from app.core.errors import SessionError, SolveCancelled
from app.core.results import GateFailure
from app.core.session import read_session
from app.probe.frames import LinkState
from app.workflow.controller import CaptureRefused, Step, WorkflowController


def _file(b) -> dict:
    return json.loads(b.ctl.session_path.read_text())


def test_capture_waits_for_still_then_saves_the_window(bench):
    c = bench.ctl
    assert c.step == Step.CAPTURE and c.current.id == "A0-0"
    bench.operator.move_to(c.current)
    bench.run(0.5)  # mid-move
    assert not c.detector.still
    assert not c.can_capture()
    with pytest.raises(CaptureRefused, match="still"):
        c.capture()
    bench.settle()
    assert c.detector.still and c.can_capture() and c.check.ok
    pos = c.capture()
    saved = _file(bench)["positions"]
    assert [p["id"] for p in saved] == ["A0-0"]
    assert len(saved[0]["samples"]) == len(pos.samples) >= 0.9 * 2.0 * 20
    assert saved[0]["reference"] == {"azimuth_deg": 45.0, "zenith_deg": None}
    assert c.current.id == "A0-1"  # on to the next position


def test_cable_pulled_mid_position_waits_and_loses_nothing(bench):
    c = bench.ctl
    bench.set_and_settle()
    c.capture()
    bench.set_and_settle()
    assert c.can_capture()
    bench.src.pull_cable()
    bench.run(0.5)
    assert c.link_state == LinkState.DISCONNECTED
    assert not c.can_capture()
    assert any("link is down" in m for m in c.capture_blockers())
    with pytest.raises(CaptureRefused):
        c.capture()
    assert [p.id for p in read_session(c.session_path).positions] == ["A0-0"]
    bench.src.plug_cable()
    bench.run(0.3)
    assert c.link_ok and not c.detector.still  # the window starts again after the gap
    bench.run(c.detector.config.settle_s)
    c.capture()
    assert [p.id for p in read_session(c.session_path).positions] == ["A0-0", "A0-1"]


def test_wrong_attitude_is_refused_unless_overridden_with_a_reason(bench):
    c = bench.ctl
    bench.operator.move_to(c.planned("A0-4"))  # toolface 180° instead of 0°
    bench.settle()
    assert c.detector.still and c.check is not None and not c.check.ok
    assert "not at the asked attitude" in c.check_warning()
    with pytest.raises(CaptureRefused, match="override"):
        c.capture()
    with pytest.raises(CaptureRefused):
        c.capture(override_reason="   ")
    assert read_session(c.session_path).positions == []
    c.capture(override_reason="dial slipped, checked by hand")
    p = _file(bench)["positions"][0]
    assert p["id"] == "A0-0" and p["override_reason"] == "dial slipped, checked by hand"
    assert p["check"]["ok"] is False


def test_redo_keeps_the_superseded_capture_and_marks_the_position(bench):
    c = bench.ctl
    for _ in range(2):
        bench.set_and_settle()
        c.capture()
    first = read_session(c.session_path).position("A0-0").samples.copy()
    c.redo("A0-0")
    assert c.current.id == "A0-0"
    bench.set_and_settle()
    c.capture()
    doc = _file(bench)
    assert c.status("A0-0") == "redone" and c.status("A0-1") == "done"
    assert [p["id"] for p in doc["superseded"]] == ["A0-0"]
    assert doc["superseded"][0]["samples"] == first.tolist()
    assert c.current.id == "A0-2"  # back to the first missing one


def test_back_walks_positions_then_pages(bench):
    c = bench.ctl
    bench.set_and_settle()
    c.capture()
    assert c.current.id == "A0-1"
    c.back()
    assert c.current.id == "A0-0" and c.step == Step.CAPTURE
    c.back()
    assert c.step == Step.DETAILS
    c.back()
    assert c.step == Step.CONNECT


def test_killed_application_resumes_at_the_first_missing_position(bench, qapp):
    c = bench.ctl
    for _ in range(3):
        bench.set_and_settle()
        c.capture()
    c.goto("A0-5")  # the operator had wandered on, then the program died
    path = c.session_path
    c.close_session()  # (dying lets go of the session's lock; tests/workflow/test_fault_sessions.py kills one)
    again = WorkflowController()
    again.open_session(path)
    assert again.step == Step.CAPTURE and again.current.id == "A0-3"
    assert [p.id for p in again.session.positions] == ["A0-0", "A0-1", "A0-2"]
    assert again.details.probe_model == "SIM-33"
    again.shutdown()


def test_new_session_refuses_to_overwrite_captures(bench, qapp):
    other = WorkflowController()
    bench.set_and_settle()
    bench.ctl.capture()
    with pytest.raises(SessionError, match="open it to resume"):
        other.new_session(details(), bench.ctl.session_path)
    other.shutdown()


def test_details_problems_name_the_field(qapp):
    d = details(probe_serial=" ", latitude_deg=123.0, date="13.12.2026")
    text = " ".join(d.problems())
    assert "serial" in text and "Latitude" in text and "YYYY-MM-DD" in text
    assert details().problems() == []


def test_verification_needs_the_quadrant_reading(bench):
    c = bench.ctl
    c.goto("V-2")
    bench.operator.move_to(c.current)
    bench.settle()
    assert c.detector.still
    assert any("quadrant" in m for m in c.capture_blockers())
    with pytest.raises(CaptureRefused):
        c.set_quadrant(190.0)
    c.set_quadrant(35.12)
    c.capture()
    p = read_session(c.session_path).position("V-2")
    assert p.reference == {"azimuth_deg": 90.0, "zenith_deg": 35.12}


def test_auto_capture_takes_each_position_once_per_move(bench):
    c = bench.ctl
    c.auto_capture = True
    bench.set_and_settle()
    assert [p.id for p in c.session.positions] == ["A0-0"]
    bench.run(5.0)  # still, but not moved to A0-1: nothing more
    assert [p.id for p in c.session.positions] == ["A0-0"]
    bench.set_and_settle()
    assert [p.id for p in c.session.positions] == ["A0-0", "A0-1"]
    assert c.session.position("A0-1").extra["auto_capture"] is True


def _complete(b) -> None:
    """Every position captured: a simulated session of the probe on the bench (the same seed)
    opened in place of the one being walked."""
    b.ctl.open_session(captured_session(b.ctl.session_path.with_name("full.session.json"), seed=b.src.probe.seed))
    assert b.ctl.step == Step.SOLVE and b.ctl.calibration_complete()


@pytest.mark.slow
def test_solve_in_a_worker_reports_progress_and_result(bench, qtbot):
    seen_threads = []

    def fake(session, progress, cancel):
        seen_threads.append(threading.current_thread())
        progress(0.5, "half")
        progress(1.0, "done")
        # the demo session's real calibration, as if of the probe on the bench (the checks and
        # the readout use only a calibration of that probe)
        return dataclasses.replace(solved(), probe=dict(session.probe))

    c = bench.ctl
    c.solve_fn = fake
    with pytest.raises(CaptureRefused, match="missing"):
        c.start_solve()
    _complete(bench)
    progress = []
    c.solveProgress.connect(lambda f, m: progress.append((f, m)))
    with qtbot.waitSignal(c.solveFinished, timeout=10000):
        c.start_solve()
    assert seen_threads and seen_threads[0] is not threading.main_thread()
    assert (1.0, "done") in progress
    assert c.step == Step.RESULTS and c.calibration is not None
    bench.run(0.2)
    assert c.live.calibrated and 0.0 <= c.live.zenith_deg <= 180.0  # the real calibration's readout


@pytest.mark.slow
def test_cancel_a_running_solve(bench, qtbot):
    started = threading.Event()

    def slow(session, progress, cancel):
        started.set()
        t0 = time.monotonic()
        while time.monotonic() - t0 < 20:
            if cancel():
                raise SolveCancelled()
            time.sleep(0.01)
        raise AssertionError("cancel was never seen")

    c = bench.ctl
    c.solve_fn = slow
    _complete(bench)
    c.start_solve()
    assert started.wait(5) and c.solve_running
    with qtbot.waitSignal(c.solveCancelled, timeout=5000):
        c.cancel_solve()
    qtbot.waitUntil(lambda: not c.solve_running, timeout=5000)
    assert c.calibration is None and c.step == Step.SOLVE


def test_failed_gates_name_positions_and_offer_their_redo(bench, qtbot):
    cal = solved((GateFailure("residual", "A1-3 far above the rest", ("A1-3", "M-7")),))
    c = bench.ctl
    c.solve_fn = lambda s, p, k: cal
    _complete(bench)
    with qtbot.waitSignal(c.solveFinished, timeout=10000):
        c.start_solve()
    assert set(c.suspects) == {"A1-3", "M-7"}
    assert c.status("A1-3") == "suspect"
    c.redo_positions(["A1-3", "M-7"])
    assert c.current.id == "A1-3"
    bench.set_and_settle()
    c.capture()
    assert c.current.id == "M-7"
    bench.set_and_settle()
    c.capture()
    assert c.step == Step.SOLVE
    assert c.status("A1-3") == "redone" and "A1-3" not in c.suspects


def test_site_field_from_the_geomagnetic_model_or_none(monkeypatch, qapp):
    import builtins
    import datetime as dt

    from app.workflow.geomag import site_field

    f = site_field(56.86, 35.90, dt.date(2026, 12, 12))
    if f is not None:  # pygeomag installed: central Russia
        assert 70 < f.dip_deg < 75 and 50000 < f.total_field_nt < 56000 and 8 < f.declination_deg < 16
    real_import = builtins.__import__

    def no_pygeomag(name, *a, **k):
        if name.startswith("pygeomag"):
            raise ImportError("absent")
        return real_import(name, *a, **k)

    monkeypatch.setattr(builtins, "__import__", no_pygeomag)
    assert site_field(56.86, 35.90, dt.date(2026, 12, 12)) is None


KILLED = r"""
import os, signal, sys
os.environ["QT_QPA_PLATFORM"] = "offscreen"
sys.path.insert(0, sys.argv[2])
from PySide6.QtCore import QCoreApplication
app = QCoreApplication([])
from app.workflow.controller import WorkflowController
from app.probe.simprobe import SteppedProbeSource
from wf_bench import Bench, details
clock = [0.0]
src = SteppedProbeSource(seed=3, rate_hz=20.0, clock=lambda: clock[0])
ctl = WorkflowController()
ctl.attach_source(src, timer=False)
ctl.connection_done()
ctl.new_session(details(), sys.argv[1])
b = Bench(ctl, src, clock)
b.run(3.0)
for _ in range(3):
    b.set_and_settle()
    ctl.capture()
b.operator.move_to(ctl.current)
b.run(2.0)                      # mid-move on the fourth position, then the program dies
os.kill(os.getpid(), signal.SIGKILL)
"""


@pytest.mark.slow
def test_a_killed_application_resumes_where_it_stopped(tmp_path, qapp):
    import subprocess
    import sys
    from pathlib import Path

    path = tmp_path / "killed.session.json"
    r = subprocess.run(
        [sys.executable, "-c", KILLED, str(path), str(Path(__file__).parent)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert r.returncode == -9, r.stderr
    ctl = WorkflowController()
    ctl.open_session(path)
    assert [p.id for p in ctl.session.positions] == ["A0-0", "A0-1", "A0-2"]
    assert ctl.current.id == "A0-3" and ctl.step == Step.CAPTURE
    assert not list(tmp_path.glob(".*.tmp"))  # no torn temporary left behind
    ctl.shutdown()


def test_link_log_reports_rejected_sentences_and_state_changes(qapp, qtbot, tmp_path):
    from app.probe.simprobe import SimulatedProbeSource

    src = SimulatedProbeSource(seed=2, rate_hz=50.0, speed=5.0)
    ctl = WorkflowController(drain_ms=10)
    log = []
    ctl.logMessage.connect(log.append)
    try:
        ctl.attach_source(src)
        qtbot.waitUntil(lambda: ctl.link_ok, timeout=5000)
        src.inject("bad_checksum", count=4)
        qtbot.waitUntil(lambda: any("rejected" in m and "checksum" in m for m in log), timeout=5000)
        src.inject("disconnect", duration_s=2.0)
        qtbot.waitUntil(lambda: not ctl.link_ok, timeout=5000)
        qtbot.waitUntil(lambda: ctl.link_ok, timeout=10000)
    finally:
        ctl.shutdown()
    assert any("streaming → " in m for m in log) and any("→ streaming" in m for m in log)


def test_frames_lost_while_the_cable_was_out_are_counted_and_logged(bench):
    c = bench.ctl
    log = []
    c.logMessage.connect(log.append)
    assert c.dropped_frames == 0
    bench.src.pull_cable()
    seq_out = bench.src.probe.seq  # the next frame the probe sends is lost on the wire
    bench.run(1.0)
    seq_back = bench.src.probe.seq  # …and so is every one up to here
    bench.src.plug_cable()
    bench.run(0.5)
    lost = seq_back - seq_out
    assert lost >= 19 and c.dropped_frames == lost
    assert f"{lost} frame(s) dropped before #{seq_back}." in log


@pytest.mark.parametrize("lang", ["en", "ru"])
def test_a_verification_failure_names_its_gate_once(bench, qtbot, lang):
    fail = GateFailure.coded(
        "verification",
        "verification_zenith",
        ("V-2",),
        id="V-2",
        zenith_error=-0.49,
        zenith_limit=0.1,
        model="SIM-33",
        source="probe model profile",
    )
    resid = GateFailure.coded("plane residual", "plane_residual", ("A1-3",), plane=1, rms=0.01, limit=0.005)
    c = bench.ctl
    c.lang = lang
    c.solve_fn = lambda s, p, k: solved((fail, resid))
    _complete(bench)
    with qtbot.waitSignal(c.solveFinished, timeout=10000):
        c.start_solve()
    (why,) = c.suspects["V-2"]
    word = "verification" if lang == "en" else "проверка"
    assert why.startswith(f"{word} V-2: ") and why.count(word) == 1, why
    (other,) = c.suspects["A1-3"]
    gate = messages.gate_name("plane residual", lang)
    assert other.startswith(f"{gate}: "), other  # a text that does not open with its gate keeps the prefix
