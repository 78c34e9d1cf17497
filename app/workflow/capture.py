"""The capture session: the plan, the session file, where the operator is, capture and redo.

Qt-free and clock-free: the caller hands over the still window and its position check, so
the rules are tested with plain pytest. The session file is rewritten after every capture,
so a killed program loses nothing and reopening the file resumes at the first missing
position. A redo keeps the superseded capture in the session (`superseded`): nothing
captured is thrown away. Every capture bumps `revision`; a calibration solved at an older
revision is stale.
"""

from __future__ import annotations

import datetime as _dt
import logging
import os
from pathlib import Path
from typing import Any

import numpy as np

from ..core import messages
from ..core.errors import SessionError
from ..core.fileio import OutputError
from ..core.plan import STAGE_ACCEL, STAGE_MAG, STAGE_VERIFY, PlannedPosition, full_plan, reference_azimuth
from ..core.session import COLUMNS, Position, Session, SessionWriter, read_session
from ..probe.stability import PositionCheck
from .details import SessionDetails
from .text import translate

log = logging.getLogger(__name__)

CALIBRATION_STAGES = (STAGE_ACCEL, STAGE_MAG)
ALL_STAGES = (STAGE_ACCEL, STAGE_MAG, STAGE_VERIFY)
# column of the frame time in a session's samples (ax … fz, temp_c, t)
T_COLUMN = COLUMNS.index("t_s")


class CaptureRefused(Exception):
    """Capture is not possible now; the message says why (translated)."""


class CaptureNotSaved(CaptureRefused):
    """The session file could not be written: the capture is not counted (message translated)."""


def refuse_existing_session(path: Path, lang: str = "en") -> None:
    """A new session never replaces a file: ours with captures, ours unreadable, or not ours
    (why it cannot be read is worded in `lang`, as the sentence around it)."""
    if not path.exists():
        return
    if path.is_dir():
        raise SessionError(str(path), "", translate("Workflow", "is a folder; choose a file name"))
    try:
        old = read_session(path)
    except SessionError as e:
        raise SessionError(
            str(path),
            "",
            translate(
                "Workflow",
                "exists and is not a session this program can resume ({0}); it is kept as it is — "
                "choose another file name",
            ).format(_problem(e, lang)),
        ) from None
    if old.positions:
        raise SessionError(
            str(path),
            "",
            translate(
                "Workflow", "already holds {0} captured positions; open it to resume or choose another file"
            ).format(len(old.positions)),
        )


def _problem(e: SessionError, lang: str) -> str:
    """What is wrong with a file, without its name, in `lang` ("positions[3].id: …")."""
    where = messages.location(e.path, lang)
    what = messages.text(e.code, e.params, lang) if e.code else e.problem
    return f"{where}: {what}" if where else what


def utc_now() -> _dt.datetime:
    return _dt.datetime.now(_dt.UTC)


def iso_utc(t: _dt.datetime) -> str:
    return t.strftime("%Y-%m-%dT%H:%M:%SZ")


def parse_utc(text: str) -> _dt.datetime | None:
    try:
        return _dt.datetime.strptime(text, "%Y-%m-%dT%H:%M:%SZ").replace(tzinfo=_dt.UTC)
    except (TypeError, ValueError):
        return None


class CaptureSession:
    """The positions of one session and the operator's place among them."""

    def __init__(self, lang: str = "en") -> None:
        self.lang = lang  # the language of what the core words (core/messages.py) in the refusals
        self.details = SessionDetails()
        self.session: Session | None = None
        self.path: Path | None = None
        self._writer: SessionWriter | None = None
        self.plan: list[PlannedPosition] = full_plan()
        self.index = 0
        self.quadrant_zenith: float | None = None
        self.suspects: dict[str, list[str]] = {}
        self.revision = 0
        self._redo_queue: list[str] = []

    # ------------------------------------------------------------------ files
    def new(self, details: SessionDetails, path: str | os.PathLike, *, started_utc: str | None = None) -> None:
        """Start a new session file (refuses to overwrite one that holds captures)."""
        problems = details.problems()
        if problems:
            raise SessionError(str(path), "", " ".join(problems))
        path = Path(path)
        refuse_existing_session(path, self.lang)
        session = Session(
            probe={"model": details.probe_model.strip(), "serial": details.probe_serial.strip()},
            operator=details.operator.strip(),
            site=details.site(),
            started_utc=started_utc or iso_utc(utc_now()),
            columns=list(COLUMNS),
            extra={"plan": {"stage1_limb_deg": details.stage1_limb_deg, "verification": details.verification}},
        )
        self._use(session, path, details)
        log.info("new session %s", path)

    def close(self) -> None:
        """Let go of the session file (its lock); the file stays as last written."""
        if self._writer is not None:
            self._writer.close()
            self._writer = None

    def open(self, path: str | os.PathLike) -> None:
        """Reopen a session file; the place is its first missing position."""
        session = read_session(path)
        self._use(session, Path(path), SessionDetails.from_session(session))
        log.info("resumed %s: %d of %d positions", path, self.captured_count(), len(self.plan))

    def _use(self, session: Session, path: Path, details: SessionDetails) -> None:
        if self.path is not None and os.path.abspath(self.path) == os.path.abspath(path):
            self.close()  # reopening our own file: our lock must not refuse us
        writer = SessionWriter(session, path, lock=True)  # SessionLocked if another workstation has it
        self.close()
        self._writer = writer
        self.details = details
        self.plan = full_plan(verification=details.verification, stage1_limb_deg=details.stage1_limb_deg)
        self.session = session
        self.path = path
        self.suspects = {}
        self._redo_queue = []
        self.quadrant_zenith = None
        self.revision += 1
        missing = self.missing()
        self.index = self.position_index(missing[0]) if missing else len(self.plan) - 1

    # -------------------------------------------------------------- positions
    @property
    def current(self) -> PlannedPosition | None:
        return self.plan[self.index] if 0 <= self.index < len(self.plan) else None

    def position_index(self, pid: str) -> int:
        for k, p in enumerate(self.plan):
            if p.id == pid:
                return k
        raise KeyError(pid)

    def planned(self, pid: str) -> PlannedPosition:
        return self.plan[self.position_index(pid)]

    def captured_count(self) -> int:
        s = self.session
        return 0 if s is None else sum(1 for p in self.plan if s.position(p.id) is not None)

    def missing(self, stages: tuple[str, ...] = ALL_STAGES) -> list[str]:
        s = self.session
        return [p.id for p in self.plan if p.stage in stages and (s is None or s.position(p.id) is None)]

    def calibration_complete(self) -> bool:
        return self.session is not None and not self.missing(CALIBRATION_STAGES)

    def require_complete(self) -> None:
        if not self.calibration_complete():
            raise CaptureRefused(
                translate("Workflow", "Positions still missing: {0}.").format(
                    ", ".join(self.missing(CALIBRATION_STAGES))
                )
            )

    def status(self, pid: str) -> str:
        """missing, done, redone or suspect (from the last solve)."""
        pos = self.session.position(pid) if self.session else None
        if pos is None:
            return "missing"
        if pid in self.suspects:
            return "suspect"
        return "redone" if pos.extra.get("redo_count", 0) else "done"

    def goto(self, pid: str) -> None:
        """Make a position the current one (to capture it, or to redo it)."""
        if self.session is None:
            raise CaptureRefused(translate("Workflow", "Enter the session details first."))
        self.index = self.position_index(pid)
        self.quadrant_zenith = None

    def queue_redo(self, pids: list[str]) -> str | None:
        """Recapture these positions in turn; returns the first (now current), None if none."""
        if not pids:
            return None
        self._redo_queue = list(pids[1:])
        self.goto(pids[0])
        return pids[0]

    def set_quadrant(self, zenith_deg: float | None) -> None:
        if zenith_deg is not None and not 0.0 <= zenith_deg <= 180.0:
            raise CaptureRefused(translate("Workflow", "The quadrant zenith must be between 0° and 180°."))
        self.quadrant_zenith = zenith_deg

    def blockers(self) -> list[str]:
        """What the session itself still needs before a capture (empty when nothing)."""
        p = self.current
        if p is None or self.session is None:
            return [translate("Workflow", "No position to capture.")]
        if p.stage == STAGE_VERIFY and self.quadrant_zenith is None:
            return [translate("Workflow", "Enter the zenith read on the quadrant.")]
        return []

    # ---------------------------------------------------------------- capture
    def capture(
        self,
        samples: np.ndarray,
        check: PositionCheck,
        override_reason: str | None = None,
        *,
        reference: dict | None = None,
        auto: bool = False,
        replayed: bool = False,
        captured_utc: str | None = None,
    ) -> Position:
        """Store the current position's window (n, 8) and save the session file.

        A failed check refuses the capture unless `override_reason` is given (stored with the
        position); `replayed` takes a recorded decision as given. `reference` (from a
        recording's capture event) replaces the plan's limb reading.
        """
        p = self.current
        if p is None or self.session is None or self._writer is None:
            raise CaptureRefused(translate("Workflow", "No position to capture."))
        reason = (override_reason or "").strip()
        if not check.ok and not reason and not replayed:
            raise CaptureRefused(translate("Workflow", "Capture refused; override with a reason."))
        ref: dict[str, Any] = {"azimuth_deg": reference_azimuth(p), "zenith_deg": None}
        if p.stage == STAGE_VERIFY:
            ref["zenith_deg"] = self.quadrant_zenith
        if reference:
            ref.update(reference)
        extra: dict[str, Any] = {"captured_utc": captured_utc or iso_utc(utc_now()), "check": check.to_json()}
        if auto:
            extra["auto_capture"] = True
        if replayed:
            extra["replayed"] = True
        if not check.ok and reason:
            extra["override_reason"] = reason
        old = self.session.position(p.id)
        if old is not None:
            extra["redo_count"] = int(old.extra.get("redo_count", 0)) + 1
        pos = Position(
            id=p.id,
            stage=p.stage,
            nominal=p.nominal,
            reference=ref,
            samples=np.array(samples, float),
            plane=p.plane,
            step=p.step,
            extra=extra,
        )
        try:  # on disk first; the session in memory changes only when the file did
            self._writer.put(pos, superseded=None if old is None else old.to_json(self.session.columns))
        except OutputError as e:
            log.error("capture of %s not saved: %s", p.id, e)
            raise CaptureNotSaved(
                translate("Workflow", "{0} was NOT captured: the session file could not be written ({1}).").format(
                    p.id, messages.error_text(e, self.lang)
                )
            ) from e
        self.revision += 1
        self.suspects.pop(p.id, None)
        log.info("captured %s (%d frames) into %s", p.id, len(pos.samples), self.path)
        return pos

    def next_after_capture(self, after_solve: bool) -> str | None:
        """Where to go after a capture: a position id, or None for the solve page."""
        if self._redo_queue:
            return self._redo_queue.pop(0)
        if after_solve and self.calibration_complete():
            return None  # a redo after a solve: back to the solve page once the set is whole
        missing = self.missing()
        after = [pid for pid in missing if self.position_index(pid) > self.index]
        if after:
            return after[0]
        return missing[0] if missing else None
