"""Auto mode in the workstation on a probe of every simulator family (issue 7 point 5).

The simulated operator only presses *Move the stand* — motion, the sway as the stand
settles, hand tremor, garbage on the line and frames dropped on the wire — and the wizard
captures each of the 48 calibration positions by itself, with no warning, the checks
turning to the preliminary calibration once stage 1 is in. The probe runs on a clock the
test turns (simulated minutes in seconds), so a whole calibration per family stays cheap.
"""

from __future__ import annotations

import pytest
from PySide6.QtCore import QCoreApplication

from app.core.families import FAMILIES
from app.core.plan import STAGE_VERIFY
from app.core.simulate import Bench
from app.gui.main_window import MainWindow
from app.probe.simprobe import SimulatedProbe, SteppedProbeSource
from app.workflow.controller import Step, WorkflowController
from app.workflow.sources import StandOperator

#: sim seconds a position may take from the move to its capture before the test gives up
POSITION_DEADLINE_S = 30.0
#: frames per second: the low end of what probes stream (formats.md: 10–50), to keep it cheap
RATE_HZ = 10.0


def _auto_calibration(qtbot, tmp_path, family: str, seed: int) -> tuple[WorkflowController, set[str]]:
    bench = Bench.random(seed, family)
    clock = [0.0]
    src = SteppedProbeSource(
        SimulatedProbe(seed, RATE_HZ, truth=bench.probe, field=bench.field), clock=lambda: clock[0]
    )
    ctl = WorkflowController()
    win = MainWindow(
        ctl,
        source_factory=lambda k, p, b: (src, StandOperator(src, bench=bench, seed=seed + 1)),
        work_dir=str(tmp_path),
    )
    qtbot.addWidget(win)
    win.show()

    def run(seconds: float, dt: float = 0.1) -> None:
        for _ in range(int(round(seconds / dt))):
            clock[0] += dt
            ctl.drain()
        QCoreApplication.processEvents()  # the bench calibration's result, the pages

    win.connect_page.sim.setChecked(True)
    win.connect_page.connect_btn.click()
    run(2.0)
    win.connect_page.next_btn.click()
    win.details_page.start_btn.click()
    assert ctl.step == Step.CAPTURE, win.details_page.message.text()
    cp = win.capture_page
    cp.auto.setChecked(True)
    bases: set[str] = set()
    for k in range(48):
        p = ctl.current
        assert ctl.step == Step.CAPTURE and p is not None and p.stage != STAGE_VERIFY, (family, k)
        cp.move_btn.click()  # the operator sets the stand, nothing else
        if k % 5 == 1:
            src.probe.inject("drop", count=3)  # frames lost on the wire
        if k % 7 == 3:
            src.probe.inject("noise", duration_s=0.5)  # garbage on the line
        t_end = clock[0] + POSITION_DEADLINE_S
        while ctl.session.position(p.id) is None and clock[0] < t_end:
            run(1.0)
        assert ctl.session.position(p.id) is not None, (family, p.id, ctl.check_warning(), cp.stability.text())
        bases.add(ctl.live.basis)
        if k == 23:  # stage 1 in: wait for the preliminary calibration
            qtbot.waitUntil(lambda: ctl.bench.basis == "preliminary", timeout=20000)
    cp.refresh_live()
    return ctl, bases


@pytest.mark.parametrize("family", FAMILIES)
def test_auto_mode_captures_all_48_positions_of_every_family_without_a_warning(qtbot, tmp_path, family):
    ctl, bases = _auto_calibration(qtbot, tmp_path, family, 20 + FAMILIES.index(family))
    try:
        cal = [q for q in ctl.session.positions if q.stage != STAGE_VERIFY]
        warned = [q.id for q in cal if not q.extra["check"]["ok"] or q.extra.get("override_reason")]
        auto = sum(bool(q.extra.get("auto_capture")) for q in cal)
        print(f"{family}, GUI: {auto} of 48 positions captured in auto mode, {len(warned)} with a warning")
        assert len(cal) == 48 and auto == 48 and warned == [] and ctl.suspects == {}
        assert "preliminary" in bases  # stage 2 checked against stage 1's calibration
    finally:
        ctl.shutdown()
