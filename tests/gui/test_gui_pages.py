"""Each page's behaviour: capture only when still, redo, back, resume, faults, solve/cancel, gates."""

from __future__ import annotations

import json
import threading
import time

import pytest
from calibration_fixture import solved

from app.core.errors import SolveCancelled
from app.core.results import GateFailure
from app.core.session import read_session
from app.workflow.controller import WorkflowController


def test_connect_page_needs_a_port_or_the_simulator(gui):
    cp = gui.win.connect_page
    assert not cp.next_btn.isEnabled()
    cp.serial.setChecked(True)
    cp.connect_btn.click()
    assert "serial port" in cp.message.text()
    cp.sim.setChecked(True)
    cp.connect_btn.click()
    assert cp.next_btn.isEnabled() and cp.message.isHidden()


def test_details_page_checks_entries_and_prefills_the_field(gui):
    w = gui.win
    w.connect_page.sim.setChecked(True)
    w.connect_page.connect_btn.click()
    w.connect_page.next_btn.click()
    d = w.details_page
    assert w.stack.currentWidget() is d
    if d.lookup_note.text().startswith("Values from"):  # pygeomag present
        assert 70 < d.dip.value() < 75 and d.total.value() > 40000
        d.dip.setValue(71.5)  # and the value stays editable
        assert d.details().dip_deg == 71.5
    d.operator.setText("")
    d.start_btn.click()
    assert "operator" in d.message.text() and gui.ctl.session is None


def test_a_mistyped_date_is_named_in_our_words_not_pythons(gui):
    w = gui.win
    w.connect_page.sim.setChecked(True)
    w.connect_page.connect_btn.click()
    w.connect_page.next_btn.click()
    d = w.details_page
    d.date.setText("2026-13-01")
    d.lookup()
    assert d.lookup_note.text() == "Cannot look up the field: 2026-13-01 is not a date YYYY-MM-DD."


def test_capture_is_enabled_only_when_still(gui):
    gui.start_session()
    cp = gui.win.capture_page
    gui.ctl.move_stand()
    gui.run(0.5)
    assert not cp.capture_btn.isEnabled()
    assert "Moving" in cp.stability.text()
    gui.settle()
    assert cp.capture_btn.isEnabled() and "Still" in cp.stability.text()
    cp.capture_btn.click()
    assert cp.grid.cells["A0-0"].property("status") == "done"
    assert "A0-1" in cp.title.text()
    assert [p.id for p in read_session(gui.ctl.session_path).positions] == ["A0-0"]


def test_redo_from_the_grid_and_back(gui):
    gui.start_session()
    cp = gui.win.capture_page
    gui.capture_next(2)
    cp.grid.cells["A0-0"].click()
    assert gui.ctl.current.id == "A0-0" and "A0-0" in cp.title.text()
    gui.capture_next(1)
    assert cp.grid.cells["A0-0"].property("status") == "redone"
    assert gui.ctl.current.id == "A0-2"
    cp.back_btn.click()
    assert gui.ctl.current.id == "A0-1"
    cp.back_btn.click()
    cp.back_btn.click()
    assert gui.win.stack.currentWidget() is gui.win.details_page


def test_resume_opens_at_the_first_missing_position(gui, tmp_path, qtbot):
    gui.start_session()
    gui.capture_next(3)
    path = gui.ctl.session_path
    other = WorkflowController()
    from app.gui.main_window import MainWindow

    win2 = MainWindow(other, source_factory=lambda k, p, b: (gui.src, gui.operator), work_dir=str(tmp_path))
    qtbot.addWidget(win2)
    win2.details_page.resume(str(path))  # still open in the first window: refused, named
    assert win2.stack.currentWidget() is not win2.capture_page
    assert "is open on another workstation" in win2.details_page.message.text()
    gui.ctl.close_session()  # the first window lets go of it
    win2.details_page.resume(str(path))
    assert win2.stack.currentWidget() is win2.capture_page
    assert other.current.id == "A0-3" and "A0-3" in win2.capture_page.title.text()
    assert [k for k, b in win2.capture_page.grid.cells.items() if b.property("status") == "done"] == [
        "A0-0",
        "A0-1",
        "A0-2",
    ]
    other.shutdown()


def test_cable_pulled_the_page_says_so_and_capture_waits(gui):
    gui.start_session()
    cp = gui.win.capture_page
    gui.ctl.move_stand()
    gui.settle()
    assert cp.capture_btn.isEnabled()
    gui.src.pull_cable()
    gui.run(0.2)
    assert not cp.capture_btn.isEnabled() and not cp.override_btn.isEnabled()
    assert "disconnected" in cp.stability.text() and "saved" in cp.stability.text()
    gui.src.plug_cable()
    gui.settle()
    assert cp.capture_btn.isEnabled()


def test_wrong_attitude_warns_and_needs_an_override_reason(gui):
    gui.start_session()
    cp = gui.win.capture_page
    gui.operator.move_to(gui.ctl.planned("A1-4"))  # vertical up instead of horizontal
    gui.settle()
    assert "not at the asked attitude" in cp.warning.text()
    assert not cp.capture_btn.isEnabled() and cp.override_btn.isEnabled()
    cp.capture_override("   ")
    assert "reason" in cp.message.text()
    cp.capture_override("quadrant re-checked, stand is right")
    doc = json.loads(gui.ctl.session_path.read_text())
    assert doc["positions"][0]["override_reason"] == "quadrant re-checked, stand is right"


@pytest.mark.slow
def test_cancel_a_running_solve(gui, qtbot, captured_session):
    started = threading.Event()

    def slow(session, progress, cancel):
        started.set()
        t0 = time.monotonic()
        while time.monotonic() - t0 < 20:
            progress(0.1, "working")
            if cancel():
                raise SolveCancelled()
            time.sleep(0.01)
        raise AssertionError("never cancelled")

    gui.ctl.solve_fn = slow
    gui.resume_captured_session(captured_session)
    sp = gui.win.solve_page
    assert gui.win.stack.currentWidget() is sp
    sp.solve_btn.click()
    assert started.wait(5)
    assert sp.cancel_btn.isEnabled() and not sp.solve_btn.isEnabled() and not sp.back_btn.isEnabled()
    with qtbot.waitSignal(gui.ctl.solveCancelled, timeout=5000):
        sp.cancel_btn.click()
    qtbot.waitUntil(lambda: sp.solve_btn.isEnabled(), timeout=5000)
    assert "Cancelled" in sp.status.text() and not sp.cancel_btn.isEnabled()


def _solve_with(gui, qtbot, session_path, cal) -> None:
    """Resume a captured session and solve it with `cal` as the solver's answer."""
    gui.ctl.solve_fn = lambda s, p, c: cal
    gui.resume_captured_session(session_path)
    with qtbot.waitSignal(gui.ctl.solveFinished, timeout=10000):
        gui.win.solve_page.solve_btn.click()


def test_failed_gates_show_reasons_per_position_and_offer_redo(gui, qtbot, captured_session):
    # the demo session's real calibration, failing a gate at A2-5 and one that names no position
    cal = solved(
        (
            GateFailure("outlier", "residual 9σ above the rest", ("A2-5",)),
            GateFailure("magnetometer residual", "azimuth residual RMS 0.61° is beyond the limit"),
        )
    )
    _solve_with(gui, qtbot, captured_session, cal)
    rp = gui.win.results_page
    assert gui.win.stack.currentWidget() is rp
    assert "failed" in rp.verdict.text()
    assert rp.reasons.rowCount() == 2 and rp.reasons.item(0, 0).text() == "A2-5"
    assert "9σ" in rp.reasons.item(0, 1).text()
    assert rp.reasons.item(1, 0).text() == "whole calibration" and "0.61°" in rp.reasons.item(1, 1).text()
    summary = rp.figures.text()
    assert f"{cal.azimuth_offset_deg:+.3f}°" in summary and "(12 positions)" in summary
    rp.redo_btn.click()
    assert gui.win.stack.currentWidget() is gui.win.capture_page and gui.ctl.current.id == "A2-5"
    assert gui.win.capture_page.grid.cells["A2-5"].property("status") == "suspect"


def test_verification_page_asks_for_the_quadrant_reading(gui):
    gui.start_session()
    cp = gui.win.capture_page
    gui.ctl.goto("V-3")
    assert cp.quadrant.isVisible() and "Verification" in cp.title.text()
    gui.operator.move_to(gui.ctl.current)  # by hand: no simulated quadrant reading
    gui.settle()
    assert gui.ctl.detector.still and not cp.capture_btn.isEnabled()
    cp.quadrant.setValue(35.4)
    cp.refresh_live()
    assert cp.capture_btn.isEnabled()
    cp.capture_btn.click()
    assert read_session(gui.ctl.session_path).position("V-3").reference["zenith_deg"] == 35.4
    gui.ctl.goto("V-4")
    assert cp.quadrant.value() == cp.quadrant.minimum()  # a fresh position starts empty
    gui.ctl.move_stand()  # the simulator reads the quadrant itself
    cp.refresh_live()
    assert abs(cp.quadrant.value() - gui.ctl.quadrant_zenith) < 1e-9 and gui.ctl.quadrant_zenith > 0


def test_results_say_stale_after_a_redo_and_the_export_waits_for_a_new_solve(gui, qtbot, captured_session):
    _solve_with(gui, qtbot, captured_session, solved())
    rp = gui.win.results_page
    assert gui.win.stack.currentWidget() is rp
    assert rp.stale.isHidden() and rp.export_btn.isEnabled()
    gui.ctl.redo("A0-3")
    gui.ctl.move_stand()
    gui.settle()
    assert gui.win.capture_page.capture_btn.isEnabled(), gui.win.capture_page.stability.text()
    gui.win.capture_page.capture_btn.click()
    sp = gui.win.solve_page
    assert gui.win.stack.currentWidget() is sp and sp.results_btn.isEnabled()
    sp.results_btn.click()
    assert gui.win.stack.currentWidget() is rp
    assert not rp.stale.isHidden() and "solve again" in rp.stale.text()
    assert not rp.export_btn.isEnabled()
    rp.go_export()
    assert gui.win.stack.currentWidget() is rp and "solve again" in rp.message.text()
    rp.back_btn.click()
    with qtbot.waitSignal(gui.ctl.solveFinished, timeout=10000):
        sp.solve_btn.click()
    assert rp.stale.isHidden() and rp.export_btn.isEnabled()
