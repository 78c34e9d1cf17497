"""tolerances.json is the one source of the gates' limits: read strictly, recorded in calibration.json."""

from __future__ import annotations

import json

import pytest

from app.core.errors import SessionError
from app.core.simulate import simulate_session
from app.core.solver import solve
from app.core.solver.gates import TOLERANCE_FIELDS, parse_tolerances, tolerances
from app.resources import TOLERANCES, resource

SHIPPED = resource(*TOLERANCES).read_text(encoding="utf-8")


def test_the_shipped_file_holds_every_limit():
    tol = tolerances()
    assert set(tol) == set(TOLERANCE_FIELDS)
    assert tol == json.loads(SHIPPED)


@pytest.mark.parametrize(
    "edit, field, words",
    [
        (lambda d: d.pop("mag_rms_limit"), "mag_rms_limit", "missing"),
        (lambda d: d.update(mag_rms_limt=0.002), "mag_rms_limt", "unknown tolerance"),
        (lambda d: d.update(outlier_sigma="10"), "outlier_sigma", "expected a non-negative number, got '10'"),
        (lambda d: d.update(plane_rms_limit_g=-1e-4), "plane_rms_limit_g", "non-negative"),
        (lambda d: d.update(max_outliers=2.5), "max_outliers", "whole number"),
        (lambda d: d.update(temperature_range_warn_c=True), "temperature_range_warn_c", "got True"),
    ],
)
def test_a_malformed_file_names_the_file_and_the_field(edit, field, words):
    d = json.loads(SHIPPED)
    edit(d)
    with pytest.raises(SessionError) as e:
        parse_tolerances(json.dumps(d), "/x/tolerances.json")
    assert e.value.file == "/x/tolerances.json" and e.value.path == field and words in e.value.problem


def test_broken_json_is_an_error_not_the_defaults():
    with pytest.raises(SessionError, match=r"tolerances.json: not valid JSON at line 1"):
        parse_tolerances('{"outlier_sigma": 10,', "tolerances.json")
    with pytest.raises(SessionError, match="expected a JSON object"):
        parse_tolerances("[1, 2]", "tolerances.json")


def test_a_malformed_shipped_file_stops_the_solve(monkeypatch):
    import app.core.solver.gates as gates

    monkeypatch.setattr(gates, "resource", lambda *parts: _Fake('{"outlier_sigma": 10}'))
    s, _ = simulate_session(2)
    with pytest.raises(SessionError, match="fake/tolerances.json: accel_outlier_floor_g: missing"):
        solve(s)


class _Fake:
    def __init__(self, text: str) -> None:
        self.text = text

    def read_text(self, encoding: str = "utf-8") -> str:
        return self.text

    def __str__(self) -> str:
        return "fake/tolerances.json"


def test_calibration_json_records_the_tolerances_it_was_judged_by():
    s, _ = simulate_session(2)
    cal = solve(s)
    doc = cal.to_json()
    assert doc["tolerances"] == tolerances()
    from app.core.calibration import Calibration

    assert Calibration.from_json(doc).tolerances == doc["tolerances"]


@pytest.mark.parametrize(
    ("edit", "ru"),
    [
        (lambda d: d.update(mag_rms_limt=0.002), "mag_rms_limt: неизвестный допуск (известны: "),
        (lambda d: d.update(outlier_sigma="10"), "outlier_sigma: ожидалось неотрицательное число, записано '10'"),
        (lambda d: d.update(max_outliers=2.5), "max_outliers: ожидалось целое число, записано 2.5"),
        (lambda d: d.pop("mag_rms_limit"), "mag_rms_limit: отсутствует"),
    ],
)
def test_a_malformed_file_is_worded_in_russian_too(edit, ru):
    """The reasons were English inside the Russian line of `solve --lang ru`."""
    d = json.loads(SHIPPED)
    edit(d)
    with pytest.raises(SessionError) as e:
        parse_tolerances(json.dumps(d), "/x/tolerances.json")
    assert e.value.text("ru").startswith(f"/x/tolerances.json: {ru}"), e.value.text("ru")
