"""Languages: the committed catalogues match their sources and the code, Russian is complete,
and both our strings and Qt's own (standard buttons) switch to Russian."""

from __future__ import annotations

import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
from PySide6.QtCore import QCoreApplication, QLocale
from PySide6.QtWidgets import QMessageBox

from app.gui.i18n import install_translators, pick_language

ROOT = Path(__file__).resolve().parents[2]
TRANSLATIONS_DIR = ROOT / "resources" / "translations"  # the sources in this checkout


def _messages(ts: Path) -> dict[tuple[str, str], ET.Element]:
    out = {}
    for ctx in ET.parse(ts).getroot().findall("context"):
        name = ctx.find("name").text
        for m in ctx.findall("message"):
            out[(name, m.find("source").text)] = m.find("translation")
    return out


@pytest.mark.parametrize("lang", ["en", "ru"])
def test_committed_qm_is_what_lrelease_makes_of_the_ts(lang, tmp_path, pyside_tool):
    ts = TRANSLATIONS_DIR / f"inclical_{lang}.ts"
    out = tmp_path / f"{lang}.qm"
    subprocess.run([*pyside_tool("lrelease"), str(ts), "-qm", str(out)], check=True, capture_output=True)
    assert out.read_bytes() == (TRANSLATIONS_DIR / f"inclical_{lang}.qm").read_bytes(), (
        f"inclical_{lang}.qm is stale: run pyside6-lrelease (resources/translations/README.md)"
    )


def test_the_ts_sources_hold_every_string_of_the_code(tmp_path, pyside_tool):
    fresh = tmp_path / "fresh.ts"
    sources = sorted(str(p) for d in ("app/gui", "app/workflow") for p in (ROOT / d).glob("*.py"))
    subprocess.run(
        [*pyside_tool("lupdate"), "-no-obsolete", "-locations", "none", *sources, "-ts", str(fresh)],
        check=True,
        capture_output=True,
        cwd=ROOT,
    )
    in_code = set(_messages(fresh))
    assert len(in_code) > 150
    for lang in ("en", "ru"):
        committed = set(_messages(TRANSLATIONS_DIR / f"inclical_{lang}.ts"))
        assert in_code - committed == set(), f"strings missing from inclical_{lang}.ts (run lupdate)"
        assert committed - in_code == set(), f"obsolete strings in inclical_{lang}.ts (run lupdate -no-obsolete)"


def test_every_russian_message_is_translated():
    untranslated = [
        src
        for (ctx, src), tr in _messages(TRANSLATIONS_DIR / "inclical_ru.ts").items()
        if not (tr.text or "").strip() or tr.get("type") == "unfinished"
    ]
    assert untranslated == []
    # the placeholders survive translation
    for (ctx, src), tr in _messages(TRANSLATIONS_DIR / "inclical_ru.ts").items():
        for k in range(4):
            if "{%d" % k in src:
                assert "{%d" % k in tr.text, (ctx, src, tr.text)


def test_russian_for_our_strings_and_qts_standard_buttons(qapp, qtbot):
    from app.gui.main_window import MainWindow
    from app.workflow.controller import WorkflowController

    locale_before = QLocale()  # the locale the test run had: put back, not a fixed one
    translators = install_translators(qapp, "ru")
    try:
        ctl = WorkflowController()
        win = MainWindow(ctl)
        qtbot.addWidget(win)
        assert win.windowTitle() == "inclical — калибровка инклинометров"
        assert win.connect_page.connect_btn.text() == "Подключить"
        assert (
            QCoreApplication.translate("Workflow", "Enter the zenith read on the quadrant.")
            == "Введите зенит, снятый по квадранту."
        )
        assert QCoreApplication.translate("QPlatformTheme", "Cancel") == "Отмена"
        # Qt's own dialogs: a standard button of a real message box
        box = QMessageBox(
            QMessageBox.Icon.Question, "?", "?", QMessageBox.StandardButton.Ok | QMessageBox.StandardButton.Cancel, win
        )
        assert box.button(QMessageBox.StandardButton.Cancel).text() == "Отмена"
        # units: the total field reads in нТл
        assert win.details_page.total.suffix() == " нТл"
        assert "nT" not in win.details_page.total.text()
        # the solver's progress stages appear on the solve page in Russian
        for stage, ru in (
            ("initial solution", "Начальное решение"),
            ("accelerometer model own-sign, degree 3, ridge 0.01", "Выбор модели акселерометров"),
            ("magnetometers (eq. 6), q = 0.5", "Выбор модели магнитометров"),
            ("fit report", "Отчёт о подгонке и бюджет неопределённости"),
        ):
            win.solve_page._progress(0.5, stage)
            assert win.solve_page.status.text() == ru, stage
        ctl.shutdown()
    finally:
        for t in translators:
            qapp.removeTranslator(t)
        QLocale.setDefault(locale_before)
    assert QCoreApplication.translate("QPlatformTheme", "Cancel") == "Cancel"


def test_language_from_the_flag_or_else_the_system_locale():
    assert pick_language("en", QLocale("ru_RU")) == "en"
    assert pick_language(None, QLocale("ru_RU")) == "ru"
    assert pick_language(None, QLocale("de_DE")) == "en"
    with pytest.raises(ValueError, match="unknown language"):
        pick_language("fr")


def test_numbers_take_a_decimal_point_in_both_languages(qapp, qtbot):
    """One rule for the whole UI and the certificate: 1.5, never 1,5, and no digit groups."""
    from PySide6.QtWidgets import QDoubleSpinBox

    for lang in ("ru", "en"):
        locale_before = QLocale()  # the locale the test run had: put back, not a fixed one
        translators = install_translators(qapp, lang)
        try:
            box = QDoubleSpinBox()
            qtbot.addWidget(box)
            box.setRange(0, 100000)
            box.setDecimals(1)
            box.setValue(52400.5)
            assert box.text() == "52400.5", lang
            assert QLocale().toString(1.25, "f", 2) == "1.25"
        finally:
            for t in translators:
                qapp.removeTranslator(t)
            QLocale.setDefault(locale_before)


def test_the_results_page_words_gate_failures_and_warnings_in_russian(qapp, qtbot):
    """A failed gate and a warning come from the solver as codes: the page shows them in Russian."""
    import re

    from app.core.simulate import OperatorSlip, simulate_session
    from app.core.solver import solve
    from app.export import Solved
    from app.gui.main_window import MainWindow
    from app.workflow.controller import WorkflowController

    session, _ = simulate_session(402, slips={"A0-3": OperatorSlip("zenith", 25.0)})
    for k, p in enumerate(session.positions):  # the board warms by 8 °C: a warning
        p.samples[:, 6] += 8.0 * k / len(session.positions)
    cal = solve(session)
    assert cal.gate_failures and cal.notices
    locale_before = QLocale()  # the locale the test run had: put back, not a fixed one
    translators = install_translators(qapp, "ru")
    try:
        ctl = WorkflowController(lang="ru")
        win = MainWindow(ctl)
        qtbot.addWidget(win)
        ctl.solved = Solved(cal, None, "s.json", "0" * 64, dict(session.probe))
        ctl.positions.suspects = ctl._suspects_of(cal)
        win.results_page.show_calibration()
        summary = win.results_page.figures.text()
        assert "Предупреждение: температура платы за сеанс изменилась на" in summary, summary
        reasons = [win.results_page.reasons.item(r, 1).text() for r in range(win.results_page.reasons.rowCount())]
        assert any(r.startswith("неверно установленное положение: A0-3 не ложится в плоскость 0") for r in reasons)
        for text in [summary, *reasons]:
            assert not re.search(r"\b(the|of|is|at|beyond|redo|error|position)\b", text), text
            assert not re.search(r"\d,\d", text), text  # a decimal point, as everywhere
        ctl.shutdown()
    finally:
        for t in translators:
            qapp.removeTranslator(t)
        QLocale.setDefault(locale_before)
