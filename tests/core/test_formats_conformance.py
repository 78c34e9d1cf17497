"""Statements of formats.md not guarded elsewhere, each checked as a reader of the files would.

- apply: "one row per input row" (a blank row between frames used to be dropped, so every
  later angle stood beside the wrong frame), "numbers, fractional where frames were
  averaged; temp_c may be empty";
- session: "samples: every raw frame of the captured window, in `columns` order" — any order.
"""

from __future__ import annotations

import contextlib
import io
import json
from pathlib import Path

import numpy as np
import pytest
from calibration_keys import ALWAYS_HELD

from app.cli import main
from app.core.errors import SessionError
from app.core.session import parse_session, write_session
from app.core.simulate import simulate_session
from app.core.solver import solve


def _run(*args: object) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main([str(a) for a in args])
    return code, out.getvalue(), err.getvalue()


@pytest.fixture(scope="module")
def session():
    return simulate_session(21, verification=True)[0]


@pytest.fixture(scope="module")
def calibration(session, tmp_path_factory, qapp) -> Path:
    d = tmp_path_factory.mktemp("conformance")
    s = d / "s.session.json"
    write_session(session, s)
    code, _, err = _run("solve", s, "-o", d / "out")
    assert code == 0, err
    return d / "out" / "calibration.json"


def _frames(session, n: int) -> list[str]:
    """Mean raw frames of the first n verification positions, fractional, as CSV rows."""
    rows = []
    for p in session.by_stage("verification")[:n]:
        m = p.samples[:, :7].mean(axis=0)
        rows.append(",".join(f"{x:.3f}" for x in m))
    return rows


HEADER = "ax,ay,az,fx,fy,fz,temp_c"


def test_apply_gives_one_row_per_input_row_fractional_counts_and_empty_temperatures(session, calibration, tmp_path):
    rows = _frames(session, 4)
    rows[1] = rows[1].rsplit(",", 1)[0] + ","  # temp_c empty
    f = tmp_path / "frames.csv"
    f.write_text("\n".join([HEADER, *rows]) + "\n\n\n")  # blank lines after the last frame end the file
    code, out, err = _run("apply", calibration, f)
    assert code == 0, err
    lines = out.splitlines()
    assert lines[0] == "zenith_deg,azimuth_deg,toolface_deg" and len(lines) == 1 + len(rows)
    ref = [p.reference["zenith_deg"] for p in session.by_stage("verification")[:4]]
    assert [float(x.split(",")[0]) for x in lines[1:]] == pytest.approx(ref, abs=0.1)


@pytest.mark.parametrize("blank", ["", ",,,,,,", " , , ,,,,"])
def test_apply_refuses_a_blank_row_between_frames_naming_its_line(session, calibration, tmp_path, blank):
    rows = _frames(session, 3)
    f = tmp_path / "frames.csv"
    f.write_text("\n".join([HEADER, rows[0], blank, rows[1], rows[2]]) + "\n")
    code, out, err = _run("apply", calibration, f)
    assert code == 2 and out == ""
    assert err.strip().splitlines() == [
        (
            f"inclical apply: {f}: line 3: an empty row between frames; the output has one row per input row: "
            "remove the row or fill it"
        )
    ]
    code, _, err = _run("--lang", "ru", "apply", calibration, f)
    assert code == 2 and "строка 3: пустая строка между кадрами" in err


def test_session_columns_in_any_order_give_the_same_calibration(session):
    doc = json.loads(session.dumps())
    order = ["t_s", "fz", "temp_c", "ax", "fy", "ay", "fx", "az"]
    idx = [doc["columns"].index(c) for c in order]
    for p in doc["positions"]:
        p["samples"] = [[row[k] for k in idx] for row in p["samples"]]
    doc["columns"] = order
    shuffled = parse_session(doc, "shuffled.session.json")
    assert shuffled.columns == order
    a, b = solve(session), solve(shuffled)
    assert a.accepted and b.accepted
    np.testing.assert_allclose(b.accel.params, a.accel.params, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(b.mag.params, a.mag.params, rtol=1e-9, atol=1e-12)
    assert b.azimuth_offset_deg == pytest.approx(a.azimuth_offset_deg, abs=1e-9)
    # and written back in the file's own order, every sample where it was
    again = json.loads(shuffled.dumps())
    assert again["columns"] == order and again["positions"][5]["samples"] == doc["positions"][5]["samples"]


# "Readers reject ... a malformed field with a message naming the file, the field (a JSON
# path such as positions[17].samples[3])": a NaN or Infinity too (it named no field)
@pytest.mark.parametrize(
    ("text", "path", "constant"),
    [
        ('{"a": [1, 2, {"b": NaN}]}', "a[2].b", "NaN"),
        ('{"positions": [{"samples": [[1, -Infinity]]}]}', "positions[0].samples[0][1]", "-Infinity"),
        ("[Infinity]", "[0]", "Infinity"),
    ],
)
def test_a_nan_in_any_json_file_is_named_by_its_path(text, path, constant):
    from app.core.errors import SessionError
    from app.core.validate import parse_json_text

    with pytest.raises(SessionError) as e:
        parse_json_text(text, "f.json")
    assert (e.value.file, e.value.path, e.value.code) == ("f.json", path, "json_constant")
    assert e.value.text("en") == f"f.json: {path}: {constant} is not allowed in JSON (expected a finite number)"
    assert e.value.text("ru") == f"f.json: {path}: {constant} в JSON недопустимо (нужно конечное число)"


def test_apply_names_the_field_of_a_nan_in_the_calibration(calibration, session, tmp_path):
    doc = json.loads(calibration.read_text())
    doc["accelerometer"]["scale"][1] = float("nan")
    bad = tmp_path / "nan.json"
    bad.write_text(json.dumps(doc))
    f = tmp_path / "frames.csv"
    f.write_text("\n".join([HEADER, *_frames(session, 1)]) + "\n")
    code, out, err = _run("apply", bad, f)
    assert code == 2 and out == ""
    assert (
        err == f"inclical apply: {bad}: accelerometer.scale[1]: NaN is not allowed in JSON (expected a finite number)\n"
    )


@pytest.mark.parametrize("temp", ["-99.99", "219.97", "250.00"])
def test_every_frame_the_protocol_accepts_reads_back_from_the_session_it_is_captured_into(tmp_path, temp):
    """A board at 220 °C streamed, was captured and written, and the session could not be read
    (temp_c beyond 200): the wire's range and the session's are one."""
    from app.core.session import Position, Session, read_session
    from app.probe.protocol import IncAsciiV1, inc_checksum

    body = f"INC,17,-32768,32767,13020,-7712,-10874,12601,{temp}".encode()
    [frame] = IncAsciiV1().feed(b"$" + body + b"*%02X\r\n" % inc_checksum(body), 0.0)
    row = [*frame.raw, frame.temp_c, 0.0]
    session = Session(probe={"model": "SIM-33", "serial": "0001"}, started_utc="2026-12-15T08:00:00Z")
    nominal = {"zenith_deg": 90.0, "azimuth_deg": 45.0, "toolface_deg": 0.0}
    reference = {"azimuth_deg": 45.0, "zenith_deg": None}
    session.put(Position("A0-0", "accelerometer", nominal, reference, np.array([row]), plane=0, step=0))
    path = tmp_path / "hot.session.json"
    write_session(session, path)
    [back] = read_session(path).positions
    assert back.samples.tolist() == [row]


def test_a_bad_sample_names_its_json_path_and_the_whole_range(session, tmp_path):
    """The range was printed as -2.14748e+09…2.14748e+09: a reader could not tell the limit."""
    from app.core.errors import SessionError

    doc = json.loads(session.dumps())
    doc["positions"][17]["samples"][3][2] = "x"
    with pytest.raises(SessionError) as e:
        parse_session(doc, "s.session.json")
    assert e.value.text("en") == (
        's.session.json: positions[17].samples[3][2]: expected a finite number within -2147483648…2147483648 for az, got "x"'
    )
    assert "от -2147483648 до 2147483648 для az" in e.value.text("ru")


def test_apply_of_a_calibration_stopped_before_its_fit_says_there_is_nothing_to_apply(session, tmp_path, qapp):
    """--allow-rejected was offered, and then failed on the missing coefficients ("accelerometer:
    expected an object ..., got null"): a gate that stopped the solve leaves nothing to apply."""
    doc = json.loads(session.dumps())
    fy = doc["columns"].index("fy")
    for p in doc["positions"]:
        for row in p["samples"]:
            row[fy] = 1234  # a dead channel: the solve stops before the fit
    s = tmp_path / "dead.session.json"
    s.write_text(json.dumps(doc))
    assert _run("solve", s, "-o", tmp_path / "out")[0] == 3
    cal = tmp_path / "out" / "calibration.json"
    f = tmp_path / "frames.csv"
    f.write_text("\n".join([HEADER, *_frames(session, 1)]) + "\n")
    for extra in ([], ["--allow-rejected"]):
        code, out, err = _run("apply", cal, f, *extra)
        assert code == 3 and out == ""
        [line] = err.strip().splitlines()
        assert line.startswith(
            f"inclical apply: {cal}: this calibration was stopped by its quality gates before any "
        ), line
        assert "magnetometer channel fy is dead" in line and line.endswith("; there is nothing to apply"), line
    code, _, err = _run("--lang", "ru", "apply", cal, f, "--allow-rejected")
    assert code == 3 and err.strip().endswith("; применять нечего")


def test_a_solve_stopped_before_its_fit_still_writes_every_key_formats_md_lists(session, tmp_path, qapp):
    """A dead channel stops the solve before the fit: its calibration.json lacked method,
    accelerometer, magnetometer, azimuth_offset_deg, fit, uncertainty and verification, which
    formats.md says it always holds. They are there, null (verification empty), and the file
    still validates as a rejected calibration."""
    from app.core.calibration_schema import validate_calibration

    doc = json.loads(session.dumps())
    fy = doc["columns"].index("fy")
    for p in doc["positions"]:
        for row in p["samples"]:
            row[fy] = 1234
    s = tmp_path / "dead.session.json"
    s.write_text(json.dumps(doc))
    assert _run("solve", s, "-o", tmp_path / "out")[0] == 3
    cal = json.loads((tmp_path / "out" / "calibration.json").read_text())
    assert [k for k in ALWAYS_HELD if k not in cal] == []
    assert cal["accepted"] is False and cal["verification"] == []
    assert all(cal[k] is None for k in ("method", "accelerometer", "magnetometer", "fit", "uncertainty"))
    validate_calibration(cal, "calibration.json", require_coefficients=False)
    with pytest.raises(SessionError, match="accelerometer"):  # null is no set of coefficients
        validate_calibration(cal, "calibration.json", require_coefficients=True)


def test_verification_entries_hold_zenith_azimuth_and_toolface(calibration):
    """formats.md: per position, reference and computed zenith/azimuth/toolface and their
    errors. The stand reads no toolface at a verification position, so its reference and error
    are null; the computed toolface is a number."""
    ver = json.loads(calibration.read_text())["verification"]
    assert ver
    for v in ver:
        for part in ("reference", "computed", "error"):
            assert {"zenith_deg", "azimuth_deg", "toolface_deg"} <= set(v[part]), (v["id"], part)
        assert v["reference"]["toolface_deg"] is None and v["error"]["toolface_deg"] is None
        assert isinstance(v["computed"]["toolface_deg"], float)
