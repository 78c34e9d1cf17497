"""`inclical solve` into a folder whose certificate is numbered keeps that certificate.

Solving the same session again makes the same calibration.json and would render a DRAFT
over the approved certificate (it did: the folder then held a draft while the registry said
approved). The numbered certificate is kept, with --replace too, and the line names it."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from aged import aged_session
from reg_pdf import pages

from app.cli import main
from app.core.session import write_session


@pytest.fixture
def approved(registry_url: str, tmp_path: Path, capsys) -> tuple[Path, Path, str]:
    src = tmp_path / "s.json"
    write_session(aged_session(0.0), src)
    out = tmp_path / "out"
    assert main(["solve", str(src), "-o", str(out), "--registry", registry_url]) == 0
    assert main(["review", str(out), "--approve", "--by", "Petrov", "--registry", registry_url]) == 0
    number = capsys.readouterr().out.strip().splitlines()[-1]
    assert number == "IC-000001"
    return src, out, number


@pytest.mark.parametrize("extra", [[], ["--replace"]])
def test_solving_again_into_an_approved_folder_keeps_the_numbered_certificate(
    registry_url: str, approved, extra: list[str], capsys
) -> None:
    src, out, number = approved
    before = {f.name: f.read_bytes() for f in out.iterdir()}
    code = main(["solve", str(src), "-o", str(out), "--registry", registry_url, *extra])
    err = capsys.readouterr().err
    assert code == 2
    assert err.strip().splitlines() == [
        (
            f"inclical solve: {out / 'certificate.pdf'}: is certificate {number}, approved in the registry; it is "
            f"kept — solve into another output folder (a new number for this calibration: inclical review {out} "
            "--reissue)"
        )
    ]
    assert {f.name: f.read_bytes() for f in out.iterdir()} == before
    assert all(f"Certificate No. {number}" in p and "DRAFT" not in p for p in pages(out / "certificate.pdf"))


def test_the_refusal_is_russian_with_lang_ru_and_traced_by_folder_after_an_edit(
    registry_url: str, approved, capsys
) -> None:
    src, out, number = approved
    cal = out / "calibration.json"
    doc = json.loads(cal.read_text())
    doc["operator_note"] = "edited by hand"
    cal.write_text(json.dumps(doc))  # no longer the registered SHA-256: found by its folder
    cert = (out / "certificate.pdf").read_bytes()
    code = main(["--lang", "ru", "solve", str(src), "-o", str(out), "--registry", registry_url])
    err = capsys.readouterr().err
    assert code == 2 and f"это сертификат {number}, утверждённый в реестре; он сохранён" in err
    assert (out / "certificate.pdf").read_bytes() == cert


def test_a_pending_folder_is_solved_again_as_before(registry_url: str, tmp_path: Path, capsys) -> None:
    src = tmp_path / "s.json"
    write_session(aged_session(0.0), src)
    out = tmp_path / "out"
    assert main(["solve", str(src), "-o", str(out), "--registry", registry_url]) == 0
    cal = (out / "calibration.json").read_bytes()
    assert main(["solve", str(src), "-o", str(out), "--registry", registry_url]) == 0
    assert "already registered" in capsys.readouterr().out
    assert (out / "calibration.json").read_bytes() == cal
