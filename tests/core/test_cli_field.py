"""`inclical field`: the geomagnetic model's values for a site and date (the bundle's smoke
test compares the frozen program's output with this one)."""

from __future__ import annotations

import pytest

from app.cli import main


def _values(text: str) -> dict[str, str]:
    return dict(line.split("=", 1) for line in text.strip().splitlines())


def test_field_prints_the_model_values_for_central_russia(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["field", "--lat", "56.86", "--lon", "35.90", "--date", "2026-12-12"]) == 0
    v = _values(capsys.readouterr().out)
    # WMM: about 53 µT with a dip of about 72° there (conventions.md quotes ~72° for central Russia)
    assert 50000 < float(v["total_field_nt"]) < 56000
    assert 70 < float(v["dip_deg"]) < 75
    assert v["model"].startswith("WMM") and v["date"] == "2026-12-12"


def test_field_in_the_southern_hemisphere_has_an_upward_dip(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["field", "--lat", "-33.9", "--lon", "18.4", "--date", "2026-06-01"]) == 0
    assert float(_values(capsys.readouterr().out)["dip_deg"]) < -50


@pytest.mark.parametrize(
    "argv",
    [
        ["--lat", "91", "--lon", "0"],
        ["--lat", "0", "--lon", "400"],
        ["--lat", "0", "--lon", "0", "--date", "2026-13-01"],
    ],
)
def test_field_refuses_an_impossible_site_or_date(argv: list[str], capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["field", *argv]) == 2
    err = capsys.readouterr().err
    assert err.startswith("inclical field: ") and len(err.strip().splitlines()) == 1


@pytest.mark.parametrize("date", ["1890-01-01", "2040-06-01"])
def test_a_date_outside_the_models_years_is_said_in_each_language(
    date: str, capsys: pytest.CaptureFixture[str]
) -> None:
    """The model's values for 1890 were printed as if they were known (it extrapolates silently)."""
    for lang, said in (
        ("en", f"warning: {date} is outside the years WMM-2025 is made for (2025–2030): the values are extrapolated"),
        ("ru", f"предупреждение: {date} вне лет, для которых составлена модель WMM-2025 (2025–2030)"),
    ):
        assert main(["--lang", lang, "field", "--lat", "56.86", "--lon", "35.90", "--date", date]) == 0
        out, err = capsys.readouterr()
        assert f"date={date}" in out and err.startswith(said), err
    assert main(["field", "--lat", "56.86", "--lon", "35.90", "--date", "2027-01-01"]) == 0
    assert capsys.readouterr().err == ""
