"""A session file is locked while a workstation has it open, so two cannot both write it.

The lock is a sibling `NAME.lock` held with flock (Linux, macOS; NFS clients emulate it with
POSIX locks) or msvcrt.locking (Windows). The operating system releases it when the holder
exits in any way, crash and kill -9 included, so a stale lock never blocks anyone. The file
also says who holds it (host, user, process, since when), for the refusal message. The
session file itself cannot carry the lock: every write replaces it by a rename.
"""

from __future__ import annotations

import datetime as _dt
import getpass
import json
import logging
import os
import socket
import sys
from pathlib import Path
from typing import Any

from .errors import InclicalError

log = logging.getLogger(__name__)


class SessionLocked(InclicalError):
    """Another process (here or on another workstation) has the session open."""

    def __init__(self, path: str | os.PathLike[str], holder: dict[str, Any]) -> None:
        self.file = os.fspath(path)
        self.holder = holder
        who = ", ".join(f"{k} {holder[k]}" for k in ("host", "user", "pid", "since") if holder.get(k))
        super().__init__(
            f"{self.file}: is open on another workstation ({who or 'holder unknown'}); "
            "close it there first, or work on another session file"
        )


def lock_path(path: str | os.PathLike[str]) -> Path:
    p = Path(path)
    return p.with_name(p.name + ".lock")


def _holder() -> dict[str, Any]:
    try:
        user = getpass.getuser()
    except Exception:  # noqa: BLE001 - no user name in this environment: say nothing about it
        user = ""
    since = _dt.datetime.now(_dt.UTC).strftime("%Y-%m-%dT%H:%M:%SZ")
    return {"host": socket.gethostname(), "user": user, "pid": os.getpid(), "since": since}


if sys.platform == "win32":  # pragma: no cover - exercised on Windows only
    import msvcrt

    _INFO_AT = 1  # byte 0 is the locked byte; the holder's details follow it, readable

    def _try_lock(fd: int) -> bool:
        os.lseek(fd, 0, os.SEEK_SET)
        try:
            msvcrt.locking(fd, msvcrt.LK_NBLCK, 1)
        except OSError:
            return False
        return True

    def _unlock(fd: int) -> None:
        os.lseek(fd, 0, os.SEEK_SET)
        msvcrt.locking(fd, msvcrt.LK_UNLCK, 1)
else:
    import fcntl

    _INFO_AT = 0

    def _try_lock(fd: int) -> bool:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            return False
        return True

    def _unlock(fd: int) -> None:
        fcntl.flock(fd, fcntl.LOCK_UN)


def _read_holder(fd: int) -> dict[str, Any]:
    try:
        os.lseek(fd, _INFO_AT, os.SEEK_SET)
        doc = json.loads(os.read(fd, 4096).decode("utf-8", "replace") or "{}")
        return doc if isinstance(doc, dict) else {}
    except (OSError, ValueError):
        return {}


class SessionLock:
    """Hold the lock of one session file from construction until `release()`.

    Raises SessionLocked naming the holder when another process has it, InclicalError when
    the lock file cannot be made (a read-only folder).
    """

    def __init__(self, path: str | os.PathLike[str]) -> None:
        self.path = Path(path)
        self.lock_file = lock_path(self.path)
        self._fd: int | None = None
        for _ in range(10):
            try:
                fd = os.open(self.lock_file, os.O_RDWR | os.O_CREAT, 0o666)
            except OSError as e:
                raise InclicalError(
                    f"{self.lock_file}: cannot create the session's lock file ({e.strerror or e})"
                ) from None
            if not _try_lock(fd):
                holder = _read_holder(fd)
                os.close(fd)
                raise SessionLocked(self.path, holder)
            try:  # the file we locked must still be the one at that name (see release)
                same = os.stat(self.lock_file).st_ino == os.fstat(fd).st_ino
            except FileNotFoundError:
                same = False
            if same:
                self._fd = fd
                break
            os.close(fd)
        else:
            raise InclicalError(f"{self.lock_file}: the lock file keeps changing; is another program removing it?")
        info = json.dumps(_holder()).encode("utf-8")
        os.ftruncate(fd, 0)
        os.lseek(fd, _INFO_AT, os.SEEK_SET)
        os.write(fd, info)

    @property
    def held(self) -> bool:
        return self._fd is not None

    def release(self) -> None:
        """Remove the lock file, then let go (idempotent).

        Removing before unlocking means whoever locks next finds either the name gone (and
        makes a new file) or a file it then sees is not at the name any more.
        """
        fd, self._fd = self._fd, None
        if fd is None:
            return
        try:
            os.unlink(self.lock_file)
        except OSError:
            log.warning("could not remove the lock file %s", self.lock_file, exc_info=True)
        try:
            _unlock(fd)
        finally:
            os.close(fd)

    def __enter__(self) -> SessionLock:
        return self

    def __exit__(self, *exc: object) -> None:
        self.release()

    def __del__(self) -> None:  # a forgotten writer must not keep the file locked for ever
        if self._fd is not None:
            try:
                self.release()
            except Exception:  # noqa: BLE001 - interpreter shutdown: the OS releases it anyway
                log.debug("lock of %s released by the system", self.path, exc_info=True)
