"""A bench PC's screen: every page usable at 1280x720 and 1366x768, and the capture keys
that work wherever the focus is (the operator's hands are on the stand)."""

from __future__ import annotations

import os

import pytest
from PySide6.QtCore import QRect, Qt

from app.core.session import read_session
from app.workflow.controller import Step

SCREENS = [(1280, 720), (1366, 768)]


@pytest.mark.gui
def test_the_window_fits_a_720_line_screen(gui):
    assert gui.win.minimumSizeHint().height() <= 650
    assert gui.win.minimumSize().height() <= 650


@pytest.mark.gui
@pytest.mark.parametrize("screen", SCREENS, ids=lambda s: f"{s[0]}x{s[1]}")
def test_every_page_shows_whole_on_a_small_screen(gui, qtbot, screen):
    """No page needs more than the window gives it: nothing clipped, at most a scroll bar
    where a page is taller (never wider) than the free area."""
    w = gui.win
    w.fit_to(QRect(0, 0, *screen))
    shots = os.environ.get("INCLICAL_SCREENSHOTS")
    for step in Step:
        page = w.pages[step]
        w.stack.setCurrentWidget(page)
        gui.run(0.2)
        qtbot.wait(30)  # the layout settles in the event loop
        assert w.page_scroll.horizontalScrollBar().maximum() == 0, step
        assert w.page_scroll.verticalScrollBar().maximum() == 0, (
            step,
            w.stack.minimumSizeHint(),
            w.stack.size(),
            w.page_scroll.viewport().size(),
            [(s, p.minimumSizeHint(), p.sizeHint()) for s, p in w.pages.items()],
        )
        viewport = w.page_scroll.viewport().size()
        need = page.minimumSizeHint()
        assert need.width() <= viewport.width(), (step, need, viewport)
        assert need.height() <= viewport.height(), (step, need, viewport)
        if shots:
            w.grab().save(os.path.join(shots, f"{step.value}-{screen[0]}x{screen[1]}.png"))


@pytest.mark.gui
def test_space_captures_wherever_the_focus_is(gui, qtbot):
    gui.start_session()
    cp = gui.win.capture_page
    gui.settle()
    assert cp.capture_btn.isEnabled()
    assert "[Space]" in cp.capture_btn.text()
    gui.win.steps.setFocus()  # focus anywhere but the button
    qtbot.keyClick(gui.win, Qt.Key.Key_Space)
    assert [p.id for p in read_session(gui.ctl.session_path).positions] == ["A0-0"]


@pytest.mark.gui
def test_the_capture_key_does_nothing_while_the_probe_moves(gui, qtbot):
    gui.start_session()
    cp = gui.win.capture_page
    gui.ctl.move_stand()
    gui.run(0.5)
    assert not cp.capture_btn.isEnabled()
    qtbot.keyClick(gui.win, Qt.Key.Key_Return)
    assert read_session(gui.ctl.session_path).positions == []


@pytest.mark.gui
def test_the_capture_keys_are_inactive_on_other_pages(gui, qtbot):
    """Space on the details page types into its fields; it must not capture anything."""
    w = gui.win
    w.connect_page.sim.setChecked(True)
    w.connect_page.connect_btn.click()
    gui.run(3.0)
    w.connect_page.next_btn.click()
    assert w.stack.currentWidget() is w.details_page
    qtbot.keyClick(w, Qt.Key.Key_Space)
    assert gui.ctl.step == Step.DETAILS
