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

import json
import logging
import os
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from . import SOFTWARE_NAME, __version__
from .core.calibration import FORMAT as CAL_FORMAT
from .core.calibration import VERSION as CAL_VERSION
from .core.errors import SessionError, SolveError
from .core.session import Session, atomic_write_text, read_session_and_sha256

log = logging.getLogger(__name__)

Progress = Callable[[float, str], None]
Cancel = Callable[[], bool]
# (session, progress, cancel) -> Calibration; raises SolveError, SolveCancelled
SolveFn = Callable[[Session, Progress | None, Cancel | None], Any]

CALIBRATION_FILE = "calibration.json"
CERTIFICATE_FILE = "certificate.pdf"


@dataclass(frozen=True)
class Solved:
    """A solve and what it was solved from: the calibration, or the gate that stopped it."""

    calibration: Any                 # Calibration, or None when `failure` stopped the solve
    failure: SolveError | None
    session_file: str
    session_sha256: str
    probe: dict

    @property
    def accepted(self) -> bool:
        return self.calibration is not None and bool(getattr(self.calibration, "accepted", True))

    def document(self) -> dict:
        """calibration.json as it is written."""
        if self.calibration is not None:
            doc = self.calibration.to_json()
        else:
            from .core.solver.gates import tolerances  # late, like the solver (start-up time)

            e = self.failure
            assert e is not None
            doc = {"format": CAL_FORMAT, "version": CAL_VERSION, "accepted": False,
                   "gate_failures": [{"gate": e.gate, "message": e.message, "positions": e.positions}],
                   "probe": self.probe, "software": {"name": SOFTWARE_NAME, "version": __version__},
                   "tolerances": tolerances()}
        doc["session_sha256"] = self.session_sha256
        doc.setdefault("session", {})["file"] = Path(self.session_file).name
        return doc


def data_time(session: Session) -> str:
    """The UTC time of the session's newest capture (its start when no capture says)."""
    times = [str(p.extra["captured_utc"]) for p in session.positions if p.extra.get("captured_utc")]
    return max(times) if times else session.started_utc


def core_solve(solver: str = "hybrid", file: str = "<session>") -> SolveFn:
    """The core solver with its options, in the shape `solve_file` calls (`file` names the
    session in the solver's messages)."""
    def run(session: Session, progress: Progress | None, cancel: Cancel | None) -> Any:
        from .core.solver import SolveOptions, solve  # imported late: the GUI starts without scipy.optimize
        return solve(session, SolveOptions(solver=solver), progress, cancel, file=file)
    return run


def solve_file(path: str | os.PathLike, solve_fn: SolveFn | None = None, progress: Progress | None = None,
               cancel: Cancel | None = None) -> Solved:
    """Read, hash and solve a session file. Unreadable input raises SessionError; a quality
    gate that stops the solve comes back as `failure`; SolveCancelled passes through."""
    file = os.fspath(path)
    session, sha = read_session_and_sha256(file)
    fn = solve_fn or core_solve(file=file)
    try:
        cal = fn(session, progress, cancel)
    except SolveError as e:
        log.warning("%s: not accepted: %s: %s", file, e.gate, e.message)
        return Solved(None, e, file, sha, dict(session.probe))
    if hasattr(cal, "created_utc"):
        cal.created_utc = data_time(session)
    if hasattr(cal, "session_sha256"):
        cal.session_sha256 = sha
    return Solved(cal, None, file, sha, dict(session.probe))


def _writable_dir(outdir: Path) -> None:
    try:
        outdir.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise SessionError(str(outdir), "", f"cannot create the output folder: {e.strerror}") from None
    if not os.access(outdir, os.W_OK):
        raise SessionError(str(outdir), "", "the output folder is not writable")


def export(solved: Solved, folder: str | os.PathLike, lang: str = "en") -> int:
    """Write calibration.json (and certificate.pdf when accepted); 0 accepted, 3 not."""
    outdir = Path(folder)
    doc = solved.document()
    _writable_dir(outdir)
    atomic_write_text(outdir / CALIBRATION_FILE, json.dumps(doc, ensure_ascii=False, indent=1))
    cert = outdir / CERTIFICATE_FILE
    if not doc["accepted"]:
        if cert.exists():
            cert.unlink()  # a certificate must never sit beside a calibration it does not certify
        log.info("%s: calibration not accepted, no certificate", outdir)
        return 3
    from .report.certificate import write_certificate

    files = {CALIBRATION_FILE: (outdir / CALIBRATION_FILE).read_bytes()}
    if Path(solved.session_file).is_file():
        files[Path(solved.session_file).name] = Path(solved.session_file).read_bytes()
    write_certificate(doc, cert, lang, attachments=files)
    log.info("%s: calibration and certificate written", outdir)
    return 0
