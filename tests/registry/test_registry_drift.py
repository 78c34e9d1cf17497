"""As found / as left and drift: a probe calibrated three times, its coefficients moving."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from reg_pdf import pages

from app.cli import main
from app.core.calibration import Calibration
from app.core.session import read_session
from app.registry import drift
from app.registry.asfound import as_found
from app.registry.folder import CalibrationFolder


def test_as_found_with_the_same_coefficients_is_the_solvers_verification(solved_folders) -> None:
    folder = solved_folders[0]
    doc = json.loads((folder / "calibration.json").read_text())
    cal = Calibration.from_json(doc)
    rows = as_found(cal, cal, read_session(folder / "session.json"))
    assert [r["id"] for r in rows] == [v["id"] for v in doc["verification"]]
    for r, v in zip(rows, doc["verification"], strict=True):
        for q in ("zenith_deg", "azimuth_deg"):
            if v["error"][q] is None:
                assert r["as_left"][q] is None
            else:
                assert r["as_left"][q] == pytest.approx(v["error"][q], abs=2e-4)
                assert r["as_found"][q] == r["as_left"][q]


def _calibrations(folders) -> list[Calibration]:
    return [CalibrationFolder(f).calibration() for f in folders]


def test_changes_are_in_the_units_of_the_limits(solved_folders) -> None:
    cals = _calibrations(solved_folders)
    ch = drift.changes(cals[0], cals[2])
    # the simulated probe moved its x accelerometer bias by +60 counts of ~16000 per g
    assert ch["accelerometer.bias.x"] == pytest.approx(60 / cals[0].accel.scale[0], rel=0.05)
    assert ch["magnetometer.scale.y"] == pytest.approx(0.008, rel=0.05)
    small = drift.changes(cals[0], cals[1])
    assert abs(small["accelerometer.bias.x"]) < drift.limits_for("SIM-33")["accelerometer.bias"]


def test_flags_name_only_the_changes_beyond_the_limits(solved_folders) -> None:
    cals = _calibrations(solved_folders)
    assert drift.flags(cals[0], cals[1], "SIM-33") == []
    big = {f.quantity for f in drift.flags(cals[1], cals[2], "SIM-33")}
    assert {
        "accelerometer.bias.x",
        "accelerometer.bias.y",
        "magnetometer.scale.x",
        "magnetometer.scale.y",
        "magnetometer.scale.z",
    } <= big
    assert not any(q.startswith("accelerometer.scale") for q in big)


def test_a_limits_file_entry_that_is_not_a_positive_number_is_an_error(monkeypatch) -> None:
    from app.registry import RegistryError

    drift._limits_doc.cache_clear()
    monkeypatch.setattr(drift, "LIMITS_FILE", "no_such_limits.json")
    with pytest.raises(RegistryError, match="no_such_limits.json"):
        drift.limits_for("SIM-33")
    drift._limits_doc.cache_clear()


def test_third_calibration_shows_as_found_and_drift_flags_on_the_certificate(
    registry_url: str, solved_folders, tmp_path: Path, capsys
) -> None:
    from aged import copy_folder

    folders = [copy_folder(f, tmp_path / f"c{k}") for k, f in enumerate(solved_folders)]
    for f in folders:
        assert main(["registry", "sync", str(f), "--registry", registry_url]) == 0
        assert main(["review", str(f), "--approve", "--by", "Petrov", "--registry", registry_url]) == 0
    text = " ".join(pages(folders[2] / "certificate.pdf"))
    assert "Verification as found and as left" in text and "IC-000002" in text  # named: the earlier certificate
    assert "Drift since the previous calibration" in text and "accelerometers, bias x" in text
    assert "beyond the limit" in text
    second = " ".join(pages(folders[1] / "certificate.pdf"))
    assert "Verification as found and as left" in second
    assert "No coefficient and no verification error changed beyond the limits." in second
    first = " ".join(pages(folders[0] / "certificate.pdf"))
    assert "as found" not in first  # nothing earlier to compare with
    capsys.readouterr()
    assert main(["registry", "show", "0007", "--json", "--registry", registry_url]) == 0
    shown = json.loads(capsys.readouterr().out)
    assert shown["serial"] == "0007" and len(shown["calibrations"]) == 3
    c = shown["calibrations"]
    assert [x["certificate"] for x in c] == ["IC-000001", "IC-000002", "IC-000003"]
    for k in ("serial", "status", "certificate", "calibration_sha256", "created_utc", "coefficients", "drift_flags"):
        assert all(k in x for x in c), k
    assert c[0]["drift_flags"] == [] and c[1]["drift_flags"] == []
    assert "accelerometer.bias.x" in {f["quantity"] for f in c[2]["drift_flags"]}
    # as found of the third: the earlier (aged 0.1) coefficients on the aged-1.0 probe miss the
    # verification by more than the new ones do
    found = max(abs(r["as_found"]["zenith_deg"]) for r in c[2]["as_found"])
    left = max(abs(r["as_left"]["zenith_deg"]) for r in c[2]["as_found"])
    assert found > 3 * left
    # the text table names the drifted quantities in words, in the chosen language
    assert main(["registry", "show", "0007", "--registry", registry_url, "--lang", "ru"]) == 0
    shown = capsys.readouterr().out
    assert "дрейф: акселерометры, смещение x; акселерометры, смещение y" in shown
    assert "accelerometer" not in shown and "magnetometer" not in shown


@pytest.mark.parametrize(
    ("doc", "english", "russian"),
    [
        (
            {"default": {"acelerometer.bias": 0.002}},
            "default.acelerometer.bias: unknown limit (a typing error?)",
            "default.acelerometer.bias: неизвестный предел (опечатка?)",
        ),
        (
            {"default": {"magnetometer.bias": -0.004}},
            "default.magnetometer.bias: expected a positive number, got -0.004",
            "default.magnetometer.bias: ожидалось положительное число, а записано -0.004",
        ),
        ({"default": {}, "models": ["SIM-33"]}, "models: expected an object", "models: ожидался объект"),
        ({"default": {}, "models": {"SIM-33": [0.1]}}, "models.SIM-33: expected an object", "models.SIM-33: ожидался"),
        ({"default": 0.002}, "default: expected an object of limits", "default: ожидался объект пределов"),
    ],
)
def test_a_bad_limits_file_names_the_entry_in_each_language(doc, english: str, russian: str) -> None:
    from app.core import messages
    from app.registry import RegistryError

    with pytest.raises(RegistryError) as info:
        drift._check_limits(doc, "drift_limits.json")
    assert english in messages.error_text(info.value, "en")
    ru = messages.error_text(info.value, "ru")
    assert ru.startswith("drift_limits.json: ") and russian in ru, ru


def test_a_missing_limits_file_is_named_in_russian(monkeypatch) -> None:
    from app.core import messages
    from app.registry import RegistryError

    drift._limits_doc.cache_clear()
    monkeypatch.setattr(drift, "LIMITS_FILE", "no_such_limits.json")
    try:
        with pytest.raises(RegistryError) as info:
            drift.limits_for("SIM-33")
    finally:
        drift._limits_doc.cache_clear()
    assert messages.error_text(info.value, "ru").endswith("пределы дрейфа не читаются: нет такого файла или папки")


def test_the_shipped_limits_pass_their_own_check() -> None:
    doc = json.loads((Path(__file__).resolve().parents[2] / "resources" / "drift_limits.json").read_text())
    drift._check_limits(doc, "drift_limits.json")
    assert set(doc["default"]) == set(drift.LIMIT_NAMES)
