"""The probe-model profile's temperature section: read, checked by name, optional."""

import json

import pytest

from app.core import probe_model
from app.core.probe_model import ProfileError, TemperatureSpread, read_profile

BASE = {
    "format": "inclical.probe_model",
    "version": 1,
    "model": "X-1",
    "verification": {"zenith_deg": 0.05, "azimuth_deg": 0.3},
}
SECTION = {
    "accelerometer": {"bias_ppm_per_c": 30, "scale_ppm_per_c": 30},
    "magnetometer": {"bias_ppm_per_c": 100, "scale_ppm_per_c": 50.5},
}


def _profile(tmp_path, doc):
    f = tmp_path / "X-1.json"
    f.write_text(json.dumps(doc), encoding="utf-8")
    return f


def test_the_temperature_section_is_read_per_triad(tmp_path):
    p = read_profile(_profile(tmp_path, {**BASE, "temperature": SECTION}))
    assert p.temperature == {
        "accelerometer": TemperatureSpread(30.0, 30.0),
        "magnetometer": TemperatureSpread(100.0, 50.5),
    }
    assert p.to_json()["temperature"]["magnetometer"] == {"bias_ppm_per_c": 100.0, "scale_ppm_per_c": 50.5}


def test_a_profile_without_the_section_states_no_spread(tmp_path):
    p = read_profile(_profile(tmp_path, BASE))
    assert p.temperature is None and "temperature" not in p.to_json()


def _with(triad, key, value):
    sec = json.loads(json.dumps(SECTION))
    if key is None:
        sec[triad] = value
    else:
        sec[triad][key] = value
    return sec


@pytest.mark.parametrize(
    "section, path, words",
    [
        (_with("accelerometer", "scale_ppm_per_c", -5), "temperature.accelerometer.scale_ppm_per_c", "got -5"),
        (_with("magnetometer", "bias_ppm_per_c", 0), "temperature.magnetometer.bias_ppm_per_c", "positive number"),
        (_with("magnetometer", "bias_ppm_per_c", "100"), "temperature.magnetometer.bias_ppm_per_c", "per °C"),
        (_with("accelerometer", "bias_ppm_per_c", True), "temperature.accelerometer.bias_ppm_per_c", "got True"),
        (_with("accelerometer", "scale_ppm", 30), "temperature.accelerometer.scale_ppm", "unknown figure"),
        ({"accelerometer": SECTION["accelerometer"]}, "temperature.magnetometer", "missing"),
        (_with("magnetometer", None, [100, 50]), "temperature.magnetometer", "expected an object"),
        ({**SECTION, "gyro": {}}, "temperature.gyro", "not a triad"),
        ([30, 30], "temperature", "expected an object"),
    ],
)
def test_a_bad_temperature_figure_names_the_file_the_field_and_the_problem(tmp_path, section, path, words):
    f = _profile(tmp_path, {**BASE, "temperature": section})
    with pytest.raises(ProfileError) as e:
        read_profile(f)
    msg = str(e.value)
    assert str(f) in msg and path in msg and words in msg, msg


def test_the_shipped_simulated_probe_states_its_class_and_the_default_does_not():
    sim = probe_model.load_profile("SIM-33")
    assert sim.temperature is not None and set(sim.temperature) == {"accelerometer", "magnetometer"}
    assert probe_model.load_profile("NO-SUCH-MODEL").temperature is None
