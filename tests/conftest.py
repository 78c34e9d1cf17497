"""Shared test set-up: headless Qt, a log folder of the session's own, and no thread may outlive the test that started it."""

from __future__ import annotations

import os
import shutil
import sys
import tempfile
import threading
import time

import pytest

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
# tests/report/calibration_fixture.py (the demo session's real calibration) serves every folder
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "report"))
# Never the user's real log folder, also not for the programs the tests start (they inherit it).
_LOG_DIR = tempfile.mkdtemp(prefix="inclical-test-logs-")
os.environ["INCLICAL_LOG_DIR"] = _LOG_DIR
# Nor the user's settings (workstation.ini, lab settings) or data folder (sessions, calibrations).
_USER_DIRS = tempfile.mkdtemp(prefix="inclical-test-user-")
os.environ["INCLICAL_CONFIG_DIR"] = os.path.join(_USER_DIRS, "config")
os.environ["INCLICAL_DATA_DIR"] = os.path.join(_USER_DIRS, "data")
# The command line speaks the language of --lang, INCLICAL_LANG, the settings or the locale
# (app/cli_lang.py): English unless a test asks for another, whatever the developer's locale.
os.environ.pop("INCLICAL_LANG", None)
for _var in ("LC_ALL", "LC_MESSAGES", "LANGUAGE"):
    os.environ.pop(_var, None)
os.environ["LANG"] = "C.UTF-8"


def pytest_sessionfinish(session, exitstatus):
    shutil.rmtree(_LOG_DIR, ignore_errors=True)
    shutil.rmtree(_USER_DIRS, ignore_errors=True)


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


@pytest.fixture(autouse=True)
def no_thread_left_running():
    """Fail a test that leaves a thread of its own running (the owner must stop and join it)."""
    before = set(threading.enumerate())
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


@pytest.fixture(autouse=True, scope="session")
def _registry_of_the_test_run(tmp_path_factory):
    """Every solve in the suite registers into a throwaway SQLite registry, never the user's
    (nor a lab's named by INCLICAL_REGISTRY in the developer's shell)."""
    old = os.environ.get("INCLICAL_REGISTRY")
    os.environ["INCLICAL_REGISTRY"] = f"sqlite:///{tmp_path_factory.mktemp('registry') / 'suite.sqlite'}"
    yield
    if old is None:
        os.environ.pop("INCLICAL_REGISTRY", None)
    else:
        os.environ["INCLICAL_REGISTRY"] = old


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
