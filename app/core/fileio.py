"""Every file the program writes goes through here: staged, checked, synced, renamed.

A write goes to a temporary sibling (same folder, so the rename cannot cross a file
system), is flushed and fsync'ed, optionally checked (a PDF that parses to its end), then
renamed over the target and the folder is fsync'ed. A failure at any step (disk full, no
permission, read-only file system, a signal) removes the temporary file and leaves the
previous target untouched; the caller gets an OutputError naming the file, which the command
line turns into exit 2 with one line. Temporary files of a process that was killed outright
(kill -9, power loss) are recognised by their name and removed by the next write beside them.

JSON is written strictly (no NaN or Infinity): a non-finite number is a bug upstream, named
by its JSON path, never a file our own readers would reject.
"""

from __future__ import annotations

import json
import logging
import math
import os
import re
import secrets
import signal
import socket
import sys
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from .errors import InclicalError

log = logging.getLogger(__name__)

#: Test hook: "NAME:STAGE" makes a write of a file called NAME stop at STAGE (partial,
#: rendered, synced, committed) and wait, after saying so on stderr, so a test can kill it
#: there; a SIGTERM/SIGINT ends the wait.
PAUSE_ENV = "INCLICAL_PAUSE_WRITE"
PAUSE_SECONDS = 30.0

_HOST = re.sub(r"[^A-Za-z0-9]", "", socket.gethostname())[:16] or "host"


class OutputError(InclicalError):
    """A file that could not be written (the previous one, if any, is left as it was)."""

    def __init__(
        self, file: str | os.PathLike[str], problem: str, code: str = "", params: dict[str, Any] | None = None
    ) -> None:
        self.file = os.fspath(file)
        self.problem = problem
        self.code = code  # core/messages.py: the problem in any language
        self.params = dict(params or {})
        super().__init__(f"{self.file}: {problem}")

    @classmethod
    def coded(cls, file: str | os.PathLike[str], code: str, **params: Any) -> OutputError:
        """An error whose English problem is made from its code (core/messages.py)."""
        from . import messages

        return cls(file, messages.text(code, params, "en"), code, params)

    def problem_text(self, lang: str = "en") -> str:
        from . import messages

        return messages.text(self.code, self.params, lang) if self.code else self.problem

    def text(self, lang: str = "en") -> str:
        return f"{self.file}: {self.problem_text(lang)}"


def english_strerror(code: int) -> str:
    """The C library's words for an errno, in English whatever the process's locale (Qt sets
    the C locale from the system's, after which os.strerror speaks Russian in an English line);
    core/messages.py REASONS words them in Russian."""
    import errno

    words = {
        errno.ENOENT: "No such file or directory",
        errno.EACCES: "Permission denied",
        errno.EPERM: "Operation not permitted",
        errno.EBUSY: "Device or resource busy",
        errno.EIO: "Input/output error",
        errno.ENODEV: "No such device",
        errno.ENXIO: "No such device or address",
        errno.EISDIR: "Is a directory",
        errno.ENOTDIR: "Not a directory",
        errno.EEXIST: "File exists",
        errno.ENOSPC: "No space left on device",
        errno.EROFS: "Read-only file system",
        errno.ENAMETOOLONG: "File name too long",
        errno.ECONNREFUSED: "Connection refused",
        errno.EADDRINUSE: "Address already in use",
        errno.ETIMEDOUT: "Connection timed out",
        errno.EHOSTUNREACH: "No route to host",
    }
    return words.get(code) or os.strerror(code)


def describe_os_error(e: OSError) -> str:
    """A short reason for an OSError, with a hint for the ones a user can fix."""
    import errno

    hints = {
        errno.ENOSPC: "the disk is full",
        errno.EDQUOT: "the disk quota is exceeded",
        errno.EROFS: "the file system is read-only",
        errno.EACCES: "permission denied",
        errno.EPERM: "permission denied",
        errno.EEXIST: "a file of that name is already there",
        errno.ENOTDIR: "a part of the path is a file, not a folder",
    }
    if e.errno in hints:
        return hints[e.errno]
    return english_strerror(e.errno) if e.errno else (e.strerror or str(e))


def pause_point(path: Path, stage: str) -> None:
    """The test hook of PAUSE_ENV (no effect unless the variable names this file and stage)."""
    want = os.environ.get(PAUSE_ENV)
    if not want or want != f"{path.name}:{stage}":
        return
    print(f"inclical: paused writing {path} at {stage}", file=sys.stderr, flush=True)
    end = time.monotonic() + PAUSE_SECONDS
    while time.monotonic() < end:  # a signal ends the pause: raised here, or pending if deferred
        if hasattr(signal, "sigpending") and signal.sigpending() & {signal.SIGTERM, signal.SIGINT}:
            return
        time.sleep(0.02)


@contextmanager
def signals_deferred() -> Iterator[None]:
    """Hold SIGTERM and SIGINT back for a few renames that belong together (POSIX main thread).

    A signal that arrives meanwhile is delivered when the block ends, so Ctrl-C or a
    shutdown never lands between the calibration's rename and its certificate's.
    """
    can = hasattr(signal, "pthread_sigmask") and threading.current_thread() is threading.main_thread()
    sigs = {signal.SIGTERM, signal.SIGINT}
    old = signal.pthread_sigmask(signal.SIG_BLOCK, sigs) if can else None
    try:
        yield
    finally:
        if old is not None:
            signal.pthread_sigmask(signal.SIG_SETMASK, old)


def _temp_name(path: Path) -> Path:
    return path.with_name(f".{path.name}.{_HOST}-{os.getpid()}-{secrets.token_hex(3)}.tmp")


_TEMP_RE = re.compile(r"^\.(?P<name>.+)\.(?P<host>[A-Za-z0-9]+)-(?P<pid>\d+)-[0-9a-f]{6}\.tmp$")


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def remove_stale_temps(path: Path) -> list[Path]:
    """Remove temporary siblings of `path` left by a dead process of this host; returns them."""
    removed: list[Path] = []
    try:
        entries = list(os.scandir(path.parent))
    except OSError:
        return removed
    for e in entries:
        m = _TEMP_RE.match(e.name)
        if not m or m["name"] != path.name or m["host"] != _HOST or _pid_alive(int(m["pid"])):
            continue
        try:
            os.unlink(e.path)
            removed.append(Path(e.path))
            log.info("removed %s, left by an interrupted write", e.path)
        except OSError:
            log.warning("could not remove the stale temporary file %s", e.path, exc_info=True)
    return removed


def fsync_folder(folder: str | os.PathLike[str]) -> None:
    """Make a rename or a new file in `folder` durable (where the platform can)."""
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:  # Windows cannot open a folder; its rename is durable on NTFS
        return
    try:
        os.fsync(fd)
    except OSError:
        log.debug("fsync of folder %s not supported", folder)
    finally:
        os.close(fd)


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


class StagedFile:
    """One output file in the making: write to `tmp`, then `commit()` or `discard()`.

    `check(tmp)` (optional) raises OutputError when the content is not what it must be;
    it runs before the rename, so a bad file never takes the target's name.
    """

    def __init__(
        self, path: str | os.PathLike[str], check: Callable[[Path], None] | None = None, *, make_folder: bool = True
    ) -> None:
        self.path = Path(path)
        self.check = check
        self.committed = False
        folder = self.path.parent
        if self.path.is_dir():
            raise OutputError.coded(self.path, "output_is_folder")
        if not make_folder and not folder.is_dir():
            raise OutputError.coded(self.path, "output_no_folder", folder=str(folder))
        try:
            folder.mkdir(parents=True, exist_ok=True)
        except OSError as e:
            raise OutputError.coded(folder, "cannot_create_folder", reason=describe_os_error(e)) from None
        remove_stale_temps(self.path)
        self.tmp = _temp_name(self.path)
        try:
            fd = os.open(self.tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666 & ~_umask())
            os.close(fd)
        except OSError as e:
            raise OutputError.coded(self.path, "cannot_write", reason=describe_os_error(e)) from None

    def write_bytes(self, data: bytes) -> None:
        """Write all of `data` to the temporary file and sync it."""
        try:
            with open(self.tmp, "wb") as f:
                half = len(data) // 2
                f.write(data[:half])
                if os.environ.get(PAUSE_ENV):
                    f.flush()
                    pause_point(self.path, "partial")
                f.write(data[half:])
                f.flush()
                os.fsync(f.fileno())
        except OSError as e:
            self.discard()
            raise OutputError.coded(self.path, "cannot_write", reason=describe_os_error(e)) from None
        except BaseException:
            self.discard()
            raise

    def sync(self) -> None:
        """Flush what someone else (e.g. Qt) wrote to `tmp` to the disk."""
        try:
            fd = os.open(self.tmp, os.O_RDONLY)
            try:
                os.fsync(fd)
            finally:
                os.close(fd)
        except OSError as e:
            self.discard()
            raise OutputError.coded(self.path, "cannot_write", reason=describe_os_error(e)) from None

    def verify(self) -> None:
        """Run the content check (if any) on the temporary file; discards it on failure."""
        if self.check is None:
            return
        try:
            self.check(self.tmp)
        except OutputError as e:
            self.discard()
            raise OutputError(self.path, e.problem, e.code, e.params) from None
        except BaseException:
            self.discard()
            raise

    def commit(self) -> None:
        """Give the checked temporary file the target's name (atomically) and sync the folder."""
        self.verify()
        pause_point(self.path, "synced")
        try:
            os.replace(self.tmp, self.path)
        except OSError as e:
            self.discard()
            raise OutputError.coded(self.path, "cannot_replace", reason=describe_os_error(e)) from None
        except BaseException:
            self.discard()
            raise
        self.committed = True
        fsync_folder(self.path.parent)
        pause_point(self.path, "committed")

    def discard(self) -> None:
        """Remove the temporary file (idempotent); the target is untouched."""
        if self.committed:
            return
        try:
            os.unlink(self.tmp)
        except FileNotFoundError:
            pass
        except OSError:
            log.warning("could not remove the temporary file %s", self.tmp, exc_info=True)

    def __enter__(self) -> StagedFile:
        return self

    def __exit__(self, exc_type: object, *rest: object) -> None:
        if exc_type is not None or not self.committed:
            self.discard()


@contextmanager
def staged(path: str | os.PathLike[str], check: Callable[[Path], None] | None = None) -> Iterator[StagedFile]:
    """`with staged(p) as f: ...write f.tmp...` — committed at the end unless an error left it."""
    f = StagedFile(path, check)
    try:
        yield f
        f.sync()
        f.commit()
    finally:
        f.discard()


def atomic_write_bytes(path: str | os.PathLike[str], data: bytes, check: Callable[[Path], None] | None = None) -> None:
    """Replace `path` with `data` so that any failure leaves the previous file whole."""
    f = StagedFile(path, check)
    try:
        f.write_bytes(data)
        f.commit()
    finally:
        f.discard()


def atomic_write_text(path: str | os.PathLike[str], text: str) -> None:
    """atomic_write_bytes of UTF-8 text."""
    atomic_write_bytes(path, text.encode("utf-8"))


def refuse_existing(paths: list[Path], hint: str) -> None:
    """OutputError for the first of `paths` that exists: we keep what this run did not write.

    `hint`, what to do instead, is a code of core/messages.py."""
    for p in paths:
        if os.path.lexists(p):
            raise OutputError.coded(p, "output_kept", hint=hint)


def nonfinite_path(doc: Any, where: str = "$") -> str | None:
    """The JSON path of the first NaN/Infinity in `doc`, or None."""
    if isinstance(doc, float):
        return None if math.isfinite(doc) else where
    if isinstance(doc, dict):
        for k, v in doc.items():
            p = nonfinite_path(v, f"{where}.{k}")
            if p:
                return p
    elif isinstance(doc, (list, tuple)):
        for i, v in enumerate(doc):
            p = nonfinite_path(v, f"{where}[{i}]")
            if p:
                return p
    return None


def dumps_strict(doc: Any, file: str | os.PathLike[str] = "<json>", **kw: Any) -> str:
    """json.dumps that refuses NaN/Infinity with an OutputError naming file and JSON path."""
    try:
        return json.dumps(doc, ensure_ascii=False, allow_nan=False, **kw)
    except ValueError:
        where = nonfinite_path(doc) or "$"
        raise OutputError.coded(file, "not_finite_json", where=where) from None


def write_json(path: str | os.PathLike[str], doc: Any, **kw: Any) -> None:
    """Write `doc` as strict JSON, atomically."""
    atomic_write_text(path, dumps_strict(doc, path, **kw))


def check_pdf(path: Path) -> None:
    """A PDF must start with its header and end with its trailer; else OutputError."""
    try:
        size = path.stat().st_size
        with open(path, "rb") as f:
            head = f.read(8)
            f.seek(max(0, size - 1024))
            tail = f.read()
    except OSError as e:
        raise OutputError.coded(path, "pdf_unreadable", reason=describe_os_error(e)) from None
    if size == 0 or not head.startswith(b"%PDF-") or b"startxref" not in tail or b"%%EOF" not in tail[-32:]:
        raise OutputError.coded(path, _why_short(path), size=size)


def _why_short(path: Path) -> str:
    """Qt does not report a failed write; a folder with no room left is the usual reason
    (the code of the message: pdf_short_full, pdf_short_maybe_full or pdf_short)."""
    try:
        st = os.statvfs(path.parent)
    except (OSError, AttributeError):
        return "pdf_short_maybe_full"
    return "pdf_short_full" if st.f_bavail * st.f_frsize < 256 * 1024 else "pdf_short"
