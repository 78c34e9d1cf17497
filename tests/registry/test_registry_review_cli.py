"""`inclical solve` → pending + DRAFT; `inclical review` approve / reject / reissue; tampering
refused; on both databases. The certificates are read back with pdftotext."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from aged import aged_session
from reg_pdf import pages

from app.cli import main
from app.core.session import write_session
from app.registry import Registry


def _review(folder: Path, url: str, *extra: str) -> int:
    return main(["review", str(folder), "--registry", url, *extra])


def _list(url: str, capsys, *extra: str) -> list[dict]:
    capsys.readouterr()
    assert main(["registry", "list", "--json", "--registry", url, *extra]) == 0
    return json.loads(capsys.readouterr().out)


def test_solve_registers_pending_and_writes_a_draft_marked_on_every_page(
    registry_url: str, tmp_path: Path, capsys
) -> None:
    src = tmp_path / "s.json"
    write_session(aged_session(0.0), src)
    out = tmp_path / "out"
    assert main(["solve", str(src), "-o", str(out), "--registry", registry_url]) == 0
    assert "registered as pending" in capsys.readouterr().out
    assert (out / "session.json").read_bytes() == src.read_bytes()
    text = pages(out / "certificate.pdf")
    assert len(text) >= 2 and all("DRAFT — not approved" in p for p in text)
    assert "IC-0" not in " ".join(text)
    rows = _list(registry_url, capsys)
    assert [(r["serial"], r["status"], r["certificate"]) for r in rows] == [("0007", "pending", None)]


def test_approve_renders_the_final_certificate_with_number_and_approver(
    registry_url: str, folder: Path, capsys
) -> None:
    assert main(["registry", "sync", str(folder), "--registry", registry_url]) == 0
    capsys.readouterr()
    assert _review(folder, registry_url, "--approve", "--by", "Petrov S.", "--comment", "checked") == 0
    number = capsys.readouterr().out.strip()
    assert number == "IC-000001"
    text = pages(folder / "certificate.pdf")
    assert all("DRAFT" not in p for p in text)
    assert all(f"Certificate No. {number}" in p for p in text)  # the footer of every page
    assert "Approved by: Petrov S." in text[0] and "checked" in text[0]
    before = (folder / "certificate.pdf").read_bytes()
    assert _review(folder, registry_url, "--approve", "--by", "Someone Else") == 0
    assert capsys.readouterr().out.strip() == number
    assert (folder / "certificate.pdf").read_bytes() == before
    rows = _list(registry_url, capsys)
    assert [(r["status"], r["certificate"]) for r in rows] == [("approved", number)]


@pytest.mark.parametrize("victim", ["calibration.json", "session.json"])
def test_a_hand_edited_file_is_refused_naming_it_and_nothing_is_approved(
    registry_url: str, folder: Path, victim: str, capsys
) -> None:
    assert main(["registry", "sync", str(folder), "--registry", registry_url]) == 0
    path = folder / victim
    doc = json.loads(path.read_text())
    if victim == "calibration.json":
        doc["accelerometer"]["bias"][0] += 1.0
    else:
        doc["operator"] = "Someone else"
    path.write_text(json.dumps(doc))
    draft = (folder / "certificate.pdf").read_bytes()
    capsys.readouterr()
    assert _review(folder, registry_url, "--approve", "--by", "Petrov") == 2
    err = capsys.readouterr().err
    assert str(path) in err and "changed since it was registered" in err and "nothing was approved" in err
    assert (folder / "certificate.pdf").read_bytes() == draft
    rows = _list(registry_url, capsys)
    assert [(r["status"], r["certificate"]) for r in rows] == [("pending", None)]
    capsys.readouterr()
    assert main(["registry", "show", "0007", "--json", "--registry", registry_url]) == 0
    files = json.loads(capsys.readouterr().out)["calibrations"][0]["files"]
    assert files == {"state": "changed", "file": str(path)}  # flagged for the browser too


def test_reject_records_the_comment_and_uses_no_number(
    registry_url: str, solved_folders, tmp_path: Path, capsys
) -> None:
    from aged import copy_folder

    a, b = copy_folder(solved_folders[0], tmp_path / "a"), copy_folder(solved_folders[1], tmp_path / "b")
    assert main(["registry", "sync", str(a), str(b), "--registry", registry_url]) == 0
    assert _review(a, registry_url, "--reject", "--by", "Petrov") == 2  # a rejection says why
    assert _review(a, registry_url, "--reject", "--by", "Petrov", "--comment", "limb slipped at M-7") == 0
    capsys.readouterr()
    assert _review(b, registry_url, "--approve", "--by", "Petrov") == 0
    assert capsys.readouterr().out.strip() == "IC-000001"
    assert _review(a, registry_url, "--approve", "--by", "Petrov") == 2
    assert "rejected" in capsys.readouterr().err
    with Registry(registry_url) as r:
        rec = r.calibration(r.list_rows(status="rejected")[0]["calibration_sha256"])
        assert [(d.decision, d.comment) for d in r.decisions(rec.sha256)] == [("reject", "limb slipped at M-7")]


def test_reissue_gives_a_new_number_naming_the_old_one_which_is_kept(registry_url: str, folder: Path, capsys) -> None:
    assert main(["registry", "sync", str(folder), "--registry", registry_url]) == 0
    assert _review(folder, registry_url, "--reissue", "--by", "Petrov", "--reason", "x") == 2  # not approved yet
    assert _review(folder, registry_url, "--approve", "--by", "Petrov") == 0
    first = (folder / "certificate.pdf").read_bytes()
    capsys.readouterr()
    assert _review(folder, registry_url, "--reissue", "--by", "Sidorov", "--reason", "operator name misspelt") == 0
    assert capsys.readouterr().out.strip() == "IC-000002"
    assert (folder / "certificate-IC-000001-superseded.pdf").read_bytes() == first
    text = " ".join(pages(folder / "certificate.pdf"))
    assert "replaces certificate IC-000001" in text and "operator name misspelt" in text
    rows = _list(registry_url, capsys)
    assert [(r["status"], r["certificate"], r.get("supersedes")) for r in rows] == [
        ("superseded", "IC-000001", None),
        ("approved", "IC-000002", "IC-000001"),
    ]


def test_review_needs_exactly_one_decision_and_a_name(registry_url: str, folder: Path) -> None:
    # usage errors are exit 2 (main returns the status in-process too)
    assert main(["review", str(folder), "--approve", "--reject", "--by", "X", "--registry", registry_url]) == 2
    assert main(["review", str(folder), "--approve", "--registry", registry_url]) == 2


def test_a_folder_the_registry_does_not_know_is_named_with_how_to_register_it(
    registry_url: str, folder: Path, capsys
) -> None:
    assert _review(folder, registry_url, "--approve", "--by", "Petrov") == 2
    err = capsys.readouterr().err
    assert "not in the registry" in err and f"inclical registry sync {folder}" in err


def test_registry_list_and_show_print_words_where_there_is_no_certificate_yet(
    registry_url: str, folder: Path, capsys
) -> None:
    """A pending calibration has no certificate number: the text tables say "none", no dash."""
    assert main(["registry", "sync", str(folder), "--registry", registry_url]) == 0
    capsys.readouterr()
    assert main(["registry", "list", "--registry", registry_url]) == 0
    listed = capsys.readouterr().out.splitlines()
    assert listed[0].split()[:4] == ["serial", "model", "status", "certificate"]
    assert listed[1].split()[:4] == ["0007", "SIM-33", "pending", "none"]
    assert main(["registry", "show", "0007", "--registry", registry_url]) == 0
    shown = capsys.readouterr().out
    doc = json.loads((folder / "calibration.json").read_text())
    ez = max(abs(v["error"]["zenith_deg"]) for v in doc["verification"])
    assert f" pending    none        ver. max |err| zenith {ez:.3f}°, azimuth " in shown
    assert "—" not in "".join(listed) + shown


def test_the_review_lines_are_in_the_chosen_language(registry_url: str, solved_folders, tmp_path: Path, capsys) -> None:
    from aged import copy_folder

    a, b = copy_folder(solved_folders[0], tmp_path / "a"), copy_folder(solved_folders[1], tmp_path / "b")
    assert main(["registry", "sync", str(a), str(b), "--registry", registry_url]) == 0
    capsys.readouterr()
    assert _review(a, registry_url, "--reject", "--by", "Petrov", "--comment", "лимб сбит", "--lang", "ru") == 0
    assert capsys.readouterr().out.strip().endswith("… отклонена (Petrov)")
    assert _review(b, registry_url, "--approve", "--by", "Petrov", "--lang", "ru") == 0
    assert _review(b, registry_url, "--approve", "--by", "Petrov", "--lang", "ru") == 0
    out = capsys.readouterr()
    assert out.out.split() == ["IC-000001", "IC-000001"]
    assert out.err.startswith("inclical review: IC-000001 (уже утверждён: Petrov, ") and "ничего не изменено" in out.err
    assert _review(b, registry_url, "--reissue", "--by", "Petrov", "--reason", "опечатка", "--lang", "ru") == 0
    assert capsys.readouterr().err.strip() == "inclical review: IC-000002 (заменяет IC-000001: опечатка)"


def test_the_approved_certificate_embeds_the_session_too(registry_url: str, folder: Path) -> None:
    """The registry keeps the solved session as session.json; the certificate rendered at
    approval embeds it under the session's own name, byte for byte, like the draft did."""
    from pypdf import PdfReader

    assert main(["registry", "sync", str(folder), "--registry", registry_url]) == 0
    assert main(["review", str(folder), "--approve", "--by", "Petrov", "--registry", registry_url]) == 0
    doc = json.loads((folder / "calibration.json").read_text())
    files = {name: data[0] for name, data in PdfReader(str(folder / "certificate.pdf")).attachments.items()}
    assert files.get(doc["session"]["file"]) == (folder / "session.json").read_bytes(), sorted(files)
    assert files["calibration.json"] == (folder / "calibration.json").read_bytes()
