"""The wizard's step machine: connection → details → positions → solve → results → export.

A QObject with no widgets, thin over its parts: the link monitor (app.workflow.link) polls
the probe, the still detector (stillness) judges the stream, the capture session (capture,
Qt-free) holds the plan and the session file, the job runner (jobs) solves and exports in
the background. The controller decides which step the operator is on and turns the parts'
events into the signals the GUI and the headless replay listen to.

The results page shows `solved`; the export writes exactly that (app.export). Any capture
after a solve makes the results stale: the results page says so and the export is refused
until the session is solved again.
"""

from __future__ import annotations

import datetime as _dt
import enum
import logging
import os
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
from PySide6.QtCore import QCoreApplication, QObject, Signal

from ..core import messages
from ..core.calibration import Calibration
from ..core.errors import SolveError
from ..core.plan import STAGE_ACCEL, PlannedPosition
from ..core.session import Position, Session
from ..export import Solved, export, solve_file
from ..probe.frames import Frame, LinkState
from ..probe.stability import PositionCheck
from .bench import BenchCalibration
from .capture import T_COLUMN, CaptureNotSaved, CaptureRefused, CaptureSession, parse_utc, utc_now
from .checks import bench_check, window_temperature
from .details import SessionDetails
from .geomag import SiteField, site_field
from .jobs import JobRunner
from .link import LinkMonitor, link_state_text
from .live import LiveReadout, RingBuffer
from .stillness import StillConfig, StillnessDetector, check_warning
from .worker import STOP_WAIT_S

log = logging.getLogger(__name__)

# ring buffer row: t, ax … fz, |a|, |f|
PLOT_WIDTH = 9
# frames averaged for the live attitude
LIVE_FRAMES = 5

SOLVE, EXPORT, BENCH = "solve", "export", "bench"

__all__ = ["CaptureRefused", "SessionDetails", "Step", "STEP_ORDER", "WorkflowController", "link_state_text"]


class Step(str, enum.Enum):
    CONNECT = "connect"
    DETAILS = "details"
    CAPTURE = "capture"
    SOLVE = "solve"
    RESULTS = "results"
    EXPORT = "export"


STEP_ORDER = [Step.CONNECT, Step.DETAILS, Step.CAPTURE, Step.SOLVE, Step.RESULTS, Step.EXPORT]


class WorkflowController(QObject):
    """Where the operator is, over the link, the capture session and the background jobs."""

    stepChanged = Signal(str)
    positionChanged = Signal(str)
    captured = Signal(str)
    captureFailed = Signal(str)  # a capture whose session write failed (not counted), the message
    sessionChanged = Signal()
    stillChanged = Signal(bool)
    linkStateChanged = Signal(str)
    logMessage = Signal(str)
    solveStarted = Signal()
    solveProgress = Signal(float, str)
    solveFinished = Signal(object)
    solveFailed = Signal(str)
    solveCancelled = Signal()
    exportFinished = Signal(str, int)
    exportFailed = Signal(str)

    def __init__(
        self,
        parent: QObject | None = None,
        *,
        solve_fn: Callable | None = None,
        still: StillConfig | None = None,
        drain_ms: int = 20,
        lang: str = "en",
        plot_capacity: int = 1500,
    ) -> None:
        super().__init__(parent)
        self.solve_fn = solve_fn  # (session, progress, cancel) -> Calibration; None: the core's
        self.lang = lang
        self.step = Step.CONNECT
        self.detector = StillnessDetector(still)
        self.link = LinkMonitor(self.feed, drain_ms, self)
        self.link.logMessage.connect(self.logMessage)
        self.link.stateChanged.connect(self._on_link_state)
        self.positions = CaptureSession(self.lang)
        self.jobs = JobRunner(self)
        self.jobs.progress.connect(self._on_job_progress)
        self.jobs.succeeded.connect(self._on_job_done)
        self.jobs.failed.connect(self._on_job_failed)
        self.jobs.cancelled.connect(self._on_job_cancelled)
        self.ring = RingBuffer(plot_capacity, PLOT_WIDTH)
        self.live = LiveReadout()
        self.check: PositionCheck | None = None
        self.auto_capture = False
        self.solved: Solved | None = None
        self._solved_revision = -1
        # the calibration the bench checks and the live readout use before the operator's
        # solve: preliminary once stage 1 is in, full once stage 2 is (bench.py)
        self.bench = BenchCalibration()
        self._solve_pending = False
        self._warned_other_probe: str | None = None
        self.export_dir: str | None = None
        self._t_offset: float | None = None

    # ------------------------------------------------------------ the parts' state
    @property
    def source(self) -> Any:
        return self.link.source

    @property
    def stand_operator(self) -> Any:
        return self.link.stand_operator

    @property
    def link_state(self) -> LinkState:
        return self.link.state

    @property
    def link_ok(self) -> bool:
        return self.link.ok

    @property
    def dropped_frames(self) -> int:
        return self.link.dropped_frames

    @property
    def details(self) -> SessionDetails:
        return self.positions.details

    @property
    def session(self) -> Session | None:
        return self.positions.session

    @property
    def session_path(self) -> Path | None:
        return self.positions.path

    @property
    def plan(self) -> list[PlannedPosition]:
        return self.positions.plan

    @property
    def index(self) -> int:
        return self.positions.index

    @property
    def current(self) -> PlannedPosition | None:
        return self.positions.current

    @property
    def quadrant_zenith(self) -> float | None:
        return self.positions.quadrant_zenith

    @property
    def suspects(self) -> dict[str, list[str]]:
        return self.positions.suspects

    @property
    def calibration(self) -> Calibration | None:
        """The calibration on the results page (None before a successful solve)."""
        return self.solved.calibration if self.solved is not None else None

    @property
    def results_stale(self) -> bool:
        """The session changed (a capture or redo) since the results were solved."""
        return self.solved is not None and self._solved_revision != self.positions.revision

    def planned(self, pid: str) -> PlannedPosition:
        return self.positions.planned(pid)

    def missing(self, stages: tuple[str, ...] | None = None) -> list[str]:
        return self.positions.missing() if stages is None else self.positions.missing(stages)

    def calibration_complete(self) -> bool:
        return self.positions.calibration_complete()

    def status(self, pid: str) -> str:
        return self.positions.status(pid)

    # ------------------------------------------------------------------ steps
    def _set_step(self, step: Step) -> None:
        if step != self.step:
            self.step = step
            self.stepChanged.emit(step.value)

    def back(self) -> None:
        """One step back: the previous position, or the previous page."""
        if self.step == Step.CAPTURE:
            if self.index > 0:
                self.goto(self.plan[self.index - 1].id)
            else:
                self._set_step(Step.DETAILS)
        elif self.step == Step.SOLVE:
            if self.solve_running:
                return
            self._set_step(Step.CAPTURE)
            self.positionChanged.emit(self.current.id if self.current else "")
        elif self.step == Step.RESULTS:
            self._set_step(Step.SOLVE)
        elif self.step == Step.EXPORT:
            self._set_step(Step.RESULTS)
        elif self.step == Step.DETAILS:
            self._set_step(Step.CONNECT)

    def show_results(self) -> None:
        """The solve page's Results: back to the results of the last solve."""
        if self.solved is None:
            raise CaptureRefused(QCoreApplication.translate("Workflow", "Solve first."))
        self._set_step(Step.RESULTS)

    # ------------------------------------------------------------- connection
    def attach_source(self, source: Any, *, stand_operator: Any = None, timer: bool = True) -> None:
        """Use a FrameSource (started here); the link monitor polls it on this thread."""
        self.link.attach(source, stand_operator=stand_operator, timer=timer)

    def detach_source(self) -> None:
        self.link.detach()

    def drain(self) -> int:
        """Poll the source once; returns the number of frames taken."""
        return self.link.drain()

    def connection_done(self) -> None:
        """The connect page's Next: go on to the session details."""
        if self.source is None:
            raise CaptureRefused(QCoreApplication.translate("Workflow", "Connect a probe or the simulator first."))
        self._set_step(Step.DETAILS)

    def _on_link_state(self, state: str) -> None:
        if state != LinkState.STREAMING.value:
            self.detector.reset()
            self.stillChanged.emit(False)
        self.linkStateChanged.emit(state)

    def feed(self, frames: list[Frame]) -> None:
        """Process frames: stability, live readout, position check, auto-capture."""
        if not frames:
            return
        self.link.count_gaps(frames)
        was = self.detector.still
        self.detector.feed(frames)
        raw = np.array([f.raw for f in frames], float)
        rows = np.column_stack(
            [[f.t for f in frames], raw, np.linalg.norm(raw[:, :3], axis=1), np.linalg.norm(raw[:, 3:], axis=1)]
        )
        self.ring.extend(rows)
        if self._t_offset is None and self.session is not None:
            started = parse_utc(self.session.started_utc)
            self._t_offset = (utc_now() - started).total_seconds() - frames[0].t if started else -frames[0].t
        cal, basis = self.checking_calibration()
        recent = frames[-min(len(raw), LIVE_FRAMES) :]
        temps = [f.temp_c for f in recent if f.temp_c is not None and np.isfinite(f.temp_c)]
        # the readout's board temperature: the calibration's temperature terms correct for it
        self.live.show(raw[-len(recent) :].mean(axis=0), cal, basis, float(np.mean(temps)) if temps else None)
        self.live.temp_c = frames[-1].temp_c
        self.live.frames += 1
        p = self.current
        if self.step == Step.CAPTURE and p is not None:
            win = self.detector.window()
            if len(win):
                self.check = bench_check(win[:, :6].mean(axis=0), p, cal, self._plane_of(p), window_temperature(win))
            else:
                self.check = bench_check(raw[-1], p, cal, self._plane_of(p), frames[-1].temp_c)
        else:
            self.check = None
        if self.detector.still != was:
            self.stillChanged.emit(self.detector.still)
        self._update_bench()
        if (
            self.auto_capture
            and self.detector.moved_since_capture
            and self.can_capture()
            and self.check is not None
            and self.check.ok
        ):
            try:
                self.capture(auto=True)
            except CaptureNotSaved:  # already shown (captureFailed); do not retry every frame
                self.auto_capture = False

    def checking_calibration(self) -> tuple[Any, str]:
        """The calibration the checks and the readout use, and what it is ("" when none).

        Only a calibration of the probe on the bench: the operator's solve (accepted, not
        stale) or the bench calibration, both of this session, and never when the probe on
        the link says it is another one than the session's (a redo is then checked on the
        raw data, as before any calibration).
        """
        cal, basis = self.calibration, "calibration"
        if self.solved is None or self.results_stale or not bool(getattr(cal, "accepted", False)):
            cal, basis = self.bench.calibration, self.bench.basis
        if cal is None or not self._of_probe_on_bench(cal):
            return None, ""
        return cal, basis

    def _plane_of(self, p: PlannedPosition) -> Any:
        """The rough fit of a stage-1 position's plane from its other captures (or None): raw
        counts of the session's probe, so only while that probe is the one on the link."""
        if not self._sessions_probe_on_link():
            return None
        return self.bench.plane_fit(self.session, p, self.positions.revision)

    def _name_out_of_plane(self, p: PlannedPosition) -> None:
        """After a stage-1 capture: name a captured position of that plane lying out of it."""
        if self.session is None or p.stage != STAGE_ACCEL or p.plane is None:
            return
        for pid, off in self.bench.plane_outliers(self.session, p.plane).items():
            why = QCoreApplication.translate(
                "Workflow", "{0} lies {1:.1f}° out of plane {2} of the other positions: redo it."
            ).format(pid, abs(off), p.plane)
            if why not in self.positions.suspects.get(pid, []):
                self.positions.suspects.setdefault(pid, []).append(why)
                self.logMessage.emit(QCoreApplication.translate("Workflow", "Bench check: {0}").format(why))

    def _of_probe_on_bench(self, cal: Any) -> bool:
        """Whether `cal` is of the session's probe, and that probe is the one on the link
        (where the link can tell: INC ASCII v1 on a port carries no serial)."""
        if self.session is None:
            return False
        if str(getattr(cal, "probe", {}).get("serial", "")) != str(self.session.probe.get("serial", "")):
            return False
        return self._sessions_probe_on_link()

    def _sessions_probe_on_link(self) -> bool:
        """Whether the probe on the link is the session's (True where the link cannot tell)."""
        if self.session is None:
            return False
        wanted = str(self.session.probe.get("serial", ""))
        on_link = self.link.probe_serial
        if on_link is not None and on_link != wanted:
            if self._warned_other_probe != on_link:
                self._warned_other_probe = on_link
                log.warning("probe %s on the link, session for %s: checks on raw data", on_link, wanted)
                self.logMessage.emit(
                    QCoreApplication.translate(
                        "Workflow",
                        "The probe on the link reports serial {0}, the session is for serial {1}: "
                        "positions are checked on the raw data only, never against another probe's "
                        "calibration.",
                    ).format(on_link, wanted)
                )
            return False
        return True

    def _update_bench(self) -> None:
        """Start the bench calibration the captured positions call for, when none is running."""
        if self._solve_pending or self.step != Step.CAPTURE:
            return
        job = self.bench.due(self.session, self.session_path, self.positions.revision, self.solve_fn)
        if job is None or self.jobs.running():
            return
        self.bench.started(self.positions.revision)
        if self.bench.synchronous:
            try:
                self._on_bench(job(lambda f, m: None, lambda: False))
            except Exception as e:  # noqa: BLE001 - a bench check must not stop the capture
                self._on_bench_failed(e)
        else:
            self.jobs.start(BENCH, job)

    def _bench_stopped(self) -> None:
        """A bench job has ended: start the operator's solve if it waited for it."""
        if self._solve_pending:
            self._solve_pending = False
            self.jobs.start(SOLVE, self._solve_job(self.positions.revision))

    def _on_bench(self, result: Any) -> None:
        for line in self.bench.accept(result, self.lang):
            self.logMessage.emit(line)
        for pid, why in self.bench.suspects().items():
            self.positions.suspects.setdefault(pid, []).extend(why)
        self.sessionChanged.emit()

    def _on_bench_failed(self, err: object) -> None:
        log.warning("bench calibration failed: %s", err)
        msg = messages.error_text(err, self.lang) if isinstance(err, BaseException) else str(err)
        self.logMessage.emit(
            QCoreApplication.translate("Workflow", "The bench calibration could not be solved: {0}").format(msg)
        )

    # ---------------------------------------------------------------- session
    def lookup_field(self, latitude_deg: float, longitude_deg: float, date: str) -> SiteField | None:
        """Total field, dip and declination from the geomagnetic model (None if unavailable)."""
        return site_field(latitude_deg, longitude_deg, _dt.date.fromisoformat(date))

    def new_session(
        self,
        details: SessionDetails,
        path: str | os.PathLike,
        *,
        started_utc: str | None = None,
        t_offset: float | None = None,
    ) -> None:
        """Start a new session file (refuses to overwrite one that holds captures).

        A replay passes the recording's start and t_offset=0, so that samples keep the
        recorded times.
        """
        self.positions.new(details, path, started_utc=started_utc)
        self._session_opened()
        self._t_offset = t_offset
        self.logMessage.emit(QCoreApplication.translate("Workflow", "New session {0}.").format(str(path)))

    def open_session(self, path: str | os.PathLike) -> None:
        """Reopen a session file and resume at its first missing position."""
        self.positions.open(path)
        self._session_opened()
        self.logMessage.emit(
            QCoreApplication.translate("Workflow", "Resumed {0}: {1} of {2} positions captured.").format(
                str(path), self.positions.captured_count(), len(self.plan)
            )
        )

    def start_over(self) -> None:
        """File ▸ New: let go of the open session (it stays on disk as last written) and ask for
        the next probe's details (the connection page if no probe is connected)."""
        if self.jobs.running():
            raise CaptureRefused(
                QCoreApplication.translate(
                    "Workflow", "Wait for the solve or export to end (or cancel it) before a new session."
                )
            )
        self.close_session()
        self.positions = CaptureSession(self.lang)
        self.solved = None
        self._solved_revision = -1
        self.export_dir = None
        self.check = None
        self._t_offset = None
        self.logMessage.emit(QCoreApplication.translate("Workflow", "New session: enter the probe's details."))
        self.sessionChanged.emit()
        self._set_step(Step.DETAILS if self.source is not None else Step.CONNECT)

    def _session_opened(self) -> None:
        self._t_offset = None
        self.solved = None
        # another session may be another probe: its checks start from the raw data again
        if self.jobs.running(BENCH):
            self.jobs.cancel()
        self.bench.reset()
        self._warned_other_probe = None
        self.sessionChanged.emit()
        missing = self.missing()
        if missing:
            self.goto(missing[0])
        else:
            self._set_step(Step.SOLVE)

    # -------------------------------------------------------------- positions
    def goto(self, pid: str) -> None:
        """Show a position (to capture it, or to redo it)."""
        self.positions.goto(pid)
        self.check = None
        self._set_step(Step.CAPTURE)
        self.positionChanged.emit(pid)

    def redo(self, pid: str) -> None:
        self.redo_positions([pid])

    def redo_positions(self, pids: list[str]) -> None:
        """Recapture these positions in turn, then come back to the solve page."""
        first = self.positions.queue_redo(list(pids))
        if first is not None:
            self.goto(first)

    def next_position(self) -> None:
        """Skip ahead without capturing (the position stays missing)."""
        if self.index + 1 < len(self.plan):
            self.goto(self.plan[self.index + 1].id)

    def finish_capture(self) -> None:
        """Go to the solve page (all calibration positions must be there; verification may be short)."""
        self.positions.require_complete()
        self._set_step(Step.SOLVE)

    def set_quadrant(self, zenith_deg: float | None) -> None:
        self.positions.set_quadrant(zenith_deg)

    def move_stand(self) -> None:
        """Simulator only: set the stand to the asked position (with an operator's imprecision)."""
        p = self.current
        if self.stand_operator is None or p is None:
            return
        q = self.stand_operator.move_to(p)
        if q is not None:
            self.positions.quadrant_zenith = q
        self.logMessage.emit(QCoreApplication.translate("Workflow", "Simulator: stand moved to {0}.").format(p.id))

    def capture_blockers(self) -> list[str]:
        """Why capture is not possible now (empty when it is)."""
        if self.step != Step.CAPTURE:
            return [QCoreApplication.translate("Workflow", "No position to capture.")]
        out = []
        if self.current is not None and self.session is not None:
            if not self.link_ok:
                out.append(
                    QCoreApplication.translate(
                        "Workflow", "The probe link is down ({0}); capture waits for it."
                    ).format(link_state_text(self.link_state.value))
                )
            elif not self.detector.still:
                out.append(QCoreApplication.translate("Workflow", "Waiting for the probe to be still."))
        return out + self.positions.blockers()

    def can_capture(self) -> bool:
        return not self.capture_blockers()

    def check_warning(self) -> str:
        """The position check's warning, or '' when the probe is where it was asked to be."""
        p = self.current
        return "" if self.check is None else check_warning(self.check, p.id if p is not None else "")

    def capture(
        self,
        override_reason: str | None = None,
        *,
        reference: dict | None = None,
        auto: bool = False,
        replayed: bool = False,
    ) -> Position:
        """Capture the current position from the last still window and save the session.

        A failed position check refuses the capture unless `override_reason` is given
        (stored with the position). `reference` (from a recording's capture event)
        replaces the plan's limb reading; `replayed` takes the operator's recorded decision
        as given (no still or check test, the recorded window is what was captured).
        """
        rows = self.detector.window()
        blockers = self.capture_blockers()
        if blockers and not (replayed and self.current is not None and self.session is not None and len(rows)):
            raise CaptureRefused(" ".join(blockers))
        p = self.current
        assert p is not None
        check = bench_check(
            rows[:, :6].mean(axis=0), p, self.checking_calibration()[0], self._plane_of(p), window_temperature(rows)
        )
        samples = rows.copy()
        samples[:, T_COLUMN] = np.round(samples[:, T_COLUMN] + (self._t_offset or 0.0), 3)
        try:
            pos = self.positions.capture(
                samples, check, override_reason, reference=reference, auto=auto, replayed=replayed
            )
        except CaptureNotSaved as e:  # shown to the operator; the position stays missing
            self.logMessage.emit(str(e))
            self.captureFailed.emit(str(e))
            raise
        except CaptureRefused as e:
            self.check = check
            raise CaptureRefused(self.check_warning() + " " + str(e)) from None
        self.detector.mark_captured()
        self.logMessage.emit(
            QCoreApplication.translate("Workflow", "Captured {0} ({1} frames).").format(p.id, len(samples))
        )
        self._name_out_of_plane(p)
        if self.solved is not None:
            self.logMessage.emit(
                QCoreApplication.translate("Workflow", "The results are stale now: solve again before the export.")
            )
        self.captured.emit(p.id)
        self.sessionChanged.emit()
        nxt = self.positions.next_after_capture(after_solve=self.solved is not None or bool(self.suspects))
        if nxt is None:
            self._set_step(Step.SOLVE)
        else:
            self.goto(nxt)
        return pos

    # ------------------------------------------------------------------ solve
    @property
    def solve_running(self) -> bool:
        return self.jobs.running(SOLVE)

    @property
    def export_running(self) -> bool:
        return self.jobs.running(EXPORT)

    def _solve_job(self, revision: int) -> Callable[[Callable, Callable], tuple[Solved, int]]:
        path = self.session_path
        assert path is not None
        fn = self.solve_fn

        def job(progress: Callable, cancel: Callable) -> tuple[Solved, int]:
            # the worker gets its own copy of the session, from the file, hashed as read
            return solve_file(path, fn, progress, cancel), revision

        return job

    def start_solve(self) -> None:
        """Solve in a worker thread; progress, result or failure come back by signal."""
        if self.jobs.running(BENCH):
            # the bench calibration is cancelled; the operator's solve starts when it has stopped
            self.positions.require_complete()
            self._solve_pending = True
            self.jobs.cancel()
            self._set_step(Step.SOLVE)
            self.logMessage.emit(QCoreApplication.translate("Workflow", "Solving…"))
            self.solveStarted.emit()
            return
        if self.jobs.running():
            return
        self.positions.require_complete()
        self._set_step(Step.SOLVE)
        self.jobs.start(SOLVE, self._solve_job(self.positions.revision))
        self.logMessage.emit(QCoreApplication.translate("Workflow", "Solving…"))
        self.solveStarted.emit()

    def cancel_solve(self) -> None:
        if self.solve_running:
            self.jobs.cancel()

    def solve_blocking(self) -> Solved:
        """Solve on this thread (headless use); the results are `solved` unless a gate stopped it."""
        result = self._solve_job(self.positions.revision)(lambda f, m: None, lambda: False)
        self._on_solved(result)
        return result[0]

    def _on_solved(self, result: tuple[Solved, int]) -> None:
        solved, revision = result
        if solved.failure is not None:
            self._solve_failed(solved.failure)
            return
        self.solved, self._solved_revision = solved, revision
        cal = solved.calibration
        assert cal is not None  # a solve without a failure has its calibration
        self.positions.suspects = self._suspects_of(cal)
        ok = cal.accepted
        self.logMessage.emit(
            QCoreApplication.translate("Workflow", "Solved: calibration accepted.")
            if ok
            else QCoreApplication.translate("Workflow", "Solved, but the calibration failed its quality gates.")
        )
        self.sessionChanged.emit()
        self._set_step(Step.RESULTS)
        self.solveFinished.emit(cal)

    def _suspects_of(self, cal: Calibration) -> dict[str, list[str]]:
        out: dict[str, list[str]] = {}
        for gf in cal.gate_failures:
            for pid in gf.positions:
                out.setdefault(pid, []).append(self._reason(gf.gate, gf.text(self.lang)))
        for pid in cal.fit.suspects:
            out.setdefault(pid, []).append(
                QCoreApplication.translate("Workflow", "residual far above the rest (probably misplaced)")
            )
        return out

    def _reason(self, gate: str, text: str) -> str:
        """'gate: text', unless the text already opens with the gate's name ("verification V-7: …"
        would otherwise read "verification: verification V-7: …")."""
        name = messages.gate_name(gate, self.lang)
        return text if text.casefold().startswith(name.casefold()) else f"{name}: {text}"

    def _solve_failed(self, err: object) -> None:
        if isinstance(err, SolveError):
            why = messages.text(err.code, err.params, self.lang) if err.code else err.message
            self.positions.suspects = {pid: [self._reason(err.gate, why)] for pid in err.positions}
            self.sessionChanged.emit()
        msg = messages.error_text(err, self.lang) if isinstance(err, BaseException) else str(err)
        msg = msg or type(err).__name__
        self.logMessage.emit(QCoreApplication.translate("Workflow", "Solve failed: {0}").format(msg))
        self.solveFailed.emit(msg)

    # ----------------------------------------------------------------- export
    def _require_fresh_results(self) -> Solved:
        if self.solved is None:
            raise CaptureRefused(QCoreApplication.translate("Workflow", "Solve first."))
        if self.results_stale:
            raise CaptureRefused(
                QCoreApplication.translate(
                    "Workflow", "The session changed after the solve; solve again before the export."
                )
            )
        return self.solved

    def go_export(self) -> None:
        self._require_fresh_results()
        self._set_step(Step.EXPORT)

    def start_export(self, outdir: str | os.PathLike) -> None:
        """Write the reviewed calibration (and its certificate when accepted) in a worker thread."""
        solved = self._require_fresh_results()
        if self.jobs.running():
            return
        folder, lang = str(outdir), self.lang
        self.export_dir = folder
        self.jobs.start(EXPORT, lambda progress, cancel: export(solved, folder, lang))

    def export_blocking(self, outdir: str | os.PathLike) -> int:
        """Export on this thread (headless use); returns 0 accepted, 3 not."""
        code = export(self._require_fresh_results(), outdir, self.lang)
        self.logMessage.emit(
            QCoreApplication.translate("Workflow", "Exported to {0} (exit status {1}).").format(str(outdir), code)
        )
        return code

    # ------------------------------------------------------------- job events
    def _on_job_progress(self, kind: str, fraction: float, message: str) -> None:
        if kind == SOLVE:
            self.solveProgress.emit(fraction, message)

    def _on_job_done(self, kind: str, result: Any) -> None:
        if kind == SOLVE:
            self._on_solved(result)
            return
        if kind == BENCH:
            self._on_bench(result)
            self._bench_stopped()
            return
        outdir = self.export_dir or ""
        code = int(result)
        self.logMessage.emit(
            QCoreApplication.translate("Workflow", "Exported to {0} (exit status {1}).").format(outdir, code)
        )
        self.exportFinished.emit(outdir, code)

    def _on_job_failed(self, kind: str, err: object) -> None:
        if kind == SOLVE:
            self._solve_failed(err)
            return
        if kind == BENCH:
            self._on_bench_failed(err)
            self._bench_stopped()
            return
        msg = messages.error_text(err, self.lang) if isinstance(err, BaseException) else str(err)
        self.logMessage.emit(QCoreApplication.translate("Workflow", "Export failed: {0}").format(msg))
        self.exportFailed.emit(msg)

    def _on_job_cancelled(self, kind: str) -> None:
        if kind == BENCH:
            self.bench.forget_start()
            self._bench_stopped()
            return
        if kind == SOLVE:
            self.logMessage.emit(QCoreApplication.translate("Workflow", "Solve cancelled."))
            self.solveCancelled.emit()
        else:
            self._on_job_failed(kind, QCoreApplication.translate("Workflow", "cancelled"))

    # --------------------------------------------------------------- shutdown
    def shutdown(self, wait_s: float = STOP_WAIT_S) -> None:
        """Stop everything this controller started: the background job (cancelled, and waited
        for at most `wait_s`), the timer, the source."""
        self.jobs.shutdown(wait_s)
        self.detach_source()
        self.close_session()

    def close_session(self) -> None:
        """Let go of the session file (its lock) — the file stays as last written."""
        self.positions.close()
        self.bench.reset()
