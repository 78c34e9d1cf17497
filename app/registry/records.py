"""What crosses the registry's boundary: typed records, each with its JSON form."""

from __future__ import annotations

import datetime as _dt
import hashlib
import socket
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from app.core.calibration import Calibration
from app.core.session import Session
from app.core.validate import parse_json_bytes


def utc_now() -> str:
    return _dt.datetime.now(_dt.UTC).strftime("%Y-%m-%dT%H:%M:%SZ")


def sha256_bytes(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def workstation() -> str:
    return socket.gethostname() or "unknown"


@dataclass(frozen=True)
class Registration:
    """A solved calibration as solve hands it to the registry."""

    calibration_sha256: str
    document: str  # calibration.json, exactly as written
    session_sha256: str
    model: str
    serial: str
    operator: str
    session_started_utc: str
    site: str
    session_file: str  # file name inside the calibration folder
    positions: int
    created_utc: str
    folder: str
    workstation: str = field(default_factory=workstation)

    @classmethod
    def from_bytes(
        cls,
        calibration_bytes: bytes,
        session_bytes: bytes,
        session: Session,
        folder: str | Path,
        session_file: str,
        file: str = "calibration.json",
    ) -> Registration:
        """The registration of calibration.json's exact bytes, read by the one codec
        (SessionError naming `file` and the field where they are not a calibration)."""
        cal = Calibration.from_json(parse_json_bytes(calibration_bytes, file), file)
        site = session.site.get("name")
        return cls(
            calibration_sha256=sha256_bytes(calibration_bytes),
            document=calibration_bytes.decode("utf-8"),
            session_sha256=sha256_bytes(session_bytes),
            model=str(cal.probe.get("model", "")),
            serial=str(cal.probe.get("serial", "")),
            operator=session.operator,
            session_started_utc=session.started_utc,
            site=site if isinstance(site, str) else "",
            session_file=session_file,
            positions=len(session.positions),
            created_utc=cal.created_utc,
            folder=str(Path(folder).resolve()),
        )


@dataclass(frozen=True)
class CertificateRecord:
    id: int
    number: int
    label: str
    calibration_id: int
    issued_utc: str
    approved_by: str
    status: str  # valid | superseded
    supersedes: str | None  # label of the certificate this one replaces
    superseded_by: str | None
    reason: str | None
    pdf_sha256: str | None

    def to_json(self) -> dict[str, Any]:
        return {
            "number": self.label,
            "issued_utc": self.issued_utc,
            "approved_by": self.approved_by,
            "status": self.status,
            "supersedes": self.supersedes,
            "superseded_by": self.superseded_by,
            "reason": self.reason,
        }


@dataclass(frozen=True)
class Decision:
    decision: str
    by: str
    comment: str | None
    decided_utc: str
    certificate: str | None
    workstation: str

    def to_json(self) -> dict[str, Any]:
        return {
            "decision": self.decision,
            "by": self.by,
            "comment": self.comment,
            "decided_utc": self.decided_utc,
            "certificate": self.certificate,
            "workstation": self.workstation,
        }


@dataclass(frozen=True)
class CalibrationRecord:
    id: int
    sha256: str
    model: str
    serial: str
    created_utc: str
    registered_utc: str
    status: str  # pending | approved | rejected
    folder: str
    workstation: str
    operator: str
    site: str
    session_sha256: str
    session_file: str
    document: str
    as_found: list | None
    drift_flags: list | None
    certificates: tuple[CertificateRecord, ...] = ()

    @property
    def certificate(self) -> CertificateRecord | None:
        """The valid certificate of an approved calibration."""
        valid = [c for c in self.certificates if c.status == "valid"]
        return valid[-1] if valid else None

    def calibration(self) -> Calibration:
        """The registered calibration.json, read by the one codec."""
        where = f"registry:{self.sha256[:12]}"
        return Calibration.from_json(parse_json_bytes(self.document.encode("utf-8"), where), where)

    def row_json(self) -> dict[str, Any]:
        """The keys of `registry list --json` (formats.md) for this calibration's current state."""
        cert = self.certificate
        return {
            "serial": self.serial,
            "model": self.model,
            "status": self.status,
            "certificate": cert.label if cert else None,
            "calibration_sha256": self.sha256,
            "session_sha256": self.session_sha256,
            "created_utc": self.created_utc,
            "registered_utc": self.registered_utc,
            "operator": self.operator,
            "folder": self.folder,
            "workstation": self.workstation,
        }
