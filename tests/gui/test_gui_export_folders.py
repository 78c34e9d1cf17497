"""Export never overwrites: each export goes to a folder of its own and is registered."""

from __future__ import annotations

import json
from pathlib import Path

from app.registry import Registry
from app.registry.folder import new_calibration_folder


def test_each_export_gets_a_new_folder_and_an_earlier_one_is_left_as_it_was(
    gui, qtbot, captured_session, tmp_path: Path
) -> None:
    gui.resume_captured_session(captured_session)
    with qtbot.waitSignal(gui.ctl.solveFinished, timeout=120000):
        gui.win.solve_page.solve_btn.click()
    gui.win.results_page.export_btn.click()
    ep = gui.win.export_page
    root = tmp_path / "calibrations"
    ep.outdir.setText(str(root))
    folders = []
    for _ in range(2):
        with qtbot.waitSignal(gui.ctl.exportFinished, timeout=120000) as sig:
            ep.export_btn.click()
        assert sig.args[1] == 0
        folders.append(Path(sig.args[0]))
        if len(folders) == 1:
            first_pdf = (folders[0] / "certificate.pdf").read_bytes()
            assert ep.registered.new and not ep.registered.pending
    serial = json.loads(captured_session.read_text())["probe"]["serial"]
    assert [f.name for f in folders] == [
        f"{serial}-{folders[0].name.split('-')[1]}-01",
        f"{serial}-{folders[0].name.split('-')[1]}-02",
    ]
    assert (folders[0] / "certificate.pdf").read_bytes() == first_pdf
    assert (folders[1] / "session.json").read_bytes() == captured_session.read_bytes()
    assert not ep.registered.new  # the same calibration bytes: registered once
    with Registry() as r:  # the suite's registry (tests/conftest.py)
        rows = [x for x in r.list_rows(serial=serial) if x["folder"] == str(folders[0].resolve())]
    assert [x["status"] for x in rows] == ["pending"]


def test_new_folders_count_up_per_serial_and_day_taking_the_first_free_number(tmp_path: Path) -> None:
    a = new_calibration_folder(tmp_path, "04/21", "2026-12-13T08:00:00Z")
    b = new_calibration_folder(tmp_path, "04/21", "2026-12-13T09:00:00Z")
    c = new_calibration_folder(tmp_path, "04/21", "2026-12-14T08:00:00Z")
    assert [p.name for p in (a, b, c)] == ["04_21-20261213-01", "04_21-20261213-02", "04_21-20261214-01"]
    a.rmdir()
    assert new_calibration_folder(tmp_path, "04/21", "2026-12-13T10:00:00Z").name == "04_21-20261213-01"
