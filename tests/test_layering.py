"""The layering of the brief, checked on the source: the arrows point one way only.

- app/core imports neither Qt, pyqtgraph, pyserial nor app.probe / workflow / gui / report;
- app/probe imports no Qt and nothing above it;
- app/workflow and app/report may use QtCore/QtGui but never QtWidgets;
- only app/gui imports QtWidgets (and pyqtgraph, which is a widget library).
"""

import ast
from pathlib import Path

import pytest

APP = Path(__file__).resolve().parents[1] / "app"


def imports(path: Path) -> set[str]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    out: set[str] = set()
    pkg = ".".join(path.relative_to(APP.parent).with_suffix("").parts[:-1])
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = pkg.split(".")
                base = base[: len(base) - node.level + 1]
                mod = ".".join(base + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            out.add(mod)
            out |= {f"{mod}.{a.name}" for a in node.names}
    return out


def files(sub: str) -> list[Path]:
    return sorted((APP / sub).rglob("*.py"))


FORBIDDEN = {
    "core": ("PySide6", "pyqtgraph", "serial", "app.probe", "app.workflow", "app.gui", "app.report"),
    "probe": ("PySide6", "pyqtgraph", "app.workflow", "app.gui", "app.report"),
    "workflow": ("PySide6.QtWidgets", "pyqtgraph", "app.gui"),
    "registry": ("PySide6", "pyqtgraph", "serial", "app.probe", "app.workflow", "app.gui", "app.report"),
    "report": ("PySide6.QtWidgets", "pyqtgraph", "app.gui", "app.workflow", "app.probe"),
}


@pytest.mark.parametrize("layer", sorted(FORBIDDEN))
def test_layer_does_not_import_upward(layer):
    bad = []
    for f in files(layer):
        for mod in imports(f):
            if any(mod == x or mod.startswith(x + ".") for x in FORBIDDEN[layer]):
                bad.append(f"{f.relative_to(APP.parent)} imports {mod}")
    assert not bad, "\n".join(bad)


def test_only_the_gui_imports_widgets():
    bad = []
    for f in APP.rglob("*.py"):
        if "gui" in f.relative_to(APP).parts:
            continue
        for mod in imports(f):
            if mod.startswith("PySide6.QtWidgets") or mod.startswith("pyqtgraph"):
                bad.append(f"{f.relative_to(APP.parent)} imports {mod}")
    assert not bad, "\n".join(bad)


def test_the_checker_sees_imports():
    # a check that could never fail is no check: make sure relative and absolute imports are seen
    got = imports(APP / "core" / "solver" / "hybrid.py")
    assert "app.core.calibration" in got and "numpy" in got


def test_the_workflow_does_not_import_the_command_line():
    bad = [
        f"{f.relative_to(APP.parent)} imports {m}"
        for f in files("workflow")
        for m in imports(f)
        if m.split(".")[:2] in (["app", "commands"], ["app", "cli"])
    ]
    assert not bad, "\n".join(bad)


def test_no_private_name_is_imported_from_another_package():
    bad = []
    for f in APP.rglob("*.py"):
        pkg = ".".join(f.relative_to(APP.parent).parts[:2])
        tree = ast.parse(f.read_text(encoding="utf-8"))
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom):
                names = [a.name for a in node.names if a.name.startswith("_") and not a.name.startswith("__")]
                same = node.level == 1 or (node.module or "").startswith(pkg)
                if names and not same:
                    bad.append(f"{f.relative_to(APP.parent)} imports {', '.join(names)} from {node.module}")
    assert not bad, "\n".join(bad)
