"""Where a view has no value it says why in words, in both languages, and no header is cut.

The results page, the registry browser and the review page are walked cell by cell on a
solved session with the awkward cases a bench gives (a verification position at vertical,
one whose quadrant reading was not entered), on a calibration that failed a gate naming no
position, and on a registry holding an approved, a pending and a rejected calibration and one
recorded without verification. No cell may hold a dash or another placeholder; every header
must fit its section at 1280×720 (set INCLICAL_SCREENSHOTS to a folder to keep the pages).
"""

from __future__ import annotations

import os
import re
import shutil
from pathlib import Path

import numpy as np
import pyqtgraph as pg
import pytest
from PySide6.QtCore import QLocale
from PySide6.QtGui import QFontMetrics
from PySide6.QtWidgets import QHeaderView, QStyle, QTableWidget
from results_window import results_window

from app.core import angles as ang
from app.core.session import write_session
from app.core.simulate import simulate_session
from app.core.solver import solve
from app.gui.i18n import install_translators

LANGS = ["en", "ru"]
PLACEHOLDERS = {"", "—", "–", "-", "n/a", "N/A", "?", "…", "nan", "None"}

# what each case reads in each language (the .qm files the GUI loads)
WORDS = {
    "en": {
        "no_quadrant": "no quadrant reading",
        "vertical": "undefined (vertical)",
        "whole": "whole calibration",
        "pending": "not issued yet",
        "rejected": "not issued",
        "no_verification": "no verification",
        "not_read": "not read",
        "not_fitted": "not in the fit",
    },
    "ru": {
        "no_quadrant": "нет отсчёта квадранта",
        "vertical": "не определён (вертикаль)",
        "whole": "вся калибровка",
        "pending": "ещё не выдан",
        "rejected": "не выдан",
        "no_verification": "проверки не было",
        "not_read": "не снят",
        "not_fitted": "не входит в подгонку",
    },
}


@pytest.fixture(params=LANGS)
def lang(request, qapp):
    locale_before = QLocale()  # the locale the test run had: put back, not a fixed one
    translators = install_translators(qapp, request.param)
    yield request.param
    for t in translators:
        qapp.removeTranslator(t)
    QLocale.setDefault(locale_before)


def awkward_session():
    """A full simulated session where V-1's quadrant reading was not entered and V-2 was
    taken at vertical (A1-0's frames, the probe pointing straight down): its azimuth is undefined."""
    session, truth = simulate_session(2, verification=True)
    by_id = {p.id: p for p in session.positions}
    by_id["V-1"].reference["zenith_deg"] = None
    vertical, v2 = by_id["A1-0"], by_id["V-2"]
    v2.samples = vertical.samples.copy()
    attitude, _t = truth.attitudes["A1-0"]
    quadrant = round(float(ang.inclination(attitude.T @ np.array([0.0, 0.0, 1.0]))), 3)
    v2.reference = {"azimuth_deg": vertical.reference["azimuth_deg"], "zenith_deg": quadrant}
    return session


def disturbed_session():
    """Magnetometer frames disturbed (a steel cabinet moved next to the stand): besides the
    positions it names, the magnetometer residual gate fails for the calibration as a whole."""
    session, _ = simulate_session(2, verification=True)
    rng = np.random.default_rng(0)
    for p in session.positions:
        if p.stage == "magnetometer":
            p.samples[:, 3:6] += rng.normal(0, 0.006 * np.abs(p.samples[:, 3:6]).max(), 3)
    return session


def cell_texts(table: QTableWidget) -> list[tuple[int, int, str]]:
    return [
        (r, c, "" if table.item(r, c) is None else table.item(r, c).text().strip())
        for r in range(table.rowCount())
        for c in range(table.columnCount())
    ]


def assert_no_placeholder(table: QTableWidget) -> None:
    """No cell is empty or a placeholder, with or without a unit ("—", "—°", "nan"); a dash
    inside a sentence (a gate's reason) is punctuation, not a missing value."""
    bad = [(r, c, t) for r, c, t in cell_texts(table) if t.strip(" °%").lower() in {p.lower() for p in PLACEHOLDERS}]
    assert not bad, bad


def assert_headers_fit(table: QTableWidget) -> None:
    """Every header line as wide as QFontMetrics measures it, plus the style's margins, fits
    its section; all lines fit the header's height."""
    header: QHeaderView = table.horizontalHeader()
    fm = QFontMetrics(header.font())
    margin = header.style().pixelMetric(QStyle.PixelMetric.PM_HeaderMargin, None, header)
    for i in range(header.count()):
        item = table.horizontalHeaderItem(i)
        text = item.text() if item is not None else ""
        lines = text.split("\n")
        need = max(fm.horizontalAdvance(line) for line in lines) + 2 * margin
        assert need <= header.sectionSize(i), (text, need, header.sectionSize(i))
        assert len(lines) * fm.height() <= header.height(), (text, header.height())


def assert_columns_shown(table: QTableWidget) -> None:
    """No column is pushed out of sight: the table shows them all without scrolling sideways."""
    assert table.horizontalScrollBar().maximum() == 0, (table.horizontalHeader().length(), table.viewport().width())


def _shot(widget, name: str) -> None:
    where = os.environ.get("INCLICAL_SCREENSHOTS")
    if where:
        Path(where).mkdir(parents=True, exist_ok=True)
        widget.grab().save(os.path.join(where, f"{name}.png"))


@pytest.mark.gui
def test_results_page_says_why_a_verification_error_is_missing(qtbot, lang):
    session = awkward_session()
    cal = solve(session)
    v = {p.id: p for p in cal.verification}
    assert v["V-1"].zenith_error_deg is None and v["V-2"].azimuth_error_deg is None  # the cases are there
    ctl, win = results_window(qtbot, lang, cal, session)
    try:
        rp = win.results_page
        rp.tabs.setCurrentIndex(rp.tabs.count() - 1)  # verification
        qtbot.wait(50)
        t = rp.ver_table
        rows = {t.item(r, 0).text(): r for r in range(t.rowCount())}
        assert t.item(rows["V-1"], 1).text() == WORDS[lang]["no_quadrant"]
        assert t.item(rows["V-2"], 2).text() == WORDS[lang]["vertical"]
        assert t.item(rows["V-0"], 1).text() == f"{v['V-0'].zenith_error_deg:+.3f}"
        assert_no_placeholder(t)
        assert_headers_fit(t)
        assert_columns_shown(t)
        # the plot draws no bar (a claimed 0°) for an undefined error
        bars = [i for i in rp.ver_plot.getPlotItem().items if isinstance(i, pg.BarGraphItem)]
        defined = sum(e is not None for p in cal.verification for e in (p.zenith_error_deg, p.azimuth_error_deg))
        assert sum(len(b.opts["x"]) for b in bars) == defined == 2 * len(cal.verification) - 2
        n = len(cal.verification)  # the summary's verification line; in Russian the count after its noun
        assert {"en": f"({n} positions)", "ru": f"(положений: {n})"}[lang] in rp.figures.text()
        _shot(win, f"results-verification-{lang}")
    finally:
        ctl.shutdown()


@pytest.mark.gui
def test_a_gate_naming_no_position_is_about_the_whole_calibration(qtbot, lang):
    session = disturbed_session()
    cal = solve(session)
    assert any(not g.positions for g in cal.gate_failures) and not cal.accepted
    ctl, win = results_window(qtbot, lang, cal, session)
    try:
        t = win.results_page.reasons
        qtbot.wait(50)
        first = [t.item(r, 0).text() for r in range(t.rowCount())]
        assert WORDS[lang]["whole"] in first
        assert_no_placeholder(t)
        assert_headers_fit(t)
        _shot(win, f"results-failed-{lang}")
    finally:
        ctl.shutdown()


# ---------------------------------------------------------------------------- the desk


@pytest.fixture(scope="module")
def solved_folders(qapp, tmp_path_factory) -> dict[str, Path]:
    """One probe solved three times (the awkward session, a plain one, one recorded without
    verification positions), as `inclical solve` writes them."""
    from app.commands import solve_to_dir
    from app.registry.folder import CalibrationFolder

    root = tmp_path_factory.mktemp("desk")
    out = {}
    for name, session in (
        ("awkward", awkward_session()),
        ("plain", simulate_session(2, verification=True)[0]),
        ("unverified", simulate_session(2, verification=False)[0]),
    ):
        src = root / f"{name}.session.json"
        write_session(session, src)
        doc, code = solve_to_dir(src, root / name)
        assert code == 0, doc.get("gate_failures")
        CalibrationFolder(root / name).adopt_session(src)
        out[name] = root / name
    return out


@pytest.fixture
def desk(qtbot, lang, solved_folders, tmp_path):
    """The desk on a registry where `awkward` is approved, `plain` rejected, `unverified` pending."""
    from app.cli import main
    from app.gui.desk_window import DeskWindow

    url = f"sqlite:///{tmp_path / 'registry.sqlite'}"
    folders = {k: Path(shutil.copytree(f, tmp_path / k)) for k, f in solved_folders.items()}
    for f in folders.values():
        assert main(["registry", "sync", str(f), "--registry", url]) == 0
    assert main(["review", str(folders["awkward"]), "--approve", "--by", "Petrov", "--registry", url]) == 0
    assert (
        main(
            [
                "review",
                str(folders["plain"]),
                "--reject",
                "--by",
                "Petrov",
                "--comment",
                "mark slipped",
                "--registry",
                url,
            ]
        )
        == 0
    )
    win = DeskWindow(url, lang)
    qtbot.addWidget(win)
    win.show()
    yield win, folders
    win.close()


@pytest.mark.gui
def test_registry_browser_says_which_certificate_and_verification_is_missing(desk, qtbot, lang):
    win, _folders = desk
    b = win.browser
    win.tabs.setCurrentWidget(b)
    b.search()
    qtbot.wait(50)
    t = b.table
    assert t.rowCount() == 3
    status_col, cert_col = 2, 3
    by_status = {t.item(r, status_col).text(): t.item(r, cert_col).text() for r in range(t.rowCount())}
    words = {"en": ("pending", "rejected"), "ru": ("ожидает", "отклонена")}[lang]
    assert by_status[words[0]] == WORDS[lang]["pending"]
    assert by_status[words[1]] == WORDS[lang]["rejected"]
    assert_no_placeholder(t)
    assert_headers_fit(t)
    # the history of the probe: the approved calibration and the pending one without verification
    b.show_probe(b.rows[0]["serial"])
    d = b.table_drift
    quantities = [d.item(r, 0).text() for r in range(d.rowCount())]
    assert d.columnCount() == 3  # the quantity, then the two calibrations not rejected
    assert {"en": "stand azimuth offset Δα, °", "ru": "смещение нуля азимута стенда Δα, °"}[lang] in quantities
    assert not [q for q in quantities if "_" in q]  # no key of the file in place of words
    last_two_rows = [quantities.index(q) for q in quantities[-2:]]  # the verification errors
    order = [rec.sha256 for rec in b.history.records]
    unverified = 1 + order.index(next(r.sha256 for r in b.history.records if r.status == "pending"))
    assert all(d.item(r, unverified).text() == WORDS[lang]["no_verification"] for r in last_two_rows)
    assert_no_placeholder(d)
    assert_headers_fit(d)
    d.scrollToBottom()  # the verification rows, in the screenshot
    _shot(win, f"registry-{lang}")


@pytest.mark.gui
def test_review_page_says_what_was_not_read_or_not_fitted(desk, qtbot, lang):
    win, folders = desk
    page = win.review
    assert page.open_folder(folders["awkward"])
    page.tabs.setCurrentWidget(page.positions)
    qtbot.wait(50)
    t = page.positions
    head = [t.horizontalHeaderItem(c).text() for c in range(t.columnCount())]
    quadrant, residual = 4, len(head) - 2
    rows = {t.item(r, 0).text(): r for r in range(t.rowCount())}
    assert t.item(rows["A1-2"], quadrant).text() == WORDS[lang]["not_read"]  # read at verification only
    assert t.item(rows["V-1"], quadrant).text() == WORDS[lang]["not_read"]  # not entered
    assert t.item(rows["V-0"], residual).text() == WORDS[lang]["not_fitted"]
    # residuals in 10⁻³ of the unit field as on the certificate, no "8.70e-05" in the table
    assert "10⁻³" in head[residual]
    assert not [c for c in cell_texts(t) if re.search(r"\de[-+]\d", c[2])]
    assert_no_placeholder(t)
    assert_headers_fit(t)
    _shot(win, f"review-positions-{lang}")
    assert page.open_folder(folders["unverified"])
    assert_no_placeholder(page.positions)
    page.tabs.setCurrentWidget(page.certificate)
    _shot(win, f"review-certificate-{lang}")
