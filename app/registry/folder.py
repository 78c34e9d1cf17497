"""A calibration folder on disk (OUT of `inclical solve`): its files, their SHA-256, and the
marker of a registration still pending because the registry could not be reached.

The folder holds calibration.json, the session it was solved from (copied in as
session.json so the supervisor checks the same bytes), certificate.pdf and, while the
registry is out of reach, registration-pending.json. `inclical registry sync OUT` (or the
next `review` of the folder) registers it and removes the marker.
"""

from __future__ import annotations

import json
import logging
import os
import re
from pathlib import Path

from app.core.calibration import Calibration
from app.core.errors import SessionError
from app.core.fileio import atomic_write_bytes, atomic_write_text
from app.core.session import parse_session
from app.core.userconfig import read_json_file
from app.core.validate import parse_json_bytes

from .errors import TamperedError
from .records import Registration, sha256_bytes, utc_now

log = logging.getLogger(__name__)

CALIBRATION = "calibration.json"
SESSION = "session.json"
CERTIFICATE = "certificate.pdf"
PENDING = "registration-pending.json"
PENDING_FORMAT = "inclical.registration-pending"


class CalibrationFolder:
    def __init__(self, path: str | os.PathLike) -> None:
        self.path = Path(path)

    def file(self, name: str) -> Path:
        return self.path / name

    def read_bytes(self, name: str) -> bytes:
        p = self.file(name)
        try:
            return p.read_bytes()
        except FileNotFoundError:
            raise SessionError.coded(str(p), "", "not_a_calibration_folder") from None
        except OSError as e:
            raise SessionError.coded(str(p), "", "cannot_read", reason=str(e.strerror or e)) from None

    def sha256(self, name: str) -> str:
        return sha256_bytes(self.read_bytes(name))

    def calibration(self) -> Calibration:
        """calibration.json read by the one codec: strict JSON, the calibration schema, typed
        sections (SessionError naming the file and the field otherwise)."""
        file = str(self.file(CALIBRATION))
        return Calibration.from_json(parse_json_bytes(self.read_bytes(CALIBRATION), file), file)

    def adopt_session(self, session_path: str | os.PathLike) -> None:
        """Put the exact bytes of the solved session into the folder as session.json."""
        src = Path(session_path)
        dst = self.file(SESSION)
        if dst.exists() and src.resolve() == dst.resolve():
            return
        data = src.read_bytes()
        if dst.exists() and dst.read_bytes() != data:
            log.warning("%s: replaced by the session this folder was solved from (%s)", dst, src)
        atomic_write_bytes(dst, data)

    def registration(self) -> Registration:
        cal = self.read_bytes(CALIBRATION)
        ses = self.read_bytes(SESSION)
        where = str(self.file(SESSION))
        session = parse_session(parse_json_bytes(ses, where), where)
        return Registration.from_bytes(cal, ses, session, self.path, SESSION, str(self.file(CALIBRATION)))

    # -- pending registration -----------------------------------------------------------

    def write_pending(self, reg: Registration, registry: str, reason: str) -> Path:
        marker = {
            "format": PENDING_FORMAT,
            "version": 1,
            "registry": registry,
            "reason": reason,
            "calibration_sha256": reg.calibration_sha256,
            "session_sha256": reg.session_sha256,
            "written_utc": utc_now(),
        }
        atomic_write_text(self.file(PENDING), json.dumps(marker, indent=1))
        return self.file(PENDING)

    def pending(self) -> dict | None:
        p = self.file(PENDING)
        if not p.exists():
            return None
        doc = read_json_file(p, "pending_unreadable")
        if not isinstance(doc, dict):
            raise SessionError.coded(str(p), "$", "expected_object")
        if doc.get("format") != PENDING_FORMAT:
            raise SessionError.coded(
                str(p), "format", "expected_format", format=PENDING_FORMAT, got=repr(doc.get("format"))
            )
        return doc

    def clear_pending(self) -> None:
        self.file(PENDING).unlink(missing_ok=True)

    def check(self, calibration_sha256: str, session_sha256: str) -> None:
        """TamperedError naming the file whose bytes are no longer those registered."""
        for name, registered in ((CALIBRATION, calibration_sha256), (SESSION, session_sha256)):
            now = self.sha256(name)
            if now != registered:
                raise TamperedError(str(self.file(name)), registered, now)


def new_calibration_folder(root: str | os.PathLike, serial: str, created_utc: str) -> Path:
    """A new folder for one calibration: ROOT/<serial>-<YYYYMMDD>-<NN>, NN the first counter
    not used yet. It is created here (mkdir, never exist_ok), so two exports never share a
    folder and nothing of an earlier calibration is overwritten."""
    safe = re.sub(r"[^A-Za-z0-9_.-]+", "_", str(serial or "probe")).strip("._") or "probe"
    day = re.sub(r"[^0-9]", "", str(created_utc or ""))[:8] or "undated"
    base = Path(root)
    try:
        base.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise SessionError.coded(str(base), "", "cannot_create_folder", reason=str(e.strerror or e)) from None
    for n in range(1, 1000):
        p = base / f"{safe}-{day}-{n:02d}"
        try:
            p.mkdir()
        except FileExistsError:
            continue
        except OSError as e:
            raise SessionError.coded(str(p), "", "cannot_create_folder", reason=str(e.strerror or e)) from None
        return p
    raise SessionError.coded(str(base), "", "folders_full", serial=serial, day=day)
