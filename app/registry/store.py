"""The registry: register, approve, reject, re-issue, and read back — one code path for
SQLite and PostgreSQL.

Every writing transaction first locks the counter row (`SELECT … FOR UPDATE`; on SQLite
the whole file is already locked by BEGIN IMMEDIATE, see engine.py). That serialises
writers across workstations, so the next certificate number, "is this already
approved?" and the insert of a new probe are decided by the database, never by a file or
a clock: numbers are unique and increase in the order approvals commit.
"""

from __future__ import annotations

import contextlib
import json
import logging
from collections.abc import Callable, Iterator

from sqlalchemy import and_, insert, select, update
from sqlalchemy.engine import Connection, Row
from sqlalchemy.exc import IntegrityError, SQLAlchemyError

from . import migrate
from .engine import READ_ONLY, make_engine, unavailable
from .errors import RegistryError
from .location import normalise, redact, resolve
from .records import CalibrationRecord, CertificateRecord, Decision, Registration, utc_now, workstation
from .schema import COUNTER_CERTIFICATE, calibrations, certificates, counters, decisions, probes, sessions

log = logging.getLogger(__name__)

LABEL_FORMAT = "IC-{:06d}"

#: called inside the approving transaction with the new certificate; it renders the final
#: PDF (to a temporary file) and returns its SHA-256. If it raises, nothing is approved.
Render = Callable[[CertificateRecord, CalibrationRecord], str]


class Registry:
    """A connection to one lab registry, migrated to this program's schema on opening."""

    def __init__(self, url: str | None = None) -> None:
        self._url = normalise(resolve(url))
        self.where = redact(self._url)
        self.engine = make_engine(self._url)
        try:
            self.found_revision, self.revision = migrate.upgrade(self.engine, self.where)
        except SQLAlchemyError as e:
            self.engine.dispose()
            raise unavailable(self._url, e) from None
        except BaseException:
            self.engine.dispose()
            raise

    def close(self) -> None:
        self.engine.dispose()

    def __enter__(self) -> Registry:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # -- transactions -------------------------------------------------------------------

    @contextlib.contextmanager
    def _write(self) -> Iterator[Connection]:
        try:
            with self.engine.begin() as conn:
                conn.execute(
                    select(counters.c.value).where(counters.c.name == COUNTER_CERTIFICATE).with_for_update()
                ).scalar_one()
                yield conn
        except RegistryError:
            raise
        except IntegrityError as e:
            log.exception("registry %s: integrity error", self.where)
            said = str(e.orig).strip().splitlines()[0] if str(e.orig).strip() else type(e.orig).__name__
            raise RegistryError.said("registry_integrity", where=self.where, said=said) from None
        except SQLAlchemyError as e:
            raise unavailable(self._url, e) from None

    @contextlib.contextmanager
    def _read(self) -> Iterator[Connection]:
        try:
            with self.engine.connect().execution_options(**{READ_ONLY: True}) as conn, conn.begin():
                yield conn
        except SQLAlchemyError as e:
            raise unavailable(self._url, e) from None

    # -- writing ------------------------------------------------------------------------

    def register(
        self, reg: Registration, as_found: list | None = None, drift_flags: list | None = None
    ) -> tuple[CalibrationRecord, bool]:
        """Record a solved calibration as pending. Registering the same bytes again is a no-op.

        Returns (the record, True if it was new)."""
        with self._write() as conn:
            old = conn.execute(
                select(calibrations.c.id).where(calibrations.c.sha256 == reg.calibration_sha256)
            ).scalar_one_or_none()
            if old is not None:
                return self._calibration(conn, old), False
            now = utc_now()
            probe_id = conn.execute(
                select(probes.c.id).where(and_(probes.c.model == reg.model, probes.c.serial == reg.serial))
            ).scalar_one_or_none()
            if probe_id is None:
                probe_id = conn.execute(
                    insert(probes).values(model=reg.model, serial=reg.serial, first_seen_utc=now).returning(probes.c.id)
                ).scalar_one()
            session_id = conn.execute(
                select(sessions.c.id).where(sessions.c.sha256 == reg.session_sha256)
            ).scalar_one_or_none()
            if session_id is None:
                session_id = conn.execute(
                    insert(sessions)
                    .values(
                        sha256=reg.session_sha256,
                        probe_id=probe_id,
                        operator=reg.operator,
                        started_utc=reg.session_started_utc,
                        site=reg.site,
                        file_name=reg.session_file,
                        positions=reg.positions,
                        registered_utc=now,
                    )
                    .returning(sessions.c.id)
                ).scalar_one()
            cal_id = conn.execute(
                insert(calibrations)
                .values(
                    sha256=reg.calibration_sha256,
                    probe_id=probe_id,
                    session_id=session_id,
                    created_utc=reg.created_utc,
                    registered_utc=now,
                    status="pending",
                    folder=reg.folder,
                    workstation=reg.workstation,
                    document=reg.document,
                    as_found=None if as_found is None else json.dumps(as_found),
                    drift_flags=None if drift_flags is None else json.dumps(drift_flags),
                )
                .returning(calibrations.c.id)
            ).scalar_one()
            log.info(
                "registry %s: registered calibration %s of %s #%s as pending",
                self.where,
                reg.calibration_sha256[:12],
                reg.model,
                reg.serial,
            )
            return self._calibration(conn, cal_id), True

    def approve(
        self,
        sha256: str,
        by: str,
        comment: str | None,
        render: Render | None = None,
        assessment: tuple[list | None, list] | None = None,
    ) -> tuple[CertificateRecord, bool]:
        """Number and approve a pending calibration. Already approved: its certificate, unchanged.

        `assessment` (as found rows, drift flags) as of now replaces the one made at
        registration, before `render` prints it. Returns (certificate, True if issued now)."""
        _need(by, "--by")
        with self._write() as conn:
            cal = self._by_sha(conn, sha256)
            if cal.status == "approved":
                cert = cal.certificate
                assert cert is not None
                return cert, False
            if cal.status == "rejected":
                raise RegistryError.said("cannot_approve_rejected", sha=sha256[:12], serial=cal.serial)
            if assessment is not None:
                found, flags = assessment
                conn.execute(
                    update(calibrations)
                    .where(calibrations.c.id == cal.id)
                    .values(as_found=None if found is None else json.dumps(found), drift_flags=json.dumps(flags))
                )
            cert = self._issue(conn, cal, by, supersedes=None, reason=None, render=render)
            conn.execute(update(calibrations).where(calibrations.c.id == cal.id).values(status="approved"))
            self._decide(conn, cal.id, "approve", by, comment, cert.id)
            log.info("registry %s: %s approved by %s as %s", self.where, sha256[:12], by, cert.label)
            return self._certificate(conn, cert.id), True

    def reject(self, sha256: str, by: str, comment: str) -> CalibrationRecord:
        _need(by, "--by")
        _need(comment, "--comment")
        with self._write() as conn:
            cal = self._by_sha(conn, sha256)
            if cal.status != "pending":
                raise RegistryError.said("cannot_reject", sha=sha256[:12], serial=cal.serial, status=cal.status)
            conn.execute(update(calibrations).where(calibrations.c.id == cal.id).values(status="rejected"))
            self._decide(conn, cal.id, "reject", by, comment, None)
            log.info("registry %s: %s rejected by %s", self.where, sha256[:12], by)
            return self._calibration(conn, cal.id)

    def reissue(self, sha256: str, by: str, reason: str, render: Render | None = None) -> CertificateRecord:
        """A new certificate for an approved calibration; the old one is superseded (17025 §7.8.8)."""
        _need(by, "--by")
        _need(reason, "--reason")
        with self._write() as conn:
            cal = self._by_sha(conn, sha256)
            old = cal.certificate
            if cal.status != "approved" or old is None:
                raise RegistryError.said("cannot_reissue", sha=sha256[:12], serial=cal.serial, status=cal.status)
            conn.execute(update(certificates).where(certificates.c.id == old.id).values(status="superseded"))
            cert = self._issue(conn, cal, by, supersedes=old, reason=reason, render=render)
            self._decide(conn, cal.id, "reissue", by, reason, cert.id)
            log.info(
                "registry %s: %s re-issued by %s as %s, superseding %s",
                self.where,
                sha256[:12],
                by,
                cert.label,
                old.label,
            )
            return self._certificate(conn, cert.id)

    def record_pdf(self, label: str, pdf_sha256: str) -> None:
        """The SHA-256 of a final PDF written again after its approval (e.g. a re-render)."""
        with self._write() as conn:
            conn.execute(update(certificates).where(certificates.c.label == label).values(pdf_sha256=pdf_sha256))

    def _issue(
        self,
        conn: Connection,
        cal: CalibrationRecord,
        by: str,
        supersedes: CertificateRecord | None,
        reason: str | None,
        render: Render | None,
    ) -> CertificateRecord:
        last = conn.execute(select(counters.c.value).where(counters.c.name == COUNTER_CERTIFICATE)).scalar_one()
        number = last + 1
        conn.execute(update(counters).where(counters.c.name == COUNTER_CERTIFICATE).values(value=number))
        cid = conn.execute(
            insert(certificates)
            .values(
                number=number,
                label=LABEL_FORMAT.format(number),
                calibration_id=cal.id,
                issued_utc=utc_now(),
                approved_by=by,
                status="valid",
                supersedes_id=supersedes.id if supersedes else None,
                reason=reason,
            )
            .returning(certificates.c.id)
        ).scalar_one()
        cert = self._certificate(conn, cid)
        if render is not None:
            pdf = render(cert, self._calibration(conn, cal.id))
            conn.execute(update(certificates).where(certificates.c.id == cid).values(pdf_sha256=pdf))
            cert = self._certificate(conn, cid)
        return cert

    def _decide(
        self, conn: Connection, cal_id: int, what: str, by: str, comment: str | None, cert_id: int | None
    ) -> None:
        conn.execute(
            insert(decisions).values(
                calibration_id=cal_id,
                decision=what,
                by=by,
                comment=comment or None,
                decided_utc=utc_now(),
                certificate_id=cert_id,
                workstation=workstation(),
            )
        )

    # -- reading ------------------------------------------------------------------------

    def calibration(self, sha256: str) -> CalibrationRecord | None:
        with self._read() as conn:
            cid = conn.execute(select(calibrations.c.id).where(calibrations.c.sha256 == sha256)).scalar_one_or_none()
            return None if cid is None else self._calibration(conn, cid)

    def calibrations(
        self,
        serial: str | None = None,
        status: str | None = None,
        since_utc: str | None = None,
        until_utc: str | None = None,
        operator: str | None = None,
    ) -> list[CalibrationRecord]:
        """Calibrations oldest first (by calibration time), filtered as the browser asks."""
        q = (
            select(calibrations.c.id)
            .join(probes, probes.c.id == calibrations.c.probe_id)
            .join(sessions, sessions.c.id == calibrations.c.session_id)
        )
        if serial:
            q = q.where(probes.c.serial == serial)
        if status in ("pending", "approved", "rejected"):
            q = q.where(calibrations.c.status == status)
        if since_utc:
            q = q.where(calibrations.c.created_utc >= since_utc)
        if until_utc:
            q = q.where(calibrations.c.created_utc <= until_utc)
        if operator:
            q = q.where(sessions.c.operator.ilike(f"%{operator}%"))
        q = q.order_by(calibrations.c.created_utc, calibrations.c.id)
        with self._read() as conn:
            return [self._calibration(conn, cid) for cid in conn.execute(q).scalars()]

    def find(self, serial: str, created_utc: str) -> list[CalibrationRecord]:
        """Calibrations of a probe made at that time (how a hand-edited calibration.json is traced)."""
        return [c for c in self.calibrations(serial=serial) if c.created_utc == created_utc]

    def earlier(self, model: str, serial: str, created_utc: str, sha256: str = "") -> CalibrationRecord | None:
        """The coefficients the probe carried before: its last approved calibration made
        before `created_utc` (the reference of as found and of the certificate's drift)."""
        recs = self.calibrations(serial=serial)
        me = next((c.id for c in recs if c.sha256 == sha256), float("inf"))  # ties (same second): registered first
        prior = [
            c
            for c in recs
            if c.model == model
            and c.status == "approved"
            and c.sha256 != sha256
            and (c.created_utc, c.id) < (created_utc, me)
        ]
        return prior[-1] if prior else None

    def decisions(self, sha256: str) -> list[Decision]:
        with self._read() as conn:
            cal = self._by_sha(conn, sha256)
            rows = conn.execute(
                select(decisions, certificates.c.label)
                .outerjoin(certificates, certificates.c.id == decisions.c.certificate_id)
                .where(decisions.c.calibration_id == cal.id)
                .order_by(decisions.c.id)
            ).all()
        return [Decision(r.decision, r.by, r.comment, r.decided_utc, r.label, r.workstation) for r in rows]

    def list_rows(self, serial: str | None = None, status: str | None = None) -> list[dict]:
        """`registry list --json`: one object per certificate issued (a re-issued calibration
        shows its superseded number and its valid one) and one per calibration without one."""
        rows = []
        for cal in self.calibrations(serial=serial):
            base = cal.row_json()
            if cal.certificates:
                for cert in cal.certificates:
                    st = "approved" if cert.status == "valid" else "superseded"
                    rows.append(
                        {
                            **base,
                            "status": st,
                            "certificate": cert.label,
                            "approved_by": cert.approved_by,
                            "issued_utc": cert.issued_utc,
                            "supersedes": cert.supersedes,
                        }
                    )
            else:
                rows.append(base)
        if status:
            rows = [r for r in rows if r["status"] == status]
        return rows

    # -- row mapping --------------------------------------------------------------------

    def _by_sha(self, conn: Connection, sha256: str) -> CalibrationRecord:
        cid = conn.execute(select(calibrations.c.id).where(calibrations.c.sha256 == sha256)).scalar_one_or_none()
        if cid is None:
            from .errors import NotRegistered

            raise NotRegistered.said("no_such_sha", where=self.where, sha=sha256[:12])
        return self._calibration(conn, cid)

    def _calibration(self, conn: Connection, cid: int) -> CalibrationRecord:
        r = conn.execute(
            select(
                calibrations,
                probes.c.model,
                probes.c.serial,
                sessions.c.operator,
                sessions.c.site,
                sessions.c.sha256.label("session_sha256"),
                sessions.c.file_name,
            )
            .join(probes, probes.c.id == calibrations.c.probe_id)
            .join(sessions, sessions.c.id == calibrations.c.session_id)
            .where(calibrations.c.id == cid)
        ).one()
        certs = (
            conn.execute(
                select(certificates.c.id).where(certificates.c.calibration_id == cid).order_by(certificates.c.number)
            )
            .scalars()
            .all()
        )
        return CalibrationRecord(
            id=r.id,
            sha256=r.sha256,
            model=r.model,
            serial=r.serial,
            created_utc=r.created_utc,
            registered_utc=r.registered_utc,
            status=r.status,
            folder=r.folder,
            workstation=r.workstation,
            operator=r.operator,
            site=r.site,
            session_sha256=r.session_sha256,
            session_file=r.file_name,
            document=r.document,
            as_found=_loads(r.as_found),
            drift_flags=_loads(r.drift_flags),
            certificates=tuple(self._certificate(conn, c) for c in certs),
        )

    def _certificate(self, conn: Connection, cid: int) -> CertificateRecord:
        r: Row = conn.execute(select(certificates).where(certificates.c.id == cid)).one()
        sup = (
            conn.execute(select(certificates.c.label).where(certificates.c.id == r.supersedes_id)).scalar_one_or_none()
            if r.supersedes_id
            else None
        )
        by = conn.execute(select(certificates.c.label).where(certificates.c.supersedes_id == cid)).scalar_one_or_none()
        return CertificateRecord(
            id=r.id,
            number=r.number,
            label=r.label,
            calibration_id=r.calibration_id,
            issued_utc=r.issued_utc,
            approved_by=r.approved_by,
            status=r.status,
            supersedes=sup,
            superseded_by=by,
            reason=r.reason,
            pdf_sha256=r.pdf_sha256,
        )


def _loads(text: str | None):
    return None if text is None else json.loads(text)


def _need(value: str | None, option: str) -> None:
    if not value or not value.strip():
        raise RegistryError.said("option_empty", option=option)
