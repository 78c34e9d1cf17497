"""Hostile and mistaken inputs (issue 12): refused with one line naming file and field, never
a traceback, never a silently wrong calibration; outputs are strict JSON."""

from __future__ import annotations

import copy
import json
import math
import re
from pathlib import Path

import pytest
from test_cli_language import latin_words

from app.cli import main
from app.core.session import read_session
from app.core.simulate import simulate_session


@pytest.fixture(autouse=True)
def _qt(qapp):
    """solve renders the certificate in-process: one QApplication for the whole test run."""
    return qapp


@pytest.fixture(scope="module")
def base(tmp_path_factory, qapp):
    """A simulated session with verification positions, and its accepted calibration."""
    d = tmp_path_factory.mktemp("inputs")
    session, _ = simulate_session(5, verification=True)
    s = d / "s.session.json"
    s.write_text(session.dumps(), encoding="utf-8")
    assert main(["solve", str(s), "-o", str(d / "out")]) == 0
    return json.loads(s.read_text()), json.loads((d / "out" / "calibration.json").read_text())


def _write(tmp_path: Path, name: str, doc) -> Path:
    p = tmp_path / name
    p.write_text(doc if isinstance(doc, str) else json.dumps(doc), encoding="utf-8")
    return p


def _solve(tmp_path, doc, capsys) -> tuple[int, str]:
    s = _write(tmp_path, "x.session.json", doc)
    code = main(["solve", str(s), "-o", str(tmp_path / "out")])
    err = capsys.readouterr().err
    assert "Traceback" not in err
    return code, err


#: names a file holds and a message quotes: JSON literals, columns, stages, nonlinearity forms
TYPED_VALUES = (
    "true",
    "false",
    "null",
    "NaN",
    "Infinity",
    *"ax ay az fx fy fz temp_c".split(),
    *"accelerometer magnetometer verification".split(),
    *"none own-sign printed blend paper".split(),
)


def _in_russian(argv: list[str], capsys, *given: object) -> str:
    """The same refusal with --lang ru: one line, the same place named, no English word in it."""
    code = main([*argv, "--lang", "ru"])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1, err
    echoed = re.sub(r"'[^']*'|\"[^\"]*\"", " ", err)  # values quoted from the file, as they were
    assert latin_words(echoed, *argv, *given, *TYPED_VALUES) == [], err
    return err


def _mutated(doc, fn):
    x = copy.deepcopy(doc)
    fn(x)
    return x


# ------------------------------------------------------------------ site dip and field


def test_a_dip_of_the_wrong_sign_is_refused_naming_the_field_and_both_values(base, tmp_path, capsys):
    session, _ = base
    code, err = _solve(tmp_path, _mutated(session, lambda x: x["site"].update(dip_deg=-85.0)), capsys)
    assert code == 2
    line = err.strip()
    assert "\n" not in line and "site.dip_deg" in line and "-85.0°" in line
    assert "+72.3°" in line  # WMM at 56.86 N 35.90 E, December 2026
    assert not (tmp_path / "out" / "calibration.json").exists()


def test_a_dip_beyond_90_degrees_is_refused(base, tmp_path, capsys):
    session, _ = base
    code, err = _solve(tmp_path, _mutated(session, lambda x: x["site"].update(dip_deg=500)), capsys)
    assert code == 2 and "site.dip_deg" in err and "500" in err and "-90…90" in err


def test_a_dip_a_few_degrees_from_the_model_is_a_warning_not_a_refusal(base, tmp_path, capsys):
    session, _ = base

    def lab(x):  # a lab's session (a simulated one draws its field at random: only its sign is checked)
        x.pop("simulated")
        x["site"].update(dip_deg=80.0)

    code, err = _solve(tmp_path, _mutated(session, lab), capsys)
    assert code == 0
    assert "site dip 80.0° differs by 7.7° from the geomagnetic model's 72.3°" in err
    cal = json.loads((tmp_path / "out" / "calibration.json").read_text())
    assert any("site dip 80.0°" in w for w in cal["warnings"])


def test_a_total_field_in_the_wrong_unit_is_refused(base, tmp_path, capsys):
    session, _ = base
    code, err = _solve(tmp_path, _mutated(session, lambda x: x["site"].update(total_field_nt=52.4)), capsys)
    assert code == 2 and "site.total_field_nt" in err and "nT" in err


# ------------------------------------------------------------------ ranges and sizes


def test_a_quadrant_reading_of_1e300_is_refused_naming_the_position(base, tmp_path, capsys):
    session, _ = base

    def bad(x):
        i = next(i for i, p in enumerate(x["positions"]) if p["stage"] == "verification")
        x["positions"][i]["reference"]["zenith_deg"] = 1e300
        bad.i = i

    code, err = _solve(tmp_path, _mutated(session, bad), capsys)
    assert code == 2 and f"positions[{bad.i}].reference.zenith_deg" in err and "0…180" in err
    assert not (tmp_path / "out" / "certificate.pdf").exists()


def test_a_megabyte_operator_name_is_refused_before_any_work(base, tmp_path, capsys):
    session, _ = base
    code, err = _solve(tmp_path, _mutated(session, lambda x: x.update(operator="x" * 1_000_000)), capsys)
    assert code == 2 and "operator" in err and "at most 256 characters, got 1000000" in err
    assert len(err) < 400  # the name is not echoed back


@pytest.mark.parametrize(
    "mutate, path",
    [
        (lambda x: x.update(operator=5), "operator"),
        (lambda x: x.update(customer="c" * 100_000), "customer"),
        (lambda x: x.update(site=[]), "site"),
        (lambda x: x["site"].update(latitude_deg="56.8"), "site.latitude_deg"),
        (lambda x: x["probe"].update(model=["BI"]), "probe.model"),
        (lambda x: x.update(positions={}), "positions"),
        (lambda x: x["positions"][3].update(plane=True), "positions[3].plane"),
        (lambda x: x["positions"][3].update(nominal=None), "positions[3].nominal"),
        (lambda x: x["positions"][30]["reference"].update(azimuth_deg={}), "positions[30].reference.azimuth_deg"),
        (lambda x: x["positions"][30]["samples"][2].__setitem__(4, "17"), "positions[30].samples[2][4]"),
        (lambda x: x["positions"][30]["samples"][2].__setitem__(4, True), "positions[30].samples[2][4]"),
        (lambda x: x["positions"][30]["samples"][2].__setitem__(6, 1e9), "positions[30].samples[2][6]"),
        (lambda x: x["positions"][30].update(id=7), "positions[30].id"),
        (lambda x: x["positions"][30].update(stage=["magnetometer"]), "positions[30].stage"),
        (lambda x: x.update(columns="ax"), "columns"),
        (lambda x: x.update(version="1"), "version"),
    ],
)
def test_wrong_json_types_are_refused_naming_the_path(base, tmp_path, capsys, mutate, path):
    session, _ = base
    code, err = _solve(tmp_path, _mutated(session, mutate), capsys)
    assert code == 2, err
    assert f": {path}: " in err and err.count("\n") == 1
    ru = _in_russian(["solve", str(tmp_path / "x.session.json"), "-o", str(tmp_path / "out")], capsys, path)
    assert f": {path}: " in ru


def test_deep_nesting_is_refused_not_a_recursion_error(base, tmp_path, capsys):
    session, _ = base
    code, err = _solve(tmp_path, "[" * 200_000 + "]" * 200_000, capsys)
    assert code == 2 and "nested deeper than 32 levels" in err
    deep: list = []
    for _ in range(40):
        deep = [deep]
    code, err = _solve(tmp_path, _mutated(session, lambda x: x.update(notes=deep)), capsys)
    assert code == 2 and "notes" in err and "nested deeper" in err


def test_a_document_larger_than_its_format_allows_is_refused_before_parsing(tmp_path, capsys, monkeypatch):
    import app.core.validate as V

    monkeypatch.setattr(V, "MAX_SESSION_BYTES", 1000)
    p = _write(tmp_path, "big.json", "[" + "1," * 1000 + "1]")
    monkeypatch.setattr(V.json, "loads", lambda *a, **k: pytest.fail("parsed a document over the limit"))
    with pytest.raises(Exception) as e:
        V.load_json(p, V.MAX_SESSION_BYTES)
    assert "larger than" in str(e.value)


# ------------------------------------------------------------------ strict JSON out


def test_one_sample_per_position_gives_strict_json_with_null_noise(base, tmp_path, capsys):
    session, _ = base

    def one(x):
        for p in x["positions"]:
            p["samples"] = p["samples"][:1]

    code, err = _solve(tmp_path, _mutated(session, one), capsys)
    assert code in (0, 3)
    text = (tmp_path / "out" / "calibration.json").read_text()
    cal = json.loads(text, parse_constant=lambda c: pytest.fail(f"{c} in calibration.json"))
    assert cal["noise"] == {"accelerometer_counts": None, "magnetometer_counts": None}
    assert any("single sample" in w for w in cal["warnings"])
    if code == 0:  # and `apply` reads what solve wrote
        frames = _write(tmp_path, "f.csv", "ax,ay,az,fx,fy,fz,temp_c\n1,2,3,4,5,6,\n")
        assert main(["apply", str(tmp_path / "out" / "calibration.json"), str(frames)]) == 0


def test_a_session_never_holds_nan_even_where_a_frame_has_no_temperature(base, tmp_path):
    session, _ = base
    s = read_session(_write(tmp_path, "s.json", session))
    s.positions[0].samples[:, 6] = math.nan
    text = s.dumps()
    assert "NaN" not in text
    back = json.loads(text)
    assert back["positions"][0]["samples"][0][6] is None
    assert read_session(_write(tmp_path, "t.json", text)).positions[0].samples.shape == s.positions[0].samples.shape


def test_a_recording_with_nan_in_a_capture_event_is_refused_not_written_into_the_session(tmp_path, capsys):
    from app.probe.recording import read_recording

    head = json.dumps(
        {
            "format": "inclical.recording",
            "version": 1,
            "protocol": "INC ASCII v1",
            "probe": {"model": "SIM-33", "serial": "1"},
            "started_utc": "2026-12-12T08:00:00Z",
        }
    )
    for bad, path in (
        ('{"event": "capture", "position": "M-3", "reference": {"azimuth_deg": NaN}}', ""),
        ('{"event": "capture", "position": "M-3", "reference": {"azimuth_deg": Infinity}}', ""),
        ('{"event": "capture", "position": "V-0", "reference": {"zenith_deg": "12"}}', "reference.zenith_deg"),
        ('{"event": "capture", "position": "V-0", "reference": {"zenith_deg": 1e300}}', "reference.zenith_deg"),
    ):
        rec = _write(tmp_path, "r.inclrec", f"{head}\n0.0\t#{bad}\n")
        with pytest.raises(Exception) as e:
            list(read_recording(rec).records())  # records are read (and checked) as they stream
        assert type(e.value).__name__ == "SessionError" and "line 2" in str(e.value) and path in str(e.value)
        out = tmp_path / "rep"
        assert main(["replay", str(rec), "--headless", "-o", str(out)]) == 2
        err = capsys.readouterr().err
        assert "Traceback" not in err and "line 2" in err
        assert not (out / "session.json").exists() or "NaN" not in (out / "session.json").read_text()


# ------------------------------------------------------------------ apply trusts nothing


def _apply(tmp_path, cal, capsys, *extra) -> tuple[int, str, str]:
    c = _write(tmp_path, "cal.json", cal)
    f = _write(tmp_path, "f.csv", "ax,ay,az,fx,fy,fz,temp_c\n300,-16000,200,5000,-17000,6000,22\n")
    code = main(["apply", str(c), str(f), *extra])
    out, err = capsys.readouterr()
    assert "Traceback" not in err
    return code, out, err


@pytest.mark.parametrize(
    "mutate, path",
    [
        (
            lambda x: x["accelerometer"]["nonlinearity"]["coefficients"][0].__setitem__(0, None),
            "accelerometer.nonlinearity.coefficients[0][0]",
        ),
        (
            lambda x: x["magnetometer"]["nonlinearity"]["coefficients"][2].__setitem__(1, False),
            "magnetometer.nonlinearity.coefficients[2][1]",
        ),
        (lambda x: x["magnetometer"].pop("nonlinearity"), "magnetometer.nonlinearity"),
        (lambda x: x["magnetometer"]["nonlinearity"].update(degree=1e30), "magnetometer.nonlinearity.degree"),
        (lambda x: x["magnetometer"]["nonlinearity"].update(degree=10**30), "magnetometer.nonlinearity.degree"),
        (lambda x: x["accelerometer"]["nonlinearity"].update(degree=2), "accelerometer.nonlinearity.coefficients[0]"),
        (lambda x: x["accelerometer"]["nonlinearity"].update(form="cubic"), "accelerometer.nonlinearity.form"),
        (lambda x: x["accelerometer"].update(scale=[1, 0, 1]), "accelerometer.scale[1]"),
        (lambda x: x["accelerometer"].update(bias="0"), "accelerometer.bias"),
        (lambda x: x.update(azimuth_offset_deg=None), "azimuth_offset_deg"),
        (lambda x: x.update(accepted="yes"), "accepted"),
        (lambda x: x.update(gate_failures={}), "gate_failures"),
        (lambda x: x.pop("magnetometer"), "magnetometer"),
    ],
)
def test_apply_refuses_a_calibration_that_does_not_validate(base, tmp_path, capsys, mutate, path):
    _, cal = base
    code, out, err = _apply(tmp_path, _mutated(cal, mutate), capsys)
    assert code == 2 and out == "", err
    assert f": {path}: " in err and err.count("\n") == 1
    ru = _in_russian(["apply", str(tmp_path / "cal.json"), str(tmp_path / "f.csv")], capsys, path)
    assert f": {path}: " in ru


def test_apply_refuses_nan_in_a_calibration(base, tmp_path, capsys):
    _, cal = base
    text = json.dumps(cal).replace('"azimuth_offset_deg": ', '"azimuth_offset_deg": NaN, "was": ', 1)
    code, out, err = _apply(tmp_path, text, capsys)
    assert code == 2 and "NaN is not allowed" in err and out == ""


def test_a_linear_triad_applies_when_it_says_so(base, tmp_path, capsys):
    _, cal = base

    def linear(x):
        x["magnetometer"]["nonlinearity"] = {"form": "none", "degree": 0, "coefficients": [[], [], []]}
        x["uncertainty"] = {}  # the budget belongs to the fitted parameters; without it: no budget

    code, out, err = _apply(tmp_path, _mutated(cal, linear), capsys)
    assert code == 0 and len(out.strip().splitlines()) == 2, err
    # a budget left over from the nonlinear fit no longer matches the coefficients: refused
    stale = _mutated(
        cal,
        lambda x: x["magnetometer"].update(nonlinearity={"form": "none", "degree": 0, "coefficients": [[], [], []]}),
    )
    code, _, err = _apply(tmp_path, stale, capsys)
    assert code == 2 and "uncertainty.parameters" in err


def test_apply_refuses_a_rejected_calibration_unless_asked(base, tmp_path, capsys):
    _, cal = base
    rej = _mutated(
        cal,
        lambda x: x.update(
            accepted=False,
            gate_failures=[
                {
                    "gate": "plane residual",
                    "message": "stage-1 plane 1 residual RMS 9.1e-04 g exceeds 5.0e-04 g",
                    "positions": ["A1-0"],
                }
            ],
        ),
    )
    code, out, err = _apply(tmp_path, rej, capsys)
    assert code == 3 and out == ""
    assert err.count("\n") == 1 and "rejected" in err and "plane residual" in err and "--allow-rejected" in err
    code, out, err = _apply(tmp_path, rej, capsys, "--allow-rejected")
    assert code == 0 and out.startswith("zenith_deg,") and len(out.strip().splitlines()) == 2
    assert "rejected" in err
    # what solve writes after a failed gate (no coefficients) is refused the same way
    bare = {k: rej[k] for k in ("format", "version", "accepted", "gate_failures", "probe")}
    assert _apply(tmp_path, bare, capsys)[0] == 3
    code, _, err = _apply(tmp_path, bare, capsys, "--allow-rejected")  # rejected, and nothing to apply
    assert code == 3 and "before any coefficients were fitted" in err and "nothing to apply" in err


# ------------------------------------------------------------------ the command line


@pytest.mark.parametrize(
    "argv",
    [
        ["simulate", "-o", "{tmp}/a.json", "--seed", "-1"],
        ["simulate", "-o", "{tmp}/a.json", "--seed", "1e3"],
        ["probe-sim", "--tcp", "70000"],
        ["probe-sim", "--tcp", "7000", "--rate", "nan"],
        ["probe-sim", "--tcp", "7000", "--rate", "0"],
        ["record", "--port", "loop://", "-o", "{tmp}/r.inclrec", "--seconds", "inf"],
        ["record", "--port", "loop://", "-o", "{tmp}/r.inclrec", "--baud", "-9600"],
        ["gui", "--baud", "fast"],
        ["solve", "{tmp}/none.json", "-o", "{tmp}/o", "--lang", "xx"],
        ["no-such-command"],
    ],
)
def test_odd_command_line_values_give_exit_2_and_one_line(tmp_path, capsys, argv):
    code = main([a.replace("{tmp}", str(tmp_path)) for a in argv])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and "Traceback" not in err
    if "--lang" not in argv:
        _in_russian([a.replace("{tmp}", str(tmp_path)) for a in argv], capsys, "nan", "inf", "fast")


def test_paths_the_program_may_not_write_give_exit_2(base, tmp_path, capsys):
    session, _ = base
    s = _write(tmp_path, "s.json", session)
    blocker = _write(tmp_path, "file", "not a folder")
    for argv in (["solve", str(s), "-o", str(blocker / "out")], ["simulate", "-o", str(blocker / "s.json")]):
        assert main(argv) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and str(blocker) in err


@pytest.mark.parametrize(
    "csv_text, where",
    [
        ("ax,ay,az,fx,fy,fz,temp_c\n" + "1" * 200_000 + ",2,3,4,5,6,\n", ""),  # beyond csv's field limit
        ("ax,ay,az,fx,fy,fz,temp_c\n1e300,2,3,4,5,6,\n", "line 2 column ax"),
        ("ax,ay,az,fx,fy,fz,temp_c\n1,2,3,4,nan,6,\n", "line 2 column fy"),
        ("ax,ay,az,fx,fy,fz,temp_c\n1,2,3,4,5\n", "line 2"),
        ("ax,ay,az\n1,2,3\n", "line 1"),
    ],
)
def test_apply_refuses_frames_it_cannot_read_with_the_line(base, tmp_path, capsys, csv_text, where):
    _, cal = base
    c = _write(tmp_path, "cal.json", cal)
    f = _write(tmp_path, "f.csv", csv_text)
    assert main(["apply", str(c), str(f)]) == 2
    out, err = capsys.readouterr()
    assert out == "" and err.count("\n") == 1 and f"{f}: {where}" in err and "Traceback" not in err
    _in_russian(["apply", str(c), str(f)], capsys, "temp_c")
