"""Solve a session file once, then export exactly that result: the one way a calibration
leaves the program, shared by `inclical solve`, the workstation and the headless replay.

`solve_file` reads the session's bytes once, hashes and parses those same bytes, and
solves; the `Solved` it returns is what the operator reviews on the results page.
`export(solved, folder, lang)` writes that calibration — never a new solve — as
calibration.json and, when it was accepted, certificate.pdf.

Two solves of the same file give the same calibration.json byte for byte: its
`created_utc` is the time of the session's newest capture (the data the calibration is
made of), not the wall clock of the solve.
"""

from __future__ import annotations

import hashlib
import json
import logging
import os
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from . import SOFTWARE_NAME, __version__
from .core.calibration import Calibration
from .core.calibration_schema import FORMAT as CAL_FORMAT
from .core.calibration_schema import VERSION as CAL_VERSION
from .core.errors import SessionError, SolveError
from .core.fileio import OutputError, StagedFile, describe_os_error, dumps_strict, signals_deferred
from .core.results import Notice
from .core.session import Session, read_session_and_sha256
from .core.validate import null_nonfinite

log = logging.getLogger(__name__)

Progress = Callable[[float, str], None]
Cancel = Callable[[], bool]
# (session, progress, cancel) -> Calibration; raises SolveError, SolveCancelled
SolveFn = Callable[[Session, Progress | None, Cancel | None], Calibration]

CALIBRATION_FILE = "calibration.json"
#: The keys formats.md says calibration.json always holds that a stopped solve cannot fill.
UNFITTED_NULL_KEYS = ("method", "accelerometer", "magnetometer", "azimuth_offset_deg", "fit", "uncertainty")
CERTIFICATE_FILE = "certificate.pdf"


@dataclass(frozen=True)
class Solved:
    """A solve and what it was solved from: the calibration, or the gate that stopped it."""

    calibration: Calibration | None  # None when `failure` stopped the solve
    failure: SolveError | None
    session_file: str
    session_sha256: str
    probe: dict

    @property
    def accepted(self) -> bool:
        return self.calibration is not None and self.calibration.accepted

    def document(self) -> dict:
        """calibration.json as it is written."""
        if self.calibration is not None:
            doc = self.calibration.to_json()
        else:
            from .core.solver.gates import tolerances  # late, like the solver (start-up time)

            e = self.failure
            assert e is not None
            doc = {
                "format": CAL_FORMAT,
                "version": CAL_VERSION,
                "accepted": False,
                "gate_failures": e.failures(),  # SensorFault: one per finding
                "probe": self.probe,
                # formats.md: calibration.json always holds these; a solve stopped before
                # the fit has none of them, said by null (an empty list for verification)
                **{key: None for key in UNFITTED_NULL_KEYS},
                "verification": [],
                "software": {"name": SOFTWARE_NAME, "version": __version__},
                "tolerances": tolerances(),
            }
        doc["session_sha256"] = self.session_sha256
        doc.setdefault("session", {})["file"] = Path(self.session_file).name
        return doc


def core_solve(solver: str = "hybrid", file: str = "<session>") -> SolveFn:
    """The core solver with its options, in the shape `solve_file` calls (`file` names the
    session in the solver's messages)."""

    def run(session: Session, progress: Progress | None, cancel: Cancel | None) -> Calibration:
        from .core.solver import SolveOptions, solve  # imported late: the GUI starts without scipy.optimize

        return solve(session, SolveOptions(solver=solver), progress, cancel, file=file)

    return run


def solve_file(
    path: str | os.PathLike,
    solve_fn: SolveFn | None = None,
    progress: Progress | None = None,
    cancel: Cancel | None = None,
) -> Solved:
    """Read, hash and solve a session file. Unreadable input raises SessionError; a quality
    gate that stops the solve comes back as `failure`; SolveCancelled passes through."""
    file = os.fspath(path)
    session, sha = read_session_and_sha256(file)
    fn = solve_fn or core_solve(file=file)
    try:
        cal = fn(session, progress, cancel)
    except SolveError as e:
        # not the program's warning but the data's verdict: each view tells the operator in
        # the operator's language (the log dock shows warnings, and logs are English)
        log.info("%s: not accepted: %s: %s", file, e.gate, e.message)
        return Solved(None, e, file, sha, dict(session.probe))
    cal.session_sha256 = sha  # created_utc is the session's data time already (core solve)
    return Solved(cal, None, file, sha, dict(session.probe))


def _writable_dir(outdir: Path) -> None:
    try:
        outdir.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise SessionError.coded(str(outdir), "", "output_cannot_create", reason=describe_os_error(e)) from None
    if not os.access(outdir, os.W_OK):
        raise SessionError.coded(str(outdir), "", "output_not_writable")


def export(solved: Solved, folder: str | os.PathLike, lang: str = "en", replace: bool = False) -> int:
    """Write calibration.json (and certificate.pdf when accepted); 0 accepted, 3 not.

    What the folder holds from another session is kept unless `replace` (check_replaceable);
    the files are written as `write_outputs` says (staged, checked, renamed together).
    """
    outdir = Path(folder)
    doc, nulled = null_nonfinite(solved.document())
    if nulled:  # strict JSON out: a value that could not be estimated is null, and said so
        log.warning(
            "%s: values that could not be estimated written as null: %s", solved.session_file, ", ".join(nulled)
        )
        note = Notice.of("not_estimable", fields=nulled)
        doc.setdefault("warnings", []).append(note.text("en"))
        doc.setdefault("warning_codes", []).append(note.to_json())
    check_replaceable(outdir, solved.session_sha256, replace)
    _writable_dir(outdir)
    code = write_outputs(doc, outdir, lang, solved.session_file)
    log.info(
        "%s: %s",
        outdir,
        "calibration and certificate written" if code == 0 else "calibration not accepted, no certificate",
    )
    return code


#: A calibration.json larger than this is not one of ours (ours are well under a megabyte).
MAX_CALIBRATION_BYTES = 64 << 20


def check_replaceable(outdir: Path, session_sha256: str, replace: bool = False) -> None:
    """Refuse (OutputError) to replace what OUT holds unless it is this same session's result.

    Solving a session again into its own folder makes the same files again; a calibration
    of another session (another run, another probe) is kept unless `replace` is asked for,
    and a calibration.json that is not ours is kept whatever is asked.
    """
    cal, cert = outdir / CALIBRATION_FILE, outdir / CERTIFICATE_FILE
    ses = outdir / "session.json"  # the registry keeps the solved session there (app.registry.folder)
    if os.path.lexists(ses) and not replace and _sha256_of(ses) != session_sha256:
        raise OutputError.coded(ses, "output_other_session")
    if os.path.lexists(cal):
        try:
            old = json.loads(cal.read_bytes()) if cal.stat().st_size <= MAX_CALIBRATION_BYTES else None
        except (OSError, ValueError):
            old = None
        if not (isinstance(old, dict) and old.get("format") == CAL_FORMAT):
            raise OutputError.coded(cal, "output_not_ours")
        if old.get("session_sha256") != session_sha256 and not replace:
            raise OutputError.coded(cal, "output_other_calibration")
    elif os.path.lexists(cert) and not replace:
        raise OutputError.coded(cert, "output_lone_certificate")


def _sha256_of(path: Path) -> str:
    h = hashlib.sha256()
    try:
        with open(path, "rb") as f:
            for chunk in iter(lambda: f.read(1 << 20), b""):
                h.update(chunk)
    except OSError:
        return ""
    return h.hexdigest()


def write_outputs(doc: dict, outdir: Path, lang: str = "en", session_file: str | None = None) -> int:
    """OUT/calibration.json, and OUT/certificate.pdf when accepted; returns 0 or 3.

    Both are made in temporary files first (the certificate rendered and checked), so a
    failure before the renames leaves the previous pair. The renames go: remove the old
    certificate, calibration, new certificate, with SIGTERM and Ctrl-C held back meanwhile,
    so a signal leaves the old pair or the new one. Only a kill -9 or a power cut in those
    microseconds can leave a calibration without a certificate (run again) — never a
    certificate beside a calibration it does not certify. The certificate embeds the exact
    bytes of this calibration.json and of `session_file`.
    """
    cal_file = outdir / CALIBRATION_FILE
    cert = outdir / CERTIFICATE_FILE
    text = dumps_strict(doc, cal_file, indent=1)
    staged: list[StagedFile] = []
    try:
        cal = StagedFile(cal_file)
        staged.append(cal)
        cal.write_bytes(text.encode("utf-8"))
        if doc.get("accepted"):
            from .report.certificate import stage_certificate

            files = {CALIBRATION_FILE: text.encode("utf-8")}
            if session_file and Path(session_file).is_file():
                files[Path(session_file).name] = Path(session_file).read_bytes()
            # the certificate states what calibration.json says: its bytes, read by the one codec
            written = Calibration.from_json(json.loads(text), str(cal_file))
            staged.append(stage_certificate(written, cert, lang, attachments=files, source=str(cal_file)))
        with signals_deferred():
            try:
                cert.unlink()
            except FileNotFoundError:
                pass
            except OSError as e:
                raise SessionError.coded(
                    str(cert), "", "cannot_remove_certificate", reason=describe_os_error(e)
                ) from None
            for f in staged:
                f.commit()
    finally:
        for f in staged:
            f.discard()
    return 0 if doc.get("accepted") else 3
