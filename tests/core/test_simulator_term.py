"""One word for the simulated probe wherever a user reads it: «имитатор» in Russian (never
the loan word «симулятор»), "simulator" in English (never "simulated probe" beside it). The
GUI's catalogues, the certificate's strings, the core's messages, the command line's help,
the manuals and the installer's menu entries are scanned, so a stray word anywhere fails here
(the project's Russian vocabulary otherwise: tests/core/test_russian_terms.py)."""

from __future__ import annotations

import re
from pathlib import Path
from xml.etree import ElementTree

from test_russian_terms import russian_texts

from app.cli_text import HELP
from app.core import messages
from app.report.strings import EN

ROOT = Path(__file__).resolve().parents[2]
#: the other word for the simulated probe in each language (the one kept: «имитатор», "simulator")
OTHER_RU = re.compile(r"симул", re.IGNORECASE)
OTHER_EN = re.compile(r"\bsimulated\s+probes?\b", re.IGNORECASE)
KEPT_RU = re.compile(r"имитатор", re.IGNORECASE)
KEPT_EN = re.compile(r"\bsimulator\b", re.IGNORECASE)


def _installer() -> dict[str, str]:
    """The Windows installer's menu entries and the Linux desktop entry, per language."""
    iss = (ROOT / "installer" / "inclical.iss").read_text(encoding="utf-8")
    desktop = (ROOT / "installer" / "inclical.desktop").read_text(encoding="utf-8")
    out: dict[str, dict[str, str]] = {"en": {}, "ru": {}}
    for lang in ("en", "ru"):
        for m in re.finditer(rf"^{lang}\.(\w+)=(.*)$", iss, re.M):
            out[lang][f"inclical.iss:{m.group(1)}"] = m.group(2)
    for m in re.finditer(r"^(\w+)(\[ru\])?=(.*)$", desktop, re.M):
        out["ru" if m.group(2) else "en"][f"inclical.desktop:{m.group(1)}"] = m.group(3)
    return out


def english_texts() -> dict[str, str]:
    """Every English text a user reads, by where it comes from."""
    out = {f"strings.py:{k}": v for k, v in EN.items()}
    out |= {f"messages.py:{k}": t["en"] for k, t in messages.TEMPLATES.items()}
    out |= {f"cli_text.py:{k}": en for k, (en, _ru) in HELP.items()}
    ts = ElementTree.parse(ROOT / "resources" / "translations" / "inclical_en.ts")
    for m in ts.iter("message"):
        src = m.findtext("source") or ""
        out[f"inclical_en.ts:{src}"] = src + "\n" + (m.findtext("translation") or "")
    out["manual_en.md"] = (ROOT / "resources" / "manual" / "manual_en.md").read_text(encoding="utf-8")
    return out | _installer()["en"]


def test_russian_says_imitator_and_never_the_loan_word():
    texts = russian_texts() | _installer()["ru"]
    found = {where: OTHER_RU.findall(t) for where, t in texts.items() if OTHER_RU.search(t)}
    assert found == {}, found
    # the word is there where the simulated probe is named: the GUI, the help, the manual
    kept = {where.split(":")[0] for where, t in texts.items() if KEPT_RU.search(t)}
    assert {"inclical_ru.ts", "cli_text.py", "manual_ru.md", "inclical.iss"} <= kept, kept


def test_english_says_simulator_and_never_simulated_probe():
    texts = english_texts()
    assert len(texts) > 900  # every catalogue was read
    found = {where: OTHER_EN.findall(t) for where, t in texts.items() if OTHER_EN.search(t)}
    assert found == {}, found
    kept = {where.split(":")[0] for where, t in texts.items() if KEPT_EN.search(t)}
    assert {"inclical_en.ts", "cli_text.py", "manual_en.md", "inclical.iss"} <= kept, kept


def test_the_scan_sees_the_other_word():
    assert OTHER_RU.search("Повернуть стенд (Симулятор)") and not OTHER_RU.search("Повернуть стенд (имитатор)")
    assert OTHER_EN.search("use the built-in Simulated  probe") and not OTHER_EN.search("the probe simulator")
    assert _installer()["ru"] and _installer()["en"]  # the installer's entries were found


def test_the_installer_entries_keep_the_project_vocabulary():
    """The menu entries (desktop file, Windows installer) are read first of all and are in no
    other catalogue: «калибровка» and «прибор» there too (they said «градуировка», «датчик»)."""
    from test_russian_terms import PATTERN

    ru = _installer()["ru"]
    found = {where: PATTERN.findall(t) for where, t in ru.items() if PATTERN.search(t)}
    assert found == {}, found
    assert not any("датчик" in t for t in ru.values()), ru  # the probe is «прибор», a sensor «датчик»
