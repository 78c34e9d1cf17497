"""The log: one rotating file in the user's log folder (INCLICAL_LOG_DIR in the tests), never doubled."""

from __future__ import annotations

import logging
import os
from pathlib import Path

import pytest

from app import logs
from app.cli import main


@pytest.fixture
def log_dir(tmp_path, monkeypatch):
    d = tmp_path / "logs"
    monkeypatch.setenv(logs.LOG_DIR_ENV, str(d))
    yield d
    monkeypatch.undo()  # INCLICAL_LOG_DIR is the session's again: the file goes back there
    logs.setup_logging()  # back onto the session's own folder (tests/conftest.py), off tmp_path


def test_tests_never_write_the_users_log_folder():
    from platformdirs import user_log_dir

    assert os.environ[logs.LOG_DIR_ENV] != user_log_dir("inclical", appauthor=False)
    assert logs.log_dir() == Path(os.environ[logs.LOG_DIR_ENV])


def test_default_folder_is_the_platforms_user_log_folder(monkeypatch):
    from platformdirs import user_log_dir

    monkeypatch.delenv(logs.LOG_DIR_ENV)
    assert logs.log_dir() == Path(user_log_dir("inclical", appauthor=False))


def test_a_command_logs_what_it_ran_and_what_it_refused(log_dir, tmp_path, capsys):
    out = tmp_path / "s.json"
    assert main(["simulate", "-o", str(out), "--seed", "2"]) == 0
    assert main(["solve", str(tmp_path / "missing.json"), "-o", str(tmp_path / "o")]) == 2
    text = (log_dir / logs.LOG_FILE).read_text(encoding="utf-8")
    assert f"simulate -o {out} --seed 2" in text
    refused = [line for line in text.splitlines() if "WARNING" in line and "missing.json" in line]
    assert refused and "exit status 2" in refused[0], text


def test_setting_up_twice_writes_each_record_once(log_dir):
    logs.setup_logging()
    logs.setup_logging()
    logging.getLogger("app.test").warning("once only")
    text = (log_dir / logs.LOG_FILE).read_text(encoding="utf-8")
    assert text.count("once only") == 1
    assert sum(isinstance(h, logging.FileHandler) for h in logging.getLogger("app").handlers) == 1


def test_an_unwritable_log_folder_is_said_once_and_the_program_runs_on(tmp_path, monkeypatch, capsys):
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    monkeypatch.setenv(logs.LOG_DIR_ENV, str(blocker / "logs"))
    try:
        assert logs.setup_logging() is None
        assert "no log file" in capsys.readouterr().err
        assert main(["simulate", "-o", str(tmp_path / "s.json")]) == 0
    finally:
        monkeypatch.undo()
        logs.setup_logging()


@pytest.mark.filterwarnings("ignore::pytest.PytestUnhandledThreadExceptionWarning")
def test_an_uncaught_thread_exception_is_logged_with_its_traceback(log_dir):
    import threading

    logs.setup_logging()

    def boom():
        raise RuntimeError("worker bug 1234")

    t = threading.Thread(target=boom, name="boom-thread")
    t.start()
    t.join(10)
    text = (log_dir / logs.LOG_FILE).read_text(encoding="utf-8")
    assert "uncaught exception in thread boom-thread" in text
    assert "Traceback" in text and "worker bug 1234" in text
