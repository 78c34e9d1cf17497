"""The supervisor's GUI over the registry: the review page and the registry browser."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
from aged import copy_folder

from app.cli import main
from app.registry import Registry

pytest.importorskip("pytestqt")


@pytest.fixture
def desk(qtbot, registry_url: str):
    from app.gui.desk_window import DeskWindow

    win = DeskWindow(registry_url, "en")
    qtbot.addWidget(win)
    yield win
    win.close()


def _synced(folders, tmp_path: Path, url: str, approve: int = 0) -> list[Path]:
    out = [copy_folder(f, tmp_path / f"c{k}") for k, f in enumerate(folders)]
    for k, f in enumerate(out):
        assert main(["registry", "sync", str(f), "--registry", url]) == 0
        if k < approve:
            assert main(["review", str(f), "--approve", "--by", "Petrov", "--registry", url]) == 0
    return out


def test_review_page_shows_the_certificate_and_positions_and_approves(
    desk, solved_folders, tmp_path: Path, registry_url: str
) -> None:
    (folder,) = _synced(solved_folders[:1], tmp_path, registry_url)
    page = desk.review
    assert page.open_folder(folder)
    assert page.state.text().startswith("Pending review")
    assert re.search(r", \d{4}-\d\d-\d\d \d\d:\d\d UTC$", page.state.text()), page.state.text()  # as printed
    text = page.certificate.toPlainText()
    assert "Calibration certificate" in text and "DRAFT" in text
    assert page.positions.rowCount() == len(json.loads((folder / "session.json").read_text())["positions"])
    assert page.approve_button.isEnabled() and not page.reissue_button.isEnabled()
    page.by.setText("Petrov S.")
    page.approve_button.click()
    assert page.result.text() == "Approved: certificate IC-000001"
    assert "IC-000001" in page.certificate.toPlainText() and "DRAFT" not in page.certificate.toPlainText()
    assert not page.approve_button.isEnabled() and page.reissue_button.isEnabled()
    with Registry(registry_url) as r:
        assert [x["certificate"] for x in r.list_rows()] == ["IC-000001"]


def test_review_page_refuses_a_calibration_without_a_serial_and_names_the_field(
    desk, solved_folders, tmp_path: Path
) -> None:
    """What the certificate must state and the file lacks is said on the page, not printed blank."""
    folder = copy_folder(solved_folders[0], tmp_path / "no-serial")
    cal_file = folder / "calibration.json"
    doc = json.loads(cal_file.read_text())
    del doc["probe"]["serial"]
    cal_file.write_text(json.dumps(doc, indent=1), encoding="utf-8")
    page = desk.review
    assert not page.open_folder(folder)
    assert f"{cal_file}: probe.serial: missing" in page.state.text()
    assert not page.approve_button.isEnabled()


def test_review_page_needs_a_comment_to_reject_and_a_reason_to_reissue(
    desk, solved_folders, tmp_path: Path, registry_url: str
) -> None:
    (folder,) = _synced(solved_folders[:1], tmp_path, registry_url)
    page = desk.review
    assert page.open_folder(folder)
    page.comment.setPlainText("toolface mark slipped")
    page.reject_button.click()  # no name yet: asked for in the page's words, not the option's
    assert page.result.text() == "Enter your name as the supervisor first."
    page.comment.setPlainText("")
    page.by.setText("Petrov")
    page.reject_button.click()
    assert "Say why" in page.result.text()
    with Registry(registry_url) as r:
        assert r.list_rows()[0]["status"] == "pending"
    page.comment.setPlainText("toolface mark slipped")
    page.reject_button.click()
    assert page.result.text() == "Rejected." and page.state.text().startswith("Rejected")
    assert not page.approve_button.isEnabled()


def test_review_page_refuses_a_hand_edited_calibration(desk, solved_folders, tmp_path: Path, registry_url: str) -> None:
    (folder,) = _synced(solved_folders[:1], tmp_path, registry_url)
    doc = json.loads((folder / "calibration.json").read_text())
    doc["azimuth_offset_deg"] += 1.0
    (folder / "calibration.json").write_text(json.dumps(doc))
    page = desk.review
    assert not page.open_folder(folder)
    assert str(folder / "calibration.json") in page.state.text() and "changed" in page.state.text()
    assert not page.approve_button.isEnabled() and not page.reject_button.isEnabled()


def test_browser_lists_filters_and_plots_the_drift_of_a_probe_calibrated_three_times(
    desk, solved_folders, tmp_path: Path, registry_url: str
) -> None:
    folders = _synced(solved_folders, tmp_path, registry_url, approve=3)
    b = desk.browser
    b.search()
    assert b.table.rowCount() == 3
    assert [b.table.item(i, 3).text() for i in range(3)] == ["IC-000001", "IC-000002", "IC-000003"]
    assert all(b.table.item(i, 7).text() == "unchanged" for i in range(3))
    h = b.history
    assert h is not None and len(h.records) == 3
    curves = b.plot.getPlotItem().listDataItems()
    assert len(curves) == 8 and all(len(c.getData()[0]) == 3 for c in curves)
    bias = h.ratios("accelerometer.bias")
    assert bias[0] == 0.0 and bias[1] < 1.0 < bias[2]  # inside the limit, then beyond it
    row = [b.table_drift.item(i, 0).text() for i in range(b.table_drift.rowCount())].index("accelerometers, bias x")
    assert b.table_drift.item(row, 3).foreground().color().name() == "#b00000"
    assert b.table_drift.item(row, 2).foreground().color().name() != "#b00000"
    b.status.setCurrentIndex([s for s, _ in b.statuses].index("pending"))
    b.search()
    assert b.table.rowCount() == 0
    b.status.setCurrentIndex(0)
    b.serial.setText("9999")
    b.search()
    assert b.table.rowCount() == 0
    # a folder edited after the fact is flagged in the list
    b.serial.setText("")
    (folders[1] / "session.json").write_text("{}")
    b.search()
    assert b.table.item(1, 7).text() == f"CHANGED: {folders[1] / 'session.json'}"
    # double-click opens it on the review page (which refuses it)
    b.table.cellDoubleClicked.emit(0, 0)
    assert desk.tabs.currentWidget() is desk.review and desk.review.path.text() == str(folders[0])
    # the third drifted beyond the limits: the review page names what moved in words
    desk.review.open_folder(str(folders[2]))
    flags = desk.review.flags.toPlainText().splitlines()
    assert flags[0] == f"Beyond the probe model's limits since the previous calibration ({len(flags) - 1}):", flags
    assert flags[1].startswith("  • accelerometers, bias x +"), flags
    assert not [f for f in flags if "accelerometer.bias" in f]
    # one flag a line in a box of a few lines: the certificate keeps the page's height
    box = desk.review.flags
    assert box.maximumHeight() <= 6 * box.fontMetrics().lineSpacing() + 12


def test_the_desk_says_so_when_the_registry_is_out_of_reach(qtbot, tmp_path: Path) -> None:
    from app.gui.desk_window import DeskWindow

    (tmp_path / "bad.sqlite").write_bytes(b"garbage" * 100)
    win = DeskWindow(f"sqlite:///{tmp_path / 'bad.sqlite'}", "en")
    qtbot.addWidget(win)
    assert win.registry is None
    win.browser.search()
    assert win.browser.message.text() == "No registry is open."
    win.close()


def test_the_browser_names_quantities_and_statuses_in_russian(
    qapp, qtbot, solved_folders, tmp_path: Path, registry_url: str
) -> None:
    from PySide6.QtCore import QLocale
    from PySide6.QtGui import QTextDocument

    from app.gui.desk_window import DeskWindow
    from app.gui.i18n import install_translators

    _synced(solved_folders[:1], tmp_path, registry_url)
    locale_before = QLocale()  # the locale the test run had: put back, not a fixed one
    translators = install_translators(qapp, "ru")
    try:
        win = DeskWindow(registry_url, "ru")
        qtbot.addWidget(win)
        b = win.browser
        b.search()
        assert b.table.item(0, 2).text() == "ожидает"
        # the review tab is not «проверка», the word of the verification positions
        assert win.tabs.tabText(0) == "Рассмотрение"
        assert re.fullmatch(r"\d{4}-\d\d-\d\d \d\d:\d\d", b.table.item(0, 4).text())  # as the certificate prints it
        # the drift plot's curves are named below it, in Russian, not in a legend over the points
        doc = QTextDocument()
        doc.setHtml(b.plot_legend.text())
        assert b.plot.getPlotItem().legend is None
        assert "смещение акселерометров" in doc.toPlainText().replace("\xa0", " ")
        names = [b.table_drift.item(i, 0).text() for i in range(b.table_drift.rowCount())]
        assert "акселерометры, смещение x" in names and "погрешность проверки, зенит, °" in names
        assert b.table_drift.horizontalHeaderItem(1).text() == "1: ожидает"
        assert not [n for n in names if "." in n.split(",")[0]], names  # no JSON keys left
        win.close()
    finally:
        for t in translators:
            qapp.removeTranslator(t)
        QLocale.setDefault(locale_before)


def test_the_drift_table_writes_numbers_without_an_exponent() -> None:
    """A coefficient of 1.4e-05 among decimals read '-1.435e-05' and a change '+1e-05'."""
    from app.gui.registry_browser import plain

    assert plain(-1.435e-05, 5) == "-0.00001435"
    assert plain(15781.234, 5) == "15781"
    assert plain(0.005128, 5) == "0.005128"
    assert plain(1e-05, 2, sign=True) == "+0.00001"
    assert plain(-0.00064, 2, sign=True) == "-0.00064"


def test_the_empty_drift_plot_says_how_to_fill_it(desk) -> None:
    """Before a probe is chosen the plot had bare axes reading 0.1 … 0.9 'calibration'."""
    plot = desk.browser.plot.getPlotItem()
    assert "Choose a calibration" in plot.titleLabel.text
    assert not plot.getAxis("bottom").isVisible() and not plot.getAxis("left").isVisible()
