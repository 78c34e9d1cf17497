"""The supervisor's commands: registration after solve, `review`, `registry list/show/sync`.

Registry logic is in app.registry (no Qt); this module adds the certificate rendering
(app.report) and the command-line output. The GUI's review page calls the same
`approve` / `reject` / `reissue` functions.
"""

from __future__ import annotations

import json
import logging
import os
import sys
from dataclasses import dataclass, field, replace
from pathlib import Path

from .core import messages
from .core.calibration import Calibration
from .core.errors import InclicalError
from .core.fileio import OutputError
from .registry import Registry, RegistryError, RegistryTooNew, RegistryUnavailable, drift
from .registry.folder import CALIBRATION, CERTIFICATE, SESSION, CalibrationFolder
from .registry.records import CalibrationRecord, CertificateRecord, sha256_bytes
from .registry.review import Assessment, assess, integrity, locate, register_folder, sync

log = logging.getLogger(__name__)


def issue_for(cert: CertificateRecord | None, a: Assessment, comment: str | None = None):
    """The certificate's approval state: a draft (no certificate yet) or final, with the
    as found rows and drift flags of `a`."""
    from .report.issue import Issue

    draft = Issue(
        as_found=list(a.as_found or []),
        as_found_from=a.earlier_label,
        drift_flags=list(a.flags),
        drift_since=a.earlier_label,
    )
    if cert is None:
        return draft
    return replace(
        draft,
        number=cert.label,
        approved_by=cert.approved_by,
        approved_utc=cert.issued_utc,
        comment=comment,
        supersedes=cert.supersedes,
        reason=cert.reason,
    )


def render(folder: CalibrationFolder, cal: Calibration, lang: str, issue, target: str = CERTIFICATE) -> str:
    """Write the certificate to a temporary file beside `target` and return its path (the
    caller renames it over `target` once the registry has committed)."""
    from .report.certificate import write_certificate

    tmp = folder.file(f".{target}.tmp")
    tmp.unlink(missing_ok=True)
    write_certificate(cal, tmp, lang, issue, source=str(folder.file(CALIBRATION)))
    return str(tmp)


def _sha_file(path: str | os.PathLike) -> str:
    return sha256_bytes(Path(path).read_bytes())


# -- before and after solve ----------------------------------------------------------------


def keep_issued_certificate(outdir: str | os.PathLike, url: str | None) -> None:
    """Refuse (OutputError) to solve into a folder whose certificate the registry has numbered.

    Solving its session again would make the same calibration.json and a DRAFT certificate
    over the approved one: the numbered certificate is kept, whatever --replace says. The
    folder's calibration is found by its SHA-256, or by the folder where it was edited. A
    registry out of reach cannot tell, so the solve goes on (and says the registration is
    pending)."""
    folder = CalibrationFolder(outdir)
    cal, cert = folder.file(CALIBRATION), folder.file(CERTIFICATE)
    if not (cal.is_file() and cert.is_file()):
        return
    try:
        sha = _sha_file(cal)
    except OSError:
        log.info("%s: not readable; the solve says so when it gets there", cal)
        return
    try:
        with Registry(url) as registry:
            rec = registry.calibration(sha)
            if rec is None:  # edited since: traced by its folder among the probe's calibrations
                where, serial = str(folder.path.resolve()), _serial_in(cal)
                known = registry.calibrations(serial=serial) if serial else []
                rec = next((c for c in known if c.folder == where and c.certificates), None)
    except (RegistryUnavailable, RegistryTooNew) as e:
        log.warning("%s: the registry cannot say whether its certificate is issued: %s", outdir, e)
        return
    if rec is not None and rec.certificates:
        label = (rec.certificate or rec.certificates[-1]).label
        raise OutputError.coded(cert, "output_certificate_issued", label=label, folder=str(outdir))


def _serial_in(calibration_json: Path) -> str:
    """The probe serial a calibration.json names, "" where it cannot be read (best effort)."""
    try:
        doc = json.loads(calibration_json.read_bytes())
    except (OSError, ValueError):
        return ""
    probe = doc.get("probe") if isinstance(doc, dict) else None
    serial = probe.get("serial") if isinstance(probe, dict) else None
    return serial if isinstance(serial, str) else ""


# -- after solve ---------------------------------------------------------------------------


@dataclass(frozen=True)
class Registered:
    """What registering a solved folder did; `text()` is the command line's line."""

    folder: str
    pending: bool  # True: the registry was out of reach, registration-pending.json left
    where: str
    reason: str = ""  # why it is pending, in English (the log's, the marker file's)
    new: bool = False
    sha256: str = ""
    earlier: str | None = None
    flags: int = 0
    error: InclicalError | None = None  # the registry's error: `reason` in any language

    def reason_text(self, lang: str = "en") -> str:
        """Why the registration is pending, in `lang`."""
        return messages.error_text(self.error, lang) if self.error is not None else self.reason

    def text(self, lang: str = "en") -> str:
        if self.pending:
            warn = messages.TEMPLATES["warning"][messages.lang_of(lang)]
            return (
                warn.format(text=self.reason_text(lang))
                + "\n"
                + warn.format(text=messages.text("registration_pending", {"folder": self.folder}, lang))
            )
        extra = messages.text("as_found_against", {"earlier": self.earlier}, lang) if self.earlier else ""
        if self.flags:
            extra += messages.text("drift_flags", {"n": self.flags}, lang)
        return messages.text(
            "registered" if self.new else "already_registered",
            {"folder": self.folder, "where": self.where, "sha": self.sha256[:12], "extra": extra},
            lang,
        )


def register_after_solve(
    outdir: str | os.PathLike, session_path: str | os.PathLike, url: str | None, lang: str
) -> Registered:
    """Register a just-solved folder as pending and redo its draft with as found / drift.

    Never raises for a registry problem: the outputs stay, a marker file says the
    registration is pending."""
    folder = CalibrationFolder(outdir)
    folder.adopt_session(session_path)
    try:
        with Registry(url) as registry:
            rec, new, a = register_folder(registry, folder)
            where = registry.where
    except (RegistryUnavailable, RegistryTooNew) as e:
        log.warning("%s: registration pending: %s", outdir, e)
        where = getattr(e, "where", url or "")
        folder.write_pending(folder.registration(), where, str(e))
        return Registered(str(outdir), True, where, str(e), error=e)
    if a.earlier is not None or a.flags:
        tmp = render(folder, folder.calibration(), lang, issue_for(None, a))
        os.replace(tmp, folder.file(CERTIFICATE))
    return Registered(str(outdir), False, where, "", new, rec.sha256, a.earlier_label, len(a.flags))


# -- review ----------------------------------------------------------------------------------


@dataclass(frozen=True)
class Outcome:
    record: CalibrationRecord
    certificate: CertificateRecord | None
    changed: bool
    code: str = ""  # what happened, worded by core/messages.py ("": the label alone)
    params: dict = field(default_factory=dict)

    @property
    def message(self) -> str:
        return self.text("en")

    def text(self, lang: str = "en") -> str:
        if not self.code:
            return self.certificate.label if self.certificate else ""
        return messages.text(self.code, self.params, lang)


def _open_for_review(registry: Registry, folder: CalibrationFolder) -> CalibrationRecord:
    if folder.pending() is not None:
        sync(registry, folder)
    return locate(registry, folder)


def approve(registry: Registry, outdir: str | os.PathLike, by: str, comment: str | None, lang: str = "en") -> Outcome:
    folder = CalibrationFolder(outdir)
    rec = _open_for_review(registry, folder)
    cal = folder.calibration()
    final = folder.file(CERTIFICATE)
    if rec.status == "approved" and rec.certificate is not None:
        cert = rec.certificate
        if final.exists() and cert.pdf_sha256 == _sha_file(final):
            return Outcome(
                rec,
                cert,
                False,
                "review_unchanged",
                {"label": cert.label, "by": cert.approved_by, "on": cert.issued_utc},
            )
        tmp = render(folder, cal, lang, issue_for(cert, _assessment_of(registry, rec, cal, folder)))
        os.replace(tmp, final)
        registry.record_pdf(cert.label, _sha_file(final))
        return Outcome(rec, cert, True, "review_rerendered", {"label": cert.label, "file": str(final)})
    a = assess(registry, cal, folder.read_bytes(SESSION), rec.sha256)
    tmp_path: list[str] = []

    def _render(cert: CertificateRecord, _rec: CalibrationRecord) -> str:
        tmp_path.append(render(folder, cal, lang, issue_for(cert, a, comment)))
        return _sha_file(tmp_path[-1])

    try:
        cert, issued = registry.approve(rec.sha256, by, comment, _render, (a.as_found, a.flags))
    except BaseException:
        for t in tmp_path:
            Path(t).unlink(missing_ok=True)
        raise
    if tmp_path:
        os.replace(tmp_path[-1], final)
    return Outcome(registry.calibration(rec.sha256) or rec, cert, issued)


def _assessment_of(
    registry: Registry, rec: CalibrationRecord, cal: Calibration, folder: CalibrationFolder
) -> Assessment:
    a = assess(registry, cal, folder.read_bytes(SESSION), rec.sha256)
    return Assessment(a.earlier, rec.as_found, list(rec.drift_flags or []))


def reject(registry: Registry, outdir: str | os.PathLike, by: str, comment: str) -> Outcome:
    folder = CalibrationFolder(outdir)
    rec = _open_for_review(registry, folder)
    rec = registry.reject(rec.sha256, by, comment)
    return Outcome(rec, None, True, "review_rejected", {"folder": str(outdir), "sha": rec.sha256[:12], "by": by})


def reissue(registry: Registry, outdir: str | os.PathLike, by: str, reason: str, lang: str = "en") -> Outcome:
    folder = CalibrationFolder(outdir)
    rec = _open_for_review(registry, folder)
    cal = folder.calibration()
    a = _assessment_of(registry, rec, cal, folder)
    tmp_path: list[str] = []

    def _render(cert: CertificateRecord, _rec: CalibrationRecord) -> str:
        tmp_path.append(render(folder, cal, lang, issue_for(cert, a)))
        return _sha_file(tmp_path[-1])

    try:
        cert = registry.reissue(rec.sha256, by, reason, _render)
    except BaseException:
        for t in tmp_path:
            Path(t).unlink(missing_ok=True)
        raise
    final = folder.file(CERTIFICATE)
    if final.exists() and cert.supersedes:
        kept = folder.file(f"certificate-{cert.supersedes}-superseded.pdf")
        if not kept.exists():
            os.replace(final, kept)  # the withdrawn certificate is kept, never overwritten
    os.replace(tmp_path[-1], final)
    return Outcome(
        registry.calibration(rec.sha256) or rec,
        cert,
        True,
        "review_reissued",
        {"label": cert.label, "old": cert.supersedes, "reason": reason},
    )


def cmd_review(args) -> int:
    actions = [n for n in ("approve", "reject", "reissue") if getattr(args, n)]
    if len(actions) != 1:
        raise RegistryError.said("review_one_action")
    with Registry(args.registry) as registry:
        if args.approve:
            out = approve(registry, args.outdir, args.by, args.comment, args.lang)
            print(out.certificate.label if out.certificate else "")
            if out.code:
                print(f"inclical review: {out.text(args.lang)}", file=sys.stderr)
        elif args.reject:
            if not args.comment:
                raise RegistryError.said("review_needs_comment")
            out = reject(registry, args.outdir, args.by, args.comment)
            print(out.text(args.lang))
        else:
            if not args.reason:
                raise RegistryError.said("review_needs_reason")
            out = reissue(registry, args.outdir, args.by, args.reason, args.lang)
            print(out.certificate.label if out.certificate else "")
            print(f"inclical review: {out.text(args.lang)}", file=sys.stderr)
    return 0


# -- registry list / show / sync -------------------------------------------------------------


def show_json(registry: Registry, serial: str) -> dict:
    """`registry show SERIAL --json`: the probe's calibrations oldest first, with coefficients,
    verification errors, changes since the previous one and drift flags."""
    cals = [c for c in registry.calibrations(serial=serial)]
    if not cals:
        raise RegistryError.said("no_probe", where=registry.where, serial=repr(serial))
    out = []
    by_model: dict[str, list[CalibrationRecord]] = {}
    for c in cals:
        by_model.setdefault(c.model, []).append(c)
    hist: dict[str, dict] = {}
    for model, recs in by_model.items():
        kept = [r for r in recs if r.status != "rejected"]
        for r, h in zip(kept, drift.history([r.calibration() for r in kept], model), strict=True):
            hist[r.sha256] = h
    for c in cals:
        h = hist.get(c.sha256, {})
        cal = c.calibration()
        state, where = integrity(c)
        out.append(
            {
                **c.row_json(),
                "coefficients": drift.coefficients(cal),
                "verification": drift.max_abs_errors(cal.verification),
                "changes": h.get("changes", {}),
                "drift_flags": _merge_flags(h.get("flags", []), c.drift_flags or []),
                "as_found": c.as_found,
                "certificates": [x.to_json() for x in c.certificates],
                "decisions": [d.to_json() for d in registry.decisions(c.sha256)],
                "files": {"state": state, "file": where},
            }
        )
    return {"serial": serial, "models": sorted(by_model), "calibrations": out}


def _merge_flags(a: list, b: list) -> list:
    seen, out = set(), []
    for f in list(a) + list(b):
        if f["quantity"] not in seen:
            seen.add(f["quantity"])
            out.append(f)
    return out


def cmd_registry(args) -> int:
    lang = getattr(args, "lang", "en")

    def say(code: str, **params) -> str:
        return messages.text(code, params, lang)

    # the status column as wide as its longest word in this language
    sw = max(10, *(len(messages.word(x, lang)) for x in ("pending", "approved", "rejected", "superseded")))

    if args.registry_command == "sync":
        with Registry(args.registry) as registry:
            for outdir in args.outdirs:
                folder = CalibrationFolder(outdir)
                done = sync(registry, folder)
                if done is None:
                    rec, new, _ = register_folder(registry, folder)
                else:
                    rec, new, _ = done
                what = say("registered_pending" if new else "registered_already")
                print(
                    say(
                        "synced", folder=outdir, what=what, where=registry.where, sha=rec.sha256[:12], status=rec.status
                    )
                )
        return 0
    with Registry(args.registry) as registry:
        if args.registry_command == "list":
            rows = registry.list_rows(serial=args.serial, status=args.status)
            if args.json:
                print(json.dumps(rows, ensure_ascii=False, indent=1))
            else:
                head = say("list_columns").split("|")
                print(f"{head[0]:<10} {head[1]:<8} {head[2]:<{sw}} {head[3]:<11} {head[4]:<20} {head[5]:<20} {head[6]}")
                for r in rows:
                    print(
                        f"{r['serial']:<10} {r['model']:<8} {messages.word(r['status'], lang):<{sw}} "
                        f"{r['certificate'] or say('none'):<11} "
                        f"{r['created_utc']:<20} {r['operator'][:20]:<20} {r['calibration_sha256'][:12]}"
                    )
            return 0
        doc = show_json(registry, args.serial)
    if args.json:
        print(json.dumps(doc, ensure_ascii=False, indent=1))
        return 0
    print(say("show_probe", serial=doc["serial"], models=", ".join(doc["models"]), n=len(doc["calibrations"])))
    for c in doc["calibrations"]:
        flags = "; ".join(messages.quantity_name(f["quantity"], lang) for f in c["drift_flags"]) or say("none")
        row = say(
            "show_row",
            zenith=_deg(c["verification"]["zenith_deg"], lang),
            azimuth=_deg(c["verification"]["azimuth_deg"], lang),
            flags=flags,
            files=c["files"]["state"],
        )
        status = messages.word(c["status"], lang)
        print(f"  {c['created_utc']}  {status:<{sw}} {c['certificate'] or say('none'):<11} {row}")
    return 0


def _deg(x: float | None, lang: str = "en") -> str:
    """A verification error in degrees; "none" where the calibration has no verification."""
    return messages.text("none", {}, lang) if x is None else f"{x:.3f}°"


__all__ = [
    "issue_for",
    "register_after_solve",
    "approve",
    "reject",
    "reissue",
    "cmd_review",
    "cmd_registry",
    "show_json",
]
