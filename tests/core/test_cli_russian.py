"""`inclical solve --lang ru`: the summary, the warnings, the failed gates and the error lines
are Russian; only paths, position ids and the program's name stay as they are."""

from __future__ import annotations

import re

import pytest
from test_cli import run

from app.core.session import write_session
from app.core.simulate import OperatorSlip, simulate_session

#: Latin words a Russian line may hold: the program, the file format, symbols and units
ALLOWED = {
    "inclical",
    "solve",
    "json",
    "JSON",
    "calibration",
    "registry",
    "sync",
    "registration",
    "pending",
    "WMM",
    "sqlite",
    "null",
}


def english(line: str, *known: object) -> list[str]:
    """Latin words of `line` that are not a path or value given to it, nor in ALLOWED."""
    for k in sorted(map(str, known), key=len, reverse=True):
        line = line.replace(k, " ")
    line = re.sub(r"\b[0-9a-f]{12}…", " ", line)  # a calibration's SHA-256, shortened
    return [w for w in re.findall(r"[A-Za-z]{3,}", line) if w not in ALLOWED]


def _session(tmp_path, name, seed=5, **kw):
    session, _ = simulate_session(seed, **kw)
    path = tmp_path / f"{name}.session.json"
    return session, path


def test_failed_gates_are_printed_in_russian(tmp_path):
    session, path = _session(tmp_path, "slip", 402, slips={"A0-3": OperatorSlip("zenith", 25.0)})
    write_session(session, path)
    r = run("solve", path, "-o", tmp_path / "out", "--lang", "ru")
    assert r.returncode == 3, r.stderr
    lines = r.stderr.strip().splitlines()
    assert lines[0].startswith(
        f"inclical solve: {path}: неверно установленное положение: A0-3 не ложится в плоскость 0"
    )
    assert lines[-1] == f"inclical solve: калибровка не принята; см. {tmp_path / 'out' / 'calibration.json'}"
    for line in lines:
        assert english(line, path, tmp_path / "out") == [], line


def test_warnings_and_the_registration_line_are_russian(tmp_path):
    session, path = _session(tmp_path, "warm", 12)
    for k, p in enumerate(session.positions):
        p.samples[:, 6] += 8.0 * k / len(session.positions)
    session.extra.pop("simulated", None)
    session.site["total_field_nt"] = 45000.0
    write_session(session, path)
    r = run("solve", path, "-o", tmp_path / "out", "--lang", "ru", "--registry", f"sqlite:///{tmp_path / 'r.sqlite'}")
    assert r.returncode == 0, r.stderr
    warnings = r.stderr.strip().splitlines()
    assert any(w.startswith("предупреждение: модуль поля места 45000 нТл отличается на") for w in warnings), warnings
    assert any(w.startswith("предупреждение: температура платы за сеанс изменилась на") for w in warnings), warnings
    out = r.stdout.strip().splitlines()
    assert out[0].startswith(f"{tmp_path / 'out'}: калибровка принята — акселерометры:")
    assert "зарегистрирована как ожидающая утверждения" in out[1]
    for line in warnings + out:
        assert english(line, tmp_path / "out", tmp_path / "r.sqlite") == [], line


@pytest.mark.parametrize("case", ["missing", "truncated", "empty", "plane", "dip sign"])
def test_an_unusable_session_is_one_russian_line(case, tmp_path):
    session, path = _session(tmp_path, case.replace(" ", "_"))
    want = {
        "missing": "нет такого файла",
        "truncated": "не JSON: ошибка в строке",
        "empty": "файл пуст",
        "plane": "positions: в плоскости 2 этапа 1 0 положений из 8 (нет A2-0,",
        "dip sign": "site.dip_deg: введено -70.0°, а модель геомагнитного поля (WMM) даёт +",
    }[case]
    if case == "plane":
        session.positions = [p for p in session.positions if not p.id.startswith("A2-")]
    if case == "dip sign":
        session.site["dip_deg"] = -70.0
    if case != "missing":
        write_session(session, path)
    if case == "truncated":
        path.write_bytes(path.read_bytes()[:500])
    if case == "empty":
        path.write_bytes(b"")
    r = run("solve", path, "-o", tmp_path / "out", "--lang", "ru")
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"inclical solve: {path}: ") and want in lines[0], lines
    assert english(lines[0], path, ": positions:", "site.dip_deg") == [], lines[0]  # JSON paths name the file's keys
    # the same error in English, as before
    r = run("solve", path, "-o", tmp_path / "out")
    assert r.returncode == 2 and not re.search("[а-яА-Я]", r.stderr), r.stderr


def test_a_field_the_certificate_needs_is_named_in_russian(tmp_path):
    """The certificate refuses a calibration without a field it states; the reason reads in Russian."""
    import json

    from app.core.calibration import Calibration
    from app.report.certificate import write_certificate
    from app.report.facts import CertificateDataError

    session, path = _session(tmp_path, "ok")
    write_session(session, path)
    assert run("solve", path, "-o", tmp_path / "out").returncode == 0
    doc = json.loads((tmp_path / "out" / "calibration.json").read_text(encoding="utf-8"))
    del doc["probe"]["serial"]
    with pytest.raises(CertificateDataError) as e:
        write_certificate(Calibration.from_json(doc, "calibration.json"), tmp_path / "c.pdf", "ru")
    assert str(e.value).endswith(": probe.serial: missing — the certificate cannot be issued without it")
    assert e.value.text("ru").endswith(": probe.serial: отсутствует — без этого сертификат выпустить нельзя")
