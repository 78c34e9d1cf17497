"""A bench operator's first day and every day after it: the workstation remembers its settings,
writes into the user's data folder without ever replacing a file, says why a folder cannot be
written, lists the serial ports and explains "Permission denied", has File and Help menus, names
the session in its title and asks before quitting mid-session."""

from __future__ import annotations

import errno
import os
import subprocess
import sys
from pathlib import Path

import pytest
import serial
from gui_dialogs import answer_next_dialog
from PySide6.QtCore import QPoint, QRect, Qt

from app.gui import main as gui_main
from app.gui.main_window import MainWindow
from app.gui.settings import WorkstationSettings
from app.workflow.controller import Step, WorkflowController

ROOT = Path(__file__).resolve().parents[2]


def _window(qtbot, gui=None, **kw) -> MainWindow:
    """A window as `inclical gui` makes it (settings and folders from the environment)."""
    factory = (lambda k, p, b: (gui.src, gui.operator)) if gui is not None else None
    win = MainWindow(WorkflowController(), source_factory=factory, **kw)
    qtbot.addWidget(win)
    win.show()
    return win


def _close(win: MainWindow) -> None:
    win.close()
    win.ctl.shutdown()


# ---------------------------------------------------------------------------- settings
def test_what_the_operator_set_is_there_at_the_next_start(qtbot, user_dirs, tmp_path):
    win = _window(qtbot)
    c, d = win.connect_page, win.details_page
    c.set_port("socket://127.0.0.1:7000")
    c.baud.setCurrentText("57600")
    d.operator.setText("Иванова А. П.")
    d.stand.setText("УКИ-2 №17")
    d.site.setText("Tver lab, room 3")
    d.lat.setValue(56.8587)
    d.lon.setValue(35.9176)
    d.set_sessions_dir(str(tmp_path / "my sessions"))
    win.export_page.outdir.setText(str(tmp_path / "my calibrations"))
    win.choose_language("ru")
    win.resize(720, 540)  # within the offscreen screen (800x600): restoreGeometry keeps a window on its screen
    size = win.size()
    _close(win)
    ini = user_dirs["config"] / "workstation.ini"
    assert ini.is_file()

    again = _window(qtbot)
    c, d = again.connect_page, again.details_page
    assert c.port_text() == "socket://127.0.0.1:7000" and c.baud.currentText() == "57600"
    assert (d.operator.text(), d.stand.text(), d.site.text()) == ("Иванова А. П.", "УКИ-2 №17", "Tver lab, room 3")
    assert (d.lat.value(), d.lon.value()) == (56.8587, 35.9176)
    assert d.sessions_dir == str(tmp_path / "my sessions")
    assert Path(d.path.text()).parent == tmp_path / "my sessions"
    assert again.export_page.outdir.text() == str(tmp_path / "my calibrations")
    assert again.size() == size
    assert gui_main._remembered_language(WorkstationSettings()) == "ru"
    _close(again)


def test_a_simulator_run_is_remembered_as_one(qtbot, gui):
    gui.win.connect_page.sim.setChecked(True)
    gui.win.connect_page.connect_btn.click()
    _close(gui.win)
    again = _window(qtbot)
    assert again.connect_page.sim.isChecked()
    _close(again)


def test_a_settings_file_that_cannot_be_written_is_said_in_the_status_bar(qtbot, user_dirs):
    user_dirs["config"].parent.mkdir(parents=True, exist_ok=True)
    user_dirs["config"].write_text("a file where the folder should be")
    win = _window(qtbot)
    win.remember()
    assert "Settings not saved" in win.statusBar().currentMessage()
    assert "workstation.ini" in win.statusBar().currentMessage()
    _close(win)


def test_an_unknown_remembered_language_falls_back_to_the_system_one(user_dirs):
    st = WorkstationSettings()
    st.set("ui/language", "de")
    assert st.save() is None
    assert gui_main._remembered_language(WorkstationSettings()) is None


# ----------------------------------------------------------------- folders and files
def test_sessions_go_to_the_data_folder_one_file_per_probe_and_day(qtbot, gui, user_dirs):
    """Without a work_dir (as `inclical gui` starts): the user's data folder; the second probe of
    the day gets a file of its own, and the calibrations folder is there too."""
    win = _window(qtbot, gui)
    win.ask_before_quit = False
    win.connect_page.sim.setChecked(True)
    win.connect_page.connect_btn.click()
    gui.run(3.0)
    win.connect_page.next_btn.click()
    d = win.details_page
    d.serial.setText("A-17")
    first = Path(d.path.text())
    assert first.parent == user_dirs["data"] / "sessions"
    assert first.name.startswith("A-17-") and first.name.endswith("-01.session.json")
    d.start_btn.click()
    assert win.ctl.session_path == first and first.is_file()
    assert win.export_page.outdir.text() == str(user_dirs["data"] / "calibrations")
    win.new_session()
    d.serial.setText("A-17")
    assert Path(d.path.text()).name.endswith("-02.session.json")
    d.start_btn.click()
    assert win.ctl.session_path.name.endswith("-02.session.json")
    assert first.is_file()
    _close(win)


@pytest.fixture
def read_only_dir(tmp_path):
    """A folder nobody may write to: chmod for a user, a read-only tmpfs for root (which chmod
    does not stop)."""
    d = tmp_path / "read-only"
    d.mkdir()
    if os.geteuid() != 0:
        d.chmod(0o555)
        yield d
        d.chmod(0o755)
        return
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", "ro,size=64k", "tmpfs", str(d)], capture_output=True, text=True)
    if r.returncode:
        pytest.skip(f"cannot mount a read-only tmpfs here: {r.stderr.strip()}")
    try:
        yield d
    finally:
        subprocess.run(["umount", "-l", str(d)], capture_output=True)


def _expected_error(d: Path) -> str:
    return os.strerror(errno.EROFS if os.geteuid() == 0 else errno.EACCES)


def test_an_unwritable_sessions_folder_is_named_in_a_dialog(qtbot, gui, read_only_dir):
    w = gui.win
    w.connect_page.sim.setChecked(True)
    w.connect_page.connect_btn.click()
    gui.run(3.0)
    w.connect_page.next_btn.click()
    w.details_page.set_sessions_dir(str(read_only_dir / "sessions"))
    seen: list = []
    answer_next_dialog(qtbot, "OK", seen)
    w.details_page.start_btn.click()
    assert len(seen) == 1
    name, title, text, _info = seen[0]
    assert name == "unwritable" and title == "Folder not writable"
    assert str(read_only_dir / "sessions") in text and _expected_error(read_only_dir) in text
    assert gui.ctl.session is None and gui.ctl.step == Step.DETAILS
    assert _expected_error(read_only_dir) in w.details_page.message.text()


def test_an_unwritable_calibrations_folder_is_named_in_a_dialog(qtbot, gui, captured_session, read_only_dir):
    gui.resume_captured_session(captured_session)
    with qtbot.waitSignal(gui.ctl.solveFinished, timeout=120000):
        gui.win.solve_page.solve_btn.click()
    gui.win.results_page.export_btn.click()
    ep = gui.win.export_page
    ep.outdir.setText(str(read_only_dir))
    seen: list = []
    answer_next_dialog(qtbot, "OK", seen)
    ep.export_btn.click()
    assert [s[0] for s in seen] == ["unwritable"]
    assert str(read_only_dir) in seen[0][2] and _expected_error(read_only_dir) in seen[0][2]
    assert not gui.ctl.export_running and ep.export_btn.isEnabled()
    assert "Export failed" in ep.message.text()


# ------------------------------------------------------------------------ the port
class _FakePort:
    def __init__(self, device: str, description: str, hwid: str) -> None:
        self.device, self.description, self.hwid = device, description, hwid


def test_the_connect_page_lists_the_ports_and_refresh_finds_a_new_one(qtbot, monkeypatch):
    ports = [_FakePort("/dev/ttyS0", "n/a", "n/a")]
    monkeypatch.setattr(serial.tools.list_ports, "comports", lambda: list(ports))
    win = _window(qtbot)
    c = win.connect_page
    assert [c.port.itemText(i) for i in range(c.port.count())] == ["/dev/ttyS0"]
    assert c.port_text() == ""  # a board's bare UART is not chosen for the operator
    ports.append(_FakePort("/dev/ttyUSB0", "CP2102 USB to UART Bridge Controller", "USB VID:PID=10C4:EA60"))
    c.refresh_ports_btn.click()
    assert [c.port.itemText(i) for i in range(c.port.count())] == ["/dev/ttyS0", "/dev/ttyUSB0"]
    assert c.port_text() == "/dev/ttyUSB0"  # the one adapter plugged in
    assert "CP2102" in c.port_info.text()
    c.set_port("loop://")  # a URL typed by hand still opens
    c.refresh_ports_btn.click()
    assert c.port_text() == "loop://"
    c.connect_btn.click()
    assert win.ctl.source is not None, c.message.text()
    _close(win)


def _deny(url, **_kw):
    raise serial.SerialException(errno.EACCES, f"could not open port {url}: [Errno 13] Permission denied: '{url}'")


def test_permission_denied_explains_the_dialout_group(qtbot, monkeypatch):
    monkeypatch.setattr(serial, "serial_for_url", _deny)
    monkeypatch.setattr(sys, "platform", "linux")
    win = _window(qtbot)
    c = win.connect_page
    c.serial.setChecked(True)
    c.set_port("/dev/ttyUSB0")
    c.connect_btn.click()
    text = c.message.text()
    assert win.ctl.source is None and c.message.isVisible()
    assert "Permission denied" in text and "/dev/ttyUSB0" in text
    assert "dialout" in text and "sudo usermod -aG dialout $USER" in text and "log out and in" in text
    _close(win)


@pytest.mark.skipif(
    not hasattr(os, "geteuid") or os.geteuid() == 0, reason="root opens any device whatever its permissions"
)
def test_a_pty_without_permissions_explains_the_dialout_group(qtbot):
    master, slave = os.openpty()
    name = os.ttyname(slave)
    try:
        os.chmod(name, 0)
        win = _window(qtbot)
        win.connect_page.set_port(name)
        win.connect_page.connect_btn.click()
        assert "sudo usermod -aG dialout $USER" in win.connect_page.message.text()
        _close(win)
    finally:
        os.close(slave)
        os.close(master)


# --------------------------------------------------------------------------- menus
def test_the_title_names_the_session_file_and_new_lets_it_go(gui):
    w = gui.win
    gui.start_session()
    name = gui.ctl.session_path.name
    assert w.windowTitle().startswith(name)
    w.new_action.trigger()
    assert gui.ctl.session is None and gui.ctl.step == Step.DETAILS
    assert w.details_page.serial.text() == "" and name not in w.windowTitle()


def test_open_recent_resumes_a_session_and_drops_a_vanished_one(qtbot, gui, tmp_path):
    gui.start_session()
    gui.capture_next(2)
    path = gui.ctl.session_path
    _close(gui.win)
    win = _window(qtbot, gui)
    win.ask_before_quit = False
    win._fill_recent()
    entries = [a.text() for a in win.recent_menu.actions() if a.text() and not a.isSeparator()]
    assert entries[0] == str(path.resolve())
    win.recent_menu.actions()[0].trigger()
    assert win.ctl.session_path == path.resolve() and win.ctl.current.id == "A0-2"
    assert win.windowTitle().startswith(path.name)
    win.ctl.close_session()
    gone = tmp_path / "gone.session.json"
    win.settings.add_recent(gone)
    seen: list = []
    answer_next_dialog(qtbot, None, seen)
    assert not win.open_path(str(gone.resolve()))
    assert "not there any more" in seen[0][2]
    assert str(gone.resolve()) not in win.settings.recent_sessions()
    _close(win)


def test_open_a_recording_replays_it_into_a_new_session(qtbot, gui, tmp_path, user_dirs, monkeypatch):
    monkeypatch.syspath_prepend(str(ROOT / "tests" / "workflow"))
    from simrec import make_recording

    from app.core.plan import calibration_plan

    rec = make_recording(tmp_path / "short.inclrec", positions=calibration_plan()[:3], events=True)
    seen: list = []
    answer_next_dialog(qtbot, None, seen)
    assert gui.win.open_path(str(rec))
    session = gui.ctl.session_path
    assert session.parent == tmp_path / "sessions" and session.is_file()
    assert gui.ctl.positions.captured_count() == 3 and gui.ctl.current.id == "A0-3"
    assert "ends at" in seen[0][2] and str(session) in seen[0][2]
    assert gui.ctl.source is None  # the recording's stand-in link is gone; connect the probe


def test_f1_opens_the_manual_shipped_with_the_program(gui, qtbot):
    qtbot.keyClick(gui.win, Qt.Key.Key_F1)
    manual = gui.win._manual
    assert manual is not None and manual.isVisible()
    text = manual.text.toPlainText()
    assert "operator's manual" in text and "sudo usermod -aG dialout $USER" in text and "Ctrl+Q" in text
    manual.close()


def test_the_russian_manual_is_russian(qtbot):
    from app.gui.manual import manual_text

    text = manual_text("ru")
    assert "руководство оператора" in text and "dialout" in text
    assert "Permission denied" in text  # the system's own message, quoted as the operator sees it


def test_ctrl_q_asks_mid_session_and_cancel_keeps_the_window(gui, qtbot):
    w = gui.win
    gui.start_session()
    gui.capture_next(1)
    w.ask_before_quit = True
    seen: list = []
    answer_next_dialog(qtbot, "Cancel", seen)
    w.quit_action.trigger()
    assert [s[0] for s in seen] == ["quit-question"]
    assert "1 of" in seen[0][2] and "already saved" in seen[0][3]
    assert w.isVisible() and gui.ctl.session is not None
    answer_next_dialog(qtbot, "Quit", seen)
    w.quit_action.trigger()
    assert len(seen) == 2 and not w.isVisible()
    assert gui.ctl.source is None  # shut down in order: the link closed,
    other = WorkflowController()  # the session's lock released
    other.open_session(gui.ctl.session_path)
    assert other.positions.captured_count() == 1
    other.shutdown()


def test_no_question_when_nothing_is_open_or_the_export_is_done(gui, qtbot):
    w = gui.win
    w.ask_before_quit = True
    assert not w.mid_session()
    w.close()
    assert not w.isVisible()


def test_a_signal_closes_without_asking(gui, qtbot):
    gui.start_session()
    gui.win.ask_before_quit = True
    from app.gui.main_window import close_without_asking

    close_without_asking()
    assert not gui.win.isVisible()


# ------------------------------------------------------------------------ tooltips
def test_the_stand_values_say_what_they_mean_and_their_unit(gui):
    gui.start_session()
    cp, d = gui.win.capture_page, gui.win.details_page
    for widget in (
        cp.dial_zenith,
        cp.dial_limb,
        cp.dial_mark,
        cp.live_zenith,
        cp.live_azimuth,
        cp.live_toolface,
        cp.quadrant,
        d.limb,
        d.lat,
        d.lon,
        d.dip,
        d.decl,
    ):
        assert "degrees" in widget.toolTip(), widget
    assert "nanotesla (nT)" in d.total.toolTip()
    assert "°C" in cp.live_temp.toolTip()


# ----------------------------------------------------------------------- 150 % scaling
SCALED = r"""
import os, sys
from PySide6.QtCore import QRect
from PySide6.QtWidgets import QApplication
app = QApplication(sys.argv[:1])
from app.gui.i18n import install_translators
keep = install_translators(app, sys.argv[1])
from app.gui.main_window import MainWindow
from app.probe.simprobe import SteppedProbeSource
from app.workflow.controller import Step, WorkflowController
from app.workflow.sources import StandOperator
src = SteppedProbeSource(seed=3, rate_hz=20.0, clock=lambda: 0.0)
ctl = WorkflowController(lang=sys.argv[1])
win = MainWindow(ctl, source_factory=lambda k, p, b: (src, StandOperator(src)), work_dir=sys.argv[2])
win.show()
win.fit_to(QRect(0, 0, 1280, 720))
print("ratio", win.devicePixelRatio())
for step in Step:
    page = win.pages[step]
    win.stack.setCurrentWidget(page)
    for _ in range(5):
        app.processEvents()
    need, view = page.minimumSizeHint(), win.page_scroll.viewport().size()
    print(step.value, need.width(), need.height(), view.width(), view.height(),
          win.page_scroll.horizontalScrollBar().maximum(), win.page_scroll.verticalScrollBar().maximum())
print("window", win.minimumSizeHint().height())
win.ask_before_quit = False
win.close()
ctl.shutdown()
"""


@pytest.mark.slow
@pytest.mark.parametrize("lang", ["en", "ru"])
def test_every_page_fits_1280x720_logical_at_150_percent(tmp_path, lang):
    """A 1920x1080 screen at 150 % (QT_SCALE_FACTOR=1.5) is 1280x720 logical pixels: every page
    fits it without a scroll bar, in both languages."""
    env = {**os.environ, "QT_SCALE_FACTOR": "1.5", "QT_QPA_PLATFORM": "offscreen"}
    r = subprocess.run(
        [sys.executable, "-c", SCALED, lang, str(tmp_path)],
        capture_output=True,
        text=True,
        env=env,
        cwd=ROOT,
        timeout=180,
    )
    assert r.returncode == 0, r.stderr
    rows = [line.split() for line in r.stdout.splitlines()]
    assert ["ratio", "1.5"] in rows, r.stdout
    pages = {row[0]: [int(v) for v in row[1:]] for row in rows if row[0] in {s.value for s in Step}}
    assert set(pages) == {s.value for s in Step}
    for step, (need_w, need_h, view_w, view_h, hbar, vbar) in pages.items():
        assert need_w <= view_w and need_h <= view_h, (step, need_w, need_h, view_w, view_h)
        assert hbar == 0 and vbar == 0, step
    window = next(int(row[1]) for row in rows if row[0] == "window")
    assert window <= 650


def test_the_live_plots_name_their_curves_above_the_plot_not_over_it(gui):
    """A legend inside a plot covered the curves near its top and was cut off in a narrow plot;
    the names are in the title now, each in its curve's colour."""
    from app.gui.plots import CHANNEL_COLOURS

    plots = gui.win.capture_page.plots
    for widget in (plots.channels, plots.magnitudes):
        assert widget.getPlotItem().legend is None
    title = plots.channels.getPlotItem().titleLabel.text
    for name, colour in zip(("ax", "ay", "az", "fx", "fy", "fz"), CHANNEL_COLOURS, strict=True):
        assert f"color:{colour}'>{name}<" in title
    assert "|g|" in plots.magnitudes.getPlotItem().titleLabel.text


def test_the_page_starts_beside_the_step_list_and_the_keys_read_as_printed(gui):
    """No strip of nothing between the step list and the page (40 px of a 1280 px screen), and
    the finish key named as a PC keyboard prints it (Qt calls the main Enter key Return)."""
    w = gui.win
    w.fit_to(QRect(0, 0, 1280, 720))
    gap = w.page_scroll.mapTo(w, QPoint(0, 0)).x() - w.steps.mapTo(w, QPoint(w.steps.width(), 0)).x()
    assert 0 <= gap <= 12, gap
    assert "[Ctrl+Enter]" in w.capture_page.finish_btn.text()
