"""A redo is checked against the calibration of the probe on the bench, never another's.

After a solve the checks use that calibration; it is of the session's probe, so a redo of
the same probe is judged tightly (a limb 5° off is refused with its size), while another
probe on the link (the simulator says which it is) is judged on the raw data only, and a
new session never inherits the previous probe's bench calibration.
"""

from __future__ import annotations

import pytest
from test_wf_bench_check import _controller_on_stage1, _set_slipped
from wf_bench import Bench, captured_session, details

from app.core.simulate import Bench as SimBench
from app.core.simulate import OperatorSlip
from app.probe.simprobe import SteppedProbeSource
from app.workflow.capture import CaptureRefused
from app.workflow.controller import Step, WorkflowController


def _bench_with(seed: int, qapp) -> tuple[WorkflowController, Bench, list[str]]:
    clock = [0.0]
    src = SteppedProbeSource(seed=seed, rate_hz=20.0, clock=lambda: clock[0])
    ctl = WorkflowController()
    said: list[str] = []
    ctl.logMessage.connect(said.append)
    ctl.attach_source(src, timer=False)
    ctl.connection_done()
    return ctl, Bench(ctl, src, clock), said


def test_a_redo_of_the_same_probe_is_checked_against_its_calibration(tmp_path, qapp):
    ctl, b, _ = _bench_with(3, qapp)
    try:
        ctl.open_session(captured_session(tmp_path / "s.session.json", seed=3))
        b.run(2.0)
        ctl.solve_blocking()
        assert ctl.calibration is not None and ctl.calibration.accepted
        ctl.redo("M-12")
        b.settle()
        _set_slipped(b, SimBench.random(3), "M-12", OperatorSlip("limb", 5.0))
        assert ctl.checking_calibration()[1] == "calibration" and ctl.live.basis == "calibration"
        assert ctl.check is not None and not ctl.check.ok
        assert ctl.check.errors["azimuth"] == pytest.approx(5.0, abs=0.6)
        warning = ctl.check_warning()
        assert warning.startswith("M-12:") and "azimuth" in warning and "+5." in warning
        with pytest.raises(CaptureRefused, match="M-12"):
            ctl.capture()
        b.set_and_settle("M-12")  # set right: captured, no warning
        assert ctl.check is not None and ctl.check.ok, ctl.check.message
        ctl.capture()
        assert ctl.session.position("M-12").extra["check"]["ok"] and ctl.results_stale
    finally:
        ctl.shutdown()


def test_a_redo_with_another_probe_on_the_link_is_checked_on_raw_data_only(tmp_path, qapp):
    ctl, b, said = _bench_with(3, qapp)  # probe 0003 on the link
    try:
        ctl.open_session(captured_session(tmp_path / "s.session.json", seed=1))  # probe 0001's session
        b.run(2.0)
        ctl.solve_blocking()
        assert ctl.calibration is not None and ctl.calibration.accepted
        ctl.redo("A0-0")
        b.set_and_settle()
        assert ctl.checking_calibration() == (None, "") and not ctl.live.calibrated
        assert [m for m in said if "reports serial 0003" in m and "for serial 0001" in m]
        assert ctl.check is not None and ctl.check.ok, ctl.check.message
        ctl.capture()
        assert ctl.session.position("A0-0").extra["check"]["ok"]
    finally:
        ctl.shutdown()


def test_a_new_session_never_inherits_the_previous_probes_bench_calibration(tmp_path, qapp):
    ctl, b, bench = _controller_on_stage1(tmp_path, qapp, seed=4)
    try:
        b.run(1.0)
        assert ctl.bench.basis == "preliminary" and ctl.checking_calibration()[0] is not None
        ctl.new_session(details(probe_serial="0004"), tmp_path / "next.session.json")
        b.run(1.0)
        assert ctl.step == Step.CAPTURE
        assert ctl.bench.calibration is None and ctl.checking_calibration() == (None, "")
        assert ctl.live.basis == "" and not ctl.live.calibrated
        assert ctl.check is not None and ctl.check.errors["azimuth"] is None  # the raw check
    finally:
        ctl.shutdown()
