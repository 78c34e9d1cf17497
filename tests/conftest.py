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
# Never the user's real log folder, also not for the programs the tests start (they inherit it).
_LOG_DIR = tempfile.mkdtemp(prefix="inclical-test-logs-")
os.environ["INCLICAL_LOG_DIR"] = _LOG_DIR


def pytest_sessionfinish(session, exitstatus):
    shutil.rmtree(_LOG_DIR, ignore_errors=True)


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
        extra = [t.name for t in threading.enumerate() if t not in before and t.is_alive()
                 and not isinstance(t, threading._DummyThread)] + _qt_busy()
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
        if ("tests" in parts and "gui" in parts[parts.index("tests"):]) or \
                {"qtbot", "qapp"} & set(getattr(item, "fixturenames", ())):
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
