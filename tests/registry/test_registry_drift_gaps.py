"""A calibration recorded without verification positions has no verification error to
compare: the drift plot shows a gap there with the reason, never a 0 that reads "no change"."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from aged import copy_folder, solve_aged

from app.cli import main
from app.registry import Registry, browse, drift
from app.registry.folder import CalibrationFolder

pytest.importorskip("pytestqt")

VERIFICATION = ("verification.zenith_deg", "verification.azimuth_deg")


@pytest.fixture(scope="module")
def three_with_a_gap(solved_folders, tmp_path_factory) -> list[Path]:
    """The probe's first and third calibration with verification, the second without."""
    root = tmp_path_factory.mktemp("gap")
    return [solved_folders[0], solve_aged(root / "unverified", 0.1, verification=False), solved_folders[2]]


def test_history_has_no_verification_ratio_where_nothing_was_verified(three_with_a_gap) -> None:
    cals = [CalibrationFolder(f).calibration() for f in three_with_a_gap]
    assert not cals[1].verification and cals[0].verification and cals[2].verification
    rows = drift.history(cals, "SIM-33")
    for g in VERIFICATION:
        assert rows[0]["ratio"][g] == 0.0  # the reference
        assert rows[1]["ratio"][g] is None and rows[1]["missing"][g] == "no_verification"
        assert rows[2]["ratio"][g] is None and rows[2]["missing"][g] == "previous_no_verification"
    # the coefficients were fitted every time: their drift is there
    assert all(isinstance(r["ratio"]["accelerometer.bias"], float) for r in rows)
    assert rows[2]["ratio"]["accelerometer.bias"] > 1.0


def test_the_drift_plot_leaves_a_gap_and_says_why(qapp, qtbot, three_with_a_gap, tmp_path: Path) -> None:
    from app.gui.registry_browser import RegistryBrowser

    url = f"sqlite:///{tmp_path / 'registry.sqlite'}"
    for k, f in enumerate(three_with_a_gap):
        assert main(["registry", "sync", str(copy_folder(f, tmp_path / f"c{k}")), "--registry", url]) == 0
    with Registry(url) as registry:
        h = browse.history(registry, "0007")
        assert h is not None and h.ratios("verification.zenith_deg") == [0.0, None, None]
        b = RegistryBrowser(registry)
        qtbot.addWidget(b)
        b.show_probe("0007")
        curves = {c.name(): c for c in b.plot.getPlotItem().listDataItems()}
        zenith = curves[b.group_names["verification.zenith_deg"]].getData()[1]
        assert zenith[0] == 0.0 and math.isnan(zenith[1]) and math.isnan(zenith[2])  # a gap, not 0
        bias = curves[b.group_names["accelerometer.bias"]].getData()[1]
        assert not any(math.isnan(v) for v in bias)
        labels = {round(t.pos().x()): t.toPlainText() for t in b.gap_labels}
        assert labels == {
            2: "× no verification",
            3: "× previous calibration without verification",
        }
