"""Both languages label everything, and the report layer stays free of widgets."""

from __future__ import annotations

import ast
import re
import subprocess
import sys
from pathlib import Path

from app.report.strings import EN, RU, STRINGS

REPORT = Path(__file__).resolve().parents[2] / "app" / "report"
CYRILLIC = re.compile("[а-яА-ЯёЁ]")


def test_both_languages_have_the_same_keys_and_no_empty_label() -> None:
    assert set(STRINGS) == {"en", "ru"}
    assert set(EN) == set(RU)
    assert all(v.strip() for table in STRINGS.values() for v in table.values())


def test_russian_labels_are_russian() -> None:
    # symbols, units and tokens shared by both languages may stay as they are
    shared = {k for k in EN if EN[k] == RU[k]}
    assert shared <= {"unit_g", "deg", "u_k2", "per_c", "r_field", "b_u"}  # symbols: g, °, U (k = 2), °C⁻¹, |B|, u
    words = [k for k in RU if k not in shared and re.search("[A-Za-z]{3}", EN[k])]
    assert all(CYRILLIC.search(RU[k]) for k in words), [k for k in words if not CYRILLIC.search(RU[k])]
    assert RU["title"] == "Сертификат калибровки"
    assert RU["delta_alpha"] == "Сдвиг нуля азимута установки Δα"
    assert "визирный угол" in RU["toolface"]


def test_page_label_formats_in_both_languages() -> None:
    assert EN["page"].format(n=2, total=3) == "Page 2 of 3"
    assert RU["page"].format(n=2, total=3) == "Лист 2 из 3"


def test_report_sources_import_no_widgets() -> None:
    for src in REPORT.glob("*.py"):
        tree = ast.parse(src.read_text(encoding="utf-8"))
        names = [a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names]
        names += [n.module or "" for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)]
        names += [f"{n.module}.{a.name}" for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) for a in n.names]
        bad = [m for m in names if "QtWidgets" in m or m.startswith("pyqtgraph")]
        assert not bad, f"{src.name} imports {bad}"


def test_writing_a_certificate_loads_no_widgets(tmp_path: Path) -> None:
    code = (
        "import sys, os\n"
        f"sys.path.insert(0, {str(Path(__file__).parent)!r})\n"
        "os.environ.pop('DISPLAY', None); os.environ.pop('WAYLAND_DISPLAY', None)\n"
        "os.environ.pop('QT_QPA_PLATFORM', None)\n"
        "from calibration_fixture import solved\n"
        "from app.report.certificate import write_certificate\n"
        f"write_certificate(solved(), {str(tmp_path / 'c.pdf')!r})\n"
        "assert os.environ['QT_QPA_PLATFORM'] == 'offscreen'\n"
        "print(sorted(m for m in sys.modules if 'QtWidgets' in m or m.startswith('pyqtgraph')))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "[]"
    assert (tmp_path / "c.pdf").read_bytes()[:4] == b"%PDF"


def test_a_value_that_rounds_to_zero_prints_without_a_minus() -> None:
    """An as-left error of -0.0001° is 0.000° on the certificate, not "-0.000°"."""
    from app.report.values import fnum

    assert fnum(-0.0001, "+.3f", "°") == "+0.000°" and fnum(-0.0004, ".3f") == "0.000"
    assert fnum(-0.0012, "+.3f") == "-0.001" and fnum(-1e-9, ".2e") == "-1.00e-09"  # not zero: kept
