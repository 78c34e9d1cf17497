"""`inclical apply --uncertainty`: the expanded uncertainty columns, and bad input as `apply` has it."""

import csv
import io
import json
import re

import numpy as np
import pytest
from test_cli import BAD_FRAMES, run, solved  # noqa: F401  (its module fixture: one solve here)

U_COLUMNS = ["u_zenith_deg", "u_azimuth_deg", "u_toolface_deg"]


def _frames(tmp_path, rows):
    f = tmp_path / "f.csv"
    f.write_text("ax,ay,az,fx,fy,fz,temp_c\n" + "".join(",".join(f"{x:.4f}" for x in r) + ",\n" for r in rows))
    return f


@pytest.fixture(scope="module")
def solved_quiet_day(tmp_path_factory, qapp):
    """The test_cli probe (seed 5) solved with the lab's profile stating the field's change the
    simulated day has: its declination swings by 0.01–0.05° over 24 h, so by < 0.01° in the
    session (the default profile allows 0.06°)."""
    d = tmp_path_factory.mktemp("quiet")
    (d / "stand_profile.json").write_text(
        json.dumps(
            {
                "format": "inclical.stand-profile",
                "version": 1,
                "components": {"field_change_deg": {"value": 0.006, "distribution": "rectangular"}},
            }
        )
    )
    s = d / "s.session.json"
    assert run("simulate", "-o", s, "--seed", 5, "--verification").returncode == 0
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("INCLICAL_CONFIG_DIR", str(d))
        r = run("solve", s, "-o", d / "out")
    assert r.returncode == 0, r.stderr
    doc = json.loads((d / "out" / "calibration.json").read_text())
    assert doc["uncertainty"]["stand_profile"]["components"]["field_change_deg"]["value"] == 0.006
    return s, d / "out", r


def test_uncertainty_columns_follow_the_angles_and_grow_towards_vertical(solved_quiet_day, tmp_path):
    from app.commands import read_calibration
    from app.core import angles as ang
    from app.core.solver.uncertainty import invert

    _, out, _ = solved_quiet_day
    cal = read_calibration(out / "calibration.json")
    g, b = ang.vectors_from_angles(
        np.array([90.0, 8.0, 0.0]), np.array([40.0, 40.0, 0.0]), np.array([30.0, 30.0, 0.0]), cal.dip_deg
    )
    rows = np.concatenate([invert(cal.accel.params, cal.accel.layout, g), invert(cal.mag.params, cal.mag.layout, b)], 1)
    r = run("apply", out / "calibration.json", _frames(tmp_path, rows), "--uncertainty")
    assert r.returncode == 0, r.stderr
    got = list(csv.DictReader(io.StringIO(r.stdout)))
    assert list(got[0]) == ["zenith_deg", "azimuth_deg", "toolface_deg"] + U_COLUMNS and len(got) == 3
    horiz, steep, vertical = got
    assert 0 < float(horiz["u_zenith_deg"]) < 0.05 and 0 < float(horiz["u_azimuth_deg"]) < 0.5
    # near vertical the azimuth and toolface are barely defined: their U is much larger. The
    # azimuth's growth shows on a profile that states the field's change the day has: the
    # default profile's 0.06° reaches the azimuth through the magnetometer fit, most at
    # horizontal (70 % of its variance at this attitude) and not near vertical, and hides it.
    # Measured on 30 standard probes at these two attitudes: the real azimuth error's RMS
    # grows 2.0× from horizontal to 8°; U on this profile 1.95× (median of 20 probes).
    assert float(steep["u_azimuth_deg"]) > 1.1 * float(horiz["u_azimuth_deg"])
    assert float(steep["u_toolface_deg"]) > 3 * float(horiz["u_toolface_deg"])
    # at vertical they are undefined: empty, like the angles themselves
    assert vertical["azimuth_deg"] == vertical["u_azimuth_deg"] == ""
    assert vertical["toolface_deg"] == vertical["u_toolface_deg"] == "" and float(vertical["u_zenith_deg"]) > 0
    plain = run("apply", out / "calibration.json", _frames(tmp_path, rows))
    assert [ln.split(",")[:3] for ln in r.stdout.splitlines()[1:]] == [
        ln.split(",") for ln in plain.stdout.splitlines()[1:]
    ]


@pytest.mark.parametrize("text,where,words", BAD_FRAMES)
def test_apply_with_uncertainty_rejects_bad_frames_in_one_line(solved, tmp_path, text, where, words):  # noqa: F811
    _, out, _ = solved
    f = tmp_path / "bad.csv"
    f.write_text(text)
    r = run("apply", out / "calibration.json", f, "--uncertainty")
    assert r.returncode == 2 and r.stdout == ""
    assert len(r.stderr.strip().splitlines()) == 1 and str(f) in r.stderr and where in r.stderr and words in r.stderr


@pytest.mark.parametrize(
    "change,where",
    [
        (lambda u: u.pop("covariance"), "uncertainty.covariance"),
        (lambda u: u.update(covariance=[[0.0]]), "uncertainty.covariance"),
        (
            lambda u: u.update(parameters=u["parameters"][:-1], covariance=[r[:-1] for r in u["covariance"][:-1]]),
            "uncertainty.parameters",
        ),
        (
            lambda u: u.update(bias_variance={"accelerometer": "x", "magnetometer": 0}),
            "uncertainty.bias_variance.accelerometer",
        ),
    ],
)
def test_apply_with_uncertainty_rejects_a_calibration_without_a_usable_budget(solved, tmp_path, change, where):  # noqa: F811
    _, out, _ = solved
    doc = json.loads((out / "calibration.json").read_text())
    change(doc["uncertainty"])
    p = tmp_path / "cal.json"
    p.write_text(json.dumps(doc))
    r = run("apply", p, _frames(tmp_path, [[1, 2, 3, 4, 5, 6]]), "--uncertainty")
    assert r.returncode == 2 and r.stdout == "" and "Traceback" not in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1 and str(p) in r.stderr and f"{where}:" in r.stderr


def test_solve_with_a_malformed_lab_stand_profile_exits_2_naming_file_and_field(solved, tmp_path):  # noqa: F811
    import os
    import subprocess
    import sys

    from test_cli import ROOT

    s, _, _ = solved
    (tmp_path / "stand_profile.json").write_text(json.dumps({"components": {"level_sweep_deg": {"value": "small"}}}))
    env = {**os.environ, "QT_QPA_PLATFORM": "offscreen", "INCLICAL_CONFIG_DIR": str(tmp_path)}
    r = subprocess.run(
        [sys.executable, "-m", "app.cli", "solve", str(s), "-o", str(tmp_path / "out")],
        capture_output=True,
        text=True,
        cwd=ROOT,
        env=env,
        timeout=300,
    )
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert str(tmp_path / "stand_profile.json") in r.stderr and "components.level_sweep_deg.value" in r.stderr
    assert not (tmp_path / "out" / "calibration.json").exists()


def test_solve_in_russian_prints_its_summary_line_in_russian(solved, tmp_path):  # noqa: F811
    s, _, _ = solved
    r = run("solve", s, "-o", tmp_path / "ru", "--lang", "ru")
    assert r.returncode == 0, r.stderr
    line = r.stdout.splitlines()[0]
    assert "калибровка принята — акселерометры: по знаку собственной проекции, степень" in line
    assert "проверка: макс. |погрешность| зенитного угла" in line
    assert not re.findall(r"[A-Za-z]{4,}", line.split(":", 1)[1].replace("ru", "")), line
