"""Where the program's log goes: one set-up for the command line and the workstation.

Every module logs to `logging.getLogger(__name__)`, so all records fall under the `app`
logger; `setup_logging` gives that logger a rotating file in the user's log folder
(platformdirs: ~/.local/state/inclical/log on Linux, the platform's own elsewhere). The
INCLICAL_LOG_DIR environment variable names another folder (the tests point it at a
temporary one). The GUI adds its own handler for the log dock (app/gui/logdock.py).
Uncaught exceptions of the main thread and of Python threads are logged with their
traceback before the interpreter's own hook prints them.
"""

from __future__ import annotations

import logging
import logging.handlers
import os
import sys
import threading
from pathlib import Path
from types import TracebackType

LOG_DIR_ENV = "INCLICAL_LOG_DIR"
LOG_FILE = "inclical.log"
MAX_BYTES = 1_000_000  # per file; with the backups at most ≈ 6 MB of log on disk
BACKUP_COUNT = 5
FILE_FORMAT = "%(asctime)s %(levelname)-8s %(threadName)s %(name)s: %(message)s"
ROOT = "app"  # the package's logger: every module's logger is a child of it

log = logging.getLogger(__name__)

_file_handler: logging.Handler | None = None


def log_dir() -> Path:
    """The folder of the log file: $INCLICAL_LOG_DIR, else the user's log folder."""
    env = os.environ.get(LOG_DIR_ENV)
    if env:
        return Path(env)
    from platformdirs import user_log_dir

    return Path(user_log_dir("inclical", appauthor=False))


def setup_logging(level: int = logging.INFO) -> Path | None:
    """Send the package's records at `level` and above to the rotating log file.

    Safe to call again (the in-process tests run many commands): the previous file handler is
    replaced, never doubled. Returns the log file, or None when its folder cannot be made —
    the program then runs without a file and says so once on stderr.
    """
    global _file_handler
    root = logging.getLogger(ROOT)
    root.setLevel(level)
    if _file_handler is not None:
        root.removeHandler(_file_handler)
        _file_handler.close()
        _file_handler = None
    path = log_dir() / LOG_FILE
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        handler = logging.handlers.RotatingFileHandler(
            path, maxBytes=MAX_BYTES, backupCount=BACKUP_COUNT, encoding="utf-8", delay=True
        )
    except OSError as e:
        print(
            f"inclical: no log file ({path.parent}: {e.strerror}); set {LOG_DIR_ENV} to a writable folder",
            file=sys.stderr,
        )
        return None
    handler.setFormatter(logging.Formatter(FILE_FORMAT))
    handler.setLevel(level)
    root.addHandler(handler)
    _file_handler = handler
    _install_excepthooks()
    return path


def _install_excepthooks() -> None:
    """Log uncaught exceptions (main thread and threading threads), then run the previous hook."""
    if not getattr(sys.excepthook, "_inclical", False):
        previous = sys.excepthook

        def main_hook(kind: type[BaseException], value: BaseException, tb: TracebackType | None) -> None:
            if not issubclass(kind, KeyboardInterrupt):
                log.critical("uncaught exception", exc_info=(kind, value, tb))
            previous(kind, value, tb)

        main_hook._inclical = True  # type: ignore[attr-defined]
        sys.excepthook = main_hook
    if not getattr(threading.excepthook, "_inclical", False):
        previous_thread = threading.excepthook

        def thread_hook(args: threading.ExceptHookArgs) -> None:
            if args.exc_value is not None and not isinstance(args.exc_value, SystemExit):
                name = args.thread.name if args.thread is not None else "?"
                log.critical(
                    "uncaught exception in thread %s",
                    name,
                    exc_info=(args.exc_type, args.exc_value, args.exc_traceback),
                )
            previous_thread(args)

        thread_hook._inclical = True  # type: ignore[attr-defined]
        threading.excepthook = thread_hook


def log_file() -> Path | None:
    """The file the current set-up writes to, if any."""
    h = _file_handler
    return Path(h.baseFilename) if isinstance(h, logging.FileHandler) else None
