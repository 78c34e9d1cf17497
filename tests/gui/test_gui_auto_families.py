"""Auto mode in the workstation on a probe of the large-offset family (issue 7 point 5).

A magnetometer offset of up to a quarter of the field used to stall auto-capture on the
raw azimuth. Here the simulated operator only moves the stand: every one of the 48
positions must be captured automatically with no warning, the checks turning to the
preliminary calibration once stage 1 is in.
"""

from __future__ import annotations

import pytest
from test_gui_full_flow import SPEED, SimTime

from app.core.plan import STAGE_VERIFY
from app.core.simulate import Bench
from app.gui.main_window import MainWindow
from app.probe.simprobe import SimulatedProbe, SimulatedProbeSource
from app.workflow.controller import Step, WorkflowController
from app.workflow.sources import StandOperator


@pytest.mark.slow
def test_auto_mode_captures_all_48_positions_of_a_large_offset_probe(qtbot, tmp_path):
    bench = Bench.random(12, "large-offset")
    probe = SimulatedProbe(12, 20.0, truth=bench.probe, field=bench.field)
    src = SimTime(SimulatedProbeSource(probe, speed=SPEED))
    ctl = WorkflowController()
    win = MainWindow(ctl, source_factory=lambda k, p, b: (src, StandOperator(src, bench=bench, seed=112)),
                     work_dir=str(tmp_path))
    qtbot.addWidget(win)
    win.show()
    try:
        win.connect_page.sim.setChecked(True)
        win.connect_page.connect_btn.click()
        qtbot.waitUntil(lambda: ctl.link_ok, timeout=5000)
        win.connect_page.next_btn.click()
        win.details_page.site.setText("Simulated stand")
        win.details_page.start_btn.click()
        cp = win.capture_page
        cp.auto.setChecked(True)
        bases = set()
        for _ in range(60):
            p = ctl.current
            if ctl.step != Step.CAPTURE or p is None or p.stage == STAGE_VERIFY:
                break
            cp.move_btn.click()                      # the operator sets the stand, nothing else
            qtbot.waitUntil(lambda pid=p.id: ctl.session.position(pid) is not None, timeout=20000)
            bases.add(ctl.live.basis)
        cal = [q for q in ctl.session.positions if q.stage != STAGE_VERIFY]
        warned = [q.id for q in cal if not q.extra["check"]["ok"] or q.extra.get("override_reason")]
        auto = sum(bool(q.extra.get("auto_capture")) for q in cal)
        print(f"large-offset, GUI: {auto} of 48 positions captured in auto mode, {len(warned)} with a warning")
        assert len(cal) == 48 and auto == 48 and warned == []
        assert "preliminary" in bases or "full" in bases
    finally:
        win.close()
        ctl.shutdown()
