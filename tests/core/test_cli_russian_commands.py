"""Every command in Russian: its error line and its summary hold no English word — only file
names, ids, units, option and command names — while what other programs read stays English."""

from __future__ import annotations

import csv
import io
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest
from test_cli import run
from test_cli_language import latin_words

from app.core.session import write_session
from app.core.simulate import OperatorSlip, simulate_session

ROOT = Path(__file__).resolve().parents[2]


def russian(text: str, *given: object) -> str:
    """`text` after checking it is Russian: Cyrillic in every line, no English word left."""
    lines = text.strip().splitlines()
    assert lines, "nothing printed"
    for line in lines:
        assert re.search("[а-яА-Я]", line), line
        assert latin_words(line, *given) == [], line
    return text


@pytest.fixture(scope="module")
def solved(tmp_path_factory):
    """A simulated session and its accepted calibration (solved in English)."""
    tmp = tmp_path_factory.mktemp("solved")
    session, _ = simulate_session(5, verification=True)
    path = tmp / "s.session.json"
    write_session(session, path)
    r = run("solve", path, "-o", tmp / "out", "--registry", f"sqlite:///{tmp / 'r.sqlite'}")
    assert r.returncode == 0, r.stderr
    return tmp, path, tmp / "out"


# -- simulate -------------------------------------------------------------------------------------


def test_simulate_in_russian(tmp_path):
    r = run("simulate", "-o", tmp_path / "s.json", "--lang", "ru")
    assert r.returncode == 0, r.stderr
    doc = json.loads((tmp_path / "s.json").read_text(encoding="utf-8"))
    probe = doc["probe"]
    assert r.stdout.startswith(f"{tmp_path / 's.json'}: положений: {len(doc['positions'])}, прибор")
    russian(r.stdout, tmp_path / "s.json", probe["model"], probe["serial"])
    r = run("simulate", "-o", tmp_path, "--lang", "ru")
    assert r.returncode == 2
    assert r.stderr == f"inclical simulate: {tmp_path}: это папка, а не имя файла\n"


# -- solve: the locale alone makes it Russian, --lang en overrides it ------------------------------


def test_solve_follows_the_locale_and_lang_en_overrides_it(tmp_path, monkeypatch):
    session, _ = simulate_session(402, slips={"A0-3": OperatorSlip("zenith", 25.0)})
    path = tmp_path / "slip.session.json"
    write_session(session, path)
    monkeypatch.setenv("LANG", "ru_RU.UTF-8")
    r = run("solve", path, "-o", tmp_path / "out")
    assert r.returncode == 3
    assert "неверно установленное положение: A0-3" in r.stderr
    russian(r.stderr, path, tmp_path / "out", "A0-3")
    r = run("solve", path, "-o", tmp_path / "out", "--lang", "en", "--replace")
    assert r.returncode == 3 and "misplaced position: A0-3" in r.stderr
    assert not re.search("[а-яА-Я]", r.stderr)


# -- apply ---------------------------------------------------------------------------------------


def test_apply_errors_in_russian(solved, tmp_path):
    _, _, out = solved
    cal = out / "calibration.json"
    frames = tmp_path / "f.csv"
    frames.write_text("a,b\n1,2\n", encoding="utf-8")
    r = run("apply", cal, frames, "--lang", "ru")
    assert r.returncode == 2
    assert r.stderr == (
        f"inclical apply: {frames}: строка 1: ожидался заголовок ax,ay,az,fx,fy,fz,temp_c; записано a,b\n"
    )
    frames.write_text("ax,ay,az,fx,fy,fz,temp_c\n1,2,3,4,5,x,\n", encoding="utf-8")
    r = run("apply", cal, frames, "--lang", "ru")
    assert r.stderr == f"inclical apply: {frames}: строка 2, столбец fz: ожидалось число, а записано 'x'\n"
    russian(r.stderr, frames, "'x'", "fz")
    broken = json.loads(cal.read_text(encoding="utf-8"))
    broken["azimuth_offset_deg"] = "east"
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(broken), encoding="utf-8")
    r = run("apply", bad, frames, "--lang", "ru")
    assert r.returncode == 2
    assert r.stderr == (
        f'inclical apply: {bad}: azimuth_offset_deg: ожидалось конечное число от -360 до 360°; записано "east"\n'
    )
    r = run("apply", bad, frames, "--lang", "en")
    assert r.stderr == (
        f'inclical apply: {bad}: azimuth_offset_deg: expected a finite number within -360…360°, got "east"\n'
    )


def test_apply_of_a_rejected_calibration_in_russian_and_its_csv_stays_english(solved, tmp_path):
    _, _, out = solved
    doc = json.loads((out / "calibration.json").read_text(encoding="utf-8"))
    doc["accepted"] = False
    doc["gate_failures"] = [
        {
            "gate": "misplaced position",
            "message": "M1-4: azimuth misfit 4.98° against the limb",
            "positions": ["M1-4"],
            "code": "limb_misfit",
            "params": {"id": "M1-4", "misfit": 4.98},
        }
    ]
    cal = tmp_path / "rejected.json"
    cal.write_text(json.dumps(doc), encoding="utf-8")
    frames = tmp_path / "f.csv"
    frames.write_text("ax,ay,az,fx,fy,fz,temp_c\n100,200,16000,20000,0,40000,25\n", encoding="utf-8")
    r = run("apply", cal, frames, "--lang", "ru")
    assert r.returncode == 3
    assert r.stderr.startswith(
        f"inclical apply: {cal}: калибровка отклонена по критериям качества: неверно установленное положение: "
        "M1-4: расхождение с лимбом по азимуту 4.98°"
    )
    russian(r.stderr, cal, "M1-4")
    r = run("apply", cal, frames, "--allow-rejected", "--lang", "ru")
    assert r.returncode == 0
    assert r.stderr == f"предупреждение: {cal}: применена, хотя отклонена по критериям качества (--allow-rejected)\n"
    rows = list(csv.reader(io.StringIO(r.stdout)))
    assert rows[0] == ["zenith_deg", "azimuth_deg", "toolface_deg"] and len(rows) == 2


# -- field ----------------------------------------------------------------------------------------


def test_field_in_russian_keeps_its_key_value_lines(capsys):
    r = run("field", "--lat", "56.86", "--lon", "35.9", "--date", "2026-13-01", "--lang", "ru")
    assert r.returncode == 2
    assert r.stderr == "inclical field: --date: ожидалась дата ГГГГ-ММ-ДД; задано '2026-13-01'\n"
    r = run("field", "--lat", "56.86", "--lon", "35.9", "--date", "2026-12-12", "--lang", "ru")
    assert r.returncode == 0
    keys = [line.split("=")[0] for line in r.stdout.splitlines()]
    assert keys == ["total_field_nt", "dip_deg", "declination_deg", "model", "date"]  # for scripts: as before


# -- review and the registry ------------------------------------------------------------------------


def test_review_and_registry_in_russian(solved, tmp_path):
    tmp, session, out = solved
    url = f"sqlite:///{tmp / 'r.sqlite'}"
    r = run("review", out, "--reject", "--by", "Петров", "--registry", url, "--lang", "ru")
    assert r.returncode == 2
    assert r.stderr == "inclical review: review --reject: нужен --comment ТЕКСТ (почему отклонена)\n"
    r = run("review", tmp_path / "nothing", "--approve", "--by", "Петров", "--registry", url, "--lang", "ru")
    assert r.returncode == 2
    russian(r.stderr, tmp_path / "nothing")
    r = run("registry", "show", "9999", "--registry", url, "--lang", "ru")
    assert r.returncode == 2
    assert r.stderr == f"inclical registry: реестр {url}: нет калибровок прибора с заводским номером '9999'\n"
    r = run("registry", "list", "--registry", url, "--lang", "ru")
    assert r.returncode == 0
    lines = r.stdout.splitlines()
    assert lines[0].split()[:4] == ["номер", "модель", "состояние", "сертификат"]
    assert "ожидает утверждения" in lines[1] and " нет " in lines[1]
    serial = lines[1].split()[0]
    russian(lines[0], "UTC")
    russian(
        lines[1], *lines[1].split()[:2], *re.findall(r"\S*T\S*Z|[0-9a-f]{12}", lines[1]), "Simulated operator"
    )  # the operator's name as typed
    r = run("registry", "show", serial, "--registry", url, "--lang", "ru")
    assert r.returncode == 0 and r.stdout.startswith(f"прибор № {serial} (")
    russian(r.stdout, serial, *re.findall(r"\S*T\S*Z|SIM-\d+", r.stdout))
    r = run("registry", "list", "--json", "--registry", url, "--lang", "ru")
    rows = json.loads(r.stdout)
    assert rows[0]["status"] == "pending" and "serial" in rows[0]  # for programs: English keys and values
    r = run("review", out, "--approve", "--by", "Петров", "--registry", url, "--lang", "ru")
    assert r.returncode == 0, r.stderr
    label = r.stdout.strip()
    r = run("review", out, "--approve", "--by", "Петров", "--registry", url, "--lang", "ru")
    assert r.returncode == 0 and r.stdout.strip() == label
    assert r.stderr.startswith(f"inclical review: {label} (уже утверждён: Петров, ")
    russian(r.stderr, label, *re.findall(r"\S*T\S*Z", r.stderr))
    r = run("registry", "sync", out, "--registry", url, "--lang", "ru")
    assert r.returncode == 0
    assert r.stdout.startswith(f"{out}: уже зарегистрирована в {url} (калибровка ")
    russian(r.stdout, out, url)


# -- gui and desk without a display ------------------------------------------------------------------


@pytest.mark.slow
@pytest.mark.parametrize("cmd", ["gui", "desk"])
def test_gui_and_desk_without_a_display_say_so_in_russian(cmd):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM")}
    env["LANG"] = "ru_RU.UTF-8"
    r = subprocess.run(
        [sys.executable, "-m", "app.cli", cmd], capture_output=True, text=True, cwd=ROOT, env=env, timeout=120
    )
    assert r.returncode == 2
    assert r.stderr.startswith(f"inclical {cmd}: нет дисплея (DISPLAY и WAYLAND_DISPLAY не заданы)")
    russian(r.stderr, "Xvfb")


@pytest.mark.parametrize(
    "name, text, said",
    [
        ("lab_settings.json", '{"name": 5}', "name: ожидалось: текст; записано 5"),
        ("lab_settings.json", '{"nmae": "Lab"}', "nmae: неизвестное поле; известны: "),
        ("lab_settings.json", "{", "строка 1: ошибка JSON"),
        (
            "stand_profile.json",
            '{"components": {"quadrant_deg": {"value": -1}}}',
            "components.quadrant_deg.value: ожидалось конечное число ≥ 0; записано -1",
        ),
    ],
)
def test_a_broken_lab_file_is_named_in_russian(solved, tmp_path, monkeypatch, name, text, said):
    _, session, _ = solved
    monkeypatch.setenv("INCLICAL_CONFIG_DIR", str(tmp_path))
    (tmp_path / name).write_text(text, encoding="utf-8")
    r = run("solve", session, "-o", tmp_path / "out", "--lang", "ru")
    assert r.returncode == 2, r.stderr
    assert r.stderr.startswith(f"inclical solve: {tmp_path / name}: ") and said in r.stderr, r.stderr
    russian(r.stderr, tmp_path / name, "nmae", "name", "address", "location", "accreditation")
