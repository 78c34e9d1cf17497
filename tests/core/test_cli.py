"""The headless commands as automation uses them: exit codes, one-line messages, files.

They run in this process through `main([...])` (what the console script calls); one test
runs the program as a process to check that the exit status reaches the shell.
"""

import contextlib
import csv
import io
import json
import os
import subprocess
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
from calibration_keys import ALWAYS_HELD

from app.cli import main

ROOT = Path(__file__).resolve().parents[2]


@dataclass
class Result:
    returncode: int
    stdout: str
    stderr: str


def run(*args, cwd=None) -> Result:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.chdir(cwd or ROOT), contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = main([str(a) for a in args])
        except SystemExit as e:  # argparse's usage errors exit 2
            code = e.code if isinstance(e.code, int) else 2
    return Result(code, out.getvalue(), err.getvalue())


@pytest.mark.slow
def test_the_exit_status_and_message_reach_the_shell(tmp_path, inclical_command):
    env = {**os.environ, "QT_QPA_PLATFORM": "offscreen"}
    r = subprocess.run(
        [*inclical_command, "solve", str(tmp_path / "none.json"), "-o", str(tmp_path / "o")],
        capture_output=True,
        text=True,
        env=env,
        timeout=120,
    )
    assert r.returncode == 2 and r.stderr.strip().splitlines() == [
        f"inclical solve: {tmp_path / 'none.json'}: no such file"
    ], r.stderr
    r = subprocess.run([*inclical_command, "frobnicate"], capture_output=True, text=True, env=env, timeout=120)
    assert r.returncode == 2 and "invalid choice" in r.stderr


@pytest.fixture(scope="module")
def solved(tmp_path_factory, qapp):
    # qapp: the certificate renders with the process's Qt application; made here it is a
    # QApplication, so the GUI tests later in this process can still make widgets
    d = tmp_path_factory.mktemp("cli")
    s = d / "s.session.json"
    r = run("simulate", "-o", s, "--seed", 5, "--verification")
    assert r.returncode == 0, r.stderr
    out = d / "out"
    r = run("solve", s, "-o", out)
    assert r.returncode == 0, r.stderr
    return s, out, r


def test_simulate_writes_48_plus_verification_positions(solved):
    s, _, _ = solved
    doc = json.loads(s.read_text())
    ids = [p["id"] for p in doc["positions"]]
    assert ids[:24] == [f"A{p}-{j}" for p in range(3) for j in range(8)]
    assert ids[24:48] == [f"M-{k}" for k in range(24)] and all(i.startswith("V-") for i in ids[48:])


def test_simulate_is_reproducible(tmp_path):
    a, b = tmp_path / "a.json", tmp_path / "b.json"
    run("simulate", "-o", a, "--seed", 9)
    run("simulate", "-o", b, "--seed", 9)
    assert a.read_bytes() == b.read_bytes()


def test_solve_writes_what_formats_md_lists(solved):
    s, out, r = solved
    cal = json.loads((out / "calibration.json").read_text())
    assert [key for key in ALWAYS_HELD if key not in cal] == []
    assert cal["format"] == "inclical.calibration" and cal["accepted"] is True
    import hashlib

    assert cal["session_sha256"] == hashlib.sha256(s.read_bytes()).hexdigest()
    assert {"degree", "form", "terms"} <= set(cal["method"]["accelerometer"])
    assert (out / "certificate.pdf").read_bytes()[:4] == b"%PDF"
    assert "calibration accepted" in r.stdout


def test_apply_prints_angles_for_raw_frames(solved, tmp_path):
    s, out, _ = solved
    doc = json.loads(s.read_text())
    frames = tmp_path / "frames.csv"
    rows = ["ax,ay,az,fx,fy,fz,temp_c"]
    ver = [p for p in doc["positions"] if p["stage"] == "verification"]
    for p in ver:
        m = np.mean(np.array(p["samples"])[:, :7], 0)
        rows.append(",".join(f"{x:.3f}" for x in m[:6]) + ",")
    frames.write_text("\n".join(rows) + "\n")
    r = run("apply", out / "calibration.json", frames)
    assert r.returncode == 0, r.stderr
    got = list(csv.DictReader(io.StringIO(r.stdout)))
    assert list(got[0]) == ["zenith_deg", "azimuth_deg", "toolface_deg"] and len(got) == len(ver)
    for row, p in zip(got, ver, strict=True):
        assert float(row["zenith_deg"]) == pytest.approx(p["reference"]["zenith_deg"], abs=0.08)


def test_apply_leaves_azimuth_and_toolface_empty_when_vertical(solved, tmp_path):
    from app.commands import read_calibration
    from app.core.solver.uncertainty import invert

    _, out, _ = solved
    cal = read_calibration(out / "calibration.json")
    ra = invert(cal.accel.params, cal.accel.layout, np.array([[0.0, 0.0, 1.0]]))
    rm = invert(cal.mag.params, cal.mag.layout, np.array([[0.3, 0.0, 0.95]]))
    f = tmp_path / "v.csv"
    f.write_text("ax,ay,az,fx,fy,fz,temp_c\n" + ",".join(f"{x:.4f}" for x in np.r_[ra[0], rm[0]]) + ",21.0\n")
    r = run("apply", out / "calibration.json", f)
    assert r.returncode == 0
    line = r.stdout.splitlines()[1].split(",")
    assert float(line[0]) < 0.05 and line[1] == "" and line[2] == ""


BAD_FRAMES = [
    ("ax,ay,az\n1,2,3\n", "line 1", "header"),
    ("ax,ay,az,fx,fy,fz,temp_c\n1,2,3,4,x,6,\n", "line 2 column fy", "number"),
    ("ax,ay,az,fx,fy,fz,temp_c\n1,2,3,4,5\n", "line 2", "fields"),
    ("ax,ay,az,fx,fy,fz,temp_c\n1,2,nan,4,5,6,\n", "line 2 column az", "finite"),
]


@pytest.mark.parametrize("text,where,words", BAD_FRAMES)
def test_apply_rejects_bad_frames_in_one_line(solved, tmp_path, text, where, words):
    _, out, _ = solved
    f = tmp_path / "bad.csv"
    f.write_text(text)
    r = run("apply", out / "calibration.json", f)
    assert r.returncode == 2
    assert len(r.stderr.strip().splitlines()) == 1 and str(f) in r.stderr and where in r.stderr and words in r.stderr
    assert "Traceback" not in r.stderr


def test_apply_rejects_a_malformed_calibration(tmp_path, solved):
    _, out, _ = solved
    cal = json.loads((out / "calibration.json").read_text())
    cal["magnetometer"]["scale"] = [1, 2]
    p = tmp_path / "cal.json"
    p.write_text(json.dumps(cal))
    f = tmp_path / "f.csv"
    f.write_text("ax,ay,az,fx,fy,fz,temp_c\n1,2,3,4,5,6,\n")
    r = run("apply", p, f)
    assert r.returncode == 2 and "magnetometer.scale" in r.stderr and "Traceback" not in r.stderr


def _bad_sessions(doc):
    def m(fn):
        d = json.loads(json.dumps(doc))
        fn(d)
        return json.dumps(d)

    text = json.dumps(doc)
    return {
        "truncated": (text[:5000], "not valid JSON"),
        "format": (m(lambda d: d.update(format="x")), "format"),
        "newer": (m(lambda d: d.update(version=9)), "newer"),
        "nonnumeric": (m(lambda d: d["positions"][2]["samples"][0].__setitem__(0, "x")), "positions[2].samples[0][0]"),
        "nan": (text.replace("[[", "[[NaN,", 1), "NaN"),
        "empty-position": (m(lambda d: d["positions"][7].update(samples=[])), "no samples"),
        "duplicate": (m(lambda d: d["positions"][3].update(id="A0-2")), "duplicate"),
        "missing-plane": (
            m(lambda d: d.update(positions=[p for p in d["positions"] if not p["id"].startswith("A1")])),
            "plane 1",
        ),
        "saturated": (m(lambda d: d["positions"][30]["samples"][0].__setitem__(3, -32767)), "saturated"),
        "missing-field": (m(lambda d: d["positions"][1].pop("reference")), "positions[1].reference"),
    }


def test_every_bad_session_exits_2_in_one_line_and_overwrites_nothing(solved, tmp_path):
    s, _, _ = solved
    doc = json.loads(s.read_text())
    out = tmp_path / "out"
    out.mkdir()
    sentinel = out / "calibration.json"
    sentinel.write_text("previous")
    for name, (text, words) in _bad_sessions(doc).items():
        p = tmp_path / f"{name}.session.json"
        p.write_text(text)
        r = run("solve", p, "-o", out)
        assert r.returncode == 2, (name, r.stderr)
        lines = r.stderr.strip().splitlines()
        assert len(lines) == 1 and str(p) in lines[0] and words in lines[0], (name, lines)
        assert sentinel.read_text() == "previous", name


def test_failed_gates_exit_3_with_reasons_and_no_certificate(solved, tmp_path):
    s, _, _ = solved
    doc = json.loads(s.read_text())
    m5 = [p for p in doc["positions"] if p["id"] == "M-5"][0]
    m5["reference"]["azimuth_deg"] += 45.0
    p = tmp_path / "misplaced.session.json"
    p.write_text(json.dumps(doc))
    out = tmp_path / "out"
    r = run("solve", p, "-o", out)
    assert r.returncode == 3
    assert "M-5" in r.stderr and "Traceback" not in r.stderr
    cal = json.loads((out / "calibration.json").read_text())
    assert cal["accepted"] is False and cal["gate_failures"][0]["positions"] == ["M-5"]
    from app.core.solver.gates import tolerances

    assert cal["tolerances"] == tolerances()  # what it was judged by, also when it failed
    assert not (out / "certificate.pdf").exists()


def test_usage_errors_exit_2():
    assert run("solve").returncode == 2
    assert run("frobnicate").returncode == 2
