"""Who approved the certificate, as the customer reads it: the signature row of an approved
certificate names the supervisor the registry recorded (`inclical review --approve --by`),
the same name and date as page 1, and its date of issue is the approval's; a draft says
plainly that it is not approved (and not issued), naming whom the lab settings make its
signatory. Read with pdftotext -layout, in English and Russian, through the command line."""

from __future__ import annotations

import json
import re

import pytest
from pdf_tools import pdf_layout_text, pdf_text

from app.cli import main
from app.core.session import write_session
from app.core.simulate import simulate_session

pytestmark = [pytest.mark.gui, pytest.mark.slow]

SIGNATORY = {"en": ("A. Petrova", "Head of the laboratory"), "ru": ("Петрова А. А.", "Начальник лаборатории")}
#: the supervisor who approves: the lab's signatory in one language, a deputy in the other
APPROVER = {"en": "a.  PETROVA", "ru": "Сидоров В. В."}
LABEL = {"en": "Approved by", "ru": "Утвердил"}
NOT_YET = {"en": "not approved yet", "ru": "ещё не утверждён"}
NOT_ISSUED = {"en": "Date of issue not issued", "ru": "Дата выдачи не выдан"}
ISSUE_LABEL = {"en": "Date of issue", "ru": "Дата выдачи"}
UNSET = {"en": "not set", "ru": "не задано"}


def _signature_row(layout: str, lang: str) -> str:
    """The approver's row of the signature block: the last line that starts with its label
    (page 1's status box says "Approved by: …" with a colon)."""
    rows = [ln for ln in layout.splitlines() if re.match(rf"\s*{LABEL[lang]}\s{{2,}}", ln)]
    assert rows, f"no signature row labelled {LABEL[lang]!r}"
    return rows[-1]


def _and_below(layout: str, row: str, n: int = 6) -> str:
    lines = layout.splitlines()
    i = lines.index(row)
    return "\n".join(lines[i : i + n])


@pytest.fixture(scope="module")
def certs(tmp_path_factory) -> dict[str, dict[str, str]]:
    """Per language: the draft's and the approved certificate's text (laid out and flat)."""
    tmp = tmp_path_factory.mktemp("approver")
    mp = pytest.MonkeyPatch()
    session, _ = simulate_session(7, verification=True)
    src = tmp / "s.session.json"
    write_session(session, src)
    out: dict[str, dict[str, str]] = {}
    try:
        for lang in ("en", "ru"):
            cfg = tmp / f"config-{lang}"
            cfg.mkdir()
            name, title = SIGNATORY[lang]
            lab = {"name": "Lab", "authorised_by": name, "authorised_title": title}
            (cfg / "lab_settings.json").write_text(json.dumps(lab), encoding="utf-8")
            mp.setenv("INCLICAL_CONFIG_DIR", str(cfg))
            url = f"sqlite:///{tmp / f'reg-{lang}.sqlite'}"
            folder = tmp / f"out-{lang}"
            assert main(["solve", str(src), "-o", str(folder), "--registry", url, "--lang", lang]) == 0
            pdf = folder / "certificate.pdf"
            draft = {"draft": pdf_layout_text(pdf), "draft_flat": pdf_text(pdf)}
            by = APPROVER[lang]
            assert main(["review", str(folder), "--approve", "--by", by, "--registry", url, "--lang", lang]) == 0
            out[lang] = {**draft, "final": pdf_layout_text(pdf), "final_flat": pdf_text(pdf)}
    finally:
        mp.undo()
    return out


@pytest.fixture(scope="module")
def approved_utc(certs) -> dict[str, str]:
    """The approval time as page 1 prints it (the registry's), per language."""
    out = {}
    for lang, t in certs.items():
        word = "approved" if lang == "en" else "утверждён"
        m = re.search(rf"{word} (\d{{4}}-\d{{2}}-\d{{2}}) \d\d:\d\d UTC", t["final_flat"])
        assert m, "page 1 states when it was approved"
        out[lang] = m.group(1)
    return out


@pytest.mark.parametrize("lang", ["en", "ru"])
def test_the_approved_signature_row_names_the_approver_not_the_unset_settings(certs, approved_utc, lang):
    final = certs[lang]["final"]
    row = _signature_row(final, lang)
    name = " ".join(APPROVER[lang].split())  # as typed, its spaces collapsed as HTML does
    assert name in row, row
    assert UNSET[lang] not in row and NOT_YET[lang] not in final
    assert approved_utc[lang] in row  # the date the supervisor approved, as on page 1
    # page 1 names the same person
    assert f"{LABEL[lang]}: {name}" in certs[lang]["final_flat"]


def test_the_lab_title_goes_with_its_own_signatory_only(certs):
    """English: the signatory approved (the name typed in other case and spacing): the lab's
    title is printed under it. Russian: a deputy approved: the signatory's title is not
    given to someone else, and the signatory is not named as the approver."""
    en = _and_below(certs["en"]["final"], _signature_row(certs["en"]["final"], "en"))
    assert SIGNATORY["en"][1] in en
    ru = _and_below(certs["ru"]["final"], _signature_row(certs["ru"]["final"], "ru"))
    assert SIGNATORY["ru"][1] not in ru and SIGNATORY["ru"][0] not in ru
    assert APPROVER["ru"] in ru


@pytest.mark.parametrize("lang", ["en", "ru"])
def test_the_approved_date_of_issue_is_the_approval_date(certs, approved_utc, lang):
    flat = certs[lang]["final_flat"]
    assert f"{ISSUE_LABEL[lang]} {approved_utc[lang]}" in flat
    assert NOT_ISSUED[lang] not in flat


@pytest.mark.parametrize("lang", ["en", "ru"])
def test_a_draft_says_it_is_not_approved_and_names_its_signatory(certs, lang):
    draft = certs[lang]["draft"]
    row = _signature_row(draft, lang)
    assert NOT_YET[lang] in row
    below = _and_below(draft, row)
    assert SIGNATORY[lang][0] in below and SIGNATORY[lang][1] in below  # "to be approved by …"
    assert "_" * 10 not in below  # nothing to sign on a draft
    assert NOT_ISSUED[lang] in certs[lang]["draft_flat"]


def test_a_rejected_calibration_names_no_one_to_approve_it(tmp_path, monkeypatch):
    """A calibration that failed its quality gates is never approved: its certificate says it
    is not approved and does not name the lab's signatory as the one to approve it."""
    from calibration_fixture import rejected

    from app.report.certificate import write_certificate

    name, title = SIGNATORY["en"]
    (tmp_path / "lab_settings.json").write_text(
        json.dumps({"authorised_by": name, "authorised_title": title}), encoding="utf-8"
    )
    monkeypatch.setenv("INCLICAL_CONFIG_DIR", str(tmp_path))
    pdf = tmp_path / "rejected.pdf"
    write_certificate(rejected(), pdf, "en")
    text = pdf_layout_text(pdf)
    row = _signature_row(text, "en")
    assert NOT_YET["en"] in row and name not in _and_below(text, row)
