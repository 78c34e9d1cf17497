"""A probe-model profile with a bad field stops `solve` with one line naming the file and the
field, worded in the chosen language (the profile's reasons were English in a Russian line)."""

from __future__ import annotations

import json
import re

import pytest

from app.cli import main
from app.core import probe_model
from app.core.session import write_session
from app.core.simulate import simulate_session

GOOD = {
    "format": "inclical.probe_model",
    "version": 1,
    "model": "SIM-33",
    "verification": {"zenith_deg": 0.1, "azimuth_deg": 0.5},
}
SECTION = {
    "accelerometer": {"bias_ppm_per_c": 30, "scale_ppm_per_c": 30},
    "magnetometer": {"bias_ppm_per_c": 100, "scale_ppm_per_c": 50},
}


def _with_temperature(section):
    return json.dumps({**GOOD, "temperature": section})


CASES = [
    # (SIM-33.json's text, field named, English problem, Russian problem)
    (json.dumps({**GOOD, "verification": {"zenith_deg": -0.1, "azimuth_deg": 0.5}}), "verification.zenith_deg",
     "expected a positive number of degrees, got -0.1", "ожидалось положительное число градусов, записано -0.1"),
    (json.dumps({**GOOD, "verification": {"zenith_deg": 0.1}}), "verification.azimuth_deg", "missing", "отсутствует"),
    (json.dumps({**GOOD, "model": ""}), "model", "expected the model name, got ''",
     "ожидалось название модели прибора, записано ''"),
    (json.dumps({**GOOD, "model": "BI-33"}), "model", "names 'BI-33', not the probe model 'SIM-33'",
     "называет модель 'BI-33', а не модель прибора 'SIM-33'"),
    (json.dumps({**GOOD, "version": 2}), "version", "version 2 is newer than this program reads (1)", "версия 2"),
    ("{not json", "строка 1", "not valid JSON", "ошибка JSON"),
    (_with_temperature([30, 30]), "temperature", "expected an object with accelerometer, magnetometer",
     "ожидался объект с разделами accelerometer, magnetometer"),
    (_with_temperature({**SECTION, "gyro": {}}), "temperature.gyro", "not a triad of the probe",
     "это не триада прибора"),
    (_with_temperature({**SECTION, "magnetometer": {"bias_ppm_per_c": 100, "scale_ppm": 5}}),
     "temperature.magnetometer.scale_ppm", "unknown figure", "неизвестная величина"),
    (_with_temperature({**SECTION, "magnetometer": {"bias_ppm_per_c": 0, "scale_ppm_per_c": 50}}),
     "temperature.magnetometer.bias_ppm_per_c", "millionths of the unit field per °C",
     "миллионных долей единичного поля на °C"),
]  # fmt: skip


@pytest.fixture(scope="module")
def session_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("profile") / "s.json"
    write_session(simulate_session(32)[0], path)
    return path


@pytest.mark.parametrize(("text", "field", "en", "ru"), CASES)
def test_a_bad_profile_field_is_one_line_in_each_language(
    tmp_path, monkeypatch, capsys, session_file, text, field, en, ru
):
    shipped = tmp_path / "probe_models"
    shipped.mkdir()
    (shipped / "default.json").write_text(json.dumps({**GOOD, "model": "*"}))
    (shipped / "SIM-33.json").write_text(text)
    monkeypatch.setattr(probe_model, "_root", lambda: shipped)
    probe_model.load_profile.cache_clear()
    try:
        for lang, problem in (("en", en), ("ru", ru)):
            assert main(["--lang", lang, "solve", str(session_file), "-o", str(tmp_path / "out")]) == 2
            lines = capsys.readouterr().err.strip().splitlines()
            assert len(lines) == 1, lines
            line = lines[0]
            assert line.startswith("inclical solve: resources/probe_models/SIM-33.json: "), line
            assert field.replace("строка", "line" if lang == "en" else "строка") in line and problem in line, line
            if lang == "ru":  # no English words but the file, the field and JSON's own names
                rest = re.sub(r"\b[A-Za-z]+(?:_[A-Za-z0-9]+)+\b", " ", line.split(": ", 3)[-1])  # JSON keys
                words = set(re.findall(r"[A-Za-z]{3,}", rest)) - {"accelerometer", "magnetometer", "JSON", "BI", "SIM"}
                assert not words, line
        assert not (tmp_path / "out" / "calibration.json").exists()
    finally:
        probe_model.load_profile.cache_clear()
