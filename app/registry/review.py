"""The review flow without Qt: register a folder, find its record, check its bytes, and
assess it against the probe's earlier calibration (as found, drift flags).

The CLI (app.desk) and the GUI's review page call these, then render the certificate.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field

from app.core.calibration import Calibration
from app.core.errors import SessionError
from app.core.session import parse_session

from . import drift
from .asfound import as_found
from .errors import NotRegistered, TamperedError
from .folder import CALIBRATION, SESSION, CalibrationFolder
from .records import CalibrationRecord, Registration
from .store import Registry

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Assessment:
    """What the certificate and the review screen show beside the new coefficients."""

    earlier: CalibrationRecord | None
    as_found: list | None = None
    flags: list = field(default_factory=list)

    @property
    def earlier_label(self) -> str | None:
        e = self.earlier
        if e is None:
            return None
        cert = e.certificate
        return f"{cert.label} ({e.created_utc[:10]})" if cert else f"{e.sha256[:12]} ({e.created_utc[:10]})"


def assess(
    registry: Registry, cal: Calibration, session_bytes: bytes, sha256: str = "", file: str = SESSION
) -> Assessment:
    """As found / as left and drift flags against the last approved calibration before `cal`."""
    model, serial = str(cal.probe.get("model", "")), str(cal.probe.get("serial", ""))
    earlier = registry.earlier(model, serial, cal.created_utc, sha256)
    if earlier is None:
        return Assessment(None, None, [f.to_json() for f in drift.flags(None, cal, model)])
    from ..core.validate import parse_json_bytes

    session = parse_session(parse_json_bytes(session_bytes, file), file)
    old = earlier.calibration()
    rows = as_found(old, cal, session) or None
    return Assessment(earlier, rows, [f.to_json() for f in drift.flags(old, cal, model, rows)])


def register_folder(registry: Registry, folder: CalibrationFolder) -> tuple[CalibrationRecord, bool, Assessment]:
    """Register a solved folder as pending (idempotent); its session must be the one solved."""
    reg: Registration = folder.registration()
    cal = folder.calibration()
    solved = cal.session_sha256
    if solved and solved != reg.session_sha256:
        raise TamperedError(str(folder.file(SESSION)), solved, reg.session_sha256)
    a = assess(registry, cal, folder.read_bytes(SESSION), reg.calibration_sha256)
    rec, new = registry.register(reg, a.as_found, a.flags)
    return rec, new, a


def sync(registry: Registry, folder: CalibrationFolder) -> tuple[CalibrationRecord, bool, Assessment] | None:
    """Register a folder whose registration was left pending; None if it has no marker.

    The files must still be those the marker names (else TamperedError, marker kept)."""
    marker = folder.pending()
    if marker is None:
        return None
    folder.check(str(marker.get("calibration_sha256", "")), str(marker.get("session_sha256", "")))
    out = register_folder(registry, folder)
    folder.clear_pending()
    log.info("%s: pending registration done in %s", folder.path, registry.where)
    return out


def locate(registry: Registry, folder: CalibrationFolder) -> CalibrationRecord:
    """The registered record of a folder, with both files checked against it.

    A calibration.json edited after solve no longer matches any registered SHA-256; it is
    traced by its folder or by its probe and calibration time, and refused naming the file."""
    sha = folder.sha256(CALIBRATION)
    rec = registry.calibration(sha)
    if rec is None:
        where = str(folder.path.resolve())
        candidates = [c for c in registry.calibrations() if c.folder == where]
        if not candidates:
            try:
                cal = folder.calibration()
                serial, created = str(cal.probe.get("serial", "")), cal.created_utc
                candidates = registry.find(serial, created) if serial and created else []
            except SessionError:
                log.info("%s: not readable as a calibration; not traced by probe and time", folder.path)
                candidates = []
        if candidates:
            raise TamperedError(str(folder.file(CALIBRATION)), candidates[-1].sha256, sha)
        raise NotRegistered.said(
            "not_registered", file=str(folder.file(CALIBRATION)), where=registry.where, folder=str(folder.path)
        )
    folder.check(rec.sha256, rec.session_sha256)
    return rec


def integrity(rec: CalibrationRecord) -> tuple[str, str | None]:
    """For the browser: ("ok", None), ("changed", file), ("missing", file), or ("absent", folder)
    where the folder is not on this workstation."""
    folder = CalibrationFolder(rec.folder)
    if not folder.path.is_dir():
        return "absent", rec.folder
    try:
        folder.check(rec.sha256, rec.session_sha256)
    except TamperedError as e:
        return "changed", e.file
    except SessionError as e:
        return "missing", e.file
    return "ok", None
