"""The complete flow in simulator mode, offscreen: connect → details → 48 positions →
verification → solve (the real solver, in its worker) → results → export (calibration.json
and the certificate), with a screenshot of every page, each checked not to be blank.

The simulator is the probe layer's SimulatedProbeSource run 20× faster than real time. Its
frames are stamped with their arrival time, which at 400 frames/s on a busy machine comes
in bursts; `SimTime` re-stamps them with the probe's own clock (sequence / rate), so the
still detector sees the 2 s windows an operator's probe gives at real speed.
Set INCLICAL_SHOT_DIR to keep the screenshots somewhere to look at.
"""

from __future__ import annotations

import json
import os
import shutil
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from PySide6.QtGui import QImage

from app.gui.main_window import MainWindow
from app.probe.simprobe import SimulatedProbeSource
from app.workflow.controller import Step, WorkflowController
from app.workflow.sources import StandOperator

SPEED = 20.0


class SimTime:
    """The simulated probe with frames timed by the probe's clock instead of arrival."""

    def __init__(self, src: SimulatedProbeSource) -> None:
        self.src = src
        self.probe = src.probe
        self._n = 0
        self._last: int | None = None

    def start(self) -> None:
        self.src.start()

    def stop(self) -> None:
        self.src.stop()

    @property
    def state(self):
        return self.src.state

    def command_attitude(self, z: float, a: float, t: float) -> float:
        return self.src.command_attitude(z, a, t)

    def poll(self, max_frames=None):
        out = []
        for f in self.src.poll(max_frames):
            self._n += 1 if self._last is None else (f.seq - self._last) % 65536
            self._last = f.seq
            out.append(replace(f, t=self._n / self.probe.rate_hz))
        return out


def not_blank(path: Path) -> tuple[bool, str]:
    """A real page: many colours, and a good share of the pixels differ from the background."""
    img = QImage(str(path)).convertToFormat(QImage.Format.Format_RGB32)
    w, h = img.width(), img.height()
    arr = np.frombuffer(img.constBits(), np.uint32, count=img.bytesPerLine() // 4 * h).reshape(h, -1)[:, :w]
    colours, counts = np.unique(arr, return_counts=True)
    background = counts.max() / arr.size
    return (
        w > 200 and h > 200 and len(colours) > 40 and background < 0.9,
        f"{w}x{h}, {len(colours)} colours, background {background:.0%}",
    )


@pytest.mark.slow
def test_full_calibration_in_simulator_mode(qtbot, tmp_path):
    shots = tmp_path / "shots"
    shots.mkdir()
    src = SimTime(SimulatedProbeSource(seed=4, rate_hz=20.0, speed=SPEED))
    ctl = WorkflowController()
    win = MainWindow(ctl, source_factory=lambda k, p, b: (src, StandOperator(src, seed=104)), work_dir=str(tmp_path))
    qtbot.addWidget(win)
    win.resize(1280, 900)
    win.show()
    taken: list[Path] = []

    def shot(name: str) -> None:
        qtbot.wait(120)  # let the plot timer repaint
        p = shots / f"{len(taken):02d}-{name}.png"
        assert win.grab().save(str(p))
        taken.append(p)

    try:
        shot("connect")
        win.connect_page.sim.setChecked(True)
        win.connect_page.connect_btn.click()
        qtbot.waitUntil(lambda: ctl.link_ok, timeout=5000)
        win.connect_page.next_btn.click()
        assert win.stack.currentWidget() is win.details_page
        win.details_page.site.setText("Simulated stand")
        shot("details")
        win.details_page.start_btn.click()
        assert ctl.step == Step.CAPTURE, win.details_page.message.text()
        cp = win.capture_page
        verified = 0

        def capture_until_solve() -> None:
            nonlocal verified
            for _ in range(80):
                if ctl.step != Step.CAPTURE:
                    return
                p = ctl.current
                cp.move_btn.click()
                qtbot.waitUntil(lambda: cp.capture_btn.isEnabled(), timeout=15000)
                if p.id in ("A1-3", "M-9", "V-1") and not any(p.id in t.name for t in taken):
                    shot(f"capture-{p.id}")
                cp.capture_btn.click()
                assert ctl.session.position(p.id) is not None, cp.message.text()
                if p.stage == "verification":
                    verified += 1
                    if verified == 4:
                        cp.finish_btn.click()

        capture_until_solve()
        assert ctl.step == Step.SOLVE and win.stack.currentWidget() is win.solve_page
        s = json.loads(ctl.session_path.read_text())
        assert len(s["positions"]) == 52 and len({p["id"] for p in s["positions"]}) == 52
        sp = win.solve_page
        rp = win.results_page
        with qtbot.waitSignal(ctl.solveFinished, timeout=120000):
            sp.solve_btn.click()
            shot("solve-running")
        assert win.stack.currentWidget() is rp
        if not ctl.calibration.accepted:  # as the operator would: redo what the gates name
            redo = [p.id for p in ctl.plan if p.id in ctl.suspects]
            assert redo and rp.reasons.rowCount() >= len(redo)
            rp.redo_btn.click()
            capture_until_solve()
            assert ctl.step == Step.SOLVE
            with qtbot.waitSignal(ctl.solveFinished, timeout=120000):
                sp.solve_btn.click()
        assert rp.verdict.text() == "Calibration accepted", [g.message for g in ctl.calibration.gate_failures]
        for k in range(rp.tabs.count()):
            rp.tabs.setCurrentIndex(k)
            shot(f"results-{k}")
        assert rp.ver_table.rowCount() == 4
        rp.export_btn.click()
        ep = win.export_page
        out = tmp_path / "export"
        ep.outdir.setText(str(out))
        with qtbot.waitSignal(ctl.exportFinished, timeout=120000) as sig:
            ep.export_btn.click()
        assert sig.args[1] == 0
        shot("export")
        exported = Path(sig.args[0])  # a folder of its own under the one chosen
        assert exported.parent == out and exported.name.endswith("-01")
        assert ep.registered.new and not ep.registered.pending
        doc = json.loads((exported / "calibration.json").read_text())
        assert doc["accepted"] and (exported / "certificate.pdf").stat().st_size > 1000
        assert [v["id"] for v in doc["verification"]] == ["V-0", "V-1", "V-2", "V-3"]
    finally:
        ctl.shutdown()
    for p in taken:
        ok, why = not_blank(p)
        assert ok, f"{p.name} looks blank: {why}"
    assert len(taken) == 2 + 3 + 1 + win.results_page.tabs.count() + 1
    keep = os.environ.get("INCLICAL_SHOT_DIR")
    if keep:
        Path(keep).mkdir(parents=True, exist_ok=True)
        for p in taken:
            shutil.copy(p, Path(keep) / p.name)
