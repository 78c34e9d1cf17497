"""One Russian vocabulary in every catalogue: the probe is «прибор», a check at the
verification positions is «проверка» (not the metrological «поверка», which this program
does not perform), the work is «калибровка» (not «градуировка»). The GUI's translations,
the certificate's strings, the core's messages, the command line's help and the manual are
all scanned, so a stray word anywhere fails here."""

from __future__ import annotations

import re
from pathlib import Path
from xml.etree import ElementTree

from app.cli_text import HELP
from app.core import messages
from app.report.strings import RU

ROOT = Path(__file__).resolve().parents[2]
#: the words the GUI does not use, with the word it uses instead
STRAY = {"поверк": "проверка", "зонд": "прибор", "градуиров": "калибровка"}
PATTERN = re.compile("|".join(STRAY), re.IGNORECASE)


def russian_texts() -> dict[str, str]:
    """Every Russian text a user reads, by where it comes from."""
    out = {f"strings.py:{k}": v for k, v in RU.items()}
    out |= {f"messages.py:{k}": t["ru"] for k, t in messages.TEMPLATES.items()}
    out |= {f"cli_text.py:{k}": ru for k, (_en, ru) in HELP.items()}
    ts = ElementTree.parse(ROOT / "resources" / "translations" / "inclical_ru.ts")
    for m in ts.iter("message"):
        out[f"inclical_ru.ts:{m.findtext('source')}"] = m.findtext("translation") or ""
    out["manual_ru.md"] = (ROOT / "resources" / "manual" / "manual_ru.md").read_text(encoding="utf-8")
    po = ROOT / "resources" / "locale" / "ru" / "LC_MESSAGES" / "inclical-argparse.po"
    out["inclical-argparse.po"] = po.read_text(encoding="utf-8")
    return out


def test_no_catalogue_uses_the_words_the_gui_does_not():
    texts = russian_texts()
    assert len(texts) > 900  # every catalogue was read
    found = {where: PATTERN.findall(text) for where, text in texts.items() if PATTERN.search(text)}
    assert found == {}, found


def test_the_scan_sees_a_stray_word():
    assert PATTERN.search("Поверка до и после калибровки") and PATTERN.search("модели зонда SIM-33")
    assert not PATTERN.search("Проверка до и после калибровки; модель прибора SIM-33")
