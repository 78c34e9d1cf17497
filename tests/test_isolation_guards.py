"""The guards of tests/conftest.py fail the test that leaks, and only that one.

A small test file runs under a copy of the suite's conftest in a pytest subprocess: each test
there leaks one thing (a file in the user's platform data folder, a thread, an environment
variable, a SIGTERM handler, a log handler, an open dialog, the Russian catalogues). Each of those must error at
its teardown with the guard's message, and the clean test after each must pass: the guard also
put the state right, so one leak does not fail every later test.

And the test tree itself lets its folders share one process: pytest puts each test folder on
sys.path, so a helper module a test imports by name must have a name no other folder uses, and
no test may import `conftest` by name (it gets whichever folder's conftest pytest loaded last).
"""

from __future__ import annotations

import ast
import subprocess
import sys
import xml.etree.ElementTree as ET
from collections import Counter
from pathlib import Path

import pytest

TESTS = Path(__file__).resolve().parent

LEAKY = """
import logging, os, threading, time
import platformdirs

SEEN = []


def test_writes_the_platform_data_folder():
    d = platformdirs.user_data_dir("inclical", appauthor=False)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "registry.sqlite"), "w") as f:
        f.write("x")


def test_clean_after_the_data_folder(user_dirs):
    SEEN.append(user_dirs["data"])
    assert os.environ["INCLICAL_DATA_DIR"] == str(user_dirs["data"])


def test_leaves_a_thread():
    threading.Thread(target=time.sleep, args=(6,), name="left-behind", daemon=True).start()


def test_sets_an_environment_variable_by_hand():
    os.environ["INCLICAL_LANG"] = "ru"


def test_leaves_a_sigterm_handler():
    import signal

    signal.signal(signal.SIGTERM, lambda *_: None)


def test_clean_after_the_environment(user_dirs, monkeypatch):
    import signal

    assert signal.getsignal(signal.SIGTERM) is signal.SIG_DFL
    assert "INCLICAL_LANG" not in os.environ
    assert user_dirs["data"] != SEEN[0]  # every test its own folders
    monkeypatch.setenv("INCLICAL_LANG", "ru")  # undone by monkeypatch: no leak


def test_leaves_a_handler_on_the_package_logger():
    logging.getLogger("app").addHandler(logging.NullHandler())


def test_clean_after_the_handler():
    assert not [h for h in logging.getLogger("app").handlers if isinstance(h, logging.NullHandler)]


def test_leaves_a_dialog_open(qapp):
    from PySide6.QtWidgets import QMessageBox

    box = QMessageBox(QMessageBox.Icon.Information, "stray", "a dialog nobody closed")
    box.show()
    SEEN.append(box)


def test_leaves_russian_installed(qapp):
    from app.gui.i18n import install_translators

    SEEN.append(install_translators(qapp, "ru"))  # sets the number locale too


def test_clean_after_qt(qapp):
    from PySide6.QtCore import QCoreApplication
    from PySide6.QtWidgets import QApplication

    assert not [w for w in QApplication.topLevelWidgets() if w.isVisible()]
    assert QCoreApplication.translate("QPlatformTheme", "Cancel") == "Cancel"
"""

GUARD_SAYS = {
    "test_writes_the_platform_data_folder": "wrote into the user's own folders",
    "test_leaves_a_thread": "threads left running: ['left-behind']",
    "test_sets_an_environment_variable_by_hand": "environment variables changed and not put back: ['INCLICAL_LANG']",
    "test_leaves_a_sigterm_handler": "signal handlers changed and not put back: ['SIGTERM']",
    "test_leaves_a_handler_on_the_package_logger": "handlers left on the 'app' logger",
    "test_leaves_a_dialog_open": "window QMessageBox 'stray'",
    "test_leaves_russian_installed": "Qt language left changed",
}


@pytest.mark.slow
def test_each_guard_fails_the_leaking_test_and_puts_the_state_right(tmp_path: Path) -> None:
    conftest = Path(__file__).with_name("conftest.py")
    (tmp_path / "conftest.py").write_text(conftest.read_text(encoding="utf-8"), encoding="utf-8")
    (tmp_path / "test_leaky.py").write_text(LEAKY, encoding="utf-8")
    report = tmp_path / "report.xml"
    r = subprocess.run(
        [sys.executable, "-m", "pytest", "-p", "no:cacheprovider", "-q", f"--junitxml={report}", "test_leaky.py"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert report.exists(), r.stdout + r.stderr
    outcome: dict[str, list[str]] = {}
    for case in ET.parse(report).getroot().iter("testcase"):
        outcome[case.get("name")] = [f"{e.tag}: {e.get('message')}" for e in case if e.tag in ("error", "failure")]
    assert set(outcome) == {*GUARD_SAYS, *(n for n in outcome if n.startswith("test_clean_"))}, outcome
    for name, says in GUARD_SAYS.items():
        assert any(says in problem for problem in outcome[name]), (name, outcome[name], r.stdout[-3000:])
    clean = [n for n in outcome if n.startswith("test_clean_")]
    assert len(clean) == 4 and all(outcome[n] == [] for n in clean), {n: outcome[n] for n in clean}


def test_helper_modules_have_names_unique_in_the_tree_and_no_test_imports_a_conftest() -> None:
    files = [p for p in TESTS.rglob("*.py") if p.name != "conftest.py"]
    twice = [name for name, n in Counter(p.name for p in files).items() if n > 1]
    assert twice == [], f"module names used in more than one test folder: {twice}"
    by_name = []
    for p in [*files, *TESTS.rglob("conftest.py")]:
        for node in ast.walk(ast.parse(p.read_text(encoding="utf-8"))):
            names = [a.name for a in node.names] if isinstance(node, ast.Import) else []
            names += [node.module or ""] if isinstance(node, ast.ImportFrom) and not node.level else []
            by_name += [f"{p.relative_to(TESTS)} imports {n}" for n in names if n.split(".")[0] == "conftest"]
    assert by_name == []
