"""The wizard controller: connection → details → stage 1 → stage 2 → verification → solve →
results → export. A QObject (signals, timers, worker threads) with no widgets.

Frames are drained from the FrameSource on the Qt thread (a timer, or `feed` from a
replay); the session file is rewritten after every capture, so a killed program loses
nothing and reopening the file resumes at the first missing position. A redo keeps the
superseded capture in the session (`superseded`), so nothing captured is ever lost.
"""

from __future__ import annotations

import datetime as _dt
import enum
import logging
import os
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from PySide6.QtCore import QCoreApplication, QObject, QTimer, Signal

from ..core import angles as ang
from ..core.errors import SessionError, SolveError
from ..core.plan import (
    DEFAULT_STAGE1_AZIMUTH_DEG,
    STAGE_ACCEL,
    STAGE_MAG,
    STAGE_VERIFY,
    PlannedPosition,
    full_plan,
    reference_azimuth,
)
from ..core.session import COLUMNS, Position, Session, SessionWriter, read_session
from ..probe.frames import Frame, LinkState
from .geomag import SiteField, site_field
from .live import RingBuffer, rough_attitude
from .stillness import CheckResult, StillConfig, StillnessDetector, check_position
from .worker import Worker

log = logging.getLogger(__name__)

# ring buffer row: t, ax … fz, |a|, |f|
PLOT_WIDTH = 9


class Step(str, enum.Enum):
    CONNECT = "connect"
    DETAILS = "details"
    CAPTURE = "capture"
    SOLVE = "solve"
    RESULTS = "results"
    EXPORT = "export"


STEP_ORDER = [Step.CONNECT, Step.DETAILS, Step.CAPTURE, Step.SOLVE, Step.RESULTS, Step.EXPORT]


def link_state_text(state: str) -> str:
    """A link state in the operator's words (and language)."""
    names = {
        "connecting": QCoreApplication.translate("Link", "connecting"),
        "streaming": QCoreApplication.translate("Link", "streaming"),
        "stalled": QCoreApplication.translate("Link", "stalled (no frames)"),
        "disconnected": QCoreApplication.translate("Link", "disconnected"),
        "reconnecting": QCoreApplication.translate("Link", "reconnecting"),
        "closed": QCoreApplication.translate("Link", "closed"),
    }
    return names.get(state, state)


class CaptureRefused(Exception):
    """Capture is not possible now; the message says why (translated)."""


@dataclass
class SessionDetails:
    """What the details page asks before the first position."""

    probe_model: str = ""
    probe_serial: str = ""
    operator: str = ""
    stand: str = ""
    site_name: str = ""
    latitude_deg: float | None = None
    longitude_deg: float | None = None
    date: str = field(default_factory=lambda: _dt.date.today().isoformat())
    total_field_nt: float | None = None
    dip_deg: float | None = None
    declination_deg: float | None = None
    stage1_limb_deg: float = DEFAULT_STAGE1_AZIMUTH_DEG
    verification: bool = True

    def problems(self) -> list[str]:
        """Missing or impossible entries, one translated line each (empty when fine)."""
        out = []
        if not self.probe_model.strip():
            out.append(QCoreApplication.translate("Workflow", "Enter the probe model."))
        if not self.probe_serial.strip():
            out.append(QCoreApplication.translate("Workflow", "Enter the probe serial number."))
        if not self.operator.strip():
            out.append(QCoreApplication.translate("Workflow", "Enter the operator's name."))
        if self.latitude_deg is not None and not -90 <= self.latitude_deg <= 90:
            out.append(QCoreApplication.translate("Workflow", "Latitude must be between -90° and 90°."))
        if self.longitude_deg is not None and not -180 <= self.longitude_deg <= 360:
            out.append(QCoreApplication.translate("Workflow", "Longitude must be between -180° and 180°."))
        if self.dip_deg is not None and not -90 <= self.dip_deg <= 90:
            out.append(QCoreApplication.translate("Workflow", "Dip must be between -90° and 90°."))
        if self.total_field_nt is not None and not 1000 <= self.total_field_nt <= 100000:
            out.append(QCoreApplication.translate("Workflow", "Total field must be between 1000 and 100000 nT."))
        if not 0 <= self.stage1_limb_deg < 360:
            out.append(QCoreApplication.translate("Workflow", "The stage 1 azimuth limb setting must be in 0…360°."))
        try:
            _dt.date.fromisoformat(self.date)
        except ValueError:
            out.append(QCoreApplication.translate("Workflow", "The date must be YYYY-MM-DD."))
        return out

    def site(self) -> dict:
        d: dict[str, Any] = {"name": self.site_name, "stand": self.stand}
        for key in ("latitude_deg", "longitude_deg", "total_field_nt", "dip_deg", "declination_deg"):
            v = getattr(self, key)
            if v is not None:
                d[key] = float(v)
        d["date"] = self.date
        return d

    @classmethod
    def from_session(cls, s: Session) -> SessionDetails:
        site = s.site or {}
        plan = s.extra.get("plan", {}) if isinstance(s.extra.get("plan"), dict) else {}
        return cls(probe_model=str(s.probe.get("model", "")), probe_serial=str(s.probe.get("serial", "")),
                   operator=s.operator, stand=str(site.get("stand", "")), site_name=str(site.get("name", "")),
                   latitude_deg=site.get("latitude_deg"), longitude_deg=site.get("longitude_deg"),
                   date=str(site.get("date", s.started_utc[:10] or _dt.date.today().isoformat())),
                   total_field_nt=site.get("total_field_nt"), dip_deg=site.get("dip_deg"),
                   declination_deg=site.get("declination_deg"),
                   stage1_limb_deg=float(plan.get("stage1_limb_deg", DEFAULT_STAGE1_AZIMUTH_DEG)),
                   verification=bool(plan.get("verification", True)))


@dataclass
class LiveReadout:
    zenith_deg: float = float("nan")
    azimuth_deg: float = float("nan")
    toolface_deg: float = float("nan")
    calibrated: bool = False
    temp_c: float | None = None
    frames: int = 0

    @property
    def vertical(self) -> bool:
        return not bool(ang.in_azimuth_band(self.zenith_deg))


def _utc_now() -> _dt.datetime:
    return _dt.datetime.now(_dt.UTC)


def _iso(t: _dt.datetime) -> str:
    return t.strftime("%Y-%m-%dT%H:%M:%SZ")


def _default_solve(session: Session, progress: Callable | None, cancel: Callable | None) -> Any:
    from ..core.solver import solve  # the lead's solver; imported late so the GUI starts without it
    return solve(session, options=None, progress=progress, cancel=cancel)


def _default_export(session_path: str, outdir: str, lang: str, progress: Callable | None,
                    cancel: Callable | None) -> tuple[dict, int]:
    from ..commands import solve_to_dir
    return solve_to_dir(session_path, outdir, lang=lang, progress=progress, cancel=cancel)


class WorkflowController(QObject):
    """The wizard's state: where the operator is, what is captured, what runs."""

    stepChanged = Signal(str)
    positionChanged = Signal(str)
    captured = Signal(str)
    sessionChanged = Signal()
    liveUpdated = Signal()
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

    def __init__(self, parent: QObject | None = None, *, solve_fn: Callable | None = None,
                 export_fn: Callable | None = None, still: StillConfig | None = None,
                 drain_ms: int = 20, lang: str = "en",
                 plot_capacity: int = 1500) -> None:
        super().__init__(parent)
        self._solve_fn = solve_fn or _default_solve
        self._export_fn = export_fn or _default_export
        self.detector = StillnessDetector(still)
        self.lang = lang
        self.step = Step.CONNECT
        self.source: Any = None
        self.stand_operator: Any = None
        self.link_state = LinkState.CLOSED
        self.ring = RingBuffer(plot_capacity, PLOT_WIDTH)
        self.live = LiveReadout()
        self.check: CheckResult | None = None
        self.auto_capture = False
        self.quadrant_zenith: float | None = None
        self.details = SessionDetails()
        self.session: Session | None = None
        self.session_path: Path | None = None
        self._writer: SessionWriter | None = None
        self.plan: list[PlannedPosition] = full_plan()
        self.index = 0
        self._redo_queue: list[str] = []
        self.calibration: Any = None
        self.suspects: dict[str, list[str]] = {}
        self._t_offset: float | None = None
        self._worker: Worker | None = None
        self._export_worker: Worker | None = None
        self.export_dir: str | None = None
        self._last_seq: int | None = None
        self._last_stats_t = 0.0
        self._rejected: dict[str, int] = {}
        self.dropped_frames = 0
        self._timer = QTimer(self)
        self._timer.setInterval(drain_ms)
        self._timer.timeout.connect(self.drain)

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

    # ------------------------------------------------------------- connection
    def attach_source(self, source: Any, *, stand_operator: Any = None, timer: bool = True) -> None:
        """Use a FrameSource (started here); the drain timer polls it on this thread."""
        self.detach_source()
        self.source = source
        self.stand_operator = stand_operator
        source.start()
        self.logMessage.emit(QCoreApplication.translate("Workflow", "Probe link opened."))
        self._update_link_state()
        if timer:
            self._timer.start()

    def detach_source(self) -> None:
        self._timer.stop()
        if self.source is not None:
            self.source.stop()
            self.logMessage.emit(QCoreApplication.translate("Workflow", "Probe link closed."))
        self.source = None
        self.stand_operator = None
        self._update_link_state()

    def connection_done(self) -> None:
        """The connect page's Next: go on to the session details."""
        if self.source is None:
            raise CaptureRefused(QCoreApplication.translate("Workflow", "Connect a probe or the simulator first."))
        self._set_step(Step.DETAILS)

    @property
    def link_ok(self) -> bool:
        return self.link_state == LinkState.STREAMING

    def _update_link_state(self) -> None:
        st = self.source.state if self.source is not None else LinkState.CLOSED
        st = LinkState(st)
        if st != self.link_state:
            old, self.link_state = self.link_state, st
            if st != LinkState.STREAMING:
                self.detector.reset()
                self.stillChanged.emit(False)
            self.logMessage.emit(QCoreApplication.translate("Workflow", "Probe link: {0} → {1}").format(
                link_state_text(old.value), link_state_text(st.value)))
            self.linkStateChanged.emit(st.value)

    def drain(self) -> int:
        """Poll the source once (the timer's slot); returns the number of frames taken."""
        if self.source is None:
            return 0
        frames = self.source.poll()
        self._update_link_state()
        if frames:
            self.feed(frames)
        self._log_rejections()
        return len(frames)

    def _log_rejections(self) -> None:
        """Once a second at most: sentences the link's parser rejected since the last look."""
        now = time.monotonic()
        stats = getattr(self.source, "stats", None)
        if stats is None or now - self._last_stats_t < 1.0:
            return
        self._last_stats_t = now
        try:
            rej = dict(stats().get("rejected", {}))
        except Exception:  # noqa: BLE001 - counters are a courtesy of the link
            log.exception("reading the link's counters failed")
            return
        new = {k: v - self._rejected.get(k, 0) for k, v in rej.items() if v > self._rejected.get(k, 0)}
        self._rejected = rej
        if new:
            detail = ", ".join(f"{k} {v}" for k, v in sorted(new.items()))
            self.logMessage.emit(QCoreApplication.translate("Workflow", "{0} sentence(s) rejected ({1}).")
                                 .format(sum(new.values()), detail))

    def feed(self, frames: list[Frame]) -> None:
        """Process frames: stability, live readout, position check, auto-capture."""
        if not frames:
            return
        self._count_drops(frames)
        was = self.detector.still
        self.detector.feed(frames)
        raw = np.array([f.raw for f in frames], float)
        rows = np.column_stack([[f.t for f in frames], raw, np.linalg.norm(raw[:, :3], axis=1),
                                np.linalg.norm(raw[:, 3:], axis=1)])
        self.ring.extend(rows)
        if self._t_offset is None and self.session is not None:
            started = _parse_utc(self.session.started_utc)
            self._t_offset = (_utc_now() - started).total_seconds() - frames[0].t if started else -frames[0].t
        self._update_live(raw[-min(len(raw), 5):].mean(axis=0), frames[-1])
        if self.detector.still != was:
            self.stillChanged.emit(self.detector.still)
        self.liveUpdated.emit()
        if self.auto_capture and self.detector.moved_since_capture and self.can_capture() \
                and self.check is not None and self.check.ok:
            self.capture(auto=True)

    def _count_drops(self, frames: list[Frame]) -> None:
        for f in frames:
            if self._last_seq is not None:
                gap = (f.seq - self._last_seq - 1) % 65536
                if 0 < gap < 30000:
                    self.dropped_frames += gap
                    self.logMessage.emit(QCoreApplication.translate("Workflow", "{0} frame(s) dropped before #{1}.").format(gap, f.seq))
            self._last_seq = f.seq

    def _update_live(self, mean_raw: np.ndarray, last: Frame) -> None:
        lv = self.live
        if self.calibration is not None:
            try:
                inc, az, tf = self.calibration.angles(mean_raw.reshape(1, 6))
                lv.zenith_deg, lv.azimuth_deg, lv.toolface_deg = float(inc[0]), float(az[0]), float(tf[0])
                lv.calibrated = True
            except Exception:  # noqa: BLE001 - a readout must never stop the stream
                log.exception("calibrated live readout failed")
                lv.calibrated = False
        if self.calibration is None or not lv.calibrated:
            lv.zenith_deg, lv.azimuth_deg, lv.toolface_deg = rough_attitude(mean_raw)
            lv.calibrated = False
        lv.temp_c = last.temp_c
        lv.frames += 1
        p = self.current
        if self.step == Step.CAPTURE and p is not None:
            win = self.detector.window()
            m = win[:, :6].mean(axis=0) if len(win) else mean_raw
            self.check = check_position(m, p)
        else:
            self.check = None

    # ---------------------------------------------------------------- session
    def lookup_field(self, latitude_deg: float, longitude_deg: float, date: str) -> SiteField | None:
        """Total field, dip and declination from the geomagnetic model (None if unavailable)."""
        return site_field(latitude_deg, longitude_deg, _dt.date.fromisoformat(date))

    def new_session(self, details: SessionDetails, path: str | os.PathLike, *,
                    started_utc: str | None = None, t_offset: float | None = None) -> None:
        """Start a new session file (refuses to overwrite one that holds captures).

        A replay passes the recording's start and t_offset=0, so that samples keep the
        recorded times.
        """
        problems = details.problems()
        if problems:
            raise SessionError(str(path), "", " ".join(problems))
        path = Path(path)
        if path.exists():
            try:
                old = read_session(path)
            except SessionError as e:
                log.info("not resuming %s: %s", path, e)
                old = None
            if old is not None and old.positions:
                raise SessionError(str(path), "", QCoreApplication.translate("Workflow", "already holds {0} captured positions; open it to resume "
                                                      "or choose another file").format(len(old.positions)))
        session = Session(probe={"model": details.probe_model.strip(), "serial": details.probe_serial.strip()},
                          operator=details.operator.strip(), site=details.site(),
                          started_utc=started_utc or _iso(_utc_now()),
                          columns=list(COLUMNS),
                          extra={"plan": {"stage1_limb_deg": details.stage1_limb_deg,
                                          "verification": details.verification}})
        self._use_session(session, path, details)
        self._t_offset = t_offset
        self.logMessage.emit(QCoreApplication.translate("Workflow", "New session {0}.").format(str(path)))

    def open_session(self, path: str | os.PathLike) -> None:
        """Reopen a session file and resume at its first missing position."""
        session = read_session(path)
        self._use_session(session, Path(path), SessionDetails.from_session(session))
        n = sum(1 for p in self.plan if session.position(p.id) is not None)
        self.logMessage.emit(QCoreApplication.translate("Workflow", "Resumed {0}: {1} of {2} positions captured.").format(str(path), n, len(self.plan)))

    def _use_session(self, session: Session, path: Path, details: SessionDetails) -> None:
        self.details = details
        self.plan = full_plan(verification=details.verification, stage1_limb_deg=details.stage1_limb_deg)
        self.session = session
        self.session_path = path
        self._writer = SessionWriter(session, path)
        self._t_offset = None
        self.calibration = None
        self.suspects = {}
        self._redo_queue = []
        self.sessionChanged.emit()
        missing = self.missing()
        if missing:
            self.goto(missing[0])
        else:
            self.index = len(self.plan) - 1
            self._set_step(Step.SOLVE)

    # -------------------------------------------------------------- positions
    @property
    def current(self) -> PlannedPosition | None:
        return self.plan[self.index] if 0 <= self.index < len(self.plan) else None

    def planned(self, pid: str) -> PlannedPosition:
        for p in self.plan:
            if p.id == pid:
                return p
        raise KeyError(pid)

    def missing(self, stages: tuple[str, ...] = (STAGE_ACCEL, STAGE_MAG, STAGE_VERIFY)) -> list[str]:
        s = self.session
        return [p.id for p in self.plan if p.stage in stages and (s is None or s.position(p.id) is None)]

    def calibration_complete(self) -> bool:
        return self.session is not None and not self.missing((STAGE_ACCEL, STAGE_MAG))

    def status(self, pid: str) -> str:
        """missing, done, redone or suspect (from the last solve)."""
        pos = self.session.position(pid) if self.session else None
        if pos is None:
            return "missing"
        if pid in self.suspects:
            return "suspect"
        return "redone" if pos.extra.get("redo_count", 0) else "done"

    def goto(self, pid: str) -> None:
        """Show a position (to capture it, or to redo it)."""
        if self.session is None:
            raise CaptureRefused(QCoreApplication.translate("Workflow", "Enter the session details first."))
        self.index = [p.id for p in self.plan].index(pid)
        self.quadrant_zenith = None
        self.check = None
        self._set_step(Step.CAPTURE)
        self.positionChanged.emit(pid)

    def redo(self, pid: str) -> None:
        self.redo_positions([pid])

    def redo_positions(self, pids: list[str]) -> None:
        """Recapture these positions in turn, then come back to the solve page."""
        if not pids:
            return
        self._redo_queue = list(pids[1:])
        self.goto(pids[0])

    def next_position(self) -> None:
        """Skip ahead without capturing (the position stays missing)."""
        if self.index + 1 < len(self.plan):
            self.goto(self.plan[self.index + 1].id)

    def finish_capture(self) -> None:
        """Go to the solve page (all calibration positions must be there; verification may be short)."""
        if not self.calibration_complete():
            raise CaptureRefused(QCoreApplication.translate("Workflow", "Positions still missing: {0}.").format(
                ", ".join(self.missing((STAGE_ACCEL, STAGE_MAG)))))
        self._set_step(Step.SOLVE)

    def set_quadrant(self, zenith_deg: float | None) -> None:
        if zenith_deg is not None and not 0.0 <= zenith_deg <= 180.0:
            raise CaptureRefused(QCoreApplication.translate("Workflow", "The quadrant zenith must be between 0° and 180°."))
        self.quadrant_zenith = zenith_deg

    def move_stand(self) -> None:
        """Simulator only: set the stand to the asked position (with an operator's imprecision)."""
        p = self.current
        if self.stand_operator is None or p is None:
            return
        q = self.stand_operator.move_to(p)
        if q is not None:
            self.quadrant_zenith = q
        self.logMessage.emit(QCoreApplication.translate("Workflow", "Simulator: stand moved to {0}.").format(p.id))

    def capture_blockers(self) -> list[str]:
        """Why capture is not possible now (empty when it is)."""
        out = []
        p = self.current
        if self.step != Step.CAPTURE or p is None or self.session is None:
            out.append(QCoreApplication.translate("Workflow", "No position to capture."))
            return out
        if not self.link_ok:
            out.append(QCoreApplication.translate("Workflow", "The probe link is down ({0}); capture waits for it.").format(
                link_state_text(self.link_state.value)))
        elif not self.detector.still:
            out.append(QCoreApplication.translate("Workflow", "Waiting for the probe to be still."))
        if p.stage == STAGE_VERIFY and self.quadrant_zenith is None:
            out.append(QCoreApplication.translate("Workflow", "Enter the zenith read on the quadrant."))
        return out

    def can_capture(self) -> bool:
        return not self.capture_blockers()

    def check_warning(self) -> str:
        """The position check's warning, or '' when the probe is where it was asked to be."""
        return "" if self.check is None else self.check.warning()

    def capture(self, override_reason: str | None = None, *, reference: dict | None = None,
                auto: bool = False, replayed: bool = False) -> Position:
        """Capture the current position from the last still window and save the session.

        A failed position check refuses the capture unless `override_reason` is given
        (stored with the position). `reference` (from a recording's capture event)
        replaces the plan's limb reading; `replayed` takes the operator's recorded decision
        as given (no still or check test, the recorded window is what was captured).
        """
        blockers = self.capture_blockers()
        if blockers and not (replayed and self.current is not None and self.session is not None
                             and len(self.detector.window())):
            raise CaptureRefused(" ".join(blockers))
        p = self.current
        assert p is not None and self.session is not None and self._writer is not None
        rows = self.detector.window()
        check = check_position(rows[:, :6].mean(axis=0), p)
        reason = (override_reason or "").strip()
        if not check.ok and not reason and not replayed:
            self.check = check
            raise CaptureRefused(self.check_warning() + " " + QCoreApplication.translate("Workflow", "Capture refused; override with a reason."))
        samples = rows.copy()
        samples[:, 7] = np.round(samples[:, 7] + (self._t_offset or 0.0), 3)
        ref: dict[str, Any] = {"azimuth_deg": reference_azimuth(p), "zenith_deg": None}
        if p.stage == STAGE_VERIFY:
            ref["zenith_deg"] = self.quadrant_zenith
        if reference:
            ref.update(reference)
        extra: dict[str, Any] = {"captured_utc": _iso(_utc_now()), "check": check.to_json()}
        if auto:
            extra["auto_capture"] = True
        if replayed:
            extra["replayed"] = True
        if not check.ok and reason:
            extra["override_reason"] = reason
        old = self.session.position(p.id)
        if old is not None:
            extra["redo_count"] = int(old.extra.get("redo_count", 0)) + 1
            sup = self.session.extra.setdefault("superseded", [])
            sup.append(old.to_json())
        pos = Position(id=p.id, stage=p.stage, nominal=p.nominal, reference=ref, samples=samples,
                       plane=p.plane, step=p.step, extra=extra)
        self._writer.put(pos)           # the file is current before anything else happens
        self.suspects.pop(p.id, None)
        self.detector.mark_captured()
        self.logMessage.emit(QCoreApplication.translate("Workflow", "Captured {0} ({1} frames).").format(p.id, len(samples)))
        self.captured.emit(p.id)
        self.sessionChanged.emit()
        self._advance()
        return pos

    def _advance(self) -> None:
        if self._redo_queue:
            self.goto(self._redo_queue.pop(0))
            return
        if self.calibration is not None or self.suspects:
            # a redo after a solve: back to the solve page once the calibration set is whole
            if self.calibration_complete():
                self._set_step(Step.SOLVE)
                return
        missing = self.missing()
        after = [pid for pid in missing if [p.id for p in self.plan].index(pid) > self.index]
        if after:
            self.goto(after[0])
        elif missing:
            self.goto(missing[0])
        else:
            self._set_step(Step.SOLVE)

    # ------------------------------------------------------------------ solve
    @property
    def solve_running(self) -> bool:
        return self._worker is not None and self._worker.isRunning()

    @property
    def export_running(self) -> bool:
        return self._export_worker is not None and self._export_worker.isRunning()

    def _solve_job(self, progress: Callable, cancel: Callable) -> Any:
        assert self.session_path is not None
        session = read_session(self.session_path)   # the worker gets its own copy, from the file
        return self._solve_fn(session, progress, cancel)

    def start_solve(self) -> None:
        """Solve in a worker thread; progress, result or failure come back by signal."""
        if self.solve_running:
            return
        if not self.calibration_complete():
            raise CaptureRefused(QCoreApplication.translate("Workflow", "Positions still missing: {0}.").format(
                ", ".join(self.missing((STAGE_ACCEL, STAGE_MAG)))))
        self._set_step(Step.SOLVE)
        self._join(self._worker)
        w = Worker(self._solve_job)
        w.progress.connect(self._on_solve_progress)
        w.succeeded.connect(self._on_solved)
        w.failed.connect(self._on_solve_failed)
        w.cancelled.connect(self._on_solve_cancelled)
        self._worker = w
        self.logMessage.emit(QCoreApplication.translate("Workflow", "Solving…"))
        self.solveStarted.emit()
        w.start()

    def cancel_solve(self) -> None:
        if self._worker is not None:
            self._worker.cancel()

    def solve_blocking(self) -> Any:
        """Solve on this thread (headless use); returns the calibration."""
        cal = self._solve_job(lambda f, m: None, lambda: False)
        self._on_solved(cal)
        return cal

    def _on_solve_progress(self, fraction: float, message: str) -> None:
        self.solveProgress.emit(fraction, message)

    def _on_solved(self, cal: Any) -> None:
        self._join(self._worker)
        self.calibration = cal
        self.suspects = self._suspects_of(cal)
        ok = bool(getattr(cal, "accepted", True))
        self.logMessage.emit(QCoreApplication.translate("Workflow", "Solved: calibration accepted.") if ok else
                             QCoreApplication.translate("Workflow", "Solved, but the calibration failed its quality gates."))
        self.sessionChanged.emit()
        self._set_step(Step.RESULTS)
        self.solveFinished.emit(cal)

    def _suspects_of(self, cal: Any) -> dict[str, list[str]]:
        out: dict[str, list[str]] = {}
        for gf in getattr(cal, "gate_failures", []) or []:
            for pid in getattr(gf, "positions", []) or []:
                out.setdefault(pid, []).append(f"{getattr(gf, 'gate', '')}: {getattr(gf, 'message', '')}")
        try:
            fit = cal.to_json().get("fit", {})
            for fp in fit.get("positions", []) or []:
                if fp.get("suspect"):
                    out.setdefault(fp["id"], []).append(QCoreApplication.translate("Workflow", "residual far above the rest (probably misplaced)"))
        except Exception:  # noqa: BLE001 - a result without a fit section has no suspects
            log.exception("reading the fit's suspects failed")
        return out

    def _on_solve_failed(self, err: object) -> None:
        self._join(self._worker)
        if isinstance(err, SolveError):
            self.suspects = {pid: [f"{err.gate}: {err.message}"] for pid in err.positions}
            self.sessionChanged.emit()
        msg = str(err) or type(err).__name__
        self.logMessage.emit(QCoreApplication.translate("Workflow", "Solve failed: {0}").format(msg))
        self.solveFailed.emit(msg)

    def _on_solve_cancelled(self) -> None:
        self._join(self._worker)
        self.logMessage.emit(QCoreApplication.translate("Workflow", "Solve cancelled."))
        self.solveCancelled.emit()

    # ----------------------------------------------------------------- export
    def go_export(self) -> None:
        if self.calibration is None:
            raise CaptureRefused(QCoreApplication.translate("Workflow", "Solve first."))
        self._set_step(Step.EXPORT)

    def _export_job(self, outdir: str) -> Callable:
        def job(progress: Callable, cancel: Callable) -> tuple[dict, int]:
            return self._export_fn(str(self.session_path), outdir, self.lang, progress, cancel)
        return job

    def start_export(self, outdir: str | os.PathLike) -> None:
        """Write calibration.json (and the certificate when accepted) in a worker thread."""
        if self.export_running or self.session_path is None:
            return
        outdir = str(outdir)
        self._join(self._export_worker)
        w = Worker(self._export_job(outdir))
        w.succeeded.connect(self._on_exported)
        w.failed.connect(self._on_export_failed)
        w.cancelled.connect(self._on_export_cancelled)
        self._export_worker = w
        self.export_dir = outdir
        w.start()

    def export_blocking(self, outdir: str | os.PathLike) -> int:
        _cal, code = self._export_job(str(outdir))(lambda f, m: None, lambda: False)
        self.logMessage.emit(QCoreApplication.translate("Workflow", "Exported to {0} (exit status {1}).").format(str(outdir), code))
        return int(code)

    def _on_exported(self, result: tuple[dict, int]) -> None:
        self._join(self._export_worker)
        outdir = self.export_dir or ""
        code = int(result[1])
        self.logMessage.emit(QCoreApplication.translate("Workflow", "Exported to {0} (exit status {1}).").format(outdir, code))
        self.exportFinished.emit(outdir, code)

    def _on_export_cancelled(self) -> None:
        self._on_export_failed(QCoreApplication.translate("Workflow", "cancelled"))

    def _on_export_failed(self, err: object) -> None:
        self._join(self._export_worker)
        self.logMessage.emit(QCoreApplication.translate("Workflow", "Export failed: {0}").format(str(err)))
        self.exportFailed.emit(str(err))

    # --------------------------------------------------------------- shutdown
    @staticmethod
    def _join(w: Worker | None) -> None:
        if w is not None and w.isRunning():
            w.wait()

    def shutdown(self) -> None:
        """Stop everything this controller started: the source, the timer, the workers."""
        for w in (self._worker, self._export_worker):
            if w is not None:
                w.stop()
        self.detach_source()


def _parse_utc(text: str) -> _dt.datetime | None:
    try:
        return _dt.datetime.strptime(text, "%Y-%m-%dT%H:%M:%SZ").replace(tzinfo=_dt.UTC)
    except (TypeError, ValueError):
        return None
