"""What the operator sees at 1280x720, in both languages: nothing cut off on the capture page
at any stage, a stability line that never says "ready" beside a disabled Capture button, the
dials' titles alike and fitting their views, result plots whose curves' names sit above them
(not over them) and whose ticks read as plain numbers."""

from __future__ import annotations

import functools
from pathlib import Path

import numpy as np
import pyqtgraph as pg
import pytest
from PySide6.QtCore import QLocale, QRect
from PySide6.QtGui import QFontMetrics
from PySide6.QtWidgets import QAbstractButton, QLabel, QWidget
from results_window import results_window

from app.core.session import read_session
from app.gui.i18n import install_translators
from app.gui.main_window import MainWindow
from app.probe.simprobe import SteppedProbeSource
from app.workflow.controller import WorkflowController
from app.workflow.sources import StandOperator

LANGS = ("en", "ru")


@pytest.fixture(params=LANGS)
def lang(request, qapp):
    locale_before = QLocale()
    translators = install_translators(qapp, request.param)
    yield request.param
    for t in translators:
        qapp.removeTranslator(t)
    QLocale.setDefault(locale_before)


class Bench:
    """The workstation at 1280x720 on the hand-turned simulator, in the test's language."""

    def __init__(self, qtbot, tmp_path: Path, lang: str) -> None:
        self.qtbot = qtbot
        self.clock = [0.0]
        self.src = SteppedProbeSource(seed=3, rate_hz=20.0, clock=lambda: self.clock[0])
        self.ctl = WorkflowController(lang=lang)
        self.win = MainWindow(
            self.ctl,
            source_factory=lambda k, p, b: (self.src, StandOperator(self.src, seed=11)),
            work_dir=str(tmp_path),
        )
        qtbot.addWidget(self.win)
        self.win.fit_to(QRect(0, 0, 1280, 720))
        self.win.show()

    def run(self, seconds: float) -> None:
        for _ in range(int(round(seconds / 0.05))):
            self.clock[0] += 0.05
            self.ctl.drain()
        self.win.capture_page.refresh_live()
        self.qtbot.wait(30)  # the layout settles in the event loop

    def start(self) -> None:
        w = self.win
        w.connect_page.sim.setChecked(True)
        w.connect_page.connect_btn.click()
        self.run(3.0)
        w.connect_page.next_btn.click()
        w.details_page.start_btn.click()
        assert w.stack.currentWidget() is w.capture_page, w.details_page.message.text()


@pytest.fixture
def bench(qtbot, tmp_path, lang):
    b = Bench(qtbot, tmp_path, lang)
    yield b
    b.ctl.shutdown()


def cut_off(root: QWidget) -> list[tuple[str, tuple[int, int], tuple[int, int]]]:
    """Visible labels and buttons smaller than their text: (text, size, needed). A wrapped label
    needs the height its lines take at its width; any other, its size hint."""
    out = []
    for w in root.findChildren(QWidget):
        if not w.isVisible() or not isinstance(w, (QLabel, QAbstractButton)) or not w.text():
            continue
        if isinstance(w, QLabel) and w.wordWrap():
            need = (w.width(), w.heightForWidth(w.width()))
        else:
            hint = w.sizeHint()
            need = (hint.width(), hint.height())
        if w.width() + 1 < need[0] or w.height() + 1 < need[1]:
            out.append((w.text()[:50], (w.width(), w.height()), need))
    return out


@pytest.mark.gui
@pytest.mark.parametrize("pid", ["A0-0", "A1-3", "M-9", "V-4"])
def test_nothing_on_the_capture_page_is_cut_off_at_1280x720(bench, pid):
    """At a verification position the prompt (two lines in Russian), the quadrant's entry and a
    two-line position warning all fit; they squeezed the prompt and the readout to half lines."""
    bench.start()
    bench.ctl.goto(pid)
    bench.run(2.5)  # the probe rests where it was: the check warns at length
    cp = bench.win.capture_page
    if pid == "V-4":
        assert cp.quadrant.isVisible() and cp.warning.text()
    assert cut_off(cp) == []
    assert bench.win.page_scroll.verticalScrollBar().maximum() == 0  # and still no scrolling


@pytest.mark.gui
def test_still_but_misplaced_never_reads_ready_to_capture(bench, lang):
    """The probe still at the wrong attitude: Capture is disabled, and the line above it says
    why instead of "Still — ready to capture" in green."""
    bench.start()
    bench.ctl.goto("A1-3")  # the probe rests at A0-0's attitude
    bench.run(2.5)
    cp = bench.win.capture_page
    assert bench.ctl.detector.still and not bench.ctl.check.ok
    assert not cp.capture_btn.isEnabled() and cp.override_btn.isEnabled()
    ready = {"en": "ready to capture", "ru": "можно записывать"}[lang]
    assert ready not in cp.stability.text()
    assert {"en": "not at the asked position", "ru": "не в заданном положении"}[lang] in cp.stability.text()


@pytest.mark.gui
def test_a_verification_position_says_it_waits_for_the_quadrant(bench, lang):
    """Still at a verification position with no quadrant reading: Capture is disabled, and the
    stability line asks for the reading (it said "ready to capture")."""
    bench.start()
    bench.ctl.goto("V-0")
    bench.ctl.set_quadrant(None)
    bench.run(2.5)
    cp = bench.win.capture_page
    assert bench.ctl.detector.still and not cp.capture_btn.isEnabled()
    assert {"en": "quadrant", "ru": "квадрант"}[lang] in cp.stability.text()
    cp.capture_btn.click()
    assert read_session(bench.ctl.session_path).positions == []


@pytest.mark.gui
def test_the_dials_titles_share_one_font_and_fit_their_views(bench):
    """Each of the three titles was drawn a point smaller than the one before; now one font,
    and each title fits its third of the view at 1280x720."""
    bench.start()
    view = bench.win.capture_page.view
    fm = QFontMetrics(view.title_font())
    assert view.title_font().pointSize() == max(7, view.font().pointSize() - 1)
    for title in view.titles():
        assert fm.horizontalAdvance(title) <= view.width() / 3 - 4, (title, view.width())
    # the dial's label sits above its ring: a needle at 0° can no longer cover it
    rect = view.dial_label_rect(view.rect().center().toPointF(), 50.0)
    assert rect.bottom() <= view.rect().center().y() - 50.0


@functools.cache
def _solved():
    """One simulated session and its calibration for the results tests (a solve takes seconds)."""
    from app.core.simulate import simulate_session
    from app.core.solver import solve

    session, _truth = simulate_session(2, verification=True)
    return session, solve(session)


def _results(qtbot, lang: str):
    session, cal = _solved()
    ctl, win = results_window(qtbot, lang, cal, session)
    return ctl, win, cal


@pytest.mark.gui
def test_result_plots_name_their_curves_above_them_and_read_plainly(qtbot, lang):
    """The nonlinearity plots' legend covered the curves' ends and ran past the plot's edge in
    Russian; the residual axis read "8e-05". Now: the names in the title in the curves' colours,
    the certificate's words for the axes, residuals in 10⁻³ of the unit field."""
    ctl, win, cal = _results(qtbot, lang)
    try:
        rp = win.results_page
        words = {
            "en": ("half-space +", "half-space −", "normalised projection", "correction, %"),
            "ru": ("полупространство +", "полупространство −", "нормированная проекция", "поправка, %"),
        }[lang]
        for k in (1, 2, 3, 4):
            rp.tabs.setCurrentIndex(k)
            qtbot.wait(30)
        plots = [*rp.nl_plots["accelerometer"].values(), *rp.nl_plots["magnetometer"].values()]
        for w in (*plots, rp.res_plot, rp.ver_plot):
            assert w.getPlotItem().legend is None
        for w in plots:
            title = w.getPlotItem().titleLabel.text
            assert words[0] in title and words[1] in title
            assert w.getPlotItem().getAxis("bottom").labelText == words[2]
            assert w.getPlotItem().getAxis("left").labelText == words[3]
        bars = [i for i in rp.res_plot.getPlotItem().items if isinstance(i, pg.BarGraphItem)]
        heights = np.asarray(bars[0].opts["height"], float)
        worst = max(abs(p.residual) for p in cal.fit.positions if p.residual is not None)
        assert heights.max() == pytest.approx(1e3 * worst)
        left = rp.res_plot.getPlotItem().getAxis("left")
        ticks = [v for level in left.tickValues(0.0, float(heights.max()), 400) for v in level[1]]
        assert not [t for t in left.tickStrings(ticks, 1.0, 0.01) if "e" in t.lower()]
        assert "10⁻³" in left.labelText
        # the count after its noun in Russian: "(положений: 4)", never "(4 положений)"
        n = len(cal.verification)
        assert {"en": f"({n} positions)", "ru": f"(положений: {n})"}[lang] in rp.figures.text()
    finally:
        ctl.shutdown()


@pytest.mark.gui
def test_cable_pulled_the_readout_stops_showing_the_last_angles(bench, lang):
    """With the link down the readout kept the last frames' angles as if live, and the dials
    their blue needle; it says there is no link now, and shows the angles again once back."""
    bench.start()
    cp = bench.win.capture_page
    bench.run(1.0)
    assert cp.live_zenith.text().endswith("°") and cp.view.live is not None
    bench.src.pull_cable()
    bench.run(0.3)
    word = {"en": "no link", "ru": "нет связи"}[lang]
    for w in (cp.live_zenith, cp.live_azimuth, cp.live_toolface, cp.live_temp):
        assert w.text() == word
    assert cp.view.live is None
    bench.src.plug_cable()
    bench.run(1.0)
    assert cp.live_zenith.text().endswith("°") and cp.view.live is not None
