"""The calibration the bench checks use before the operator's solve (issue 7 point 1).

Once every stage-1 position is captured, a preliminary calibration is solved from them
(app.core.solver.preliminary: the plane conditions, the magnetometers from the same 24
attitudes); once every calibration position is, the full one. Either is solved again
when the captured set changes (a redo), in the wizard's worker (synchronously in the
headless replay), from the session file. The live readout and the position checks use
it; a stage-1 position it names as slipped is marked for a redo at once. Before that, each
stage-1 plane's rough fit (app.core.plane_fit) judges the plane's next positions and names
a captured one that lies out of the plane. It belongs to one
session (one probe): opening another forgets it, and a job solved for a session no longer
open is thrown away, so a probe is never checked against another probe's calibration. Qt-free.
"""

from __future__ import annotations

import hashlib
import logging
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from ..core import messages
from ..core.plan import STAGE_ACCEL, STAGE_MAG, PlannedPosition, calibration_plan
from ..core.plane_fit import PlaneFit, fit_plane
from ..core.session import Session, read_session
from .text import translate

log = logging.getLogger(__name__)

PRELIMINARY, FULL = "preliminary", "full"
# a job's result: (kind, calibration, capture revision, the session it was solved for, the
# digest of the captures it was solved from)
BenchResult = tuple[str, Any, int, int, str]
JobFn = Callable[[Callable[[float, str], None], Callable[[], bool]], BenchResult]


def _core_solve(session: Session, progress: Callable[[float, str], None], cancel: Callable[[], bool]) -> Any:
    from ..core.solver import solve  # late: the wizard starts without scipy.optimize

    return solve(session, None, progress, cancel)


class BenchCalibration:
    """Which bench calibration the captured positions call for, and the latest one solved."""

    def __init__(self) -> None:
        self.calibration: Any = None
        self.basis = ""  # PRELIMINARY or FULL once solved
        self.synchronous = False  # solve in line (headless replay) instead of a worker
        self._started = -1  # the capture revision of the job under way
        self._revision = -1  # the capture revision of `calibration`
        self._suspects: dict[str, list[str]] = {}
        self._session = 0  # which session (counted by reset) the state is of
        self._solved_from = ""  # digest of the captures `calibration` is solved from
        self._planes: dict[tuple[int, int, str], PlaneFit | None] = {}  # (revision, plane, left out)

    def reset(self) -> None:
        """A session was opened (or closed): forget the previous one's calibration."""
        self.calibration, self.basis = None, ""
        self._started = self._revision = -1
        self._suspects = {}
        self._planes = {}
        self._solved_from = ""
        self._session += 1

    def plane_fit(self, session: Session | None, p: PlannedPosition, revision: int) -> PlaneFit | None:
        """The rough fit of p's stage-1 plane from its other captured positions (None outside
        stage 1, or while too few of them agree on a plane)."""
        if session is None or p.stage != STAGE_ACCEL or p.plane is None:
            return None
        key = (revision, p.plane, p.id)
        if key not in self._planes:
            if len(self._planes) > 64:
                self._planes = {}
            ids, raw = _plane_readings(session, p.plane, leave_out=p.id)
            self._planes[key] = fit_plane(raw) if len(ids) else None
        return self._planes[key]

    def plane_outliers(self, session: Session, plane: int) -> dict[str, float]:
        """Captured positions of a stage-1 plane that lie out of its rough fit: id → degrees."""
        ids, raw = _plane_readings(session, plane)
        fit = fit_plane(raw) if len(ids) else None
        if fit is None:
            return {}
        off = fit.off_plane_deg(raw)
        return {pid: float(off[k]) for k, pid in enumerate(ids) if k not in fit.agreeing}

    def due(
        self, session: Session | None, path: Path | None, revision: int, solve_fn: Callable[..., Any] | None = None
    ) -> JobFn | None:
        """The job to run now, or None (nothing new captured, or stage 1 not yet whole)."""
        if session is None or path is None or revision in (self._started, self._revision):
            return None
        captured = {p.id for p in session.positions}
        plan = calibration_plan()
        if not all(p.id in captured for p in plan if p.stage == STAGE_ACCEL):
            return None
        kind = FULL if all(p.id in captured for p in plan) else PRELIMINARY
        solved_from = _digest(session, (STAGE_ACCEL,) if kind == PRELIMINARY else (STAGE_ACCEL, STAGE_MAG))
        if kind == self.basis and solved_from == self._solved_from:
            # a capture the calibration is not solved from (stage 2 for the preliminary one,
            # verification for the full one): it stands
            self._revision = revision
            return None
        full = solve_fn or _core_solve
        of_session = self._session

        def job(progress: Callable[[float, str], None], cancel: Callable[[], bool]) -> BenchResult:
            s = read_session(path)
            if kind == PRELIMINARY:
                from ..core.solver.preliminary import solve_preliminary

                return kind, solve_preliminary(s, cancel, str(path)), revision, of_session, solved_from
            return kind, full(s, progress, cancel), revision, of_session, solved_from

        return job

    def started(self, revision: int) -> None:
        self._started = revision

    def forget_start(self) -> None:
        """The job was cancelled: the next capture (or frame) starts it again."""
        self._started = -1

    def accept(self, result: BenchResult, lang: str = "en") -> list[str]:
        """Take a solved bench calibration; returns what the operator is told (in `lang`)."""
        kind, cal, revision, of_session, solved_from = result
        if of_session != self._session:
            log.info("bench calibration (%s) dropped: solved for a session no longer open", kind)
            return []
        self._started = -1
        if revision < self._revision:
            return []
        self.calibration, self.basis, self._revision, self._solved_from = cal, kind, revision, solved_from
        self._suspects = {}
        lines = [
            translate("Workflow", "Preliminary calibration from stage 1: the checks use it from now on.")
            if kind == PRELIMINARY
            else translate("Workflow", "Calibration from all 48 positions: the verification checks use it.")
        ]
        for f in getattr(cal, "gate_failures", ()) or ():
            if f.gate == "misplaced position":
                for pid in f.positions:
                    self._suspects.setdefault(pid, []).append(f"{messages.gate_name(f.gate, lang)}: {f.text(lang)}")
                lines.append(translate("Workflow", "Bench check: {0}").format(f.text(lang)))
        log.info(
            "bench calibration (%s) at capture revision %d: %d position(s) named", kind, revision, len(self._suspects)
        )
        return lines

    def suspects(self) -> dict[str, list[str]]:
        """Positions the latest bench calibration names as slipped (to redo)."""
        return dict(self._suspects)


def _plane_readings(session: Session, plane: int, leave_out: str = "") -> tuple[list[str], np.ndarray]:
    """Ids and mean raw accelerometer readings (n, 3) of a stage-1 plane's captured positions."""
    pos = [q for q in session.positions if q.stage == STAGE_ACCEL and q.plane == plane and q.id != leave_out]
    raw = np.array([q.mean(session.columns)[:3] for q in pos], float).reshape(-1, 3)
    return [q.id for q in pos], raw


def _digest(session: Session, stages: tuple[str, ...]) -> str:
    """What a bench calibration is solved from: the ids and samples of those stages' captures."""
    h = hashlib.sha256()
    for q in session.positions:
        if q.stage in stages:
            h.update(q.id.encode())
            h.update(np.ascontiguousarray(q.samples, float).tobytes())
    return h.hexdigest()
