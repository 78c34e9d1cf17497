"""Shared test set-up: headless Qt, and every test in folders of its own.

Each test gets its own settings folder, data folder and registry (`user_dirs`), so nothing one
test writes reaches the next, whatever order or process the tests run in (`pytest tests/gui
tests/registry`, a shuffled file list). After each test the guards below fail it when it left
a thread, a Qt timer or window, a changed environment or working folder, or wrote into the
user's own inclical folders.
"""

from __future__ import annotations

import os
import shutil
import signal
import sys
import tempfile
import threading
import time
from pathlib import Path

import pytest

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
# tests/report/calibration_fixture.py (the demo session's real calibration) serves every folder
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "report"))
#: the environment as the developer's shell had it, for tools the tests run that need the
#: developer's own configuration (pip's index and cache in tests/test_wheel_install.py)
DEVELOPER_ENV = dict(os.environ)
# Never the user's real log folder, also not for the programs the tests start (they inherit it).
_LOG_DIR = tempfile.mkdtemp(prefix="inclical-test-logs-")
os.environ["INCLICAL_LOG_DIR"] = _LOG_DIR
# Nor the user's settings (workstation.ini, lab settings), data folder (sessions, calibrations)
# or registry: each test has its own (user_dirs below); these serve what runs between tests
# (collection, module and session fixtures).
_USER_DIRS = tempfile.mkdtemp(prefix="inclical-test-user-")
os.environ["INCLICAL_CONFIG_DIR"] = os.path.join(_USER_DIRS, "config")
os.environ["INCLICAL_DATA_DIR"] = os.path.join(_USER_DIRS, "data")
os.environ["INCLICAL_REGISTRY"] = f"sqlite:///{_USER_DIRS}/registry.sqlite"
# The platform's own folders (platformdirs: XDG on Linux) point into the session's folder too:
# code that ignored the INCLICAL_* variables would write there, and `platform_folders_untouched`
# fails the test that did, without the developer's real folders ever being at stake.
_PLATFORM_HOME = os.path.join(_USER_DIRS, "platform")
for _var, _sub in (("XDG_CONFIG_HOME", "config"), ("XDG_DATA_HOME", "data"), ("XDG_STATE_HOME", "state")):
    os.environ[_var] = os.path.join(_PLATFORM_HOME, _sub)
# The command line speaks the language of --lang, INCLICAL_LANG, the settings or the locale
# (app/cli_lang.py): English unless a test asks for another, whatever the developer's locale.
os.environ.pop("INCLICAL_LANG", None)
for _var in ("LC_ALL", "LC_MESSAGES", "LANGUAGE"):
    os.environ.pop(_var, None)
os.environ["LANG"] = "C.UTF-8"
# app/__init__.py sets the BLAS thread variables when first imported: done here, before any
# test's environment is noted, so a test that first imports the package does not "leak" them
import app as _inclical  # noqa: E402, F401


def pytest_sessionfinish(session, exitstatus):
    shutil.rmtree(_LOG_DIR, ignore_errors=True)
    shutil.rmtree(_USER_DIRS, ignore_errors=True)


def _platform_footprint() -> set[tuple[str, int, int]]:
    """Every file under the platform folders the tests point XDG at: (path, mtime, size)."""
    out = set()
    for root, _dirs, files in os.walk(_PLATFORM_HOME):
        for name in files:
            path = os.path.join(root, name)
            try:
                st = os.stat(path)
            except FileNotFoundError:
                continue
            out.add((path, st.st_mtime_ns, st.st_size))
    return out


@pytest.fixture(autouse=True)
def no_log_handler_left():
    """Fail a test that leaves a handler on the package logger (a window's log dock that was
    never closed keeps feeding a dead widget, and every later record goes to it), or the log
    file outside the session's log folder; both are put right for the tests after it."""
    import logging

    package = logging.getLogger("app")
    before = list(package.handlers)
    yield
    logs = sys.modules.get("app.logs")
    current_file = getattr(logs, "_file_handler", None)
    extra = [h for h in package.handlers if h not in before and h is not current_file]
    for h in extra:
        package.removeHandler(h)
    problems = [f"handlers left on the 'app' logger: {extra}"] if extra else []
    file = logs.log_file() if logs is not None else None
    if file is not None and file.parent != Path(_LOG_DIR):
        problems.append(f"the log file left at {file} (the session's folder is {_LOG_DIR})")
        logs.setup_logging()  # the environment is the session's again (user_dirs put it back)
    assert not problems, "; ".join(problems)


_PYTEST_OWN = "PYTEST_CURRENT_TEST"  # pytest sets it for each phase of a test
_SIGNALS = (signal.SIGINT, signal.SIGTERM)  # what the program's commands and windows handle


@pytest.fixture(autouse=True)
def user_dirs(tmp_path_factory) -> dict[str, Path]:
    """Each test its own settings folder, data folder and registry (made by whoever writes
    there first), so what one test's window remembers or its solve registers never reaches the
    next one, nor the user's own.

    After the test its environment, working folder and SIGINT/SIGTERM handlers are put back. A
    test that changed them by hand (monkeypatch undoes its own before this runs), or that wrote into the platform's
    user folders (code that ignored INCLICAL_CONFIG_DIR / INCLICAL_DATA_DIR / INCLICAL_REGISTRY),
    fails: it would have leaked into the tests after it, or into the user's home.
    """
    base = tmp_path_factory.mktemp("user")
    dirs = {"config": base / "config", "data": base / "data", "registry": base / "registry.sqlite"}
    outside = dict(os.environ)
    os.environ["INCLICAL_CONFIG_DIR"] = str(dirs["config"])
    os.environ["INCLICAL_DATA_DIR"] = str(dirs["data"])
    os.environ["INCLICAL_REGISTRY"] = f"sqlite:///{dirs['registry']}"
    inside = dict(os.environ)
    cwd = os.getcwd()
    footprint = _platform_footprint()
    handlers = {sig: signal.getsignal(sig) for sig in _SIGNALS}
    yield dirs
    changed = sorted(
        k for k in inside.keys() | os.environ.keys() if inside.get(k) != os.environ.get(k) and k != _PYTEST_OWN
    )
    moved = os.getcwd()
    phase = os.environ.get(_PYTEST_OWN)
    os.environ.clear()
    os.environ.update(outside)
    if phase is not None:
        os.environ[_PYTEST_OWN] = phase
    if moved != cwd:
        os.chdir(cwd)
    written = sorted(path for path, *_ in _platform_footprint() - footprint)
    signals = [sig.name for sig, h in handlers.items() if signal.getsignal(sig) is not h]
    for sig, h in handlers.items():
        signal.signal(sig, h)
    problems = [f"environment variables changed and not put back: {changed}"] if changed else []
    problems += [f"working folder left at {moved} (was {cwd})"] if moved != cwd else []
    problems += [f"wrote into the user's own folders (platformdirs): {written}"] if written else []
    problems += [f"signal handlers changed and not put back: {signals}"] if signals else []
    assert not problems, "; ".join(problems)


def _qt_busy() -> list[str]:
    """QThreads the workflow started and the global pool's threads (invisible to threading).

    Looked up only where the test already loaded Qt, so core tests stay Qt-free."""
    busy: list[str] = []
    worker = sys.modules.get("app.workflow.worker")
    if worker is not None:
        busy += [f"worker {w}" for w in worker.live_workers()]
    qtcore = sys.modules.get("PySide6.QtCore")
    if qtcore is not None and qtcore.QThreadPool.globalInstance().activeThreadCount():
        busy.append("QThreadPool")
    return busy


def _qt_left_over() -> list[str]:
    """What a test left running in the Qt application: a visible window or dialog (pytest-qt
    closes those given to qtbot.addWidget), or an active timer on the application or a window.
    Either would go on acting in the tests after it (a stray dialog answered in their place, a
    timer firing into their controller), so each is also closed or stopped here: the test that
    left it fails, not every test after it."""
    qtcore = sys.modules.get("PySide6.QtCore")
    app = qtcore.QCoreApplication.instance() if qtcore is not None else None
    if app is None:
        return []
    qtcore.QCoreApplication.sendPostedEvents(None, qtcore.QEvent.Type.DeferredDelete)  # the closed ones go
    owners = [app]
    qtwidgets = sys.modules.get("PySide6.QtWidgets")
    left = []
    if qtwidgets is not None and isinstance(app, qtwidgets.QApplication):
        windows = app.topLevelWidgets()
        for w in windows:
            if w.isVisible():
                left.append(f"window {type(w).__name__} {w.windowTitle()!r}")
                w.close()
                w.deleteLater()
        owners += windows
    for owner in owners:
        for t in owner.findChildren(qtcore.QTimer):
            if t.isActive():
                left.append(f"timer {t.objectName()!r} of {type(t.parent()).__name__}")
                t.stop()
    qtcore.QCoreApplication.sendPostedEvents(None, qtcore.QEvent.Type.DeferredDelete)
    return left


def _qt_language() -> tuple[str, str, int] | None:
    """The Qt application's language for the tests after this one: a sentence of ours as Qt
    translates it, and the default locale (its name and number options: grouping or not)."""
    qtcore = sys.modules.get("PySide6.QtCore")
    if qtcore is None:
        return None
    locale = qtcore.QLocale()
    sentence = qtcore.QCoreApplication.translate("Workflow", "Probe link opened.")
    return sentence, locale.name(), locale.numberOptions().value


def _qt_language_reset(locale) -> None:
    """Take every catalogue out of the application (ours are its children) and put the locale back."""
    qtcore = sys.modules["PySide6.QtCore"]
    app = qtcore.QCoreApplication.instance()
    for t in app.findChildren(qtcore.QTranslator) if app is not None else ():
        app.removeTranslator(t)
    qtcore.QLocale.setDefault(locale)


@pytest.fixture(autouse=True)
def no_thread_left_running():
    """Fail a test that leaves a thread of its own running (the owner must stop and join it),
    a Qt window, dialog or timer active, or its language installed in the Qt application."""
    before = set(threading.enumerate())
    language = _qt_language()
    locale = sys.modules["PySide6.QtCore"].QLocale() if language is not None else None
    yield
    deadline = time.monotonic() + 3.0
    while True:
        extra = [
            t.name
            for t in threading.enumerate()
            if t not in before and t.is_alive() and not isinstance(t, threading._DummyThread)
        ] + _qt_busy()
        if not extra or time.monotonic() > deadline:
            break
        time.sleep(0.02)
    assert not extra, f"threads left running: {extra}"
    left = _qt_left_over()
    assert not left, f"left running in the Qt application: {left}"
    after = _qt_language()
    if language is not None and after != language:
        _qt_language_reset(locale)
        pytest.fail(f"Qt language left changed: {after} (was {language}); remove the translators, restore the locale")


@pytest.fixture(scope="session")
def developer_env() -> dict[str, str]:
    """The environment as the developer's shell had it before this conftest pointed the
    folders elsewhere: for the tools a test runs that need the developer's own set-up (pip's
    configuration and cache), never for the program under test."""
    return dict(DEVELOPER_ENV)


@pytest.fixture(scope="session")
def pyside_tool():
    """The command line of one of PySide6's tools (lrelease, lupdate) from this interpreter, not PATH."""

    def command(name: str) -> list[str]:
        return [sys.executable, "-c", f"import sys; from PySide6.scripts.pyside_tool import {name}; sys.exit({name}())"]

    return command


@pytest.fixture(scope="session")
def inclical_command():
    """`inclical` as this interpreter runs it (python -m app), whatever PATH holds."""
    return [sys.executable, "-m", "app"]


def pytest_collection_modifyitems(config, items):
    """`gui` on every test that needs a Qt application: those under tests/gui and any using qtbot/qapp."""
    for item in items:
        parts = item.path.parts
        if ("tests" in parts and "gui" in parts[parts.index("tests") :]) or {"qtbot", "qapp"} & set(
            getattr(item, "fixturenames", ())
        ):
            item.add_marker(pytest.mark.gui)


class SmallDisk:
    """A tiny tmpfs mounted for one test, to fill up (full-disk fault tests)."""

    def __init__(self, path) -> None:
        self.path = path
        self.filler = path / ".filler"

    def free(self) -> int:
        st = os.statvfs(self.path)
        return st.f_bavail * st.f_frsize

    def fill(self, leave: int = 0) -> None:
        """Take all free space but about `leave` bytes (in 4 KiB blocks)."""
        with open(self.filler, "ab") as f:
            while self.free() > leave + 4096:
                try:
                    f.write(b"\0" * min(1 << 20, self.free() - leave - 4096))
                    f.flush()
                except OSError:
                    break

    def unfill(self) -> None:
        self.filler.unlink(missing_ok=True)


@pytest.fixture
def small_disk(tmp_path):
    """A 4 MiB tmpfs at tmp_path/disk (needs root: CI runs as root; elsewhere the test is skipped)."""
    import subprocess

    if not hasattr(os, "geteuid") or os.geteuid() != 0:
        pytest.skip("a full-disk test mounts a tmpfs, which needs root (CI runs as root)")
    d = tmp_path / "disk"
    d.mkdir()
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=4m", "tmpfs", str(d)], capture_output=True, text=True)
    if r.returncode:
        pytest.skip(f"cannot mount a tmpfs here: {r.stderr.strip()}")
    try:
        yield SmallDisk(d)
    finally:
        subprocess.run(["umount", "-l", str(d)], capture_output=True)
